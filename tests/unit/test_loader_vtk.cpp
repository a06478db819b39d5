// Legacy VTK (.vtk) loader: ASCII and big-endian BINARY, both cell layouts,
// STRUCTURED_POINTS, attribute sections, and bad input.
#include "LoaderTestSupport.hpp"

#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace ptvk;
using namespace ptvk::test;

namespace {

std::string data_path(const std::string& rel) { return test_data_path("vtk/" + rel); }

Result<TetMesh> load_file(const std::string& rel, const MeshLoadOptions& opts = {}) {
    return load_with(parse_vtk_legacy, data_path(rel), opts);
}

Result<TetMesh> load_text(const std::string& text, const MeshLoadOptions& opts = {}) {
    return parse_vtk_legacy("mem.vtk", text, opts);
}

void expect_same_mesh(const TetMesh& a, const TetMesh& b) {
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]) << "vertex " << i;
    ASSERT_EQ(a.tets.size(), b.tets.size());
    for (std::size_t i = 0; i < a.tets.size(); ++i) EXPECT_EQ(a.tets[i], b.tets[i]) << "tet " << i;
    ASSERT_EQ(a.scalars.size(), b.scalars.size());
    for (std::size_t i = 0; i < a.scalars.size(); ++i) {
        EXPECT_EQ(a.scalars[i].name, b.scalars[i].name);
        EXPECT_EQ(a.scalars[i].values, b.scalars[i].values) << a.scalars[i].name;
    }
    EXPECT_EQ(a.active_scalar, b.active_scalar);
}

// Builds legacy files whose arrays are ASCII or raw big-endian binary.
class LegacyWriter {
public:
    explicit LegacyWriter(bool binary) : binary_(binary) {}
    LegacyWriter& line(const std::string& s) {
        out_ += s + "\n";
        return *this;
    }
    template <class T>
    LegacyWriter& values(const std::vector<T>& v) {
        if (!binary_) {
            for (std::size_t i = 0; i < v.size(); ++i) {
                if constexpr (std::is_floating_point_v<T>) {
                    char buf[64];
                    std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(v[i]));
                    out_ += buf;
                } else {
                    out_ += std::to_string(v[i]);
                }
                out_ += (i + 1) % 9 == 0 ? "\n" : " ";
            }
            out_ += "\n";
            return *this;
        }
        for (T x : v) {
            unsigned char b[sizeof(T)];
            std::memcpy(b, &x, sizeof(T));
            if constexpr (std::endian::native == std::endian::little)
                for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
            out_.append(reinterpret_cast<const char*>(b), sizeof(T));
        }
        out_ += "\n";  // vtkDataWriter ends every binary array with a newline
        return *this;
    }
    const std::string& str() const { return out_; }

private:
    bool binary_;
    std::string out_;
};

// Two tets and a hexahedron, with point and cell data, in either mode and
// either cell layout.
std::string tets_and_hex(bool binary, bool layout51) {
    LegacyWriter w(binary);
    w.line(layout51 ? "# vtk DataFile Version 5.1" : "# vtk DataFile Version 3.0")
        .line("two tets and a hex")
        .line(binary ? "BINARY" : "ASCII")
        .line("DATASET UNSTRUCTURED_GRID")
        .line("POINTS 10 float")
        .values(std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 0, 0, -1,
                                   0.25f, 0.5f, 2.125f});
    if (layout51) {
        w.line("CELLS 4 16")
            .line("OFFSETS vtktypeint64")
            .values(std::vector<std::int64_t>{0, 4, 8, 16})
            .line("CONNECTIVITY vtktypeint64")
            .values(std::vector<std::int64_t>{0, 1, 3, 8, 4, 5, 7, 9, 0, 1, 2, 3, 4, 5, 6, 7});
    } else {
        w.line("CELLS 3 19").values(std::vector<std::int32_t>{4, 0, 1, 3, 8, 4, 4, 5, 7, 9, 8, 0, 1, 2, 3, 4, 5, 6, 7});
    }
    w.line("CELL_TYPES 3")
        .values(std::vector<std::int32_t>{10, 10, 12})
        .line("POINT_DATA 10")
        .line("SCALARS T double 1")
        .line("LOOKUP_TABLE default")
        .values(std::vector<double>{0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 1e-300})
        .line("VECTORS v float")
        .values(std::vector<float>{3, 4, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1,  //
                                   0, 0, 2, 0, 2, 0, 2, 0, 0, 0, 0, 0, 6, 8, 0})
        .line("FIELD more 1")
        .line("count 1 10 unsigned_short")
        .values(std::vector<std::uint16_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 65535})
        .line("CELL_DATA 3")
        .line("SCALARS mat int")
        .line("LOOKUP_TABLE default")
        .values(std::vector<std::int32_t>{4, 4, 4});
    return w.str();
}

}  // namespace

