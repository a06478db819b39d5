// Tests of the CPU reference classifier against independent geometry: the
// ray from the eye through the thick vertex's screen position, clipped by the
// tet's four face planes (Cyrus-Beck, in double), gives the true entry and
// exit points, hence the thickness and the front/back scalars.
#include "pt/CaseTable.hpp"
#include "pt/CpuClassifier.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

namespace {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;
using ptvk::CpuCamera;
using ptvk::CpuTetClass;
using Tet4 = std::array<dvec3, 4>;
using Scalars = std::array<double, 4>;

constexpr double kTol = 1e-9;

CpuCamera perspective_camera(dvec3 eye, dvec3 target, dvec3 up, double fovy, double aspect) {
    return {glm::lookAt(eye, target, up), glm::perspective(fovy, aspect, 0.05, 100.0), eye, false};
}

CpuCamera ortho_camera(dvec3 eye, dvec3 target, dvec3 up, double half_h, double aspect) {
    return {glm::lookAt(eye, target, up), glm::ortho(-half_h * aspect, half_h * aspect, -half_h, half_h, 0.05, 100.0),
            eye, true};
}

std::array<dvec2, 4> project(const Tet4& t, const CpuCamera& cam) {
    std::array<dvec2, 4> p{};
    const glm::dmat4 pv = cam.proj * cam.view;
    for (std::size_t k = 0; k < 4; ++k) {
        const dvec4 c = pv * dvec4(t[k], 1.0);
        p[k] = dvec2(c.x, c.y) / c.w;
    }
    return p;
}

struct Ray {
    dvec3 origin, dir;
};

// Ray through an NDC point: unproject it at the near and far planes.
Ray ray_through(const CpuCamera& cam, dvec2 ndc) {
    const glm::dmat4 inv = glm::inverse(cam.proj * cam.view);
    dvec4 n = inv * dvec4(ndc, 0.0, 1.0), f = inv * dvec4(ndc, 1.0, 1.0);
    const dvec3 a = dvec3(n) / n.w, b = dvec3(f) / f.w;
    return {a, b - a};
}

struct Hit {
    dvec3 entry, exit;
};

// Cyrus-Beck clipping of the ray by the four face half-spaces; the outward
// side of each face is the one away from the opposite vertex, so vertex
// orientation does not matter.
std::optional<Hit> ray_tet(const Tet4& t, const Ray& r) {
    double tin = -std::numeric_limits<double>::infinity(), tout = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
        const dvec3& p0 = t[(k + 1) % 4];
        const dvec3& p1 = t[(k + 2) % 4];
        const dvec3& p2 = t[(k + 3) % 4];
        dvec3 n = glm::cross(p1 - p0, p2 - p0);
        if (glm::dot(n, t[k] - p0) > 0.0) n = -n;
        const double den = glm::dot(n, r.dir);
        const double num = glm::dot(n, p0 - r.origin);
        if (den == 0.0) {
            if (num < 0.0) return std::nullopt;
            continue;
        }
        const double s = num / den;
        if (den < 0.0) tin = std::max(tin, s);
        else tout = std::min(tout, s);
    }
    if (!(tin <= tout)) return std::nullopt;
    return Hit{r.origin + tin * r.dir, r.origin + tout * r.dir};
}

// The linear scalar field of the tet at a point (barycentric solve).
double scalar_at(const Tet4& t, const Scalars& s, dvec3 x) {
    const glm::dmat3 m(t[1] - t[0], t[2] - t[0], t[3] - t[0]);
    const dvec3 l = glm::inverse(m) * (x - t[0]);
    return (1.0 - l.x - l.y - l.z) * s[0] + l.x * s[1] + l.y * s[2] + l.z * s[3];
}

double max_edge(const Tet4& t) {
    double m = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) m = std::max(m, glm::length(t[i] - t[j]));
    return m;
}

