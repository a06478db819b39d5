// GltfScene: what ptvk takes from a glTF 2.0 file (.gltf or .glb) named by
// a scene: opaque context geometry (triangle meshes, already in world space,
// with the material's base colour factor), the cameras of the default scene,
// and the animations that move those cameras.
//
// TinyGLTF parses the JSON and the buffers; everything ptvk then reads is
// checked first (every accessor and buffer view range against its buffer,
// every index against the vertex count, every node reference and the
// hierarchy itself; GltfScene.cpp lists the reader's parts), so a bad file
// is an Error naming the file and the glTF element, e.g.
//   scene.gltf: meshes[0].primitives[1]: mode 1 (lines) is not supported; ...
// Nothing here touches Vulkan; the opaque pass consumes GltfMesh.
#pragma once

#include "core/Result.hpp"
#include "mesh/TetMesh.hpp"  // Bounds
#include "scene/Scene.hpp"   // CameraDesc

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk {

// One glTF mesh primitive instanced by one node.
struct GltfMesh {
    std::vector<glm::dvec3> positions;   // world space (the node hierarchy applied)
    std::vector<glm::dvec3> normals;     // world space, unit length, one per position
    std::vector<std::uint32_t> indices;  // triangle list; counter-clockwise = front in world space
    glm::dvec4 base_colour{1.0};         // pbrMetallicRoughness.baseColorFactor (linear RGBA)
    std::string name;                    // the mesh's name, or "meshes[i]"
    std::size_t node = 0;                // glTF indices it came from
    std::size_t mesh = 0;
    std::size_t primitive = 0;
    std::size_t triangle_count() const { return indices.size() / 3; }
};

// One camera instanced by one node. glTF cameras look down their local -Z
// with +Y up (glTF 2.0 §3.10.1).
struct GltfCamera {
    std::string name;          // the camera's name, else the node's, else "cameras[i]"
    std::string node_name;     // the node's name ("" if it has none)
    bool ortho = false;
    double yfov_rad = 0.0;     // perspective only
    double aspect = 0.0;       // perspective aspectRatio; 0 = none (use the image's)
    double xmag = 0.0;         // orthographic half-width and half-height
    double ymag = 0.0;
    double znear = 0.0;
    double zfar = 0.0;         // 0 = infinite (perspective without zfar)
    glm::dmat4 world{1.0};     // the node's world transform at rest (no animation)
    std::size_t node = 0;      // glTF node index
    std::size_t camera = 0;    // glTF camera index
};

enum class GltfInterpolation { Linear, Step, CubicSpline };

// One animation sampler as ptvk evaluates it (glTF 2.0 §3.11 and
// Appendix C). Values are xyz(w): translation and scale use xyz, rotation
// is a unit quaternion in glTF's (x, y, z, w) order.
struct GltfSampler {
    GltfInterpolation interpolation = GltfInterpolation::Linear;
    bool rotation = false;             // quaternion: slerp, renormalised
    std::vector<double> times;         // strictly increasing, seconds
    std::vector<glm::dvec4> values;    // one per time; CUBICSPLINE: in-tangent, value, out-tangent per time
    // Clamped to the first and last key outside [times.front(), times.back()].
    glm::dvec4 sample(double t) const;
};

// One node on the path from a scene root to an animated camera: its rest
// transform and the channels that animate it.
struct GltfNodePose {
    std::size_t node = 0;
    bool has_matrix = false;           // a node with a matrix is never animated (§3.11)
    glm::dmat4 matrix{1.0};
    glm::dvec3 translation{0.0};
    glm::dvec4 rotation{0.0, 0.0, 0.0, 1.0};  // x, y, z, w
    glm::dvec3 scale{1.0};
    // Shared: one sampler may move many cameras (through a common ancestor).
    std::shared_ptr<const GltfSampler> translation_track;
    std::shared_ptr<const GltfSampler> rotation_track;
    std::shared_ptr<const GltfSampler> scale_track;
    glm::dmat4 local_at(double t) const;  // T * R * S (§3.5.3)
};

// An animation that moves a camera: the camera's world transform at any
// time, evaluated from the animated local TRS of every node on its path.
struct CameraTrack {
    std::size_t camera = 0;            // index into GltfScene::cameras
    std::size_t animation = 0;         // glTF animation index
    std::string animation_name;        // its name, or "animations[i]"
    std::vector<GltfNodePose> path;    // scene root first, the camera's node last
    // Sorted union of the input times of every channel on the path: N
    // keyframes give the N frames of `ptvk bench` / `render --frames`.
    std::vector<double> keyframe_times() const;
    glm::dmat4 world_at(double t) const;
};

struct GltfScene {
    std::string source;                      // the file as named
    std::vector<GltfMesh> meshes;
    std::vector<GltfCamera> cameras;         // in node order of the default scene
    std::vector<CameraTrack> camera_tracks;  // one per (animation, camera) it moves
    Bounds bounds;                           // of every mesh position; all zero when there are none
    std::vector<std::string> warnings;       // TinyGLTF's and ours; loading still succeeded
    std::size_t triangle_count() const;
    // The first camera with this name; failing that, the first whose node
    // has this name.
    std::optional<std::size_t> find_camera(std::string_view name) const;
    // The first track that moves `camera` (with this animation name, if not empty).
    const CameraTrack* track_for(std::size_t camera, std::string_view animation_name = {}) const;
};

// Reads a .gltf (JSON, buffers as data: URIs or files beside it) or a .glb
// (binary container, glTF 2.0 §4), chosen by the extension.
Result<GltfScene> load_gltf(const std::string& path);

// The same from memory: `name` goes into errors; external buffer files are
// resolved against `base_dir` only (none may be named when it is empty).
Result<GltfScene> parse_gltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                             bool binary);

// The engine's camera description for a glTF camera placed by `world`
// (normally camera.world or CameraTrack::world_at(t)): eye at the node's
// origin, looking down its -Z with its +Y up; the target lies
// `focus_distance` ahead (make_camera only needs the direction).
// What CameraDesc cannot express: aspectRatio and xmag (the image's aspect
// decides the width), an infinite zfar (0 means automatic from the bounds),
// and an orthographic znear of exactly 0 (0 means automatic).
CameraDesc camera_desc_from_gltf(const GltfCamera& camera, const glm::dmat4& world, double focus_distance = 1.0);

}  // namespace ptvk
