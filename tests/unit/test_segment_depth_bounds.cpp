// Bounds on a segment's optical depths (engine/scene/SegmentDepthBounds.hpp),
// which decide whether the draw may take Psi from its series: tet
// diameters, and the tau range of the texels each tet can read.
#include "scene/SegmentDepthBounds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace ptvk {
namespace {

TEST(SegmentDepthBounds, DiameterIsTheLongestEdgeRoundedUp) {
    const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
    const std::vector<Tet> tets = {{0, 1, 2, 3}, {2, 2, 2, 2}};
    const auto d = tet_diameters(p, tets);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_GE(double(d[0]), std::sqrt(13.0)) << "edge (0,2,0)-(0,0,3)";
    EXPECT_LE(double(d[0]), std::sqrt(13.0) * (1.0 + 1e-6));
    EXPECT_EQ(d[1], 0.0f) << "a collapsed tet";
}

// tau = 10 s at 11 texels: texel i holds tau = i. A tet over s in [0.32,
// 0.38] reads texels 3 and 4, and with the classification's one-texel
// margin 2..5: tau in [2, 5].
TEST(SegmentDepthBounds, TauRangeOfTheTexelsATetCanRead) {
    TransferFunction tf;
    tf.resolution = 11;
    tf.points = {{0.0, {1.0, 1.0, 1.0}, 0.0}, {1.0, {1.0, 1.0, 1.0}, 10.0}};
    const TfTexels t = sample_tf_texels(tf, 0.0, 1.0);
    const std::vector<Tet> tets = {{0, 1, 2, 3}, {4, 5, 6, 7}};
    const std::vector<double> u = {0.32, 0.35, 0.38, 0.33, 0.9, 0.95, 1.0, 0.97};
    const std::vector<float> diameter = {0.5f, 0.25f};
    const std::vector<std::uint32_t> first = {0};
    SegmentDepthBounds b = segment_depth_bounds(tets, first, u, diameter, t, 2.0);
    EXPECT_DOUBLE_EQ(b.depth, 2.0 * 5.0 * 0.5);
    EXPECT_DOUBLE_EQ(b.slope, 2.0 * 0.5 * 3.0 * 0.5);
    // Only the listed tets count: the second (texels 8..10) raises both.
    const std::vector<std::uint32_t> both = {0, 1};
    b = segment_depth_bounds(tets, both, u, diameter, t, 1.0);
    EXPECT_DOUBLE_EQ(b.depth, 10.0 * 0.25 > 5.0 * 0.5 ? 10.0 * 0.25 : 5.0 * 0.5);
    EXPECT_DOUBLE_EQ(b.slope, 0.5 * 2.0 * 0.25 > 0.5 * 3.0 * 0.5 ? 0.5 * 2.0 * 0.25 : 0.5 * 3.0 * 0.5);
}

// The O(1) range query against a scan of the same texel range, over random
// TFs and random tets.
TEST(SegmentDepthBounds, MatchesAScanOfEveryTexelRange) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        TransferFunction tf;
        tf.resolution = 3 + trial * 13;
        for (int k = 0; k <= 6; ++k) tf.points.push_back({k / 6.0, {1.0, 1.0, 1.0}, 4.0 * unit(rng)});
        const TfTexels t = sample_tf_texels(tf, 0.0, 1.0);
        const std::uint32_t n = t.count();
        for (int k = 0; k < 50; ++k) {
            const std::vector<Tet> tets = {{0, 1, 2, 3}};
            const double c = unit(rng), w = 0.3 * unit(rng);
            const std::vector<double> u = {c, c + w * unit(rng), c - w * unit(rng), c + w};
            const std::vector<float> diameter = {1.0f};
            const std::vector<std::uint32_t> ids = {0};
            const SegmentDepthBounds b = segment_depth_bounds(tets, ids, u, diameter, t, 1.0);
            const double lo = std::clamp(std::min({u[0], u[1], u[2], u[3]}), 0.0, 1.0);
            const double hi = std::clamp(std::max({u[0], u[1], u[2], u[3]}), 0.0, 1.0);
            const double n1 = double(n - 1);
            const TexelRange r =
                texels_read(lo * n1, hi * n1, 1.0 + n1 * 1e-6 * (1.0 + std::max(std::abs(lo), std::abs(hi))), n);
            float tmin = INFINITY, tmax = -INFINITY;
            for (std::uint32_t i = r.first; i <= r.last; ++i) {
                tmin = std::min(tmin, t.rgba[4 * i + 3]);
                tmax = std::max(tmax, t.rgba[4 * i + 3]);
            }
            ASSERT_DOUBLE_EQ(b.depth, double(tmax)) << "resolution " << n << ", texels " << r.first << ".." << r.last;
            ASSERT_DOUBLE_EQ(b.slope, 0.5 * (double(tmax) - double(tmin)));
        }
    }
}

}  // namespace
}  // namespace ptvk
