// GltfBuffers: every buffer of a glTF checked on the JSON against what
// TinyGLTF will demand (exact byteLength, glTF 2.0 §3.6.1.1 and §4.4.3.3)
// before it loads them: a data: URI's base64 length, a file's existence
// and size, a GLB's BIN chunk. TinyGLTF's own messages for these name
// neither the buffer nor (for data URIs) stay short. Internal to the glTF
// reader.
#pragma once

#include "core/Result.hpp"
#include "scene/GltfGlb.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <string>

namespace ptvk::gltf {

// Returns the canonical paths of the external buffer files, the only files
// TinyGLTF may open. `glb` is the container of a .glb, else null.
Result<std::set<std::string>> check_buffers(const nlohmann::json& root, const std::string& file,
                                            const std::filesystem::path& base_dir, const GlbParts* glb);

}  // namespace ptvk::gltf
