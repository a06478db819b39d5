// Legacy VTK: STRUCTURED_GRID and RECTILINEAR_GRID (ASCII and binary),
// polyhedra and 5/6-sided prisms split around their centroid, %xx array
// names, and arrays with NaN or Inf that are not the selected scalar.
#include "LoaderTestSupport.hpp"

#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace ptvk;
using namespace ptvk::test;

namespace {

Result<TetMesh> load_file(const std::string& rel, const MeshLoadOptions& opts = {}) {
    return load_with(parse_vtk_legacy, test_data_path("vtk/" + rel), opts);
}

Result<TetMesh> load_text(const std::string& text, const MeshLoadOptions& opts = {}) {
    return parse_vtk_legacy("mem.vtk", text, opts);
}

template <class T>
std::string big_endian(const std::vector<T>& v) {
    std::string out;
    for (T x : v) {
        char b[sizeof(T)];
        std::memcpy(b, &x, sizeof(T));
        if constexpr (std::endian::native == std::endian::little) std::reverse(b, b + sizeof(T));
        out.append(b, sizeof(T));
    }
    return out;
}

const std::string kGridHead = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_GRID\n";

}  // namespace

TEST(VtkLegacyGrids, StructuredGridKeepsItsPointsAndSplitsEveryCell) {
    auto m = load_file("structured_grid.vtk");
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->vertex_count(), 12u);
    EXPECT_EQ(m->tet_count(), 2u * 5u);  // 2 cells, five-tet split
    // The bent grid: its tets fill the two curved cells (each a prism pair
    // of volume 1 sheared in z, so volume 1 each).
    EXPECT_NEAR(total_abs_volume(*m), 2.0, 1e-6);
    EXPECT_EQ(m->positions[4], glm::dvec3(1, 1, 0.25));
    // %20 in the name is a space; cell data "zone" moved to the points.
    ASSERT_NE(field(*m, "temperature K"), nullptr);
    EXPECT_EQ(field(*m, "temperature K")->values[11], 11.0);
    const ScalarField* zone = field(*m, "zone");
    ASSERT_NE(zone, nullptr);
    EXPECT_DOUBLE_EQ(zone->values[0], 3.0);  // corner of cell 0 only
    EXPECT_DOUBLE_EQ(zone->values[2], 5.0);  // corner of cell 1 only
    MeshLoadOptions six;
    six.split = HexSplit::Six;
    auto m6 = load_file("structured_grid.vtk", six);
    ASSERT_TRUE(m6.ok());
    EXPECT_EQ(m6->tet_count(), 12u);
    EXPECT_NEAR(unpaired_face_area(*m6), unpaired_face_area(*m), 1e-9);
}

TEST(VtkLegacyGrids, RectilinearGridTakesItsAxes) {
    auto m = load_file("rectilinear_grid.vtk");
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->vertex_count(), 12u);
    EXPECT_EQ(m->tet_count(), 10u);
    EXPECT_NEAR(total_abs_volume(*m), 2.0 * 2.0 * 2.0, 1e-12);
    EXPECT_EQ(m->positions[vertex_at(*m, {2, 0.5, -1})], glm::dvec3(2, 0.5, -1));
    EXPECT_EQ(m->scalar()[vertex_at(*m, {0, 2, 1})], 11.0);  // i + 2*(j + 3*k) = 0 + 2*(2 + 3) = 10 -> value 11
}

TEST(VtkLegacyGrids, BinaryStructuredAndRectilinearGridsMatchAscii) {
    const std::vector<float> xyz = {0, 0, 0, 1, 0, 0.25f, 2, 0, 0, 0, 1, 0, 1, 1, 0.25f, 2, 1, 0,
                                    0, 0, 1, 1, 0, 1.25f, 2, 0, 1, 0, 1, 1, 1, 1, 1.25f, 2, 1, 1};
    std::vector<float> t(12);
    for (int i = 0; i < 12; ++i) t[static_cast<std::size_t>(i)] = static_cast<float>(i);
    const std::string sg = "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_GRID\nDIMENSIONS 3 2 2\n"
                           "POINTS 12 float\n" + big_endian(xyz) + "\nPOINT_DATA 12\nSCALARS temperature%20K float 1\n"
                           "LOOKUP_TABLE default\n" + big_endian(t) + "\n";
    auto b = load_text(sg);
    auto a = load_file("structured_grid.vtk");
    ASSERT_TRUE(b.ok()) << error_of(b);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(b->positions, a->positions);
    EXPECT_EQ(b->tets, a->tets);
    EXPECT_EQ(b->scalars[0].values, a->scalars[0].values);
    const std::string rg = "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET RECTILINEAR_GRID\nDIMENSIONS 2 3 2\n"
                           "X_COORDINATES 2 float\n" + big_endian(std::vector<float>{0, 2}) +
                           "\nY_COORDINATES 3 double\n" + big_endian(std::vector<double>{0, 0.5, 2}) +
                           "\nZ_COORDINATES 2 float\n" + big_endian(std::vector<float>{-1, 1}) +
                           "\nPOINT_DATA 12\nSCALARS density float\nLOOKUP_TABLE default\n" +
                           big_endian(std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}) + "\n";
    auto rb = load_text(rg);
    auto ra = load_file("rectilinear_grid.vtk");
    ASSERT_TRUE(rb.ok()) << error_of(rb);
    EXPECT_EQ(rb->positions, ra->positions);
    EXPECT_EQ(rb->scalar(), ra->scalar());
}

