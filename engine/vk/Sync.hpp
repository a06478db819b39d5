// Fences and semaphores, and the barrier helpers the passes use.
#pragma once

#include "core/Result.hpp"
#include "vk/Device.hpp"
#include "vk/Handle.hpp"

#include <vector>

namespace ptvk::vk {

using Fence = Handle<VkFence, vkDestroyFence>;
using Semaphore = Handle<VkSemaphore, vkDestroySemaphore>;

Result<Fence> create_fence(Device& device, bool signaled = false);
Result<Semaphore> create_semaphore(Device& device);
void wait_fence(Device& device, VkFence fence);  // waits, then resets

// One global memory barrier (synchronization2).
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);
// A layout transition of a whole single-mip colour (or depth) image.
void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                   VkAccessFlags2 dst_access, VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT);

// Colour images kept in GENERAL (written as attachments, read by shaders)
// around a copy out: `to_source` moves them to TRANSFER_SRC_OPTIMAL after
// their attachment writes; the reverse returns them to GENERAL for the next
// attachment writes.
void to_transfer_source(VkCommandBuffer cmd, const std::vector<VkImage>& images, bool to_source);

}  // namespace ptvk::vk
