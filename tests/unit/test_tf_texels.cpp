// The TF as the shaders sample it (engine/scene/TfTexels.hpp): texel values,
// the zero-opacity prefix counts, and the texel range a linear sample over
// an interval can read.
#include "scene/TfTexels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace ptvk {
namespace {

TransferFunction step_tf() {
    TransferFunction tf;
    tf.resolution = 11;  // texel i at s = i / 10
    tf.points = {{0.0, {1.0, 1.0, 1.0}, 0.0}, {0.45, {1.0, 1.0, 1.0}, 0.0}, {0.55, {1.0, 1.0, 1.0}, 2.0},
                 {1.0, {1.0, 1.0, 1.0}, 2.0}};
    return tf;
}

TEST(TfTexels, PrefixCountsTheOpaqueTexels) {
    const TfTexels t = sample_tf_texels(step_tf(), 0.0, 1.0);
    ASSERT_EQ(t.count(), 11u);
    ASSERT_EQ(t.opaque_prefix.size(), 12u);
    // Texels 0..4 (s <= 0.4) have tau 0; texel 5 (s = 0.5) is on the ramp.
    for (std::uint32_t i = 0; i <= 4; ++i) EXPECT_EQ(t.rgba[4 * i + 3], 0.0f) << i;
    EXPECT_NEAR(t.rgba[4 * 5 + 3], 1.0f, 1e-6);
    for (std::uint32_t k = 0; k <= 5; ++k) EXPECT_EQ(t.opaque_prefix[k], 0u) << k;
    for (std::uint32_t k = 6; k <= 11; ++k) EXPECT_EQ(t.opaque_prefix[k], k - 5) << k;
}

TEST(TfTexels, OpacityScaleIsNotBakedIn) {
    TransferFunction tf = step_tf();
    tf.opacity_scale = 4.0;
    const TfTexels t = sample_tf_texels(tf, 0.0, 1.0);
    EXPECT_NEAR(t.rgba[4 * 10 + 3], 2.0f, 1e-6);
}

TEST(TfTexels, TexelsReadCoverBothLinearNeighbours) {
    // x in [2.0, 3.0] reads texels 2..4 (floor(3) + 1); a margin of one
    // widens that to 1..5; the ends clamp.
    EXPECT_EQ(texels_read(2.0, 3.0, 0.0, 11).first, 2u);
    EXPECT_EQ(texels_read(2.0, 3.0, 0.0, 11).last, 4u);
    EXPECT_EQ(texels_read(2.0, 3.0, 1.0, 11).first, 1u);
    EXPECT_EQ(texels_read(2.0, 3.0, 1.0, 11).last, 5u);
    EXPECT_EQ(texels_read(0.0, 10.0, 1.0, 11).first, 0u);
    EXPECT_EQ(texels_read(0.0, 10.0, 1.0, 11).last, 10u);
}

TEST(TfTexels, TransparentOnlyInsideTheZeroRun) {
    const TfTexels t = sample_tf_texels(step_tf(), 0.0, 1.0);
    // Texels 0..4 are zero. An interval whose reads stay in 0..4 is
    // transparent; one whose reads reach texel 5 is not.
    EXPECT_TRUE(texels_transparent(t, texels_read(0.0, 2.9, 1.0, 11)));
    EXPECT_FALSE(texels_transparent(t, texels_read(0.0, 3.0, 1.0, 11)));
    EXPECT_FALSE(texels_transparent(t, texels_read(6.0, 7.0, 1.0, 11)));
    EXPECT_TRUE(texels_transparent(t, texels_read(1.0, 1.0, 0.0, 11)));
}

// The partition that leaves transparent tets out before the classification:
// a stable permutation, candidates first; it leaves out a tet only where the
// shader's own test (one texel of margin, classify_common.glsl) would, and
// with room to spare, so it never decides a tet the shader would keep.
TEST(TfTexels, PartitionLeavesOutOnlyWhatTheShaderWould) {
    const TfTexels t = sample_tf_texels(step_tf(), 0.0, 1.0);  // texels 0..4 zero, n = 11
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> pick(-0.05, 1.05);
    std::vector<double> u(4000);
    for (double& x : u) x = pick(rng);
    std::vector<Tet> tets;
    for (std::uint32_t i = 0; i + 3 < u.size(); i += 4) tets.push_back({i, i + 1, i + 2, i + 3});
    // Tets squeezed into the zero run, so some are surely left out.
    for (std::uint32_t i = 0; i < 40; ++i) {
        u.insert(u.end(), {0.02, 0.05, 0.1, 0.15});
        const auto b = static_cast<std::uint32_t>(u.size() - 4);
        tets.push_back({b, b + 1, b + 2, b + 3});
    }
    const TetPartition p = partition_transparent_tets(tets, u, t);
    ASSERT_EQ(p.order.size(), tets.size());
    std::vector<std::uint32_t> sorted = p.order;
    std::sort(sorted.begin(), sorted.end());
    for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i) << "not a permutation";
    EXPECT_TRUE(std::is_sorted(p.order.begin(), p.order.begin() + p.candidates)) << "candidates keep their order";
    EXPECT_TRUE(std::is_sorted(p.order.begin() + p.candidates, p.order.end()));
    EXPECT_GE(tets.size() - p.candidates, 40u);
    for (std::uint32_t k = p.candidates; k < p.order.size(); ++k) {
        const Tet& tet = tets[p.order[k]];
        double lo = 1, hi = 0;
        for (std::uint32_t v : tet) {
            lo = std::min(lo, std::clamp(u[v], 0.0, 1.0));
            hi = std::max(hi, std::clamp(u[v], 0.0, 1.0));
        }
        // The shader's margin plus a quarter texel: a left-out tet must be
        // transparent even then.
        EXPECT_TRUE(texels_transparent(t, texels_read(lo * 10.0, hi * 10.0, 1.25, 11)))
            << "tet " << p.order[k] << " [" << lo << ", " << hi << "] left out though the shader could keep it";
    }
}

}  // namespace
}  // namespace ptvk
