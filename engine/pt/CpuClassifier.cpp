// Double-precision reference of the classification pass (Marroquim et al.
// 2006, Section 3.1, Figure 4).
//
// The thick-vertex parameters come from the affine dependency f of the four
// projected points (see CaseTable.cpp): sum f_k = 0 and sum f_k p_k = 0, with
// f = (D123, -D023, D013, -D012) built from the very cross products the tests
// use. Its Radon split gives every screen-space parameter as a ratio of
// same-signed numbers, so each lies strictly inside (0, 1) whenever the table
// says so, and no division by a near-zero quantity ever occurs:
//   class 1: p_d = (f_a p_a + f_b p_b + f_c p_c) / (f_a + f_b + f_c)
//   class 2: X = (f_a p_a + f_b p_b) / (f_a + f_b) = (f_c p_c + f_d p_d) / (f_c + f_d)
//   class 3: the line c-d meets segment ab at (f_a p_a + f_b p_b) / (f_a + f_b)
//            (that is d itself when f_c is exactly 0).
// Perspective correction: a world point sum lambda_k P_k has clip position
// sum lambda_k clip_k, so its screen barycentrics are mu_k = lambda_k w_k / W;
// conversely lambda_k is proportional to mu_k / w_k. For a segment this is
// t = u w_a / (u w_a + (1 - u) w_b). With mu_k proportional to f_k, lambda_k
// is proportional to f_k / w_k: still same-signed, still safe.
#include "pt/CpuClassifier.hpp"

#include "pt/CaseTable.hpp"
#include "ptvk_shared.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace ptvk {
namespace {

double cross2(const glm::dvec2& u, const glm::dvec2& v) { return u.x * v.y - u.y * v.x; }

int tolerant_sign(double c, double eps) {
    if (std::abs(c) <= eps) return 0;
    return c > 0.0 ? 1 : -1;
}

// Segment parameter in world space from the two dependency weights of its
// endpoints (screen parameter u = fb / (fa + fb)), perspective corrected.
double world_segment_param(double fa, double fb, double wa, double wb) {
    // t = u wa / (u wa + (1-u) wb) with u = fb/(fa+fb): the common factor
    // 1/(fa+fb) cancels. fa, fb share a sign and w > 0, so no cancellation.
    const double num = fb * wa;
    return num / (num + fa * wb);
}

}  // namespace

double camera_key(const CpuCamera& cam, const glm::dvec3& p) {
    if (cam.ortho) return -(cam.view * glm::dvec4(p, 1.0)).z;
    return glm::length(p - cam.eye);
}

std::uint32_t gpu_word(const CpuTetClass& c) {
    if (c.index >= shared::PT_CASE_COUNT) return 0u;
    return c.word | c.index << shared::PT_CASE_INDEX_SHIFT;
}

