#include "scene/GltfMeshes.hpp"

#include "scene/GltfAccessors.hpp"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ptvk::gltf {

namespace {

// Output cap: one node may instance a large mesh many times, so the output
// is bounded by this rather than by the file size (flat normals store 3
// vertices a triangle: about 160 bytes each).
constexpr std::uint64_t k_max_triangles = std::uint64_t(1) << 22;
// Likewise for instanced primitives: each costs work even when skipped.
constexpr std::uint64_t k_max_primitive_instances = std::uint64_t(1) << 20;

// §3.7.2.1 topology types: lists, strips and fans of triangles are
// surfaces; points and lines have nothing to shade. Returns the mode.
Result<int> surface_mode(const GltfSource& src, const tinygltf::Primitive& prim, const std::string& el) {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    static const char* mode_names[] = {"points", "lines", "line loop", "line strip"};
    if (mode >= 0 && mode <= 3)
        return src.fail(el, "mode " + std::to_string(mode) + " (" + mode_names[mode] +
                                ") is not supported; only triangles (4), triangle strips (5) and triangle fans (6)");
    if (mode > 6) return src.fail(el, "mode " + std::to_string(mode) + " is not a glTF primitive mode (0 to 6)");
    return mode;
}

// §3.7.2.1: without normals a client MUST compute flat normals, so every
// triangle gets its own three vertices. (A singular transform has no
// normal matrix; its flattened triangles get the same treatment.)
void flat_shade(GltfMesh& mesh, const std::vector<glm::dvec3>& world_pos, const std::vector<std::uint32_t>& tris) {
    mesh.positions.reserve(tris.size());
    mesh.normals.reserve(tris.size());
    mesh.indices.reserve(tris.size());
    for (std::size_t t = 0; t < tris.size(); t += 3) {
        const glm::dvec3& a = world_pos[tris[t]];
        const glm::dvec3& b = world_pos[tris[t + 1]];
        const glm::dvec3& c = world_pos[tris[t + 2]];
        const glm::dvec3 cr = glm::cross(b - a, c - a);
        const double len = glm::length(cr);
        // A zero-area triangle covers no pixel; any unit normal will do.
        const glm::dvec3 nrm = len > 0.0 && std::isfinite(len) ? cr / len : glm::dvec3(0.0, 0.0, 1.0);
        for (const glm::dvec3* p : {&a, &b, &c}) {
            mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
            mesh.positions.push_back(*p);
            mesh.normals.push_back(nrm);
        }
    }
}

}  // namespace

Result<void> GltfMeshReader::read_node_mesh(std::size_t n) {
    const tinygltf::Model& m = src_.model;
    const tinygltf::Node& node = m.nodes[n];
    const std::string nel = at("nodes", n);
    if (static_cast<std::size_t>(node.mesh) >= m.meshes.size())
        return src_.fail(nel + ".mesh", no_such("mesh", node.mesh, m.meshes.size(), "meshes"));
    // §3.7.3: a skinned mesh ignores its node's transform and follows the
    // joints instead; drawing it at the node would put it in the wrong place.
    if (node.skin >= 0) return src_.fail(nel, "skinned meshes are not supported");
    const std::size_t mi = static_cast<std::size_t>(node.mesh);
    for (std::size_t p = 0; p < m.meshes[mi].primitives.size(); ++p) {
        if (++primitive_instances_ > k_max_primitive_instances)
            return src_.fail(nel, "the scene instances more than " + std::to_string(k_max_primitive_instances) +
                                      " mesh primitives");
        PTVK_CHECK_OK(read_primitive(n, mi, p));
    }
    return success();
}

Result<void> GltfMeshReader::read_primitive(std::size_t n, std::size_t mi, std::size_t pi) {
    const tinygltf::Node& node = src_.model.nodes[n];
    const tinygltf::Mesh& mesh = src_.model.meshes[mi];
    const tinygltf::Primitive& prim = mesh.primitives[pi];
    const std::string el = at("meshes", mi) + "." + at("primitives", pi);
    PTVK_TRY(const int mode, surface_mode(src_, prim, el));

    // Morph targets at zero weight leave the base shape, which is what is
    // drawn; any other weight would move the vertices (§3.7.2.2).
    if (!prim.targets.empty()) {
        const std::vector<double>& w = node.weights.empty() ? mesh.weights : node.weights;
        if (std::any_of(w.begin(), w.end(), [](double x) { return x != 0.0; }))
            return src_.fail(el, "morph targets with non-zero weights are not supported");
    }

    const auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) {
        // §3.7.2.1: without positions a client SHOULD skip the primitive.
        warn_once(mi, pi, src_.file + ": " + el + ": no POSITION attribute; skipped");
        return success();
    }
    PTVK_TRY(const std::vector<glm::dvec3> local_pos, read_vec3(src_, pos_it->second, el + ".attributes.POSITION"));
    const std::size_t nv = local_pos.size();
    if (nv > std::numeric_limits<std::uint32_t>::max())
        return src_.fail(el + ".attributes.POSITION", "more than 2^32 - 1 vertices");
    PTVK_TRY(std::vector<std::uint32_t> elements, read_elements(prim, el, nv));
    PTVK_TRY(std::vector<std::uint32_t> tris, triangulate(mode, std::move(elements), prim.indices >= 0, el));

    const glm::dmat4& w = h_.world[n];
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
        PTVK_CHECK_OK(smooth_normals(out, nrm_it->second, el, w3, std::move(world_pos), std::move(tris)));
    } else {
        flat_shade(out, world_pos, tris);
    }
    for (const glm::dvec3& p : out.positions)
        if (!all_finite(p))
            return src_.fail(at("nodes", n), "its world transform takes " + el + " outside the finite range");
    out_.meshes.push_back(std::move(out));
    return success();
}

