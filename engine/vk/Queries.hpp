// Timestamp queries. On lavapipe, timestamps bracket draws accurately but
// not compute dispatches (shared/notes/platform.md), so compute stages are
// timed with the CPU clock around a submit and wait instead.
#pragma once

#include "core/Result.hpp"
#include "vk/Device.hpp"
#include "vk/Handle.hpp"

#include <vector>

namespace ptvk::vk {

using QueryPoolHandle = Handle<VkQueryPool, vkDestroyQueryPool>;

class TimestampQueries {
public:
    static Result<TimestampQueries> create(Device& device, std::uint32_t count);
    // Resets queries first .. first + count - 1: each submission resets the
    // ones it writes.
    void reset(VkCommandBuffer cmd, std::uint32_t first, std::uint32_t count);
    void write(VkCommandBuffer cmd, std::uint32_t index, VkPipelineStageFlags2 stage);
    // Milliseconds between query `from` and query `to` (after the submit
    // completed).
    Result<double> elapsed_ms(std::uint32_t from, std::uint32_t to);

private:
    Device* device_ = nullptr;
    QueryPoolHandle pool_;
};

}  // namespace ptvk::vk
