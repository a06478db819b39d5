// GltfGlb: the GLB container of a binary glTF (glTF 2.0 §4.4), split into
// its JSON chunk and the size of its BIN chunk, with every header field
// checked (errors name the byte offset) before TinyGLTF sees the file.
// Internal to the glTF reader.
#pragma once

#include "core/Result.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace ptvk::gltf {

struct GlbParts {
    std::string_view json;  // the JSON chunk's bytes, inside the file's
    bool has_bin = false;
    std::uint64_t bin_size = 0;
};

Result<GlbParts> parse_glb(std::string_view bytes, const std::string& name);

}  // namespace ptvk::gltf
