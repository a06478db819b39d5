// The explorer's frame loop. The interaction policy is the paper's
// (Marroquim et al. 2006, 3.2): while the camera moves the adaptive sorter
// uses its bucket sort; once the camera has rested for --still-ms, one more
// frame is rendered with the exact sort.
//
// Resizing rerenders at the new size: the presenter recreates the swapchain
// at the surface's extent and the renderer is rebuilt at that size (as
// `ptvk render --set image.width=W --set image.height=H` would render).
// Between a resize and the rebuild the image is centred on the background;
// a minimised window renders nothing until it is restored. Changing
// colouring or sorter rebuilds the renderer (RenderSetup::reconfigure: it
// creates only what that scene needs); the mesh is loaded once. The
// transfer function and its opacity scale change through
// RenderSetup::set_transfer_function, which re-uploads the TF's texels and,
// when the TF's transparent tets change, the tets in their new order.
//
// The scripted mode (--frames N) drives the same loop without waiting for
// input, prints one line per frame and the final camera, and writes the last
// frame as a screenshot: the CLI tests run it under Xvfb.
#include "app/Cli.hpp"
#include "app/Explorer.hpp"

#include "scene/SceneNames.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace ptvk::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

// The camera starts where `ptvk render` frame 0 is: the glTF context's
// camera at rest when the scene names one, else the scene camera. The
// renderer's recentring origin (the one source of it) frames it.
Explorer::Explorer(RenderSetup& setup, GLFWwindow* window, ExploreOptions opts)
    : setup_(setup), window_(window), opts_(std::move(opts)),
      camera_(setup.context().camera_for_frame(setup.scene().camera, 0, 1), setup.mesh().bounds(), setup.origin()),
      presets_(make_tf_presets(setup.scene().tf)), sorters_(sorter_cycle(setup.scene().render.sort)),
      render_(setup.scene().render), opacity_scale_(setup.scene().tf.opacity_scale),
      presenter_(setup.device(), window, opts_.vsync) {
    attach_input(window_, &input_);
}

Explorer::~Explorer() {
    // Nothing may still be in flight when the presenter's objects go.
    setup_.device().wait_idle();
    attach_input(window_, nullptr);
}

Result<void> Explorer::ensure_renderer() {
    const VkExtent2D e = presenter_.extent();
    PtRenderer& r = setup_.renderer();
    if (!rebuild_ && r.width() == e.width && r.height() == e.height) return success();
    PTVK_CHECK_OK(setup_.reconfigure(render_, e.width, e.height));
    rebuild_ = false;
    return success();
}

Result<void> Explorer::render_frame(bool moving, bool read_window) {
    const auto t0 = Clock::now();
    PTVK_TRY(const bool presentable, presenter_.ensure_swapchain());
    if (!presentable) return success();  // minimised: nothing to show
    PTVK_CHECK_OK(ensure_renderer());
    PtRenderer& renderer = setup_.renderer();
    renderer.set_moving(moving);
    PTVK_TRY(stats_, renderer.render(setup_.camera(camera_.desc())));
    PTVK_TRY(std::vector<float> pixels, renderer.read_image());
    image_ = RgbaImage{renderer.width(), renderer.height(), std::move(pixels)};
    const auto t1 = Clock::now();
    PTVK_CHECK_OK(presenter_.present(image_, setup_.scene().image.background, read_window ? &window_image_ : nullptr));
    const auto t2 = Clock::now();
    present_ms_ = ms_between(t1, t2);
    frame_ms_ = ms_between(t0, t2);
    update_title();
    if (opts_.frames > 0 || opts_.verbose) print_frame(moving);
    ++frame_;
    return success();
}

void Explorer::print_frame(bool moving) const {
    PtRenderer& r = setup_.renderer();
    std::printf("frame %u moving=%d sorter=%s policy=%s colouring=%s opacity=%.17g tf=%s size=%ux%u ms=%.2f "
                "classify=%.2f sort=%.2f draw=%.2f present=%.2f\n",
                frame_, moving ? 1 : 0, sort_used(r.sorter()).c_str(), stats_.sorter.c_str(),
                to_name(render_.colouring), opacity_scale_, presets_[preset_].name.c_str(), r.width(), r.height(),
                frame_ms_, stats_.classify_submit_ms, stats_.sort_ms, stats_.draw_submit_ms, present_ms_);
    std::fflush(stdout);
}

