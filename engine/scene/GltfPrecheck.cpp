#include "scene/GltfPrecheck.hpp"

#include "scene/GltfElement.hpp"

#include <cstdint>
#include <limits>
#include <set>

namespace ptvk::gltf {

namespace {

using json = nlohmann::json;

// TinyGLTF converts `extras` and `extensions` into its Value tree
// recursively, so deeply nested JSON would overflow the stack there; no real
// glTF comes near this depth.
constexpr std::size_t k_max_json_depth = 128;
constexpr std::int64_t k_huge = std::numeric_limits<std::int64_t>::max();

// An optional (or required) integer member in [lo, hi].
Result<void> check_int(const json& obj, const char* key, bool required, std::int64_t lo, std::int64_t hi,
                       const std::string& file, const std::string& el) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
        if (required) return element_error(file, el, std::string(key) + " is missing");
        return success();
    }
    if (!it->is_number_integer()) return element_error(file, el, std::string(key) + " is not an integer");
    // Unsigned JSON integers above INT64_MAX are out of every range here.
    const bool big = it->is_number_unsigned() && it->get<std::uint64_t>() > std::uint64_t(hi);
    const std::int64_t v = big ? hi : it->get<std::int64_t>();
    if (big || v < lo || v > hi)
        return element_error(file, el, std::string(key) + " " + it->dump() + " is outside [" + std::to_string(lo) +
                                           ", " + std::to_string(hi) + "]");
    return success();
}

// The top-level array `key`, or null when the file has none (or it is not
// an array: TinyGLTF reports that itself).
const json* top_array(const json& root, const char* key) {
    const auto it = root.find(key);
    return it != root.end() && it->is_array() ? &*it : nullptr;
}

std::int64_t count_of(const json& root, const char* key) {
    const json* a = top_array(root, key);
    return a != nullptr ? static_cast<std::int64_t>(a->size()) : 0;
}

// check(element, "key[i]") on every element of the top-level array
// `key`, each of which must be an object.
template <class Check>
Result<void> check_objects(const json& root, const char* key, const std::string& file, Check check) {
    const json* array = top_array(root, key);
    if (array == nullptr) return success();
    for (std::size_t i = 0; i < array->size(); ++i) {
        const json& e = (*array)[i];
        const std::string el = at(key, i);
        if (!e.is_object()) return element_error(file, el, "is not a JSON object");
        PTVK_CHECK_OK(check(e, el));
    }
    return success();
}

// §3.6.1.2 buffer views: the members their ranges are computed from, and
// the buffer they index.
Result<void> check_buffer_views(const json& root, const std::string& file) {
    const std::int64_t n_buffers = count_of(root, "buffers");
    return check_objects(root, "bufferViews", file, [&](const json& v, const std::string& el) -> Result<void> {
        PTVK_CHECK_OK(check_int(v, "buffer", true, 0, n_buffers - 1, file, el));
        PTVK_CHECK_OK(check_int(v, "byteLength", true, 1, k_huge, file, el));
        PTVK_CHECK_OK(check_int(v, "byteOffset", false, 0, k_huge, file, el));
        PTVK_CHECK_OK(check_int(v, "byteStride", false, 4, 252, file, el));
        if (const auto st = v.find("byteStride"); st != v.end() && st->get<std::int64_t>() % 4 != 0)
            return element_error(file, el, "byteStride " + st->dump() + " is not a multiple of 4");
        return success();
    });
}

// §3.6.2.1 accessors: likewise, and the type names TinyGLTF knows.
Result<void> check_accessors(const json& root, const std::string& file) {
    static const std::set<std::string> types = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
    const std::int64_t n_views = count_of(root, "bufferViews");
    return check_objects(root, "accessors", file, [&](const json& a, const std::string& el) -> Result<void> {
        PTVK_CHECK_OK(check_int(a, "bufferView", false, 0, n_views - 1, file, el));
        PTVK_CHECK_OK(check_int(a, "byteOffset", false, 0, k_huge, file, el));
        PTVK_CHECK_OK(check_int(a, "componentType", true, 5120, 5126, file, el));
        PTVK_CHECK_OK(check_int(a, "count", true, 1, k_huge, file, el));
        const auto t = a.find("type");
        if (t == a.end() || !t->is_string() || types.count(t->get<std::string>()) == 0)
            return element_error(file, el, "type is missing or not SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3 or MAT4");
        return success();
    });
}

