// `ptvk ab SCENE.json --b key=value [--b ...] [--frames N] [-o ab.json]`:
// the scene (variant A) against the same scene with the --b overrides
// (variant B), both renderers on one device, frame by frame. Each pair
// renders one camera with both, in alternating order (A B, B A, ...), so
// that the order inside a pair cancels out.
//
// Why: this project's machine drifts by 10-15% between runs a minute
// apart, so separate runs (even alternated, scripts/ab_rounds.sh) cannot
// see a gain below about 5%. Inside one run, the two frames of a pair are a second apart and
// the drift falls on both. Prints each variant's median frame and stages,
// the median and range of the per-pair difference, and whether the last
// frames' images are the same. Figures are printed, never asserted.
#include "app/Cli.hpp"
#include "core/TextReader.hpp"
#include "metrics/ImageMetrics.hpp"
#include "run/RenderSetup.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace ptvk::app {

namespace {

double ab_median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One variant's frames, the first pair excluded.
struct VariantFrames {
    std::vector<double> total, classify, cpu, draw;
    void add(const FrameStats& st) {
        total.push_back(st.total_ms);
        classify.push_back(st.classify_submit_ms);
        cpu.push_back(st.readback_ms + st.sort_ms + st.upload_ms);
        draw.push_back(st.draw_submit_ms);
    }
    nlohmann::json medians() const {
        return {{"total", ab_median(total)}, {"classify_submit", ab_median(classify)},
                {"readback_sort_upload", ab_median(cpu)}, {"draw_submit", ab_median(draw)}};
    }
};

// The --b overrides: key=value each, and none of the mesh (B renders A's
// mesh, loaded once, so that both have one origin and one framing; B's
// renderer uploads its own copy).
Result<std::vector<std::string>> variant_overrides(const CommonArgs& a) {
    std::vector<std::string> out;
    for (const auto& [key, value] : a.extra) {
        if (key != "--b") continue;
        const auto eq = value.find('=');
        if (eq == std::string::npos || eq == 0)
            return Error{"--b needs key.path=value (a scene override for variant B), got '" + value + "'"};
        if (value.rfind("mesh", 0) == 0)
            return Error{"--b " + value + ": the variants share A's mesh; compare meshes with two runs instead"};
        out.push_back(value);
    }
    if (out.empty()) return Error{"ab needs at least one --b key.path=value: what variant B changes"};
    return out;
}

// The last frames' largest linear channel difference (metrics/ImageMetrics:
// +inf where either has a non-finite pixel), or NaN where their sizes
// differ (a --b of the image size).
Result<double> last_frame_difference(RenderSetup& a, RenderSetup& b) {
    PTVK_TRY(std::vector<float> pixels_a, a.renderer().read_image());
    PTVK_TRY(std::vector<float> pixels_b, b.renderer().read_image());
    const RgbaImage image_a{a.renderer().width(), a.renderer().height(), std::move(pixels_a)};
    const RgbaImage image_b{b.renderer().width(), b.renderer().height(), std::move(pixels_b)};
    if (image_a.width != image_b.width || image_a.height != image_b.height) return std::nan("");
    PTVK_TRY(const MetricsPair m, compare_images(image_a, image_b, a.scene().image.background));
    return m.linear.max_abs;
}

// One row under print_table's header: medians, and the frame's range.
void print_variant(const char* label, const VariantFrames& v, std::size_t tets) {
    const auto [lo, hi] = std::minmax_element(v.total.begin(), v.total.end());
    const double m = ab_median(v.total);
    std::printf("%-2s %9.1f %9.1f %21.1f %9.1f %9.2f   %.1f..%.1f\n", label, m, ab_median(v.classify), ab_median(v.cpu),
                ab_median(v.draw), double(tets) / (m * 1e3), *lo, *hi);
}

// The pairs' B - A frame times: median, mean, range, and how many B won.
struct PairDifferences {
    double median = 0, mean = 0, lo = 0, hi = 0;
    std::size_t b_faster = 0, count = 0;
    explicit PairDifferences(const std::vector<double>& d) : median(ab_median(d)), count(d.size()) {
        if (d.empty()) return;
        const auto [l, h] = std::minmax_element(d.begin(), d.end());
        lo = *l;
        hi = *h;
        for (double x : d) {
            mean += x / double(d.size());
            b_faster += x < 0.0;
        }
    }
    nlohmann::json json() const {
        return {{"median_ms", median}, {"mean_ms", mean}, {"min_ms", lo}, {"max_ms", hi}, {"b_faster", b_faster},
                {"pairs", count}};
    }
};

std::string joined(const std::vector<std::string>& sets, const char* flag) {
    std::string out;
    for (const auto& s : sets) out += std::string(" ") + flag + " " + s;
    return out;
}

// The per-variant table, the pairs' differences and the images' verdict.
void print_table(const CommonArgs& a, const RenderSetup& setup, const std::vector<std::string>& b_sets,
                 std::uint32_t n, const VariantFrames& va, const VariantFrames& vb, const PairDifferences& d,
                 double image_diff) {
    const vk::Device& device = setup.device();
    const std::size_t tets = setup.mesh().tet_count();
    std::printf("device: %s (%s)\n", device.info().name.c_str(), device.info().driver_info.c_str());
    std::printf("A: %s%s\nB: A with%s\n", a.positional[0].c_str(), joined(a.sets, "--set").c_str(),
                joined(b_sets, "--b").c_str());
    std::printf("%u pairs (the first of %u excluded), each at the frame's camera; %u with A first, %u with B first\n",
                n - 1, n, (n - 1) / 2, n / 2);
    std::printf("ms per frame, medians (classify and draw: CPU clock of submit and wait)\n");
    std::printf("       frame  classify  readback+sort+upload      draw  M tets/s   frame range\n");
    print_variant("A", va, tets);
    print_variant("B", vb, tets);
    std::printf("B - A per pair: median %+.1f ms, mean %+.1f ms, range [%+.1f, %+.1f] ms (negative: B faster); "
                "B faster in %zu of %zu\n",
                d.median, d.mean, d.lo, d.hi, d.b_faster, d.count);
    if (std::isnan(image_diff))
        std::printf("last frame: the images differ in size\n");
    else if (image_diff == 0.0)
        std::printf("last frame: the same image bit for bit\n");
    else
        std::printf("last frame: max abs difference %.3g (linear premultiplied RGBA)\n", image_diff);
}

Result<int> run_ab(const CommonArgs& a) {
    PTVK_TRY(const std::vector<std::string> b_sets, variant_overrides(a));
    const auto frames_arg = parse_int(extra_value(a, "--frames", "13"));
    if (!frames_arg || *frames_arg < 2 || *frames_arg > 100000)
        return Error{"--frames needs an integer from 2 to 100000 (the first pair is excluded), got '" +
                     extra_value(a, "--frames") + "'"};
    const auto n = static_cast<std::uint32_t>(*frames_arg);
    const SceneLoadOptions opts_a = scene_options(a);
    SceneLoadOptions opts_b = opts_a;
    opts_b.overrides.insert(opts_b.overrides.end(), b_sets.begin(), b_sets.end());
    PTVK_TRY(auto setup_a, RenderSetup::load(a.positional[0], opts_a, device_options(a)));
    auto scene_b = load_scene(a.positional[0], opts_b);
    if (!scene_b) return Error{"variant B (--b): " + scene_b.error().message};
    PTVK_TRY(auto setup_b, RenderSetup::create_on(setup_a->device(), std::move(*scene_b), setup_a->mesh()));

    VariantFrames va, vb;
    nlohmann::json pairs = nlohmann::json::array();
    std::vector<double> diff;
    for (std::uint32_t f = 0; f < n; ++f) {
        FrameStats sa, sb;
        const CameraState cam_a = setup_a->frame_camera(f, n), cam_b = setup_b->frame_camera(f, n);
        if (f % 2 == 0) {
            PTVK_TRY(sa, setup_a->renderer().render(cam_a));
            PTVK_TRY(sb, setup_b->renderer().render(cam_b));
        } else {
            PTVK_TRY(sb, setup_b->renderer().render(cam_b));
            PTVK_TRY(sa, setup_a->renderer().render(cam_a));
        }
        if (f == 0) continue;  // shader compilation, first touches
        va.add(sa);
        vb.add(sb);
        diff.push_back(sb.total_ms - sa.total_ms);
        pairs.push_back({{"frame", f}, {"a_ms", sa.total_ms}, {"b_ms", sb.total_ms}, {"b_first", f % 2 == 1}});
    }
    PTVK_TRY(const double image_diff, last_frame_difference(*setup_a, *setup_b));
    const PairDifferences d(diff);
    if (!a.quiet) print_table(a, *setup_a, b_sets, n, va, vb, d, image_diff);
    if (!a.output.empty()) {
        const vk::Device& device = setup_a->device();
        nlohmann::json j = {{"scene", a.positional[0]},
                            {"a_overrides", a.sets},
                            {"b_overrides", b_sets},
                            {"device", {{"name", device.info().name}, {"driver_info", device.info().driver_info}}},
                            {"frames", n},
                            {"a", va.medians()},
                            {"b", vb.medians()},
                            {"b_minus_a", d.json()},
                            {"pairs", pairs},
                            {"last_frame_max_abs_difference",
                             std::isnan(image_diff) ? nlohmann::json() : nlohmann::json(image_diff)}};
        std::ofstream out(a.output);
        out << j.dump(2) << "\n";
        if (!out) return Error::in_file(a.output, "cannot write the A/B report");
        if (!a.quiet) std::printf("wrote %s\n", a.output.c_str());
    }
    PTVK_CHECK_OK(setup_a->check_validation());
    return 0;
}

}  // namespace

int cmd_ab(int argc, char** argv) {
    return run_subcommand("ab", argc, argv, {"--b", "--frames"}, {}, 1,
                          "usage: ptvk ab SCENE.json --b key.path=value [--b ...] [--frames N] [-o ab.json] "
                          "[--set k=v] [--data DIR] [--device D] [--validate] [-q]\n"
                          "  --b: a scene override for variant B only, like --set (JSON if it parses, else a "
                          "string), applied after --set; mesh.* is refused\n"
                          "  --frames: 13 by default; the first pair is excluded, which leaves 12, 6 in each order\n",
                          run_ab);
}

}  // namespace ptvk::app
