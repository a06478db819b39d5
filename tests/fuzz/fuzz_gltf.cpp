// libFuzzer target for parse_gltf (JSON and GLB, chosen by the magic): any
// input must give a scene or an error, never crash, hang or allocate
// without bound. With no base folder no file is ever opened. A loaded scene
// is also evaluated: every camera through every track at its key times.
#include "scene/GltfScene.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

// Keeps the evaluation below from being optimised away.
volatile double g_fuzz_gltf_sink = 0.0;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    auto r = ptvk::parse_gltf(bytes, binary ? "fuzz.glb" : "fuzz.gltf", {}, binary);
    if (!r.ok()) return 0;
    double sum = static_cast<double>(r->triangle_count());
    for (const ptvk::CameraTrack& t : r->camera_tracks) {
        const ptvk::GltfCamera& cam = r->cameras.at(t.camera);
        for (const double time : t.keyframe_times()) {
            const ptvk::CameraDesc d = ptvk::camera_desc_from_gltf(cam, t.world_at(time + 0.25));
            sum += d.eye->x + d.fov_y_deg;
        }
    }
    g_fuzz_gltf_sink = sum;
    return 0;
}
