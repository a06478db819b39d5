// GltfTinyGltf: the call into TinyGLTF (the Debian shared library), boxed
// in: it may open only the buffer files check_buffers approved, never
// decodes an image, and its newline-separated messages come back as one
// short line. Internal to the glTF reader.
#pragma once

#include "core/Result.hpp"

// TinyGLTF is the Debian shared library: the header declares it, and
// TINYGLTF_IMPLEMENTATION must not be defined here.
#include <tiny_gltf.h>

#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk::gltf {

struct TinyGltfModel {
    tinygltf::Model model;
    std::string err;   // TinyGLTF's messages of a load that succeeded
    std::string warn;
    // Those messages as scene warnings, each "name: TinyGLTF: ..." on one line.
    std::vector<std::string> warnings(const std::string& name) const;
};

// `bytes` as a .glb (`binary`) or .gltf; buffer files resolve against
// `base` and must be among `allowed_files` (canonical paths).
Result<TinyGltfModel> read_tinygltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base,
                                    bool binary, std::set<std::string> allowed_files);

}  // namespace ptvk::gltf
