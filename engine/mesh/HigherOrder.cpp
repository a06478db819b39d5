#include "mesh/HigherOrder.hpp"

#include "mesh/CellSplit.hpp"

#include <algorithm>
#include <span>

namespace ptvk {
namespace {

using Weight = DerivedPoints::Weight;

constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                  {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr int kHexFaces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
// VTK hexahedron corners in the unit cube.
constexpr int kHexCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

constexpr int kWedgeEdges[9][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}};
constexpr int kWedgeQuads[3][4] = {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
// The wedge's node lattice as three triangle layers (corners A B C, then
// mid-edges AB BC CA): bottom, middle (vertical mid-edges and quad face
// centres), top.
constexpr int kWedgeLayers[3][6] = {{0, 1, 2, 6, 7, 8}, {12, 13, 14, 15, 16, 17}, {3, 4, 5, 9, 10, 11}};
// A triangle's four midpoint sub-triangles, in the parent's winding.
constexpr int kSubTriangles[4][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}};

// VTK_QUADRATIC_TETRA into 8: a tet at each corner, and the inner
// octahedron cut along its 6-8 diagonal into four tets around it (ring
// 4-5-9-7). Each face of the parent is cut into its four midpoint
// triangles, so neighbours conform whatever diagonal is chosen inside.
constexpr int kQuadTetSplit[8][4] = {{0, 4, 6, 7}, {4, 1, 5, 8}, {6, 5, 2, 9}, {7, 8, 9, 3},
                                     {6, 8, 4, 5}, {6, 8, 5, 9}, {6, 8, 9, 7}, {6, 8, 7, 4}};

// Sorted corner ids: the key two cells agree on for a shared quad face.
std::array<std::uint32_t, 4> face_key(const QuadraticCell& c, const int (&f)[4]) {
    std::array<std::uint32_t, 4> k{};
    for (int i = 0; i < 4; ++i) k[static_cast<std::size_t>(i)] = c.node[static_cast<std::size_t>(f[i])];
    std::sort(k.begin(), k.end());
    return k;
}

// The serendipity centre of an 8-node quad face: -1/4 corners + 1/2 mids.
template <std::size_t NE>
std::uint32_t face_centre(const QuadraticCell& c, const int (&f)[4], const int (&edges)[NE][2], int first_edge_slot,
                          DerivedPoints& derived) {
    std::vector<Weight> w;
    for (int v : f) w.emplace_back(c.node[static_cast<std::size_t>(v)], -0.25);
    for (std::size_t e = 0; e < NE; ++e) {
        const bool a = std::find(std::begin(f), std::end(f), edges[e][0]) != std::end(f);
        const bool b = std::find(std::begin(f), std::end(f), edges[e][1]) != std::end(f);
        if (a && b) w.emplace_back(c.node[static_cast<std::size_t>(first_edge_slot) + e], 0.5);
    }
    return derived.add_shared(face_key(c, f), w);
}

void subdivide_hex(QuadraticCell& c, DerivedPoints& derived, std::vector<Tet>& out) {
    for (std::size_t f = 0; f < 6; ++f)
        if (c.node[20 + f] == kMissingNode) c.node[20 + f] = face_centre(c, kHexFaces[f], kHexEdges, 8, derived);
    if (c.node[26] == kMissingNode) {
        std::vector<Weight> w;
        for (std::size_t e = 8; e < 12; ++e) w.emplace_back(c.node[8 + e], -0.25);  // vertical edges 04 15 26 37
        for (std::size_t f = 0; f < 4; ++f) w.emplace_back(c.node[20 + f], 0.5);    // side faces
        c.node[26] = derived.add(w);
    }
    // Lattice position (0..2 per axis) of every node: corners at 0 or 2,
    // the others at the mean of the corners they sit between.
    std::uint32_t grid[3][3][3];
    auto put = [&](std::span<const int> corners, std::uint32_t id) {
        int p[3] = {0, 0, 0};
        for (int v : corners)
            for (int a = 0; a < 3; ++a) p[a] += 2 * kHexCorner[v][a];
        const int n = static_cast<int>(corners.size());
        grid[p[0] / n][p[1] / n][p[2] / n] = id;
    };
    for (int v = 0; v < 8; ++v) put(std::span<const int>(&v, 1), c.node[static_cast<std::size_t>(v)]);
    for (std::size_t e = 0; e < 12; ++e) put(kHexEdges[e], c.node[8 + e]);
    for (std::size_t f = 0; f < 6; ++f) put(kHexFaces[f], c.node[20 + f]);
    static constexpr int all[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    put(all, c.node[26]);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                std::array<std::uint32_t, 8> h{};
                for (int v = 0; v < 8; ++v)
                    h[static_cast<std::size_t>(v)] = grid[i + kHexCorner[v][0]][j + kHexCorner[v][1]][k + kHexCorner[v][2]];
                split_hex(std::span<const std::uint32_t, 8>(h.data(), 8), out);
            }
}

void subdivide_wedge(QuadraticCell& c, DerivedPoints& derived, std::vector<Tet>& out) {
    for (std::size_t f = 0; f < 3; ++f)
        if (c.node[15 + f] == kMissingNode) c.node[15 + f] = face_centre(c, kWedgeQuads[f], kWedgeEdges, 6, derived);
    for (int layer = 0; layer < 2; ++layer)
        for (const auto& t : kSubTriangles) {
            std::array<std::uint32_t, 6> w{};
            for (int v = 0; v < 3; ++v) {
                w[static_cast<std::size_t>(v)] = c.node[static_cast<std::size_t>(kWedgeLayers[layer][t[v]])];
                w[static_cast<std::size_t>(v + 3)] = c.node[static_cast<std::size_t>(kWedgeLayers[layer + 1][t[v]])];
            }
            split_wedge(std::span<const std::uint32_t, 6>(w.data(), 6), out);
        }
}

// Nodes: corners 0-4 (apex 4), base mid-edges 5 (01) 6 (12) 7 (23) 8 (30),
// lateral mid-edges 9 (04) 10 (14) 11 (24) 12 (34), base centre 13. The
// half-height square 9-10-11-12 cuts the pyramid into the top half-size
// pyramid and a frustum; the frustum is four half-size corner pyramids on
// the base quarters, the inverted pyramid from the square down to the base
// centre, and one tet under each lateral edge of the square (volumes 4/8 +
// 1/8 + 1/8 + 4/16 = 1 of the parent).
void subdivide_pyramid(QuadraticCell& c, DerivedPoints& derived, std::vector<Tet>& out) {
    static constexpr int base[4] = {0, 1, 2, 3};
    static constexpr int base_edges[4][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    if (c.node[13] == kMissingNode) c.node[13] = face_centre(c, base, base_edges, 5, derived);
    auto n = [&](int i) { return c.node[static_cast<std::size_t>(i)]; };
    auto pyramid = [&](std::array<std::uint32_t, 5> p) {
        split_pyramid(std::span<const std::uint32_t, 5>(p.data(), 5), out);
    };
    pyramid({n(0), n(5), n(13), n(8), n(9)});
    pyramid({n(5), n(1), n(6), n(13), n(10)});
    pyramid({n(13), n(6), n(2), n(7), n(11)});
    pyramid({n(8), n(13), n(7), n(3), n(12)});
    pyramid({n(9), n(10), n(11), n(12), n(4)});
    pyramid({n(9), n(12), n(11), n(10), n(13)});  // apex down: base wound the other way
    static constexpr int under[4][3] = {{5, 9, 10}, {6, 10, 11}, {7, 11, 12}, {8, 12, 9}};
    for (const auto& u : under) out.push_back({n(u[0]), n(13), n(u[2]), n(u[1])});
}

}  // namespace

std::size_t quadratic_node_count(QuadraticShape s) {
    switch (s) {
        case QuadraticShape::Tetra: return 10;
        case QuadraticShape::Hex: return 27;
        case QuadraticShape::Wedge: return 18;
        case QuadraticShape::Pyramid: return 14;
    }
    return 0;
}

std::size_t corner_count(QuadraticShape s) {
    switch (s) {
        case QuadraticShape::Tetra: return 4;
        case QuadraticShape::Hex: return 8;
        case QuadraticShape::Wedge: return 6;
        case QuadraticShape::Pyramid: return 5;
    }
    return 0;
}

std::size_t quadratic_tet_bound(QuadraticShape s, HigherOrder mode) {
    const bool sub = mode == HigherOrder::Subdivide;
    switch (s) {
        case QuadraticShape::Tetra: return sub ? 8 : 1;
        case QuadraticShape::Hex: return sub ? 48 : 6;
        case QuadraticShape::Wedge: return sub ? 24 : 3;
        case QuadraticShape::Pyramid: return sub ? 16 : 2;
    }
    return 0;
}

void split_quadratic(QuadraticCell& c, HigherOrder mode, DerivedPoints& derived, std::vector<Tet>& out) {
    const auto& v = c.node;
    if (mode == HigherOrder::Corners) {
        switch (c.shape) {
            case QuadraticShape::Tetra: out.push_back({v[0], v[1], v[2], v[3]}); break;
            case QuadraticShape::Hex: split_hex(std::span<const std::uint32_t, 8>(v.data(), 8), out); break;
            case QuadraticShape::Wedge: split_wedge(std::span<const std::uint32_t, 6>(v.data(), 6), out); break;
            case QuadraticShape::Pyramid: split_pyramid(std::span<const std::uint32_t, 5>(v.data(), 5), out); break;
        }
        return;
    }
    switch (c.shape) {
        case QuadraticShape::Tetra:
            for (const auto& t : kQuadTetSplit) out.push_back({v[t[0]], v[t[1]], v[t[2]], v[t[3]]});
            break;
        case QuadraticShape::Hex: subdivide_hex(c, derived, out); break;
        case QuadraticShape::Wedge: subdivide_wedge(c, derived, out); break;
        case QuadraticShape::Pyramid: subdivide_pyramid(c, derived, out); break;
    }
}

}  // namespace ptvk
