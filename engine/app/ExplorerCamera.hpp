// ExplorerCamera: the explorer's orbit / zoom / pan controller, kept apart
// from the window library so it can be unit-tested.
//
// The state is an eye, a target and an up vector in WORLD coordinates, plus
// the scene camera's projection settings. Matrices always come from
// make_camera() on desc(), the same function `ptvk render` uses, and the
// printed scene snippet holds exactly desc(): a scene with that camera
// renders the same view, bit for bit, in `ptvk render`.
#pragma once

#include "mesh/TetMesh.hpp"
#include "scene/Camera.hpp"
#include "scene/Scene.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>

namespace ptvk::app {

class ExplorerCamera {
public:
    // Starts at frame 0 of the scene camera (its orbit, if any, is dropped:
    // the user drives the camera now). `origin`: the renderer's recentring
    // origin (PtRenderer::origin), the frame make_camera resolves it in.
    ExplorerCamera(const CameraDesc& scene_camera, const Bounds& world_bounds, const glm::dvec3& origin);

    // Turntable orbit about the target: `yaw` radians about the up vector,
    // then `pitch` radians raising the eye towards up. The angle between the
    // view offset and up stays within [1, 179] degrees, so the view never
    // flips over the pole.
    void orbit(double yaw, double pitch);
    // Multiplies the eye-target distance (perspective) or the view height
    // (orthographic) by `factor` (< 1 zooms in), within 1e-4 .. 1e4 of the
    // mesh's bounding radius.
    void zoom(double factor);
    // Moves eye and target together in the view plane so that the point at
    // the target's depth follows the cursor: dx, dy in pixels (x right, y
    // down) for a viewport `viewport_height` pixels high.
    void pan(double dx, double dy, std::uint32_t viewport_height);
    // Back to the scene camera.
    void reset();

    // The camera as a scene description: eye, target and up given, no orbit.
    CameraDesc desc() const;
    // make_camera(desc(), ...) in the renderer's recentred frame.
    // `depth_bounds`: what the automatic clip planes enclose when it is more
    // than the mesh (opaque context geometry).
    CameraState state(const Bounds& world_bounds, const glm::dvec3& origin, double aspect,
                      const Bounds* depth_bounds = nullptr) const;
    // `"camera": {...}` for a scene file, every field make_camera reads, in
    // world coordinates, with doubles printed so that they parse back to the
    // same values.
    std::string scene_snippet() const;

    const glm::dvec3& eye() const { return eye_; }
    const glm::dvec3& target() const { return target_; }
    const glm::dvec3& up() const { return up_; }
    double distance() const;
    // The orthographic view height in world units (the automatic one until
    // the first zoom).
    double ortho_height() const;

    bool operator==(const ExplorerCamera& o) const {
        return eye_ == o.eye_ && target_ == o.target_ && up_ == o.up_ && ortho_height_ == o.ortho_height_;
    }

private:
    CameraDesc base_;     // projection, fov, clip planes of the scene camera
    double radius_ = 1.0; // half the bounding-box diagonal (zoom limits, automatic ortho height)
    glm::dvec3 eye_{0.0}, target_{0.0}, up_{0.0, 1.0, 0.0};
    double ortho_height_ = 0.0;  // 0 = automatic, as in the scene file
    glm::dvec3 home_eye_{0.0}, home_target_{0.0}, home_up_{0.0, 1.0, 0.0};
    double home_ortho_height_ = 0.0;
};

}  // namespace ptvk::app
