// `ptvk explore SCENE.json`: the scene in a window, driven by mouse and keys.
// This file is the command line: the options, the window, the RenderSetup
// the explorer renders through; the window loop is Explorer (Explorer.hpp).
#include "app/Cli.hpp"
#include "app/Explorer.hpp"
#include "core/TextReader.hpp"
#include "run/RenderSetup.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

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


struct GlfwLibrary {
    bool ok = false;
    GlfwLibrary() {
        capture_glfw_errors();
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

int no_window() {
    std::fprintf(stderr, "ptvk explore: cannot open a window (is DISPLAY set?)%s\n",
                 glfw_error().empty() ? "" : (": " + glfw_error()).c_str());
    return 1;
}

// The device options of `a` with the instance extensions GLFW's surfaces need.
Result<vk::DeviceOptions> window_device_options(const CommonArgs& a) {
    if (!glfwVulkanSupported()) return Error{"GLFW found no Vulkan loader or no surface support"};
    std::uint32_t n_ext = 0;
    const char** ext = glfwGetRequiredInstanceExtensions(&n_ext);
    if (!ext) return Error{"GLFW reports no Vulkan surface extensions for this display"};
    vk::DeviceOptions dopts = device_options(a);
    for (std::uint32_t i = 0; i < n_ext; ++i) dopts.instance_extensions.emplace_back(ext[i]);
    dopts.swapchain = true;
    return dopts;
}

// Opens the window, starts the prepared run on a device that can present to
// it, and runs the explorer.
Result<int> explore_in_window(const CommonArgs& a, const ExploreOptions& opts, std::unique_ptr<RenderSetup> prepared) {
    GlfwLibrary glfw;
    if (!glfw.ok) return no_window();
    PTVK_TRY(const vk::DeviceOptions dopts, window_device_options(a));
    // The window first so that it outlives the device's instance, which
    // outlives the surface the explorer creates from both: `setup`, a local
    // declared after the window, goes before it.
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    const ImageDesc& image = prepared->scene().image;
    WindowPtr window(glfwCreateWindow(int(image.width), int(image.height), "ptvk explore", nullptr, nullptr));
    if (!window) return no_window();
    const std::unique_ptr<RenderSetup> setup = std::move(prepared);
    PTVK_CHECK_OK(setup->start(dopts));
    {
        Explorer ex(*setup, window.get(), opts);
        PTVK_CHECK_OK(ex.init());
        PTVK_CHECK_OK(ex.run());
    }
    PTVK_CHECK_OK(setup->check_validation());
    return 0;
}

// Returns the exit code; failures before the window opens are Errors too.
Result<int> run_explore(const CommonArgs& a) {
    PTVK_TRY(ExploreOptions opts, explore_options(a));
    PTVK_TRY(Scene scene, load_scene(a.positional[0], scene_options(a)));
    // The explorer's policy is adaptive, with the slab count of the scene's
    // bucket or adaptive sorter.
    scene.render.sort = sorter_cycle(scene.render.sort).front();
    // Scene, mesh and glTF context errors come before any window.
    PTVK_TRY(std::unique_ptr<RenderSetup> setup, RenderSetup::prepare(std::move(scene), std::nullopt));
    return explore_in_window(a, opts, std::move(setup));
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
                          {"--orbit", "--no-vsync", "--verbose"}, 1, k_usage, run_explore);
}

}  // namespace ptvk::app
