// Surface and Swapchain: the window-system side of presenting. Both are
// move-only owners like the rest of engine/vk. The engine never touches a
// window library: the caller creates the VkSurfaceKHR (GLFW does it in the
// explorer) and hands it to Surface, which destroys it with the instance's
// vkDestroySurfaceKHR. A Surface must therefore die before the Device that
// owns the instance, and before the native window.
//
// The swapchain images are written by transfers only (the explorer copies
// CPU-composited pixels into them), so TRANSFER_DST is the one usage they
// must support; TRANSFER_SRC is added when the surface allows it, so that a
// presented image can be read back for checks.
#pragma once

#include "core/Result.hpp"
#include "vk/Device.hpp"
#include "vk/Handle.hpp"
#include "vk/Sync.hpp"

#include <cstdint>
#include <vector>

namespace ptvk::vk {

class Surface {
public:
    Surface() = default;
    // Adopts `surface`, created from `instance` by the window system.
    Surface(VkInstance instance, VkSurfaceKHR surface) : instance_(instance), surface_(surface) {}
    ~Surface() { reset(); }
    Surface(Surface&& o) noexcept;
    Surface& operator=(Surface&& o) noexcept;
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;

    void reset();
    VkSurfaceKHR handle() const { return surface_; }
    explicit operator bool() const { return surface_ != VK_NULL_HANDLE; }

private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

// Fails with a clear message when the device's one universal queue cannot
// present to `surface` (the engine has no separate present queue).
Result<void> check_present_support(const Device& device, VkSurfaceKHR surface);

// The extent a swapchain for `surface` gets now: the surface's current
// extent, or `window_extent` clamped to the surface limits when the surface
// leaves the choice to the application (currentExtent = 0xFFFFFFFF). A
// minimised window gives {0, 0}: no swapchain can be created then.
Result<VkExtent2D> surface_extent(const Device& device, VkSurfaceKHR surface, VkExtent2D window_extent);

struct SwapchainOptions {
    VkExtent2D window_extent{0, 0};  // the window's framebuffer size in pixels
    bool vsync = true;               // FIFO; otherwise MAILBOX, then IMMEDIATE, when offered
};

enum class PresentStatus {
    Ok,
    Suboptimal,   // still usable; recreate after this frame
    OutOfDate,    // recreate before the next acquire
    SurfaceLost,  // recreate the surface, then the swapchain
};

class Swapchain {
public:
    using SwapchainHandle = Handle<VkSwapchainKHR, vkDestroySwapchainKHR>;

    Swapchain() = default;
    // `old` (may be null) is retired by the new swapchain; the caller must
    // have waited until the device no longer uses its images.
    static Result<Swapchain> create(Device& device, VkSurfaceKHR surface, const SwapchainOptions& opts,
                                    VkSwapchainKHR old = VK_NULL_HANDLE);

    VkSwapchainKHR handle() const { return swapchain_; }
    explicit operator bool() const { return static_cast<bool>(swapchain_); }
    VkExtent2D extent() const { return extent_; }
    VkFormat format() const { return format_; }
    VkPresentModeKHR present_mode() const { return present_mode_; }
    VkImageUsageFlags usage() const { return usage_; }
    // Whether the images hold bytes in B, G, R, A order (else R, G, B, A).
    bool bgra() const { return bgra_; }
    std::uint32_t image_count() const { return static_cast<std::uint32_t>(images_.size()); }
    VkImage image(std::uint32_t index) const { return images_[index]; }
    // Signalled by the submission that writes image `index`, waited on by
    // its present. One per image: a present gives no signal of when it has
    // consumed its semaphore, but by the time the same image is acquired
    // again it has, so the semaphore can be signalled again then.
    VkSemaphore render_done(std::uint32_t index) const { return render_done_[index]; }

    struct Acquired {
        PresentStatus status = PresentStatus::Ok;
        std::uint32_t index = 0;  // valid for Ok and Suboptimal
    };
    // Acquires the next image, signalling `signal` when it may be written.
    // Errors other than the recoverable statuses (device lost, out of
    // memory) are returned as Errors.
    Result<Acquired> acquire(VkSemaphore signal);
    // Presents image `index` on the device's queue once render_done(index)
    // is signalled.
    Result<PresentStatus> present(std::uint32_t index);

private:
    Device* device_ = nullptr;
    SwapchainHandle swapchain_;
    VkExtent2D extent_{0, 0};
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
    VkImageUsageFlags usage_ = 0;
    bool bgra_ = true;
    std::vector<VkImage> images_;  // owned by the swapchain
    std::vector<Semaphore> render_done_;
};

}  // namespace ptvk::vk
