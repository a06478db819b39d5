#include "vk/Commands.hpp"

#include "core/Timing.hpp"
#include "vk/Check.hpp"

namespace ptvk::vk {

Result<CommandPool> CommandPool::create(Device& device) {
    CommandPool p;
    p.device_ = &device;
    VkCommandPoolCreateInfo ci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    ci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    ci.queueFamilyIndex = device.queue_family();
    VkCommandPool pool = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateCommandPool(device, &ci, nullptr, &pool), "vkCreateCommandPool");
    p.pool_ = CommandPoolHandle(device, pool);
    PTVK_TRY(p.fence_, create_fence(device));
    return p;
}

Result<VkCommandBuffer> CommandPool::allocate() {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = pool_;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkAllocateCommandBuffers(*device_, &ai, &cmd), "vkAllocateCommandBuffers");
    return cmd;
}

Result<double> CommandPool::run_once(const std::function<void(VkCommandBuffer)>& record) {
    PTVK_TRY(VkCommandBuffer cmd, allocate());
    begin_commands(cmd);
    record(cmd);
    end_commands(cmd);
    const double ms = submit_and_wait(*device_, cmd, fence_);
    vkFreeCommandBuffers(*device_, pool_, 1, &cmd);
    return ms;
}

void begin_commands(VkCommandBuffer cmd) {
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    PTVK_VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
}

void end_commands(VkCommandBuffer cmd) { PTVK_VK_CHECK(vkEndCommandBuffer(cmd)); }

void submit(Device& device, VkCommandBuffer cmd, VkFence fence) {
    VkCommandBufferSubmitInfo ci{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    ci.commandBuffer = cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &ci;
    PTVK_VK_CHECK(vkQueueSubmit2(device.queue(), 1, &si, fence));
}

double submit_and_wait(Device& device, VkCommandBuffer cmd, VkFence fence) {
    const auto t0 = Clock::now();
    submit(device, cmd, fence);
    wait_fence(device, fence);
    return ms_since(t0);
}

}  // namespace ptvk::vk