// ------------------------------------------------------------------ good files

TEST(VtkLegacyLoader, ReadsTwoTetsWithAllAttributeKinds) {
    auto r = load_file("two_tets.vtk");
    ASSERT_TRUE(r.ok()) << error_of(r);
    const TetMesh& m = *r;
    ASSERT_EQ(m.vertex_count(), 5u);
    EXPECT_EQ(m.positions[4], glm::dvec3(1, 1, 1));
    ASSERT_EQ(m.tet_count(), 2u);
    EXPECT_EQ(m.tets[0], (Tet{0, 1, 2, 3}));
    EXPECT_EQ(m.tets[1], (Tet{1, 2, 3, 4}));
    // SCALARS, VECTORS (as magnitude), the two FIELD arrays, then CELL_DATA.
    ASSERT_EQ(m.scalars.size(), 5u);
    EXPECT_EQ(m.scalars[0].name, "temperature");
    EXPECT_EQ(m.scalars[0].values, (std::vector<double>{0, 1, 2, 3, 4}));
    EXPECT_EQ(m.scalars[1].name, "velocity_magnitude");
    EXPECT_EQ(m.scalars[1].values, (std::vector<double>{5, 0, 1, 2, 2}));
    EXPECT_EQ(m.scalars[2].name, "pressure");
    EXPECT_EQ(m.scalars[2].values, (std::vector<double>{10, 11, 12, 13, 14}));
    EXPECT_EQ(m.scalars[3].name, "ids");
    EXPECT_EQ(m.scalars[4].name, "material");
    EXPECT_EQ(m.active_scalar, 0u);  // the first one in the file
}

TEST(VtkLegacyLoader, CellDataBecomesPointData) {
    // Every cell has material 7, so any average of cell values is 7.
    auto r = load_file("two_tets.vtk");
    ASSERT_TRUE(r.ok()) << error_of(r);
    const ScalarField* f = field(*r, "material");
    ASSERT_NE(f, nullptr);
    for (double v : f->values) EXPECT_DOUBLE_EQ(v, 7.0);
}

TEST(VtkLegacyLoader, CellDataOnAVertexOfOneCellTakesThatCellsValue) {
    // Vertex 0 only touches tet 0 and vertex 4 only tet 1.
    const std::string text = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                             "POINTS 5 float\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 1\n"
                             "CELLS 2 10\n4 0 1 2 3\n4 1 2 3 4\nCELL_TYPES 2\n10 10\n"
                             "CELL_DATA 2\nSCALARS c float\nLOOKUP_TABLE default\n2 6\n";
    auto r = load_text(text);
    ASSERT_TRUE(r.ok()) << error_of(r);
    const auto& v = r->scalars.at(0).values;
    EXPECT_DOUBLE_EQ(v[0], 2.0);
    EXPECT_DOUBLE_EQ(v[4], 6.0);
    for (int i = 1; i < 4; ++i) {
        EXPECT_GE(v[i], 2.0);
        EXPECT_LE(v[i], 6.0);
    }
}

