// `ptvk explore SCENE.json`: the scene in a window, driven by mouse and keys.
//
// Presenting: PtRenderer renders into its own premultiplied RGBA32F target;
// each frame is read back, composited over the scene background and sRGB
// encoded on the CPU by ImageIo's composite_srgb (the PNG writer's code),
// rounded to bytes as the PNG writer rounds them, and copied into the
// swapchain image by a transfer. So the window shows exactly the pixels of
// the PNG `ptvk render` writes for the same camera and size.
//
// Resizing rerenders at the new size: the swapchain is recreated at the
// surface's extent and the renderer is rebuilt at that size (as `ptvk render
// --set image.width=W --set image.height=H` would render). Between a resize
// and the rebuild the image is centred on the background. A minimised
// (zero-sized) window renders nothing until it is restored; an out-of-date
// swapchain is recreated, a lost surface is created again from the window.
//
// The interaction policy is the paper's (Marroquim et al. 2006, 3.2): while
// the camera moves the adaptive sorter uses its bucket sort; once the camera
// has rested for --still-ms, one more frame is rendered with the exact sort.
// Changing colouring or sorter rebuilds the renderer from the modified scene
// (it creates only what that scene needs); the mesh is loaded once. The
// transfer function and its opacity scale change through
// PtRenderer::set_transfer_function, which re-uploads only the 1D texture.
//
// The scripted mode (--frames N) drives the same loop without waiting for
// input, prints one line per frame and the final camera, and writes the last
// frame as a screenshot: the CLI tests run it under Xvfb.
#include "app/Cli.hpp"
#include "app/ExplorerCamera.hpp"
#include "core/TextReader.hpp"
#include "image/ImageIo.hpp"
#include "pt/Sorter.hpp"
#include "render/PtRenderer.hpp"
#include "scene/SceneContext.hpp"
#include "vk/Buffer.hpp"
#include "vk/Check.hpp"
#include "vk/Commands.hpp"
#include "vk/Swapchain.hpp"
#include "vk/Sync.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ptvk::app {

const char* explore_keys_help() {
    return "explorer keys (ptvk explore):\n"
           "  left drag                  orbit about the target\n"
           "  right/middle or shift+left drag   pan\n"
           "  scroll                     zoom\n"
           "  c                          switch colouring: average / partial pre-integration\n"
           "  s                          next sorter: adaptive, bucket, exact, radix, gpu-radix\n"
           "  t                          next transfer-function preset (the scene's first)\n"
           "  + / -                      opacity scale up / down (x1.25)\n"
           "  r                          reset the view to the scene camera\n"
           "  p                          save a screenshot of the current frame (PNG + EXR)\n"
           "  v                          print the camera as a scene-file snippet\n"
           "  h                          print these keys\n"
           "  q, Esc                     quit\n";
}

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* k_usage =
    "usage: ptvk explore SCENE.json [--set k=v] [--data DIR] [--device D] [--validate] [-q]\n"
    "                   [--frames N [--orbit] [--keys KEYS] [--resize WxH]] [--screenshot STEM]\n"
    "                   [--still-ms MS] [--no-vsync] [--verbose]\n";
const char* k_options =
    "options:\n"
    "  --frames N         scripted: render N frames without waiting for input, print one line per\n"
    "                     frame and the final camera, then exit\n"
    "  --orbit            scripted: orbit a quarter turn over the first frames, then hold still\n"
    "                     for the last max(2, N/4) frames (bucket sort while moving, then exact)\n"
    "  --keys KEYS        scripted: press the key KEYS[i] before frame i (the characters below)\n"
    "  --resize WxH       scripted: resize the window before frame N/2\n"
    "  --screenshot STEM  screenshots go to STEM_NNN.png/.exr (default ptvk_explore); scripted: the\n"
    "                     last frame to STEM.png and STEM.exr, and the presented window read back\n"
    "                     from the swapchain to STEM.window.exr (opaque linear RGB)\n"
    "  --still-ms MS      rest before the exact-sort frame (default 150)\n"
    "  --no-vsync         present with MAILBOX or IMMEDIATE when offered (default FIFO)\n"
    "  --verbose          print the per-frame line in the interactive mode too\n";

// ------------------------------------------------------------------ GLFW

std::string g_glfw_error;
void on_glfw_error(int /*code*/, const char* text) { g_glfw_error = text ? text : "unknown error"; }

