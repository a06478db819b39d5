// GltfCameras: the cameras a glTF scene instances (glTF 2.0 §3.10), their
// projections checked against the camera schema's value ranges. Internal
// to the glTF reader; camera_desc_from_gltf (GltfScene.hpp), which turns
// one into the engine's CameraDesc, is defined beside it.
#pragma once

#include "core/Result.hpp"
#include "scene/GltfElement.hpp"
#include "scene/GltfScene.hpp"

#include <glm/mat4x4.hpp>

#include <cstddef>

namespace ptvk::gltf {

// The camera of node n (which must have one), placed by its world transform.
Result<GltfCamera> read_node_camera(const GltfSource& src, std::size_t n, const glm::dmat4& world);

}  // namespace ptvk::gltf