TEST(VtkLegacyLoader, SelectsScalarByName) {
    MeshLoadOptions opts;
    opts.scalar = "pressure";
    auto r = load_file("two_tets.vtk", opts);
    ASSERT_TRUE(r.ok()) << error_of(r);
    EXPECT_EQ(r->scalars[r->active_scalar].name, "pressure");
    EXPECT_EQ(r->scalar_range(), (std::array<double, 2>{10, 14}));

    opts.scalar = "nope";
    auto bad = load_file("two_tets.vtk", opts);
    ASSERT_FALSE(bad.ok());
    EXPECT_HAS(error_of(bad), "two_tets.vtk");
    EXPECT_HAS(error_of(bad), "'nope'");
    EXPECT_HAS(error_of(bad), "'temperature'");
}

TEST(VtkLegacyLoader, MixedCellsSkipLowerDimensionsAndFillTheVolume) {
    // Needs the real split_hex/split_wedge/split_pyramid (CellSplit.cpp).
    auto r = load_file("mixed_cells.vtk");
    ASSERT_TRUE(r.ok()) << error_of(r);
    EXPECT_EQ(r->vertex_count(), 12u);
    // hex 1 + pyramid 1/3 + wedge 1/2 + tet 1/6; the triangle, line and
    // vertex add nothing.
    EXPECT_NEAR(total_abs_volume(*r), 2.0, 1e-12);
    EXPECT_GE(r->tet_count(), 1u + 2u + 3u + 5u);
}

TEST(VtkLegacyLoader, VoxelIsReorderedToAHexahedron) {
    // The same unit cube as a voxel (x-fastest corner order) and as a hex.
    const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                             "POINTS 8 float\n0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\n";
    auto vox = load_text(head + "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n11\n");
    auto hex = load_text(head + "CELLS 1 9\n8 0 1 3 2 4 5 7 6\nCELL_TYPES 1\n12\n");
    ASSERT_TRUE(vox.ok()) << error_of(vox);  // needs the real split_hex
    ASSERT_TRUE(hex.ok()) << error_of(hex);
    expect_same_mesh(*vox, *hex);
    EXPECT_NEAR(total_abs_volume(*vox), 1.0, 1e-12);
}

TEST(VtkLegacyLoader, QuadraticTetKeepsCornersOrSubdividesIntoEight) {
    auto corners = load_file("quadratic_tet.vtk");
    ASSERT_TRUE(corners.ok()) << error_of(corners);
    ASSERT_EQ(corners->tet_count(), 1u);
    EXPECT_EQ(corners->tets[0], (Tet{0, 1, 2, 3}));

    MeshLoadOptions opts;
    opts.higher_order = HigherOrder::Subdivide;
    auto sub = load_file("quadratic_tet.vtk", opts);
    ASSERT_TRUE(sub.ok()) << error_of(sub);
    ASSERT_EQ(sub->tet_count(), 8u);
    const double whole = 8.0 / 6.0;  // legs of length 2
    EXPECT_NEAR(total_abs_volume(*sub), whole, 1e-12);
    // Midpoint (red) refinement: all eight children have the same volume.
    for (const auto& t : sub->tets)
        EXPECT_NEAR(std::abs(signed_volume(sub->positions[t[0]], sub->positions[t[1]], sub->positions[t[2]],
                                           sub->positions[t[3]])),
                    whole / 8, 1e-12);
    EXPECT_EQ(find_degenerate_tets(*sub).total(), 0u);
}

TEST(VtkLegacyLoader, Vtk51LayoutMatchesTheLegacyLayout) {
    auto a = load_file("vtk51_layout.vtk");
    ASSERT_TRUE(a.ok()) << error_of(a);
    auto b = load_text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                       "POINTS 5 float\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 1\n"
                       "CELLS 2 10\n4 0 1 2 3\n4 1 2 3 4\nCELL_TYPES 2\n10 10\n"
                       "POINT_DATA 5\nSCALARS temperature float 1\nLOOKUP_TABLE default\n0 1 2 3 4\n");
    ASSERT_TRUE(b.ok()) << error_of(b);
    expect_same_mesh(*a, *b);
}

