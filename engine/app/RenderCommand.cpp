// `ptvk render SCENE.json [-o out.exr|out.png] [--frames N]`: renders with PT
// and writes the image and a JSON report beside it.
#include "app/Cli.hpp"
#include "core/TextReader.hpp"
#include "image/ImageIo.hpp"
#include "render/HalfFloatDrift.hpp"
#include "render/PtRenderer.hpp"
#include "render/Report.hpp"
#include "run/RenderSetup.hpp"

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

Result<int> run_render(const CommonArgs& a) {
    SceneLoadOptions scene_opts = scene_options(a);
    if (extra_flag(a, "--baseline")) scene_opts.overrides.push_back("render.raster_baseline=true");
    // Scene, mesh, glTF context, device and renderer: the same setup the
    // Python module uses (engine/run/RenderSetup.hpp).
    PTVK_TRY(auto setup, RenderSetup::load(a.positional[0], scene_opts, device_options(a)));
    const Scene& scene = setup->scene();
    vk::Device* device = &setup->device();
    std::filesystem::path out = !a.output.empty() ? std::filesystem::path(a.output)
                                : !scene.output.image.empty() ? scene.output.image
                                                              : std::filesystem::path("ptvk_render.exr");
    std::filesystem::path report = scene.output.report.empty() || !a.output.empty()
                                       ? std::filesystem::path(out).replace_extension(".report.json")
                                       : scene.output.report;
    // A .pvd time series with no orbit and no animation: the frames step
    // through the time steps (one per step unless --frames says otherwise);
    // the camera frames the first step loaded, so it stays still while the
    // data moves.
    const bool time_series = setup->steps_through_time();
    const std::size_t steps = setup->source_info().times.size();
    // An animation gives one frame per keyframe unless --frames says otherwise.
    const std::string default_frames = time_series ? std::to_string(steps) : std::to_string(setup->default_frames());
    const auto frames_arg = parse_int(extra_value(a, "--frames", default_frames));
    if (!frames_arg || *frames_arg < 1 || *frames_arg > 100000)
        return Error{"--frames needs an integer from 1 to 100000, got '" + extra_value(a, "--frames") + "'"};
    const auto frames = static_cast<std::uint32_t>(*frames_arg);
    nlohmann::json frames_json = nlohmann::json::array();
    std::vector<float> series_pixels;
    FrameStats last;
    CameraState last_cam;
    double baseline_sum = 0, draw_sum = 0;
    for (std::uint32_t f = 0; f < frames; ++f) {
        if (time_series && frames > 1) {
            const std::size_t step = time_series_step(f, frames, steps);
            if (step != setup->source_info().time_index) PTVK_CHECK_OK(setup->load_time_step(step));
        }
        PtRenderer* renderer = &setup->renderer();
        const TetMesh& mesh = setup->mesh();
        const CameraState cam = setup->frame_camera(f, frames);
        // Every step of a series is a picture of its own: no moving-camera shortcuts.
        renderer->set_moving(!time_series && frames > 1 && f + 1 < frames);
        last_cam = cam;
        PTVK_TRY(last, renderer->render(cam));
        auto fj = frame_json(last, mesh.tet_count());
        if (time_series) {
            fj["time_step"] = setup->source_info().time_index;
            fj["time"] = setup->source_info().times[setup->source_info().time_index];
        }
        const glm::dvec3 eye = cam.eye + renderer->origin(), at = cam.target + renderer->origin();
        fj["camera"] = {{"eye", {eye.x, eye.y, eye.z}}, {"target", {at.x, at.y, at.z}}};
        if (scene.render.raster_baseline) {
            // The same triangles with trivial shaders, then the frame again so
            // the image written is the PT one.
            PTVK_TRY(double base_ms, renderer->render_raster_baseline());
            fj["ms"]["raster_baseline_draw_submit"] = base_ms;
            if (f > 0 || frames == 1) {
                baseline_sum += base_ms;
                draw_sum += last.draw_submit_ms;
            }
            PTVK_TRY(last, renderer->render(cam));
        }
        if (time_series && frames > 1) {
            // One image per frame beside `out`: out_0000.png, out_0001.png, ...
            const std::filesystem::path frame_out = series_frame_path(out, f);
            PTVK_TRY(series_pixels, renderer->read_image());
            PTVK_CHECK_OK(write_image(frame_out, RgbaImage{scene.image.width, scene.image.height, series_pixels},
                                      scene.image.background));
            fj["image"] = frame_out.string();
        }
        frames_json.push_back(fj);
    }
    // read_image consumes the frame, so a series keeps its last one.
    PtRenderer* renderer = &setup->renderer();
    const TetMesh& mesh = setup->mesh();
    std::vector<float> pixels = std::move(series_pixels);
    if (pixels.empty()) {
        PTVK_TRY(pixels, renderer->read_image());
    }
    // RGBA16F is never silently wrong: predict its drift from this frame's
    // depth complexity and per-layer alpha (render/HalfFloatDrift.hpp).
    std::optional<HalfFloatDrift> drift;
    if (scene.render.framebuffer == FramebufferFormat::Rgba16f) {
        PTVK_TRY(auto cls, renderer->read_classification());
        drift = predict_half_float_drift(mesh, scene.tf.resolved_for(mesh.scalar_range()), last_cam, renderer->origin(),
                                         scene.image.width, scene.image.height, cls, pixels);
        if (drift->warn) std::fprintf(stderr, "ptvk render: warning: %s\n", drift->message.c_str());
    }
    RgbaImage img{scene.image.width, scene.image.height, std::move(pixels)};
    PTVK_CHECK_OK(write_image(out, img, scene.image.background));

    nlohmann::json j;
    j["scene"] = scene.path.string();
    j["image"] = out.string();
    j["device"] = device_json(*device);
    j["mesh"] = {{"source", scene.mesh.describe()},
                 {"vertices", mesh.vertex_count()},
                 {"tets", mesh.tet_count()},
                 {"dropped_non_finite_tets", mesh.dropped_non_finite_tets}};
    j["size"] = {scene.image.width, scene.image.height};
    j["colouring"] = colouring_name(scene.render.colouring);
    j["framebuffer"] = scene.render.framebuffer == FramebufferFormat::Rgba32f ? "rgba32f" : "rgba16f";
    if (drift) {
        j["half_float_drift"] = {{"depth_complexity", drift->depth_complexity},
                                 {"layer_alpha", drift->layer_alpha},
                                 {"predicted", drift->predicted},
                                 {"warn_above", kHalfFloatWarnAt}};
        if (drift->warn) j["warnings"].push_back(drift->message);
    }
    j["frames"] = frames_json;
    j["last_frame"] = frame_json(last, mesh.tet_count());
    j["memory"] = memory_json(*device, mesh.tet_count());
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& p : renderer->passes()) passes.push_back({{"name", p.name}, {"reads", p.reads}, {"writes", p.writes}});
    j["passes"] = passes;
    j["validation_messages"] = device->message_count();
    std::ofstream(report) << j.dump(2) << "\n";
    if (!std::ofstream(report, std::ios::app)) return Error::in_file(report.string(), "cannot write the report");

    if (!a.quiet) {
        std::printf("device: %s (%s)\n", device->info().name.c_str(), device->info().driver_info.c_str());
        std::printf("mesh: %zu tets, %u visible, %u discarded, %u transparent, %u near-plane; %s draw\n",
                    mesh.tet_count(), last.visible, last.per_class[0], last.per_class[6], last.per_class[5],
                    last.draw_path.c_str());
        std::printf("frame: %.2f ms (classify %.2f, sort %.2f, draw %.2f) = %.2f M tets/s\n", last.total_ms,
                    last.classify_submit_ms, last.sort_ms, last.draw_ms, double(mesh.tet_count()) / (last.total_ms * 1e3));
        std::printf("device bytes per tet: %.1f\n", j["memory"]["bytes_per_tet"].get<double>());
        if (scene.render.raster_baseline)
            std::printf("raster-only baseline: %.2f ms per draw vs PT draw %.2f ms (%.2fx), first frame excluded\n",
                        baseline_sum / std::max(1u, frames - 1), draw_sum / std::max(1u, frames - 1),
                        draw_sum / std::max(baseline_sum, 1e-9));
        std::printf("wrote %s and %s\n", out.string().c_str(), report.string().c_str());
    }
    if (device->validation_enabled() && device->message_count() > 0)
        return Error{std::to_string(device->message_count()) + " Vulkan validation message(s); failing the run"};
    return 0;
}

}  // namespace

int cmd_render(int argc, char** argv) {
    return run_subcommand(
        "render", argc, argv, {"--frames"}, {"--baseline"}, true,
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