bool all_finite(const CpuTetClass& c) {
    const double v[] = {c.params.x, c.params.y, c.s_front, c.s_back, c.thickness, c.key,
                        c.front.x,  c.front.y,  c.front.z, c.back.x,  c.back.y,    c.back.z};
    return std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); });
}

double cross2(dvec2 u, dvec2 v) { return u.x * v.y - u.y * v.x; }

// Screen barycentrics of p in triangle (a, b, c).
dvec3 barycentric2(dvec2 p, dvec2 a, dvec2 b, dvec2 c) {
    const double d = cross2(b - a, c - a);
    return dvec3(cross2(b - p, c - p) / d, cross2(c - p, a - p) / d, cross2(a - p, b - p) / d);
}

dvec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    dvec3 v;
    do v = dvec3(n(rng), n(rng), n(rng));
    while (glm::length(v) < 1e-3);
    return glm::normalize(v);
}

// Reconstructs the thick segment from the parameters as the draw pass will
// (ptvk_shared.h) and checks it is {front, back}.
void expect_params_rebuild(const Tet4& t, const CpuTetClass& c) {
    const auto o = ptvk::case_order(c.word);
    const dvec3 &A = t[o[0]], &B = t[o[1]], &C = t[o[2]], &D = t[o[3]];
    dvec3 p0, p1;
    switch (c.cls) {
        case 1:
            p0 = D;
            p1 = c.params.x * A + c.params.y * B + (1.0 - c.params.x - c.params.y) * C;
            break;
        case 2:
            p0 = A + c.params.x * (B - A);
            p1 = C + c.params.y * (D - C);
            break;
        case 3:
            p0 = D;
            p1 = A + c.params.x * (B - A);
            break;
        default:
            p0 = A;
            p1 = B;
            break;
    }
    const double scale = max_edge(t);
    const bool direct = glm::length(p0 - c.front) + glm::length(p1 - c.back) <= 1e-12 * scale;
    const bool swapped = glm::length(p1 - c.front) + glm::length(p0 - c.back) <= 1e-12 * scale;
    EXPECT_TRUE(direct || swapped) << "params do not rebuild the thick segment (class " << c.cls << ")";
}

struct RandomStats {
    int class1 = 0, class2 = 0;
    double max_rel_thickness = 0.0;
    double max_param_shift = 0.0;  // |world param - screen param|, class 2
};

