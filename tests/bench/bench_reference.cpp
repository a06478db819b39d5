// Speed of the exact CPU reference (engine/reference) on a scene: rays per
// second on one thread and on every hardware thread. Plain main(): prints a
// table, asserts nothing about time (the unit tests check the images).
//
// Built with the project as build/tests/ptvk_bench_reference (use the Release
// tree for figures). Run:
//   build/tests/ptvk_bench_reference [SCENE.json=scenes/default.json] [SIZE=128] [repeats=3]
// The scene's mesh, transfer function and own camera (frame 0; a glTF
// context is not loaded) are used; its image size is replaced by SIZE x SIZE.
#include "reference/ReferenceRenderer.hpp"
#include "scene/Camera.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "ptvk_bench_reference: %s\n", message.c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string scene_path = argc > 1 ? argv[1] : PTVK_SOURCE_DIR "/scenes/default.json";
    const int size = argc > 2 ? std::atoi(argv[2]) : 128;
    const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
    if (size < 1 || size > 8192) return fail("SIZE must be an integer from 1 to 8192");
    auto scene = ptvk::load_scene(scene_path);
    if (!scene) return fail(scene.error().message);
    auto mesh = ptvk::load_render_mesh(*scene);
    if (!mesh) return fail(mesh.error().message);
    const ptvk::TransferFunction tf = scene->tf.resolved_for(mesh->scalar_range());
    const glm::dvec3 origin = mesh->bounds().center();
    const ptvk::CameraState cam = ptvk::make_camera(scene->camera, mesh->bounds(), origin, 1.0);

    std::printf("%s: %zu tets, %dx%d, best of %d runs\n", scene_path.c_str(), mesh->tet_count(), size, size, repeats);
    std::printf("%-8s %10s %12s\n", "threads", "ms", "Kray/s");
    for (const unsigned threads : {1u, std::max(1u, std::thread::hardware_concurrency())}) {
        ptvk::ReferenceOptions opt;
        opt.width = opt.height = static_cast<std::uint32_t>(size);
        opt.threads = threads;
        opt.progress = false;
        double best = 1e300;
        for (int r = 0; r < repeats; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            auto img = ptvk::render_reference(*mesh, tf, cam, origin, opt);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            if (!img) return fail(img.error().message);
            best = std::min(best, ms);
        }
        std::printf("%-8u %10.1f %12.1f\n", threads, best, double(size) * size / best);
    }
    return 0;
}
