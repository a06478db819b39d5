// Predicting when RGBA16F accumulation drifts, from the frame's own
// statistics, so a half-float framebuffer is never silently wrong.
//
// Each back-to-front blend V' = I_k + (1 - alpha_k) V rounds once to half
// precision, an error of at most u = 2^-11 (half's unit roundoff) relative to
// V <= 1. An error made at layer k reaches the eye attenuated by the layers
// in front of it, so the accumulated error on a ray of N layers with
// per-layer alpha a is at most
//     u * sum_{k<N} (1 - a)^k <= u * min(N, 1/a).
// When a layer's increment a * C is below half an ulp of V the increments
// round away entirely and this bound is reached (10^4 layers of alpha 2e-4
// drift by 0.77, not by a few ulps). The prediction takes N as the frame's
// mean depth complexity (the tets' projected areas summed over the covered
// pixels) and a as the footprint-weighted mean per-layer alpha (a tet's
// thickness falls linearly from the thick vertex to its outline, so its
// mean over the footprint is a third of the thick-vertex thickness).
#pragma once

#include "mesh/TetMesh.hpp"
#include "render/PtRenderer.hpp"
#include "scene/Camera.hpp"
#include "scene/Scene.hpp"

#include <string>
#include <vector>

namespace ptvk {

struct HalfFloatDrift {
    double depth_complexity = 0.0;  // mean layers per covered pixel
    double layer_alpha = 0.0;       // footprint-weighted mean per-layer alpha
    double predicted = 0.0;         // u * min(N, 1/a), u = 2^-11
    bool warn = false;              // predicted above kHalfFloatWarnAt
    std::string message;            // the warning, empty when !warn
};

// One sRGB step (1/255): drift above it is visible.
inline constexpr double kHalfFloatWarnAt = 1.0 / 255.0;
inline constexpr double kHalfUnitRoundoff = 1.0 / 2048.0;

// `scene`: the frame's (its TF, image size and zero tolerance); `cls`: the
// frame's classification (PtRenderer::read_classification), for which
// tets the frame drew with a fan (their thickness is recomputed in double
// by the CPU classifier, under a second for W1's 622,938 tets, once a render:
// the silhouette draw's classification writes none; a tet the CPU classes
// otherwise than the device counts with its CPU thickness, 0 for a tet it
// discards); `rgba`: the frame's image (coverage).
HalfFloatDrift predict_half_float_drift(const TetMesh& mesh, const Scene& scene, const CameraState& cam,
                                        const glm::dvec3& origin, const PtRenderer::Classification& cls,
                                        const std::vector<float>& rgba);

}  // namespace ptvk