struct GlfwLibrary {
    bool ok = false;
    GlfwLibrary() {
        glfwSetErrorCallback(on_glfw_error);
        ok = glfwInit() == GLFW_TRUE;
    }
    ~GlfwLibrary() {
        if (ok) glfwTerminate();
    }
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

struct WindowDeleter {
    void operator()(GLFWwindow* w) const { glfwDestroyWindow(w); }
};
using WindowPtr = std::unique_ptr<GLFWwindow, WindowDeleter>;

// What the GLFW callbacks collected since the last frame.
struct Input {
    std::vector<unsigned> chars;  // typed characters, in order
    bool escape = false;
    bool orbiting = false, panning = false;
    double last_x = 0, last_y = 0;
    double orbit_dx = 0, orbit_dy = 0, pan_dx = 0, pan_dy = 0, scroll = 0;
    bool resized = false, refresh = false;
};

// Null once the explorer that owns the Input is gone (the window outlives it).
Input* input_of(GLFWwindow* w) { return static_cast<Input*>(glfwGetWindowUserPointer(w)); }

void on_char(GLFWwindow* w, unsigned codepoint) {
    if (Input* in = input_of(w)) in->chars.push_back(codepoint);
}
void on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
    Input* in = input_of(w);
    if (in && key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) in->escape = true;
}
void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
    Input* pin = input_of(w);
    if (!pin) return;
    Input& in = *pin;
    if (action == GLFW_PRESS) {
        glfwGetCursorPos(w, &in.last_x, &in.last_y);
        if (button == GLFW_MOUSE_BUTTON_LEFT && !(mods & GLFW_MOD_SHIFT)) in.orbiting = true;
        else in.panning = true;
    } else if (action == GLFW_RELEASE) {
        in.orbiting = in.panning = false;
    }
}
void on_cursor(GLFWwindow* w, double x, double y) {
    Input* pin = input_of(w);
    if (!pin) return;
    Input& in = *pin;
    if (in.orbiting) {
        in.orbit_dx += x - in.last_x;
        in.orbit_dy += y - in.last_y;
    } else if (in.panning) {
        in.pan_dx += x - in.last_x;
        in.pan_dy += y - in.last_y;
    }
    in.last_x = x;
    in.last_y = y;
}
void on_scroll(GLFWwindow* w, double /*dx*/, double dy) {
    if (Input* in = input_of(w)) in->scroll += dy;
}
void on_framebuffer_size(GLFWwindow* w, int, int) {
    if (Input* in = input_of(w)) in->resized = true;
}
void on_refresh(GLFWwindow* w) {
    if (Input* in = input_of(w)) in->refresh = true;
}

// ------------------------------------------------------------------ settings

struct ExploreOptions {
    std::uint32_t frames = 0;  // 0 = interactive
    bool orbit = false;
    std::string keys;
    std::optional<VkExtent2D> resize;
    fs::path screenshot;       // stem; "" = ptvk_explore
    double still_ms = 150.0;
    bool vsync = true;
    bool verbose = false;
    bool quiet = false;
};

struct TfPreset {
    std::string name;
    TransferFunction tf;
};

// The scene's TF first, then a few built-in ones over the normalized domain.
// Their extinctions are relative to the scene TF's largest tau (per world
// unit), so a preset is about as opaque as the scene's on any mesh size.
std::vector<TfPreset> make_tf_presets(const TransferFunction& scene_tf) {
    double tau_max = 0;
    for (const auto& p : scene_tf.points) tau_max = std::max(tau_max, p.tau);
    if (!(tau_max > 0)) tau_max = 1.0;
    auto preset = [&](std::string name, std::vector<TfPoint> points) {
        TransferFunction tf;
        tf.normalized = true;
        tf.resolution = scene_tf.resolution;
        for (auto& p : points) p.tau *= tau_max;
        tf.points = std::move(points);
        return TfPreset{std::move(name), std::move(tf)};
    };
    std::vector<TfPreset> out;
    out.push_back({"scene", scene_tf});
    out.push_back(preset("grey ramp", {{0.0, {0, 0, 0}, 0.0}, {1.0, {1, 1, 1}, 1.0}}));
    out.push_back(preset("hot", {{0.0, {0, 0, 0}, 0.0}, {0.35, {0.9, 0.1, 0.0}, 0.2},
                                 {0.7, {1.0, 0.8, 0.1}, 0.5}, {1.0, {1, 1, 1}, 1.0}}));
    out.push_back(preset("cool-warm", {{0.0, {0.23, 0.30, 0.75}, 0.3}, {0.5, {0.86, 0.86, 0.86}, 0.02},
                                       {1.0, {0.71, 0.02, 0.15}, 1.0}}));
    out.push_back(preset("iso band 0.5", {{0.0, {0.2, 0.4, 1.0}, 0.0}, {0.44, {0.2, 0.4, 1.0}, 0.0},
                                          {0.5, {1.0, 0.9, 0.3}, 2.0}, {0.56, {1.0, 0.3, 0.2}, 0.0},
                                          {1.0, {1.0, 0.3, 0.2}, 0.0}}));
    return out;
}

