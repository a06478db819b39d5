#include "app/ExplorerPresenter.hpp"

#include "app/Explorer.hpp"
#include "vk/Check.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cmath>
#include <string>

namespace ptvk::app {

namespace {

// sRGB byte -> linear, the inverse of ImageIo's linear_to_srgb (IEC 61966-2-1).
double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

}  // namespace

void compose_window(const RgbaImage& img, VkExtent2D extent, bool bgra, const glm::dvec3& bg,
                    std::vector<std::uint8_t>& out) {
    out.resize(std::size_t(extent.width) * extent.height * 4);
    const float clear[4] = {0, 0, 0, 0};
    const glm::dvec3 back = composite_srgb(clear, bg);
    const std::int64_t ox = (std::int64_t(extent.width) - std::int64_t(img.width)) / 2;
    const std::int64_t oy = (std::int64_t(extent.height) - std::int64_t(img.height)) / 2;
    const int r = bgra ? 2 : 0, b = bgra ? 0 : 2;
    for (std::uint32_t y = 0; y < extent.height; ++y) {
        const std::int64_t sy = std::int64_t(y) - oy;
        for (std::uint32_t x = 0; x < extent.width; ++x) {
            const std::int64_t sx = std::int64_t(x) - ox;
            const bool inside = sx >= 0 && sy >= 0 && sx < std::int64_t(img.width) && sy < std::int64_t(img.height);
            const glm::dvec3 c =
                inside ? composite_srgb(&img.pixels[4 * (std::size_t(sy) * img.width + std::size_t(sx))], bg) : back;
            std::uint8_t* px = &out[4 * (std::size_t(y) * extent.width + x)];
            px[r] = srgb_byte(c.r);
            px[1] = srgb_byte(c.g);
            px[b] = srgb_byte(c.b);
            px[3] = 255;
        }
    }
}

Result<void> ExplorerPresenter::create_surface() {
    VkSurfaceKHR s = VK_NULL_HANDLE;
    const VkResult r = glfwCreateWindowSurface(device_.instance(), window_, nullptr, &s);
    if (r != VK_SUCCESS)
        return Error{"cannot create a Vulkan surface for the window: " + std::string(vk::result_name(r)) +
                     (glfw_error().empty() ? "" : " (" + glfw_error() + ")")};
    surface_ = vk::Surface(device_.instance(), s);
    return vk::check_present_support(device_, surface_.handle());
}

Result<void> ExplorerPresenter::init() {
    PTVK_CHECK_OK(create_surface());
    PTVK_TRY(pool_, vk::CommandPool::create(device_));
    PTVK_TRY(cmd_, pool_.allocate());
    PTVK_TRY(fence_, vk::create_fence(device_));
    PTVK_TRY(acquired_, vk::create_semaphore(device_));
    return success();
}

Result<void> ExplorerPresenter::recreate_surface() {
    device_.wait_idle();
    swapchain_ = vk::Swapchain();
    surface_.reset();
    PTVK_CHECK_OK(create_surface());
    surface_lost_ = false;
    stale_ = true;
    return success();
}

Result<bool> ExplorerPresenter::ensure_swapchain() {
    if (surface_lost_) PTVK_CHECK_OK(recreate_surface());
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    if (fw <= 0 || fh <= 0) return false;
    const VkExtent2D window_extent{static_cast<std::uint32_t>(fw), static_cast<std::uint32_t>(fh)};
    // Compared with the window size the swapchain was made for, not with its
    // extent: a surface may fix an extent of its own.
    if (swapchain_ && !stale_ && swapchain_window_.width == window_extent.width &&
        swapchain_window_.height == window_extent.height)
        return true;
    PTVK_TRY(const VkExtent2D extent, vk::surface_extent(device_, surface_.handle(), window_extent));
    if (extent.width == 0 || extent.height == 0) return false;
    PTVK_CHECK_OK(create_swapchain(window_extent));
    return true;
}

Result<void> ExplorerPresenter::create_swapchain(VkExtent2D window_extent) {
    // The old swapchain's images may still be read by a present or written
    // by the last copy.
    device_.wait_idle();
    vk::SwapchainOptions so;
    so.window_extent = window_extent;
    so.vsync = vsync_;
    PTVK_TRY(vk::Swapchain fresh, vk::Swapchain::create(device_, surface_.handle(), so, swapchain_.handle()));
    swapchain_ = std::move(fresh);
    swapchain_window_ = window_extent;
    stale_ = false;
    const VkDeviceSize bytes = VkDeviceSize(swapchain_.extent().width) * swapchain_.extent().height * 4;
    if (staging_.size() == bytes) return success();
    staging_ = vk::Buffer();
    PTVK_TRY(staging_, vk::Buffer::create(device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::Upload,
                                          "explorer_staging"));
    window_readback_ = vk::Buffer();
    if (swapchain_.usage() & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) {
        PTVK_TRY(window_readback_, vk::Buffer::create(device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                      vk::MemoryUse::Readback, "explorer_window_readback"));
    }
    return success();
}

// The staging bytes into the swapchain image (and, with `readback`, the
// image back into window_readback_), leaving it ready to present.
void ExplorerPresenter::record_copy(VkImage img, VkExtent2D e, bool readback) {
    vk::begin_commands(cmd_);
    // The first scope starts at the copy stage, where the submission
    // waits for the acquire semaphore.
    vk::image_barrier(cmd_, img, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {e.width, e.height, 1};
    vkCmdCopyBufferToImage(cmd_, staging_, img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    VkAccessFlags2 last_access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    if (readback) {
        vk::image_barrier(cmd_, img, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        vkCmdCopyImageToBuffer(cmd_, img, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, window_readback_, 1, &region);
        vk::memory_barrier(cmd_, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        last_access = VK_ACCESS_2_TRANSFER_READ_BIT;
    }
    // The render-done semaphore makes the writes visible to the present.
    vk::image_barrier(cmd_, img, layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COPY_BIT, last_access,
                      VK_PIPELINE_STAGE_2_NONE, 0);
    vk::end_commands(cmd_);
}

// Submits the recorded copy: it waits for the acquire and signals the image's
// render-done semaphore, which the present waits for.
Result<void> ExplorerPresenter::submit_copy(std::uint32_t image_index) {
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = acquired_;
    wait.stageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = swapchain_.render_done(image_index);
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo ci{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    ci.commandBuffer = cmd_;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.waitSemaphoreInfoCount = 1;
    si.pWaitSemaphoreInfos = &wait;
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &ci;
    si.signalSemaphoreInfoCount = 1;
    si.pSignalSemaphoreInfos = &signal;
    PTVK_VK_TRY(vkQueueSubmit2(device_.queue(), 1, &si, fence_), "vkQueueSubmit2 (present copy)");
    return success();
}

void ExplorerPresenter::read_window(VkExtent2D e, RgbaImage& out) const {
    std::vector<std::uint8_t> bytes(window_bytes_.size());
    window_readback_.read(bytes.data(), bytes.size());
    const int r = swapchain_.bgra() ? 2 : 0, b = swapchain_.bgra() ? 0 : 2;
    const int order[3] = {r, 1, b};
    out = RgbaImage{e.width, e.height, std::vector<float>(std::size_t(e.width) * e.height * 4)};
    for (std::size_t i = 0; i < std::size_t(e.width) * e.height; ++i) {
        for (int c = 0; c < 3; ++c)
            out.pixels[4 * i + std::size_t(c)] =
                static_cast<float>(srgb_to_linear(bytes[4 * i + std::size_t(order[c])] / 255.0));
        out.pixels[4 * i + 3] = 1.0f;
    }
}

Result<void> ExplorerPresenter::present(const RgbaImage& image, const glm::dvec3& background, RgbaImage* window) {
    if (image.pixels.empty()) return success();
    // Each pass either presents or marks the swapchain (or the surface) for
    // recreation; a few passes cover a resize racing the recreation.
    for (int attempt = 0; attempt < 4; ++attempt) {
        PTVK_TRY(const bool presentable, ensure_swapchain());
        if (!presentable) return success();
        PTVK_TRY(const vk::Swapchain::Acquired acq, swapchain_.acquire(acquired_));
        if (acq.status == vk::PresentStatus::OutOfDate) {
            stale_ = true;
            continue;
        }
        if (acq.status == vk::PresentStatus::SurfaceLost) {
            surface_lost_ = true;
            continue;
        }
        const VkExtent2D e = swapchain_.extent();
        compose_window(image, e, swapchain_.bgra(), background, window_bytes_);
        staging_.write(window_bytes_.data(), window_bytes_.size());
        const bool readback = window && window_readback_.handle() != VK_NULL_HANDLE;
        PTVK_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
        record_copy(swapchain_.image(acq.index), e, readback);
        PTVK_CHECK_OK(submit_copy(acq.index));
        PTVK_TRY(const vk::PresentStatus ps, swapchain_.present(acq.index));
        // The staging buffer is rewritten and the acquire semaphore reused
        // next frame: both need this submission finished.
        vk::wait_fence(device_, fence_);
        if (acq.status == vk::PresentStatus::Suboptimal || ps == vk::PresentStatus::Suboptimal ||
            ps == vk::PresentStatus::OutOfDate)
            stale_ = true;
        if (ps == vk::PresentStatus::SurfaceLost) surface_lost_ = true;
        if (readback) read_window(e, *window);
        return success();
    }
    return Error{"the swapchain stayed out of date after being recreated 4 times"};
}

}  // namespace ptvk::app
