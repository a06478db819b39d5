// mesh_from_vtk_cells (engine/mesh/CellMesh.hpp), what the Python module's
// pyvista and meshio conversions use: the same cells and arrays in memory
// give the mesh the legacy VTK loader gives for the file.
#include "LoaderTestSupport.hpp"
#include "mesh/CellMesh.hpp"
#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ptvk {
namespace {

// A hex, a pyramid on it, a wedge beside it, a tet below, plus a triangle
// that is skipped; point data "p" and a cell vector "v" (magnitude 3, 4, 0,
// 5, 9 for the five cells).
const char* kVtk =
    "# vtk DataFile Version 4.2\nmixed\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 12 double\n"
    "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1 0.5 0.5 2 2 0 0 2 0 1 0 0 -1\n"
    "CELLS 5 31\n8 0 1 2 3 4 5 6 7\n5 4 5 6 7 8\n6 1 9 2 5 10 6\n4 0 1 3 11\n3 0 1 2\n"
    "CELL_TYPES 5\n12\n14\n13\n10\n5\n"
    "POINT_DATA 12\nSCALARS p double 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6 7 8 9 10 11\n"
    "CELL_DATA 5\nVECTORS v double\n3 0 0 0 4 0 0 0 0 3 4 0 0 0 9\n";

VtkCellInput mixed_input() {
    VtkCellInput in;
    const double p[12][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
                             {1, 1, 1}, {0, 1, 1}, {0.5, 0.5, 2}, {2, 0, 0}, {2, 0, 1}, {0, 0, -1}};
    for (const auto& q : p) in.positions.push_back({q[0], q[1], q[2]});
    in.connectivity = {0, 1, 2, 3, 4, 5, 6, 7, 4, 5, 6, 7, 8, 1, 9, 2, 5, 10, 6, 0, 1, 3, 11, 0, 1, 2};
    in.offsets = {0, 8, 13, 19, 23, 26};
    in.types = {12, 14, 13, 10, 5};
    in.arrays.push_back({"p", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 1, false});
    in.arrays.push_back({"v", {3, 0, 0, 0, 4, 0, 0, 0, 0, 3, 4, 0, 0, 0, 9}, 3, true});
    return in;
}

TEST(CellMesh, EqualsTheLegacyLoaderOnTheSameCellsAndArrays) {
    auto file = parse_vtk_legacy("mixed.vtk", kVtk);
    ASSERT_TRUE(file.ok()) << file.error().message;
    auto mem = mesh_from_vtk_cells("in memory", mixed_input());
    ASSERT_TRUE(mem.ok()) << mem.error().message;
    ASSERT_EQ(mem->tets, file->tets);  // the same conforming splits, in the same order
    ASSERT_EQ(mem->positions, file->positions);
    ASSERT_EQ(mem->scalars.size(), 2u);
    for (std::size_t f = 0; f < 2; ++f) {
        EXPECT_EQ(mem->scalars[f].name, file->scalars[f].name);
        EXPECT_EQ(mem->scalars[f].values, file->scalars[f].values);
    }
    EXPECT_EQ(mem->scalars[1].name, "v_magnitude");
}

TEST(CellMesh, SelectsTheScalarAskedFor) {
    MeshLoadOptions o;
    o.scalar = "v_magnitude";
    auto m = mesh_from_vtk_cells("in memory", mixed_input(), o);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->scalars[m->active_scalar].name, "v_magnitude");
    o.scalar = "nope";
    auto bad = mesh_from_vtk_cells("in memory", mixed_input(), o);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("in memory: no point scalar named 'nope'"), std::string::npos)
        << bad.error().message;
}

TEST(CellMesh, RejectsBadLayoutsNamingTheCellOrArray) {
    auto in = mixed_input();
    in.connectivity[3] = 40;  // hex corner past the 12 points
    auto r = mesh_from_vtk_cells("grid", std::move(in));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("grid: "), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("cell 0"), std::string::npos) << r.error().message;

    in = mixed_input();
    in.offsets.pop_back();
    r = mesh_from_vtk_cells("grid", std::move(in));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("offsets has 5 entries for 5 cells"), std::string::npos) << r.error().message;

    in = mixed_input();
    in.arrays[1].values.pop_back();
    r = mesh_from_vtk_cells("grid", std::move(in));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("cell array 'v' has 14 values for 5 cells"), std::string::npos)
        << r.error().message;

    in = mixed_input();
    in.types[2] = 99;
    r = mesh_from_vtk_cells("grid", std::move(in));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("cell 2"), std::string::npos) << r.error().message;

    in = mixed_input();
    in.types = {5, 5, 5, 5, 5};
    in.offsets = {0, 3, 6, 9, 12, 15};
    r = mesh_from_vtk_cells("grid", std::move(in));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("zero tetrahedra"), std::string::npos) << r.error().message;

    in = mixed_input();
    in.positions[4].y = std::nan("");
    r = mesh_from_vtk_cells("grid", std::move(in));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("vertex 4 has a non-finite coordinate"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace ptvk
