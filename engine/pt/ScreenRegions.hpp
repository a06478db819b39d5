// ScreenRegions: the silhouette draw's sorted tets split by square screen
// regions, drawn one region after another, each under its own scissor.
//
// Why: llvmpipe bins each triangle to its 64x64-pixel tiles, and its two
// rasteriser threads walk one tile's triangles at a time. In the exact
// centroid order a tile's consecutive triangles lie anywhere in the
// frame's triangle memory (tets of one depth lie all over the screen), so
// each one is a cache miss (W1: about 13% of the raster threads' time, on
// the first loads of each triangle's record). Drawn region by region, a
// tile's triangles were set up next to each other.
//
// Why it is exact: a pixel lies in one region, and within a region the
// tets keep the sort's order, so every pixel blends the same fragments in
// the same order as one draw over the whole screen. The classification
// writes into each tet's case word the range of regions that its projected
// vertices' bounding box, widened by kRegionMarginPixels (the rasteriser's
// vertex snap and pixel-centre rule stay far inside), touches
// (PT_REGION_SHIFT in ptvk_shared.h); the tet is listed in each, and the
// scissor drops its pixels outside. A near-plane tet (class 5, drawn as
// the rectangle its part beyond the near plane covers) is listed in every
// region.
#pragma once

#include "ptvk_shared.h"

#include <cstdint>
#include <span>
#include <vector>

namespace ptvk {

inline constexpr float kRegionMarginPixels = 1.0f;
inline constexpr std::uint32_t kRegionsPerSideMost = 1u << shared::PT_REGION_BITS;

struct ScreenRect {
    std::int32_t x = 0, y = 0;
    std::uint32_t width = 0, height = 0;
};

class ScreenRegions {
public:
    // The region size for a width x height target: one of llvmpipe's
    // 64-pixel tiles, so that each region draw's triangles bin to one tile
    // and that tile's triangles lie next to each other (W1: the draw 577-625
    // ms against 653-703 with two by two tiles, and 32-pixel regions, cut
    // across the tiles, 653-697), larger where that would make more than
    // kRegionsPerSideMost a side, in whole tiles.
    static std::uint32_t region_pixels(std::uint32_t width, std::uint32_t height);
    ScreenRegions(std::uint32_t width, std::uint32_t height);
    std::uint32_t columns() const { return columns_; }
    std::uint32_t rows() const { return rows_; }
    std::uint32_t count() const { return columns_ * rows_; }
    ScreenRect rect(std::uint32_t region) const;
    // PtFrame's region_scale and region_last.
    shared::vec4 frame_scale() const;
    shared::vec4 frame_last() const;
    // Lists, per region in ascending order, the positions i of `order`
    // (back to front) whose tet order[i] can cover a pixel of the region,
    // from its case word's region range (class 5: every region).
    void bin(std::span<const std::uint32_t> order, const std::uint32_t* case_words);
    const std::vector<std::uint32_t>& positions(std::uint32_t region) const { return lists_[region]; }
    // The case word of each position's tet, case_words[order[i]], as bin
    // read it (FanIndexStream's write_silhouette_indices_at reads these).
    const std::uint32_t* position_words() const { return words_.data(); }

private:
    std::uint32_t width_, height_, size_, columns_, rows_;
    std::vector<std::vector<std::uint32_t>> lists_;
    std::vector<std::uint32_t> words_;
};

}  // namespace ptvk
