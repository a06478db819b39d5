// GltfElement: how the glTF reader's errors name the element they are
// about ("scene.gltf: meshes[0].primitives[1]: ..."), shared by its parts
// (GltfScene.cpp and the Gltf*.cpp files beside it). Internal to the reader.
#pragma once

#include "core/Result.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace tinygltf {
class Model;
}

namespace ptvk::gltf {

// "what[i]": one element of a top-level or nested glTF array.
inline std::string at(std::string_view what, std::size_t i) {
    return std::string(what) + "[" + std::to_string(i) + "]";
}

// A file's string quoted in a message, cut short (a URI may be megabytes).
inline std::string quote(const std::string& s) {
    return "'" + (s.size() > 80 ? s.substr(0, 80) + "..." : s) + "'";
}

inline Error element_error(const std::string& file, const std::string& element, const std::string& msg) {
    return Error::in_file(file, element + ": " + msg);
}

// A reference to an array element that is not there, e.g.
// "accessor 7 does not exist (3 accessors)".
inline std::string no_such(std::string_view what, std::int64_t index, std::size_t count, std::string_view plural) {
    return std::string(what) + " " + std::to_string(index) + " does not exist (" + std::to_string(count) + " " +
           std::string(plural) + ")";
}

// "user: accessors[i]": the accessor that an element (a primitive
// attribute, a sampler input) refers to.
inline std::string accessor_element(const std::string& user, int index) {
    return user + ": " + at("accessors", static_cast<std::size_t>(index));
}

inline bool all_finite(std::initializer_list<double> v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
inline bool all_finite(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
inline bool all_finite(const glm::dvec3& v) { return all_finite({v.x, v.y, v.z}); }
inline bool all_finite(const glm::dvec4& v) { return all_finite({v.x, v.y, v.z, v.w}); }

// The model TinyGLTF parsed and the file name every error carries.
struct GltfSource {
    const tinygltf::Model& model;
    const std::string& file;
    Error fail(const std::string& element, const std::string& msg) const { return element_error(file, element, msg); }
};

}  // namespace ptvk::gltf
