// `ptvk bench SCENE.json`: the sweep named by the scene's "bench" object.
// Every configuration and view records the time per stage (GPU timestamps
// for draws, the CPU clock around submissions and CPU work), ms per frame,
// tets/s, device bytes per tet and every metric against the exact
// reference, and writes results.json, results.csv and a Markdown table.
#include "app/Cli.hpp"
#include "image/ImageIo.hpp"
#include "metrics/ImageMetrics.hpp"
#include "render/PtRenderer.hpp"
#include "render/Report.hpp"
#include "run/ReferenceCache.hpp"
#include "run/RenderSetup.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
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

// One configuration of the sweep: a point of the product of its axes.
struct Config {
    std::string colouring, sort, framebuffer;
    std::uint32_t psi = 0, width = 0, height = 0;
    std::string label() const {
        std::string s = colouring + (colouring == "preintegrated" ? "/psi" + std::to_string(psi) : "") + " " + sort +
                        " " + framebuffer + " " + std::to_string(width) + "x" + std::to_string(height);
        return s;
    }
    // The scene's render options with this configuration's axes set.
    RenderOptions applied_to(RenderOptions r) const {
        r.colouring = colouring == "average" ? Colouring::Average : Colouring::Preintegrated;
        if (psi) r.psi_size = psi;
        r.sort = sort;
        r.framebuffer = framebuffer == "rgba32f" ? FramebufferFormat::Rgba32f : FramebufferFormat::Rgba16f;
        return r;
    }
};

std::vector<Config> sweep_configs(const BenchDesc& b) {
    std::vector<Config> configs;
    for (const auto& c : b.colouring)
        for (std::uint32_t psi : c == "preintegrated" ? b.psi_size : std::vector<std::uint32_t>{0})
            for (const auto& so : b.sort)
                for (const auto& fb : b.framebuffer)
                    for (const auto& sz : b.size) configs.push_back({c, so, fb, psi, sz[0], sz[1]});
    return configs;
}

// What every part of the sweep shares: the setup (one device, one mesh, the
// renderer of the configuration at hand), the sweep, the scene's own render
// options (each configuration starts from them) and the progress counter.
struct Sweep {
    RenderSetup& setup;
    BenchDesc b;
    RenderOptions base;
    std::vector<Config> configs;
    bool quiet = false;
    std::size_t run = 0, total_runs = 0;
    void progress(const std::string& what) {
        ++run;
        if (!quiet) std::fprintf(stderr, "[%zu/%zu] %s\n", run, total_runs, what.c_str());
    }
};

// The camera of view k of `views` at aspect w / h: the frames of the glTF
// animation when the scene has one, else views on the scene's orbit (a
// full turn about its axis unless the scene gives an orbit of its own).
CameraState view_camera(const RenderSetup& setup, std::uint32_t k, std::uint32_t views, std::uint32_t w,
                        std::uint32_t h) {
    const double aspect = double(w) / h;
    const CameraDesc& scene_camera = setup.scene().camera;
    if (setup.context().camera) return setup.camera(setup.context().camera_for_frame(scene_camera, k, views), 0, aspect);
    CameraDesc d = scene_camera;
    if (d.orbit.frames == 0) d.orbit.degrees = 360.0;
    d.orbit.frames = views;
    return setup.camera(d, k, aspect);
}

// One reference per (size, view), computed once and cached on disk.
using References = std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<RgbaImage>>;

Result<References> sweep_references(const Sweep& sw) {
    References refs;
    for (const auto& sz : sw.b.size) {
        auto& list = refs[{sz[0], sz[1]}];
        for (std::uint32_t v = 0; v < sw.b.views; ++v) {
            ReferenceOptions opt;
            opt.width = sz[0];
            opt.height = sz[1];
            opt.supersample = sw.b.reference_supersample;
            opt.progress = !sw.quiet;
            PTVK_TRY(RgbaImage ref, cached_reference(sw.setup, view_camera(sw.setup, v, sw.b.views, sz[0], sz[1]), opt));
            list.push_back(std::move(ref));
        }
    }
    return refs;
}

