// vk::create_texel_view: the mesh's records as uniform texel buffers.
#include "VkTestSupport.hpp"

#include "vk/Buffer.hpp"

namespace ptvk::test {

// A view of the whole buffer is made (and the validation layer, on in
// every test, finds nothing wrong with it); one past its end, or of no
// texels, is refused before Vulkan sees it.
TEST_F(VkTest, TexelViewCoversTheRecordsAskedFor) {
    auto buf = vk::Buffer::create(*device, 64, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, vk::MemoryUse::Upload, "test");
    ASSERT_TRUE(buf.ok()) << buf.error().message;
    auto view = vk::create_texel_view(*device, *buf, VK_FORMAT_R32G32B32A32_UINT, 4, "the test's records");
    ASSERT_TRUE(view.ok()) << view.error().message;
    EXPECT_TRUE(bool(*view));
    for (VkDeviceSize bad : {VkDeviceSize(0), VkDeviceSize(5)}) {
        auto refused = vk::create_texel_view(*device, *buf, VK_FORMAT_R32G32B32A32_UINT, bad, "the test's records");
        ASSERT_FALSE(refused.ok()) << bad << " texels of a 64-byte buffer";
        EXPECT_NE(refused.error().message.find("the test's records"), std::string::npos) << refused.error().message;
    }
}

// A one-component view (the silhouette draw's order, R32UI) is sized by
// its 4-byte texels: 16 fit a 64-byte buffer, 17 do not (sized as 16-byte
// texels, 16 would be refused; unsized, 17 would read past the end).
// A format the shaders never read as texels is refused by name.
TEST_F(VkTest, TexelViewSizesOneComponentTexels) {
    auto buf = vk::Buffer::create(*device, 64, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, vk::MemoryUse::Upload, "test");
    ASSERT_TRUE(buf.ok()) << buf.error().message;
    auto view = vk::create_texel_view(*device, *buf, VK_FORMAT_R32_UINT, 16, "the test's order");
    ASSERT_TRUE(view.ok()) << view.error().message;
    auto past = vk::create_texel_view(*device, *buf, VK_FORMAT_R32_UINT, 17, "the test's order");
    ASSERT_FALSE(past.ok());
    EXPECT_NE(past.error().message.find("4-byte texels"), std::string::npos) << past.error().message;
    auto other = vk::create_texel_view(*device, *buf, VK_FORMAT_R8G8B8A8_UNORM, 4, "the test's order");
    ASSERT_FALSE(other.ok());
    EXPECT_NE(other.error().message.find("the test's order"), std::string::npos) << other.error().message;
}

// A mesh with more records than one texel buffer holds gets an error that
// names the records and the device limit, before any view is created
// (without the check, vkCreateBufferView would be called out of its
// limits: a validation message, or a view that reads past its end).
TEST_F(VkTest, TexelViewRefusesMoreRecordsThanTheDeviceHolds) {
    auto buf = vk::Buffer::create(*device, 64, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, vk::MemoryUse::Upload, "test");
    ASSERT_TRUE(buf.ok()) << buf.error().message;
    const VkDeviceSize too_many = VkDeviceSize(device->limits().maxTexelBufferElements) + 1;
    auto view = vk::create_texel_view(*device, *buf, VK_FORMAT_R32G32B32A32_SFLOAT, too_many, "the test's records");
    ASSERT_FALSE(view.ok());
    EXPECT_NE(view.error().message.find("the test's records: " + std::to_string(too_many)), std::string::npos)
        << view.error().message;
    EXPECT_NE(view.error().message.find("maxTexelBufferElements"), std::string::npos) << view.error().message;
}

}  // namespace ptvk::test
