#include "scene/SceneContext.hpp"

#include <algorithm>

namespace ptvk {

Result<SceneContext> load_scene_context(const Scene& scene) {
    SceneContext c;
    if (!scene.context) return c;
    const ContextDesc& d = *scene.context;
    PTVK_TRY(GltfScene g, load_gltf(d.gltf.string()));
    c.gltf = std::move(g);
    const GltfScene& gltf = *c.gltf;
    const std::string where = (scene.path.empty() ? std::string("scene") : scene.path.string()) + ": $.context";
    if (!d.camera.empty()) {
        c.camera = gltf.find_camera(d.camera);
        if (!c.camera) {
            std::string names;
            for (const auto& cam : gltf.cameras) names += (names.empty() ? "" : ", ") + ("'" + cam.name + "'");
            return Error{where + ".camera: " + d.gltf.string() + " has no camera named '" + d.camera +
                         "' (it has: " + (names.empty() ? "none" : names) + ")"};
        }
    }
    if (!d.animation.empty()) {
        for (std::size_t i = 0; i < gltf.camera_tracks.size(); ++i)
            if (gltf.camera_tracks[i].camera == *c.camera && gltf.camera_tracks[i].animation_name == d.animation)
                c.track = i;
        if (!c.track) {
            std::string names;
            for (const auto& t : gltf.camera_tracks)
                if (t.camera == *c.camera) names += (names.empty() ? "" : ", ") + ("'" + t.animation_name + "'");
            return Error{where + ".animation: no animation named '" + d.animation + "' moves camera '" + d.camera +
                         "' in " + d.gltf.string() + " (animations of that camera: " +
                         (names.empty() ? "none" : names) + ")"};
        }
    }
    c.geometry = d.geometry && !gltf.meshes.empty();
    return c;
}

std::uint32_t SceneContext::keyframes() const {
    if (!track) return 0;
    return static_cast<std::uint32_t>(gltf->camera_tracks[*track].keyframe_times().size());
}

CameraDesc SceneContext::camera_for_frame(const CameraDesc& scene_camera, std::uint32_t f, std::uint32_t n) const {
    if (!camera) return scene_camera;
    const GltfCamera& cam = gltf->cameras[*camera];
    if (!track) return camera_desc_from_gltf(cam, cam.world);
    const CameraTrack& t = gltf->camera_tracks[*track];
    const std::vector<double> times = t.keyframe_times();
    double time = times.empty() ? 0.0 : times.front();
    if (n == times.size()) {
        time = times[std::min<std::size_t>(f, times.size() - 1)];  // one frame per keyframe
    } else if (times.size() > 1 && n > 1) {
        // Otherwise evenly spaced over the animation, interpolated.
        time = times.front() + (times.back() - times.front()) * double(std::min(f, n - 1)) / double(n - 1);
    }
    return camera_desc_from_gltf(cam, t.world_at(time));
}

Bounds SceneContext::depth_bounds(const Bounds& mesh_bounds) const {
    if (!geometry) return mesh_bounds;
    Bounds b = mesh_bounds;
    b.min = glm::min(b.min, gltf->bounds.min);
    b.max = glm::max(b.max, gltf->bounds.max);
    return b;
}

}  // namespace ptvk