json metrics_json(const ImageMetrics& m) {
    auto fin = [](double x) { return std::isfinite(x) ? json(x) : json(x > 0 ? "inf" : "-inf"); };
    return json{{"rmse", fin(m.rmse)}, {"psnr", fin(m.psnr)}, {"max_abs", fin(m.max_abs)},
                {"mean_abs", fin(m.mean_abs)}, {"frac_above_1_255", m.frac_above_1_255}, {"nonfinite", m.nonfinite}};
}

// View v of configuration c on the current renderer: warm-up frames, then
// the median of each stage over the repeats, and the last frame against
// the reference.
Result<json> config_row(Sweep& sw, const Config& c, std::uint32_t v, const RgbaImage& ref, double bytes_per_tet) {
    PtRenderer& renderer = sw.setup.renderer();
    const std::size_t tets = sw.setup.mesh().tet_count();
    sw.progress(c.label() + ", view " + std::to_string(v));
    const CameraState cam = view_camera(sw.setup, v, sw.b.views, c.width, c.height);
    renderer.set_moving(false);
    for (std::uint32_t w = 0; w < sw.b.warmup; ++w) PTVK_CHECK_OK(renderer.render(cam).error_or_ok());
    std::map<std::string, std::vector<double>> ms;
    FrameStats last;
    for (std::uint32_t k = 0; k < sw.b.repeats; ++k) {
        PTVK_TRY(last, renderer.render(cam));
        const json f = frame_json(last, tets);
        for (auto it = f["ms"].begin(); it != f["ms"].end(); ++it) ms[it.key()].push_back(it.value().get<double>());
    }
    PTVK_TRY(std::vector<float> px, renderer.read_image());
    const RgbaImage img{c.width, c.height, std::move(px)};
    PTVK_TRY(MetricsPair m, compare_images(img, ref, sw.setup.scene().image.background));
    json stage = json::object();
    for (const auto& [k, vals] : ms) stage[k] = median(vals);
    const double total = stage["total"].get<double>();
    return json{{"config", c.label()},
                {"colouring", c.colouring},
                {"psi_size", c.psi},
                {"sort", c.sort},
                {"framebuffer", c.framebuffer},
                {"width", c.width},
                {"height", c.height},
                {"view", v},
                {"ms", stage},
                {"tets_per_second", total > 0 ? double(tets) / (total * 1e-3) : 0.0},
                {"bytes_per_tet", bytes_per_tet},
                {"visible", last.visible},
                {"linear", metrics_json(m.linear)},
                {"srgb", metrics_json(m.srgb)}};
}

// Every configuration and view. The setup was made with the first
// configuration's renderer; each further one replaces it.
Result<void> run_configs(Sweep& sw, const References& refs, json& rows) {
    for (std::size_t i = 0; i < sw.configs.size(); ++i) {
        const Config& c = sw.configs[i];
        if (i > 0) PTVK_CHECK_OK(sw.setup.reconfigure(c.applied_to(sw.base), c.width, c.height));
        const double bytes_per_tet =
            memory_json(sw.setup.device(), sw.setup.mesh().tet_count())["bytes_per_tet"].get<double>();
        for (std::uint32_t v = 0; v < sw.b.views; ++v) {
            PTVK_TRY(json row, config_row(sw, c, v, refs.at({c.width, c.height})[v], bytes_per_tet));
            rows.push_back(std::move(row));
        }
    }
    return success();
}

// The raster-only baseline: the same fan triangles with trivial shaders,
// at each size, with the sweep's first sort.
Result<void> run_baselines(Sweep& sw, json& rows) {
    const std::size_t tets = sw.setup.mesh().tet_count();
    for (const auto& sz : sw.b.size) {
        RenderOptions r = sw.base;
        r.raster_baseline = true;
        r.sort = sw.b.sort.front();
        PTVK_CHECK_OK(sw.setup.reconfigure(r, sz[0], sz[1]));
        const std::string name = "raster-only baseline " + std::to_string(sz[0]) + "x" + std::to_string(sz[1]);
        for (std::uint32_t v = 0; v < sw.b.views; ++v) {
            sw.progress(name + ", view " + std::to_string(v));
            const CameraState cam = view_camera(sw.setup, v, sw.b.views, sz[0], sz[1]);
            std::vector<double> draws;
            for (std::uint32_t k = 0; k < sw.b.warmup + sw.b.repeats; ++k) {
                PTVK_CHECK_OK(sw.setup.renderer().render(cam).error_or_ok());
                PTVK_TRY(double d, sw.setup.renderer().render_raster_baseline());
                if (k >= sw.b.warmup) draws.push_back(d);
            }
            const double ms = median(draws);
            rows.push_back({{"config", name},
                            {"colouring", "baseline"},
                            {"sort", r.sort},
                            {"width", sz[0]},
                            {"height", sz[1]},
                            {"view", v},
                            {"ms", {{"draw_submit", ms}, {"total", ms}}},
                            {"tets_per_second", ms > 0 ? double(tets) / (ms * 1e-3) : 0.0}});
        }
    }
    return success();
}

