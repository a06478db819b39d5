#include "Arrays.hpp"

#include <string>

namespace ptvk::py {

RgbaImage image_from_array(const ImageIn& a, const char* what) {
    if (a.shape(2) != 4 || a.shape(0) == 0 || a.shape(1) == 0)
        throw nb::value_error((std::string(what) + ": expected an (H, W, 4) float32 RGBA array, got shape (" +
                               std::to_string(a.shape(0)) + ", " + std::to_string(a.shape(1)) + ", " +
                               std::to_string(a.shape(2)) + ")")
                                  .c_str());
    RgbaImage img;
    img.height = static_cast<std::uint32_t>(a.shape(0));
    img.width = static_cast<std::uint32_t>(a.shape(1));
    img.pixels.assign(a.data(), a.data() + a.size());
    return img;
}

nb::ndarray<nb::numpy, float> image_to_array(RgbaImage&& img) {
    const std::size_t h = img.height, w = img.width;
    return to_numpy(std::move(img.pixels), {h, w, 4});
}

}  // namespace ptvk::py
