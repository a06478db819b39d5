#include "vk/Buffer.hpp"

#include "vk/Check.hpp"

#include <utility>

namespace ptvk::vk {

Result<Buffer> Buffer::create(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
                              const std::string& purpose) {
    Buffer b;
    b.device_ = &device;
    b.size_ = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size == 0 ? 4 : size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    PTVK_VK_TRY(vkCreateBuffer(device, &info, nullptr, &b.buffer_), "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, b.buffer_, &req);
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (use) {
        case MemoryUse::DeviceLocal: required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
        case MemoryUse::Upload:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            break;
        case MemoryUse::Readback:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            break;
    }
    VkMemoryPropertyFlags got = 0;
    PTVK_TRY(b.memory_, device.memory().allocate(req, required, preferred, purpose, &got));
    PTVK_VK_TRY(vkBindBufferMemory(device, b.buffer_, b.memory_, 0), "vkBindBufferMemory");
    if (use != MemoryUse::DeviceLocal) {
        PTVK_VK_TRY(vkMapMemory(device, b.memory_, 0, VK_WHOLE_SIZE, 0, &b.mapped_), "vkMapMemory");
        b.coherent_ = (got & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    }
    return b;
}

void Buffer::write(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
    flush();
}

void Buffer::flush() {
    // The whole mapping: a sub-range would have to be aligned to
    // nonCoherentAtomSize.
    if (!coherent_) {
        VkMappedMemoryRange r{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
        r.memory = memory_;
        r.size = VK_WHOLE_SIZE;
        PTVK_VK_CHECK(vkFlushMappedMemoryRanges(*device_, 1, &r));
    }
}

void Buffer::read(void* data, VkDeviceSize bytes, VkDeviceSize offset) const {
    if (!coherent_) {
        VkMappedMemoryRange r{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
        r.memory = memory_;
        r.size = VK_WHOLE_SIZE;
        PTVK_VK_CHECK(vkInvalidateMappedMemoryRanges(*device_, 1, &r));
    }
    std::memcpy(data, static_cast<const char*>(mapped_) + offset, bytes);
}

void Buffer::release() {
    if (!device_) return;
    if (buffer_) vkDestroyBuffer(*device_, buffer_, nullptr);
    if (memory_) device_->memory().free(memory_);
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& o) noexcept
    : device_(o.device_), buffer_(std::exchange(o.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(o.memory_, VK_NULL_HANDLE)), size_(o.size_), mapped_(std::exchange(o.mapped_, nullptr)),
      coherent_(o.coherent_) {}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        release();
        device_ = o.device_;
        buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
        size_ = o.size_;
        mapped_ = std::exchange(o.mapped_, nullptr);
        coherent_ = o.coherent_;
    }
    return *this;
}

namespace {
// Bytes per texel of the formats the shaders read as texel buffers; 0 for
// any other.
VkDeviceSize texel_bytes(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R32_SFLOAT: return 4;
    case VK_FORMAT_R32G32B32A32_UINT:
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    default: return 0;
    }
}
}  // namespace

Result<BufferView> create_texel_view(Device& device, const Buffer& buffer, VkFormat format, VkDeviceSize count,
                                     const std::string& what) {
    const VkDeviceSize bytes = texel_bytes(format);
    if (bytes == 0)
        return Error{what + ": format " + std::to_string(int(format)) + " is not a 32-bit texel buffer format"};
    VkFormatProperties fp{};
    vkGetPhysicalDeviceFormatProperties(device.physical(), format, &fp);
    if (!(fp.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT))
        return Error{"'" + device.info().name + "' cannot read " + what +
                     " from a uniform texel buffer (VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT for format " +
                     std::to_string(int(format)) + ")"};
    const VkDeviceSize most = device.limits().maxTexelBufferElements;
    if (count > most)
        return Error{what + ": " + std::to_string(count) + " records, more than the " + std::to_string(most) +
                     " texels '" + device.info().name + "' holds in one texel buffer (maxTexelBufferElements)"};
    if (count == 0 || count * bytes > buffer.size())
        return Error{what + ": a texel view of " + std::to_string(count) + " " + std::to_string(bytes) +
                     "-byte texels over a " + std::to_string(buffer.size()) + "-byte buffer"};
    VkBufferViewCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    ci.buffer = buffer.handle();
    ci.format = format;
    ci.offset = 0;
    ci.range = count * bytes;
    VkBufferView view = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateBufferView(device, &ci, nullptr, &view), "vkCreateBufferView");
    return BufferView(device, view);
}

}  // namespace ptvk::vk
