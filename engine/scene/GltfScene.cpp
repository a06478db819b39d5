#include "scene/GltfScene.hpp"

#include "scene/GltfBuffers.hpp"
#include "scene/GltfElement.hpp"
#include "scene/GltfGlb.hpp"
#include "scene/GltfPrecheck.hpp"
#include "core/FileBytes.hpp"

// TinyGLTF is the Debian shared library: the header declares it, and
// TINYGLTF_IMPLEMENTATION must not be defined here.
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <utility>

namespace ptvk {

// glTF binary data is little-endian (glTF 2.0 §3.6.2.2); accessors are read
// with memcpy into native integers and floats.
static_assert(std::endian::native == std::endian::little, "the glTF reader assumes a little-endian host");

namespace {

using json = nlohmann::json;

using gltf::at;
using gltf::element_error;
using gltf::GlbParts;

// Output cap: one node may instance a large mesh many times, so the output
// is bounded by this rather than by the file size (flat normals store 3
// vertices a triangle: about 160 bytes each).
constexpr std::uint64_t k_max_triangles = std::uint64_t(1) << 22;
// Likewise for instanced primitives (each costs work even when skipped) and
// for the node paths stored in camera tracks.
constexpr std::uint64_t k_max_primitive_instances = std::uint64_t(1) << 20;
constexpr std::uint64_t k_max_track_poses = std::uint64_t(1) << 18;


// ------------------------------------------------------------ TinyGLTF glue

struct FsContext {
    std::set<std::string> allowed;  // canonical paths of the checked buffer files
};

// Only the buffer files checked above may be opened: TinyGLTF would
// otherwise also search the current directory ("."), and read every image
// file, although only material factors are used.
bool fs_file_exists(const std::string& path, void* user) {
    const auto* ctx = static_cast<const FsContext*>(user);
    std::error_code ec;
    const std::filesystem::path canon = std::filesystem::weakly_canonical(path, ec);
    return !ec && ctx->allowed.count(canon.string()) > 0;
}

std::string fs_expand(const std::string& path, void*) { return path; }

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    if (!fs_file_exists(path, user)) {
        if (err) *err += "not a checked buffer file: " + path + "\n";
        return false;
    }
    auto bytes = read_file_bytes(path);
    if (!bytes) {
        if (err) *err += bytes.error().message + "\n";
        return false;
    }
    out->assign(bytes->begin(), bytes->end());
    return true;
}

bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is disabled\n";
    return false;
}

// Textures are not drawn (the opaque pass uses the base colour factor), so
// image bytes are never decoded: no stb_image on untrusted data.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// TinyGLTF's messages are newline-separated and may quote a whole data URI:
// one line, each part cut short.
std::string tidy(const std::string& text, bool drop_image_lines) {
    std::string out;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        start = end + 1;
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
        if (line.empty()) continue;
        // Images are never opened (fs_file_exists), so TinyGLTF warns about
        // each one; those warnings say nothing about what ptvk uses.
        if (drop_image_lines && (line.find("image") != std::string::npos || line.rfind("File not found", 0) == 0))
            continue;
        if (line.size() > 200) line = line.substr(0, 200) + "...";
        out += (out.empty() ? "" : "; ") + line;
    }
    return out;
}

// ------------------------------------------------------------ accessors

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

// A checked view of one accessor: every element lies inside its buffer
// view, and the view inside its buffer (glTF 2.0 §3.6.2.1, §3.6.2.4).
struct AccessorView {
    const unsigned char* base = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    std::size_t comp_size = 0;
    int component_type = 0;
    bool normalized = false;

    // Normalised integers map to [0, 1] or [-1, 1] as glTF 2.0 §3.11 lists
    // for rotations: max(c / (2^(n-1) - 1), -1) for signed types.
    double component(std::size_t i, std::size_t c) const {
        const unsigned char* p = base + i * stride + c * comp_size;
        switch (component_type) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                float f;
                std::memcpy(&f, p, 4);
                return static_cast<double>(f);
            }
            case TINYGLTF_COMPONENT_TYPE_BYTE: {
                std::int8_t v;
                std::memcpy(&v, p, 1);
                return normalized ? std::max(double(v) / 127.0, -1.0) : double(v);
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
                std::uint8_t v;
                std::memcpy(&v, p, 1);
                return normalized ? double(v) / 255.0 : double(v);
            }
            case TINYGLTF_COMPONENT_TYPE_SHORT: {
                std::int16_t v;
                std::memcpy(&v, p, 2);
                return normalized ? std::max(double(v) / 32767.0, -1.0) : double(v);
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t v;
                std::memcpy(&v, p, 2);
                return normalized ? double(v) / 65535.0 : double(v);
            }
            default: {  // UNSIGNED_INT, the only other type a view admits
                std::uint32_t v;
                std::memcpy(&v, p, 4);
                return double(v);
            }
        }
    }

    std::uint32_t index(std::size_t i) const {
        const unsigned char* p = base + i * stride;
        switch (component_type) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t v;
                std::memcpy(&v, p, 2);
                return v;
            }
            default: {
                std::uint32_t v;
                std::memcpy(&v, p, 4);
                return v;
            }
        }
    }
};

struct AccessorRule {
    int type;                        // TINYGLTF_TYPE_*
    std::vector<int> component_types;
    bool ints_must_be_normalized;    // animation rotations (§3.11)
};

// ------------------------------------------------------------ the loader

struct NodeTrs {
    bool has_matrix = false;
    glm::dmat4 matrix{1.0};
    glm::dvec3 translation{0.0};
    glm::dvec4 rotation{0.0, 0.0, 0.0, 1.0};
    glm::dvec3 scale{1.0};
    glm::dmat4 local{1.0};
};

glm::dmat4 trs_matrix(const glm::dvec3& t, const glm::dvec4& r, const glm::dvec3& s) {
    // glm::dquat takes (w, x, y, z); glTF stores (x, y, z, w).
    const glm::dquat q(r.w, r.x, r.y, r.z);
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), s);
}