TEST(VtkLegacyLoader, BinaryMatchesAsciiInBothLayouts) {
    auto ascii = load_text(tets_and_hex(false, false));
    ASSERT_TRUE(ascii.ok()) << error_of(ascii);
    for (bool layout51 : {false, true}) {
        auto a = load_text(tets_and_hex(false, layout51));
        auto b = load_text(tets_and_hex(true, layout51));
        ASSERT_TRUE(a.ok()) << error_of(a);
        ASSERT_TRUE(b.ok()) << error_of(b);
        expect_same_mesh(*a, *ascii);
        expect_same_mesh(*b, *ascii);
    }
    const TetMesh& m = *ascii;
    EXPECT_EQ(m.positions[9], glm::dvec3(0.25, 0.5, 2.125));
    EXPECT_EQ(m.tets[0], (Tet{0, 1, 3, 8}));
    EXPECT_EQ(m.tets[1], (Tet{4, 5, 7, 9}));
    ASSERT_EQ(m.scalars.size(), 4u);
    EXPECT_EQ(m.scalars[0].values[9], 1e-300);
    EXPECT_EQ(m.scalars[1].name, "v_magnitude");
    EXPECT_EQ(m.scalars[1].values[0], 5.0);
    EXPECT_EQ(m.scalars[1].values[9], 10.0);
    EXPECT_EQ(m.scalars[2].name, "count");
    EXPECT_EQ(m.scalars[2].values[9], 65535.0);
    EXPECT_EQ(m.scalars[3].name, "mat");
}

TEST(VtkLegacyLoader, BinaryHexIsSplit) {
    // Needs the real split_hex: two tets plus the hex's 5 or 6.
    auto b = load_text(tets_and_hex(true, true));
    ASSERT_TRUE(b.ok()) << error_of(b);
    EXPECT_GE(b->tet_count(), 2u + 5u);
    // hex 1, tet (0,1,3,8) 1/6, tet (4,5,7,9) with apex 1.125 above: 0.5 * 1.125 / 3.
    EXPECT_NEAR(total_abs_volume(*b), 1.0 + 1.0 / 6.0 + 0.1875, 1e-12);
    for (double v : b->scalars[3].values) EXPECT_DOUBLE_EQ(v, 4.0);
}

TEST(VtkLegacyLoader, StructuredPoints) {
    auto r = load_file("structured_points.vtk");
    ASSERT_TRUE(r.ok()) << error_of(r);
    const TetMesh& m = *r;
    ASSERT_EQ(m.vertex_count(), 18u);
    EXPECT_EQ(m.tet_count(), 4u * 5u);
    // Point (i,j,k) = (2,1,1) is index 2 + 3*(1 + 3*1) = 14.
    EXPECT_EQ(m.positions[14], glm::dvec3(10 + 2 * 0.5, 20 + 1 * 1.0, 30 + 1 * 2.0));
    ASSERT_EQ(m.scalars.size(), 2u);
    EXPECT_EQ(m.scalars[0].name, "density");
    EXPECT_EQ(m.scalars[0].values[14], 14.0);
    EXPECT_EQ(m.scalars[1].name, "region");
    for (double v : m.scalars[1].values) EXPECT_DOUBLE_EQ(v, 5.0);
    EXPECT_NEAR(total_abs_volume(m), 2 * 0.5 * 2 * 1 * 1 * 2, 1e-12);

    MeshLoadOptions six;
    six.split = HexSplit::Six;
    auto r6 = load_file("structured_points.vtk", six);
    ASSERT_TRUE(r6.ok()) << error_of(r6);
    EXPECT_EQ(r6->tet_count(), 4u * 6u);
}