// adaptive first (the explorer's policy), then the fixed sorters, with the
// slab count of the scene's bucket or adaptive spec.
std::vector<std::string> sorter_cycle(const std::string& scene_sort) {
    std::string slabs = "20";
    const auto colon = scene_sort.find(':');
    if (colon != std::string::npos && (scene_sort.rfind("bucket", 0) == 0 || scene_sort.rfind("adaptive", 0) == 0))
        slabs = scene_sort.substr(colon + 1);
    return {"adaptive:" + slabs, "bucket:" + slabs, "exact", "radix", "gpu-radix"};
}

// The sort the last frame used: the adaptive sorter reports which half ran.
std::string sort_used(Sorter& s) {
    const std::string name(s.name());
    if (name.rfind("adaptive", 0) != 0) return name;
    const auto colon = name.find(':');
    return s.last_was_exact() ? "exact" : "bucket" + (colon == std::string::npos ? std::string() : name.substr(colon));
}

// sRGB byte -> linear, the inverse of ImageIo's linear_to_srgb (IEC 61966-2-1).
double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// The 8-bit window image: `img` composited over `bg` and sRGB encoded by
// composite_srgb, rounded as write_png rounds, centred in `extent` on the
// background (they differ only between a resize and the rebuild).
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

// ------------------------------------------------------------------ the explorer

class Explorer {
public:
    Explorer(Scene scene, const TetMesh& mesh, const SceneContext& context, vk::Device& device, GLFWwindow* window,
             ExploreOptions opts)
        : scene_(std::move(scene)), mesh_(mesh), context_(context), depth_bounds_(context.depth_bounds(mesh.bounds())),
          device_(device), window_(window), opts_(std::move(opts)),
          camera_(scene_.camera, mesh.bounds()), presets_(make_tf_presets(scene_.tf)),
          sorters_(sorter_cycle(scene_.render.sort)), opacity_scale_(scene_.tf.opacity_scale) {
        // The explorer's policy is adaptive unless the scene already is.
        if (scene_.render.sort.rfind("adaptive", 0) != 0) scene_.render.sort = sorters_[0];
        glfwSetWindowUserPointer(window_, &input_);
        glfwSetCharCallback(window_, on_char);
        glfwSetKeyCallback(window_, on_key);
        glfwSetMouseButtonCallback(window_, on_mouse_button);
        glfwSetCursorPosCallback(window_, on_cursor);
        glfwSetScrollCallback(window_, on_scroll);
        glfwSetFramebufferSizeCallback(window_, on_framebuffer_size);
        glfwSetWindowRefreshCallback(window_, on_refresh);
    }
    ~Explorer() {
        // Nothing may still be in flight when the members below go.
        vkDeviceWaitIdle(device_);
        glfwSetWindowUserPointer(window_, nullptr);
    }
    Explorer(const Explorer&) = delete;
    Explorer& operator=(const Explorer&) = delete;

    Result<void> init();
    Result<void> run() { return opts_.frames > 0 ? run_scripted() : run_interactive(); }

private:
    Result<void> create_surface();
    Result<bool> ensure_swapchain();
    Result<void> ensure_renderer();
    Result<void> render_frame(bool moving, bool read_window);
    Result<void> present(bool read_window);
    Result<void> apply_key(unsigned key);
    Result<void> process_input(bool* moved);
    Result<void> set_tf();
    Result<void> save_screenshot(const fs::path& stem);
    void print_camera() const;
    void update_title();
    Result<void> run_interactive();
    Result<void> run_scripted();

    Scene scene_;
    const TetMesh& mesh_;
    const SceneContext& context_;  // glTF opaque geometry (drawn) and camera (the starting view)
    Bounds depth_bounds_;
    vk::Device& device_;
    GLFWwindow* window_;
    ExploreOptions opts_;
    Input input_;
    ExplorerCamera camera_;
    std::vector<TfPreset> presets_;
    std::size_t preset_ = 0;
    std::vector<std::string> sorters_;
    double opacity_scale_ = 1.0;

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
    std::unique_ptr<PtRenderer> renderer_;

    VkExtent2D swapchain_window_{0, 0};  // the window size the swapchain was created for
    bool swapchain_stale_ = false;
    bool surface_lost_ = false;
    bool rebuild_ = false;  // colouring or sorter changed
    bool dirty_ = true;     // something other than the camera changed: render a still frame
    bool quit_ = false;

    RgbaImage image_;                       // the last frame, premultiplied linear
    std::vector<std::uint8_t> window_bytes_;
    RgbaImage window_image_;                // the last read-back window, opaque linear
    FrameStats stats_;
    double present_ms_ = 0, frame_ms_ = 0;
    std::uint32_t frame_ = 0;
    std::uint32_t screenshots_ = 0;
};

