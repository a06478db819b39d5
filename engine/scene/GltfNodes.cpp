#include "scene/GltfNodes.hpp"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace ptvk::gltf {

namespace {

// A node property of `want` values (or none), every one finite.
Result<void> check_values(const GltfSource& src, const std::string& el, const std::vector<double>& v,
                          std::size_t want, const char* what) {
    if (!v.empty() && v.size() != want)
        return src.fail(el, std::string(what) + " has " + std::to_string(v.size()) + " values; expected " +
                                std::to_string(want));
    if (!all_finite(v)) return src.fail(el, std::string(what) + " is not finite");
    return success();
}

Result<NodeTrs> read_node_trs(const GltfSource& src, std::size_t i) {
    const tinygltf::Node& n = src.model.nodes[i];
    const std::string el = at("nodes", i);
    PTVK_CHECK_OK(check_values(src, el, n.matrix, 16, "matrix"));
    PTVK_CHECK_OK(check_values(src, el, n.translation, 3, "translation"));
    PTVK_CHECK_OK(check_values(src, el, n.rotation, 4, "rotation"));
    PTVK_CHECK_OK(check_values(src, el, n.scale, 3, "scale"));
    NodeTrs t;
    if (!n.matrix.empty()) {
        // §3.5.3: the matrix MUST be decomposable to TRS, so affine.
        // (A matrix next to TRS properties was refused before
        // TinyGLTF, which drops the TRS silently.)
        const double* mv = n.matrix.data();
        if (std::abs(mv[3]) > 1e-9 || std::abs(mv[7]) > 1e-9 || std::abs(mv[11]) > 1e-9 ||
            std::abs(mv[15] - 1.0) > 1e-9)
            return src.fail(el, "matrix is not affine (its last row is not 0 0 0 1)");
        t.has_matrix = true;
        t.matrix = glm::make_mat4(mv);  // column-major, as glTF stores it
        t.local = t.matrix;
        return t;
    }
    if (!n.translation.empty()) t.translation = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
    if (!n.scale.empty()) t.scale = glm::dvec3(n.scale[0], n.scale[1], n.scale[2]);
    if (!n.rotation.empty()) {
        const glm::dvec4 q(n.rotation[0], n.rotation[1], n.rotation[2], n.rotation[3]);
        const double len = glm::length(q);
        if (!(len > 1e-12)) return src.fail(el, "rotation is a zero quaternion");
        t.rotation = q / len;  // unit by the spec; renormalise the file's rounding
    }
    t.local = trs_matrix(t.translation, t.rotation, t.scale);
    return t;
}

// Each node's parent from the children lists: one parent at most
// (§3.5.2), no node its own child.
Result<std::vector<int>> read_parents(const GltfSource& src) {
    const std::vector<tinygltf::Node>& nodes = src.model.nodes;
    const std::size_t n = nodes.size();
    std::vector<int> parent(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& children = nodes[i].children;
        for (std::size_t k = 0; k < children.size(); ++k) {
            const int c = children[k];
            const std::string el = at("nodes", i) + "." + at("children", k);
            if (c < 0 || static_cast<std::size_t>(c) >= n) return src.fail(el, no_such("node", c, n, "nodes"));
            if (static_cast<std::size_t>(c) == i) return src.fail(el, "a node cannot be its own child");
            if (parent[c] >= 0)
                return src.fail(at("nodes", static_cast<std::size_t>(c)),
                                "is a child of both nodes[" + std::to_string(parent[c]) + "] and nodes[" +
                                    std::to_string(i) + "] (the hierarchy must be disjoint trees, §3.5.2)");
            parent[c] = static_cast<int>(i);
        }
    }
    return parent;
}

// Visits the trees under `roots` depth first, each node before its
// children and children in the order they are listed. With one parent
// each (read_parents), no node is visited twice.
template <class Visit>
void depth_first(const tinygltf::Model& m, const std::vector<std::size_t>& roots, Visit visit) {
    std::vector<std::size_t> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        const std::size_t i = stack.back();
        stack.pop_back();
        visit(i);
        const auto& ch = m.nodes[i].children;
        for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(static_cast<std::size_t>(*it));
    }
}

