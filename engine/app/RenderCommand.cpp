// `ptvk render SCENE.json [-o out.exr|out.png] [--frames N]`: renders with PT
// and writes the image and a JSON report beside it.
#include "app/Cli.hpp"
#include "core/TextReader.hpp"
#include "image/ImageIo.hpp"
#include "render/HalfFloatDrift.hpp"
#include "render/PtRenderer.hpp"
#include "render/Report.hpp"
#include "run/RenderSetup.hpp"
#include "scene/SceneNames.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <fstream>

namespace ptvk::app {

namespace {

// The time step frame f of n shows: the steps spread evenly from the first
// (frame 0) to the last (frame n-1), rounded to the nearest.
std::size_t time_series_step(std::uint32_t f, std::uint32_t n, std::size_t steps) {
    if (n < 2 || steps < 2) return 0;
    return static_cast<std::size_t>(std::llround(double(f) * double(steps - 1) / double(n - 1)));
}

std::filesystem::path series_frame_path(const std::filesystem::path& out, std::uint32_t f) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "_%04u", f);
    std::filesystem::path p = out;
    p.replace_filename(out.stem().string() + buf + out.extension().string());
    return p;
}

// Where the image and its report go: -o, else the scene's output, else
// ptvk_render.exr; the report beside the image unless the scene names one
// (and -o does not override the image).
struct OutputPaths {
    std::filesystem::path image, report;
};
OutputPaths output_paths(const CommonArgs& a, const Scene& scene) {
    OutputPaths p;
    p.image = !a.output.empty() ? std::filesystem::path(a.output)
              : !scene.output.image.empty() ? scene.output.image
                                            : std::filesystem::path("ptvk_render.exr");
    p.report = scene.output.report.empty() || !a.output.empty()
                   ? std::filesystem::path(p.image).replace_extension(".report.json")
                   : scene.output.report;
    return p;
}

// --frames, defaulting to one frame per time step of a series, else per
// keyframe of an animation, else 1.
Result<std::uint32_t> frame_count(const CommonArgs& a, const RenderSetup& setup) {
    const std::string default_frames = setup.steps_through_time() ? std::to_string(setup.source_info().times.size())
                                                                  : std::to_string(setup.default_frames());
    const auto frames_arg = parse_int(extra_value(a, "--frames", default_frames));
    if (!frames_arg || *frames_arg < 1 || *frames_arg > 100000)
        return Error{"--frames needs an integer from 1 to 100000, got '" + extra_value(a, "--frames") + "'"};
    return static_cast<std::uint32_t>(*frames_arg);
}

// What the frames leave for the image and the report.
struct Frames {
    std::uint32_t count = 1;
    nlohmann::json json = nlohmann::json::array();
    std::vector<float> series_pixels;  // a series' last frame (read_image consumes it)
    FrameStats last;
    CameraState last_cam;
    double baseline_sum = 0, draw_sum = 0;
};

// Frame f: renders it (and the raster baseline, when asked), and writes a
// series' image of its own.
Result<void> render_frame(RenderSetup& setup, std::uint32_t f, const std::filesystem::path& out, Frames& fr) {
    const Scene& scene = setup.scene();
    // A .pvd time series with no orbit and no animation: the frames step
    // through the time steps; the camera frames the first step loaded, so
    // it stays still while the data moves.
    const bool time_series = setup.steps_through_time();
    if (time_series && fr.count > 1) {
        const std::size_t step = time_series_step(f, fr.count, setup.source_info().times.size());
        if (step != setup.source_info().time_index) PTVK_CHECK_OK(setup.load_time_step(step));
    }
    PtRenderer& renderer = setup.renderer();
    const CameraState cam = setup.frame_camera(f, fr.count);
    // Every step of a series is a picture of its own: no moving-camera shortcuts.
    renderer.set_moving(!time_series && fr.count > 1 && f + 1 < fr.count);
    fr.last_cam = cam;
    PTVK_TRY(fr.last, renderer.render(cam));
    auto fj = frame_json(fr.last, setup.mesh().tet_count());
    if (time_series) {
        fj["time_step"] = setup.source_info().time_index;
        fj["time"] = setup.source_info().times[setup.source_info().time_index];
    }
    const glm::dvec3 eye = cam.eye + setup.origin(), at = cam.target + setup.origin();
    fj["camera"] = {{"eye", {eye.x, eye.y, eye.z}}, {"target", {at.x, at.y, at.z}}};
    if (scene.render.raster_baseline) {
        // The same triangles with trivial shaders, then the frame again so
        // the image written is the PT one.
        PTVK_TRY(double base_ms, renderer.render_raster_baseline());
        fj["ms"]["raster_baseline_draw_submit"] = base_ms;
        if (f > 0 || fr.count == 1) {
            fr.baseline_sum += base_ms;
            fr.draw_sum += fr.last.draw_submit_ms;
        }
        PTVK_TRY(fr.last, renderer.render(cam));
    }
    if (time_series && fr.count > 1) {
        // One image per frame beside `out`: out_0000.png, out_0001.png, ...
        const std::filesystem::path frame_out = series_frame_path(out, f);
        PTVK_TRY(fr.series_pixels, renderer.read_image());
        PTVK_CHECK_OK(write_image(frame_out, RgbaImage{scene.image.width, scene.image.height, fr.series_pixels},
                                  scene.image.background));
        fj["image"] = frame_out.string();
    }
    fr.json.push_back(fj);
    return success();
}