Result<void> Explorer::create_surface() {
    VkSurfaceKHR s = VK_NULL_HANDLE;
    const VkResult r = glfwCreateWindowSurface(device_.instance(), window_, nullptr, &s);
    if (r != VK_SUCCESS)
        return Error{"cannot create a Vulkan surface for the window: " + std::string(vk::result_name(r)) +
                     (g_glfw_error.empty() ? "" : " (" + g_glfw_error + ")")};
    surface_ = vk::Surface(device_.instance(), s);
    return vk::check_present_support(device_, surface_.handle());
}

Result<void> Explorer::init() {
    PTVK_CHECK_OK(create_surface());
    PTVK_TRY(pool_, vk::CommandPool::create(device_));
    PTVK_TRY(cmd_, pool_.allocate());
    PTVK_TRY(fence_, vk::create_fence(device_));
    PTVK_TRY(acquired_, vk::create_semaphore(device_));
    return success();
}

// Returns whether there is a swapchain to present to (not while minimised).
Result<bool> Explorer::ensure_swapchain() {
    if (surface_lost_) {
        device_.wait_idle();
        swapchain_ = vk::Swapchain();
        surface_.reset();
        PTVK_CHECK_OK(create_surface());
        surface_lost_ = false;
        swapchain_stale_ = true;
    }
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    if (fw <= 0 || fh <= 0) return false;
    const VkExtent2D window_extent{static_cast<std::uint32_t>(fw), static_cast<std::uint32_t>(fh)};
    // Compared with the window size the swapchain was made for, not with its
    // extent: a surface may fix an extent of its own.
    if (swapchain_ && !swapchain_stale_ && swapchain_window_.width == window_extent.width &&
        swapchain_window_.height == window_extent.height)
        return true;
    PTVK_TRY(const VkExtent2D extent, vk::surface_extent(device_, surface_.handle(), window_extent));
    if (extent.width == 0 || extent.height == 0) return false;
    // The old swapchain's images may still be read by a present or written
    // by the last copy.
    device_.wait_idle();
    vk::SwapchainOptions so;
    so.window_extent = window_extent;
    so.vsync = opts_.vsync;
    PTVK_TRY(vk::Swapchain fresh, vk::Swapchain::create(device_, surface_.handle(), so, swapchain_.handle()));
    swapchain_ = std::move(fresh);
    swapchain_window_ = window_extent;
    swapchain_stale_ = false;
    const VkDeviceSize bytes = VkDeviceSize(swapchain_.extent().width) * swapchain_.extent().height * 4;
    if (staging_.size() != bytes) {
        staging_ = vk::Buffer();
        PTVK_TRY(staging_, vk::Buffer::create(device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::Upload,
                                              "explorer_staging"));
        window_readback_ = vk::Buffer();
        if (swapchain_.usage() & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) {
            PTVK_TRY(window_readback_, vk::Buffer::create(device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                          vk::MemoryUse::Readback, "explorer_window_readback"));
        }
    }
    return true;
}

Result<void> Explorer::ensure_renderer() {
    const VkExtent2D e = swapchain_.extent();
    if (renderer_ && !rebuild_ && renderer_->width() == e.width && renderer_->height() == e.height)
        return success();
    scene_.image.width = e.width;
    scene_.image.height = e.height;
    // Free the old renderer first, so that two sets of mesh buffers never
    // have to fit at once.
    renderer_.reset();
    PTVK_TRY(renderer_, PtRenderer::create(device_, mesh_, scene_, context_.opaque()));
    rebuild_ = false;
    return success();
}

Result<void> Explorer::render_frame(bool moving, bool read_window) {
    const auto t0 = Clock::now();
    PTVK_TRY(const bool presentable, ensure_swapchain());
    if (!presentable) return success();  // minimised: nothing to show
    PTVK_CHECK_OK(ensure_renderer());
    const double aspect = double(renderer_->width()) / double(renderer_->height());
    const CameraState cam = camera_.state(mesh_.bounds(), renderer_->origin(), aspect, &depth_bounds_);
    renderer_->set_moving(moving);
    PTVK_TRY(stats_, renderer_->render(cam));
    PTVK_TRY(std::vector<float> pixels, renderer_->read_image());
    image_ = RgbaImage{renderer_->width(), renderer_->height(), std::move(pixels)};
    const auto t1 = Clock::now();
    PTVK_CHECK_OK(present(read_window));
    const auto t2 = Clock::now();
    present_ms_ = std::chrono::duration<double, std::milli>(t2 - t1).count();
    frame_ms_ = std::chrono::duration<double, std::milli>(t2 - t0).count();
    update_title();
    if (opts_.frames > 0 || opts_.verbose) {
        std::printf("frame %u moving=%d sorter=%s policy=%s colouring=%s opacity=%.17g tf=%s size=%ux%u ms=%.2f "
                    "classify=%.2f sort=%.2f draw=%.2f present=%.2f\n",
                    frame_, moving ? 1 : 0, sort_used(renderer_->sorter()).c_str(), stats_.sorter.c_str(),
                    colouring_name(scene_.render.colouring), opacity_scale_, presets_[preset_].name.c_str(),
                    renderer_->width(), renderer_->height(), frame_ms_, stats_.classify_submit_ms, stats_.sort_ms,
                    stats_.draw_submit_ms, present_ms_);
        std::fflush(stdout);
    }
    ++frame_;
    return success();
}