// §3.5.3: a node has either a matrix or TRS properties; TinyGLTF keeps
// the matrix and drops the others without a word.
Result<void> check_node_transforms(const json& root, const std::string& file) {
    const json* nodes = top_array(root, "nodes");
    if (nodes == nullptr) return success();
    for (std::size_t i = 0; i < nodes->size(); ++i) {
        const json& n = (*nodes)[i];
        if (n.is_object() && n.contains("matrix") &&
            (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
            return element_error(file, at("nodes", i),
                                 "has both a matrix and translation/rotation/scale (glTF 2.0 §3.5.3)");
    }
    return success();
}

// One primitive's `indices`, when it is an integer: the accessor exists
// and has a buffer view.
Result<void> check_index_accessor(const json& prim, const json* accessors, const std::string& file,
                                  const std::string& prim_el) {
    const auto ind = prim.find("indices");
    if (ind == prim.end() || !ind->is_number_integer()) return success();
    const std::size_t n_accessors = accessors != nullptr ? accessors->size() : 0;
    const std::int64_t a = ind->get<std::int64_t>();
    const std::string el = prim_el + ".indices";
    if (a < 0 || static_cast<std::uint64_t>(a) >= n_accessors)
        return element_error(file, el, no_such("accessor", a, n_accessors, "accessors"));
    const json& acc = (*accessors)[static_cast<std::size_t>(a)];
    if (acc.is_object() && !acc.contains("bufferView"))
        return element_error(file, el + ": " + at("accessors", static_cast<std::size_t>(a)),
                             "has no bufferView (an all-zero index accessor is not supported)");
    return success();
}

// An index accessor that does not exist: TinyGLTF's message names
// neither the mesh nor the primitive.
Result<void> check_index_accessors(const json& root, const std::string& file) {
    const json* meshes = top_array(root, "meshes");
    if (meshes == nullptr) return success();
    const json* accessors = top_array(root, "accessors");
    for (std::size_t m = 0; m < meshes->size(); ++m) {
        const json& mesh = (*meshes)[m];
        if (!mesh.is_object()) continue;
        const auto prims = mesh.find("primitives");
        if (prims == mesh.end() || !prims->is_array()) continue;
        for (std::size_t p = 0; p < prims->size(); ++p) {
            const json& prim = (*prims)[p];
            if (!prim.is_object()) continue;
            PTVK_CHECK_OK(check_index_accessor(prim, accessors, file, at("meshes", m) + "." + at("primitives", p)));
        }
    }
    return success();
}

}  // namespace

Result<void> check_json_depth(std::string_view text, const std::string& name, std::size_t line_base) {
    std::size_t depth = 0;
    std::size_t line = line_base;
    bool in_string = false;
    bool escaped = false;
    for (const char ch : text) {
        if (ch == '\n') ++line;
        if (in_string) {
            if (escaped) escaped = false;
            else if (ch == '\\') escaped = true;
            else if (ch == '"') in_string = false;
            continue;
        }
        if (ch == '"') {
            in_string = true;
        } else if (ch == '[' || ch == '{') {
            if (++depth > k_max_json_depth)
                return Error::at_line(name, line,
                                      "JSON nested deeper than " + std::to_string(k_max_json_depth) + " levels");
        } else if ((ch == ']' || ch == '}') && depth > 0) {
            --depth;
        }
    }
    return success();
}

Result<void> check_json_elements(const json& root, const std::string& file) {
    PTVK_CHECK_OK(check_buffer_views(root, file));
    PTVK_CHECK_OK(check_accessors(root, file));
    PTVK_CHECK_OK(check_node_transforms(root, file));
    return check_index_accessors(root, file);
}

}  // namespace ptvk::gltf
