// One case of the numerical-stability suite (`ptvk stress`): an extreme
// mesh, scene and camera rendered with PT and compared with the exact
// double-precision reference (engine/reference), the bound it must meet
// (derived in ErrorModel.hpp, the derivation written beside the case), and
// the mutant it exists to catch: a deliberately broken renderer or input
// that must FAIL the same checks. A case without a mutant is exact and says
// so (`exact`: the image must equal the background bit for bit).
#pragma once

#include "mesh/TetMesh.hpp"
#include "render/PtRenderer.hpp"
#include "scene/Scene.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ptvk::stress {

// The broken variant a case runs next to itself: renderer defects
// (PtMutant, test-only switches) and/or a change to the case's scene.
struct StressMutant {
    std::string name;
    PtMutant renderer;
    std::function<void(Scene&)> edit_scene;  // null: the case's scene
    bool blind_drift_predictor = false;      // HalfFloatDrift with N = 1
    std::function<void(TetMesh&)> edit_mesh;  // null: the case's mesh
};

struct StressCase {
    std::string group;  // "extinction", "thickness", ...
    std::string name;
    std::function<TetMesh()> make_mesh;
    Scene scene;
    // Bound on max |PT - reference| over every linear RGBA channel:
    // rel * signal + abs, signal = the reference's largest channel value
    // (the relative part and an absolute floor scaled to the signal; see
    // ErrorModel.hpp). `why` is the derivation, one line.
    double rel = 0.0, abs = 0.0;
    std::string why;
    // Exact case: the image must be the background exactly, and no mutant
    // makes sense (tau = 0, only discarded tets).
    bool exact = false;
    std::optional<StressMutant> mutant;
    // Compare with reference rays that start on the near plane (PT clips there).
    bool reference_from_near_plane = false;
    // Tets per class the classification must report ([0] discarded, 1..4,
    // 5 near plane); only the slots given are checked.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> class_counts;
    // Expected class counts computed from the mesh (overrides class_counts):
    // the CPU classifier in double with no rounding term, i.e. the exact
    // degeneracies.
    bool class_counts_from_exact_classifier = false;
    // Ignore pixels within one pixel of the reference's silhouette (alpha
    // going to 0), where coverage at the pixel centre is a coin toss.
    bool skip_silhouettes = false;
    // RGBA16F prediction (render/HalfFloatDrift.hpp): the case asserts the
    // warning is raised (true) or not (false); unset: not checked.
    std::optional<bool> expect_half_float_warning;
    // Convergence: the same case at several mesh refinements (the mesh
    // factory receives each); the error must fall at least as fast as
    // refinement^-order (with 20% slack). Empty: a single render.
    // At most this many pixels may be off by more than 1e-3 (0: unchecked):
    // for errors that are large but confined (a visibility cycle).
    std::uint32_t max_wrong_pixels = 0;
    // A separate bound on the alpha channel (0: none), for cases whose
    // colour error is a method error that alpha does not share (the order of
    // compositing never changes alpha).
    double alpha_bound = 0.0;
    std::vector<std::uint32_t> refinements;
    std::function<TetMesh(std::uint32_t)> make_refined_mesh;
    double order = 0.0;
};

// The result of one render (the case's, or its mutant's) against the checks.
struct StressOutcome {
    double max_error = 0.0;
    double rmse = 0.0;
    double bound = 0.0;
    bool passed = false;
    std::string failure;  // what failed, when !passed
    std::uint64_t nonfinite = 0;
    double min_alpha = 0.0, max_alpha = 0.0;
    std::string warning;  // the RGBA16F drift warning, if raised
    std::uint32_t worst_x = 0, worst_y = 0;  // the pixel of max_error
    std::string detail;  // tets per class; per-level errors of a convergence case
};

struct StressResult {
    std::string group, name, why;
    std::size_t tets = 0;
    bool exact = false;
    StressOutcome outcome;
    std::optional<std::string> mutant_name;
    StressOutcome mutant;  // valid when mutant_name is set
    // The case counts as passed when its own checks pass and its mutant's fail.
    bool pass() const { return outcome.passed && (!mutant_name || !mutant.passed); }
    double pt_ms = 0.0, reference_ms = 0.0;
};

}  // namespace ptvk::stress