json results_json(const Sweep& sw, const json& rows) {
    const TetMesh& mesh = sw.setup.mesh();
    const Scene& scene = sw.setup.scene();
    const auto bounds = mesh.bounds();
    const DegeneracyReport deg = find_degenerate_tets(mesh);
    return {{"scene", scene.path.string()},
            {"git_commit", git_commit()},
            {"device", device_json(sw.setup.device())},
            {"mesh",
             {{"source", scene.mesh.describe()},
              {"vertices", mesh.vertex_count()},
              {"tets", mesh.tet_count()},
              {"degenerate", deg.total()},
              {"bounds", {{bounds.min.x, bounds.min.y, bounds.min.z}, {bounds.max.x, bounds.max.y, bounds.max.z}}}}},
            {"warmup", sw.b.warmup},
            {"repeats", sw.b.repeats},
            {"views", sw.b.views},
            {"reference", {{"supersample", sw.b.reference_supersample}, {"method", "CPU ray integration in double, exact for the piecewise-linear TF"}}},
            {"rows", rows},
            {"validation_messages", sw.setup.device().message_count()}};
}

// CSV: one row per configuration and view.
void write_csv(const fs::path& path, const json& rows) {
    std::ofstream csv(path);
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
}

// The Markdown line of one configuration: its rows averaged over the views.
std::string markdown_line(const std::string& config, const std::vector<const json*>& rs) {
    auto mean = [&](auto get) {
        double sum = 0;
        for (const json* r : rs) sum += get(*r);
        return sum / double(rs.size());
    };
    auto ms = [&](const char* key) {
        return mean([&](const json& r) { return r["ms"].contains(key) ? r["ms"][key].get<double>() : 0.0; });
    };
    auto met = [&](const char* key) {
        return mean([&](const json& r) {
            const json& v = r["linear"][key];
            return v.is_number() ? v.get<double>() : INFINITY;
        });
    };
    const double mtets = mean([](const json& r) { return r["tets_per_second"].get<double>(); }) * 1e-6;
    char line[512];
    if (rs.front()->contains("linear"))
        std::snprintf(line, sizeof line, "| %s | %.1f | %.1f | %.1f | %.1f | %.3f | %.1f | %.3g | %.1f | %.3g | %.2f%% |\n",
                      config.c_str(), ms("total"), ms("classify_submit"), ms("sort"), ms("draw_submit"), mtets,
                      mean([](const json& r) { return r["bytes_per_tet"].get<double>(); }), met("rmse"), met("psnr"),
                      met("max_abs"), 100.0 * met("frac_above_1_255"));
    else
        std::snprintf(line, sizeof line, "| %s | %.1f | | | %.1f | %.3f | | | | | |\n", config.c_str(), ms("total"),
                      ms("draw_submit"), mtets);
    return line;
}

// Markdown: one line per configuration, averaged over the views.
std::string markdown_table(const json& rows) {
    std::map<std::string, std::vector<const json*>> by_config;
    std::vector<std::string> order;
    for (const auto& r : rows) {
        const std::string k = r["config"].get<std::string>();
        if (!by_config.count(k)) order.push_back(k);
        by_config[k].push_back(&r);
    }
    std::string md = "| configuration | ms/frame | classify | sort | draw | M tets/s | B/tet | RMSE | PSNR dB | max abs | >1/255 |\n"
                     "|---|---|---|---|---|---|---|---|---|---|---|\n";  // draw = CPU clock around the draw submission (also for the baseline)
    for (const auto& k : order) md += markdown_line(k, by_config[k]);
    return md;
}

