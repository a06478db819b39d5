#include "app/Cli.hpp"

#include <cstdio>

#include <algorithm>

namespace ptvk::app {

Result<CommonArgs> parse_args(int argc, char** argv, int first, const std::vector<std::string>& value_flags,
                              const std::vector<std::string>& bool_flags) {
    CommonArgs a;
    for (int i = first; i < argc; ++i) {
        const std::string arg = argv[i];
        auto next = [&](const std::string& flag) -> Result<std::string> {
            if (i + 1 >= argc) return Error{flag + " needs a value"};
            return std::string(argv[++i]);
        };
        if (arg == "--set") {
            PTVK_TRY(std::string v, next(arg));
            a.sets.push_back(v);
        } else if (arg.rfind("--set=", 0) == 0) {
            a.sets.push_back(arg.substr(6));
        } else if (arg == "--data") {
            PTVK_TRY(std::string v, next(arg));
            a.data_roots.push_back(v);
        } else if (arg == "--device") {
            PTVK_TRY(a.device, next(arg));
        } else if (arg == "-o" || arg == "--output") {
            PTVK_TRY(a.output, next(arg));
        } else if (arg == "--validate") {
            a.validate = true;
        } else if (arg == "-q" || arg == "--quiet") {
            a.quiet = true;
        } else if (std::find(value_flags.begin(), value_flags.end(), arg) != value_flags.end()) {
            PTVK_TRY(std::string v, next(arg));
            a.extra.emplace_back(arg, v);
        } else if (std::find(bool_flags.begin(), bool_flags.end(), arg) != bool_flags.end()) {
            a.extra.emplace_back(arg, "1");
        } else if (arg.size() > 1 && arg[0] == '-') {
            return Error{"unknown option '" + arg + "' (see ptvk --help)"};
        } else {
            a.positional.push_back(arg);
        }
    }
    return a;
}

std::string extra_value(const CommonArgs& a, const std::string& key, const std::string& fallback) {
    for (const auto& [k, v] : a.extra)
        if (k == key) return v;
    return fallback;
}

bool extra_flag(const CommonArgs& a, const std::string& key) { return !extra_value(a, key).empty(); }

SceneLoadOptions scene_options(const CommonArgs& a) {
    SceneLoadOptions o;
    o.overrides = a.sets;
    for (const auto& d : a.data_roots) o.data_roots.emplace_back(d);
    return o;
}

vk::DeviceOptions device_options(const CommonArgs& a) {
    vk::DeviceOptions o;
    o.device = a.device;
    o.validation = a.validate;
    return vk::device_options_from_env(o);
}

int run_subcommand(const char* name, int argc, char** argv, const std::vector<std::string>& value_flags,
                   const std::vector<std::string>& bool_flags, int positionals, const char* usage,
                   Result<int> (*run)(const CommonArgs&)) {
    auto args = parse_args(argc, argv, 2, value_flags, bool_flags);
    if (!args) {
        std::fprintf(stderr, "ptvk %s: %s\n%s", name, args.error().message.c_str(), usage);
        return 2;
    }
    if (positionals >= 0 && args->positional.size() != static_cast<std::size_t>(positionals)) {
        std::fputs(usage, stderr);
        return 2;
    }
    auto r = run(*args);
    if (!r) {
        std::fprintf(stderr, "ptvk %s: %s\n", name, r.error().message.c_str());
        return 1;
    }
    return *r;
}

}  // namespace ptvk::app
