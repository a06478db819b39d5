#include "vk/Image.hpp"

#include "vk/Check.hpp"

#include <utility>

namespace ptvk::vk {

std::uint32_t format_bytes(VkFormat f) {
    switch (f) {
        case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
        case VK_FORMAT_R16G16B16A16_SFLOAT: return 8;
        case VK_FORMAT_R32G32_SFLOAT: return 8;
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_R32_UINT:
        case VK_FORMAT_D32_SFLOAT:
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_B8G8R8A8_UNORM: return 4;
        default: return 0;
    }
}

Result<Image> Image::create(Device& device, const ImageDesc& desc, const std::string& purpose) {
    Image img;
    img.device_ = &device;
    img.desc_ = desc;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = desc.type;
    info.format = desc.format;
    info.extent = {desc.width, desc.type == VK_IMAGE_TYPE_1D ? 1u : desc.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = desc.host_mapped ? VK_IMAGE_TILING_LINEAR : VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    PTVK_VK_TRY(vkCreateImage(device, &info, nullptr, &img.image_), "vkCreateImage");
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, img.image_, &req);
    VkMemoryPropertyFlags got = 0;
    PTVK_TRY(img.memory_, desc.host_mapped
                              ? device.memory().allocate(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                                                         VK_MEMORY_PROPERTY_HOST_CACHED_BIT, purpose, &got)
                              : device.memory().allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, purpose));
    PTVK_VK_TRY(vkBindImageMemory(device, img.image_, img.memory_, 0), "vkBindImageMemory");
    if (desc.host_mapped) {
        void* p = nullptr;
        PTVK_VK_TRY(vkMapMemory(device, img.memory_, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory");
        const VkImageSubresource sub{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0};
        VkSubresourceLayout layout{};
        vkGetImageSubresourceLayout(device, img.image_, &sub, &layout);
        img.mapped_ = static_cast<const char*>(p) + layout.offset;
        img.row_pitch_ = layout.rowPitch;
        img.coherent_ = (got & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    }
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = img.image_;
    vi.viewType = desc.type == VK_IMAGE_TYPE_1D ? VK_IMAGE_VIEW_TYPE_1D : VK_IMAGE_VIEW_TYPE_2D;
    vi.format = desc.format;
    vi.subresourceRange = {desc.format == VK_FORMAT_D32_SFLOAT ? VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT)
                                                               : VkImageAspectFlags(VK_IMAGE_ASPECT_COLOR_BIT),
                           0, 1, 0, 1};
    PTVK_VK_TRY(vkCreateImageView(device, &vi, nullptr, &img.view_), "vkCreateImageView");
    return img;
}

void Image::invalidate() const {
    if (coherent_ || !memory_) return;
    VkMappedMemoryRange r{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    r.memory = memory_;
    r.size = VK_WHOLE_SIZE;
    PTVK_VK_CHECK(vkInvalidateMappedMemoryRanges(*device_, 1, &r));
}

bool linear_attachments_mappable(Device& device, VkFormat format, std::uint32_t width, std::uint32_t height) {
    if (device.info().type != "cpu") return false;
    VkImageFormatProperties props{};
    const VkResult r = vkGetPhysicalDeviceImageFormatProperties(
        device.physical(), format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_LINEAR,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 0, &props);
    return r == VK_SUCCESS && width <= props.maxExtent.width && height <= props.maxExtent.height;
}

void Image::release() {
    if (!device_) return;
    if (view_) vkDestroyImageView(*device_, view_, nullptr);
    if (image_) vkDestroyImage(*device_, image_, nullptr);
    if (memory_) device_->memory().free(memory_);
    view_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
}

Image::~Image() { release(); }

Image::Image(Image&& o) noexcept
    : device_(o.device_), desc_(o.desc_), image_(std::exchange(o.image_, VK_NULL_HANDLE)),
      view_(std::exchange(o.view_, VK_NULL_HANDLE)), memory_(std::exchange(o.memory_, VK_NULL_HANDLE)),
      mapped_(std::exchange(o.mapped_, nullptr)), row_pitch_(o.row_pitch_), coherent_(o.coherent_) {}

Image& Image::operator=(Image&& o) noexcept {
    if (this != &o) {
        release();
        device_ = o.device_;
        desc_ = o.desc_;
        image_ = std::exchange(o.image_, VK_NULL_HANDLE);
        view_ = std::exchange(o.view_, VK_NULL_HANDLE);
        memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
        mapped_ = std::exchange(o.mapped_, nullptr);
        row_pitch_ = o.row_pitch_;
        coherent_ = o.coherent_;
    }
    return *this;
}

namespace {
Result<Sampler> create_clamp_sampler(Device& device, VkFilter filter) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = filter;
    si.minFilter = filter;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    si.maxLod = 0.0f;
    VkSampler s = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateSampler(device, &si, nullptr, &s), "vkCreateSampler");
    return Sampler(device, s);
}
}  // namespace

Result<Sampler> create_linear_clamp_sampler(Device& device) { return create_clamp_sampler(device, VK_FILTER_LINEAR); }
Result<Sampler> create_nearest_clamp_sampler(Device& device) { return create_clamp_sampler(device, VK_FILTER_NEAREST); }

}  // namespace ptvk::vk
