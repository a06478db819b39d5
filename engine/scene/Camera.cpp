#include "scene/Camera.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace ptvk {

CameraState make_camera(const CameraDesc& d, const Bounds& b, const glm::dvec3& origin, double aspect,
                        std::uint32_t frame) {
    return make_camera(d, b, b, origin, aspect, frame);
}

CameraState make_camera(const CameraDesc& d, const Bounds& b, const Bounds& depth_bounds, const glm::dvec3& origin,
                        double aspect, std::uint32_t frame) {
    CameraState c;
    c.ortho = d.projection == Projection::Orthographic;
    const double radius = std::max(0.5 * b.diagonal(), 1e-300);
    const glm::dvec3 target = d.target.value_or(b.center()) - origin;
    glm::dvec3 eye;
    if (d.eye) {
        eye = *d.eye - origin;
    } else {
        glm::dvec3 dir = glm::length(d.direction) > 0 ? glm::normalize(d.direction) : glm::dvec3(0, 0, 1);
        eye = target + dir * (d.distance * 2.0 * radius);
    }
    if (d.orbit.frames > 0 && frame > 0) {
        const double angle = glm::radians(d.orbit.degrees) * double(frame) / double(d.orbit.frames);
        const glm::dvec3 axis = glm::length(d.orbit.axis) > 0 ? glm::normalize(d.orbit.axis) : glm::dvec3(0, 1, 0);
        const glm::dmat4 rot = glm::rotate(glm::dmat4(1.0), angle, axis);
        eye = target + glm::dvec3(rot * glm::dvec4(eye - target, 0.0));
    }
    glm::dvec3 up = d.up;
    const glm::dvec3 fwd = target - eye;
    if (glm::length(glm::cross(fwd, up)) <= 1e-12 * glm::length(fwd) * glm::length(up)) up = glm::dvec3(1, 0, 0);
    c.eye = eye;
    c.target = target;
    c.up = up;
    c.view = glm::lookAt(eye, target, up);

    // Automatic clip planes enclose the bounding sphere; a camera inside the
    // mesh gets a near plane at 1e-4 of the radius.
    const double depth_radius = std::max(0.5 * depth_bounds.diagonal(), 1e-300);
    const double dist = glm::length(depth_bounds.center() - origin - eye);
    c.near_plane = d.near_plane > 0 ? d.near_plane : std::max(dist - 1.01 * depth_radius, 1e-4 * depth_radius);
    c.far_plane = d.far_plane > 0 ? d.far_plane : dist + 1.01 * depth_radius;
    if (c.far_plane <= c.near_plane) c.far_plane = c.near_plane * 2.0;
    if (c.ortho) {
        const double h = d.ortho_height > 0 ? d.ortho_height : 2.0 * radius * 1.05;
        const double w = h * aspect;
        // Orthographic boxes may start behind the eye: keep near >= 0 only for perspective.
        const double n = d.near_plane > 0 ? d.near_plane : dist - 1.01 * depth_radius;
        c.near_plane = n;
        c.proj = glm::ortho(-0.5 * w, 0.5 * w, -0.5 * h, 0.5 * h, n, c.far_plane);
    } else {
        c.proj = glm::perspective(glm::radians(d.fov_y_deg), aspect, c.near_plane, c.far_plane);
    }
    c.proj[1][1] *= -1.0;  // Vulkan clip space has y pointing down
    return c;
}

}  // namespace ptvk
