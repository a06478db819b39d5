// A TetMesh from cells held in memory in VTK's layout (cell types from
// vtkCellType.h, offsets + connectivity): what pyvista's UnstructuredGrid
// holds, and what a meshio Mesh maps to. The cells become tets exactly as
// the .vtk and .vtu loaders make them (the same conforming hex, wedge and
// pyramid splits, lower-dimensional cells skipped), and the attribute
// arrays become point scalars by the same rules (vectors by magnitude, cell
// data moved to the points volume-weighted, clashing names made unique).
#pragma once

#include "core/Result.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/TetMesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ptvk {

struct CellArray {
    std::string name;
    std::vector<double> values;  // tuples of `components`, one per point or per cell
    std::size_t components = 1;
    bool per_cell = false;
};

struct VtkCellInput {
    std::vector<glm::dvec3> positions;
    std::vector<std::uint64_t> offsets;      // cell_count + 1 entries, offsets[0] = 0
    std::vector<std::int64_t> connectivity;
    std::vector<std::int64_t> types;         // one VTK cell type id per cell
    std::vector<CellArray> arrays;
};

// `name` is what error messages print (e.g. "pyvista UnstructuredGrid");
// opts.scalar selects the field, opts.subdivide_quadratic as the loaders.
Result<TetMesh> mesh_from_vtk_cells(const std::string& name, VtkCellInput input, const MeshLoadOptions& opts = {});

}  // namespace ptvk
