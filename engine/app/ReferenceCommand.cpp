// `ptvk reference SCENE.json -o ref.exr`: the exact CPU reference
// (engine/reference), cached by a hash of (mesh, camera, TF, size), and
// `ptvk diff a.exr b.exr`: image metrics between any two images.
#include "app/Cli.hpp"
#include "core/TextReader.hpp"
#include "image/ImageIo.hpp"
#include "metrics/ImageMetrics.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "scene/Camera.hpp"
#include "scene/SceneContext.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace ptvk::app {

namespace fs = std::filesystem;

fs::path reference_cache_dir() {
    if (const char* d = std::getenv("PTVK_CACHE"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "ptvk";
    if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "ptvk";
    return fs::temp_directory_path() / "ptvk-cache";
}

Result<RgbaImage> cached_reference(const TetMesh& mesh, const Scene& scene, const CameraState& cam,
                                   const glm::dvec3& origin, const ReferenceOptions& opt, bool* hit) {
    const TransferFunction tf = scene.tf.resolved_for(mesh.scalar_range());
    const fs::path path = reference_cache_dir() / (reference_cache_key(mesh, tf, cam, opt) + ".exr");
    std::error_code ec;
    if (fs::exists(path, ec)) {
        auto img = read_exr(path);
        if (img && img->width == opt.width && img->height == opt.height) {
            if (hit) *hit = true;
            return img;
        }
    }
    if (hit) *hit = false;
    PTVK_TRY(RgbaImage img, render_reference(mesh, tf, cam, origin, opt));
    fs::create_directories(path.parent_path(), ec);
    if (!ec) (void)write_exr(path, img);  // a cache that cannot be written is only slower
    return img;
}

int cmd_reference(int argc, char** argv) {
    auto args = parse_args(argc, argv, 2, {"--supersample", "--frame"}, {"--no-cache"});
    if (!args || args->positional.size() != 1) {
        std::fprintf(stderr, "%s%s\n", args ? "" : ("ptvk reference: " + args.error().message + "\n").c_str(),
                     "usage: ptvk reference SCENE.json [-o ref.exr] [--supersample N] [--frame K] [--no-cache]");
        return 2;
    }
    auto run = [&]() -> Result<int> {
        PTVK_TRY(Scene scene, load_scene(args->positional[0], scene_options(*args)));
        PTVK_TRY(TetMesh mesh, load_render_mesh(scene));
        const auto ss = parse_int(extra_value(*args, "--supersample", "1"));
        const auto frame = parse_int(extra_value(*args, "--frame", "0"));
        if (!ss || *ss < 1 || *ss > 16) return Error{"--supersample needs an integer from 1 to 16"};
        if (!frame || *frame < 0) return Error{"--frame needs a non-negative integer"};
        const glm::dvec3 origin = mesh.bounds().center();
        PTVK_TRY(const SceneContext context, load_scene_context(scene));
        // --frame K: frame K of the animation (one per keyframe), or of the orbit.
        const auto f = static_cast<std::uint32_t>(*frame);
        const CameraState cam = make_camera(context.camera_for_frame(scene.camera, f, std::max(1u, context.keyframes())),
                                            mesh.bounds(), context.depth_bounds(mesh.bounds()), origin,
                                            double(scene.image.width) / scene.image.height, f);
        ReferenceOptions opt;
        opt.opaque = context.opaque();
        opt.width = scene.image.width;
        opt.height = scene.image.height;
        opt.supersample = static_cast<std::uint32_t>(*ss);
        opt.progress = !args->quiet;
        bool hit = false;
        RgbaImage img;
        if (extra_flag(*args, "--no-cache")) {
            PTVK_TRY(img, render_reference(mesh, scene.tf.resolved_for(mesh.scalar_range()), cam, origin, opt));
        } else {
            PTVK_TRY(img, cached_reference(mesh, scene, cam, origin, opt, &hit));
        }
        const fs::path out = args->output.empty() ? fs::path("ptvk_reference.exr") : fs::path(args->output);
        PTVK_CHECK_OK(write_image(out, img, scene.image.background));
        if (!args->quiet) std::printf("wrote %s%s\n", out.string().c_str(), hit ? " (from the reference cache)" : "");
        return 0;
    };
    auto r = run();
    if (!r) {
        std::fprintf(stderr, "ptvk reference: %s\n", r.error().message.c_str());
        return 1;
    }
    return *r;
}

int cmd_diff(int argc, char** argv) {
    auto args = parse_args(argc, argv, 2, {"--false-colour", "--scale", "--background"}, {});
    if (!args || args->positional.size() != 2) {
        std::fprintf(stderr, "usage: ptvk diff A.exr B.exr [--background r,g,b] [--false-colour err.exr|err.png] [--scale S]\n");
        return 2;
    }
    auto run = [&]() -> Result<int> {
        PTVK_TRY(RgbaImage a, read_exr(args->positional[0]));
        PTVK_TRY(RgbaImage b, read_exr(args->positional[1]));
        glm::dvec3 bg(1.0);
        if (auto s = extra_value(*args, "--background"); !s.empty()) {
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
        if (auto fc = extra_value(*args, "--false-colour"); !fc.empty()) {
            const auto scale = parse_double(extra_value(*args, "--scale", "10"));
            if (!scale || !(*scale > 0)) return Error{"--scale needs a positive number"};
            PTVK_CHECK_OK(write_image(fc, false_colour_error(a, b, *scale), glm::dvec3(0.0)));
        }
        return 0;
    };
    auto r = run();
    if (!r) {
        std::fprintf(stderr, "ptvk diff: %s\n", r.error().message.c_str());
        return 1;
    }
    return *r;
}

}  // namespace ptvk::app
