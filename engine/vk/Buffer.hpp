// Buffer: a VkBuffer with its own tracked device memory. Host-visible
// buffers stay mapped for their whole life.
#pragma once

#include "core/Result.hpp"
#include "vk/Device.hpp"
#include "vk/Handle.hpp"

#include <cstring>
#include <span>
#include <string>

namespace ptvk::vk {

enum class MemoryUse {
    DeviceLocal,  // GPU only; filled with an upload
    Upload,       // host-visible, written by the CPU (staging, per-frame data)
    Readback,     // host-visible and preferably cached, read by the CPU
};

class Buffer {
public:
    Buffer() = default;
    static Result<Buffer> create(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
                                 const std::string& purpose);
    ~Buffer();
    Buffer(Buffer&& o) noexcept;
    Buffer& operator=(Buffer&& o) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    operator VkBuffer() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; }
    bool host_visible() const { return mapped_ != nullptr; }

    // For host-visible buffers: copy in / out, flushing or invalidating
    // non-coherent memory as needed.
    void write(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    void read(void* data, VkDeviceSize bytes, VkDeviceSize offset = 0) const;
    // For host-visible buffers written in place through mapped(): makes
    // the writes visible to the device (non-coherent memory).
    void flush();
    template <class T>
    void write(std::span<const T> items) {
        write(items.data(), items.size_bytes());
    }

private:
    void release();
    Device* device_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = true;
};

// A typed view of a buffer, read in shaders as a uniform texel buffer
// (samplerBuffer / usamplerBuffer with texelFetch). On llvmpipe a texel
// fetch is one load per lane, where a storage-buffer read at a per-lane
// index is a loop over the lanes with a branch per lane and component.
using BufferView = Handle<VkBufferView, vkDestroyBufferView>;

// A view of the first `count` (>= 1) texels of `buffer` as `format`, one
// or four 32-bit components (R32 or R32G32B32A32, UINT or SFLOAT; any other
// is refused). Fails, naming `what`, when the
// device cannot read that format from a texel buffer or holds fewer texels
// in one, or the buffer is smaller.
Result<BufferView> create_texel_view(Device& device, const Buffer& buffer, VkFormat format, VkDeviceSize count,
                                     const std::string& what);

}  // namespace ptvk::vk
