#include "pt/ScreenRegions.hpp"

#include <algorithm>

namespace ptvk {

namespace sh = shared;

std::uint32_t ScreenRegions::region_pixels(std::uint32_t width, std::uint32_t height) {
    const std::uint32_t side = std::max({width, height, 1u});
    const std::uint32_t tiles = (side + 64 * kRegionsPerSideMost - 1) / (64 * kRegionsPerSideMost);
    return 64 * std::max(1u, tiles);
}

ScreenRegions::ScreenRegions(std::uint32_t width, std::uint32_t height)
    : width_(std::max(width, 1u)), height_(std::max(height, 1u)), size_(region_pixels(width, height)),
      columns_((width_ + size_ - 1) / size_), rows_((height_ + size_ - 1) / size_),
      lists_(std::size_t(columns_) * rows_) {}

ScreenRect ScreenRegions::rect(std::uint32_t region) const {
    const std::uint32_t cx = region % columns_, cy = region / columns_;
    const std::uint32_t x = cx * size_, y = cy * size_;
    return {std::int32_t(x), std::int32_t(y), std::min(size_, width_ - x), std::min(size_, height_ - y)};
}

// Window x = (x_ndc + 1) * width / 2 (Vulkan's viewport, y likewise and
// down), so region x = (x_ndc + 1) * width / (2 size); the margin in
// regions.
sh::vec4 ScreenRegions::frame_scale() const {
    const float s = float(size_);
    return {float(width_) / (2.0f * s), float(height_) / (2.0f * s), kRegionMarginPixels / s, kRegionMarginPixels / s};
}

sh::vec4 ScreenRegions::frame_last() const { return {float(columns_ - 1), float(rows_ - 1), 0.0f, 0.0f}; }

void ScreenRegions::bin(std::span<const std::uint32_t> order, const std::uint32_t* case_words) {
    for (auto& l : lists_) l.clear();
    words_.resize(order.size());
    constexpr std::uint32_t mask = (1u << sh::PT_REGION_BITS) - 1u;
    const std::uint32_t count = static_cast<std::uint32_t>(order.size());
    for (std::uint32_t i = 0; i < count; ++i) {
        // A random read in depth order, fetched ahead (W1: the binning 9 against 10.5 ms).
        if (i + 32 < count) __builtin_prefetch(case_words + order[i + 32]);
        const std::uint32_t w = words_[i] = case_words[order[i]];
        if ((w & sh::PT_CLASS_MASK) == 5u) {
            for (auto& l : lists_) l.push_back(i);
            continue;
        }
        const std::uint32_t r = w >> sh::PT_REGION_SHIFT;
        // Clamped again, and an empty range taken as the whole screen: a
        // word's fields never pass the last region nor run backwards, but a
        // list index must not trust them, and a tet must never be dropped.
        const auto field = [&](std::uint32_t k, std::uint32_t n) {
            return std::min((r >> (k * sh::PT_REGION_BITS)) & mask, n - 1);
        };
        std::uint32_t x0 = field(0, columns_), x1 = field(1, columns_), y0 = field(2, rows_), y1 = field(3, rows_);
        if (x1 < x0 || y1 < y0) {
            x0 = y0 = 0;
            x1 = columns_ - 1;
            y1 = rows_ - 1;
        }
        for (std::uint32_t y = y0; y <= y1; ++y)
            for (std::uint32_t x = x0; x <= x1; ++x) lists_[std::size_t(y) * columns_ + x].push_back(i);
    }
}

}  // namespace ptvk
