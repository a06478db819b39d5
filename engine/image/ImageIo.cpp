#include "image/ImageIo.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImathBox.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <exception>

namespace ptvk {

double linear_to_srgb(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

glm::dvec3 composite_srgb(const float* p, const glm::dvec3& bg) {
    const double a = std::clamp(double(p[3]), 0.0, 1.0);
    glm::dvec3 c;
    for (int i = 0; i < 3; ++i) c[i] = linear_to_srgb(double(p[i]) + (1.0 - a) * bg[i]);
    return c;
}

Result<void> write_exr(const std::filesystem::path& path, const RgbaImage& img) {
    // OpenEXR reports failures by exception; they stop here.
    try {
        Imf::Header header(static_cast<int>(img.width), static_cast<int>(img.height));
        const char* names[4] = {"R", "G", "B", "A"};
        for (const char* n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
        Imf::OutputFile file(path.string().c_str(), header);
        Imf::FrameBuffer fb;
        float* base = const_cast<float*>(img.pixels.data());
        for (int c = 0; c < 4; ++c)
            fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(base + c), sizeof(float) * 4,
                                           sizeof(float) * 4 * img.width));
        file.setFrameBuffer(fb);
        file.writePixels(static_cast<int>(img.height));
    } catch (const std::exception& e) {
        return Error::in_file(path.string(), std::string("cannot write EXR: ") + e.what());
    }
    return success();
}

Result<RgbaImage> read_exr(const std::filesystem::path& path) {
    try {
        Imf::InputFile file(path.string().c_str());
        const Imath::Box2i dw = file.header().dataWindow();
        const long w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
        if (w <= 0 || h <= 0 || w > 65536 || h > 65536) return Error::in_file(path.string(), "bad EXR data window");
        RgbaImage img;
        img.width = static_cast<std::uint32_t>(w);
        img.height = static_cast<std::uint32_t>(h);
        img.pixels.assign(std::size_t(w) * std::size_t(h) * 4, 0.0f);
        Imf::FrameBuffer fb;
        const char* names[4] = {"R", "G", "B", "A"};
        char* base = reinterpret_cast<char*>(img.pixels.data()) -
                     (std::ptrdiff_t(dw.min.x) + std::ptrdiff_t(dw.min.y) * w) * std::ptrdiff_t(sizeof(float) * 4);
        for (int c = 0; c < 4; ++c)
            fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), sizeof(float) * 4,
                                           sizeof(float) * 4 * std::size_t(w), 1, 1, c == 3 ? 1.0 : 0.0));
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        return img;
    } catch (const std::exception& e) {
        return Error::in_file(path.string(), std::string("cannot read EXR: ") + e.what());
    }
}

std::uint8_t srgb_byte(double encoded) { return static_cast<std::uint8_t>(std::lround(encoded * 255.0)); }

std::vector<std::uint8_t> srgb_rgb8(const RgbaImage& img, const glm::dvec3& bg) {
    std::vector<std::uint8_t> rgb(std::size_t(img.width) * img.height * 3);
    for (std::size_t i = 0; i < std::size_t(img.width) * img.height; ++i) {
        const glm::dvec3 c = composite_srgb(&img.pixels[4 * i], bg);
        for (int k = 0; k < 3; ++k) rgb[3 * i + k] = srgb_byte(c[k]);
    }
    return rgb;
}

Result<void> write_png(const std::filesystem::path& path, const RgbaImage& img, const glm::dvec3& bg) {
    const std::vector<std::uint8_t> rgb = srgb_rgb8(img, bg);
    if (!stbi_write_png(path.string().c_str(), static_cast<int>(img.width), static_cast<int>(img.height), 3, rgb.data(),
                        static_cast<int>(img.width * 3)))
        return Error::in_file(path.string(), "cannot write PNG");
    return success();
}

Result<std::vector<std::uint8_t>> encode_png(const RgbaImage& img, const glm::dvec3& bg) {
    const std::vector<std::uint8_t> rgb = srgb_rgb8(img, bg);
    std::vector<std::uint8_t> png;
    auto append = [](void* ctx, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(ctx);
        const auto* bytes = static_cast<const std::uint8_t*>(data);
        out->insert(out->end(), bytes, bytes + size);
    };
    if (!stbi_write_png_to_func(append, &png, static_cast<int>(img.width), static_cast<int>(img.height), 3, rgb.data(),
                                static_cast<int>(img.width * 3)))
        return Error{"cannot encode a " + std::to_string(img.width) + "x" + std::to_string(img.height) + " PNG"};
    return png;
}

Result<void> write_image(const std::filesystem::path& path, const RgbaImage& img, const glm::dvec3& bg) {
    const auto ext = path.extension().string();
    if (ext == ".exr") return write_exr(path, img);
    if (ext == ".png") return write_png(path, img, bg);
    return Error::in_file(path.string(), "unknown image extension (expected .exr or .png)");
}

}  // namespace ptvk
