// The numerical-stability stress suite (`ptvk stress`, ctest label
// "stress"): stiff and extreme cases rendered with PT and measured against
// the exact double-precision reference (engine/reference). Each case states
// the largest error it allows and why that much error is expected; a case
// passes when the image is finite, alpha stays in [0, 1] and the error is
// within its bound (and, for some, when extra exact checks hold).
#pragma once

#include "core/Result.hpp"
#include "mesh/TetMesh.hpp"
#include "scene/Scene.hpp"
#include "vk/Device.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ptvk::app {

struct StressCase {
    std::string group;  // "extinction", "thickness", ...
    std::string name;
    std::function<TetMesh()> make_mesh;
    Scene scene;
    double bound = 0.0;  // largest allowed |PT - reference| over every linear RGBA channel
    std::string why;     // one line: the error expected, and why
    // The image must be exactly zero (the background): tau = 0, only
    // discarded tets.
    bool exact_zero = false;
    // Compare with reference rays that start on the near plane (PT clips
    // there) rather than at the eye.
    bool reference_from_near_plane = false;
    // Tets per class the classification must report ([0] discarded, 1..4,
    // 5 near plane); only the slots given are checked.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> class_counts;
};

struct StressResult {
    std::string group, name;
    std::size_t tets = 0;
    double max_error = 0.0;
    double rmse = 0.0;
    std::uint64_t nonfinite = 0;  // PT pixels with a NaN or Inf channel
    double min_alpha = 0.0, max_alpha = 0.0;
    double bound = 0.0;
    std::string why;
    bool pass = false;
    std::string failure;  // what failed, when !pass
    double pt_ms = 0.0, reference_ms = 0.0;
};

std::vector<StressCase> stress_cases();
Result<StressResult> run_stress_case(vk::Device& device, const StressCase& c);

}  // namespace ptvk::app
