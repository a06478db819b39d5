// The silhouette draw's screen regions (engine/pt/ScreenRegions.hpp): their
// size and rectangles, and the binning of the sorted tets by the region
// range their case words carry.
#include "pt/ScreenRegions.hpp"

#include "ptvk_shared.h"

#include <gtest/gtest.h>

#include <vector>

namespace ptvk {
namespace {

namespace sh = shared;

// A drawn tet's case word: class 1, region columns x0..x1, rows y0..y1.
std::uint32_t in_regions(std::uint32_t x0, std::uint32_t x1, std::uint32_t y0, std::uint32_t y1, bool sliver = false) {
    const std::uint32_t r = x0 | x1 << sh::PT_REGION_BITS | y0 << 2 * sh::PT_REGION_BITS | y1 << 3 * sh::PT_REGION_BITS;
    return 1u | (sliver ? sh::PT_SLIVER_FAN : 0u) | r << sh::PT_REGION_SHIFT;
}

// One of llvmpipe's 64-pixel tiles, larger (in whole tiles) where a side
// would hold more regions than the case word's 4 bits name.
TEST(ScreenRegions, AreOneTileWideAndAtMostSixteenASide) {
    EXPECT_EQ(ScreenRegions::region_pixels(512, 512), 64u);
    EXPECT_EQ(ScreenRegions::region_pixels(16, 16), 64u);
    EXPECT_EQ(ScreenRegions::region_pixels(1024, 600), 64u);
    EXPECT_EQ(ScreenRegions::region_pixels(1025, 600), 128u);
    EXPECT_EQ(ScreenRegions::region_pixels(2048, 600), 128u);
    EXPECT_EQ(ScreenRegions::region_pixels(2049, 600), 192u);
    EXPECT_EQ(ScreenRegions::region_pixels(3840, 2160), 256u);
    for (std::uint32_t side : {1u, 300u, 2048u, 2049u, 4096u, 8192u, 16384u}) {
        const ScreenRegions r(side, side / 2 + 1);
        EXPECT_LE(r.columns(), kRegionsPerSideMost) << side;
        EXPECT_LE(r.rows(), kRegionsPerSideMost) << side;
    }
}

// The rectangles tile the target exactly: the last column and row are cut
// to the target's edge.
TEST(ScreenRegions, RectanglesTileTheTarget) {
    const ScreenRegions r(150, 130);
    ASSERT_EQ(r.columns(), 3u);
    ASSERT_EQ(r.rows(), 3u);
    std::vector<int> covered(150 * 130, 0);
    for (std::uint32_t i = 0; i < r.count(); ++i) {
        const ScreenRect q = r.rect(i);
        for (std::uint32_t y = 0; y < q.height; ++y)
            for (std::uint32_t x = 0; x < q.width; ++x) ++covered[(q.y + y) * 150 + q.x + x];
    }
    for (int c : covered) ASSERT_EQ(c, 1);
    EXPECT_EQ(r.rect(8).x, 128);
    EXPECT_EQ(r.rect(8).width, 22u);
    EXPECT_EQ(r.rect(8).height, 2u);
}

// Each position is listed, in ascending order, in every region of its
// tet's range; a near-plane tet (class 5) in all; a range that runs
// backwards (never written by the classification) in all, so no tet is
// ever dropped; a field past the last region is clamped.
TEST(ScreenRegions, BinListsEachTetInEveryRegionOfItsRange) {
    ScreenRegions r(150, 130);  // 3 x 3
    const std::vector<std::uint32_t> words = {
        in_regions(0, 0, 0, 0),        // tet 0: region 0
        in_regions(1, 2, 0, 1, true),  // tet 1: regions 1, 2, 4, 5 (a sliver fan)
        5u,                            // tet 2: near plane, everywhere
        in_regions(2, 1, 0, 0),        // tet 3: backwards, everywhere
        in_regions(15, 15, 2, 15),     // tet 4: clamped to region 8
    };
    const std::vector<std::uint32_t> order = {4, 1, 0, 2, 3};  // back to front
    r.bin(order, words.data());
    const std::vector<std::vector<std::uint32_t>> want = {
        {2, 3, 4}, {1, 3, 4}, {1, 3, 4}, {3, 4}, {1, 3, 4}, {1, 3, 4}, {3, 4}, {3, 4}, {0, 3, 4}};
    for (std::uint32_t i = 0; i < r.count(); ++i) EXPECT_EQ(r.positions(i), want[i]) << "region " << i;
    for (std::uint32_t i = 0; i < order.size(); ++i)
        EXPECT_EQ(r.position_words()[i], words[order[i]]) << "the word of position " << i;
    r.bin({}, words.data());
    for (std::uint32_t i = 0; i < r.count(); ++i) EXPECT_TRUE(r.positions(i).empty()) << "a new frame starts empty";
}

// The frame constants the classification computes a range from: region =
// (ndc + 1) * scale, the margin in regions, the last column and row.
TEST(ScreenRegions, FrameConstantsMapNdcToRegions) {
    const ScreenRegions r(150, 130);
    const sh::vec4 s = r.frame_scale(), last = r.frame_last();
    EXPECT_FLOAT_EQ(s.x, 150.0f / 128.0f);
    EXPECT_FLOAT_EQ(s.y, 130.0f / 128.0f);
    EXPECT_FLOAT_EQ(s.z, kRegionMarginPixels / 64.0f);
    EXPECT_FLOAT_EQ((1.0f + 1.0f) * s.x, 150.0f / 64.0f) << "NDC +1 is the right edge";
    EXPECT_FLOAT_EQ(last.x, 2.0f);
    EXPECT_FLOAT_EQ(last.y, 2.0f);
}

}  // namespace
}  // namespace ptvk