TEST(VtkLegacyLoader, BinaryStructuredPoints) {
    LegacyWriter w(true);
    w.line("# vtk DataFile Version 3.0").line("v").line("BINARY").line("DATASET STRUCTURED_POINTS");
    w.line("DIMENSIONS 2 2 3").line("ASPECT_RATIO 1 2 3").line("ORIGIN 0 0 0").line("POINT_DATA 12");
    w.line("SCALARS s short").line("LOOKUP_TABLE default");
    w.values(std::vector<std::int16_t>{-5, 10, 0, 1, 2, 3, 4, 5, 6, 7, 8, 2570});  // 2570 = 0x0a0a: newline bytes
    auto r = load_text(w.str());
    ASSERT_TRUE(r.ok()) << error_of(r);
    EXPECT_EQ(r->tet_count(), 2u * 5u);
    EXPECT_EQ(r->scalars[0].values.front(), -5.0);
    EXPECT_EQ(r->scalars[0].values.back(), 2570.0);
    EXPECT_EQ(r->positions[11], glm::dvec3(1, 2, 6));
}

TEST(VtkLegacyLoader, SkipsMetadataTensorsAndTextureCoordinates) {
    const std::string text =
        "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
        "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nMETADATA\nINFORMATION 1\nNAME L LOCATION x\nDATA 1\n\n"
        "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"
        "POINT_DATA 4\nTEXTURE_COORDINATES tc 2 float\n0 0 1 0 0 1 1 1\n"
        "TENSORS t float\n" + std::string(4 * 9 * 2, ' ') + "1 1 1 1 1 1 1 1 1\n1 1 1 1 1 1 1 1 1\n1 1 1 1 1 1 1 1 1\n"
        "1 1 1 1 1 1 1 1 1\nGLOBAL_IDS g int\n0 1 2 3\n"
        "FIELD f 2\nnames 1 4 string\nalpha\nbeta gamma\n\ndelta\nNULL_ARRAY\n"
        "SCALARS last float\nLOOKUP_TABLE default\n9 8 7 6\n";
    auto r = load_text(text);
    ASSERT_TRUE(r.ok()) << error_of(r);
    ASSERT_EQ(r->scalars.size(), 1u);
    EXPECT_EQ(r->scalars[0].name, "last");
    EXPECT_EQ(r->scalars[0].values, (std::vector<double>{9, 8, 7, 6}));
}

TEST(VtkLegacyLoader, RepeatedArrayNamesAreMadeUnique) {
    std::string text = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                       "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"
                       "POINT_DATA 4\n";
    for (const char* n : {"s", "s_2", "s", "s"})
        text += std::string("SCALARS ") + n + " float\nLOOKUP_TABLE d\n1 2 3 4\n";
    text += "CELL_DATA 1\nSCALARS s float\nLOOKUP_TABLE d\n5\n";
    auto r = load_text(text);
    ASSERT_TRUE(r.ok()) << error_of(r);
    ASSERT_EQ(r->scalars.size(), 5u);
    EXPECT_EQ(r->scalars[0].name, "s");
    EXPECT_EQ(r->scalars[1].name, "s_2");
    EXPECT_EQ(r->scalars[2].name, "s_3");
    EXPECT_EQ(r->scalars[3].name, "s_4");
    EXPECT_EQ(r->scalars[4].name, "s_5");
    EXPECT_EQ(r->scalars[4].values, (std::vector<double>{5, 5, 5, 5}));
}

TEST(VtkLegacyLoader, KeywordsAreCaseInsensitiveAndCrLfIsAccepted) {
    auto r = load_text("# vtk DataFile Version 3.0\r\nt\r\nascii\r\ndataset unstructured_grid\r\n"
                       "points 4 float\r\n0 0 0 1 0 0 0 1 0 0 0 1\r\ncells 1 5\r\n4 0 1 2 3\r\ncell_types 1\r\n10\r\n");
    ASSERT_TRUE(r.ok()) << error_of(r);
    EXPECT_EQ(r->tet_count(), 1u);
}

