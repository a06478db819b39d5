// `ptvk reference SCENE.json -o ref.exr`: the exact CPU reference
// (engine/reference), cached by a hash of (mesh, camera, TF, size)
// (engine/run/ReferenceCache.hpp), and `ptvk diff a.exr b.exr`: image
// metrics between any two images.
#include "app/Cli.hpp"
#include "core/TextReader.hpp"
#include "image/ImageIo.hpp"
#include "metrics/ImageMetrics.hpp"
#include "run/ReferenceCache.hpp"
#include "run/RenderSetup.hpp"

#include <cstdio>
#include <filesystem>

namespace ptvk::app {

namespace fs = std::filesystem;

namespace {

Result<int> run_reference(const CommonArgs& a) {
    const auto ss = parse_int(extra_value(a, "--supersample", "1"));
    const auto frame = parse_int(extra_value(a, "--frame", "0"));
    if (!ss || *ss < 1 || *ss > 16) return Error{"--supersample needs an integer from 1 to 16"};
    if (!frame || *frame < 0) return Error{"--frame needs a non-negative integer"};
    // The setup of `ptvk render` (device and renderer included), so that
    // the reference is taken around the renderer's own recentring origin
    // and from the camera PT renders: frame K of the animation (one per
    // keyframe), or of the orbit.
    PTVK_TRY(auto setup, RenderSetup::load(a.positional[0], scene_options(a), device_options(a)));
    const Scene& scene = setup->scene();
    const CameraState cam = setup->frame_camera(static_cast<std::uint32_t>(*frame), setup->default_frames());
    ReferenceOptions opt;
    opt.width = scene.image.width;
    opt.height = scene.image.height;
    opt.supersample = static_cast<std::uint32_t>(*ss);
    opt.progress = !a.quiet;
    bool hit = false;
    RgbaImage img;
    if (extra_flag(a, "--no-cache")) {
        PTVK_TRY(img, setup->reference(cam, opt));
    } else {
        PTVK_TRY(img, cached_reference(*setup, cam, opt, &hit));
    }
    const fs::path out = a.output.empty() ? fs::path("ptvk_reference.exr") : fs::path(a.output);
    PTVK_CHECK_OK(write_image(out, img, scene.image.background));
    if (!a.quiet) std::printf("wrote %s%s\n", out.string().c_str(), hit ? " (from the reference cache)" : "");
    PTVK_CHECK_OK(setup->check_validation());
    return 0;
}

Result<int> run_diff(const CommonArgs& args) {
    PTVK_TRY(RgbaImage a, read_exr(args.positional[0]));
    PTVK_TRY(RgbaImage b, read_exr(args.positional[1]));
    glm::dvec3 bg(1.0);
    if (auto s = extra_value(args, "--background"); !s.empty()) {
        double r = 0, g = 0, bl = 0;
        if (std::sscanf(s.c_str(), "%lf,%lf,%lf", &r, &g, &bl) != 3) return Error{"--background needs r,g,b"};
        bg = glm::dvec3(r, g, bl);
    }
    PTVK_TRY(MetricsPair m, compare_images(a, b, bg));
    auto row = [](const char* name, const ImageMetrics& x) {
        std::printf("%-14s rmse %.6g  psnr %.2f dB  max %.6g  mean %.6g  >1/255 %.4f%%\n", name, x.rmse, x.psnr,
                    x.max_abs, x.mean_abs, 100.0 * x.frac_above_1_255);
    };
    row("linear RGBA", m.linear);
    row("sRGB over bg", m.srgb);
    if (auto fc = extra_value(args, "--false-colour"); !fc.empty()) {
        const auto scale = parse_double(extra_value(args, "--scale", "10"));
        if (!scale || !(*scale > 0)) return Error{"--scale needs a positive number"};
        PTVK_CHECK_OK(write_image(fc, false_colour_error(a, b, *scale), glm::dvec3(0.0)));
    }
    return 0;
}

}  // namespace

int cmd_reference(int argc, char** argv) {
    return run_subcommand("reference", argc, argv, {"--supersample", "--frame"}, {"--no-cache"}, 1,
                          "usage: ptvk reference SCENE.json [-o ref.exr] [--supersample N] [--frame K] [--no-cache] "
                          "[--set k=v] [--data DIR] [--device NAME|INDEX] [--validate]\n",
                          run_reference);
}

int cmd_diff(int argc, char** argv) {
    return run_subcommand(
        "diff", argc, argv, {"--false-colour", "--scale", "--background"}, {}, 2,
        "usage: ptvk diff A.exr B.exr [--background r,g,b] [--false-colour err.exr|err.png] [--scale S]\n", run_diff);
}

}  // namespace ptvk::app