TEST(VtkLegacyGrids, BadGridsNameTheFileAndPlace) {
    // POINTS that disagree with DIMENSIONS (either order).
    auto p = load_text(kGridHead + "DIMENSIONS 2 2 2\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 1 1 0\n");
    EXPECT_HAS(error_of(p), "mem.vtk:6: POINTS declares 4 points, but DIMENSIONS give 8");
    auto d = load_text(kGridHead + "POINTS 1 float\n0 0 0\nDIMENSIONS 2 2 2\n");
    EXPECT_HAS(error_of(d), "mem.vtk:7: DIMENSIONS give 8 points, but POINTS declares 1");
    // Huge DIMENSIONS with no data behind them: refused, not allocated.
    auto h = load_text(kGridHead + "DIMENSIONS 1600 1600 1600\n");
    EXPECT_HAS(error_of(h), "mem.vtk: STRUCTURED_GRID has no POINTS section");
    auto hp = load_text(kGridHead + "DIMENSIONS 1600 1600 1600\nPOINTS 4096000000 float\n0 0 0\n");
    EXPECT_HAS(error_of(hp), "mem.vtk:6:");
    const std::string rhead = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET RECTILINEAR_GRID\n";
    auto r = load_text(rhead + "DIMENSIONS 1000 1000 1000\nX_COORDINATES 1000 float\n" + std::string(1000, '0') +
                       "\n");
    EXPECT_HAS(error_of(r), "mem.vtk:6: X_COORDINATES: header declares 1000 values, but only 1002 bytes remain");
    std::string axis;
    for (int i = 0; i < 1500; ++i) axis += std::to_string(i) + " ";
    auto rh = load_text(rhead + "DIMENSIONS 1500 1500 1500\nX_COORDINATES 1500 float\n" + axis +
                        "\nY_COORDINATES 1500 float\n" + axis + "\nZ_COORDINATES 1500 float\n" + axis + "\n");
    EXPECT_HAS(error_of(rh), "mem.vtk: RECTILINEAR_GRID has no point or cell data to render");
    auto wrong = load_text(rhead + "DIMENSIONS 2 2 2\nX_COORDINATES 3 float\n0 1 2\n");
    EXPECT_HAS(error_of(wrong), "mem.vtk:6: X_COORDINATES declares 3 values, but DIMENSIONS give 2");
    auto missing = load_text(rhead + "DIMENSIONS 2 2 2\nX_COORDINATES 2 float\n0 1\nPOINT_DATA 8\n");
    EXPECT_HAS(error_of(missing), "mem.vtk: RECTILINEAR_GRID has no Y_COORDINATES");
    auto nan = load_text(rhead + "DIMENSIONS 2 2 2\nX_COORDINATES 2 float\n0 nan\n");
    EXPECT_HAS(error_of(nan), "mem.vtk:7: X_COORDINATES value 1 is not finite");
    auto flat = load_text(kGridHead + "DIMENSIONS 2 2 1\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 1 1 0\n");
    EXPECT_HAS(error_of(flat), "mem.vtk:5: DIMENSIONS 2 2 1 have no 3D cells");
    auto count = load_text(kGridHead + "DIMENSIONS 2 2 2\nPOINTS 8 float\n0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\n"
                                       "CELL_DATA 2\nSCALARS c float\nLOOKUP_TABLE default\n1 2\n");
    EXPECT_HAS(error_of(count), "mem.vtk:8: CELL_DATA declares 2 values, but DIMENSIONS give 1 cells");
    auto trunc = load_text(kGridHead + "DIMENSIONS 2 2 2\nPOINTS 8 float\n0 0 0 1 0 0\n");
    EXPECT_HAS(error_of(trunc), "mem.vtk:6: POINTS coordinate: header declares 24 values, but only 13 bytes remain");
}