// ------------------------------------------------------------------ bad files

namespace {
const std::string kHead = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n";
const std::string kPoints = "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n";
const std::string kCells = "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";
}  // namespace

TEST(VtkLegacyLoader, WrongMagicIsAnErrorAtLine1) {
    auto r = load_text("# vtk DataFile Versio 3.0\nt\nASCII\n");
    ASSERT_FALSE(r.ok());
    EXPECT_HAS(error_of(r), "mem.vtk:1:");
    EXPECT_HAS(error_of(r), "vtk DataFile Version");
    EXPECT_HAS(error_of(load_text("")), "mem.vtk:1:");
}

TEST(VtkLegacyLoader, BadFormatAndDataset) {
    auto f = load_text("# vtk DataFile Version 3.0\nt\nXML\n");
    EXPECT_HAS(error_of(f), "mem.vtk:3:");
    EXPECT_HAS(error_of(f), "'XML'");
    auto d = load_text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n");
    EXPECT_HAS(error_of(d), "mem.vtk:4:");
    EXPECT_HAS(error_of(d), "'POLYDATA'");
    auto g = load_text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET GRAPH\n");
    EXPECT_HAS(error_of(g), "'GRAPH' is not supported");
    EXPECT_HAS(error_of(g), "STRUCTURED_GRID, RECTILINEAR_GRID");
}

TEST(VtkLegacyLoader, Unsupported3DCellNamesTypeAndIndex) {
    auto r = load_text(kHead + kPoints + "CELLS 2 14\n4 0 1 2 3\n8 0 1 2 3 0 1 2 3\nCELL_TYPES 2\n10\n41\n");
    ASSERT_FALSE(r.ok());
    EXPECT_HAS(error_of(r), "mem.vtk:10:");
    EXPECT_HAS(error_of(r), "cell 1");
    EXPECT_HAS(error_of(r), "type 41");
    EXPECT_HAS(error_of(r), "convex point set");
    auto u = load_text(kHead + kPoints + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n99\n");
    EXPECT_HAS(error_of(u), "cell 0 has unknown VTK cell type 99");
}

TEST(VtkLegacyLoader, WrongPointCountForACellType) {
    auto r = load_text(kHead + kPoints + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n");
    EXPECT_HAS(error_of(r), "mem.vtk:7:");
    EXPECT_HAS(error_of(r), "cell 0 (tetra");
    EXPECT_HAS(error_of(r), "has 3 points, expected 4");
}

TEST(VtkLegacyLoader, OutOfRangeAndNegativeIndices) {
    auto big = load_text(kHead + kPoints + "CELLS 1 5\n4 0 1 2 4\nCELL_TYPES 1\n10\n");
    EXPECT_HAS(error_of(big), "mem.vtk:7:");
    EXPECT_HAS(error_of(big), "cell 0 point 3 is 4, but there are only 4 points");
    auto neg = load_text(kHead + kPoints + "CELLS 1 5\n4 0 -1 2 3\nCELL_TYPES 1\n10\n");
    EXPECT_HAS(error_of(neg), "cell 0 point 1 is -1");
    auto npts = load_text(kHead + kPoints + "CELLS 1 5\n-4 0 1 2 3\nCELL_TYPES 1\n10\n");
    EXPECT_HAS(error_of(npts), "cell 0 declares -4 points");
}

TEST(VtkLegacyLoader, NonFiniteCoordinatesAndScalars) {
    auto p = load_text(kHead + "POINTS 4 float\n0 0 0\n1 0 nan\n0 1 0 0 0 1\n" + kCells);
    ASSERT_FALSE(p.ok());
    EXPECT_HAS(error_of(p), "mem.vtk:7:");
    EXPECT_HAS(error_of(p), "not finite");
    auto s = load_text(kHead + kPoints + kCells +
                       "POINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE default\n1\n2\ninf\n4\n");
    // The selected scalar: refused after reading, naming it and the vertex.
    EXPECT_HAS(error_of(s), "mem.vtk: the selected scalar 's' is not finite at vertex 2");
    auto v = load_text(kHead + kPoints + kCells + "POINT_DATA 4\nVECTORS w float\n1 2 3 1 2 3 1 2 3 1 2 -inf\n");
    EXPECT_HAS(error_of(v), "not finite");
}

TEST(VtkLegacyLoader, CountsLargerThanTheFileAreRejectedBeforeAllocating) {
    auto p = load_text(kHead + "POINTS 4000000000 float\n0 0 0\n");
    EXPECT_HAS(error_of(p), "mem.vtk:5:");
    EXPECT_HAS(error_of(p), "bytes remain");
    auto c = load_text(kHead + kPoints + "CELLS 1 9223372036854775807\n4 0 1 2 3\n");
    EXPECT_HAS(error_of(c), "bytes remain");
    auto t = load_text(kHead + kPoints + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 100000\n10\n");
    EXPECT_HAS(error_of(t), "bytes remain");
    auto sp = load_text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n"
                        "DIMENSIONS 1000 1000 1000\nPOINT_DATA 1000000000\n"
                        "SCALARS s float\nLOOKUP_TABLE default\n1 2\n");
    EXPECT_HAS(error_of(sp), "bytes remain");
    auto nodata = load_text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n"
                            "DIMENSIONS 1000 1000 1000\n");
    EXPECT_HAS(error_of(nodata), "no point or cell data");
    auto toobig = load_text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n"
                            "DIMENSIONS 100000 100000 100000\n");
    EXPECT_HAS(error_of(toobig), "mem.vtk:5:");
    EXPECT_HAS(error_of(toobig), "32-bit");
}