// One random tet and camera, checked against the ray. Configurations too
// ill-conditioned for a 1e-9 comparison (thick vertex within 1e-3 of the
// projection's boundary) are classified and NaN-checked but not compared.
void check_random(const Tet4& t, const Scalars& s, const CpuCamera& cam, RandomStats& st) {
    const CpuTetClass c = ptvk::classify_tet(t, s, cam, 1e-10);
    ASSERT_TRUE(all_finite(c));
    ASSERT_TRUE(c.cls == 1 || c.cls == 2) << "generic view gave class " << c.cls;
    const auto p = project(t, cam);
    const auto o = ptvk::case_order(c.word);

    // Independent thick vertex position on screen.
    dvec2 thick{};
    if (c.cls == 1) {
        // Which vertex lies inside the others' triangle, by barycentrics.
        int inner = -1;
        double margin = 0.0;
        for (int k = 0; k < 4; ++k) {
            const dvec3 l = barycentric2(p[k], p[(k + 1) % 4], p[(k + 2) % 4], p[(k + 3) % 4]);
            const double m = std::min({l.x, l.y, l.z});
            if (m > 0.0) {
                inner = k;
                margin = m;
            }
        }
        ASSERT_GE(inner, 0) << "class 1 but no vertex inside the others' triangle";
        ASSERT_EQ(o[3], static_cast<std::uint32_t>(inner));
        if (margin < 1e-3) return;  // grazing: conditioning too poor for 1e-9
        thick = p[inner];
        ++st.class1;
    } else {
        // The crossing of segments ab and cd by a 2x2 solve.
        const dvec2 r = p[o[1]] - p[o[0]], q = p[o[3]] - p[o[2]], ac = p[o[2]] - p[o[0]];
        const double den = cross2(r, q);
        const double u = cross2(ac, q) / den, v = cross2(ac, r) / den;
        ASSERT_TRUE(u > 0.0 && u < 1.0 && v > 0.0 && v < 1.0) << "class 2 segments do not cross";
        if (std::min({u, 1.0 - u, v, 1.0 - v}) < 1e-3) return;
        thick = p[o[0]] + u * r;
        st.max_param_shift = std::max(st.max_param_shift, std::abs(c.params.x - u));
        ++st.class2;
    }
    const std::optional<Hit> hit = ray_tet(t, ray_through(cam, thick));
    ASSERT_TRUE(hit.has_value()) << "ray through the thick vertex misses the tet";
    const double truth = glm::length(hit->exit - hit->entry);
    const double rel = std::abs(c.thickness - truth) / truth;
    st.max_rel_thickness = std::max(st.max_rel_thickness, rel);
    EXPECT_LE(rel, kTol) << "class " << c.cls << " thickness " << c.thickness << " vs ray " << truth;
    const double scale = max_edge(t);
    EXPECT_LE(glm::length(c.front - hit->entry), kTol * scale);
    EXPECT_LE(glm::length(c.back - hit->exit), kTol * scale);
    const double srange = std::max({s[0], s[1], s[2], s[3]}) - std::min({s[0], s[1], s[2], s[3]});
    EXPECT_NEAR(c.s_front, scalar_at(t, s, hit->entry), kTol * srange);
    EXPECT_NEAR(c.s_back, scalar_at(t, s, hit->exit), kTol * srange);
    // Front is the nearer one in the camera's own metric.
    EXPECT_LE(ptvk::camera_key(cam, c.front), ptvk::camera_key(cam, c.back));
    expect_params_rebuild(t, c);
    // Key: distance to the centroid (perspective) or its eye-space depth.
    const dvec3 centroid = 0.25 * (t[0] + t[1] + t[2] + t[3]);
    const double key = cam.ortho ? -(cam.view * dvec4(centroid, 1.0)).z : glm::length(centroid - cam.eye);
    EXPECT_NEAR(c.key, key, 1e-12 * key);
    EXPECT_EQ(ptvk::gpu_word(c) >> 16, c.index);
}

void run_random(bool ortho, std::uint64_t seed, RandomStats& st) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
    for (int n = 0; n < 3000; ++n) {
        Tet4 t;
        for (dvec3& v : t) v = dvec3(u(rng), u(rng), u(rng));
        const double vol = std::abs(glm::dot(t[1] - t[0], glm::cross(t[2] - t[0], t[3] - t[0]))) / 6.0;
        const double e = max_edge(t);
        if (vol < 0.01 * e * e * e) continue;  // keep the ray test well conditioned
        const Scalars s = {10.0 * u(rng), 10.0 * u(rng), 10.0 * u(rng), 10.0 * u(rng)};
        const dvec3 centroid = 0.25 * (t[0] + t[1] + t[2] + t[3]);
        // Close eye for strong perspective (w ratios up to ~3 across a tet).
        const dvec3 eye = centroid + (4.0 + 3.0 * u01(rng)) * random_unit(rng);
        const dvec3 target = centroid + 0.3 * dvec3(u(rng), u(rng), u(rng));
        dvec3 up = random_unit(rng);
        if (glm::length(glm::cross(up, target - eye)) < 0.1 * glm::length(target - eye)) continue;
        const double aspect = 0.5 + 1.5 * u01(rng);
        const CpuCamera cam = ortho ? ortho_camera(eye, target, up, 1.0 + u01(rng), aspect)
                                    : perspective_camera(eye, target, up, 0.5 + u01(rng), aspect);
        SCOPED_TRACE("random case " + std::to_string(n));
        check_random(t, s, cam, st);
        if (::testing::Test::HasFatalFailure()) return;
    }
}

}  // namespace

