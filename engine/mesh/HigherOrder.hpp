// Quadratic cells (VTK 24-27, 29, 32, 33, order-2 Lagrange cells, gmsh's
// second-order volumes) reduced to linear tets, in one of two ways:
//
//   corners    the linear cell of the corner nodes (the mid-edge, face and
//              body nodes are ignored; the cell keeps its straight-sided
//              hull and the field its trilinear corner interpolant);
//   subdivide  the cell cut at its mid-edge, face and body nodes into the
//              linear sub-cells of its quadratic node lattice (8 sub-hexes,
//              8 sub-wedges, 6 sub-pyramids + 4 tets, 8 tets), then into
//              tets with the conforming splits of CellSplit.hpp, so the
//              field is interpolated linearly between all of its nodes.
//
// Every shape is handed over as its COMPLETE quadratic node set in one
// fixed (VTK) order, with kMissingNode where the file's cell has no node:
//   tet     10: VTK_QUADRATIC_TETRA: corners, edges 01 12 20 03 13 23;
//   hex     27: VTK_TRIQUADRATIC_HEXAHEDRON (vtkTriQuadraticHexahedron.cxx):
//               corners, edges 01 12 23 30 45 56 67 74 04 15 26 37, face
//               centres -x (0,4,7,3) +x (1,2,6,5) -y (0,1,5,4) +y (3,7,6,2)
//               -z (0,3,2,1) +z (4,5,6,7), body; the 20-node (25) and
//               24-node (33, first four faces) hexahedra are prefixes;
//   wedge   18: VTK_BIQUADRATIC_QUADRATIC_WEDGE: corners, edges 01 12 20 34
//               45 53 03 14 25, quad face centres (0,1,4,3) (1,2,5,4)
//               (2,0,3,5); the 15-node wedge (26) is a prefix;
//   pyramid 14: VTK_QUADRATIC_PYRAMID: corners, edges 01 12 23 30 04 14 24
//               34, then the base centre (gmsh's 14-node pyramid has it).
//
// Missing nodes are interpolated with the cell's own shape functions at
// the node (DerivedPoints). On a quad face of 8 nodes (4 corners C, 4
// mid-edges E) the serendipity quad gives, at the face centre,
//   N_corner(0,0) = 1/4 (1)(1)(0 + 0 - 1) = -1/4,  N_mid(0,0) = 1/2,
// so  centre = -1/4 sum C + 1/2 sum E  (weights sum to 1, and complete
// quadratics are reproduced). The 20-node hexahedron's body node from its
// serendipity functions is -1/4 sum corners + 1/4 sum edges; the same value
// is  -1/4 sum (vertical edges) + 1/2 sum (side face centres)  once the side
// faces are filled by the rule above (expand and collect: each corner lies
// on two side faces, each vertical edge on two, each horizontal on one),
// and that second form is the 24-node hexahedron's own body interpolant
// (serendipity in x,y times quadratic in z), so one rule serves both. A
// derived face node is shared through the face's sorted corner ids, so two
// cells with a common face derive one vertex and stay conforming.
#pragma once

#include "mesh/DerivedPoints.hpp"
#include "mesh/TetMesh.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace ptvk {

enum class HigherOrder { Corners, Subdivide };

enum class QuadraticShape { Tetra, Hex, Wedge, Pyramid };

inline constexpr std::uint32_t kMissingNode = std::numeric_limits<std::uint32_t>::max();

struct QuadraticCell {
    QuadraticShape shape = QuadraticShape::Tetra;
    std::array<std::uint32_t, 27> node{};  // the complete node set above; kMissingNode to derive
};

// Nodes of the complete set (10, 27, 18, 14).
std::size_t quadratic_node_count(QuadraticShape shape);
// Corners (4, 8, 6, 5).
std::size_t corner_count(QuadraticShape shape);
// Most tets one cell can give (to reserve).
std::size_t quadratic_tet_bound(QuadraticShape shape, HigherOrder mode);

// Appends the cell's tets. With `Subdivide` missing face and body nodes
// are derived in `derived` (the corners, edges and given nodes must be set).
void split_quadratic(QuadraticCell& cell, HigherOrder mode, DerivedPoints& derived, std::vector<Tet>& out);

}  // namespace ptvk
