// SceneContext: what a scene's "context" (a glTF file) adds at run time:
// the loaded glTF, the glTF camera the scene looks through, and the
// animation that moves it. Without a "context" key nothing is loaded.
#pragma once

#include "core/Result.hpp"
#include "scene/GltfScene.hpp"
#include "scene/Scene.hpp"

#include <optional>

namespace ptvk {

struct SceneContext {
    std::optional<GltfScene> gltf;
    std::optional<std::size_t> camera;  // index into gltf->cameras
    std::optional<std::size_t> track;   // index into gltf->camera_tracks
    bool geometry = false;              // opaque meshes to draw (geometry on, and the file has some)

    // The opaque meshes, or null when the scene draws none.
    const GltfScene* opaque() const { return geometry ? &*gltf : nullptr; }
    // Keyframes of the animation (0 without one): its frame count when the
    // user does not ask for another.
    std::uint32_t keyframes() const;
    // The camera of frame f of n: with an animation, keyframe f when n is
    // the keyframe count, else n evenly spaced times over its range
    // (interpolated); else the glTF camera at rest; else `scene_camera`.
    CameraDesc camera_for_frame(const CameraDesc& scene_camera, std::uint32_t f, std::uint32_t n) const;
    // What the automatic clip planes must enclose: the mesh and the opaque
    // geometry.
    Bounds depth_bounds(const Bounds& mesh_bounds) const;
};

// Loads scene.context's glTF and resolves its camera and animation by name;
// an unknown name is an error that lists the ones the file has.
Result<SceneContext> load_scene_context(const Scene& scene);

}  // namespace ptvk
