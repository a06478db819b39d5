// Camera: view and projection matrices in double, in the RECENTRED frame
// (world minus the mesh centre), so float precision is spent on the mesh
// and not on its offset from the origin.
#pragma once

#include "mesh/TetMesh.hpp"
#include "scene/Scene.hpp"

#include <glm/mat4x4.hpp>

namespace ptvk {

struct CameraState {
    glm::dmat4 view{1.0};   // recentred world -> eye (rigid)
    glm::dmat4 proj{1.0};   // eye -> Vulkan clip (y down, depth 0..1)
    glm::dvec3 eye{0.0};    // eye position in the recentred frame
    glm::dvec3 target{0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    bool ortho = false;
    double near_plane = 0.01;
    double far_plane = 100.0;
};

// `origin` is the recentring origin (bounds.center()); `frame` selects a
// view on the orbit (0 when there is none).
CameraState make_camera(const CameraDesc& desc, const Bounds& world_bounds, const glm::dvec3& origin, double aspect,
                        std::uint32_t frame = 0);
// The same, with automatic clip planes that enclose `depth_bounds` (the
// mesh and any opaque context geometry) while the view still frames
// `world_bounds` (the mesh).
CameraState make_camera(const CameraDesc& desc, const Bounds& world_bounds, const Bounds& depth_bounds,
                        const glm::dvec3& origin, double aspect, std::uint32_t frame = 0);

}  // namespace ptvk
