// GltfAccessors: checked reads of glTF accessors (glTF 2.0 §3.6.2). Every
// element of an accessor lies inside its buffer view and the view inside
// its buffer, and its type and component type are the ones its user
// allows, before a byte is read. Internal to the glTF reader.
#pragma once

#include "core/Result.hpp"
#include "scene/GltfElement.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ptvk::gltf {

// A checked view of one accessor's elements.
struct AccessorView {
    const unsigned char* base = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    std::size_t comp_size = 0;
    int component_type = 0;
    bool normalized = false;

    // Component c of element i, normalised integers mapped to [0, 1] or
    // [-1, 1] (§3.11).
    double component(std::size_t i, std::size_t c) const;
    // Element i of an index accessor (UNSIGNED_BYTE, _SHORT or _INT).
    std::uint32_t index(std::size_t i) const;
};

// What a user of an accessor admits.
struct AccessorRule {
    int type;                        // TINYGLTF_TYPE_*
    std::vector<int> component_types;
    bool ints_must_be_normalized;    // animation rotations (§3.11)
};

// Accessor `index` as `user` (the referring element, e.g.
// "meshes[0].primitives[1].indices") reads it under `rule`.
Result<AccessorView> accessor_view(const GltfSource& src, int index, const std::string& user, const AccessorRule& rule);

// A FLOAT VEC3 accessor (positions, normals), every element finite.
Result<std::vector<glm::dvec3>> read_vec3(const GltfSource& src, int index, const std::string& user);

}  // namespace ptvk::gltf
