#include "render/HalfFloatDrift.hpp"

#include "pt/CpuClassifier.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace ptvk {

namespace {

// Projected area of a convex tet in pixels: every point of its shadow is
// covered by exactly one front and one back face, so it is half the sum of
// the faces' projected areas.
double projected_area_px(const std::array<glm::dvec2, 4>& p) {
    static constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    double sum = 0.0;
    for (const auto& f : kFaces) {
        const glm::dvec2 u = p[f[1]] - p[f[0]], v = p[f[2]] - p[f[0]];
        sum += 0.5 * std::abs(u.x * v.y - u.y * v.x);
    }
    return 0.5 * sum;
}

// The summed footprints (pixels) of the tets the frame draws with a fan
// (classes 1 to 4), and of their per-layer alpha times the footprint. Each
// tet's thickness at the thick vertex is the CPU classifier's, in double:
// the classification's own (geom z) is 0 under the silhouette draw, whose
// record gather makes the thick vertex itself, and the per-layer alpha
// read 0 there.
struct Layers {
    double area = 0.0, alpha_area = 0.0;
};
Layers frame_layers(const TetMesh& mesh, const Scene& scene, const CameraState& cam, const glm::dvec3& origin,
                    const PtRenderer::Classification& cls) {
    const TransferFunction tf = scene.tf.resolved_for(mesh.scalar_range());
    const double width = scene.image.width, height = scene.image.height;
    const glm::dmat4 pv = cam.proj * cam.view;
    const CpuCamera cc{cam.view, cam.proj, cam.eye, cam.ortho};
    const auto& s = mesh.scalar();
    Layers l;
    for (std::size_t t = 0; t < mesh.tets.size() && 4 * t + 3 < cls.geom.size(); ++t) {
        std::uint32_t word;
        std::memcpy(&word, &cls.geom[4 * t + 3], 4);
        const std::uint32_t c = word & 7u;
        if (c < 1 || c > 4) continue;  // discarded, or the near-plane path (rare)
        std::array<glm::dvec2, 4> p;
        std::array<glm::dvec3, 4> world;
        std::array<double, 4> scalar;
        for (int k = 0; k < 4; ++k) {
            const std::uint32_t v = mesh.tets[t][k];
            world[k] = mesh.positions[v] - origin;
            scalar[k] = v < s.size() ? s[v] : 0.0;
            const glm::dvec4 q = pv * glm::dvec4(world[k], 1.0);
            p[k] = glm::dvec2((q.x / q.w + 1.0) * 0.5 * width, (q.y / q.w + 1.0) * 0.5 * height);
        }
        const double s_mean = 0.25 * (scalar[0] + scalar[1] + scalar[2] + scalar[3]);
        const double thickness = classify_tet(world, scalar, cc, scene.render.zero_tolerance).thickness;
        const double area = projected_area_px(p);
        l.area += area;
        l.alpha_area += area * -std::expm1(-tf.tau_at(s_mean) * thickness / 3.0);
    }
    return l;
}

}  // namespace

HalfFloatDrift predict_half_float_drift(const TetMesh& mesh, const Scene& scene, const CameraState& cam,
                                        const glm::dvec3& origin, const PtRenderer::Classification& cls,
                                        const std::vector<float>& rgba) {
    HalfFloatDrift d;
    const Layers layers_in = frame_layers(mesh, scene, cam, origin, cls);
    const double area_sum = layers_in.area, alpha_area = layers_in.alpha_area;
    std::size_t covered = 0;
    for (std::size_t i = 3; i < rgba.size(); i += 4) covered += rgba[i] > 0.0f ? 1 : 0;
    if (covered == 0 || area_sum <= 0.0) return d;
    d.depth_complexity = area_sum / double(covered);
    d.layer_alpha = alpha_area / area_sum;
    const double layers = d.layer_alpha > 0.0 ? std::min(d.depth_complexity, 1.0 / d.layer_alpha) : d.depth_complexity;
    d.predicted = std::min(1.0, kHalfUnitRoundoff * std::max(layers, 1.0));
    d.warn = d.predicted > kHalfFloatWarnAt;
    if (d.warn) {
        char b[320];
        std::snprintf(b, sizeof b,
                      "RGBA16F accumulation will drift by up to %.2g (depth complexity %.3g, per-layer alpha %.2g: "
                      "2^-11 * min(N, 1/alpha) > 1/255); use render.framebuffer = \"rgba32f\"",
                      d.predicted, d.depth_complexity, d.layer_alpha);
        d.message = b;
    }
    return d;
}

}  // namespace ptvk