// The plot, when Debian's Python with matplotlib is there; a missing
// plotter is reported, not fatal (the data files are the results).
// Returns "" when the plot was drawn, else why not.
std::string plot_error_vs_time(const fs::path& out_dir) {
    const fs::path plotter = fs::path(PTVK_SOURCE_DIR) / "scripts" / "plot_error_vs_time.py";
    if (!fs::exists(plotter) || !fs::exists("/usr/bin/python3"))
        return "no plot: " + plotter.string() + " or /usr/bin/python3 is missing";
    const std::string cmd = "/usr/bin/python3 \"" + plotter.string() + "\" \"" + (out_dir / "results.csv").string() +
                            "\" -o \"" + (out_dir / "error_vs_time.png").string() + "\" > /dev/null 2>&1";
    return std::system(cmd.c_str()) == 0 ? "" : "the plot failed: " + cmd;
}

Result<fs::path> make_output_dir(const CommonArgs& a, const BenchDesc& b) {
    const fs::path out_dir = !a.output.empty() ? fs::path(a.output)
                             : !b.output.empty() ? b.output
                                                 : fs::path("bench_" + fs::path(a.positional[0]).stem().string());
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) return Error::in_file(out_dir.string(), "cannot create the output folder: " + ec.message());
    return out_dir;
}

// Writes results.{json,csv,md} and the plot, and prints the table.
void write_results(const Sweep& sw, const json& rows, const fs::path& out_dir) {
    std::ofstream(out_dir / "results.json") << results_json(sw, rows).dump(2) << "\n";
    write_csv(out_dir / "results.csv", rows);
    const std::string md = markdown_table(rows);
    std::ofstream(out_dir / "results.md") << md;
    const std::string plot_note = plot_error_vs_time(out_dir);
    if (!plot_note.empty()) std::fprintf(stderr, "ptvk bench: %s\n", plot_note.c_str());
    if (sw.quiet) return;
    const vk::DeviceInfo& dev = sw.setup.device().info();
    std::printf("device: %s (%s); mesh: %s, %zu tets; %u views, median of %u after %u warm-up\n\n%s\n",
                dev.name.c_str(), dev.driver_info.c_str(), sw.setup.scene().mesh.describe().c_str(),
                sw.setup.mesh().tet_count(), sw.b.views, sw.b.repeats, sw.b.warmup, md.c_str());
    std::printf("wrote %s/results.{json,csv,md}%s\n", out_dir.string().c_str(),
                plot_note.empty() ? " and error_vs_time.png" : "");
}

Result<int> run_bench(const CommonArgs& a) {
    PTVK_TRY(Scene scene, load_scene(a.positional[0], scene_options(a)));
    if (!scene.bench) return Error{a.positional[0] + ": $.bench is missing; it names the sweep ptvk bench runs"};
    BenchDesc b = *scene.bench;
    const RenderOptions base = scene.render;
    const std::vector<Config> configs = sweep_configs(b);
    // The setup starts with the first configuration's renderer (the scene's
    // own settings otherwise are never rendered by the sweep).
    if (!configs.empty()) {
        scene.render = configs.front().applied_to(base);
        scene.image.width = configs.front().width;
        scene.image.height = configs.front().height;
    }
    PTVK_TRY(auto setup, RenderSetup::create(std::move(scene), std::nullopt, device_options(a)));
    // An animated glTF camera replaces the orbit: one view per keyframe.
    if (setup->context().keyframes() > 0) b.views = setup->context().keyframes();
    PTVK_TRY(const fs::path out_dir, make_output_dir(a, b));
    Sweep sw{*setup, b, base, configs, a.quiet};
    sw.total_runs = configs.size() * b.views + (b.raster_baseline ? b.size.size() * b.views : 0);
    PTVK_TRY(const References refs, sweep_references(sw));
    json rows = json::array();
    PTVK_CHECK_OK(run_configs(sw, refs, rows));
    if (b.raster_baseline) PTVK_CHECK_OK(run_baselines(sw, rows));
    write_results(sw, rows, out_dir);
    PTVK_CHECK_OK(setup->check_validation());
    return 0;
}

}  // namespace

int cmd_bench(int argc, char** argv) {
    return run_subcommand("bench", argc, argv, {}, {}, 1,
                          "usage: ptvk bench SCENE.json [-o OUT_DIR] [--set k=v] [--data DIR] [--validate]\n", run_bench);
}

}  // namespace ptvk::app
