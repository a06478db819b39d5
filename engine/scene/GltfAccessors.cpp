#include "scene/GltfAccessors.hpp"

// TinyGLTF is the Debian shared library: the header declares it, and
// TINYGLTF_IMPLEMENTATION must not be defined here.
#include <tiny_gltf.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <type_traits>

namespace ptvk::gltf {

// glTF binary data is little-endian (glTF 2.0 §3.6.2.2); accessors are read
// with memcpy into native integers and floats.
static_assert(std::endian::native == std::endian::little, "the glTF reader assumes a little-endian host");

namespace {

const char* component_name(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "DOUBLE";
        default: return "unknown";
    }
}

std::size_t component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "unknown";
    }
}

int type_components(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        default: return 0;
    }
}

std::uint64_t sat_add(std::uint64_t a, std::uint64_t b) {
    return a > std::numeric_limits<std::uint64_t>::max() - b ? std::numeric_limits<std::uint64_t>::max() : a + b;
}
std::uint64_t sat_mul(std::uint64_t a, std::uint64_t b) {
    return (b != 0 && a > std::numeric_limits<std::uint64_t>::max() / b) ? std::numeric_limits<std::uint64_t>::max()
                                                                          : a * b;
}

template <class T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

// An integer component; normalised integers map as glTF 2.0 §3.11 lists
// for rotations: c / (2^n - 1) for unsigned types, max(c / (2^(n-1) - 1), -1)
// for signed ones.
template <class T>
double integer_component(const unsigned char* p, bool normalized) {
    const double v = load<T>(p);
    if (!normalized) return v;
    const double r = v / double(std::numeric_limits<T>::max());
    return std::is_signed_v<T> ? std::max(r, -1.0) : r;
}

// The accessor's own members against its user's rule.
Result<void> check_accessor_kind(const GltfSource& src, const tinygltf::Accessor& a, const std::string& el,
                                 const AccessorRule& rule) {
    if (a.sparse.isSparse) return src.fail(el, "sparse accessors are not supported");
    if (a.bufferView < 0) return src.fail(el, "has no bufferView (an all-zero accessor is not supported)");
    if (a.type != rule.type)
        return src.fail(el, std::string("type ") + type_name(a.type) + "; expected " + type_name(rule.type));
    if (std::find(rule.component_types.begin(), rule.component_types.end(), a.componentType) ==
        rule.component_types.end()) {
        std::string allowed;
        for (const int t : rule.component_types)
            allowed += (allowed.empty() ? "" : ", ") + std::string(component_name(t)) + " (" + std::to_string(t) + ")";
        return src.fail(el, "componentType " + std::to_string(a.componentType) + " (" +
                                component_name(a.componentType) + ") is not allowed here; expected " + allowed);
    }
    if (rule.ints_must_be_normalized && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
        return src.fail(el, "integer rotations must be normalized (glTF 2.0 §3.11)");
    if (a.count == 0) return src.fail(el, "count is 0 (glTF requires at least 1)");
    return success();
}

// The accessor's buffer view, which must lie inside its buffer
// (§3.6.2.4); returns the buffer's bytes.
Result<const std::vector<unsigned char>*> view_buffer(const GltfSource& src, const tinygltf::Accessor& a,
                                                      const std::string& el) {
    const tinygltf::Model& m = src.model;
    if (static_cast<std::size_t>(a.bufferView) >= m.bufferViews.size())
        return src.fail(el, no_such("bufferView", a.bufferView, m.bufferViews.size(), "buffer views"));
    const tinygltf::BufferView& bv = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const std::string bvel = at("bufferViews", static_cast<std::size_t>(a.bufferView));
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m.buffers.size())
        return src.fail(bvel, no_such("buffer", bv.buffer, m.buffers.size(), "buffers"));
    const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
        return src.fail(bvel, "bytes [" + std::to_string(bv.byteOffset) + ", " +
                                  std::to_string(sat_add(bv.byteOffset, bv.byteLength)) + ") run past the end of " +
                                  at("buffers", static_cast<std::size_t>(bv.buffer)) + " (" +
                                  std::to_string(data.size()) + " bytes)");
    return &data;
}

}  // namespace

double AccessorView::component(std::size_t i, std::size_t c) const {
    const unsigned char* p = base + i * stride + c * comp_size;
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return static_cast<double>(load<float>(p));
        case TINYGLTF_COMPONENT_TYPE_BYTE: return integer_component<std::int8_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return integer_component<std::uint8_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_SHORT: return integer_component<std::int16_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return integer_component<std::uint16_t>(p, normalized);
        default: return double(load<std::uint32_t>(p));  // UNSIGNED_INT, the only other type a view admits
    }
}

std::uint32_t AccessorView::index(std::size_t i) const {
    const unsigned char* p = base + i * stride;
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<std::uint16_t>(p);
        default: return load<std::uint32_t>(p);
    }
}

Result<AccessorView> accessor_view(const GltfSource& src, int index, const std::string& user, const AccessorRule& rule) {
    const tinygltf::Model& m = src.model;
    if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
        return src.fail(user, no_such("accessor", index, m.accessors.size(), "accessors"));
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
    const std::string el = accessor_element(user, index);
    PTVK_CHECK_OK(check_accessor_kind(src, a, el, rule));
    PTVK_TRY(const std::vector<unsigned char>* data, view_buffer(src, a, el));
    const tinygltf::BufferView& bv = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const std::string bvel = at("bufferViews", static_cast<std::size_t>(a.bufferView));
    const std::size_t csize = component_size(a.componentType);
    const std::size_t elem = csize * static_cast<std::size_t>(type_components(a.type));
    const std::size_t stride = bv.byteStride != 0 ? bv.byteStride : elem;
    if (bv.byteStride != 0 && bv.byteStride < elem)
        return src.fail(bvel, "byteStride " + std::to_string(bv.byteStride) + " is smaller than one element of " +
                                  at("accessors", static_cast<std::size_t>(index)) + " (" + std::to_string(elem) +
                                  " bytes)");
    // The last element ends at byteOffset + (count - 1) * stride + elem.
    const std::uint64_t need = sat_add(sat_add(a.byteOffset, sat_mul(a.count - 1, stride)), elem);
    if (need > bv.byteLength)
        return src.fail(el, std::to_string(a.count) + " elements of " + std::to_string(elem) + " bytes (stride " +
                                std::to_string(stride) + ") from byteOffset " + std::to_string(a.byteOffset) +
                                " need " + std::to_string(need) + " bytes, but " + bvel + " holds " +
                                std::to_string(bv.byteLength));
    AccessorView v;
    v.base = data->data() + bv.byteOffset + a.byteOffset;
    v.stride = stride;
    v.count = a.count;
    v.comp_size = csize;
    v.component_type = a.componentType;
    v.normalized = a.normalized;
    return v;
}

Result<std::vector<glm::dvec3>> read_vec3(const GltfSource& src, int index, const std::string& user) {
    const AccessorRule rule{TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
    PTVK_TRY(const AccessorView v, accessor_view(src, index, user, rule));
    std::vector<glm::dvec3> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
        out[i] = glm::dvec3(v.component(i, 0), v.component(i, 1), v.component(i, 2));
        if (!all_finite(out[i]))
            return src.fail(accessor_element(user, index), "element " + std::to_string(i) + " is not finite");
    }
    return out;
}

}  // namespace ptvk::gltf