TEST(VtkLegacyLoader, TruncatedFiles) {
    const std::string full = kHead + kPoints + kCells;
    for (std::size_t cut : {full.size() - 3, full.size() - 20, std::size_t(70), std::size_t(40)}) {
        auto r = load_text(full.substr(0, cut));
        ASSERT_FALSE(r.ok()) << "cut at " << cut;
        EXPECT_HAS(error_of(r), "mem.vtk") << "cut at " << cut;
    }
    auto r = load_text(kHead + "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0\n");
    EXPECT_HAS(error_of(r), "mem.vtk:6: unexpected end of file after 11 of 12 POINTS coordinate values");
}

TEST(VtkLegacyLoader, ZeroTetsWhenOnlyLowerDimensionalCells) {
    auto r = load_text(kHead + kPoints + "CELLS 2 8\n3 0 1 2\n3 0 1 3\nCELL_TYPES 2\n5 5\n");
    ASSERT_FALSE(r.ok());
    EXPECT_HAS(error_of(r), "mem.vtk");
    EXPECT_HAS(error_of(r), "2 cells of lower dimension");
    EXPECT_HAS(error_of(r), "zero tetrahedra");
    auto flat = load_text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n"
                          "DIMENSIONS 2 2 1\nPOINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3 4\n");
    EXPECT_HAS(error_of(flat), "zero tetrahedra");
}

