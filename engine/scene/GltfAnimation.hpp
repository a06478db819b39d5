// GltfAnimation: the animations of a glTF (glTF 2.0 §3.11) as far as they
// move cameras: every channel's references checked, and one CameraTrack
// per (animation, camera) whose path from the scene root it animates,
// with the samplers it uses decoded and checked (strictly increasing
// times, one output per time or three for CUBICSPLINE, unit quaternions).
// The tracks are evaluated by GltfSampler.cpp. Internal to the glTF reader.
#pragma once

#include "core/Result.hpp"
#include "scene/GltfElement.hpp"
#include "scene/GltfNodes.hpp"
#include "scene/GltfScene.hpp"

#include <vector>

namespace ptvk::gltf {

// Every channel's references, in every animation: cheap, and an
// out-of-range index is an error wherever it is.
Result<void> check_animations(const GltfSource& src);

// The tracks that move `cameras` (read from the scene in `hierarchy`).
Result<std::vector<CameraTrack>> read_camera_tracks(const GltfSource& src, const GltfHierarchy& hierarchy,
                                                    const std::vector<GltfCamera>& cameras);

}  // namespace ptvk::gltf