bool all_finite(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

class Loader {
public:
    Loader(const tinygltf::Model& model, const std::string& file) : m_(model), file_(file) {}

    Result<GltfScene> run() {
        out_.source = file_;
        // §3.12: an asset whose required extension is not supported MUST NOT be loaded.
        if (!m_.extensionsRequired.empty())
            return fail("extensionsRequired[0]", "extension '" + m_.extensionsRequired[0] + "' is not supported");
        PTVK_CHECK_OK(read_nodes());
        PTVK_CHECK_OK(read_hierarchy());
        PTVK_CHECK_OK(select_scene());
        for (const std::size_t n : order_) {
            const tinygltf::Node& node = m_.nodes[n];
            if (node.mesh >= 0) PTVK_CHECK_OK(read_node_mesh(n));
            if (node.camera >= 0) PTVK_CHECK_OK(read_node_camera(n));
        }
        PTVK_CHECK_OK(check_animations());
        PTVK_CHECK_OK(build_camera_tracks());
        compute_bounds();
        return std::move(out_);
    }

private:
    Error fail(const std::string& element, const std::string& msg) const { return element_error(file_, element, msg); }

    // ---------------------------------------------------------- nodes

    Result<void> read_nodes() {
        trs_.resize(m_.nodes.size());
        for (std::size_t i = 0; i < m_.nodes.size(); ++i) {
            const tinygltf::Node& n = m_.nodes[i];
            const std::string el = at("nodes", i);
            auto check = [&](const std::vector<double>& v, std::size_t want, const char* what) -> Result<void> {
                if (!v.empty() && v.size() != want)
                    return fail(el, std::string(what) + " has " + std::to_string(v.size()) + " values; expected " +
                                        std::to_string(want));
                if (!all_finite(v)) return fail(el, std::string(what) + " is not finite");
                return success();
            };
            PTVK_CHECK_OK(check(n.matrix, 16, "matrix"));
            PTVK_CHECK_OK(check(n.translation, 3, "translation"));
            PTVK_CHECK_OK(check(n.rotation, 4, "rotation"));
            PTVK_CHECK_OK(check(n.scale, 3, "scale"));
            NodeTrs& t = trs_[i];
            if (!n.matrix.empty()) {
                // §3.5.3: the matrix MUST be decomposable to TRS, so affine.
                // (A matrix next to TRS properties was refused before
                // TinyGLTF, which drops the TRS silently.)
                const double* mv = n.matrix.data();
                if (std::abs(mv[3]) > 1e-9 || std::abs(mv[7]) > 1e-9 || std::abs(mv[11]) > 1e-9 ||
                    std::abs(mv[15] - 1.0) > 1e-9)
                    return fail(el, "matrix is not affine (its last row is not 0 0 0 1)");
                t.has_matrix = true;
                t.matrix = glm::make_mat4(mv);  // column-major, as glTF stores it
                t.local = t.matrix;
                continue;
            }
            if (!n.translation.empty()) t.translation = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
            if (!n.scale.empty()) t.scale = glm::dvec3(n.scale[0], n.scale[1], n.scale[2]);
            if (!n.rotation.empty()) {
                const glm::dvec4 q(n.rotation[0], n.rotation[1], n.rotation[2], n.rotation[3]);
                const double len = glm::length(q);
                if (!(len > 1e-12)) return fail(el, "rotation is a zero quaternion");
                t.rotation = q / len;  // unit by the spec; renormalise the file's rounding
            }
            t.local = trs_matrix(t.translation, t.rotation, t.scale);
        }
        return success();
    }

    Result<void> read_hierarchy() {
        const std::size_t n = m_.nodes.size();
        parent_.assign(n, -1);
        for (std::size_t i = 0; i < n; ++i) {
            const auto& children = m_.nodes[i].children;
            for (std::size_t k = 0; k < children.size(); ++k) {
                const int c = children[k];
                const std::string el = at("nodes", i) + "." + at("children", k);
                if (c < 0 || static_cast<std::size_t>(c) >= n)
                    return fail(el, "node " + std::to_string(c) + " does not exist (" + std::to_string(n) + " nodes)");
                if (static_cast<std::size_t>(c) == i) return fail(el, "a node cannot be its own child");
                if (parent_[c] >= 0)
                    return fail(at("nodes", static_cast<std::size_t>(c)),
                                "is a child of both nodes[" + std::to_string(parent_[c]) + "] and nodes[" +
                                    std::to_string(i) + "] (the hierarchy must be disjoint trees, §3.5.2)");
                parent_[c] = static_cast<int>(i);
            }
        }
        // With one parent each, a node that no root reaches lies on (or
        // under) a cycle.
        std::vector<char> reached(n, 0);
        std::vector<std::size_t> stack;
        for (std::size_t i = 0; i < n; ++i)
            if (parent_[i] < 0) stack.push_back(i);
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            reached[i] = 1;
            for (const int c : m_.nodes[i].children) stack.push_back(static_cast<std::size_t>(c));
        }
        for (std::size_t i = 0; i < n; ++i)
            if (!reached[i]) return fail(at("nodes", i), "lies on a cycle of the node hierarchy (§3.5.2)");
        return success();
    }

    // The default scene (`scene`), else scenes[0], else every root node.
    Result<void> select_scene() {
        std::vector<std::size_t> roots;
        if (m_.scenes.empty()) {
            for (std::size_t i = 0; i < m_.nodes.size(); ++i)
                if (parent_[i] < 0) roots.push_back(i);
        } else {
            const int s = m_.defaultScene >= 0 ? m_.defaultScene : 0;
            if (static_cast<std::size_t>(s) >= m_.scenes.size())
                return fail("scene", "scene " + std::to_string(s) + " does not exist (" +
                                         std::to_string(m_.scenes.size()) + " scenes)");
            const auto& nodes = m_.scenes[static_cast<std::size_t>(s)].nodes;
            std::vector<char> listed(m_.nodes.size(), 0);
            for (std::size_t k = 0; k < nodes.size(); ++k) {
                const int r = nodes[k];
                const std::string el = at("scenes", static_cast<std::size_t>(s)) + "." + at("nodes", k);
                if (r < 0 || static_cast<std::size_t>(r) >= m_.nodes.size())
                    return fail(el, "node " + std::to_string(r) + " does not exist (" +
                                        std::to_string(m_.nodes.size()) + " nodes)");
                if (parent_[r] >= 0)
                    return fail(el, "nodes[" + std::to_string(r) + "] is not a root (it is a child of nodes[" +
                                        std::to_string(parent_[r]) + "])");
                if (listed[r]) return fail(el, "nodes[" + std::to_string(r) + "] is listed twice");
                listed[r] = 1;
                roots.push_back(static_cast<std::size_t>(r));
            }
        }
        // Parents before children, so each world transform is one product.
        world_.assign(m_.nodes.size(), glm::dmat4(1.0));
        in_scene_.assign(m_.nodes.size(), 0);
        std::vector<std::size_t> stack(roots.rbegin(), roots.rend());
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            world_[i] = parent_[i] < 0 ? trs_[i].local : world_[static_cast<std::size_t>(parent_[i])] * trs_[i].local;
            in_scene_[i] = 1;
            order_.push_back(i);
            const auto& ch = m_.nodes[i].children;
            for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(static_cast<std::size_t>(*it));
        }
        return success();
    }

    // ---------------------------------------------------------- accessors

    Result<AccessorView> view(int index, const std::string& user, const AccessorRule& rule) const {
        if (index < 0 || static_cast<std::size_t>(index) >= m_.accessors.size())
            return fail(user, "accessor " + std::to_string(index) + " does not exist (" +
                                  std::to_string(m_.accessors.size()) + " accessors)");
        const tinygltf::Accessor& a = m_.accessors[static_cast<std::size_t>(index)];
        const std::string el = user + ": " + at("accessors", static_cast<std::size_t>(index));
        if (a.sparse.isSparse) return fail(el, "sparse accessors are not supported");
        if (a.bufferView < 0) return fail(el, "has no bufferView (an all-zero accessor is not supported)");
        if (a.type != rule.type)
            return fail(el, std::string("type ") + type_name(a.type) + "; expected " + type_name(rule.type));
        if (std::find(rule.component_types.begin(), rule.component_types.end(), a.componentType) ==
            rule.component_types.end()) {
            std::string allowed;
            for (const int t : rule.component_types)
                allowed += (allowed.empty() ? "" : ", ") + std::string(component_name(t)) + " (" + std::to_string(t) + ")";
            return fail(el, "componentType " + std::to_string(a.componentType) + " (" +
                                component_name(a.componentType) + ") is not allowed here; expected " + allowed);
        }
        if (rule.ints_must_be_normalized && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
            return fail(el, "integer rotations must be normalized (glTF 2.0 §3.11)");
        if (a.count == 0) return fail(el, "count is 0 (glTF requires at least 1)");
        if (static_cast<std::size_t>(a.bufferView) >= m_.bufferViews.size())
            return fail(el, "bufferView " + std::to_string(a.bufferView) + " does not exist (" +
                                std::to_string(m_.bufferViews.size()) + " buffer views)");
        const tinygltf::BufferView& bv = m_.bufferViews[static_cast<std::size_t>(a.bufferView)];
        const std::string bvel = at("bufferViews", static_cast<std::size_t>(a.bufferView));
        if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m_.buffers.size())
            return fail(bvel, "buffer " + std::to_string(bv.buffer) + " does not exist (" +
                                  std::to_string(m_.buffers.size()) + " buffers)");
        const std::vector<unsigned char>& data = m_.buffers[static_cast<std::size_t>(bv.buffer)].data;
        if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
            return fail(bvel, "bytes [" + std::to_string(bv.byteOffset) + ", " +
                                  std::to_string(sat_add(bv.byteOffset, bv.byteLength)) + ") run past the end of " +
                                  at("buffers", static_cast<std::size_t>(bv.buffer)) + " (" +
                                  std::to_string(data.size()) + " bytes)");
        const std::size_t csize = component_size(a.componentType);
        const std::size_t elem = csize * static_cast<std::size_t>(type_components(a.type));
        const std::size_t stride = bv.byteStride != 0 ? bv.byteStride : elem;
        if (bv.byteStride != 0 && bv.byteStride < elem)
            return fail(bvel, "byteStride " + std::to_string(bv.byteStride) + " is smaller than one element of " +
                                  at("accessors", static_cast<std::size_t>(index)) + " (" + std::to_string(elem) +
                                  " bytes)");
        // The last element ends at byteOffset + (count - 1) * stride + elem.
        const std::uint64_t need = sat_add(sat_add(a.byteOffset, sat_mul(a.count - 1, stride)), elem);
        if (need > bv.byteLength)
            return fail(el, std::to_string(a.count) + " elements of " + std::to_string(elem) + " bytes (stride " +
                                std::to_string(stride) + ") from byteOffset " + std::to_string(a.byteOffset) +
                                " need " + std::to_string(need) + " bytes, but " + bvel + " holds " +
                                std::to_string(bv.byteLength));
        AccessorView v;
        v.base = data.data() + bv.byteOffset + a.byteOffset;
        v.stride = stride;
        v.count = a.count;
        v.comp_size = csize;
        v.component_type = a.componentType;
        v.normalized = a.normalized;
        return v;
    }

    Result<std::vector<glm::dvec3>> read_vec3(int index, const std::string& user) const {
        const AccessorRule rule{TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
        PTVK_TRY(const AccessorView v, view(index, user, rule));
        std::vector<glm::dvec3> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            out[i] = glm::dvec3(v.component(i, 0), v.component(i, 1), v.component(i, 2));
            if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
                return fail(user + ": " + at("accessors", static_cast<std::size_t>(index)),
                            "element " + std::to_string(i) + " is not finite");
        }
        return out;
    }

    // ---------------------------------------------------------- meshes

    Result<void> read_node_mesh(std::size_t n) {
        const tinygltf::Node& node = m_.nodes[n];
        const std::string nel = at("nodes", n);
        if (static_cast<std::size_t>(node.mesh) >= m_.meshes.size())
            return fail(nel + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist (" +
                                           std::to_string(m_.meshes.size()) + " meshes)");
        // §3.7.3: a skinned mesh ignores its node's transform and follows the
        // joints instead; drawing it at the node would put it in the wrong place.
        if (node.skin >= 0) return fail(nel, "skinned meshes are not supported");
        const std::size_t mi = static_cast<std::size_t>(node.mesh);
        const tinygltf::Mesh& mesh = m_.meshes[mi];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            if (++primitive_instances_ > k_max_primitive_instances)
                return fail(nel, "the scene instances more than " + std::to_string(k_max_primitive_instances) +
                                     " mesh primitives");
            PTVK_CHECK_OK(read_primitive(n, mi, p));
        }
        return success();
    }

    Result<void> read_primitive(std::size_t n, std::size_t mi, std::size_t pi) {
        const tinygltf::Node& node = m_.nodes[n];
        const tinygltf::Mesh& mesh = m_.meshes[mi];
        const tinygltf::Primitive& prim = mesh.primitives[pi];
        const std::string el = at("meshes", mi) + "." + at("primitives", pi);

        // §3.7.2.1 topology types: lists, strips and fans of triangles are
        // surfaces; points and lines have nothing to shade.
        const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        static const char* mode_names[] = {"points", "lines", "line loop", "line strip"};
        if (mode >= 0 && mode <= 3)
            return fail(el, "mode " + std::to_string(mode) + " (" + mode_names[mode] +
                                ") is not supported; only triangles (4), triangle strips (5) and triangle fans (6)");
        if (mode > 6) return fail(el, "mode " + std::to_string(mode) + " is not a glTF primitive mode (0 to 6)");

        // Morph targets at zero weight leave the base shape, which is what is
        // drawn; any other weight would move the vertices (§3.7.2.2).
        if (!prim.targets.empty()) {
            const std::vector<double>& w = node.weights.empty() ? mesh.weights : node.weights;
            if (std::any_of(w.begin(), w.end(), [](double x) { return x != 0.0; }))
                return fail(el, "morph targets with non-zero weights are not supported");
        }

        const auto pos_it = prim.attributes.find("POSITION");
        if (pos_it == prim.attributes.end()) {
            // §3.7.2.1: without positions a client SHOULD skip the primitive.
            if (warned_.insert({mi, pi}).second)
                out_.warnings.push_back(file_ + ": " + el + ": no POSITION attribute; skipped");
            return success();
        }
        PTVK_TRY(const std::vector<glm::dvec3> local_pos, read_vec3(pos_it->second, el + ".attributes.POSITION"));
        const std::size_t nv = local_pos.size();
        if (nv > std::numeric_limits<std::uint32_t>::max())
            return fail(el + ".attributes.POSITION", "more than 2^32 - 1 vertices");

        std::vector<std::uint32_t> elements;
        if (prim.indices >= 0) {
            const std::string iel = el + ".indices";
            // §3.7.2.1: indices are unsigned byte, short or int scalars.
            const AccessorRule rule{TINYGLTF_TYPE_SCALAR,
                                    {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                    false};
            PTVK_TRY(const AccessorView v, view(prim.indices, iel, rule));
            elements.resize(v.count);
            for (std::size_t i = 0; i < v.count; ++i) {
                elements[i] = v.index(i);
                if (elements[i] >= nv)
                    return fail(iel, "index " + std::to_string(elements[i]) + " (element " + std::to_string(i) +
                                         ") is out of range (" + std::to_string(nv) + " vertices)");
            }
        } else {
            elements.resize(nv);
            for (std::size_t i = 0; i < nv; ++i) elements[i] = static_cast<std::uint32_t>(i);
        }

        // Triangle lists from the topology (§3.7.2.1): strip triangle i is
        // {v_i, v_(i+1+i%2), v_(i+2-i%2)}, fan triangle i is {v_(i+1), v_(i+2), v_0},
        // which keeps every triangle's winding.
        const std::size_t ne = elements.size();
        const char* what = prim.indices >= 0 ? " indices" : " vertices";
        std::vector<std::uint32_t> tris;
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (ne % 3 != 0)
                return fail(el, std::to_string(ne) + what + " is not a multiple of 3 for a triangle list");
            tris = std::move(elements);
        } else {
            if (ne < 3) return fail(el, std::to_string(ne) + what + " cannot make a triangle strip or fan");
            tris.reserve(3 * (ne - 2));
            for (std::size_t i = 0; i + 2 < ne; ++i) {
                if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                    tris.push_back(elements[i]);
                    tris.push_back(elements[i + 1 + i % 2]);
                    tris.push_back(elements[i + 2 - i % 2]);
                } else {
                    tris.push_back(elements[i + 1]);
                    tris.push_back(elements[i + 2]);
                    tris.push_back(elements[0]);
                }
            }
        }
        const std::uint64_t ntri = tris.size() / 3;
        if (ntri > k_max_triangles - total_triangles_)
            return fail(el, "the scene's meshes exceed " + std::to_string(k_max_triangles) + " triangles");
        total_triangles_ += ntri;

        const glm::dmat4& w = world_[n];
        const glm::dmat3 w3(w);
        const double det = glm::determinant(w3);
        // §3.7.2.1: a negative determinant of the global transform makes the
        // triangles clockwise; swap two corners so front faces stay
        // counter-clockwise in world space for the renderer.
        if (det < 0.0)
            for (std::size_t t = 0; t < tris.size(); t += 3) std::swap(tris[t + 1], tris[t + 2]);

        GltfMesh out;
        out.name = mesh.name.empty() ? at("meshes", mi) : mesh.name;
        out.node = n;
        out.mesh = mi;
        out.primitive = pi;
        PTVK_TRY(out.base_colour, base_colour(prim.material, el));
        std::vector<glm::dvec3> world_pos(nv);
        for (std::size_t i = 0; i < nv; ++i) world_pos[i] = glm::dvec3(w * glm::dvec4(local_pos[i], 1.0));

        const auto nrm_it = prim.attributes.find("NORMAL");
        const bool invertible = std::isfinite(det) && std::abs(det) > 0.0;
        if (nrm_it != prim.attributes.end() && invertible) {
            const std::string nel = el + ".attributes.NORMAL";
            PTVK_TRY(const std::vector<glm::dvec3> local_nrm, read_vec3(nrm_it->second, nel));
            if (local_nrm.size() != nv)
                return fail(nel, "has " + std::to_string(local_nrm.size()) + " elements but POSITION has " +
                                     std::to_string(nv));
            // Normals transform by the inverse transpose, which stays
            // perpendicular to the surface under non-uniform scale.
            const glm::dmat3 nm = glm::inverseTranspose(w3);
            std::size_t zero = 0;
            out.normals.resize(nv);
            for (std::size_t i = 0; i < nv; ++i) {
                const glm::dvec3 v = nm * local_nrm[i];
                const double len = glm::length(v);
                if (len > 0.0 && std::isfinite(len)) {
                    out.normals[i] = v / len;
                } else {
                    out.normals[i] = glm::dvec3(0.0, 0.0, 1.0);
                    ++zero;
                }
            }
            if (zero > 0 && warned_.insert({mi, pi}).second)
                out_.warnings.push_back(file_ + ": " + nel + ": " + std::to_string(zero) +
                                        " normals have zero length; replaced by +Z");
            out.positions = std::move(world_pos);
            out.indices = std::move(tris);
        } else {
            // §3.7.2.1: without normals a client MUST compute flat normals,
            // so every triangle gets its own three vertices. (A singular
            // transform has no normal matrix; its flattened triangles get
            // the same treatment.)
            out.positions.reserve(tris.size());
            out.normals.reserve(tris.size());
            out.indices.reserve(tris.size());
            for (std::size_t t = 0; t < tris.size(); t += 3) {
                const glm::dvec3& a = world_pos[tris[t]];
                const glm::dvec3& b = world_pos[tris[t + 1]];
                const glm::dvec3& c = world_pos[tris[t + 2]];
                const glm::dvec3 cr = glm::cross(b - a, c - a);
                const double len = glm::length(cr);
                // A zero-area triangle covers no pixel; any unit normal will do.
                const glm::dvec3 nrm = len > 0.0 && std::isfinite(len) ? cr / len : glm::dvec3(0.0, 0.0, 1.0);
                for (const glm::dvec3* p : {&a, &b, &c}) {
                    out.indices.push_back(static_cast<std::uint32_t>(out.positions.size()));
                    out.positions.push_back(*p);
                    out.normals.push_back(nrm);
                }
            }
        }
        for (const glm::dvec3& p : out.positions)
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                return fail(at("nodes", n), "its world transform takes " + el + " outside the finite range");
        out_.meshes.push_back(std::move(out));
        return success();
    }

    // §3.9.6: a primitive without a material uses the default material,
    // whose base colour factor is (1, 1, 1, 1).
    Result<glm::dvec4> base_colour(int material, const std::string& el) const {
        if (material < 0) return glm::dvec4(1.0);
        if (static_cast<std::size_t>(material) >= m_.materials.size())
            return fail(el + ".material", "material " + std::to_string(material) + " does not exist (" +
                                              std::to_string(m_.materials.size()) + " materials)");
        const auto& f = m_.materials[static_cast<std::size_t>(material)].pbrMetallicRoughness.baseColorFactor;
        const std::string mel = at("materials", static_cast<std::size_t>(material)) +
                                ".pbrMetallicRoughness.baseColorFactor";
        if (f.size() != 4) return fail(mel, "has " + std::to_string(f.size()) + " values; expected 4");
        if (!all_finite(f)) return fail(mel, "is not finite");
        return glm::dvec4(f[0], f[1], f[2], f[3]);
    }

    // ---------------------------------------------------------- cameras

    Result<void> read_node_camera(std::size_t n) {
        const tinygltf::Node& node = m_.nodes[n];
        if (static_cast<std::size_t>(node.camera) >= m_.cameras.size())
            return fail(at("nodes", n) + ".camera", "camera " + std::to_string(node.camera) + " does not exist (" +
                                                        std::to_string(m_.cameras.size()) + " cameras)");
        const std::size_t ci = static_cast<std::size_t>(node.camera);
        const tinygltf::Camera& c = m_.cameras[ci];
        const std::string el = at("cameras", ci);
        GltfCamera cam;
        cam.name = !c.name.empty() ? c.name : !node.name.empty() ? node.name : el;
        cam.node_name = node.name;
        cam.node = n;
        cam.camera = ci;
        cam.world = world_[n];
        auto finite = [](std::initializer_list<double> v) {
            return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
        };
        // Value ranges from the camera schema (glTF 2.0 §5.12 to §5.14).
        if (c.type == "perspective") {
            const tinygltf::PerspectiveCamera& p = c.perspective;
            if (!finite({p.yfov, p.znear, p.zfar, p.aspectRatio})) return fail(el, "has a non-finite value");
            if (!(p.yfov > 0.0 && p.yfov < glm::pi<double>()))
                return fail(el + ".perspective.yfov", std::to_string(p.yfov) + " is not in (0, pi)");
            if (!(p.znear > 0.0)) return fail(el + ".perspective.znear", "must be positive");
            if (p.zfar != 0.0 && !(p.zfar > p.znear))
                return fail(el + ".perspective.zfar", "must be greater than znear");
            if (p.aspectRatio < 0.0) return fail(el + ".perspective.aspectRatio", "must be positive");
            cam.yfov_rad = p.yfov;
            cam.aspect = p.aspectRatio;
            cam.znear = p.znear;
            cam.zfar = p.zfar;
        } else if (c.type == "orthographic") {
            const tinygltf::OrthographicCamera& o = c.orthographic;
            if (!finite({o.xmag, o.ymag, o.znear, o.zfar})) return fail(el, "has a non-finite value");
            // Zero is forbidden; a negative magnification mirrors the
            // image, which the engine's camera cannot express.
            if (!(o.xmag > 0.0) || !(o.ymag > 0.0))
                return fail(el + ".orthographic", "xmag and ymag must be positive (mirrored projections are not supported)");
            if (o.znear < 0.0) return fail(el + ".orthographic.znear", "must not be negative");
            if (!(o.zfar > o.znear)) return fail(el + ".orthographic.zfar", "must be greater than znear");
            cam.ortho = true;
            cam.xmag = o.xmag;
            cam.ymag = o.ymag;
            cam.znear = o.znear;
            cam.zfar = o.zfar;
        } else {
            return fail(el + ".type", "'" + c.type + "' is not perspective or orthographic");
        }
        out_.cameras.push_back(std::move(cam));
        return success();
    }

    // ---------------------------------------------------------- animations

    // Every channel's references, in every animation: cheap, and an
    // out-of-range index is an error wherever it is.
    Result<void> check_animations() const {
        for (std::size_t a = 0; a < m_.animations.size(); ++a) {
            const tinygltf::Animation& anim = m_.animations[a];
            std::set<std::pair<int, std::string>> targets;
            for (std::size_t c = 0; c < anim.channels.size(); ++c) {
                const tinygltf::AnimationChannel& ch = anim.channels[c];
                const std::string el = at("animations", a) + "." + at("channels", c);
                if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= anim.samplers.size())
                    return fail(el + ".sampler", "sampler " + std::to_string(ch.sampler) + " does not exist (" +
                                                     std::to_string(anim.samplers.size()) + " samplers)");
                // §3.11: a channel without a target node is to be ignored.
                if (ch.target_node < 0) continue;
                if (static_cast<std::size_t>(ch.target_node) >= m_.nodes.size())
                    return fail(el + ".target.node", "node " + std::to_string(ch.target_node) + " does not exist (" +
                                                         std::to_string(m_.nodes.size()) + " nodes)");
                const std::string& path = ch.target_path;
                if (path != "translation" && path != "rotation" && path != "scale" && path != "weights")
                    return fail(el + ".target.path", "'" + path + "' is not translation, rotation, scale or weights");
                if (!targets.insert({ch.target_node, path}).second)
                    return fail(el, "a second channel for nodes[" + std::to_string(ch.target_node) + "] " + path +
                                        " (§3.11 allows one)");
            }
        }
        return success();
    }

    Result<GltfSampler> read_sampler(std::size_t a, int si, const std::string& path) const {
        const tinygltf::AnimationSampler& s = m_.animations[a].samplers[static_cast<std::size_t>(si)];
        const std::string el = at("animations", a) + "." + at("samplers", static_cast<std::size_t>(si));
        GltfSampler out;
        out.rotation = path == "rotation";
        if (s.interpolation == "LINEAR") out.interpolation = GltfInterpolation::Linear;
        else if (s.interpolation == "STEP") out.interpolation = GltfInterpolation::Step;
        else if (s.interpolation == "CUBICSPLINE") out.interpolation = GltfInterpolation::CubicSpline;
        else return fail(el + ".interpolation", "'" + s.interpolation + "' is not LINEAR, STEP or CUBICSPLINE");

        const std::string iel = el + ".input";
        const AccessorRule time_rule{TINYGLTF_TYPE_SCALAR, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
        PTVK_TRY(const AccessorView in, view(s.input, iel, time_rule));
        out.times.resize(in.count);
        for (std::size_t i = 0; i < in.count; ++i) {
            out.times[i] = in.component(i, 0);
            if (!std::isfinite(out.times[i]))
                return fail(iel + ": " + at("accessors", static_cast<std::size_t>(s.input)),
                            "time " + std::to_string(i) + " is not finite");
            // §3.11: sampler inputs MUST be strictly increasing.
            if (i > 0 && !(out.times[i] > out.times[i - 1]))
                return fail(iel + ": " + at("accessors", static_cast<std::size_t>(s.input)),
                            "time " + std::to_string(i) + " (" + std::to_string(out.times[i]) +
                                ") is not greater than the one before");
        }

        const std::string oel = el + ".output";
        const bool cubic = out.interpolation == GltfInterpolation::CubicSpline;
        AccessorRule rule{TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
        if (out.rotation)
            rule = {TINYGLTF_TYPE_VEC4,
                    {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                     TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                    true};
        PTVK_TRY(const AccessorView ov, view(s.output, oel, rule));
        const std::size_t want = in.count * (cubic ? 3 : 1);
        const std::string oacc = oel + ": " + at("accessors", static_cast<std::size_t>(s.output));
        if (ov.count != want)
            return fail(oacc, "has " + std::to_string(ov.count) + " elements; expected " + std::to_string(want) +
                                  (cubic ? " (in-tangent, value, out-tangent per input time)" : " (one per input time)"));
        const std::size_t comps = out.rotation ? 4 : 3;
        out.values.resize(ov.count, glm::dvec4(0.0));
        for (std::size_t i = 0; i < ov.count; ++i) {
            glm::dvec4& v = out.values[i];
            for (std::size_t c = 0; c < comps; ++c) v[static_cast<glm::length_t>(c)] = ov.component(i, c);
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || !std::isfinite(v.w))
                return fail(oacc, "element " + std::to_string(i) + " is not finite");
            // Rotation keys are unit quaternions; tangents (cubic elements
            // 0 and 2 of each key) are not.
            if (out.rotation && (!cubic || i % 3 == 1)) {
                const double len = glm::length(v);
                if (!(len > 1e-12)) return fail(oacc, "element " + std::to_string(i) + " is a zero quaternion");
                v /= len;
            }
        }
        return out;
    }

    // One track per (animation, camera) where the animation moves a node on
    // the camera's path. Flags pushed down the hierarchy find those pairs
    // in O(nodes) per animation; the stored paths are capped because a
    // deep chain of camera nodes would otherwise cost nodes^2.
    Result<void> build_camera_tracks() {
        std::vector<std::size_t> camera_of(m_.nodes.size(), std::numeric_limits<std::size_t>::max());
        for (std::size_t ci = 0; ci < out_.cameras.size(); ++ci) camera_of[out_.cameras[ci].node] = ci;
        std::uint64_t poses = 0;
        for (std::size_t a = 0; a < m_.animations.size(); ++a) {
            const tinygltf::Animation& anim = m_.animations[a];
            // channels_of[n]: this animation's TRS channels on node n.
            std::vector<std::vector<std::size_t>> channels_of(m_.nodes.size());
            bool any = false;
            for (std::size_t c = 0; c < anim.channels.size(); ++c) {
                const tinygltf::AnimationChannel& ch = anim.channels[c];
                if (ch.target_node < 0 || ch.target_path == "weights") continue;
                const std::size_t n = static_cast<std::size_t>(ch.target_node);
                if (!in_scene_[n]) continue;
                channels_of[n].push_back(c);
                any = true;
            }
            if (!any) continue;
            std::vector<char> moved(m_.nodes.size(), 0);  // n or an ancestor is animated
            std::map<int, std::shared_ptr<const GltfSampler>> samplers;
            for (const std::size_t n : order_) {  // parents first
                moved[n] = static_cast<char>(!channels_of[n].empty() || (parent_[n] >= 0 && moved[parent_[n]]));
                if (!moved[n] || camera_of[n] == std::numeric_limits<std::size_t>::max()) continue;
                std::vector<std::size_t> path;
                for (int p = static_cast<int>(n); p >= 0; p = parent_[static_cast<std::size_t>(p)])
                    path.push_back(static_cast<std::size_t>(p));
                std::reverse(path.begin(), path.end());
                poses += path.size();
                if (poses > k_max_track_poses)
                    return fail(at("animations", a), "animated camera paths exceed " +
                                                         std::to_string(k_max_track_poses) + " nodes in all");
                CameraTrack track;
                track.camera = camera_of[n];
                track.animation = a;
                track.animation_name = anim.name.empty() ? at("animations", a) : anim.name;
                for (const std::size_t pn : path) {
                    GltfNodePose pose;
                    pose.node = pn;
                    pose.has_matrix = trs_[pn].has_matrix;
                    pose.matrix = trs_[pn].matrix;
                    pose.translation = trs_[pn].translation;
                    pose.rotation = trs_[pn].rotation;
                    pose.scale = trs_[pn].scale;
                    for (const std::size_t c : channels_of[pn]) {
                        const tinygltf::AnimationChannel& ch = anim.channels[c];
                        // §3.11: an animated node has TRS properties only.
                        if (pose.has_matrix)
                            return fail(at("nodes", pn), "has a matrix but " + at("animations", a) + "." +
                                                             at("channels", c) + " animates its " + ch.target_path +
                                                             " (only TRS nodes may be animated, §3.11)");
                        std::shared_ptr<const GltfSampler>& s = samplers[ch.sampler];
                        if (!s) {
                            PTVK_TRY(GltfSampler decoded, read_sampler(a, ch.sampler, ch.target_path));
                            s = std::make_shared<const GltfSampler>(std::move(decoded));
                        } else if (s->rotation != (ch.target_path == "rotation")) {
                            return fail(at("animations", a) + "." + at("channels", c),
                                        "shares its sampler between a rotation and a translation or scale");
                        }
                        if (ch.target_path == "translation") pose.translation_track = s;
                        else if (ch.target_path == "rotation") pose.rotation_track = s;
                        else pose.scale_track = s;
                    }
                    track.path.push_back(std::move(pose));
                }
                out_.camera_tracks.push_back(std::move(track));
            }
        }
        return success();
    }

    void compute_bounds() {
        bool first = true;
        for (const GltfMesh& mesh : out_.meshes)
            for (const glm::dvec3& p : mesh.positions) {
                if (first) {
                    out_.bounds.min = out_.bounds.max = p;
                    first = false;
                } else {
                    out_.bounds.min = glm::min(out_.bounds.min, p);
                    out_.bounds.max = glm::max(out_.bounds.max, p);
                }
            }
    }

    const tinygltf::Model& m_;
    const std::string& file_;
    GltfScene out_;
    std::vector<NodeTrs> trs_;
    std::vector<int> parent_;
    std::vector<glm::dmat4> world_;
    std::vector<char> in_scene_;
    std::vector<std::size_t> order_;  // the scene's nodes, parents first
    std::uint64_t total_triangles_ = 0;
    std::uint64_t primitive_instances_ = 0;
    std::set<std::pair<std::size_t, std::size_t>> warned_;  // (mesh, primitive): one warning each, not per instance
};

// Appendix C: spherical linear interpolation along the shorter arc.
glm::dvec4 slerp(const glm::dvec4& a, glm::dvec4 b, double s) {
    double d = glm::dot(a, b);
    if (d < 0.0) {
        b = -b;
        d = -d;
    }
    glm::dvec4 r;
    if (d > 0.9995) {
        r = a + s * (b - a);  // nearly parallel: sin(theta) would lose all precision
    } else {
        const double theta = std::acos(d);
        r = (std::sin((1.0 - s) * theta) * a + std::sin(s * theta) * b) / std::sin(theta);
    }
    const double len = glm::length(r);
    return len > 0.0 ? r / len : a;
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

// ------------------------------------------------------------ evaluation

glm::dvec4 GltfSampler::sample(double t) const {
    const std::size_t n = times.size();
    const bool cubic = interpolation == GltfInterpolation::CubicSpline;
    auto key = [&](std::size_t k) { return cubic ? values[3 * k + 1] : values[k]; };
    if (n == 0 || values.size() < (cubic ? 3 * n : n)) return rotation ? glm::dvec4(0, 0, 0, 1) : glm::dvec4(0.0);
    // Before the first and after the last key the value is held (§3.11).
    if (!(t > times.front())) return key(0);
    if (t >= times.back()) return key(n - 1);
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const double td = times[k + 1] - times[k];
    const double s = (t - times[k]) / td;
    switch (interpolation) {
        case GltfInterpolation::Step: return key(k);
        case GltfInterpolation::Linear:
            return rotation ? slerp(key(k), key(k + 1), s) : key(k) + s * (key(k + 1) - key(k));
        case GltfInterpolation::CubicSpline: {
            // Appendix C: cubic Hermite spline with the key's out-tangent b_k
            // and the next key's in-tangent a_(k+1), both scaled by td.
            const double s2 = s * s;
            const double s3 = s2 * s;
            const glm::dvec4 v0 = values[3 * k + 1];
            const glm::dvec4 b0 = values[3 * k + 2];
            const glm::dvec4 a1 = values[3 * (k + 1)];
            const glm::dvec4 v1 = values[3 * (k + 1) + 1];
            glm::dvec4 p = (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * td * b0 + (-2 * s3 + 3 * s2) * v1 +
                           (s3 - s2) * td * a1;
            if (rotation) {
                const double len = glm::length(p);
                p = len > 0.0 ? p / len : v0;
            }
            return p;
        }
    }
    return key(k);
}

glm::dmat4 GltfNodePose::local_at(double t) const {
    if (has_matrix) return matrix;
    const glm::dvec3 tr = translation_track ? glm::dvec3(translation_track->sample(t)) : translation;
    const glm::dvec4 r = rotation_track ? rotation_track->sample(t) : rotation;
    const glm::dvec3 sc = scale_track ? glm::dvec3(scale_track->sample(t)) : scale;
    return trs_matrix(tr, r, sc);
}

std::vector<double> CameraTrack::keyframe_times() const {
    std::vector<double> t;
    for (const GltfNodePose& p : path)
        for (const auto* s : {&p.translation_track, &p.rotation_track, &p.scale_track})
            if (*s) t.insert(t.end(), (*s)->times.begin(), (*s)->times.end());
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
}

glm::dmat4 CameraTrack::world_at(double t) const {
    glm::dmat4 w(1.0);
    for (const GltfNodePose& p : path) w = w * p.local_at(t);
    return w;
}

std::size_t GltfScene::triangle_count() const {
    std::size_t n = 0;
    for (const GltfMesh& m : meshes) n += m.triangle_count();
    return n;
}

std::optional<std::size_t> GltfScene::find_camera(std::string_view name) const {
    for (std::size_t i = 0; i < cameras.size(); ++i)
        if (cameras[i].name == name) return i;
    for (std::size_t i = 0; i < cameras.size(); ++i)
        if (!cameras[i].node_name.empty() && cameras[i].node_name == name) return i;
    return std::nullopt;
}

const CameraTrack* GltfScene::track_for(std::size_t camera, std::string_view animation_name) const {
    for (const CameraTrack& t : camera_tracks)
        if (t.camera == camera && (animation_name.empty() || t.animation_name == animation_name)) return &t;
    return nullptr;
}

// ------------------------------------------------------------ loading

Result<GltfScene> parse_gltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                             bool binary) {
    // TinyGLTF takes lengths as unsigned int.
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        return Error::in_file(name, "larger than 4 GiB, which TinyGLTF cannot read");
    GlbParts glb;
    std::string_view json_text = bytes;
    if (binary) {
        PTVK_TRY(glb, gltf::parse_glb(bytes, name));
        json_text = glb.json;
    }
    const std::string where = binary ? "the JSON chunk: " : "";
    PTVK_CHECK_OK(gltf::check_json_depth(json_text, name, 1));
    json root;
    try {
        root = json::parse(json_text.begin(), json_text.end());
    } catch (const json::exception& e) {
        // e.what() is "[json.exception.parse_error.101] parse error at line L, column C: ..."
        std::string msg = e.what();
        if (const std::size_t close = msg.find("] "); msg.rfind("[json.exception", 0) == 0 && close != std::string::npos)
            msg = msg.substr(close + 2);
        return Error::in_file(name, where + "malformed JSON: " + msg);
    }
    if (!root.is_object()) return Error::in_file(name, where + "the top level is not a JSON object");
    std::error_code ec;
    const std::filesystem::path base = base_dir.empty() ? base_dir : std::filesystem::absolute(base_dir, ec);
    if (ec) return Error::in_file(name, "cannot resolve the folder " + base_dir.string() + ": " + ec.message());
    PTVK_TRY(std::set<std::string> files, gltf::check_buffers(root, name, base, binary ? &glb : nullptr));
    PTVK_CHECK_OK(gltf::check_json_elements(root, name));

    FsContext ctx{std::move(files)};
    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&skip_image, nullptr);
    gltf.SetFsCallbacks(tinygltf::FsCallbacks{&fs_file_exists, &fs_expand, &fs_read, &fs_write, &ctx});
    tinygltf::Model model;
    std::string err;
    std::string warn;
    bool ok = false;
    // TinyGLTF reports through err/warn, but nlohmann and the standard
    // library underneath it may throw: nothing escapes this function.
    try {
        if (binary)
            ok = gltf.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base.string());
        else
            ok = gltf.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                          base.string());
    } catch (const std::exception& e) {
        return Error::in_file(name, std::string("TinyGLTF: ") + e.what());
    }
    if (!ok) {
        std::string msg = tidy(err, false);
        if (msg.empty()) msg = "failed without a message";
        const std::string w = tidy(warn, true);
        return Error::in_file(name, "TinyGLTF: " + msg + (w.empty() ? "" : " (warnings: " + w + ")"));
    }
    try {
        Loader loader(model, name);
        PTVK_TRY(GltfScene scene, loader.run());
        for (const std::string& text : {err, warn}) {
            const std::string w = tidy(text, true);
            if (!w.empty()) scene.warnings.push_back(name + ": TinyGLTF: " + w);
        }
        return scene;
    } catch (const std::exception& e) {  // allocation failure on a huge but valid file
        return Error::in_file(name, std::string("while reading the model: ") + e.what());
    }
}