TEST(VtkLegacyLoader, StructuralMismatches) {
    auto err = [](const std::string& body) { return error_of(load_text(kHead + body)); };
    EXPECT_HAS(err(kPoints + "CELLS 1 6\n4 0 1 2 3\n9\nCELL_TYPES 1\n10\n"),
               "CELLS size is 6, but its 1 cells use 5 integers");
    EXPECT_HAS(err(kPoints + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 2\n10 10\n"),
               "CELL_TYPES declares 2 cells, but CELLS declares 1");
    EXPECT_HAS(err(kPoints + "CELLS 1 5\n4 0 1 2 3\n"), "no CELL_TYPES");
    EXPECT_HAS(err(kCells), "no POINTS");
    EXPECT_HAS(err(kPoints + kCells + "POINT_DATA 3\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3\n"),
               "mem.vtk:11: POINT_DATA declares 3 values, but there are 4 points");
    EXPECT_HAS(err(kPoints + kCells + "POINT_DATA 4\nSCALARS s float\n1 2 3 4\n"),
               "mem.vtk:13: expected 'LOOKUP_TABLE'");
    EXPECT_HAS(err(kPoints + kCells + "SCALARS s float\n"), "must follow POINT_DATA or CELL_DATA");
    EXPECT_HAS(err(kPoints + kCells + "POLYGONS 1 4\n"), "mem.vtk:11: unknown");
    EXPECT_HAS(err("POINTS 4 half\n"), "unknown data type 'half'");
    EXPECT_HAS(err("POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 x\n"),
               "mem.vtk:6: expected a number for POINTS coordinate value 11, got 'x'");
    EXPECT_HAS(err(kPoints + "CELLS 3 8\nOFFSETS vtktypeint64\n0 4 3\n"
                             "CONNECTIVITY vtktypeint64\n0 1 2 3 0 1 2 3\nCELL_TYPES 1\n10\n"),
               "OFFSETS value 2");
}

TEST(VtkLegacyLoader, BinaryErrorsNameTheByteOffset) {
    const std::string kBinaryHead = "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID";
    // Truncated binary POINTS.
    LegacyWriter w(true);
    w.line(kBinaryHead).line("POINTS 4 float");
    const std::size_t data_start = w.str().size();
    w.values(std::vector<float>{0, 0, 0, 1, 0, 0});
    auto r = load_text(w.str());
    ASSERT_FALSE(r.ok());
    EXPECT_HAS(error_of(r), "mem.vtk: byte " + std::to_string(data_start));
    EXPECT_HAS(error_of(r), "bytes remain");

    // NaN coordinate: named by its byte offset.
    LegacyWriter n(true);
    n.line(kBinaryHead).line("POINTS 4 float");
    const std::size_t start = n.str().size();
    n.values(std::vector<float>{0, 0, 0, 1, 0, std::numeric_limits<float>::quiet_NaN(), 0, 1, 0, 0, 0, 1});
    auto nan = load_text(n.str() + "CELLS 1 5\n");
    EXPECT_HAS(error_of(nan), "mem.vtk: byte " + std::to_string(start + 5 * 4));
    EXPECT_HAS(error_of(nan), "not finite");

    // A bad keyword after binary data is reported by byte, not by line.
    LegacyWriter k(true);
    k.line(kBinaryHead).line("POINTS 4 float");
    k.values(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
    const std::size_t kw = k.str().size();
    auto bad = load_text(k.str() + "CELLZ 1 5\n");
    EXPECT_HAS(error_of(bad), "mem.vtk: byte " + std::to_string(kw) + ": unknown or misplaced keyword 'CELLZ'");

    // Binary out-of-range id.
    LegacyWriter c(true);
    c.line(kBinaryHead).line("POINTS 4 float");
    c.values(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
    const std::size_t cells_kw = c.str().size();
    c.line("CELLS 1 5").values(std::vector<std::int32_t>{4, 0, 1, 2, 70000}).line("CELL_TYPES 1");
    c.values(std::vector<std::int32_t>{10});
    auto range = load_text(c.str());
    EXPECT_HAS(error_of(range), "mem.vtk: byte " + std::to_string(cells_kw));
    EXPECT_HAS(error_of(range), "is 70000, but there are only 4 points");
}

TEST(VtkLegacyLoader, EveryPrefixOfAGoodBinaryFileFailsCleanly) {
    const std::string full = tets_and_hex(true, true);
    for (std::size_t cut = 0; cut < full.size(); cut += 7) {
        auto r = load_text(full.substr(0, cut));
        if (!r.ok()) {
            EXPECT_HAS(error_of(r), "mem.vtk") << "cut at " << cut;
        }
    }
}
