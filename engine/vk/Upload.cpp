#include "vk/Upload.hpp"

#include "vk/Sync.hpp"

namespace ptvk::vk {

static Result<Buffer> staging_copy(Device& device, const void* data, VkDeviceSize bytes) {
    PTVK_TRY(Buffer stage, Buffer::create(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload, "staging"));
    stage.write(data, bytes);
    return stage;
}

Result<Buffer> upload_buffer(Device& device, CommandPool& pool, const void* data, VkDeviceSize bytes,
                             VkBufferUsageFlags usage, const std::string& purpose) {
    PTVK_TRY(Buffer dst, Buffer::create(device, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal,
                                        purpose));
    PTVK_TRY(Buffer stage, staging_copy(device, data, bytes));
    PTVK_TRY(double ms, pool.run_once([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, stage, dst, 1, &region);
        memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                       VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                           VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    }));
    (void)ms;
    return dst;
}

Result<void> upload_image(Device& device, CommandPool& pool, Image& image, const void* data, VkDeviceSize bytes,
                          VkImageLayout final_layout) {
    PTVK_TRY(Buffer stage, staging_copy(device, data, bytes));
    PTVK_TRY(double ms, pool.run_once([&](VkCommandBuffer cmd) {
        image_barrier(cmd, image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {image.width(), image.height(), 1};
        vkCmdCopyBufferToImage(cmd, stage, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        image_barrier(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, final_layout,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }));
    (void)ms;
    return success();
}

}  // namespace ptvk::vk