nlohmann::json report_json(RenderSetup& setup, const OutputPaths& paths, const Frames& fr,
                           const std::optional<HalfFloatDrift>& drift) {
    const Scene& scene = setup.scene();
    const TetMesh& mesh = setup.mesh();
    nlohmann::json j;
    j["scene"] = scene.path.string();
    j["image"] = paths.image.string();
    j["device"] = device_json(setup.device());
    j["mesh"] = {{"source", scene.mesh.describe()},
                 {"vertices", mesh.vertex_count()},
                 {"tets", mesh.tet_count()},
                 {"dropped_non_finite_tets", mesh.dropped_non_finite_tets}};
    j["size"] = {scene.image.width, scene.image.height};
    j["colouring"] = colouring_name(scene.render.colouring);
    j["framebuffer"] = to_name(scene.render.framebuffer);
    if (drift) {
        j["half_float_drift"] = {{"depth_complexity", drift->depth_complexity},
                                 {"layer_alpha", drift->layer_alpha},
                                 {"predicted", drift->predicted},
                                 {"warn_above", kHalfFloatWarnAt}};
        if (drift->warn) j["warnings"].push_back(drift->message);
    }
    j["frames"] = fr.json;
    j["last_frame"] = frame_json(fr.last, mesh.tet_count());
    j["memory"] = memory_json(setup.device(), mesh.tet_count());
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& p : setup.renderer().passes())
        passes.push_back({{"name", p.name}, {"reads", p.reads}, {"writes", p.writes}});
    j["passes"] = passes;
    j["validation_messages"] = setup.device().message_count();
    return j;
}

void print_summary(RenderSetup& setup, const OutputPaths& paths, const Frames& fr, double bytes_per_tet) {
    const vk::Device& device = setup.device();
    const std::size_t tets = setup.mesh().tet_count();
    const FrameStats& last = fr.last;
    std::printf("device: %s (%s)\n", device.info().name.c_str(), device.info().driver_info.c_str());
    std::printf("mesh: %zu tets, %u visible, %u discarded, %u transparent, %u near-plane; %s draw\n", tets,
                last.visible, last.per_class[0], last.per_class[6], last.per_class[5], last.draw_path.c_str());
    std::printf("frame: %.2f ms (classify %.2f, sort %.2f, draw %.2f) = %.2f M tets/s\n", last.total_ms,
                last.classify_submit_ms, last.sort_ms, last.draw_ms, double(tets) / (last.total_ms * 1e3));
    std::printf("device bytes per tet: %.1f\n", bytes_per_tet);
    if (setup.scene().render.raster_baseline)
        std::printf("raster-only baseline: %.2f ms per draw vs PT draw %.2f ms (%.2fx), first frame excluded\n",
                    fr.baseline_sum / std::max(1u, fr.count - 1), fr.draw_sum / std::max(1u, fr.count - 1),
                    fr.draw_sum / std::max(fr.baseline_sum, 1e-9));
    std::printf("wrote %s and %s\n", paths.image.string().c_str(), paths.report.string().c_str());
}

Result<int> run_render(const CommonArgs& a) {
    SceneLoadOptions scene_opts = scene_options(a);
    if (extra_flag(a, "--baseline")) scene_opts.overrides.push_back("render.raster_baseline=true");
    // Scene, mesh, glTF context, device and renderer: the same setup the
    // Python module uses (engine/run/RenderSetup.hpp).
    PTVK_TRY(auto setup, RenderSetup::load(a.positional[0], scene_opts, device_options(a)));
    const Scene& scene = setup->scene();
    const OutputPaths paths = output_paths(a, scene);
    Frames fr;
    PTVK_TRY(fr.count, frame_count(a, *setup));
    for (std::uint32_t f = 0; f < fr.count; ++f) PTVK_CHECK_OK(render_frame(*setup, f, paths.image, fr));
    // read_image consumes the frame, so a series keeps its last one.
    std::vector<float> pixels = std::move(fr.series_pixels);
    if (pixels.empty()) {
        PTVK_TRY(pixels, setup->renderer().read_image());
    }
    // RGBA16F is never silently wrong: predict its drift from this frame's
    // depth complexity and per-layer alpha (render/HalfFloatDrift.hpp).
    std::optional<HalfFloatDrift> drift;
    if (scene.render.framebuffer == FramebufferFormat::Rgba16f) {
        const TetMesh& mesh = setup->mesh();
        PTVK_TRY(auto cls, setup->renderer().read_classification());
        drift = predict_half_float_drift(mesh, scene, fr.last_cam, setup->origin(), cls, pixels);
        if (drift->warn) std::fprintf(stderr, "ptvk render: warning: %s\n", drift->message.c_str());
    }
    PTVK_CHECK_OK(write_image(paths.image, RgbaImage{scene.image.width, scene.image.height, std::move(pixels)},
                              scene.image.background));
    const nlohmann::json j = report_json(*setup, paths, fr, drift);
    std::ofstream(paths.report) << j.dump(2) << "\n";
    if (!std::ofstream(paths.report, std::ios::app))
        return Error::in_file(paths.report.string(), "cannot write the report");
    if (!a.quiet) print_summary(*setup, paths, fr, j["memory"]["bytes_per_tet"].get<double>());
    PTVK_CHECK_OK(setup->check_validation());
    return 0;
}

}  // namespace

int cmd_render(int argc, char** argv) {
    return run_subcommand(
        "render", argc, argv, {"--frames"}, {"--baseline"}, 1,
        "usage: ptvk render SCENE.json [-o out.exr|out.png] [--frames N] [--baseline] [--set k=v] [--validate]\n",
        run_render);
}

int cmd_devices(int, char**) {
    auto list = vk::Device::list_devices();
    if (!list) {
        std::fprintf(stderr, "ptvk devices: %s\n", list.error().message.c_str());
        return 1;
    }
    for (const auto& l : *list) std::printf("%s\n", l.c_str());
    return 0;
}

}  // namespace ptvk::app
