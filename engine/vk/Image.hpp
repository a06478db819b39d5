// Image: a 1D or 2D VkImage with its tracked memory and one view; Sampler.
#pragma once

#include "core/Result.hpp"
#include "vk/Device.hpp"
#include "vk/Handle.hpp"

#include <string>

namespace ptvk::vk {

struct ImageDesc {
    VkImageType type = VK_IMAGE_TYPE_2D;
    VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
    std::uint32_t width = 1;
    std::uint32_t height = 1;
    VkImageUsageFlags usage = 0;
    // Linear tiling in host-visible memory, mapped, for the CPU to read in
    // place (in GENERAL layout) instead of through a copy: where the
    // device's memory is the host's (linear_attachments_mappable).
    bool host_mapped = false;
};

class Image {
public:
    Image() = default;
    static Result<Image> create(Device& device, const ImageDesc& desc, const std::string& purpose);
    ~Image();
    Image(Image&& o) noexcept;
    Image& operator=(Image&& o) noexcept;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    const ImageDesc& desc() const { return desc_; }
    std::uint32_t width() const { return desc_.width; }
    std::uint32_t height() const { return desc_.height; }
    // A host_mapped image's first texel and the bytes from one row to the
    // next (vkGetImageSubresourceLayout); after the device's writes and a
    // host-read barrier, invalidate() makes them visible (non-coherent
    // memory; a no-op on coherent memory).
    const void* mapped() const { return mapped_; }
    VkDeviceSize row_pitch() const { return row_pitch_; }
    void invalidate() const;

private:
    void release();
    Device* device_ = nullptr;
    ImageDesc desc_;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    const void* mapped_ = nullptr;
    VkDeviceSize row_pitch_ = 0;
    bool coherent_ = true;
};

// Whether colour attachments of `format`, width x height (also copy
// sources), can be linear images in host-visible memory on this device,
// and are worth it: a CPU
// device (lavapipe), whose device memory is host memory, so that reading
// them in place costs nothing where a copy costs a pass over them. A GPU
// would render into linear host memory slowly, and keeps its copies.
bool linear_attachments_mappable(Device& device, VkFormat format, std::uint32_t width, std::uint32_t height);

using Sampler = Handle<VkSampler, vkDestroySampler>;
// Linear filtering, clamp to edge, unnormalised off: texel centres sit at
// (i + 0.5) / size, which the shaders rely on.
Result<Sampler> create_linear_clamp_sampler(Device& device);
Result<Sampler> create_nearest_clamp_sampler(Device& device);

// Bytes per texel of the formats the engine uses.
std::uint32_t format_bytes(VkFormat format);

}  // namespace ptvk::vk
