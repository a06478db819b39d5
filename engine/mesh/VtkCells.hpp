// What the two VTK loaders (legacy .vtk and XML .vtu) share: the VTK cell
// type table and its conversion to tets, and the rules that turn VTK
// attribute arrays into the engine's point scalars (their values are
// decoded by ValueType.hpp). Private to engine/mesh.
#pragma once

#include "core/Result.hpp"
#include "mesh/DerivedPoints.hpp"
#include "mesh/HigherOrder.hpp"
#include "mesh/TetMesh.hpp"
#include "mesh/ValueType.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace ptvk::vtk {

// Cell type ids from VTK's vtkCellType.h (the same numbers in both formats).
enum CellTypeId : int {
    kTetra = 10,
    kVoxel = 11,
    kHexahedron = 12,
    kWedge = 13,
    kPyramid = 14,
    kPentagonalPrism = 15,
    kHexagonalPrism = 16,
    kQuadraticTetra = 24,
    kQuadraticHexahedron = 25,
    kQuadraticWedge = 26,
    kQuadraticPyramid = 27,
    kTriquadraticHexahedron = 29,
    kBiquadraticQuadraticWedge = 32,
    kBiquadraticQuadraticHexahedron = 33,
    kPolyhedron = 42,
    kLagrangeTetrahedron = 71,
    kLagrangeHexahedron = 72,
    kLagrangeWedge = 73,
    kLagrangePyramid = 74,
};

// Topological dimension of a VTK cell type (0..3), or -1 for an id that
// vtkCellType.h does not define.
int cell_dimension(std::int64_t type);
// Human-readable name ("hexahedron"), or "unknown".
std::string_view cell_type_name(std::int64_t type);

// Checks that a type id is a VTK cell type this engine can use: a
// supported 3D cell, or a lower-dimensional cell (which is skipped). The
// error names the type id and the cell index.
Result<void> check_cell_type(std::int64_t type, std::size_t cell_index);

// Cells in VTK 9's offsets + connectivity layout: cell i uses
// connectivity[offsets[i] .. offsets[i+1]). Ids are kept as read (int64) so
// an error can print the bad value.
struct CellArrays {
    std::vector<std::uint64_t> offsets;  // cell_count() + 1 entries
    std::vector<std::int64_t> connectivity;
    std::vector<std::int64_t> types;
    // Polyhedra (VTK 42) are given by a face stream "nFaces, then per face
    // nPts id...". With face_offsets empty a polyhedron's connectivity IS
    // its face stream (legacy files, both layouts); otherwise cell c's
    // stream is faces[face_offsets[c] .. face_offsets[c+1]) and its
    // connectivity lists its distinct points (.vtu "faces"/"faceoffsets").
    std::vector<std::uint64_t> face_offsets;  // empty, or cell_count() + 1 entries
    std::vector<std::int64_t> faces;
    std::size_t cell_count() const { return types.size(); }
};

struct TetConversion {
    std::size_t skipped_cells = 0;             // cells of dimension < 3 (VTK files mix in faces, lines, vertices)
    std::vector<std::uint64_t> cell_first_tet; // per converted cell (all cells, in order): its first tet
    // Vertices the splits add (derived face/body nodes, centroids). After
    // the last piece: derived.finish(mesh), then derived.extend() on every
    // point array, before cell data is moved to the points.
    DerivedPoints derived;
};

// Appends the tets of every 3D cell to `out`. Point ids must lie in
// [0, point_count); `point_base` is added to them (for multi-piece files);
// `positions` holds (at least) the vertices up to point_base + point_count,
// by global index. Lower-dimensional cells are counted and skipped;
// unsupported 3D cells, unknown type ids, wrong point counts, bad ids and
// polyhedra that are not star-shaped are errors that name the cell index
// (the message carries no location; the caller adds it).
Result<void> cells_to_tets(const CellArrays& cells, std::span<const glm::dvec3> positions, std::uint64_t point_count,
                           std::uint32_t point_base, HigherOrder higher_order, std::vector<Tet>& out,
                           TetConversion& conv);

// .vtu polyhedra: fills cells.faces and cells.face_offsets from the
// "faces" array and the "faceoffsets" array (the end of each cell's face
// stream in "faces", -1 for cells that are not polyhedra). The error names
// the cell or the value.
Result<void> attach_vtu_faces(CellArrays& cells, std::vector<std::int64_t> faces,
                              const std::vector<std::int64_t>& faceoffsets);

// One value per tet from one value per cell: tets [cell_first_tet[c],
// cell_first_tet[c+1]) (the last cell ends at tet_count) get per_cell[c].
std::vector<double> cell_values_to_tets(const std::vector<double>& per_cell,
                                        const std::vector<std::uint64_t>& cell_first_tet, std::size_t tet_count);

// Euclidean norm of each tuple of `ncomp` values; a vector becomes the
// scalar its magnitude (the name gets "_magnitude").
std::vector<double> tuple_magnitudes(const std::vector<double>& values, std::size_t ncomp);

// Gives point scalars unique names: a name already taken gets "_2", "_3",
// ... so that two arrays of the same name (a point and a cell array) are
// both kept. Hashed, so a file with millions of arrays stays linear.
class ScalarNamer {
public:
    std::string unique(const std::string& name);

private:
    std::unordered_set<std::string> used_;
    std::unordered_map<std::string, std::uint64_t> next_suffix_;
};

}  // namespace ptvk::vtk
