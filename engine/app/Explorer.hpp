// Explorer: `ptvk explore`'s window loop (ExploreCommand.cpp parses the
// command line and opens the window). Its parts, one file each:
//   Explorer.cpp          the frame loop: render, present, the two modes
//   ExplorerInput.cpp     the GLFW callbacks and what keys and drags do
//   ExplorerPresenter.cpp the swapchain and how a frame reaches it
//   ExplorerPresets.cpp   the transfer-function presets and the sorter cycle
//   ExplorerCamera.cpp    orbit / zoom / pan (no window library)
// The run itself (scene, mesh, glTF context, device, renderer, cameras) is
// a RenderSetup (engine/run/RenderSetup.hpp), as for `ptvk render`.
#pragma once

#include "app/ExplorerCamera.hpp"
#include "app/ExplorerPresenter.hpp"
#include "image/ImageIo.hpp"
#include "pt/Sorter.hpp"
#include "render/PtRenderer.hpp"
#include "run/RenderSetup.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace ptvk::app {

struct ExploreOptions {
    std::uint32_t frames = 0;  // 0 = interactive
    bool orbit = false;
    std::string keys;
    std::optional<VkExtent2D> resize;
    std::filesystem::path screenshot;  // stem; "" = ptvk_explore
    double still_ms = 150.0;
    bool vsync = true;
    bool verbose = false;
    bool quiet = false;
};

// What the GLFW callbacks collected since the last frame.
struct ExplorerInput {
    std::vector<unsigned> chars;  // typed characters, in order
    bool escape = false;
    bool orbiting = false, panning = false;
    double last_x = 0, last_y = 0;
    double orbit_dx = 0, orbit_dy = 0, pan_dx = 0, pan_dy = 0, scroll = 0;
    bool resized = false, refresh = false;
};

// Points the window's callbacks at `input`; null detaches them (the window
// outlives the explorer that owns the input).
void attach_input(GLFWwindow* window, ExplorerInput* input);

// The last GLFW error message ("" when none), for error messages.
const std::string& glfw_error();
// Routes GLFW's errors to glfw_error(); call before glfwInit.
void capture_glfw_errors();

struct TfPreset {
    std::string name;
    TransferFunction tf;
};

// The scene's TF first, then a few built-in ones over the normalized domain.
std::vector<TfPreset> make_tf_presets(const TransferFunction& scene_tf);
// The specs the sorter key steps through: adaptive first (the explorer's
// policy), then the fixed sorters, with the slab count of `scene_sort`
// when it is a bucket or adaptive spec (else 20).
std::vector<std::string> sorter_cycle(const std::string& scene_sort);
// The sort the last frame used: the adaptive sorter reports which half ran.
std::string sort_used(const Sorter& s);

class Explorer {
public:
    // `setup` has started (device and renderer made); the explorer rebuilds
    // its renderer as the window and the keys ask.
    Explorer(RenderSetup& setup, GLFWwindow* window, ExploreOptions opts);
    ~Explorer();
    Explorer(const Explorer&) = delete;
    Explorer& operator=(const Explorer&) = delete;

    Result<void> init() { return presenter_.init(); }
    Result<void> run() { return opts_.frames > 0 ? run_scripted() : run_interactive(); }

private:
    // Explorer.cpp
    Result<void> ensure_renderer();
    Result<void> render_frame(bool moving, bool read_window);
    void print_frame(bool moving) const;
    Result<void> set_tf();
    Result<void> save_screenshot(const std::filesystem::path& stem);
    void print_camera() const;
    void update_title();
    Result<void> run_interactive();
    Result<void> run_scripted();
    void resize_window(VkExtent2D size);
    Result<void> write_scripted_screenshots();
    // ExplorerInput.cpp
    Result<void> apply_key(unsigned key);
    Result<void> scale_opacity(bool up);
    Result<void> process_input(bool* moved);
    bool apply_drags();

    RenderSetup& setup_;
    GLFWwindow* window_;
    ExploreOptions opts_;
    ExplorerInput input_;
    ExplorerCamera camera_;
    std::vector<TfPreset> presets_;
    std::size_t preset_ = 0;
    std::vector<std::string> sorters_;
    RenderOptions render_;  // colouring and sorter asked for; the renderer follows in ensure_renderer
    double opacity_scale_ = 1.0;
    ExplorerPresenter presenter_;

    bool rebuild_ = false;  // colouring or sorter changed
    bool dirty_ = true;     // something other than the camera changed: render a still frame
    bool quit_ = false;

    RgbaImage image_;         // the last frame, premultiplied linear
    RgbaImage window_image_;  // the last read-back window, opaque linear
    FrameStats stats_;
    double present_ms_ = 0, frame_ms_ = 0;
    std::uint32_t frame_ = 0;
    std::uint32_t screenshots_ = 0;
};

}  // namespace ptvk::app
