// Images and metrics: sRGB compositing and PNG encoding (the PNG writer's
// own code), EXR files, and the metrics and false-colour image of
// `ptvk diff`.
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "Errors.hpp"
#include "metrics/ImageMetrics.hpp"

#include <nanobind/stl/array.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>

namespace ptvk::py {

namespace {

using Rgb = std::array<double, 3>;
glm::dvec3 vec(const Rgb& c) { return {c[0], c[1], c[2]}; }

nlohmann::json metrics_json(const ImageMetrics& m) {
    // JSON has no infinity: "inf" / "-inf" as `ptvk bench` writes them.
    auto fin = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(x > 0 ? "inf" : "-inf"); };
    return {{"rmse", fin(m.rmse)}, {"psnr", fin(m.psnr)}, {"max_abs", fin(m.max_abs)}, {"mean_abs", fin(m.mean_abs)},
            {"frac_above_1_255", m.frac_above_1_255}, {"nonfinite", m.nonfinite}};
}

}  // namespace

void bind_images(nb::module_& m) {
    m.def(
        "srgb8",
        [](const ImageIn& a, const Rgb& bg) {
            const RgbaImage img = image_from_array(a, "image");
            std::size_t h = img.height, w = img.width;
            return to_numpy(srgb_rgb8(img, vec(bg)), {h, w, 3});
        },
        nb::arg("rgba"), nb::arg("background"));
    m.def(
        "encode_png",
        [](const ImageIn& a, const Rgb& bg) {
            const auto png = unwrap(encode_png(image_from_array(a, "image"), vec(bg)), Failure::Input);
            return nb::bytes(reinterpret_cast<const char*>(png.data()), png.size());
        },
        nb::arg("rgba"), nb::arg("background"));
    m.def(
        "write_image",
        [](const std::filesystem::path& path, const ImageIn& a, const Rgb& bg) {
            unwrap(write_image(path, image_from_array(a, "image"), vec(bg)), Failure::Input);
        },
        nb::arg("path"), nb::arg("rgba"), nb::arg("background"));
    m.def(
        "read_exr", [](const std::filesystem::path& path) { return image_to_array(unwrap(read_exr(path), Failure::Input)); },
        nb::arg("path"));
    m.def(
        "compare",
        [](const ImageIn& a, const ImageIn& b, const Rgb& bg) {
            const RgbaImage ia = image_from_array(a, "a"), ib = image_from_array(b, "b");
            Result<MetricsPair> r = Error{""};
            {
                nb::gil_scoped_release unlocked;
                r = compare_images(ia, ib, vec(bg));
            }
            const MetricsPair mp = unwrap(std::move(r), Failure::Input);
            return nlohmann::json{{"linear", metrics_json(mp.linear)}, {"srgb", metrics_json(mp.srgb)}}.dump();
        },
        nb::arg("a"), nb::arg("b"), nb::arg("background"));
    m.def(
        "false_colour",
        [](const ImageIn& a, const ImageIn& b, double scale) {
            const RgbaImage ia = image_from_array(a, "a"), ib = image_from_array(b, "b");
            if (ia.width != ib.width || ia.height != ib.height) throw nb::value_error("a and b differ in size");
            if (!(scale > 0)) throw nb::value_error("scale needs a positive number");
            return image_to_array(false_colour_error(ia, ib, scale));
        },
        nb::arg("a"), nb::arg("b"), nb::arg("scale"));
}

}  // namespace ptvk::py
