// The TF as the shaders sample it (engine/scene/TfTexels.hpp): texel values,
// the zero-opacity prefix counts, and the texel range a linear sample over
// an interval can read.
#include "scene/TfTexels.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ptvk
