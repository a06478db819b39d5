// Evaluation of glTF camera animations (glTF 2.0 §3.11 and Appendix C):
// GltfSampler::sample, GltfNodePose::local_at and CameraTrack (declared in
// GltfScene.hpp; GltfAnimation.cpp reads them from the file).
#include "scene/GltfScene.hpp"

#include "scene/GltfNodes.hpp"  // trs_matrix

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ptvk {

namespace {

// Appendix C: spherical linear interpolation along the shorter arc.
glm::dvec4 slerp(const glm::dvec4& a, glm::dvec4 b, double s) {
    double d = glm::dot(a, b);
    if (d < 0.0) {
        b = -b;
        d = -d;
    }
    glm::dvec4 r;
    if (d > 0.9995) {
        r = a + s * (b - a);  // nearly parallel: sin(theta) would lose all precision
    } else {
        const double theta = std::acos(d);
        r = (std::sin((1.0 - s) * theta) * a + std::sin(s * theta) * b) / std::sin(theta);
    }
    const double len = glm::length(r);
    return len > 0.0 ? r / len : a;
}

// Appendix C: cubic Hermite spline between keys k and k + 1 at s in [0, 1],
// with the key's out-tangent b_k and the next key's in-tangent a_(k+1),
// both scaled by the interval td.
glm::dvec4 hermite(const std::vector<glm::dvec4>& values, std::size_t k, double s, double td, bool rotation) {
    const double s2 = s * s;
    const double s3 = s2 * s;
    const glm::dvec4 v0 = values[3 * k + 1];
    const glm::dvec4 b0 = values[3 * k + 2];
    const glm::dvec4 a1 = values[3 * (k + 1)];
    const glm::dvec4 v1 = values[3 * (k + 1) + 1];
    glm::dvec4 p = (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * td * b0 + (-2 * s3 + 3 * s2) * v1 +
                   (s3 - s2) * td * a1;
    if (rotation) {
        const double len = glm::length(p);
        p = len > 0.0 ? p / len : v0;
    }
    return p;
}

}  // namespace

glm::dvec4 GltfSampler::sample(double t) const {
    const std::size_t n = times.size();
    const bool cubic = interpolation == GltfInterpolation::CubicSpline;
    auto key = [&](std::size_t k) { return cubic ? values[3 * k + 1] : values[k]; };
    if (n == 0 || values.size() < (cubic ? 3 * n : n)) return rotation ? glm::dvec4(0, 0, 0, 1) : glm::dvec4(0.0);
    // Before the first and after the last key the value is held (§3.11).
    if (!(t > times.front())) return key(0);
    if (t >= times.back()) return key(n - 1);
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const double td = times[k + 1] - times[k];
    const double s = (t - times[k]) / td;
    switch (interpolation) {
        case GltfInterpolation::Step: return key(k);
        case GltfInterpolation::Linear:
            return rotation ? slerp(key(k), key(k + 1), s) : key(k) + s * (key(k + 1) - key(k));
        case GltfInterpolation::CubicSpline: return hermite(values, k, s, td, rotation);
    }
    return key(k);
}

glm::dmat4 GltfNodePose::local_at(double t) const {
    if (has_matrix) return matrix;
    const glm::dvec3 tr = translation_track ? glm::dvec3(translation_track->sample(t)) : translation;
    const glm::dvec4 r = rotation_track ? rotation_track->sample(t) : rotation;
    const glm::dvec3 sc = scale_track ? glm::dvec3(scale_track->sample(t)) : scale;
    return gltf::trs_matrix(tr, r, sc);
}

std::vector<double> CameraTrack::keyframe_times() const {
    std::vector<double> t;
    for (const GltfNodePose& p : path)
        for (const auto* s : {&p.translation_track, &p.rotation_track, &p.scale_track})
            if (*s) t.insert(t.end(), (*s)->times.begin(), (*s)->times.end());
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
}

glm::dmat4 CameraTrack::world_at(double t) const {
    glm::dmat4 w(1.0);
    for (const GltfNodePose& p : path) w = w * p.local_at(t);
    return w;
}

}  // namespace ptvk
