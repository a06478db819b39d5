// `ptvk stress [--filter TEXT] [-o results.json]`: runs the numerical
// stability suite (app/StressSuite.hpp) and prints one row per case. Exits
// non-zero when any case fails.
#include "app/Cli.hpp"
#include "app/StressSuite.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

namespace ptvk::app {

namespace {

Result<int> run_stress(const CommonArgs& a) {
    const std::string filter = extra_value(a, "--filter");
    PTVK_TRY(auto device, vk::Device::create(device_options(a)));
    std::vector<StressResult> results;
    std::printf("| group | case | tets | max err | RMSE | NaN/Inf | min alpha | max alpha | bound | result | why this bound |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
    std::fflush(stdout);
    int failures = 0;
    for (const StressCase& c : stress_cases()) {
        if (!filter.empty() && (c.group + " " + c.name).find(filter) == std::string::npos) continue;
        auto run = run_stress_case(*device, c);
        if (!run) return Error{"stress case '" + c.name + "': " + run.error().message};
        StressResult r = std::move(*run);
        failures += r.pass ? 0 : 1;
        std::printf("| %s | %s | %zu | %.3g | %.3g | %llu | %.4g | %.4g | %s | %s | %s |\n", r.group.c_str(),
                    r.name.c_str(), r.tets, r.max_error, r.rmse, static_cast<unsigned long long>(r.nonfinite),
                    r.min_alpha, r.max_alpha, c.exact_zero ? "exactly 0" : (std::to_string(r.bound).c_str()),
                    r.pass ? "pass" : ("FAIL: " + r.failure).c_str(), r.why.c_str());
        std::fflush(stdout);
        results.push_back(std::move(r));
    }
    if (results.empty()) return Error{"no stress case matches --filter '" + filter + "'"};
    std::printf("\n%zu cases, %d failed\n", results.size(), failures);
    if (!a.output.empty()) {
        nlohmann::json j;
        j["device"] = device->info().name;
        j["driver"] = device->info().driver_info;
        for (const auto& r : results)
            j["cases"].push_back({{"group", r.group}, {"name", r.name}, {"tets", r.tets}, {"max_error", r.max_error},
                                  {"rmse", r.rmse}, {"nonfinite", r.nonfinite}, {"min_alpha", r.min_alpha},
                                  {"max_alpha", r.max_alpha}, {"bound", r.bound}, {"why", r.why}, {"pass", r.pass},
                                  {"failure", r.failure}, {"pt_ms", r.pt_ms}, {"reference_ms", r.reference_ms}});
        std::ofstream f(a.output);
        f << j.dump(2) << "\n";
        if (!f) return Error{a.output + ": cannot write"};
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace

int cmd_stress(int argc, char** argv) {
    return run_subcommand("stress", argc, argv, {"--filter"}, {}, false,
                          "usage: ptvk stress [--filter TEXT] [-o results.json] [--validate]\n", run_stress);
}

}  // namespace ptvk::app