CpuTetClass classify_tet(const std::array<glm::dvec3, 4>& world, const std::array<double, 4>& scalar,
                         const CpuCamera& cam, double zero_tol, double unit_roundoff) {
    CpuTetClass r{};
    const glm::dvec3 centroid = 0.25 * (world[0] + world[1] + world[2] + world[3]);
    const double s_mean = 0.25 * (scalar[0] + scalar[1] + scalar[2] + scalar[3]);
    r.key = camera_key(cam, centroid);
    r.front = r.back = centroid;
    r.s_front = r.s_back = s_mean;
    r.params = glm::dvec2(0.0);
    r.thickness = 0.0;
    r.index = kNoCaseIndex;
    r.word = 0u;
    r.cls = kClassNearPlane;

    const glm::dmat4 pv = cam.proj * cam.view;
    std::array<double, 4> w{};
    std::array<glm::dvec2, 4> p{};
    for (std::size_t k = 0; k < 4; ++k) {
        const glm::dvec4 clip = pv * glm::dvec4(world[k], 1.0);
        // !(w > 0) also catches NaN. On or behind the eye plane the divide
        // mirrors the point, so the tests would be wrong: near-plane path.
        if (!(clip.w > 0.0) || clip.z < 0.0) return r;
        w[k] = clip.w;
        p[k] = glm::dvec2(clip.x, clip.y) / clip.w;
        // A w barely above 0 can overflow NDC: equally a near-plane matter.
        if (!std::isfinite(p[k].x) || !std::isfinite(p[k].y)) return r;
    }

    double s2 = 0.0;  // S^2: the longest projected edge, squared
    double pmax = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
        pmax = std::max({pmax, std::abs(p[i].x), std::abs(p[i].y)});
        for (std::size_t j = i + 1; j < 4; ++j) {
            const glm::dvec2 e = p[j] - p[i];
            s2 = std::max(s2, glm::dot(e, e));
        }
    }
    if (!std::isfinite(s2)) return r;

    // The four tests exactly as written in ptvk_shared.h, so the GPU shader
    // and this reference round the same expressions.
    const glm::dvec2 v1 = p[1] - p[0], v2 = p[2] - p[0], v3 = p[3] - p[0];
    const glm::dvec2 v4 = p[1] - p[2], v5 = p[1] - p[3];
    const std::array<double, 4> c = {cross2(v1, v2), cross2(v1, v3), cross2(v2, v3), cross2(v4, v5)};
    const double eps = zero_tol * s2 + 16.0 * unit_roundoff * (pmax + 1.0) * std::sqrt(s2);
    r.index = case_index(tolerant_sign(c[0], eps), tolerant_sign(c[1], eps), tolerant_sign(c[2], eps),
                         tolerant_sign(c[3], eps));
    r.word = s2 > 0.0 ? case_table()[r.index] : 0u;
    r.cls = case_class(r.word);
    if (r.cls == 0u) return r;

    // Affine dependency (CaseTable.cpp): f0 = D123, f1 = -D023, f2 = D013, f3 = -D012.
    const std::array<double, 4> f = {c[3], -c[2], c[1], -c[0]};
    const std::array<std::uint32_t, 4> o = case_order(r.word);
    const std::uint32_t a = o[0], b = o[1], cc = o[2], d = o[3];
    const glm::dvec3 &A = world[a], &B = world[b], &C = world[cc], &D = world[d];

    glm::dvec3 p0{}, p1{};  // the thick segment, in no particular order yet
    double s0 = 0.0, s1 = 0.0;
    switch (r.cls) {
        case 1: {
            // Q on triangle abc under d: lambda_k proportional to f_k / w_k.
            const double ga = f[a] / w[a], gb = f[b] / w[b], gc = f[cc] / w[cc];
            const double sum = ga + gb + gc;
            const double la = ga / sum, lb = gb / sum, lc = gc / sum;
            r.params = glm::dvec2(la, lb);
            p0 = D;
            s0 = scalar[d];
            p1 = la * A + lb * B + lc * C;
            s1 = la * scalar[a] + lb * scalar[b] + lc * scalar[cc];
            break;
        }
        case 2: {
            // Each crossing segment with ITS OWN parameter (VTK and DiffTetVR
            // reuse one segment's parameter for both; see algorithm.md).
            const double tab = world_segment_param(f[a], f[b], w[a], w[b]);
            const double tcd = world_segment_param(f[cc], f[d], w[cc], w[d]);
            r.params = glm::dvec2(tab, tcd);
            p0 = A + tab * (B - A);
            s0 = scalar[a] + tab * (scalar[b] - scalar[a]);
            p1 = C + tcd * (D - C);
            s1 = scalar[cc] + tcd * (scalar[d] - scalar[cc]);
            break;
        }
        case 3: {
            const double tab = world_segment_param(f[a], f[b], w[a], w[b]);
            r.params = glm::dvec2(tab, 0.0);
            p0 = D;
            s0 = scalar[d];
            p1 = A + tab * (B - A);
            s1 = scalar[a] + tab * (scalar[b] - scalar[a]);
            break;
        }
        default: {  // class 4: a and b project to the same point
            p0 = A;
            s0 = scalar[a];
            p1 = B;
            s1 = scalar[b];
            break;
        }
    }

    const bool first_is_front = camera_key(cam, p0) <= camera_key(cam, p1);
    r.front = first_is_front ? p0 : p1;
    r.back = first_is_front ? p1 : p0;
    r.s_front = first_is_front ? s0 : s1;
    r.s_back = first_is_front ? s1 : s0;
    r.thickness = glm::length(r.back - r.front);
    return r;
}

}  // namespace ptvk
