// ptvk: the command-line boundary. Subcommands turn Results into messages
// on stderr and non-zero exit codes; nothing below this layer exits.
#include "app/Cli.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {
const char* k_usage =
    "ptvk: Projected Tetrahedra volume rendering on Vulkan\n"
    "\n"
    "usage: ptvk COMMAND [options]\n"
    "  info FILE|SCENE.json        mesh counts, bounds, scalar range, degenerate tets, device bytes\n"
    "  render SCENE.json [-o out.exr|out.png]   render with PT and write a JSON report beside the image\n"
    "  devices                     list the Vulkan devices\n"
    "  reference SCENE.json [-o ref.exr] [--supersample N]   exact CPU ray integration (cached)\n"
    "  bench SCENE.json [-o DIR]   the scene's sweep: ms per stage, tets/s, B/tet, error vs the exact reference\n"
    "  ab SCENE.json --b k=v [--b ...] [--frames N] [-o ab.json]   the scene against it with the --b overrides, frame by frame in one run\n"
    "  stress [--filter TEXT] [-o results.json]   numerical stability suite: PT vs the exact reference on extreme cases\n"
    "  diff A.exr B.exr [--false-colour err.png]   RMSE, PSNR, max/mean abs error, pixels above 1/255\n"
    "  explore SCENE.json          the scene in a window: orbit, zoom, pan, keys below (ptvk explore --help)\n"
    "\n"
    "common options:\n"
    "  --set key.path=value        override a scene value (JSON, or a string)\n"
    "  --data DIR                  add a data root for relative mesh paths (also $PTVK_DATA)\n"
    "  --device NAME|INDEX         choose the Vulkan device (default: a GPU, else lavapipe)\n"
    "  --validate                  enable the Vulkan validation layer; any message fails the run\n";
}

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
        std::fputs(k_usage, argc < 2 ? stderr : stdout);
        std::fputs("\n", argc < 2 ? stderr : stdout);
        std::fputs(ptvk::app::explore_keys_help(), argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const std::string cmd = argv[1];
    // The engine reports through Result; what can still throw (allocation
    // failure, a library's own exception) ends here with a message, not an
    // abort.
    try {
        if (cmd == "info") return ptvk::app::cmd_info(argc, argv);
        if (cmd == "render") return ptvk::app::cmd_render(argc, argv);
        if (cmd == "devices") return ptvk::app::cmd_devices(argc, argv);
        if (cmd == "reference") return ptvk::app::cmd_reference(argc, argv);
        if (cmd == "diff") return ptvk::app::cmd_diff(argc, argv);
        if (cmd == "bench") return ptvk::app::cmd_bench(argc, argv);
        if (cmd == "ab") return ptvk::app::cmd_ab(argc, argv);
        if (cmd == "stress") return ptvk::app::cmd_stress(argc, argv);
        if (cmd == "explore") return ptvk::app::cmd_explore(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ptvk %s: %s\n", cmd.c_str(), e.what());
        return 1;
    }
    std::fprintf(stderr, "ptvk: unknown command '%s'\n\n%s", cmd.c_str(), k_usage);
    return 2;
}