// The primitive's vertex indices, each below the vertex count; without an
// index accessor, 0, 1, ... in order.
Result<std::vector<std::uint32_t>> GltfMeshReader::read_elements(const tinygltf::Primitive& prim,
                                                                 const std::string& el, std::size_t nv) const {
    std::vector<std::uint32_t> elements;
    if (prim.indices < 0) {
        elements.resize(nv);
        for (std::size_t i = 0; i < nv; ++i) elements[i] = static_cast<std::uint32_t>(i);
        return elements;
    }
    const std::string iel = el + ".indices";
    // §3.7.2.1: indices are unsigned byte, short or int scalars.
    const AccessorRule rule{TINYGLTF_TYPE_SCALAR,
                            {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                            false};
    PTVK_TRY(const AccessorView v, accessor_view(src_, prim.indices, iel, rule));
    elements.resize(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
        elements[i] = v.index(i);
        if (elements[i] >= nv)
            return src_.fail(iel, "index " + std::to_string(elements[i]) + " (element " + std::to_string(i) +
                                      ") is out of range (" + std::to_string(nv) + " vertices)");
    }
    return elements;
}

// Triangle lists from the topology (§3.7.2.1): strip triangle i is
// {v_i, v_(i+1+i%2), v_(i+2-i%2)}, fan triangle i is {v_(i+1), v_(i+2), v_0},
// which keeps every triangle's winding. Counts against the scene's cap.
Result<std::vector<std::uint32_t>> GltfMeshReader::triangulate(int mode, std::vector<std::uint32_t> elements,
                                                               bool indexed, const std::string& el) {
    const std::size_t ne = elements.size();
    const char* what = indexed ? " indices" : " vertices";
    std::vector<std::uint32_t> tris;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (ne % 3 != 0) return src_.fail(el, std::to_string(ne) + what + " is not a multiple of 3 for a triangle list");
        tris = std::move(elements);
    } else {
        if (ne < 3) return src_.fail(el, std::to_string(ne) + what + " cannot make a triangle strip or fan");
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
        return src_.fail(el, "the scene's meshes exceed " + std::to_string(k_max_triangles) + " triangles");
    total_triangles_ += ntri;
    return tris;
}

// Normals transform by the inverse transpose of the node's linear part,
// which stays perpendicular to the surface under non-uniform scale.
Result<void> GltfMeshReader::smooth_normals(GltfMesh& mesh, int normal_accessor, const std::string& el,
                                            const glm::dmat3& w3, std::vector<glm::dvec3> world_pos,
                                            std::vector<std::uint32_t> tris) {
    const std::string nel = el + ".attributes.NORMAL";
    PTVK_TRY(const std::vector<glm::dvec3> local_nrm, read_vec3(src_, normal_accessor, nel));
    const std::size_t nv = world_pos.size();
    if (local_nrm.size() != nv)
        return src_.fail(nel, "has " + std::to_string(local_nrm.size()) + " elements but POSITION has " +
                                  std::to_string(nv));
    const glm::dmat3 nm = glm::inverseTranspose(w3);
    std::size_t zero = 0;
    mesh.normals.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        const glm::dvec3 v = nm * local_nrm[i];
        const double len = glm::length(v);
        if (len > 0.0 && std::isfinite(len)) {
            mesh.normals[i] = v / len;
        } else {
            mesh.normals[i] = glm::dvec3(0.0, 0.0, 1.0);
            ++zero;
        }
    }
    if (zero > 0)
        warn_once(mesh.mesh, mesh.primitive,
                  src_.file + ": " + nel + ": " + std::to_string(zero) + " normals have zero length; replaced by +Z");
    mesh.positions = std::move(world_pos);
    mesh.indices = std::move(tris);
    return success();
}

// §3.9.6: a primitive without a material uses the default material,
// whose base colour factor is (1, 1, 1, 1).
Result<glm::dvec4> GltfMeshReader::base_colour(int material, const std::string& el) const {
    const std::vector<tinygltf::Material>& materials = src_.model.materials;
    if (material < 0) return glm::dvec4(1.0);
    if (static_cast<std::size_t>(material) >= materials.size())
        return src_.fail(el + ".material", no_such("material", material, materials.size(), "materials"));
    const auto& f = materials[static_cast<std::size_t>(material)].pbrMetallicRoughness.baseColorFactor;
    const std::string mel = at("materials", static_cast<std::size_t>(material)) + ".pbrMetallicRoughness.baseColorFactor";
    if (f.size() != 4) return src_.fail(mel, "has " + std::to_string(f.size()) + " values; expected 4");
    if (!all_finite(f)) return src_.fail(mel, "is not finite");
    return glm::dvec4(f[0], f[1], f[2], f[3]);
}

void GltfMeshReader::warn_once(std::size_t mi, std::size_t pi, std::string text) {
    if (warned_.insert({mi, pi}).second) out_.warnings.push_back(std::move(text));
}

}  // namespace ptvk::gltf