Result<void> Explorer::set_tf() {
    TransferFunction tf = presets_[preset_].tf;
    tf.opacity_scale = opacity_scale_;
    PTVK_CHECK_OK(setup_.set_transfer_function(tf));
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
    PTVK_CHECK_OK(write_png(png, image_, setup_.scene().image.background));
    if (!opts_.quiet) std::printf("wrote %s and %s\n", png.string().c_str(), exr.string().c_str());
    return success();
}

void Explorer::update_title() {
    PtRenderer& r = setup_.renderer();
    const double fps = frame_ms_ > 0 ? 1000.0 / frame_ms_ : 0.0;
    const double mtets = stats_.total_ms > 0 ? double(setup_.mesh().tet_count()) / (stats_.total_ms * 1e3) : 0.0;
    char title[512];
    std::snprintf(title, sizeof title,
                  "ptvk explore | %.1f fps | %.2f M tets/s | classify %.1f  sort %.1f  draw %.1f  present %.1f ms | "
                  "%s | %s (%s)",
                  fps, mtets, stats_.classify_submit_ms, stats_.sort_ms, stats_.draw_submit_ms, present_ms_,
                  to_name(render_.colouring), stats_.sorter.c_str(), sort_used(r.sorter()).c_str());
    glfwSetWindowTitle(window_, title);
}

Result<void> Explorer::run_interactive() {
    if (!opts_.quiet) std::fputs(explore_keys_help(), stdout);
    std::fflush(stdout);
    bool still_pending = false;  // the last frame moved: an exact frame is owed
    Clock::time_point last_motion = Clock::now();
    while (!quit_ && !glfwWindowShouldClose(window_)) {
        const double rest_ms = ms_between(last_motion, Clock::now());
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
        const bool rested = ms_between(last_motion, Clock::now()) >= opts_.still_ms;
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
            PTVK_CHECK_OK(presenter_.present(image_, setup_.scene().image.background, nullptr));
        }
        input_.refresh = false;
        PTVK_CHECK_OK(setup_.check_validation());
    }
    return success();
}

// The X server applies a size asynchronously; this waits for it (no window
// manager can refuse it under Xvfb), but never forever.
void Explorer::resize_window(VkExtent2D size) {
    glfwSetWindowSize(window_, int(size.width), int(size.height));
    const auto t0 = Clock::now();
    int fw = 0, fh = 0;
    do {
        glfwWaitEventsTimeout(0.02);
        glfwGetFramebufferSize(window_, &fw, &fh);
    } while ((std::uint32_t(fw) != size.width || std::uint32_t(fh) != size.height) &&
             Clock::now() - t0 < std::chrono::seconds(5));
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
        if (opts_.resize && f == n / 2) resize_window(*opts_.resize);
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
        PTVK_CHECK_OK(setup_.check_validation());
    }
    if (screenshot) PTVK_CHECK_OK(write_scripted_screenshots());
    print_camera();
    return success();
}

// The last frame to STEM.png/.exr, and the presented window to
// STEM.window.exr when the swapchain could be read back.
Result<void> Explorer::write_scripted_screenshots() {
    PTVK_CHECK_OK(save_screenshot(opts_.screenshot));
    if (!window_image_.pixels.empty()) {
        const fs::path w = fs::path(opts_.screenshot.string() + ".window.exr");
        PTVK_CHECK_OK(write_exr(w, window_image_));
        if (!opts_.quiet) std::printf("wrote %s (the presented window, read back)\n", w.string().c_str());
    } else if (!opts_.quiet) {
        std::printf("note: the swapchain cannot be read back (no TRANSFER_SRC); no .window.exr\n");
    }
    return success();
}

}  // namespace ptvk::app
