// Frames that do not grow the heap: lavapipe (Mesa 22.3) inlines the
// uniforms that are a shader branch condition's only inputs, and compiles
// such a shader again each time its descriptors are bound, every frame,
// keeping every copy (shaders/pt_frame.glsl, frame_is_ortho). The
// classification's depth choice between its two projections was such a
// branch (on Spx at 64²: 1.1 MB and 2.5 ms a frame, 93 ms with Mesa's disk
// cache off). Each case below renders frames of an orbit in one of the
// pass configurations (each draw, colouring and projection; the opaque
// context; the near-plane path; the raster baseline; the device sort) and
// checks that the heap in use grows by less than 4 MiB over 20 frames.
#include "VkTestSupport.hpp"

#include "mesh/Generators.hpp"
#include "pt/Sorter.hpp"

#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ptvk::test {
namespace {

// Bytes in use in the C heap (small blocks and mmapped ones).
double heap_in_use() {
    const struct mallinfo2 mi = mallinfo2();
    return double(mi.uordblks) + double(mi.hblkhd);
}

TetMesh small_grid() {
    GridGenerator g;
    g.cells = {5, 5, 5};
    g.field = GeneratorField::Blobs;
    return generate_grid(g);
}

// What a measured frame ran: its stats, its camera, and whether the
// renderer has an opaque context pass.
struct FrameRan {
    const FrameStats& stats;
    const CameraState& cam;
    bool context;
};

struct HeapCase {
    std::string name;
    std::function<void(Scene&)> configure;
    bool raster_baseline = false;
    // What one measured frame at least must show for the case to test
    // what it names.
    std::function<bool(const FrameRan&)> ran;
};

void orthographic(Scene& s) { s.camera.projection = Projection::Orthographic; }

std::vector<HeapCase> heap_cases() {
    return {
        {"silhouette, pre-integrated, perspective", [](Scene&) {}, false,
         [](const FrameRan& r) { return r.stats.draw_path == "silhouette" && !r.cam.ortho; }},
        {"silhouette, average, orthographic",
         [](Scene& s) {
             s.render.colouring = Colouring::Average;
             orthographic(s);
         },
         false, [](const FrameRan& r) { return r.stats.draw_path == "silhouette" && r.cam.ortho; }},
        {"indexed, pre-integrated, orthographic",
         [](Scene& s) {
             s.render.draw = DrawPath::Indexed;
             orthographic(s);
         },
         false, [](const FrameRan& r) { return r.stats.draw_path == "indexed" && r.cam.ortho; }},
        {"pull, average, perspective",
         [](Scene& s) {
             s.render.draw = DrawPath::Pull;
             s.render.colouring = Colouring::Average;
         },
         false, [](const FrameRan& r) { return r.stats.draw_path == "pull" && !r.cam.ortho; }},
        {"device radix sort", [](Scene& s) { s.render.sort = std::string(kGpuRadixSpec); }, false,
         [](const FrameRan& r) { return r.stats.sorter == kGpuRadixSpec; }},
        {"opaque context, orthographic",
         [](Scene& s) {
             ContextDesc c;
             c.gltf = std::filesystem::path(PTVK_TEST_DATA) / "gltf" / "quad_half.gltf";
             s.context = c;
             orthographic(s);
         },
         false, [](const FrameRan& r) { return r.context && r.cam.ortho; }},
        {"near-plane path (eye inside the mesh)",
         [](Scene& s) {
             s.camera.eye = glm::dvec3(0.1, 0.05, 0.2);
             s.camera.target = glm::dvec3(0.0, 0.0, -1.0);
             s.camera.fov_y_deg = 60.0;
         },
         false, [](const FrameRan& r) { return r.stats.per_class[5] > 0; }},
        {"raster baseline", [](Scene& s) { s.render.raster_baseline = true; }, true,
         [](const FrameRan& r) { return r.stats.visible > 0; }},
    };
}

// 20 frames after 4: the heap may not grow by 4 MiB. The leak this catches
// kept a compiled shader a frame per branching shader: the old shaders grew
// the heap by 26 to 61 MB over these frames in every case, the old fan
// shaders alone by 26 and 32 MB in the near-plane and baseline cases. The
// heap in use moves by up to 0.7 MB between frames without a leak (what
// lavapipe holds when a frame ends); freed blocks an allocator keeps do
// not count (mallinfo2's bytes in use). The inlining is lavapipe's: on
// another device the test has nothing to find.
TEST_F(VkTest, PassesCompileOncePerPipeline) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer replaces the heap that mallinfo2 reports";
#endif
    if (device->info().type != "cpu") GTEST_SKIP() << "the uniform inlining checked here is lavapipe's";
    const TetMesh mesh = small_grid();
    for (const HeapCase& c : heap_cases()) {
        Scene s = basic_scene(32, 32, Colouring::Preintegrated);
        s.render.psi_size = 64;
        s.camera.orbit.frames = 24;
        s.camera.orbit.degrees = 90.0;
        c.configure(s);
        auto setup = RenderSetup::create_on(*device, s, mesh);
        ASSERT_TRUE(setup.ok()) << c.name << ": " << setup.error().message;
        PtRenderer& renderer = (*setup)->renderer();
        const auto& passes = renderer.passes();
        const bool context = std::any_of(passes.begin(), passes.end(),
                                         [](const PassInfo& p) { return p.name == "opaque_context"; });
        bool ran = false;
        const auto frame = [&](std::uint32_t f) -> Result<void> {
            const CameraState cam = (*setup)->frame_camera(f, 24);
            PTVK_TRY(FrameStats st, renderer.render(cam));
            if (c.raster_baseline) {
                PTVK_TRY(double ms, renderer.render_raster_baseline());
                (void)ms;
            }
            if (f >= 4) ran = ran || c.ran(FrameRan{st, cam, context});
            return success();
        };
        for (std::uint32_t f = 0; f < 4; ++f) ASSERT_TRUE(frame(f).ok()) << c.name;
        const double before = heap_in_use();
        for (std::uint32_t f = 4; f < 24; ++f) {
            const Result<void> r = frame(f);
            ASSERT_TRUE(r.ok()) << c.name << ": " << r.error().message;
        }
        const double grown = heap_in_use() - before;
        EXPECT_TRUE(ran) << c.name << ": the measured frames did not run what the case names";
        EXPECT_LT(grown, 4.0 * 1024.0 * 1024.0) << c.name << ": the heap grew by " << grown / 1e6
                                                << " MB over 20 frames";
        std::printf("%s: heap %+.3f MB over 20 frames\n", c.name.c_str(), grown / 1e6);
    }
}

}  // namespace
}  // namespace ptvk::test
