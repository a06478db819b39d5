// GltfPrecheck: what TinyGLTF would reject without naming the element, or
// accept while silently dropping data (or overflow its stack on), checked
// on the text and the JSON before TinyGLTF parses them. The buffers
// themselves are checked by check_buffers (GltfBuffers.hpp). Internal to
// the glTF reader.
#pragma once

#include "core/Result.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace ptvk::gltf {

// No more than k_max_json_depth nested arrays and objects; an error names
// the line (counted from `line_base`) where the limit is passed.
Result<void> check_json_depth(std::string_view text, const std::string& name, std::size_t line_base);

// The members of buffer views and accessors that their ranges are
// computed from, nodes with both a matrix and TRS, and index accessors
// that do not exist or have no buffer view.
Result<void> check_json_elements(const nlohmann::json& root, const std::string& file);

}  // namespace ptvk::gltf
