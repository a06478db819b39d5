// GltfMeshes: the triangle meshes a glTF scene instances (glTF 2.0 §3.7),
// as world-space GltfMesh: every primitive of every node's mesh,
// triangulated from its topology, its normals taken by the inverse
// transpose (or flat when it has none), its base colour from its
// material. Internal to the glTF reader.
#pragma once

#include "core/Result.hpp"
#include "scene/GltfElement.hpp"
#include "scene/GltfNodes.hpp"
#include "scene/GltfScene.hpp"

#include <glm/mat3x3.hpp>

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace tinygltf {
struct Primitive;
}

namespace ptvk::gltf {

// Appends to `out` (meshes and warnings) one node at a time, with caps on
// the whole scene's output.
class GltfMeshReader {
public:
    GltfMeshReader(const GltfSource& src, const GltfHierarchy& hierarchy, GltfScene& out)
        : src_(src), h_(hierarchy), out_(out) {}

    // Every primitive of node n's mesh (the node must have one).
    Result<void> read_node_mesh(std::size_t n);

private:
    Result<void> read_primitive(std::size_t n, std::size_t mi, std::size_t pi);
    Result<std::vector<std::uint32_t>> read_elements(const tinygltf::Primitive& prim, const std::string& el,
                                                     std::size_t vertex_count) const;
    Result<std::vector<std::uint32_t>> triangulate(int mode, std::vector<std::uint32_t> elements, bool indexed,
                                                   const std::string& el);
    Result<glm::dvec4> base_colour(int material, const std::string& el) const;
    // Fills mesh.positions, .normals and .indices from the primitive's NORMAL.
    Result<void> smooth_normals(GltfMesh& mesh, int normal_accessor, const std::string& el, const glm::dmat3& w3,
                                std::vector<glm::dvec3> world_pos, std::vector<std::uint32_t> tris);
    void warn_once(std::size_t mi, std::size_t pi, std::string text);

    const GltfSource& src_;
    const GltfHierarchy& h_;
    GltfScene& out_;
    std::uint64_t total_triangles_ = 0;
    std::uint64_t primitive_instances_ = 0;
    std::set<std::pair<std::size_t, std::size_t>> warned_;  // (mesh, primitive): one warning each, not per instance
};

}  // namespace ptvk::gltf