Result<GltfScene> load_gltf(const std::string& path) {
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    if (ext != ".gltf" && ext != ".glb") return Error::in_file(path, "expected a .gltf or .glb file");
    PTVK_TRY(const std::string bytes, read_file_bytes(path));
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(path, ec);
    if (ec) return Error::in_file(path, "cannot resolve the path: " + ec.message());
    return parse_gltf(bytes, path, abs.parent_path(), ext == ".glb");
}

CameraDesc camera_desc_from_gltf(const GltfCamera& camera, const glm::dmat4& world, double focus_distance) {
    CameraDesc d;
    d.projection = camera.ortho ? Projection::Orthographic : Projection::Perspective;
    // §3.10.1: the camera looks down its local -Z, +Y up, +X right. The
    // node's scale is not part of the view: only directions are taken.
    const glm::dvec3 eye(world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    glm::dvec3 forward(world * glm::dvec4(0.0, 0.0, -1.0, 0.0));
    glm::dvec3 up(world * glm::dvec4(0.0, 1.0, 0.0, 0.0));
    const double fl = glm::length(forward);
    const double ul = glm::length(up);
    forward = fl > 0.0 && std::isfinite(fl) ? forward / fl : glm::dvec3(0.0, 0.0, -1.0);
    up = ul > 0.0 && std::isfinite(ul) ? up / ul : glm::dvec3(0.0, 1.0, 0.0);
    const double dist = focus_distance > 0.0 && std::isfinite(focus_distance) ? focus_distance : 1.0;
    d.eye = eye;
    d.target = eye + forward * dist;
    d.up = up;
    if (camera.ortho) {
        d.ortho_height = 2.0 * camera.ymag;  // ymag is the half-height
    } else {
        d.fov_y_deg = glm::degrees(camera.yfov_rad);
    }
    d.near_plane = camera.znear;
    d.far_plane = camera.zfar;
    d.orbit = OrbitPath{};  // the glTF animation, not an orbit, moves this camera
    return d;
}

}  // namespace ptvk
