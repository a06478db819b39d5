// ExplorerPresenter: how the explorer's frames reach the window. PtRenderer
// renders into its own premultiplied RGBA32F target; each frame, read back,
// is composited over the scene background and sRGB encoded on the CPU by
// ImageIo's composite_srgb (the PNG writer's code), rounded to bytes as the
// PNG writer rounds them, and copied into the swapchain image by a transfer.
// So the window shows exactly the pixels of the PNG `ptvk render` writes for
// the same camera and size.
//
// The swapchain follows the window: it is recreated at the surface's extent
// when the window's size changes or a present reports it out of date, and a
// lost surface is created again from the window. A minimised (zero-sized)
// window has no swapchain until it is restored.
#pragma once

#include "core/Result.hpp"
#include "image/ImageIo.hpp"
#include "vk/Buffer.hpp"
#include "vk/Commands.hpp"
#include "vk/Device.hpp"
#include "vk/Swapchain.hpp"
#include "vk/Sync.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

struct GLFWwindow;

namespace ptvk::app {

// The 8-bit window image: `img` composited over `bg` and sRGB encoded by
// composite_srgb, rounded as write_png rounds, centred in `extent` on the
// background (they differ only between a resize and the renderer's rebuild).
void compose_window(const RgbaImage& img, VkExtent2D extent, bool bgra, const glm::dvec3& bg,
                    std::vector<std::uint8_t>& out);

class ExplorerPresenter {
public:
    // `vsync`: FIFO; else MAILBOX or IMMEDIATE when the surface offers them.
    ExplorerPresenter(vk::Device& device, GLFWwindow* window, bool vsync)
        : device_(device), window_(window), vsync_(vsync) {}
    ExplorerPresenter(const ExplorerPresenter&) = delete;
    ExplorerPresenter& operator=(const ExplorerPresenter&) = delete;

    // The surface, and the command buffer, fence and semaphore of the copy.
    Result<void> init();
    // Whether there is a swapchain to present to (false while minimised);
    // (re)creates it first when the window size changed or it went stale.
    Result<bool> ensure_swapchain();
    VkExtent2D extent() const { return swapchain_.extent(); }
    // The window was resized: recreate the swapchain before the next frame.
    void mark_stale() { stale_ = true; }
    // Shows `image` over `background`. With `window`, and when the swapchain
    // allows transfers from its images, the presented bytes are read back
    // into *window (opaque linear RGB); else *window is left alone.
    Result<void> present(const RgbaImage& image, const glm::dvec3& background, RgbaImage* window);

private:
    Result<void> create_surface();
    Result<void> recreate_surface();
    Result<void> create_swapchain(VkExtent2D window_extent);
    void record_copy(VkImage image, VkExtent2D e, bool readback);
    Result<void> submit_copy(std::uint32_t image_index);
    void read_window(VkExtent2D e, RgbaImage& out) const;

    vk::Device& device_;
    GLFWwindow* window_;
    bool vsync_;
    // Declared before what uses them: members are destroyed in reverse, and
    // the swapchain must go before the surface.
    vk::Surface surface_;
    vk::Swapchain swapchain_;
    vk::CommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    vk::Fence fence_;
    vk::Semaphore acquired_;
    vk::Buffer staging_;
    vk::Buffer window_readback_;
    std::vector<std::uint8_t> window_bytes_;
    VkExtent2D swapchain_window_{0, 0};  // the window size the swapchain was created for
    bool stale_ = false;
    bool surface_lost_ = false;
};

}  // namespace ptvk::app