TEST(VtkLegacyCells, PolyhedronAndHexagonalPrismSplitAroundTheirCentroids) {
    auto m = load_file("polyhedra.vtk");
    ASSERT_TRUE(m.ok()) << error_of(m);
    // Cube: 6 quads x 2; hexagonal prism: 2 hexagons x 4 + 6 quads x 2.
    EXPECT_EQ(m->tet_count(), 12u + 20u);
    EXPECT_EQ(m->vertex_count(), 20u + 2u);  // one centroid each
    const double hexagon = 1.5 * std::sqrt(3.0);  // regular, side 1
    EXPECT_NEAR(total_abs_volume(*m), 1.0 + hexagon, 1e-9);
    for (const auto& t : m->tets)
        EXPECT_GT(signed_volume(m->positions[t[0]], m->positions[t[1]], m->positions[t[2]], m->positions[t[3]]), 1e-6);
    // The centroids: positions and point data are their vertices' means.
    EXPECT_EQ(m->positions[20], glm::dvec3(0.5, 0.5, 0.5));
    const ScalarField* height = field(*m, "height");
    ASSERT_NE(height, nullptr);
    EXPECT_DOUBLE_EQ(height->values[20], 0.5);
    EXPECT_DOUBLE_EQ(height->values[21], 0.5);
    // Cell data on the points: a vertex of the cube only takes 2.
    EXPECT_DOUBLE_EQ(field(*m, "pressure")->values[0], 2.0);
    EXPECT_DOUBLE_EQ(field(*m, "pressure")->values[9], 4.0);
    // No inner face left unpaired: the surface of cube + prism.
    EXPECT_NEAR(unpaired_face_area(*m), 6.0 + 2 * hexagon + 6.0, 1e-9);
}

TEST(VtkLegacyCells, NonStarPolyhedronIsAnErrorNamingTheCell) {
    const std::string e = error_of(load_file("non_star_polyhedron.vtk"));
    EXPECT_HAS(e, "non_star_polyhedron.vtk:8: cell 0 (polyhedron, VTK type 42) is not star-shaped from its centroid");
    EXPECT_HAS(e, "face 4");
}

TEST(VtkLegacyCells, BadPolyhedronFaceStreams) {
    const std::string head = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                             "0 0 0 1 0 0 0 1 0 0 0 1\n";
    auto cell = [&](const std::string& stream, int n) {
        return head + "CELLS 1 " + std::to_string(n + 1) + "\n" + std::to_string(n) + " " + stream +
               "\nCELL_TYPES 1\n42\n";
    };
    // A tet as a polyhedron is fine.
    auto ok = load_text(cell("4 3 0 2 1 3 0 1 3 3 1 2 3 3 2 0 3", 17));
    ASSERT_TRUE(ok.ok()) << error_of(ok);
    EXPECT_EQ(ok->tet_count(), 4u);
    EXPECT_HAS(error_of(load_text(cell("4 3 0 2 1 3 0 1 3 3 1 2 3 3 2 0 9", 17))),
               "mem.vtk:7: cell 0 (polyhedron, VTK type 42) face 3 point 2 is 9, but there are only 4 points");
    EXPECT_HAS(error_of(load_text(cell("9 3 0 2 1", 5))), "declares 9 faces in a face stream of 5 integers");
    EXPECT_HAS(error_of(load_text(cell("2 3 0 2 1 7 0 1", 8))), "face 1 declares 7 points, but only 2");
    EXPECT_HAS(error_of(load_text(cell("1 3 0 2 1 5", 6))), "its 1 faces use 5 of the 6 integers");
    EXPECT_HAS(error_of(load_text(cell("3 3 0 2 1 3 0 1 3 3 1 2 3", 13))), "has 3 faces; a closed cell needs at least 4");
    // Flat: all four points in one plane.
    const std::string flat = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                             "0 0 0 1 0 0 0 1 0 1 1 0\nCELLS 1 18\n17 4 3 0 2 1 3 0 1 3 3 1 2 3 3 2 0 3\n"
                             "CELL_TYPES 1\n42\n";
    EXPECT_HAS(error_of(load_text(flat)), "flat");
    // A prism with the wrong point count.
    EXPECT_HAS(error_of(load_text(head + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n16\n")),
               "cell 0 (hexagonal prism, VTK type 16) has 4 points, expected 12");
}

TEST(VtkLegacyData, NonFiniteValuesOutsideTheSelectedScalarDoNotStopLoading) {
    auto m = load_file("non_finite_field.vtk");
    ASSERT_TRUE(m.ok()) << error_of(m);
    const ScalarField* stress = field(*m, "Nodal Stress-normed");  // %20 decoded
    ASSERT_NE(stress, nullptr);
    EXPECT_EQ(non_finite_count(*stress), 2u);
    EXPECT_EQ(m->scalars[m->active_scalar].name, "pressure");
    // Selecting it: an error naming the array and the first bad vertex.
    MeshLoadOptions sel;
    sel.scalar = "Nodal Stress-normed";
    const std::string e = error_of(load_file("non_finite_field.vtk", sel));
    EXPECT_HAS(e, "non_finite_field.vtk: the selected scalar 'Nodal Stress-normed' is not finite at vertex 1");
    // ... unless the scene drops the tets that touch such vertices: vertex 1
    // is in both tets here, so nothing would be left.
    sel.non_finite = MeshLoadOptions::NonFinite::Drop;
    EXPECT_HAS(error_of(load_file("non_finite_field.vtk", sel)), "every tet touches a vertex where");
}

TEST(VtkLegacyData, DropLeavesOutTheTetsTouchingANonFiniteScalarAndCountsThem) {
    const std::string text = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 float\n"
                             "0 0 0 1 0 0 0 1 0 0 0 1 1 1 1\nCELLS 2 10\n4 0 1 2 3\n4 1 2 3 4\nCELL_TYPES 2\n10\n10\n"
                             "POINT_DATA 5\nSCALARS s double\nLOOKUP_TABLE default\n1 2 3 4 NaN\n";
    const std::string e = error_of(load_text(text));
    EXPECT_HAS(e, "mem.vtk: the selected scalar 's' is not finite at vertex 4");
    MeshLoadOptions drop;
    drop.non_finite = MeshLoadOptions::NonFinite::Drop;
    auto m = load_text(text, drop);
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->tet_count(), 1u);
    EXPECT_EQ(m->dropped_non_finite_tets, 1u);
    EXPECT_EQ(m->scalar_range()[0], 1.0);
    EXPECT_EQ(m->scalar_range()[1], 4.0);
}

TEST(VtkLegacyData, ArrayNamesAreDecodedAsVtkWritesThem) {
    const std::string text = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                             "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\nPOINT_DATA 4\n"
                             "SCALARS a%20b%25c%2Fd%zz double\nLOOKUP_TABLE default\n1 2 3 4\n";
    auto m = load_text(text);
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->scalars[0].name, "a b%c/d%zz");  // "%zz" is not an escape and stays
}