TEST(CpuClassifier, RandomPerspectiveMatchesRayIntersection) {
    RandomStats st;
    run_random(false, 2024, st);
    EXPECT_GT(st.class1, 300);
    EXPECT_GT(st.class2, 100);
    // The correction is exercised: world and screen parameters differ a lot.
    EXPECT_GT(st.max_param_shift, 0.02);
    RecordProperty("max_rel_thickness_error", std::to_string(st.max_rel_thickness));
    std::printf("perspective: class1 %d class2 %d max rel thickness err %.3g max |t-u| %.3g\n", st.class1,
                st.class2, st.max_rel_thickness, st.max_param_shift);
}

TEST(CpuClassifier, RandomOrthoMatchesRayIntersection) {
    RandomStats st;
    run_random(true, 77, st);
    EXPECT_GT(st.class1, 300);
    EXPECT_GT(st.class2, 100);
    // Under ortho every w is 1: world and screen parameters coincide.
    EXPECT_LT(st.max_param_shift, 1e-12);
    std::printf("ortho: class1 %d class2 %d max rel thickness err %.3g\n", st.class1, st.class2,
                st.max_rel_thickness);
}

// Class 2 must use each segment's own parameter: here ab is crossed at 0.1
// and cd at 0.5, with scalars that make a shared parameter visibly wrong.
TEST(CpuClassifier, Class2UsesEachSegmentsOwnParameter) {
    const Tet4 t = {dvec3(-1, 0, 0), dvec3(1, 0, 0), dvec3(-0.8, -1, 1), dvec3(-0.8, 1, 1)};
    const Scalars s = {0.0, 10.0, 0.0, 100.0};
    const CpuCamera ortho = ortho_camera(dvec3(0, 0, 5), dvec3(0, 0, 0), dvec3(0, 1, 0), 2.0, 1.0);
    const CpuTetClass c = ptvk::classify_tet(t, s, ortho, 1e-10);
    ASSERT_EQ(c.cls, 2u);
    const auto o = ptvk::case_order(c.word);
    // World parameter measured from vertex `from` along the segment {from, to}.
    auto param_on = [&](std::uint32_t from, std::uint32_t to) {
        if (o[0] == from && o[1] == to) return c.params.x;
        if (o[1] == from && o[0] == to) return 1.0 - c.params.x;
        if (o[2] == from && o[3] == to) return c.params.y;
        if (o[3] == from && o[2] == to) return 1.0 - c.params.y;
        ADD_FAILURE() << "segment " << from << "-" << to << " is not a crossing segment";
        return -1.0;
    };
    EXPECT_NEAR(param_on(0, 1), 0.1, 1e-14);
    EXPECT_NEAR(param_on(2, 3), 0.5, 1e-14);
    EXPECT_NEAR(c.s_front, 50.0, 1e-12);  // on cd (z = 1, nearer the eye at z = 5)
    EXPECT_NEAR(c.s_back, 1.0, 1e-12);    // on ab
    EXPECT_NEAR(c.thickness, 1.0, 1e-14);
    EXPECT_NEAR(glm::length(c.front - dvec3(-0.8, 0, 1)), 0.0, 1e-14);
    EXPECT_NEAR(glm::length(c.back - dvec3(-0.8, 0, 0)), 0.0, 1e-14);

    // Same tet under a close, off-axis perspective: each segment's world
    // parameter differs from its screen parameter, checked against the ray.
    const CpuCamera persp = perspective_camera(dvec3(-1.5, 0.4, 1.8), dvec3(-0.3, 0, 0.4), dvec3(0, 1, 0), 1.2, 1.3);
    const CpuTetClass q = ptvk::classify_tet(t, s, persp, 1e-10);
    ASSERT_EQ(q.cls, 2u);
    const auto p = project(t, persp);
    const auto qo = ptvk::case_order(q.word);
    const dvec2 r = p[qo[1]] - p[qo[0]], d = p[qo[3]] - p[qo[2]], ac = p[qo[2]] - p[qo[0]];
    const double u = cross2(ac, d) / cross2(r, d), v = cross2(ac, r) / cross2(r, d);
    EXPECT_GT(std::abs(q.params.x - u), 1e-3) << "perspective did not move the ab parameter";
    EXPECT_GT(std::abs(q.params.y - v), 1e-3) << "perspective did not move the cd parameter";
    const std::optional<Hit> hit = ray_tet(t, ray_through(persp, p[qo[0]] + u * r));
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(q.thickness, glm::length(hit->exit - hit->entry), 1e-12);
    EXPECT_NEAR(q.s_front, scalar_at(t, s, hit->entry), 1e-9);
    EXPECT_NEAR(q.s_back, scalar_at(t, s, hit->exit), 1e-9);
    EXPECT_GT(std::abs(q.s_front - q.s_back), 10.0);
}

