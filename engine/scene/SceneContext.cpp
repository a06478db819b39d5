#include "scene/SceneContext.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace ptvk {

namespace {

// "'a', 'b'" for an error that lists what the file has, or "none".
std::string quoted_list(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + ("'" + n + "'");
    return out.empty() ? "none" : out;
}

Result<std::size_t> find_context_camera(const GltfScene& gltf, const ContextDesc& d, const std::string& where) {
    if (const std::optional<std::size_t> camera = gltf.find_camera(d.camera)) return *camera;
    std::vector<std::string> names;
    for (const auto& cam : gltf.cameras) names.push_back(cam.name);
    return Error{where + ".camera: " + d.gltf.string() + " has no camera named '" + d.camera + "' (it has: " +
                 quoted_list(names) + ")"};
}

// The track of `camera` with the animation's name (the last, if several).
Result<std::size_t> find_context_track(const GltfScene& gltf, const ContextDesc& d, std::size_t camera,
                                       const std::string& where) {
    std::optional<std::size_t> track;
    for (std::size_t i = 0; i < gltf.camera_tracks.size(); ++i)
        if (gltf.camera_tracks[i].camera == camera && gltf.camera_tracks[i].animation_name == d.animation) track = i;
    if (track) return *track;
    std::vector<std::string> names;
    for (const auto& t : gltf.camera_tracks)
        if (t.camera == camera) names.push_back(t.animation_name);
    return Error{where + ".animation: no animation named '" + d.animation + "' moves camera '" + d.camera + "' in " +
                 d.gltf.string() + " (animations of that camera: " + quoted_list(names) + ")"};
}

}  // namespace

Result<SceneContext> load_scene_context(const Scene& scene) {
    SceneContext c;
    if (!scene.context) return c;
    const ContextDesc& d = *scene.context;
    PTVK_TRY(GltfScene g, load_gltf(d.gltf.string()));
    c.gltf = std::move(g);
    const GltfScene& gltf = *c.gltf;
    const std::string where = (scene.path.empty() ? std::string("scene") : scene.path.string()) + ": $.context";
    if (!d.camera.empty()) {
        PTVK_TRY(c.camera, find_context_camera(gltf, d, where));
    }
    // The scene reader refuses an animation without a camera.
    if (!d.animation.empty()) {
        PTVK_TRY(c.track, find_context_track(gltf, d, *c.camera, where));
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
