// Command pools and buffers, and a one-shot "record, submit, wait" helper
// used for uploads and for the CPU-timed compute submissions.
#pragma once

#include "core/Result.hpp"
#include "vk/Device.hpp"
#include "vk/Handle.hpp"
#include "vk/Sync.hpp"

#include <functional>

namespace ptvk::vk {

using CommandPoolHandle = Handle<VkCommandPool, vkDestroyCommandPool>;

class CommandPool {
public:
    static Result<CommandPool> create(Device& device);
    VkCommandPool handle() const { return pool_; }
    // Allocates a primary command buffer owned by the pool.
    Result<VkCommandBuffer> allocate();
    // Records `record` into a fresh command buffer, submits it and waits.
    // Returns the wall-clock milliseconds of submit + wait.
    Result<double> run_once(const std::function<void(VkCommandBuffer)>& record);

private:
    Device* device_ = nullptr;
    CommandPoolHandle pool_;
    Fence fence_;
};

void begin_commands(VkCommandBuffer cmd);
void end_commands(VkCommandBuffer cmd);
// Submits and waits on `fence`; returns wall-clock milliseconds.
double submit_and_wait(Device& device, VkCommandBuffer cmd, VkFence fence);
// Submits without waiting: `fence` signals when `cmd` is done (wait_fence).
void submit(Device& device, VkCommandBuffer cmd, VkFence fence);

}  // namespace ptvk::vk