Result<void> Explorer::present(bool read_window) {
    if (image_.pixels.empty()) return success();
    // Each pass either presents or marks the swapchain (or the surface) for
    // recreation; a few passes cover a resize racing the recreation.
    for (int attempt = 0; attempt < 4; ++attempt) {
        PTVK_TRY(const bool presentable, ensure_swapchain());
        if (!presentable) return success();
        PTVK_TRY(const vk::Swapchain::Acquired acq, swapchain_.acquire(acquired_));
        if (acq.status == vk::PresentStatus::OutOfDate) {
            swapchain_stale_ = true;
            continue;
        }
        if (acq.status == vk::PresentStatus::SurfaceLost) {
            surface_lost_ = true;
            continue;
        }
        const VkExtent2D e = swapchain_.extent();
        compose_window(image_, e, swapchain_.bgra(), scene_.image.background, window_bytes_);
        staging_.write(window_bytes_.data(), window_bytes_.size());
        const bool readback = read_window && window_readback_.handle() != VK_NULL_HANDLE;

        const VkImage img = swapchain_.image(acq.index);
        PTVK_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
        vk::begin_commands(cmd_);
        // The first scope starts at the copy stage, where the submission
        // waits for the acquire semaphore.
        vk::image_barrier(cmd_, img, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                          VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {e.width, e.height, 1};
        vkCmdCopyBufferToImage(cmd_, staging_, img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        VkAccessFlags2 last_access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        if (readback) {
            vk::image_barrier(cmd_, img, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                              VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                              VK_ACCESS_2_TRANSFER_READ_BIT);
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

        VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
        wait.semaphore = acquired_;
        wait.stageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
        signal.semaphore = swapchain_.render_done(acq.index);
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
        PTVK_TRY(const vk::PresentStatus ps, swapchain_.present(acq.index));
        // The staging buffer is rewritten and the acquire semaphore reused
        // next frame: both need this submission finished.
        vk::wait_fence(device_, fence_);
        if (acq.status == vk::PresentStatus::Suboptimal || ps == vk::PresentStatus::Suboptimal ||
            ps == vk::PresentStatus::OutOfDate)
            swapchain_stale_ = true;
        if (ps == vk::PresentStatus::SurfaceLost) surface_lost_ = true;

        if (readback) {
            std::vector<std::uint8_t> bytes(window_bytes_.size());
            window_readback_.read(bytes.data(), bytes.size());
            const int r = swapchain_.bgra() ? 2 : 0, b = swapchain_.bgra() ? 0 : 2;
            window_image_ = RgbaImage{e.width, e.height, std::vector<float>(std::size_t(e.width) * e.height * 4)};
            for (std::size_t i = 0; i < std::size_t(e.width) * e.height; ++i) {
                const int order[3] = {r, 1, b};
                for (int c = 0; c < 3; ++c)
                    window_image_.pixels[4 * i + std::size_t(c)] =
                        static_cast<float>(srgb_to_linear(bytes[4 * i + std::size_t(order[c])] / 255.0));
                window_image_.pixels[4 * i + 3] = 1.0f;
            }
        }
        return success();
    }
    return Error{"the swapchain stayed out of date after being recreated 4 times"};
}

Result<void> Explorer::set_tf() {
    scene_.tf = presets_[preset_].tf;
    scene_.tf.opacity_scale = opacity_scale_;
    if (renderer_) PTVK_CHECK_OK(renderer_->set_transfer_function(scene_.tf));
    dirty_ = true;
    return success();
}

void Explorer::print_camera() const {
    std::printf("%s\n", camera_.scene_snippet().c_str());
    std::fflush(stdout);
}

Result<void> Explorer::save_screenshot(const fs::path& stem) {
    if (image_.pixels.empty()) return Error{"no frame has been rendered yet"};
    const fs::path exr = fs::path(stem.string() + ".exr"), png = fs::path(stem.string() + ".png");
    PTVK_CHECK_OK(write_exr(exr, image_));
    PTVK_CHECK_OK(write_png(png, image_, scene_.image.background));
    if (!opts_.quiet) std::printf("wrote %s and %s\n", png.string().c_str(), exr.string().c_str());
    return success();
}

Result<void> Explorer::apply_key(unsigned key) {
    switch (key) {
        case 'c':
        case 'C':
            scene_.render.colouring =
                scene_.render.colouring == Colouring::Average ? Colouring::Preintegrated : Colouring::Average;
            rebuild_ = dirty_ = true;
            if (!opts_.quiet) std::printf("colouring: %s\n", colouring_name(scene_.render.colouring));
            break;
        case 's':
        case 'S': {
            const auto it = std::find(sorters_.begin(), sorters_.end(), scene_.render.sort);
            const std::size_t next = it == sorters_.end() ? 0 : std::size_t(it - sorters_.begin() + 1) % sorters_.size();
            scene_.render.sort = sorters_[next];
            rebuild_ = dirty_ = true;
            if (!opts_.quiet) std::printf("sorter: %s\n", scene_.render.sort.c_str());
            break;
        }
        case 't':
        case 'T':
            preset_ = (preset_ + 1) % presets_.size();
            PTVK_CHECK_OK(set_tf());
            if (!opts_.quiet) std::printf("transfer function: %s\n", presets_[preset_].name.c_str());
            break;
        case '+':
        case '=':
            opacity_scale_ = std::min(opacity_scale_ * 1.25, 1e6);
            PTVK_CHECK_OK(set_tf());
            if (!opts_.quiet) std::printf("opacity scale: %g\n", opacity_scale_);
            break;
        case '-':
        case '_':
            opacity_scale_ = std::max(opacity_scale_ / 1.25, 1e-6);
            PTVK_CHECK_OK(set_tf());
            if (!opts_.quiet) std::printf("opacity scale: %g\n", opacity_scale_);
            break;
        case 'r':
        case 'R':
            // A jump, not a motion: the next frame is a still (exact) one.
            camera_.reset();
            dirty_ = true;
            break;
        case 'p':
        case 'P': {
            const std::string stem = opts_.screenshot.empty() ? "ptvk_explore" : opts_.screenshot.string();
            char suffix[16];
            std::snprintf(suffix, sizeof suffix, "_%03u", screenshots_++);
            PTVK_CHECK_OK(save_screenshot(stem + suffix));
            break;
        }
        case 'v':
        case 'V': print_camera(); break;
        case 'h':
        case 'H':
        case '?': std::fputs(explore_keys_help(), stdout); break;
        case 'q':
        case 'Q': quit_ = true; break;
        default: break;
    }
    std::fflush(stdout);
    return success();
}

// Applies what the callbacks collected; `moved` says whether the camera
// changed (the sorter's "moving" hint).
Result<void> Explorer::process_input(bool* moved) {
    *moved = false;
    const std::vector<unsigned> chars = std::move(input_.chars);
    input_.chars.clear();
    for (unsigned c : chars) PTVK_CHECK_OK(apply_key(c));
    if (input_.escape) quit_ = true;
    input_.escape = false;
    // Cursor motion comes in screen coordinates, so it is scaled by the
    // window's height in those, not by the framebuffer's (HiDPI).
    int wh = 0;
    glfwGetWindowSize(window_, nullptr, &wh);
    const double h = std::max(wh, 1);
    if (input_.orbit_dx != 0 || input_.orbit_dy != 0) {
        // A drag over the window's height turns the view by half a turn.
        camera_.orbit(-input_.orbit_dx * glm::pi<double>() / h, input_.orbit_dy * glm::pi<double>() / h);
        *moved = true;
    }
    if (input_.pan_dx != 0 || input_.pan_dy != 0) {
        camera_.pan(input_.pan_dx, input_.pan_dy, static_cast<std::uint32_t>(h));
        *moved = true;
    }
    if (input_.scroll != 0) {
        camera_.zoom(std::pow(0.9, input_.scroll));
        *moved = true;
    }
    input_.orbit_dx = input_.orbit_dy = input_.pan_dx = input_.pan_dy = input_.scroll = 0;
    if (input_.resized) {
        swapchain_stale_ = true;
        dirty_ = true;
    }
    input_.resized = false;
    return success();
}

void Explorer::update_title() {
    if (!renderer_) return;
    const double fps = frame_ms_ > 0 ? 1000.0 / frame_ms_ : 0.0;
    const double mtets = stats_.total_ms > 0 ? double(mesh_.tet_count()) / (stats_.total_ms * 1e3) : 0.0;
    char title[512];
    std::snprintf(title, sizeof title,
                  "ptvk explore | %.1f fps | %.2f M tets/s | classify %.1f  sort %.1f  draw %.1f  present %.1f ms | "
                  "%s | %s (%s)",
                  fps, mtets, stats_.classify_submit_ms, stats_.sort_ms, stats_.draw_submit_ms, present_ms_,
                  colouring_name(scene_.render.colouring), stats_.sorter.c_str(),
                  sort_used(renderer_->sorter()).c_str());
    glfwSetWindowTitle(window_, title);
}

Result<void> Explorer::run_interactive() {
    if (!opts_.quiet) std::fputs(explore_keys_help(), stdout);
    std::fflush(stdout);
    bool still_pending = false;  // the last frame moved: an exact frame is owed
    Clock::time_point last_motion = Clock::now();
    while (!quit_ && !glfwWindowShouldClose(window_)) {
        const double rest_ms = std::chrono::duration<double, std::milli>(Clock::now() - last_motion).count();
        if (dirty_) {
            glfwPollEvents();
        } else if (still_pending) {
            glfwWaitEventsTimeout(std::max(0.0, opts_.still_ms - rest_ms) / 1000.0);
        } else {
            glfwWaitEvents();
        }
        bool moved = false;
        PTVK_CHECK_OK(process_input(&moved));
        if (quit_) break;
        const bool rested =
            std::chrono::duration<double, std::milli>(Clock::now() - last_motion).count() >= opts_.still_ms;
        if (moved) {
            last_motion = Clock::now();
            PTVK_CHECK_OK(render_frame(true, false));
            still_pending = true;
            dirty_ = false;
        } else if (dirty_ || (still_pending && rested)) {
            PTVK_CHECK_OK(render_frame(false, false));
            still_pending = false;
            dirty_ = false;
        } else if (input_.refresh) {
            // Exposed: show the last frame again without rendering it.
            PTVK_CHECK_OK(present(false));
        }
        input_.refresh = false;
        if (device_.validation_enabled() && device_.message_count() > 0)
            return Error{std::to_string(device_.message_count()) + " Vulkan validation message(s)"};
    }
    return success();
}

Result<void> Explorer::run_scripted() {
    const std::uint32_t n = opts_.frames;
    const std::uint32_t still = opts_.orbit ? std::max(2u, n / 4) : n;
    const std::uint32_t moving_frames = n > still ? n - still : 0;
    if (opts_.orbit && moving_frames == 0)
        return Error{"--orbit needs --frames 3 or more (moving frames, then at least 2 still ones)"};
    const double step = moving_frames ? 0.5 * glm::pi<double>() / double(moving_frames) : 0.0;
    const bool screenshot = !opts_.screenshot.empty();
    for (std::uint32_t f = 0; f < n && !quit_ && !glfwWindowShouldClose(window_); ++f) {
        if (opts_.resize && f == n / 2) {
            glfwSetWindowSize(window_, int(opts_.resize->width), int(opts_.resize->height));
            // The X server applies the size asynchronously; wait for it (no
            // window manager can refuse it under Xvfb), but never forever.
            const auto t0 = Clock::now();
            int fw = 0, fh = 0;
            do {
                glfwWaitEventsTimeout(0.02);
                glfwGetFramebufferSize(window_, &fw, &fh);
            } while ((std::uint32_t(fw) != opts_.resize->width || std::uint32_t(fh) != opts_.resize->height) &&
                     Clock::now() - t0 < std::chrono::seconds(5));
        }
        glfwPollEvents();
        bool moved = false;
        PTVK_CHECK_OK(process_input(&moved));
        if (f < opts_.keys.size()) PTVK_CHECK_OK(apply_key(static_cast<unsigned char>(opts_.keys[f])));
        if (quit_) break;
        if (f < moving_frames) {
            camera_.orbit(step, 0.0);
            moved = true;
        }
        PTVK_CHECK_OK(render_frame(moved, screenshot && f + 1 == n));
        if (device_.validation_enabled() && device_.message_count() > 0)
            return Error{std::to_string(device_.message_count()) + " Vulkan validation message(s)"};
    }
    if (screenshot) {
        PTVK_CHECK_OK(save_screenshot(opts_.screenshot));
        if (!window_image_.pixels.empty()) {
            const fs::path w = fs::path(opts_.screenshot.string() + ".window.exr");
            PTVK_CHECK_OK(write_exr(w, window_image_));
            if (!opts_.quiet) std::printf("wrote %s (the presented window, read back)\n", w.string().c_str());
        } else if (!opts_.quiet) {
            std::printf("note: the swapchain cannot be read back (no TRANSFER_SRC); no .window.exr\n");
        }
    }
    print_camera();
    return success();
}

Result<ExploreOptions> explore_options(const CommonArgs& a) {
    ExploreOptions o;
    o.quiet = a.quiet;
    if (auto s = extra_value(a, "--frames"); !s.empty()) {
        const auto v = parse_int(s);
        if (!v || *v < 1 || *v > 100000) return Error{"--frames needs an integer from 1 to 100000, got '" + s + "'"};
        o.frames = static_cast<std::uint32_t>(*v);
    }
    o.orbit = extra_flag(a, "--orbit");
    o.keys = extra_value(a, "--keys");
    o.screenshot = extra_value(a, "--screenshot");
    o.vsync = !extra_flag(a, "--no-vsync");
    o.verbose = extra_flag(a, "--verbose");
    if (auto s = extra_value(a, "--still-ms"); !s.empty()) {
        const auto v = parse_double(s);
        if (!v || !(*v >= 0 && *v <= 1e6)) return Error{"--still-ms needs milliseconds from 0 to 1e6, got '" + s + "'"};
        o.still_ms = *v;
    }
    if (auto s = extra_value(a, "--resize"); !s.empty()) {
        const auto x = s.find('x');
        const auto w = x == std::string::npos ? std::nullopt : parse_int(s.substr(0, x));
        const auto h = x == std::string::npos ? std::nullopt : parse_int(s.substr(x + 1));
        if (!w || !h || *w < 1 || *h < 1 || *w > 16384 || *h > 16384)
            return Error{"--resize needs WxH with sizes from 1 to 16384, got '" + s + "'"};
        o.resize = VkExtent2D{static_cast<std::uint32_t>(*w), static_cast<std::uint32_t>(*h)};
    }
    if (o.frames == 0 && (o.orbit || !o.keys.empty() || o.resize))
        return Error{"--orbit, --keys and --resize drive the scripted mode: they need --frames N"};
    return o;
}

// Returns the exit code; failures before the window opens are Errors too.
Result<int> run_explore(const CommonArgs& a) {
    PTVK_TRY(ExploreOptions opts, explore_options(a));
    PTVK_TRY(Scene scene, load_scene(a.positional[0], scene_options(a)));
    PTVK_TRY(TetMesh mesh, load_render_mesh(scene));
    // A glTF context: its geometry is drawn, and its camera (at rest) is
    // where the explorer starts.
    PTVK_TRY(const SceneContext context, load_scene_context(scene));
    scene.camera = context.camera_for_frame(scene.camera, 0, 1);

    GlfwLibrary glfw;
    if (!glfw.ok) {
        std::fprintf(stderr, "ptvk explore: cannot open a window (is DISPLAY set?)%s\n",
                     g_glfw_error.empty() ? "" : (": " + g_glfw_error).c_str());
        return 1;
    }
    if (!glfwVulkanSupported()) return Error{"GLFW found no Vulkan loader or no surface support"};
    std::uint32_t n_ext = 0;
    const char** ext = glfwGetRequiredInstanceExtensions(&n_ext);
    if (!ext) return Error{"GLFW reports no Vulkan surface extensions for this display"};
    vk::DeviceOptions dopts = device_options(a);
    for (std::uint32_t i = 0; i < n_ext; ++i) dopts.instance_extensions.emplace_back(ext[i]);
    dopts.swapchain = true;

    // The window first so that it outlives the device's instance, which
    // outlives the surface the explorer creates from both.
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    WindowPtr window(glfwCreateWindow(int(scene.image.width), int(scene.image.height), "ptvk explore", nullptr, nullptr));
    if (!window) {
        std::fprintf(stderr, "ptvk explore: cannot open a window (is DISPLAY set?)%s\n",
                     g_glfw_error.empty() ? "" : (": " + g_glfw_error).c_str());
        return 1;
    }
    PTVK_TRY(auto device, vk::Device::create(dopts));
    {
        Explorer ex(std::move(scene), mesh, context, *device, window.get(), opts);
        PTVK_CHECK_OK(ex.init());
        PTVK_CHECK_OK(ex.run());
    }
    if (device->validation_enabled() && device->message_count() > 0)
        return Error{std::to_string(device->message_count()) + " Vulkan validation message(s); failing the run"};
    return 0;
}

}  // namespace

int cmd_explore(int argc, char** argv) {
    for (int i = 2; i < argc; ++i) {
        const std::string s = argv[i];
        if (s == "--help" || s == "-h") {
            std::fputs(k_usage, stdout);
            std::fputs(k_options, stdout);
            std::fputs(explore_keys_help(), stdout);
            return 0;
        }
    }
    return run_subcommand("explore", argc, argv, {"--frames", "--keys", "--resize", "--screenshot", "--still-ms"},
                          {"--orbit", "--no-vsync", "--verbose"}, true, k_usage, run_explore);
}

}  // namespace ptvk::app
