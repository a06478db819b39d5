// TetBvh: a bounding-volume hierarchy over the tetrahedra of a mesh, in
// double precision, for the exact CPU reference renderer (ReferenceRenderer).
// It answers "which tets may this ray cross" (box tests, conservative) and,
// with ray_tet_interval, the exact parameter interval of the crossing.
//
// The exact crossing uses one plane per face, computed from the face's three
// vertex indices in a canonical (sorted) order. Two tets that share a face
// therefore evaluate the bit-identical plane, so along a ray the exit
// parameter of one tet equals the entry parameter of its neighbour exactly:
// a conforming mesh leaves neither gaps nor overlaps between segments, and a
// ray lying exactly in a shared face plane is given to one side only.
#pragma once

#include "mesh/TetMesh.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace ptvk {

struct TetBvhNode {
    glm::dvec3 lo{0.0};
    glm::dvec3 hi{0.0};
    // Leaf: count > 0 and the tets are order[first .. first+count).
    // Inner: count == 0 and the two children are nodes[first], nodes[first+1].
    std::uint32_t first = 0;
    std::uint32_t count = 0;
};

// The parameter interval [t_enter, t_exit] along o + t*d inside a tet, when
// non-empty, with the tet's four face planes (canonical order, see the file
// comment) so callers can take barycentric coordinates of points on the ray.
struct TetInterval {
    double t_enter = 0.0;
    double t_exit = 0.0;
    std::array<glm::dvec3, 4> normal{};  // plane of the face opposite vertex k (not normalised)
    std::array<glm::dvec3, 4> anchor{};  // a vertex of that face
    std::array<double, 4> side{};        // normal[k] . (vertex k - anchor[k]), nonzero

    // Barycentric coordinate of vertex k at p: the plane function of the
    // opposite face, which is 0 on that face and 1 at vertex k.
    double lambda(int k, const glm::dvec3& p) const;
};

class TetBvh {
public:
    // Builds over `positions` (the coordinates the rays will use: the
    // reference renderer passes recentred ones) with a binned surface-area
    // heuristic. Degenerate tets (a repeated vertex, or |V| <= 1e-12 L^3 like
    // find_degenerate_tets) are left out: they have no interior to cross.
    // Indices must be in range (TetMesh::validate).
    static TetBvh build(const std::vector<glm::dvec3>& positions, const std::vector<Tet>& tets);

    // Appends to `out` every tet whose (slightly padded) box the ray
    // o + t*d meets for some t in [t_min, t_max]. `stack` is caller-owned
    // scratch, reused between calls so a render allocates nothing per ray.
    void candidates(const glm::dvec3& o, const glm::dvec3& d, double t_min, double t_max,
                    std::vector<std::uint32_t>& stack, std::vector<std::uint32_t>& out) const;

    const std::vector<TetBvhNode>& nodes() const { return nodes_; }
    // Tet indices in leaf order (degenerate tets absent).
    const std::vector<std::uint32_t>& order() const { return order_; }
    std::size_t skipped_degenerate() const { return skipped_; }
    std::uint32_t depth() const { return depth_; }

private:
    std::vector<TetBvhNode> nodes_;
    std::vector<std::uint32_t> order_;
    std::size_t skipped_ = 0;
    std::uint32_t depth_ = 0;
};

// Exact entry/exit of the ray o + t*d through tet `tet` (vertex indices into
// `positions`), from its four face planes (canonical vertex order, see the
// file comment). Returns false when the ray misses the tet's interior (then
// `out` holds partial data).
// The interval may have t_exit == t_enter (an edge or vertex graze); callers
// drop it since it has zero length. Any vertex orientation is accepted.
bool ray_tet_interval(const std::vector<glm::dvec3>& positions, const Tet& tet, const glm::dvec3& o,
                      const glm::dvec3& d, TetInterval& out);

}  // namespace ptvk