// With one parent each, a node that no root reaches lies on (or under) a
// cycle.
Result<void> check_acyclic(const GltfSource& src, const std::vector<int>& parent) {
    const std::size_t n = parent.size();
    std::vector<std::size_t> roots;
    for (std::size_t i = 0; i < n; ++i)
        if (parent[i] < 0) roots.push_back(i);
    std::vector<char> reached(n, 0);
    depth_first(src.model, roots, [&reached](std::size_t i) { reached[i] = 1; });
    for (std::size_t i = 0; i < n; ++i)
        if (!reached[i]) return src.fail(at("nodes", i), "lies on a cycle of the node hierarchy (§3.5.2)");
    return success();
}

// The default scene's root nodes: each exists, is a root and is listed once.
Result<std::vector<std::size_t>> scene_roots(const GltfSource& src, const std::vector<int>& parent) {
    const tinygltf::Model& m = src.model;
    std::vector<std::size_t> roots;
    if (m.scenes.empty()) {
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            if (parent[i] < 0) roots.push_back(i);
        return roots;
    }
    const int s = m.defaultScene >= 0 ? m.defaultScene : 0;
    if (static_cast<std::size_t>(s) >= m.scenes.size())
        return src.fail("scene", no_such("scene", s, m.scenes.size(), "scenes"));
    const auto& nodes = m.scenes[static_cast<std::size_t>(s)].nodes;
    std::vector<char> listed(m.nodes.size(), 0);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        const int r = nodes[k];
        const std::string el = at("scenes", static_cast<std::size_t>(s)) + "." + at("nodes", k);
        if (r < 0 || static_cast<std::size_t>(r) >= m.nodes.size())
            return src.fail(el, no_such("node", r, m.nodes.size(), "nodes"));
        if (parent[r] >= 0)
            return src.fail(el, "nodes[" + std::to_string(r) + "] is not a root (it is a child of nodes[" +
                                    std::to_string(parent[r]) + "])");
        if (listed[r]) return src.fail(el, "nodes[" + std::to_string(r) + "] is listed twice");
        listed[r] = 1;
        roots.push_back(static_cast<std::size_t>(r));
    }
    return roots;
}

// Parents before children, so each world transform is one product.
void place_scene(const tinygltf::Model& m, const std::vector<std::size_t>& roots, GltfHierarchy& h) {
    h.world.assign(m.nodes.size(), glm::dmat4(1.0));
    h.in_scene.assign(m.nodes.size(), 0);
    depth_first(m, roots, [&h](std::size_t i) {
        const int p = h.parent[i];
        h.world[i] = p < 0 ? h.trs[i].local : h.world[static_cast<std::size_t>(p)] * h.trs[i].local;
        h.in_scene[i] = 1;
        h.order.push_back(i);
    });
}

}  // namespace

glm::dmat4 trs_matrix(const glm::dvec3& t, const glm::dvec4& r, const glm::dvec3& s) {
    // glm::dquat takes (w, x, y, z); glTF stores (x, y, z, w).
    const glm::dquat q(r.w, r.x, r.y, r.z);
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), s);
}

Result<GltfHierarchy> read_hierarchy(const GltfSource& src) {
    GltfHierarchy h;
    h.trs.reserve(src.model.nodes.size());
    for (std::size_t i = 0; i < src.model.nodes.size(); ++i) {
        PTVK_TRY(NodeTrs t, read_node_trs(src, i));
        h.trs.push_back(t);
    }
    PTVK_TRY(h.parent, read_parents(src));
    PTVK_CHECK_OK(check_acyclic(src, h.parent));
    PTVK_TRY(const std::vector<std::size_t> roots, scene_roots(src, h.parent));
    place_scene(src.model, roots, h);
    return h;
}

}  // namespace ptvk::gltf
