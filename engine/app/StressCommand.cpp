// `ptvk stress [--filter TEXT] [--draw NAME] [-o results.json]`: runs the
// numerical stability suite (engine/stress) and prints one row per case, the
// case's error and its mutant's side by side. --draw runs every case through
// that fan draw (render.draw) instead of the default. Exits non-zero when any case fails,
// a mutant that passes its case's checks included.
#include "app/Cli.hpp"
#include "scene/SceneNames.hpp"
#include "stress/StressRunner.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <optional>

namespace ptvk::app {

namespace {

using stress::StressOutcome;
using stress::StressResult;

std::string verdict(const StressResult& r) {
    if (!r.outcome.passed) return "FAIL: " + r.outcome.failure;
    if (r.mutant_name && r.mutant.passed) return "FAIL: the mutant passes";
    return "pass";
}

nlohmann::json outcome_json(const StressOutcome& o) {
    return {{"max_error", o.max_error}, {"rmse", o.rmse}, {"bound", o.bound}, {"passed", o.passed},
            {"worst_pixel", {o.worst_x, o.worst_y}}, {"detail", o.detail},
            {"failure", o.failure}, {"nonfinite", o.nonfinite}, {"min_alpha", o.min_alpha},
            {"max_alpha", o.max_alpha}, {"warning", o.warning}};
}

nlohmann::json result_json(const StressResult& r) {
    nlohmann::json j = {{"group", r.group},
                        {"name", r.name},
                        {"tets", r.tets},
                        {"max_error", r.outcome.max_error},
                        {"rmse", r.outcome.rmse},
                        {"bound", r.outcome.bound},
                        {"passed", r.pass()},
                        {"why", r.why},
                        {"exact", r.exact},
                        {"case", outcome_json(r.outcome)},
                        {"pt_ms", r.pt_ms},
                        {"reference_ms", r.reference_ms}};
    if (r.outcome.nonfinite) j["nonfinite"] = r.outcome.nonfinite;
    if (!r.outcome.warning.empty()) j["warning"] = r.outcome.warning;
    if (r.mutant_name)
        j["mutant"] = {{"name", *r.mutant_name},
                       {"max_error", r.mutant.max_error},
                       {"failed", !r.mutant.passed},
                       {"failure", r.mutant.failure},
                       {"detail", r.mutant.detail}};
    else
        j["mutant"] = nullptr;
    return j;
}

Result<int> run_stress(const CommonArgs& a) {
    const std::string filter = extra_value(a, "--filter");
    const std::string draw_name = extra_value(a, "--draw");
    std::optional<DrawPath> draw;
    if (!draw_name.empty()) {
        draw = from_name<DrawPath>(draw_name);
        if (!draw) return Error{"--draw: must be one of " + name_list<DrawPath>() + ", got '" + draw_name + "'"};
    }
    PTVK_TRY(auto device, vk::Device::create(device_options(a)));
    std::vector<StressResult> results;
    std::printf("| group | case | tets | max err | RMSE | bound | mutant | mutant err | result | why this bound |\n");
    std::printf("|---|---|---:|---:|---:|---:|---|---:|---|---|\n");
    std::fflush(stdout);
    int failures = 0;
    for (const stress::StressCase& c : stress::stress_cases()) {
        if (!filter.empty() && (c.group + " " + c.name).find(filter) == std::string::npos) continue;
        stress::StressCase drawn = c;
        if (draw) drawn.scene.render.draw = *draw;
        auto run = stress::run_stress_case(*device, drawn);
        if (!run) return Error{"stress case '" + c.name + "': " + run.error().message};
        StressResult r = std::move(*run);
        failures += r.pass() ? 0 : 1;
        char bound[32], merr[32];
        std::snprintf(bound, sizeof bound, "%.3g", r.outcome.bound);
        std::snprintf(merr, sizeof merr, "%.3g", r.mutant.max_error);
        std::printf("| %s | %s | %zu | %.3g | %.3g | %s | %s | %s | %s | %s |\n", r.group.c_str(), r.name.c_str(),
                    r.tets, r.outcome.max_error, r.outcome.rmse, r.exact ? "exactly 0" : bound,
                    r.mutant_name ? r.mutant_name->c_str() : "none (exact)",
                    r.mutant_name ? (std::string(merr) + (r.mutant.passed ? " (passes!)" : " (fails)")).c_str() : "-",
                    verdict(r).c_str(), r.why.c_str());
        if (!r.outcome.warning.empty()) std::printf("|   | warning: %s |\n", r.outcome.warning.c_str());
        std::fflush(stdout);
        results.push_back(std::move(r));
    }
    if (results.empty()) return Error{"no stress case matches --filter '" + filter + "'"};
    std::printf("\n%zu cases, %d failed\n", results.size(), failures);
    if (!a.output.empty()) {
        nlohmann::json j;
        j["device"] = device->info().name;
        j["driver"] = device->info().driver_info;
        j["cases"] = nlohmann::json::array();
        for (const auto& r : results) j["cases"].push_back(result_json(r));
        j["summary"] = {{"cases", results.size()}, {"failed", failures}};
        std::ofstream f(a.output);
        f << j.dump(2) << "\n";
        if (!f) return Error{a.output + ": cannot write"};
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace

int cmd_stress(int argc, char** argv) {
    return run_subcommand("stress", argc, argv, {"--filter", "--draw"}, {}, 0,
                          "usage: ptvk stress [--filter TEXT] [--draw silhouette|indexed|pull] [-o results.json] "
                          "[--validate]\n",
                          run_stress);
}

}  // namespace ptvk::app
