// GltfNodes: the node hierarchy of a glTF (glTF 2.0 §3.5): every node's
// rest transform, checked to be finite and affine; the parent links,
// checked to form disjoint trees; and the nodes of the default scene with
// their world transforms, parents first. Internal to the glTF reader.
#pragma once

#include "core/Result.hpp"
#include "scene/GltfElement.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <vector>

namespace ptvk::gltf {

// One node's rest transform: a matrix, or translation, rotation (x, y, z, w)
// and scale; `local` is either as one matrix.
struct NodeTrs {
    bool has_matrix = false;
    glm::dmat4 matrix{1.0};
    glm::dvec3 translation{0.0};
    glm::dvec4 rotation{0.0, 0.0, 0.0, 1.0};
    glm::dvec3 scale{1.0};
    glm::dmat4 local{1.0};
};

struct GltfHierarchy {
    std::vector<NodeTrs> trs;          // per node
    std::vector<int> parent;           // per node; -1 for a root
    std::vector<glm::dmat4> world;     // per node; identity outside the scene
    std::vector<char> in_scene;        // per node: reached from the scene's roots
    std::vector<std::size_t> order;    // the scene's nodes, parents first
};

// T * R * S (§3.5.3), with the rotation in glTF's (x, y, z, w) order.
glm::dmat4 trs_matrix(const glm::dvec3& t, const glm::dvec4& r, const glm::dvec3& s);

// The default scene (`scene`), else scenes[0], else every root node.
Result<GltfHierarchy> read_hierarchy(const GltfSource& src);

}  // namespace ptvk::gltf
