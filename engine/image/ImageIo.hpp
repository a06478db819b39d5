// Image files. EXR holds linear, premultiplied float RGBA exactly as the
// renderer produced it (OpenEXR, 32-bit float channels). PNG holds the sRGB
// image composited over the scene background.
#pragma once

#include "core/Result.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace ptvk {

struct RgbaImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<float> pixels;  // premultiplied linear RGBA, row-major, top row first
};

Result<void> write_exr(const std::filesystem::path& path, const RgbaImage& image);
Result<RgbaImage> read_exr(const std::filesystem::path& path);
// Composites over `background` (linear RGB), encodes sRGB, writes 8-bit RGB.
Result<void> write_png(const std::filesystem::path& path, const RgbaImage& image, const glm::dvec3& background);
// The image composited over `background` and sRGB encoded, 8-bit RGB
// row-major: the bytes write_png stores.
std::vector<std::uint8_t> srgb_rgb8(const RgbaImage& image, const glm::dvec3& background);
// The PNG file write_png writes, in memory.
Result<std::vector<std::uint8_t>> encode_png(const RgbaImage& image, const glm::dvec3& background);
// Writes by extension: .exr or .png.
Result<void> write_image(const std::filesystem::path& path, const RgbaImage& image, const glm::dvec3& background);

double linear_to_srgb(double v);
// Linear premultiplied pixel over the background, then sRGB in [0,1].
glm::dvec3 composite_srgb(const float* rgba, const glm::dvec3& background);
// An sRGB-encoded channel in [0, 1] as the byte PNGs (and the explorer's
// window) store: rounded to nearest.
std::uint8_t srgb_byte(double encoded);

}  // namespace ptvk
