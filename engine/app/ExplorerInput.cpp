// The explorer's input: GLFW callbacks collect events into ExplorerInput,
// and each frame Explorer::process_input applies them (keys, then drags).
#include "app/Cli.hpp"
#include "app/Explorer.hpp"

#include "scene/SceneNames.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ptvk::app {

namespace {

std::string g_glfw_error;
void on_glfw_error(int /*code*/, const char* text) { g_glfw_error = text ? text : "unknown error"; }

// Null once the explorer that owns the input is gone (the window outlives it).
ExplorerInput* input_of(GLFWwindow* w) { return static_cast<ExplorerInput*>(glfwGetWindowUserPointer(w)); }

void on_char(GLFWwindow* w, unsigned codepoint) {
    if (ExplorerInput* in = input_of(w)) in->chars.push_back(codepoint);
}
void on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
    ExplorerInput* in = input_of(w);
    if (in && key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) in->escape = true;
}
void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
    ExplorerInput* pin = input_of(w);
    if (!pin) return;
    ExplorerInput& in = *pin;
    if (action == GLFW_PRESS) {
        glfwGetCursorPos(w, &in.last_x, &in.last_y);
        if (button == GLFW_MOUSE_BUTTON_LEFT && !(mods & GLFW_MOD_SHIFT)) in.orbiting = true;
        else in.panning = true;
    } else if (action == GLFW_RELEASE) {
        in.orbiting = in.panning = false;
    }
}
void on_cursor(GLFWwindow* w, double x, double y) {
    ExplorerInput* pin = input_of(w);
    if (!pin) return;
    ExplorerInput& in = *pin;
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
    if (ExplorerInput* in = input_of(w)) in->scroll += dy;
}
void on_framebuffer_size(GLFWwindow* w, int, int) {
    if (ExplorerInput* in = input_of(w)) in->resized = true;
}
void on_refresh(GLFWwindow* w) {
    if (ExplorerInput* in = input_of(w)) in->refresh = true;
}

}  // namespace

const std::string& glfw_error() { return g_glfw_error; }
void capture_glfw_errors() { glfwSetErrorCallback(on_glfw_error); }

void attach_input(GLFWwindow* window, ExplorerInput* input) {
    glfwSetWindowUserPointer(window, input);
    if (!input) return;
    glfwSetCharCallback(window, on_char);
    glfwSetKeyCallback(window, on_key);
    glfwSetMouseButtonCallback(window, on_mouse_button);
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetFramebufferSizeCallback(window, on_framebuffer_size);
    glfwSetWindowRefreshCallback(window, on_refresh);
}

// x1.25 up to 1e6, or /1.25 down to 1e-6.
Result<void> Explorer::scale_opacity(bool up) {
    opacity_scale_ = up ? std::min(opacity_scale_ * 1.25, 1e6) : std::max(opacity_scale_ / 1.25, 1e-6);
    PTVK_CHECK_OK(set_tf());
    if (!opts_.quiet) std::printf("opacity scale: %g\n", opacity_scale_);
    return success();
}

Result<void> Explorer::apply_key(unsigned key) {
    switch (key) {
        case 'c':
        case 'C':
            render_.colouring = render_.colouring == Colouring::Average ? Colouring::Preintegrated : Colouring::Average;
            rebuild_ = dirty_ = true;
            if (!opts_.quiet) std::printf("colouring: %s\n", to_name(render_.colouring));
            break;
        case 's':
        case 'S': {
            const auto it = std::find(sorters_.begin(), sorters_.end(), render_.sort);
            const std::size_t next = it == sorters_.end() ? 0 : std::size_t(it - sorters_.begin() + 1) % sorters_.size();
            render_.sort = sorters_[next];
            rebuild_ = dirty_ = true;
            if (!opts_.quiet) std::printf("sorter: %s\n", render_.sort.c_str());
            break;
        }
        case 't':
        case 'T':
            preset_ = (preset_ + 1) % presets_.size();
            PTVK_CHECK_OK(set_tf());
            if (!opts_.quiet) std::printf("transfer function: %s\n", presets_[preset_].name.c_str());
            break;
        case '+':
        case '=': PTVK_CHECK_OK(scale_opacity(true)); break;
        case '-':
        case '_': PTVK_CHECK_OK(scale_opacity(false)); break;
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

// Orbit, pan and zoom from the drags and scrolls collected; returns whether
// the camera moved.
bool Explorer::apply_drags() {
    // Cursor motion comes in screen coordinates, so it is scaled by the
    // window's height in those, not by the framebuffer's (HiDPI).
    int wh = 0;
    glfwGetWindowSize(window_, nullptr, &wh);
    const double h = std::max(wh, 1);
    bool moved = false;
    if (input_.orbit_dx != 0 || input_.orbit_dy != 0) {
        // A drag over the window's height turns the view by half a turn.
        camera_.orbit(-input_.orbit_dx * glm::pi<double>() / h, input_.orbit_dy * glm::pi<double>() / h);
        moved = true;
    }
    if (input_.pan_dx != 0 || input_.pan_dy != 0) {
        camera_.pan(input_.pan_dx, input_.pan_dy, static_cast<std::uint32_t>(h));
        moved = true;
    }
    if (input_.scroll != 0) {
        camera_.zoom(std::pow(0.9, input_.scroll));
        moved = true;
    }
    input_.orbit_dx = input_.orbit_dy = input_.pan_dx = input_.pan_dy = input_.scroll = 0;
    return moved;
}

// Applies what the callbacks collected; `moved` says whether the camera
// changed (the sorter's "moving" hint).
Result<void> Explorer::process_input(bool* moved) {
    const std::vector<unsigned> chars = std::move(input_.chars);
    input_.chars.clear();
    for (unsigned c : chars) PTVK_CHECK_OK(apply_key(c));
    if (input_.escape) quit_ = true;
    input_.escape = false;
    *moved = apply_drags();
    if (input_.resized) {
        presenter_.mark_stale();
        dirty_ = true;
    }
    input_.resized = false;
    return success();
}

}  // namespace ptvk::app
