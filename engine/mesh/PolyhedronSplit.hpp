// Cells with arbitrary polygonal faces (VTK polyhedra 42, pentagonal and
// hexagonal prisms 15 and 16) split into tets around an added centroid
// vertex: every face is fanned into triangles from its smallest global
// vertex id (so two cells sharing a face cut it alike; on a quad this is
// the diagonal rule of CellSplit.hpp, so they also conform with hexes and
// wedges), and each triangle is coned to the centroid.
//
// The cone is a valid decomposition exactly when the cell is star-shaped
// from its centroid: every fan triangle, with the faces oriented
// consistently, must see the centroid on the same side (all cone volumes of
// one strict sign). A cell that fails, or has a face with fewer than three
// vertices, is an error; the centroid (the mean of the cell's distinct
// vertices, for positions and every point scalar alike) is a new vertex.
#pragma once

#include "core/Result.hpp"
#include "mesh/DerivedPoints.hpp"
#include "mesh/TetMesh.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace ptvk {

// One cell's faces: face f has the ids ids[first[f] .. first[f+1]).
struct PolygonFaces {
    std::vector<std::uint32_t> ids;
    std::vector<std::size_t> first{0};
    std::size_t face_count() const { return first.size() - 1; }
    void add_face(std::span<const std::uint32_t> face) {
        ids.insert(ids.end(), face.begin(), face.end());
        first.push_back(ids.size());
    }
};

// The faces of a VTK pentagonal (n = 5) or hexagonal (n = 6) prism: base
// 0..n-1, top n..2n-1 above it, n quad sides.
PolygonFaces prism_faces(std::span<const std::uint32_t> v);

// Appends the cone tets; `positions` is indexed by the ids. The error
// names the face (the caller adds the cell).
Result<void> split_star_cell(const PolygonFaces& faces, std::span<const glm::dvec3> positions,
                             DerivedPoints& derived, std::vector<Tet>& out);

}  // namespace ptvk
