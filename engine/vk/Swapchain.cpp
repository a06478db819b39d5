#include "vk/Swapchain.hpp"

#include "vk/Check.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace ptvk::vk {

Surface::Surface(Surface&& o) noexcept
    : instance_(o.instance_), surface_(std::exchange(o.surface_, VK_NULL_HANDLE)) {}

Surface& Surface::operator=(Surface&& o) noexcept {
    if (this != &o) {
        reset();
        instance_ = o.instance_;
        surface_ = std::exchange(o.surface_, VK_NULL_HANDLE);
    }
    return *this;
}

void Surface::reset() {
    if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance_, surface_, nullptr);
    surface_ = VK_NULL_HANDLE;
}

Result<void> check_present_support(const Device& device, VkSurfaceKHR surface) {
    VkBool32 supported = VK_FALSE;
    PTVK_VK_TRY(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.queue_family(), surface, &supported),
                "vkGetPhysicalDeviceSurfaceSupportKHR");
    if (!supported)
        return Error{"device '" + device.info().name + "': queue family " + std::to_string(device.queue_family()) +
                     " cannot present to this window (try another --device)"};
    return success();
}

Result<VkExtent2D> surface_extent(const Device& device, VkSurfaceKHR surface, VkExtent2D window_extent) {
    VkSurfaceCapabilitiesKHR caps;
    PTVK_VK_TRY(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical(), surface, &caps),
                "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    // 0xFFFFFFFF: "the surface size will be determined by the extent of a
    // swapchain targeting the surface" (VkSurfaceCapabilitiesKHR).
    if (caps.currentExtent.width != 0xFFFFFFFFu) return caps.currentExtent;
    if (window_extent.width == 0 || window_extent.height == 0) return VkExtent2D{0, 0};
    return VkExtent2D{std::clamp(window_extent.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                      std::clamp(window_extent.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
}

namespace {

struct FormatChoice {
    VkSurfaceFormatKHR format{};
    bool bgra = true;
};

// The explorer writes sRGB-encoded 8-bit bytes by transfer, which copies raw
// bytes whatever the format; both the _SRGB and the _UNORM formats in the
// SRGB_NONLINEAR colour space show those bytes as sRGB. _SRGB comes first
// because it states what the bytes are.
Result<FormatChoice> choose_format(const Device& device, VkSurfaceKHR surface) {
    std::uint32_t n = 0;
    PTVK_VK_TRY(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &n, nullptr),
                "vkGetPhysicalDeviceSurfaceFormatsKHR");
    std::vector<VkSurfaceFormatKHR> formats(n);
    PTVK_VK_TRY(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &n, formats.data()),
                "vkGetPhysicalDeviceSurfaceFormatsKHR");
    formats.resize(n);
    const std::pair<VkFormat, bool> wanted[] = {
        {VK_FORMAT_B8G8R8A8_SRGB, true},
        {VK_FORMAT_B8G8R8A8_UNORM, true},
        {VK_FORMAT_R8G8B8A8_SRGB, false},
        {VK_FORMAT_R8G8B8A8_UNORM, false},
    };
    for (const auto& [fmt, bgra] : wanted)
        for (const auto& f : formats)
            if (f.format == fmt && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return FormatChoice{f, bgra};
    std::string have;
    for (const auto& f : formats)
        have += (have.empty() ? "" : ", ") + std::to_string(int(f.format)) + "/" + std::to_string(int(f.colorSpace));
    return Error{"the window surface offers no 8-bit RGBA/BGRA format in the sRGB colour space (format/colour space: " +
                 (have.empty() ? std::string("none") : have) + ")"};
}

Result<VkPresentModeKHR> choose_present_mode(const Device& device, VkSurfaceKHR surface, bool vsync) {
    // FIFO is the one mode every surface must support.
    if (vsync) return VK_PRESENT_MODE_FIFO_KHR;
    std::uint32_t n = 0;
    PTVK_VK_TRY(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical(), surface, &n, nullptr),
                "vkGetPhysicalDeviceSurfacePresentModesKHR");
    std::vector<VkPresentModeKHR> modes(n);
    PTVK_VK_TRY(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical(), surface, &n, modes.data()),
                "vkGetPhysicalDeviceSurfacePresentModesKHR");
    modes.resize(n);
    for (VkPresentModeKHR m : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
        if (std::find(modes.begin(), modes.end(), m) != modes.end()) return m;
    return VK_PRESENT_MODE_FIFO_KHR;
}

VkCompositeAlphaFlagBitsKHR choose_composite_alpha(VkCompositeAlphaFlagsKHR supported) {
    // The explorer composites over the scene background itself; the window
    // must not blend with what lies behind it.
    for (VkCompositeAlphaFlagBitsKHR a : {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
                                          VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
                                          VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (supported & a) return a;
    return VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
}

PresentStatus status_of(VkResult r) {
    switch (r) {
        case VK_SUBOPTIMAL_KHR: return PresentStatus::Suboptimal;
        case VK_ERROR_OUT_OF_DATE_KHR: return PresentStatus::OutOfDate;
        case VK_ERROR_SURFACE_LOST_KHR: return PresentStatus::SurfaceLost;
        default: return PresentStatus::Ok;
    }
}

bool recoverable(VkResult r) {
    return r == VK_SUCCESS || r == VK_SUBOPTIMAL_KHR || r == VK_ERROR_OUT_OF_DATE_KHR ||
           r == VK_ERROR_SURFACE_LOST_KHR;
}

}  // namespace

Result<Swapchain> Swapchain::create(Device& device, VkSurfaceKHR surface, const SwapchainOptions& opts,
                                    VkSwapchainKHR old) {
    PTVK_CHECK_OK(check_present_support(device, surface));
    VkSurfaceCapabilitiesKHR caps;
    PTVK_VK_TRY(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical(), surface, &caps),
                "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    PTVK_TRY(const VkExtent2D extent, surface_extent(device, surface, opts.window_extent));
    if (extent.width == 0 || extent.height == 0)
        return Error{"cannot create a swapchain for a zero-sized (minimised) window"};
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        return Error{"the window surface does not allow transfer writes into its images (TRANSFER_DST)"};
    PTVK_TRY(const FormatChoice fmt, choose_format(device, surface));
    PTVK_TRY(const VkPresentModeKHR mode, choose_present_mode(device, surface, opts.vsync));

    Swapchain s;
    s.device_ = &device;
    s.extent_ = extent;
    s.format_ = fmt.format.format;
    s.present_mode_ = mode;
    s.bgra_ = fmt.bgra;
    s.usage_ = VK_IMAGE_USAGE_TRANSFER_DST_BIT | (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);

    // One image more than the minimum, so that acquiring never waits for the
    // presentation engine to release the image it is showing.
    std::uint32_t count = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    ci.surface = surface;
    ci.minImageCount = count;
    ci.imageFormat = fmt.format.format;
    ci.imageColorSpace = fmt.format.colorSpace;
    ci.imageExtent = extent;
    ci.imageArrayLayers = 1;
    ci.imageUsage = s.usage_;
    ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.preTransform = caps.currentTransform;
    ci.compositeAlpha = choose_composite_alpha(caps.supportedCompositeAlpha);
    ci.presentMode = mode;
    ci.clipped = VK_TRUE;
    ci.oldSwapchain = old;
    VkSwapchainKHR sc = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateSwapchainKHR(device, &ci, nullptr, &sc), "vkCreateSwapchainKHR");
    s.swapchain_ = SwapchainHandle(device, sc);

    std::uint32_t n = 0;
    PTVK_VK_TRY(vkGetSwapchainImagesKHR(device, sc, &n, nullptr), "vkGetSwapchainImagesKHR");
    s.images_.resize(n);
    PTVK_VK_TRY(vkGetSwapchainImagesKHR(device, sc, &n, s.images_.data()), "vkGetSwapchainImagesKHR");
    s.images_.resize(n);
    s.render_done_.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        PTVK_TRY(Semaphore sem, create_semaphore(device));
        s.render_done_.push_back(std::move(sem));
    }
    return s;
}

Result<Swapchain::Acquired> Swapchain::acquire(VkSemaphore signal) {
    Acquired a;
    const VkResult r = vkAcquireNextImageKHR(*device_, swapchain_, UINT64_MAX, signal, VK_NULL_HANDLE, &a.index);
    if (!recoverable(r)) return vk_error(r, "vkAcquireNextImageKHR");
    a.status = status_of(r);
    return a;
}

Result<PresentStatus> Swapchain::present(std::uint32_t index) {
    VkSwapchainKHR sc = swapchain_;
    VkSemaphore wait = render_done_[index];
    VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    pi.waitSemaphoreCount = 1;
    pi.pWaitSemaphores = &wait;
    pi.swapchainCount = 1;
    pi.pSwapchains = &sc;
    pi.pImageIndices = &index;
    const VkResult r = vkQueuePresentKHR(device_->queue(), &pi);
    if (!recoverable(r)) return vk_error(r, "vkQueuePresentKHR");
    return status_of(r);
}

}  // namespace ptvk::vk
