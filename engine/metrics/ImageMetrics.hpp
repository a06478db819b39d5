// Image comparison for `ptvk diff` and `ptvk bench`: a PT image against the
// exact reference (reference/ReferenceRenderer), in two spaces.
//   linear: the premultiplied linear RGBA floats themselves, all 4 channels;
//           this is what the optical model computes.
//   srgb:   both images composited over the background and encoded to sRGB
//           (ImageIo's composite_srgb, the PNG path), RGB only; this is what
//           a viewer sees, and what "1/255" thresholds mean.
// Per space: rmse and mean_abs over every channel value, max_abs, PSNR with
// peak 1 (+inf for identical images), and the fraction of PIXELS whose
// largest channel error exceeds 1/255.
#pragma once

#include "core/Result.hpp"
#include "image/ImageIo.hpp"

#include <glm/vec3.hpp>

#include <cstdint>

namespace ptvk {

struct ImageMetrics {
    double rmse = 0.0;
    double psnr = 0.0;               // 10 log10(1 / mse); +inf when mse = 0
    double max_abs = 0.0;
    double mean_abs = 0.0;
    double frac_above_1_255 = 0.0;   // pixels with max channel |error| > 1/255, over all pixels
    // Pixels where either image has a NaN or Inf channel (the same count in
    // both spaces). When nonzero, rmse, max_abs and mean_abs are +inf rather
    // than NaN, psnr is -inf (the worst value, not the "identical" +inf), and
    // those pixels count as above 1/255.
    std::uint64_t nonfinite = 0;
};

struct MetricsPair {
    ImageMetrics linear;  // premultiplied linear RGBA, all 4 channels
    ImageMetrics srgb;    // sRGB composited over the background, RGB
};

// Errors when the sizes differ or a pixel buffer does not hold width*height*4
// floats.
Result<MetricsPair> compare_images(const RgbaImage& a, const RgbaImage& b, const glm::dvec3& background);

// A picture of where the error is: each pixel's largest linear channel error
// |a - b| times `scale`, clamped to [0, 1] and mapped through a viridis-like
// ramp (luminance increases monotonically, readable in greyscale and by most
// colour-blind viewers), stored as linear RGB with alpha 1. Pixels with a
// NaN or Inf are magenta (not on the ramp). Mismatched sizes give an empty
// 0x0 image (call compare_images first for the error message).
RgbaImage false_colour_error(const RgbaImage& a, const RgbaImage& b, double scale);

// The ramp itself, t in [0, 1] (clamped), as linear RGB.
glm::dvec3 error_ramp(double t);

}  // namespace ptvk