// Files written by VTK 9.1 itself (scripts/make_vtk_cells_data.py): the
// strongest check that the reader follows what VTK writes (the 5.1 layout
// with a polyhedron's face stream in CONNECTIVITY, "%20" in FIELD names,
// binary grids).
TEST(VtkWrittenFiles, GridsQuadraticHexAndPolyhedraWrittenByVtkLoad) {
    auto path = [](const std::string& f) { return test_data_path("vtk/written_by_vtk/" + f); };
    for (const char* f : {"structured_grid_ascii.vtk", "structured_grid_binary.vtk"}) {
        SCOPED_TRACE(f);
        auto m = load_with(parse_vtk_legacy, path(f));
        ASSERT_TRUE(m.ok()) << error_of(m);
        EXPECT_EQ(m->vertex_count(), 24u);
        EXPECT_EQ(m->tet_count(), 2u * 3u * 1u * 5u);
        ASSERT_EQ(m->scalars.size(), 1u);
        EXPECT_EQ(m->scalars[0].name, "Nodal Stress");
        EXPECT_EQ(m->scalars[0].values[23], 23.0);
        // x = i + 0.1 j, z = k + 0.25 i: a sheared box of volume 2 * 3 * 1.
        EXPECT_NEAR(total_abs_volume(*m), 6.0, 1e-6);
    }
    auto r = load_with(parse_vtk_legacy, path("rectilinear_grid_binary.vtk"));
    ASSERT_TRUE(r.ok()) << error_of(r);
    EXPECT_NEAR(total_abs_volume(*r), 3.0 * 2.0 * 2.0, 1e-12);
    MeshLoadOptions sub;
    sub.higher_order = HigherOrder::Subdivide;
    auto q = load_with(parse_vtk_legacy, path("quadratic_hex.vtk"), sub);
    ASSERT_TRUE(q.ok()) << error_of(q);
    EXPECT_EQ(q->vertex_count(), 27u);
    for (std::size_t i = 20; i < 27; ++i) {
        const glm::dvec3 p = q->positions[i];
        EXPECT_NEAR(q->scalar()[i], p.x * p.x + p.y * p.z, 1e-6) << "derived vertex " << i;
    }
    for (const char* f : {"polyhedron_ascii.vtk", "polyhedron_binary.vtk", "polyhedron.vtu"}) {
        SCOPED_TRACE(f);
        const bool xml = std::string(f).ends_with(".vtu");
        auto m = xml ? load_with(parse_vtu, path(f)) : load_with(parse_vtk_legacy, path(f));
        ASSERT_TRUE(m.ok()) << error_of(m);
        EXPECT_EQ(m->tet_count(), 12u + 1u);
        EXPECT_EQ(m->positions[9], glm::dvec3(0.5, 0.5, 0.5));
        EXPECT_NEAR(total_abs_volume(*m), 1.0 + 1.0 / 6.0, 1e-6);
    }
}
