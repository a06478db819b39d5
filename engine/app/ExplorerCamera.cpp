#include "app/ExplorerCamera.hpp"

#include "scene/SceneNames.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace ptvk::app {

namespace {

// Rodrigues' rotation of v about the unit axis k by `angle` radians.
glm::dvec3 rotate_about(const glm::dvec3& v, const glm::dvec3& k, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1.0 - c));
}

nlohmann::ordered_json vec_json(const glm::dvec3& v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); }

}  // namespace

ExplorerCamera::ExplorerCamera(const CameraDesc& scene_camera, const Bounds& b, const glm::dvec3& origin)
    : base_(scene_camera) {
    base_.orbit = OrbitPath{};
    radius_ = std::max(0.5 * b.diagonal(), 1e-300);
    // make_camera resolves the framing (direction and distance) and replaces
    // an up vector parallel to the view; start from exactly what it chose.
    const CameraState c = make_camera(base_, b, origin, 1.0);
    home_target_ = base_.target.value_or(b.center());  // the target make_camera frames
    home_eye_ = base_.eye ? *base_.eye : c.eye + origin;
    home_up_ = c.up;
    home_ortho_height_ = base_.ortho_height;
    reset();
}

void ExplorerCamera::reset() {
    eye_ = home_eye_;
    target_ = home_target_;
    up_ = home_up_;
    ortho_height_ = home_ortho_height_;
}

double ExplorerCamera::distance() const { return glm::length(eye_ - target_); }

double ExplorerCamera::ortho_height() const {
    // The automatic height is make_camera's: the bounding sphere and 5%.
    return ortho_height_ > 0 ? ortho_height_ : 2.0 * radius_ * 1.05;
}

void ExplorerCamera::orbit(double yaw, double pitch) {
    if (!std::isfinite(yaw) || !std::isfinite(pitch)) return;
    const double dist = distance();
    if (!(dist > 0)) return;
    const glm::dvec3 u = glm::normalize(up_);
    glm::dvec3 off = rotate_about(eye_ - target_, u, yaw);
    if (pitch != 0) {
        const double theta = std::acos(std::clamp(glm::dot(off, u) / glm::length(off), -1.0, 1.0));
        const double new_theta = std::clamp(theta - pitch, glm::radians(1.0), glm::radians(179.0));
        const glm::dvec3 axis = glm::cross(off, u);
        // off x up turns off towards up for a positive angle; it vanishes
        // only on the pole, which the clamp keeps the camera away from.
        if (glm::length(axis) > 1e-12 * dist) off = rotate_about(off, glm::normalize(axis), theta - new_theta);
    }
    // Renormalise so that many small rotations do not drift the distance.
    eye_ = target_ + off * (dist / glm::length(off));
}

void ExplorerCamera::zoom(double factor) {
    if (!std::isfinite(factor) || !(factor > 0)) return;
    if (base_.projection == Projection::Orthographic) {
        ortho_height_ = std::clamp(ortho_height() * factor, 2e-4 * radius_, 2e4 * radius_);
        return;
    }
    const glm::dvec3 off = eye_ - target_;
    const double d = glm::length(off);
    if (!(d > 0)) return;
    const double nd = std::clamp(d * factor, 1e-4 * radius_, 1e4 * radius_);
    eye_ = target_ + off * (nd / d);
}

void ExplorerCamera::pan(double dx, double dy, std::uint32_t viewport_height) {
    if (viewport_height == 0 || !std::isfinite(dx) || !std::isfinite(dy)) return;
    const double dist = distance();
    if (!(dist > 0)) return;
    const glm::dvec3 f = (target_ - eye_) / dist;
    const glm::dvec3 c = glm::cross(f, up_);
    if (!(glm::length(c) > 0)) return;
    const glm::dvec3 r = glm::normalize(c);
    const glm::dvec3 u = glm::cross(r, f);
    // World units per pixel in the plane through the target.
    const double view_h = base_.projection == Projection::Orthographic
                              ? ortho_height()
                              : 2.0 * dist * std::tan(0.5 * glm::radians(base_.fov_y_deg));
    const double per_px = view_h / double(viewport_height);
    // The camera moves against the cursor, so the scene follows it.
    const glm::dvec3 move = (-dx * r + dy * u) * per_px;
    eye_ += move;
    target_ += move;
}

CameraDesc ExplorerCamera::desc() const {
    CameraDesc d = base_;
    d.eye = eye_;
    d.target = target_;
    d.up = up_;
    d.ortho_height = ortho_height_;
    d.orbit = OrbitPath{};
    return d;
}

CameraState ExplorerCamera::state(const Bounds& world_bounds, const glm::dvec3& origin, double aspect,
                                  const Bounds* depth_bounds) const {
    return make_camera(desc(), world_bounds, depth_bounds ? *depth_bounds : world_bounds, origin, aspect);
}

std::string ExplorerCamera::scene_snippet() const {
    // ordered_json keeps the scene file's key order; nlohmann prints doubles
    // in the shortest form that parses back to the same value.
    nlohmann::ordered_json j;
    j["projection"] = to_name(base_.projection);
    j["eye"] = vec_json(eye_);
    j["target"] = vec_json(target_);
    j["up"] = vec_json(up_);
    j["fov_y_deg"] = base_.fov_y_deg;
    j["ortho_height"] = ortho_height_;
    j["near"] = base_.near_plane;
    j["far"] = base_.far_plane;
    return "\"camera\": " + j.dump();
}

}  // namespace ptvk::app
