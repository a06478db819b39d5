// `ptvk bench SCENE.json`: the sweep named by the scene's "bench" object.
// Every configuration and view records the time per stage (GPU timestamps
// for draws, the CPU clock around submissions and CPU work), ms per frame,
// tets/s, device bytes per tet and every metric against the exact
// reference, and writes results.json, results.csv and a Markdown table.
#include "app/Cli.hpp"
#include "image/ImageIo.hpp"
#include "metrics/ImageMetrics.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "render/PtRenderer.hpp"
#include "render/Report.hpp"
#include "scene/Camera.hpp"
#include "scene/SceneContext.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>

#ifndef PTVK_SOURCE_DIR
#define PTVK_SOURCE_DIR "."
#endif

namespace ptvk::app {

namespace fs = std::filesystem;
using nlohmann::json;

Result<RgbaImage> cached_reference(const TetMesh& mesh, const Scene& scene, const CameraState& cam,
                                   const glm::dvec3& origin, const ReferenceOptions& opt, bool* hit);

namespace {

std::string git_commit() {
    std::string out;
    if (FILE* p = popen("git -C \"" PTVK_SOURCE_DIR "\" rev-parse --short HEAD 2>/dev/null", "r")) {
        char buf[64];
        while (std::fgets(buf, sizeof buf, p)) out += buf;
        pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out.empty() ? "unknown" : out;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Config {
    std::string colouring, sort, framebuffer;
    std::uint32_t psi = 0, width = 0, height = 0;
    std::string label() const {
        std::string s = colouring + (colouring == "preintegrated" ? "/psi" + std::to_string(psi) : "") + " " + sort +
                        " " + framebuffer + " " + std::to_string(width) + "x" + std::to_string(height);
        return s;
    }
};

// The camera of view k of `views`: the frames of the glTF animation when
// the scene has one, else views on the scene's orbit (a full turn about its
// axis unless the scene gives an orbit of its own).
CameraState view_camera(const Scene& s, const SceneContext& context, const TetMesh& mesh, const glm::dvec3& origin,
                        std::uint32_t k, std::uint32_t views, double aspect) {
    if (context.camera)
        return make_camera(context.camera_for_frame(s.camera, k, views), mesh.bounds(),
                           context.depth_bounds(mesh.bounds()), origin, aspect);
    CameraDesc d = s.camera;
    if (d.orbit.frames == 0) d.orbit.degrees = 360.0;
    d.orbit.frames = views;
    return make_camera(d, mesh.bounds(), context.depth_bounds(mesh.bounds()), origin, aspect, k);
}

Result<int> run_bench(const CommonArgs& a) {
    PTVK_TRY(Scene scene, load_scene(a.positional[0], scene_options(a)));
    if (!scene.bench) return Error{a.positional[0] + ": $.bench is missing; it names the sweep ptvk bench runs"};
    PTVK_TRY(TetMesh mesh, load_render_mesh(scene));
    PTVK_TRY(const SceneContext context, load_scene_context(scene));
    // An animated glTF camera replaces the orbit: one view per keyframe.
    BenchDesc b = *scene.bench;
    if (context.keyframes() > 0) b.views = context.keyframes();
    PTVK_TRY(auto device, vk::Device::create(device_options(a)));
    const fs::path out_dir = !a.output.empty() ? fs::path(a.output)
                             : !b.output.empty() ? b.output
                                                 : fs::path("bench_" + fs::path(a.positional[0]).stem().string());
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) return Error::in_file(out_dir.string(), "cannot create the output folder: " + ec.message());

    std::vector<Config> configs;
    for (const auto& c : b.colouring)
        for (std::uint32_t psi : c == "preintegrated" ? b.psi_size : std::vector<std::uint32_t>{0})
            for (const auto& so : b.sort)
                for (const auto& fb : b.framebuffer)
                    for (const auto& sz : b.size) configs.push_back({c, so, fb, psi, sz[0], sz[1]});
    const glm::dvec3 origin = mesh.bounds().center();
    const std::size_t total_runs = configs.size() * b.views + (b.raster_baseline ? b.size.size() * b.views : 0);
    std::size_t run = 0;
    auto progress = [&](const std::string& what) {
        ++run;
        if (!a.quiet) std::fprintf(stderr, "[%zu/%zu] %s\n", run, total_runs, what.c_str());
    };

    // One reference per (size, view), computed once and cached on disk.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<RgbaImage>> refs;
    for (const auto& sz : b.size) {
        auto& list = refs[{sz[0], sz[1]}];
        for (std::uint32_t v = 0; v < b.views; ++v) {
            Scene s = scene;
            s.image.width = sz[0];
            s.image.height = sz[1];
            const CameraState cam = view_camera(s, context, mesh, origin, v, b.views, double(sz[0]) / sz[1]);
            ReferenceOptions opt;
            opt.width = sz[0];
            opt.height = sz[1];
            opt.supersample = b.reference_supersample;
            opt.opaque = context.opaque();
            opt.progress = !a.quiet;
            PTVK_TRY(RgbaImage ref, cached_reference(mesh, s, cam, origin, opt, nullptr));
            list.push_back(std::move(ref));
        }
    }

    json rows = json::array();
    auto metrics_json = [](const ImageMetrics& m) {
        auto fin = [](double x) { return std::isfinite(x) ? json(x) : json(x > 0 ? "inf" : "-inf"); };
        return json{{"rmse", fin(m.rmse)}, {"psnr", fin(m.psnr)}, {"max_abs", fin(m.max_abs)},
                    {"mean_abs", fin(m.mean_abs)}, {"frac_above_1_255", m.frac_above_1_255}, {"nonfinite", m.nonfinite}};
    };
    for (const Config& c : configs) {
        Scene s = scene;
        s.render.colouring = c.colouring == "average" ? Colouring::Average : Colouring::Preintegrated;
        if (c.psi) s.render.psi_size = c.psi;
        s.render.sort = c.sort;
        s.render.framebuffer = c.framebuffer == "rgba32f" ? FramebufferFormat::Rgba32f : FramebufferFormat::Rgba16f;
        s.image.width = c.width;
        s.image.height = c.height;
        PTVK_TRY(auto renderer, PtRenderer::create(*device, mesh, s, context.opaque()));
        const double bytes_per_tet = memory_json(*device, mesh.tet_count())["bytes_per_tet"].get<double>();
        for (std::uint32_t v = 0; v < b.views; ++v) {
            progress(c.label() + ", view " + std::to_string(v));
            const CameraState cam = view_camera(s, context, mesh, origin, v, b.views, double(c.width) / c.height);
            renderer->set_moving(false);
            for (std::uint32_t w = 0; w < b.warmup; ++w) PTVK_CHECK_OK(renderer->render(cam).error_or_ok());
            std::map<std::string, std::vector<double>> ms;
            FrameStats last;
            for (std::uint32_t k = 0; k < b.repeats; ++k) {
                PTVK_TRY(last, renderer->render(cam));
                const json f = frame_json(last, mesh.tet_count());
                for (auto it = f["ms"].begin(); it != f["ms"].end(); ++it) ms[it.key()].push_back(it.value().get<double>());
            }
            PTVK_TRY(std::vector<float> px, renderer->read_image());
            const RgbaImage img{c.width, c.height, std::move(px)};
            PTVK_TRY(MetricsPair m, compare_images(img, refs[{c.width, c.height}][v], scene.image.background));
            json stage = json::object();
            for (const auto& [k, vals] : ms) stage[k] = median(vals);
            const double total = stage["total"].get<double>();
            rows.push_back({{"config", c.label()},
                            {"colouring", c.colouring},
                            {"psi_size", c.psi},
                            {"sort", c.sort},
                            {"framebuffer", c.framebuffer},
                            {"width", c.width},
                            {"height", c.height},
                            {"view", v},
                            {"ms", stage},
                            {"tets_per_second", total > 0 ? double(mesh.tet_count()) / (total * 1e-3) : 0.0},
                            {"bytes_per_tet", bytes_per_tet},
                            {"visible", last.visible},
                            {"linear", metrics_json(m.linear)},
                            {"srgb", metrics_json(m.srgb)}});
        }
    }
    // The raster-only baseline: the same fan triangles with trivial shaders.
    if (b.raster_baseline) {
        for (const auto& sz : b.size) {
            Scene s = scene;
            s.render.raster_baseline = true;
            s.render.sort = b.sort.front();
            s.image.width = sz[0];
            s.image.height = sz[1];
            PTVK_TRY(auto renderer, PtRenderer::create(*device, mesh, s, context.opaque()));
            for (std::uint32_t v = 0; v < b.views; ++v) {
                progress("raster-only baseline " + std::to_string(sz[0]) + "x" + std::to_string(sz[1]) + ", view " +
                         std::to_string(v));
                const CameraState cam = view_camera(s, context, mesh, origin, v, b.views, double(sz[0]) / sz[1]);
                std::vector<double> draws;
                for (std::uint32_t k = 0; k < b.warmup + b.repeats; ++k) {
                    PTVK_CHECK_OK(renderer->render(cam).error_or_ok());
                    PTVK_TRY(double d, renderer->render_raster_baseline());
                    if (k >= b.warmup) draws.push_back(d);
                }
                const double ms = median(draws);
                rows.push_back({{"config", "raster-only baseline " + std::to_string(sz[0]) + "x" + std::to_string(sz[1])},
                                {"colouring", "baseline"},
                                {"sort", s.render.sort},
                                {"width", sz[0]},
                                {"height", sz[1]},
                                {"view", v},
                                {"ms", {{"draw_submit", ms}, {"total", ms}}},
                                {"tets_per_second", ms > 0 ? double(mesh.tet_count()) / (ms * 1e-3) : 0.0}});
            }
        }
    }

    const auto bounds = mesh.bounds();
    const DegeneracyReport deg = find_degenerate_tets(mesh);
    json results = {{"scene", scene.path.string()},
                    {"git_commit", git_commit()},
                    {"device", device_json(*device)},
                    {"mesh",
                     {{"source", scene.mesh.describe()},
                      {"vertices", mesh.vertex_count()},
                      {"tets", mesh.tet_count()},
                      {"degenerate", deg.total()},
                      {"bounds", {{bounds.min.x, bounds.min.y, bounds.min.z}, {bounds.max.x, bounds.max.y, bounds.max.z}}}}},
                    {"warmup", b.warmup},
                    {"repeats", b.repeats},
                    {"views", b.views},
                    {"reference", {{"supersample", b.reference_supersample}, {"method", "CPU ray integration in double, exact for the piecewise-linear TF"}}},
                    {"rows", rows},
                    {"validation_messages", device->message_count()}};
    std::ofstream(out_dir / "results.json") << results.dump(2) << "\n";

    // CSV: one row per configuration and view.
    std::ofstream csv(out_dir / "results.csv");
    csv << "config,colouring,psi_size,sort,framebuffer,width,height,view,ms_total,ms_classify,ms_sort,ms_draw_submit,"
           "tets_per_second,bytes_per_tet,rmse,psnr,max_abs,mean_abs,frac_above_1_255,srgb_rmse,srgb_psnr\n";
    auto num = [](const json& j, const char* k) -> std::string {
        if (!j.contains(k)) return "";
        const json& v = j.at(k);
        return v.is_number() ? std::to_string(v.get<double>()) : v.get<std::string>();
    };
    for (const auto& r : rows) {
        const json& m = r["ms"];
        const json lin = r.contains("linear") ? r["linear"] : json::object();
        const json srgb = r.contains("srgb") ? r["srgb"] : json::object();
        csv << '"' << r["config"].get<std::string>() << "\"," << r["colouring"].get<std::string>() << ','
            << (r.contains("psi_size") ? std::to_string(r["psi_size"].get<std::uint32_t>()) : "") << ','
            << r["sort"].get<std::string>() << ',' << (r.contains("framebuffer") ? r["framebuffer"].get<std::string>() : "")
            << ',' << r["width"] << ',' << r["height"] << ',' << r["view"] << ',' << num(m, "total") << ','
            << num(m, "classify_submit") << ',' << num(m, "sort") << ',' << num(m, "draw_submit") << ','
            << r["tets_per_second"].get<double>() << ',' << (r.contains("bytes_per_tet") ? num(r, "bytes_per_tet") : "")
            << ',' << num(lin, "rmse") << ',' << num(lin, "psnr") << ',' << num(lin, "max_abs") << ','
            << num(lin, "mean_abs") << ',' << num(lin, "frac_above_1_255") << ',' << num(srgb, "rmse") << ','
            << num(srgb, "psnr") << '\n';
    }
    csv.close();

    // Markdown: one line per configuration, averaged over the views.
    std::map<std::string, std::vector<const json*>> by_config;
    std::vector<std::string> order;
    for (const auto& r : rows) {
        const std::string k = r["config"].get<std::string>();
        if (!by_config.count(k)) order.push_back(k);
        by_config[k].push_back(&r);
    }
    std::string md = "| configuration | ms/frame | classify | sort | draw | M tets/s | B/tet | RMSE | PSNR dB | max abs | >1/255 |\n"
                     "|---|---|---|---|---|---|---|---|---|---|---|\n";  // draw = CPU clock around the draw submission (also for the baseline)
    char line[512];
    for (const auto& k : order) {
        const auto& rs = by_config[k];
        auto mean = [&](auto get) {
            double sum = 0;
            for (const json* r : rs) sum += get(*r);
            return sum / double(rs.size());
        };
        auto ms = [&](const char* key) {
            return mean([&](const json& r) { return r["ms"].contains(key) ? r["ms"][key].get<double>() : 0.0; });
        };
        const bool has_metrics = rs.front()->contains("linear");
        auto met = [&](const char* key) {
            return mean([&](const json& r) {
                const json& v = r["linear"][key];
                return v.is_number() ? v.get<double>() : INFINITY;
            });
        };
        if (has_metrics)
            std::snprintf(line, sizeof line, "| %s | %.1f | %.1f | %.1f | %.1f | %.3f | %.1f | %.3g | %.1f | %.3g | %.2f%% |\n",
                          k.c_str(), ms("total"), ms("classify_submit"), ms("sort"), ms("draw_submit"),
                          mean([](const json& r) { return r["tets_per_second"].get<double>(); }) * 1e-6,
                          mean([](const json& r) { return r["bytes_per_tet"].get<double>(); }), met("rmse"), met("psnr"),
                          met("max_abs"), 100.0 * met("frac_above_1_255"));
        else
            std::snprintf(line, sizeof line, "| %s | %.1f | | | %.1f | %.3f | | | | | |\n", k.c_str(), ms("total"),
                          ms("draw_submit"), mean([](const json& r) { return r["tets_per_second"].get<double>(); }) * 1e-6);
        md += line;
    }
    std::ofstream(out_dir / "results.md") << md;

    // The plot, when Debian's Python with matplotlib is there; a missing
    // plotter is reported, not fatal (the data files are the results).
    const fs::path plotter = fs::path(PTVK_SOURCE_DIR) / "scripts" / "plot_error_vs_time.py";
    std::string plot_note = "no plot: " + plotter.string() + " or /usr/bin/python3 is missing";
    if (fs::exists(plotter) && fs::exists("/usr/bin/python3")) {
        const std::string cmd = "/usr/bin/python3 \"" + plotter.string() + "\" \"" + (out_dir / "results.csv").string() +
                                "\" -o \"" + (out_dir / "error_vs_time.png").string() + "\" > /dev/null 2>&1";
        plot_note = std::system(cmd.c_str()) == 0 ? "" : "the plot failed: " + cmd;
    }
    if (!plot_note.empty()) std::fprintf(stderr, "ptvk bench: %s\n", plot_note.c_str());
    if (!a.quiet) {
        std::printf("device: %s (%s); mesh: %s, %zu tets; %u views, median of %u after %u warm-up\n\n%s\n",
                    device->info().name.c_str(), device->info().driver_info.c_str(), scene.mesh.describe().c_str(),
                    mesh.tet_count(), b.views, b.repeats, b.warmup, md.c_str());
        std::printf("wrote %s/results.{json,csv,md}%s\n", out_dir.string().c_str(),
                    plot_note.empty() ? " and error_vs_time.png" : "");
    }
    if (device->validation_enabled() && device->message_count() > 0)
        return Error{std::to_string(device->message_count()) + " Vulkan validation message(s); failing the run"};
    return 0;
}

}  // namespace

int cmd_bench(int argc, char** argv) {
    return run_subcommand("bench", argc, argv, {}, {}, true,
                          "usage: ptvk bench SCENE.json [-o OUT_DIR] [--set k=v] [--data DIR] [--validate]\n", run_bench);
}

}  // namespace ptvk::app
