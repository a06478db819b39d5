// Upload: host data into device memory through a staging buffer, one
// submission each, waited on (build time, never per frame).
#pragma once

#include "core/Result.hpp"
#include "vk/Buffer.hpp"
#include "vk/Commands.hpp"
#include "vk/Image.hpp"

#include <string>

namespace ptvk::vk {

// A device-local buffer of `bytes` holding `data`, usable as `usage`; its
// contents are visible to every later shader, uniform, index and indirect
// read. `purpose` is the MemoryTracker's name for it.
Result<Buffer> upload_buffer(Device& device, CommandPool& pool, const void* data, VkDeviceSize bytes,
                             VkBufferUsageFlags usage, const std::string& purpose);

// Fills the whole of `image` (its first mip level and layer, any prior
// contents discarded) with `bytes` of tightly packed texels, and leaves it in
// `final_layout`, ready for fragment-shader sampling.
Result<void> upload_image(Device& device, CommandPool& pool, Image& image, const void* data, VkDeviceSize bytes,
                          VkImageLayout final_layout);

}  // namespace ptvk::vk
