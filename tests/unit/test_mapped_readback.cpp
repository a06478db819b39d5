// render.mapped_readback: on a CPU device (lavapipe) the CPU sort reads the
// classification's key and case-word images in place, from linear
// host-mapped images, where otherwise a copy pass puts them into readback
// buffers. Both give the same frame bit for bit, for every fan draw and for
// grids whose rows lavapipe may pad; the mapped one creates neither the
// readback pass nor its buffers.
#include "VkTestSupport.hpp"

#include "mesh/Generators.hpp"
#include "vk/Image.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace ptvk {
namespace {

using test::basic_scene;
using test::render_scene_once;
using test::VkTest;

TetMesh grid(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz) {
    GridGenerator g;
    g.cells = {nx, ny, nz};
    g.field = GeneratorField::Blobs;
    return generate_grid(g);
}

std::uint64_t device_bytes(vk::Device& device) {
    std::uint64_t total = 0;
    for (const auto& [purpose, bytes] : device.memory().bytes_by_purpose()) total += bytes;
    return total;
}

bool has(const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
}

// A host-mapped image has a mapping and a row pitch that holds its row; a
// plain one has neither. Narrow images are where a driver pads its rows.
TEST_F(VkTest, HostMappedImagesHaveAMappingAndARowPitch) {
    if (device->info().type != "cpu") GTEST_SKIP() << "mapped attachments are only made on a CPU device";
    for (std::uint32_t width : {1u, 2u, 3u, 4u, 16u, 1024u}) {
        EXPECT_TRUE(vk::linear_attachments_mappable(*device, VK_FORMAT_R32_SFLOAT, width, 3)) << width;
        auto im = vk::Image::create(*device,
                                    {VK_IMAGE_TYPE_2D, VK_FORMAT_R32_SFLOAT, width, 3,
                                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, true},
                                    "test");
        ASSERT_TRUE(im.ok()) << im.error().message;
        EXPECT_NE(im->mapped(), nullptr) << width;
        EXPECT_GE(im->row_pitch(), VkDeviceSize(width) * 4) << width;
    }
    auto plain = vk::Image::create(
        *device, {VK_IMAGE_TYPE_2D, VK_FORMAT_R32_SFLOAT, 4, 4, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT}, "test");
    ASSERT_TRUE(plain.ok()) << plain.error().message;
    EXPECT_EQ(plain->mapped(), nullptr);
}

// The same frame read in place and through copies, for each fan draw, on a
// grid of 6 tets (a 4-texel-wide classification grid: 16-byte rows) and
// one of 3,024 (64 texels wide). A sort that read a padded image as packed,
// or the keys of the wrong texels, draws another image or other counts.
TEST_F(VkTest, MappedReadbackDrawsTheFrameOfTheCopies) {
    if (device->info().type != "cpu") GTEST_SKIP() << "mapped attachments are only made on a CPU device";
    for (const auto& [mesh, what] : {std::pair{grid(1, 1, 1), "1 cell"}, std::pair{grid(9, 8, 7), "9x8x7 cells"}}) {
        for (const DrawPath draw : {DrawPath::Silhouette, DrawPath::Indexed, DrawPath::Pull}) {
            const std::string label = std::string(what) + ", " + draw_path_name(draw);
            Scene s = basic_scene(96, 80, Colouring::Preintegrated);
            s.render.draw = draw;
            s.render.sort = "radix";
            ASSERT_TRUE(s.render.mapped_readback) << "the default";
            auto mapped = render_scene_once(*device, mesh, s);
            ASSERT_TRUE(mapped.ok()) << mapped.error().message;
            s.render.mapped_readback = false;
            auto copied = render_scene_once(*device, mesh, s);
            ASSERT_TRUE(copied.ok()) << copied.error().message;
            EXPECT_EQ(mapped->stats.key_readback, "mapped") << label;
            EXPECT_EQ(copied->stats.key_readback, "copied") << label;
            EXPECT_EQ(mapped->stats.per_class, copied->stats.per_class) << label;
            EXPECT_EQ(mapped->stats.visible, copied->stats.visible) << label;
            EXPECT_GT(mapped->stats.visible, 0u) << label;
            EXPECT_TRUE(mapped->pixels == copied->pixels) << label << ": the images differ";
        }
    }
}

// Read in place, the frame has no readback pass and no readback buffers:
// 4 bytes a grid texel less for the keys, 4 more for the case words of
// the draws that read them. The device sort never reads back.
TEST_F(VkTest, MappedReadbackLeavesOutTheReadbackPassAndBuffers) {
    if (device->info().type != "cpu") GTEST_SKIP() << "mapped attachments are only made on a CPU device";
    const TetMesh mesh = grid(9, 8, 7);
    const std::uint32_t n = static_cast<std::uint32_t>(mesh.tet_count());
    const std::uint32_t grid_w = 64;  // bit_ceil(ceil(sqrt(3024)))
    const double texels = double(grid_w) * double((n + grid_w - 1) / grid_w);
    for (const DrawPath draw : {DrawPath::Silhouette, DrawPath::Pull}) {
        Scene s = basic_scene(32, 32, Colouring::Average);
        s.render.draw = draw;
        std::uint64_t bytes[2];
        for (const bool in_place : {true, false}) {
            s.render.mapped_readback = in_place;
            auto r = PtRenderer::create(*device, mesh, s);
            ASSERT_TRUE(r.ok()) << r.error().message;
            bytes[in_place] = device_bytes(*device);
            std::vector<std::string> passes;
            for (const PassInfo& p : (*r)->passes()) passes.push_back(p.name);
            EXPECT_EQ(has(passes, "readback_keys"), !in_place) << draw_path_name(draw);
            EXPECT_EQ(has((*r)->resource_names(), "key_readback"), !in_place) << draw_path_name(draw);
        }
        const double readback_buffers = (draw == DrawPath::Pull ? 4.0 : 8.0) * texels;
        EXPECT_NEAR(double(bytes[false]) - double(bytes[true]), readback_buffers, 1024.0) << draw_path_name(draw);
    }
    Scene s = basic_scene(32, 32, Colouring::Average);
    s.render.sort = "gpu-radix";
    auto gpu = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    EXPECT_EQ(gpu->stats.key_readback, "device");
}

}  // namespace
}  // namespace ptvk