namespace {

// A generic tet with non-representable coordinates, so edge-on views are
// only edge-on up to rounding.
const Tet4 kTet = {dvec3(0.1, 0.2, 0.3), dvec3(1.3, -0.2, 0.5), dvec3(0.4, 1.1, -0.3), dvec3(-0.5, 0.3, 1.2)};
const Scalars kS = {1.0, 2.0, 4.0, 8.0};

dvec3 centroid_of(const Tet4& t) { return 0.25 * (t[0] + t[1] + t[2] + t[3]); }

dvec3 up_for(dvec3 dir) {
    return std::abs(glm::normalize(dir).y) < 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
}

void expect_edge_on_class4(const CpuCamera& cam) {
    const CpuTetClass c = ptvk::classify_tet(kTet, kS, cam, 1e-9);
    ASSERT_TRUE(all_finite(c));
    ASSERT_EQ(c.cls, 4u);
    const auto o = ptvk::case_order(c.word);
    EXPECT_TRUE((o[0] == 0 && o[1] == 1) || (o[0] == 1 && o[1] == 0));
    EXPECT_NEAR(c.thickness, glm::length(kTet[1] - kTet[0]), 1e-12);
    // The eye sits beyond A, so A is the front point.
    EXPECT_NEAR(glm::length(c.front - kTet[0]), 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(c.s_front, kS[0]);
    EXPECT_DOUBLE_EQ(c.s_back, kS[1]);
    // Without a tolerance the view must still produce finite output.
    EXPECT_TRUE(all_finite(ptvk::classify_tet(kTet, kS, cam, 0.0)));
}

void expect_face_on_class3(const CpuCamera& cam) {
    const dvec3 m = 0.5 * (kTet[0] + kTet[1]);
    const CpuTetClass c = ptvk::classify_tet(kTet, kS, cam, 1e-9);
    ASSERT_TRUE(all_finite(c));
    ASSERT_EQ(c.cls, 3u);
    const auto o = ptvk::case_order(c.word);
    EXPECT_EQ(o[3], 2u);  // C projects inside segment AB
    EXPECT_EQ(o[2], 3u);  // D is off the line
    EXPECT_NEAR(c.params.x, 0.5, 1e-9);
    EXPECT_NEAR(c.thickness, glm::length(kTet[2] - m), 1e-9 * glm::length(kTet[2] - m));
    EXPECT_NEAR(glm::length(c.front - kTet[2]), 0.0, 1e-15);  // the eye is beyond C
    EXPECT_NEAR(glm::length(c.back - m), 0.0, 1e-9);
    EXPECT_NEAR(c.s_front, kS[2], 1e-12);
    EXPECT_NEAR(c.s_back, 0.5 * (kS[0] + kS[1]), 1e-9);
    EXPECT_TRUE(all_finite(ptvk::classify_tet(kTet, kS, cam, 0.0)));
}

}  // namespace

TEST(CpuClassifier, EdgeOnPerspectiveGivesClass4) {
    const dvec3 eye = kTet[0] + 3.0 * (kTet[0] - kTet[1]);
    expect_edge_on_class4(perspective_camera(eye, centroid_of(kTet), up_for(kTet[1] - kTet[0]), 1.0, 1.0));
}

TEST(CpuClassifier, EdgeOnOrthoGivesClass4) {
    const dvec3 dir = glm::normalize(kTet[1] - kTet[0]);
    const dvec3 c = centroid_of(kTet);
    expect_edge_on_class4(ortho_camera(c - 5.0 * dir, c, up_for(dir), 2.0, 1.0));
}

TEST(CpuClassifier, FacePlanePerspectiveGivesClass3) {
    // Eye in the plane of face ABC, on the line from M = mid(AB) through C.
    const dvec3 m = 0.5 * (kTet[0] + kTet[1]);
    const dvec3 eye = kTet[2] + 2.0 * (kTet[2] - m);
    expect_face_on_class3(perspective_camera(eye, centroid_of(kTet), up_for(kTet[2] - m), 1.2, 1.0));
}

TEST(CpuClassifier, FacePlaneOrthoGivesClass3) {
    const dvec3 m = 0.5 * (kTet[0] + kTet[1]);
    const dvec3 dir = glm::normalize(m - kTet[2]);
    const dvec3 c = centroid_of(kTet);
    expect_face_on_class3(ortho_camera(c - 5.0 * dir, c, up_for(dir), 2.0, 1.0));
}

// Spx contains tets with a repeated vertex and zero volume: any view must
// give finite output, class 4 (or discard), and zero thickness.
TEST(CpuClassifier, DegenerateTetsNeverNaN) {
    std::mt19937_64 rng(555);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int class4 = 0, flat_classified = 0;
    for (int n = 0; n < 2000; ++n) {
        const dvec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
        const Scalars s = {u(rng), u(rng), u(rng), u(rng)};
        const dvec3 eye = 6.0 * random_unit(rng);
        const bool ortho = n % 2 == 1;
        const dvec3 up = up_for(-eye);
        const CpuCamera cam = ortho ? ortho_camera(eye, dvec3(0), up, 2.0, 1.0)
                                    : perspective_camera(eye, dvec3(0), up, 1.0, 1.0);
        for (double tol : {1e-9, 0.0}) {
            const Tet4 repeated = {a, b, c, a};  // Spx-like: vertex 0 repeated
            const CpuTetClass r = ptvk::classify_tet(repeated, s, cam, tol);
            ASSERT_TRUE(all_finite(r));
            ASSERT_TRUE(r.cls == 4 || r.cls == 0) << "class " << r.cls;
            class4 += r.cls == 4;
            EXPECT_EQ(r.thickness, 0.0);
            const Tet4 flat = {a, b, c, 0.3 * a + 0.3 * b + 0.4 * c};  // coplanar: zero volume
            const CpuTetClass f = ptvk::classify_tet(flat, s, cam, tol);
            ASSERT_TRUE(all_finite(f));
            flat_classified += f.cls != 0;
            EXPECT_LE(f.thickness, 1e-9 * max_edge(flat));
            const Tet4 point = {a, a, a, a};
            const CpuTetClass pnt = ptvk::classify_tet(point, s, cam, tol);
            ASSERT_TRUE(all_finite(pnt));
            EXPECT_EQ(pnt.cls, 0u);
            EXPECT_EQ(pnt.word, 0u);
            const Tet4 line = {a, b, 0.5 * (a + b), 2.0 * b - a};  // all collinear
            const CpuTetClass ln = ptvk::classify_tet(line, s, cam, 1e-9);
            ASSERT_TRUE(all_finite(ln));
            EXPECT_EQ(ln.word, 0u);
        }
    }
    EXPECT_GT(class4, 3900);
    EXPECT_GT(flat_classified, 3900);
}

TEST(CpuClassifier, BehindEyeGoesToNearPlanePath) {
    const CpuCamera cam = perspective_camera(dvec3(0, 0, 0), dvec3(0, 0, -1), dvec3(0, 1, 0), 1.0, 1.0);
    const Tet4 straddle = {dvec3(0, 0, -2), dvec3(1, 0, -2), dvec3(0, 1, -2), dvec3(0, 0, 1)};
    const Scalars s = {1, 2, 3, 4};
    const CpuTetClass c = ptvk::classify_tet(straddle, s, cam, 1e-9);
    EXPECT_EQ(c.cls, ptvk::kClassNearPlane);
    EXPECT_EQ(c.word, 0u);
    EXPECT_EQ(ptvk::gpu_word(c), 0u);
    EXPECT_TRUE(all_finite(c));
    EXPECT_NEAR(c.key, glm::length(centroid_of(straddle)), 1e-15);
    // Exactly on the eye plane (w = 0) is not classified either.
    const Tet4 on_plane = {dvec3(0, 0, -2), dvec3(1, 0, -2), dvec3(0, 1, -2), dvec3(1, 1, 0)};
    EXPECT_EQ(ptvk::classify_tet(on_plane, s, cam, 1e-9).cls, ptvk::kClassNearPlane);
    // Fully in front: classified normally.
    const Tet4 front = {dvec3(0, 0, -2), dvec3(1, 0, -2), dvec3(0, 1, -2), dvec3(0.2, 0.2, -3)};
    EXPECT_EQ(ptvk::classify_tet(front, s, cam, 1e-9).cls, 1u);
}

// The zero test is relative to the projected size: the same near-degenerate
// view classifies identically whatever the scene's units (world scale) and
// whatever the zoom (fovy changes the NDC size of the projection ~5e4x),
// while the tolerance still decides between the degenerate and the generic
// class. An absolute epsilon fails this.
TEST(CpuClassifier, ZeroToleranceIsScaleInvariant) {
    std::uint32_t loose_word = 0, tight_word = 0;
    bool first = true;
    for (double scale : {1e-6, 1.0, 1e6})
        for (double fovy : {0.002, 0.02, 1.2, 2.8, 3.1}) {
            Tet4 t = kTet;
            for (dvec3& v : t) v *= scale;
            const dvec3 m = 0.5 * (t[0] + t[1]);
            // Eye in the face plane ABC, then nudged off it by 1e-7 of the size:
            // |cross| / S^2 = 1.5e-8 for every scale and zoom, between the
            // two tolerances below (a factor ~7 from each).
            const dvec3 n = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
            const dvec3 eye = t[2] + 2.0 * (t[2] - m) + 1e-7 * scale * n;
            const CpuCamera cam = {glm::lookAt(eye, centroid_of(t), up_for(t[2] - m)),
                                   glm::perspective(fovy, 1.0, 0.05 * scale, 100.0 * scale), eye, false};
            // unit_roundoff 0: the scale-invariant term alone (the float
            // rounding term is, by design, not invariant under zoom).
            const CpuTetClass loose = ptvk::classify_tet(t, kS, cam, 1e-7, 0.0);
            const CpuTetClass tight = ptvk::classify_tet(t, kS, cam, 2e-9, 0.0);
            SCOPED_TRACE("scale " + std::to_string(scale) + " fovy " + std::to_string(fovy));
            EXPECT_EQ(loose.cls, 3u);
            EXPECT_TRUE(tight.cls == 1 || tight.cls == 2) << tight.cls;
            if (first) {
                loose_word = loose.word;
                tight_word = tight.word;
                first = false;
            }
            EXPECT_EQ(loose.word, loose_word);
            EXPECT_EQ(tight.word, tight_word);
            EXPECT_NEAR(loose.thickness / scale, glm::length(kTet[2] - 0.5 * (kTet[0] + kTet[1])), 1e-5);
        }
}
