// Command-line parsing shared by the ptvk subcommands. This is the only
// layer that turns Errors into messages and exit codes.
#pragma once

#include "scene/Scene.hpp"
#include "vk/Device.hpp"

#include <string>
#include <vector>

namespace ptvk::app {

struct CommonArgs {
    std::vector<std::string> positional;
    std::vector<std::string> sets;       // --set k=v
    std::vector<std::string> data_roots; // --data DIR
    std::string device;                  // --device NAME|INDEX
    std::string output;                  // -o FILE
    bool validate = false;               // --validate
    bool quiet = false;
    std::vector<std::pair<std::string, std::string>> extra;  // --key value for subcommand options
};

// Parses argv[first..]; `value_flags` lists subcommand flags that take a value.
Result<CommonArgs> parse_args(int argc, char** argv, int first, const std::vector<std::string>& value_flags,
                              const std::vector<std::string>& bool_flags);
std::string extra_value(const CommonArgs& a, const std::string& key, const std::string& fallback = "");
bool extra_flag(const CommonArgs& a, const std::string& key);

// The subcommand boundary: parses argv (after the command name), prints
// `usage` and returns 2 when the arguments are wrong (or the positional
// arguments are not `positionals` many; a negative count takes any
// number), runs `run`, and turns its Error into "ptvk NAME: message" and
// exit code 1.
int run_subcommand(const char* name, int argc, char** argv, const std::vector<std::string>& value_flags,
                   const std::vector<std::string>& bool_flags, int positionals, const char* usage,
                   Result<int> (*run)(const CommonArgs&));

SceneLoadOptions scene_options(const CommonArgs& a);
vk::DeviceOptions device_options(const CommonArgs& a);

int cmd_info(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_devices(int argc, char** argv);
int cmd_reference(int argc, char** argv);
int cmd_diff(int argc, char** argv);
int cmd_bench(int argc, char** argv);
int cmd_ab(int argc, char** argv);
int cmd_stress(int argc, char** argv);
// The windowed explorer (ExploreCommand.cpp) and its key list for --help.
int cmd_explore(int argc, char** argv);
const char* explore_keys_help();

}  // namespace ptvk::app
