// VTK XML structured readers (.vts .vtr .vti). The good files are written by
// VTK 9.1 itself (tests/data/vtkxml/generate.py) in every encoding it has:
// ascii, inline base64, appended raw and base64, zlib or not, UInt32 and
// UInt64 headers. Each carries f = x + 10y + 100z and v = (x, y, z) at the
// points and c = the cell id on the cells, so every loaded value is checked
// against the point it belongs to; counts and bounds are those VTK reported
// (expected.json). Then bad input, with the file and place in each error.
#include "LoaderTestSupport.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <fstream>
#include <cstring>
#include <regex>

using namespace ptvk;
using namespace ptvk::test;

namespace {

const nlohmann::json& expected() {
    static const nlohmann::json j = nlohmann::json::parse(bytes_of(test_data_path("vtkxml/expected.json")));
    return j;
}

const char* kVariants[] = {"ascii",           "binary", "binary_zlib", "appended_raw", "appended_raw_zlib",
                           "appended_base64_zlib_h64"};

std::string vtkxml(const std::string& rel) { return test_data_path("vtkxml/" + rel); }

// Points, tets (5 per hexahedron), bounds and every value of f and v.
void expect_grid_as_vtk_wrote(const TetMesh& m, const std::string& file, HexSplit split = HexSplit::Five) {
    const auto& e = expected()[file];
    ASSERT_FALSE(e.is_null()) << file;
    EXPECT_EQ(m.vertex_count(), e["points"].get<std::size_t>()) << file;
    EXPECT_EQ(m.tet_count(), e["cells"].get<std::size_t>() * (split == HexSplit::Five ? 5 : 6)) << file;
    const Bounds b = m.bounds();
    const auto& eb = e["bounds"];
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(b.min[a], eb[2 * a].get<double>(), 1e-12) << file << " axis " << a;
        EXPECT_NEAR(b.max[a], eb[2 * a + 1].get<double>(), 1e-12) << file << " axis " << a;
    }
    const ScalarField* f = field(m, "f");
    const ScalarField* v = field(m, "v_magnitude");
    const ScalarField* c = field(m, "c");
    ASSERT_TRUE(f && v && c) << file;
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::dvec3 p = m.positions[i];
        EXPECT_NEAR(f->values[i], p.x + 10 * p.y + 100 * p.z, 1e-9) << file << " vertex " << i;
        EXPECT_NEAR(v->values[i], glm::length(p), 1e-12) << file << " vertex " << i;
        EXPECT_GE(c->values[i], 0.0);
        EXPECT_LE(c->values[i], e["cells"].get<double>() - 1);
    }
    EXPECT_EQ(m.scalars[m.active_scalar].name, "f");
    EXPECT_TRUE(m.validate(file).ok());
}

void expect_same_mesh(const TetMesh& a, const TetMesh& b, const std::string& what) {
    ASSERT_EQ(a.positions.size(), b.positions.size()) << what;
    for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]) << what;
    ASSERT_EQ(a.tets, b.tets) << what;
    ASSERT_EQ(a.scalars.size(), b.scalars.size()) << what;
    for (std::size_t i = 0; i < a.scalars.size(); ++i) EXPECT_EQ(a.scalars[i].values, b.scalars[i].values) << what;
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << "'" << from << "' not in the text";
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
}

}  // namespace

TEST(VtkXmlStructured, EveryEncodingVtkWritesLoadsTheSameGrid) {
    for (const std::string ext : {"vts", "vtr", "vti"}) {
        const std::string ascii_file = ext + "_ascii." + ext;
        auto ascii = load_mesh_file(vtkxml(ascii_file));
        ASSERT_TRUE(ascii.ok()) << error_of(ascii);
        for (const char* variant : kVariants) {
            const std::string file = ext + "_" + variant + "." + ext;
            auto m = load_mesh_file(vtkxml(file));
            ASSERT_TRUE(m.ok()) << error_of(m);
            expect_grid_as_vtk_wrote(*m, file);
            // The same Float64 values in every encoding: the meshes are equal bit for bit.
            expect_same_mesh(*m, *ascii, file);
        }
    }
}

TEST(VtkXmlStructured, SixTetSplitAndScalarSelection) {
    MeshLoadOptions o;
    o.split = HexSplit::Six;
    o.scalar = "c";
    auto m = load_mesh_file(vtkxml("vts_binary_zlib.vts"), o);
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->tet_count(), 12u * 6);
    EXPECT_EQ(m->scalars[m->active_scalar].name, "c");
    o.scalar = "nope";
    EXPECT_HAS(error_of(load_mesh_file(vtkxml("vts_binary_zlib.vts"), o)), "no point scalar named 'nope'");
}

TEST(VtkXmlStructured, CellDataMovesToThePoints) {
    // A corner point touches one cell only, so it gets that cell's value:
    // the first corner cell 0, the last corner the last cell.
    auto m = load_mesh_file(vtkxml("vts_ascii.vts"));
    ASSERT_TRUE(m.ok()) << error_of(m);
    const ScalarField* c = field(*m, "c");
    ASSERT_TRUE(c);
    EXPECT_DOUBLE_EQ(c->values.front(), 0.0);
    EXPECT_DOUBLE_EQ(c->values.back(), 11.0);
}

TEST(VtkXmlStructured, RectilinearCoordinatesPerAxis) {
    auto m = load_mesh_file(vtkxml("vtr_ascii.vtr"));
    ASSERT_TRUE(m.ok()) << error_of(m);
    // x = {0, 0.5, 2}, y = {-1, 0, 0.25, 1}, z = {3, 3.5}, i fastest.
    EXPECT_EQ(m->positions[0], glm::dvec3(0, -1, 3));
    EXPECT_EQ(m->positions[2], glm::dvec3(2, -1, 3));
    EXPECT_EQ(m->positions[3], glm::dvec3(0, 0, 3));
    EXPECT_EQ(m->positions[23], glm::dvec3(2, 1, 3.5));
}

TEST(VtkXmlStructured, ImageOriginSpacingDirectionAndExtent) {
    // Extent 1..4 x 0..2 x 2..4, origin (1,-2,0.5), spacing (0.5,0.25,2),
    // Direction a 90-degree turn about z: index (i,j,k) is at
    // (1 - 0.25 j, -2 + 0.5 i, 0.5 + 2 k).
    auto m = load_mesh_file(vtkxml("vti_ascii.vti"));
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->positions[0], glm::dvec3(1.0, -1.5, 4.5));   // (1, 0, 2)
    EXPECT_EQ(m->positions[3], glm::dvec3(1.0, 0.0, 4.5));    // (4, 0, 2)
    EXPECT_EQ(m->positions[4], glm::dvec3(0.75, -1.5, 4.5));  // (1, 1, 2)
    EXPECT_EQ(m->positions[35], glm::dvec3(0.5, 0.0, 8.5));   // (4, 2, 4)
    // Without Direction the axes are the identity.
    std::string text = bytes_of(vtkxml("vti_ascii.vti"));
    text = replace_once(text, " Direction=\"0 -1 0 1 0 0 0 0 1\"", "");
    auto plain = parse_vti("mem.vti", text, {});
    ASSERT_TRUE(plain.ok()) << error_of(plain);
    EXPECT_EQ(plain->positions[0], glm::dvec3(1.5, -2.0, 4.5));
}

TEST(VtkXmlStructured, AFlatGridIsNotAVolume) {
    auto r = load_mesh_file(vtkxml("flat.vts"));
    EXPECT_HAS(error_of(r), "flat.vts: the StructuredGrid is not 3D (Extent '0 2 0 2 0 0'");
    EXPECT_HAS(error_of(r), "zero tetrahedra");
}

TEST(VtkXmlStructured, ExtentErrorsNameTheLine) {
    const std::string vts = bytes_of(vtkxml("vts_ascii.vts"));
    auto err = [&](const std::string& from, const std::string& to) {
        return parse_error(parse_vts, "mem.vts", replace_once(vts, from, to));
    };
    EXPECT_HAS(err("<Piece Extent=\"0 3 0 2 0 2\">", "<Piece Extent=\"0 4 0 2 0 2\">"),
               "mem.vts:4: piece 0 Extent '0 4 0 2 0 2' lies outside the WholeExtent '0 3 0 2 0 2'");
    EXPECT_HAS(err("WholeExtent=\"0 3 0 2 0 2\"", "WholeExtent=\"0 3 2 0 0 2\""),
               "mem.vts:3: WholeExtent '0 3 2 0 0 2': axis 1 ends (0) before it starts (2)");
    EXPECT_HAS(err("WholeExtent=\"0 3 0 2 0 2\"", "WholeExtent=\"0 3 0 2 0\""), "mem.vts:3: WholeExtent must be six integers");
    EXPECT_HAS(err("WholeExtent=\"0 3 0 2 0 2\"", "WholeExtent=\"0 3 0 x 0 2\""), "must be six integers");
    EXPECT_HAS(err("WholeExtent=\"0 3 0 2 0 2\"", ""), "mem.vts:3: <StructuredGrid> has no WholeExtent attribute");
    EXPECT_HAS(err("<Piece Extent=\"0 3 0 2 0 2\">", "<Piece>"), "mem.vts:4: <Piece> has no Extent attribute");
    EXPECT_HAS(parse_error(parse_vts, "mem.vts", replace_once(replace_once(vts, "<Points>", "<Pointz>"), "</Points>", "</Pointz>")),
               "mem.vts:4: <Piece> (Extent '0 3 0 2 0 2') has no <Points>");
    EXPECT_HAS(err("<StructuredGrid WholeExtent", "<StructuredGridX WholeExtent"), "end tag </StructuredGrid> does not match");
    EXPECT_HAS(parse_error(parse_vts, "mem.vts", replace_once(replace_once(vts, "<StructuredGrid ", "<Grid "), "</StructuredGrid>", "</Grid>")),
               "mem.vts:2: <VTKFile> has no <StructuredGrid>");
    EXPECT_HAS(err("type=\"StructuredGrid\"", "type=\"ImageData\""), "mem.vts:2: VTKFile type 'ImageData' is not supported (only StructuredGrid)");
    EXPECT_HAS(parse_error(parse_vtr, "mem.vtr", vts), "mem.vtr:2: VTKFile type 'StructuredGrid' is not supported (only RectilinearGrid)");
}

TEST(VtkXmlStructured, HugeExtentsAreCheckedAgainstTheDataBeforeAllocating) {
    // 2e8 x 2 x 2 points: the arrays' text is far too short for them, which
    // is found before anything of that size is allocated.
    const std::string vts = bytes_of(vtkxml("vts_ascii.vts"));
    std::string huge = replace_once(vts, "WholeExtent=\"0 3 0 2 0 2\"", "WholeExtent=\"0 200000000 0 1 0 1\"");
    huge = replace_once(huge, "<Piece Extent=\"0 3 0 2 0 2\">", "<Piece Extent=\"0 200000000 0 1 0 1\">");
    EXPECT_HAS(parse_error(parse_vts, "mem.vts", huge), "mem.vts:6: DataArray 'f': 800000004 values expected, but the text has");
    // More points than 32-bit indices, or than any file, are refused from the extent.
    huge = replace_once(huge, "<Piece Extent=\"0 200000000 0 1 0 1\">", "<Piece Extent=\"0 2000000000 0 1 0 1\">");
    huge = replace_once(huge, "WholeExtent=\"0 200000000 0 1 0 1\"", "WholeExtent=\"0 2000000000 0 1 0 1\"");
    EXPECT_HAS(parse_error(parse_vts, "mem.vts", huge), "mem.vts:4: Extent '0 2000000000 0 1 0 1' has 8000000004 points, more than 32-bit indices");
    // A binary array's header must declare exactly the bytes the extent needs.
    std::string bin = bytes_of(vtkxml("vts_binary.vts"));
    bin = replace_once(bin, "WholeExtent=\"0 3 0 2 0 2\"", "WholeExtent=\"0 300 0 2 0 2\"");
    bin = replace_once(bin, "<Piece Extent=\"0 3 0 2 0 2\">", "<Piece Extent=\"0 300 0 2 0 2\">");
    EXPECT_HAS(parse_error(parse_vts, "mem.vts", bin), "the header declares 288 bytes, expected 21672");
    // An image names no points: a piece without arrays is refused, so the
    // extent alone never sizes an allocation.
    std::string vti = bytes_of(vtkxml("vti_ascii.vti"));
    const auto pd = vti.find("<PointData>"), end = vti.find("</CellData>") + std::string("</CellData>").size();
    vti.erase(pd, end - pd);
    vti = replace_once(vti, "WholeExtent=\"1 4 0 2 2 4\"", "WholeExtent=\"0 2000000000 0 2000000000 0 2000000000\"");
    vti = replace_once(vti, "<Piece Extent=\"1 4 0 2 2 4\">", "<Piece Extent=\"0 2000000000 0 2000000000 0 2000000000\">");
    EXPECT_HAS(parse_error(parse_vti, "mem.vti", vti), "mem.vti:3: WholeExtent '0 2000000000 0 2000000000 0 2000000000' has more than 2^40 points");
    vti = replace_once(vti, "WholeExtent=\"0 2000000000 ", "WholeExtent=\"0 3000000000 ");
    EXPECT_HAS(parse_error(parse_vti, "mem.vti", vti), "axis 0 has more than 2^31 points");
    vti = replace_once(vti, "WholeExtent=\"0 3000000000 ", "WholeExtent=\"0 2000000000 ");
    // 1e9 points fit 32-bit indices, and 24 GB of positions would be built
    // from these 150 bytes: refused for want of data.
    vti = replace_once(vti, "2000000000 0 2000000000 0 2000000000\">", "1000 0 1000 0 1000\">");
    vti = replace_once(vti, "WholeExtent=\"0 2000000000 0 2000000000 0 2000000000\"", "WholeExtent=\"0 1000 0 1000 0 1000\"");
    EXPECT_HAS(parse_error(parse_vti, "mem.vti", vti),
               "mem.vti:4: <Piece> (Extent '0 1000 0 1000 0 1000') has no PointData or CellData array");
}

TEST(VtkXmlStructured, WrongCountsAndValues) {
    const std::string vtr = bytes_of(vtkxml("vtr_ascii.vtr"));
    // A coordinate array one short, then one more than the extent.
    const std::string xs = "0 0.5 2";
    const auto at = vtr.find(xs, vtr.find("<Coordinates>"));
    ASSERT_NE(at, std::string::npos);
    std::string few = vtr, more = vtr;
    few.replace(at, xs.size(), "0 0.5");
    more.replace(at, xs.size(), "0 0.5 2 3");
    EXPECT_HAS(parse_error(parse_vtr, "mem.vtr", few), "x coordinates: only 2 of 3 values");
    EXPECT_HAS(parse_error(parse_vtr, "mem.vtr", more), "x coordinates: more than the 3 values expected");
    std::string two = vtr;
    const auto z0 = two.rfind("<DataArray", two.find("</Coordinates>"));
    two.erase(z0, two.find("</DataArray>", z0) + 12 - z0);
    EXPECT_HAS(parse_error(parse_vtr, "mem.vtr", two), "<Coordinates> has 2 DataArrays, expected 3 (x, y and z)");
    const std::string vti = bytes_of(vtkxml("vti_ascii.vti"));
    EXPECT_HAS(parse_error(parse_vti, "mem.vti", replace_once(vti, "Spacing=\"0.5 0.25 2\"", "Spacing=\"0.5 0 2\"")),
               "mem.vti:3: Spacing has a zero component");
    EXPECT_HAS(parse_error(parse_vti, "mem.vti", replace_once(vti, "Direction=\"0 -1 0 1 0 0 0 0 1\"", "Direction=\"0 -1 0 1\"")),
               "mem.vti:3: Direction must be 9 numbers");
    EXPECT_HAS(parse_error(parse_vti, "mem.vti", replace_once(vti, "Origin=\"1 -2 0.5\"", "Origin=\"1 nan 0.5\"")),
               "Origin must be 3 finite numbers");
    const std::string vts = bytes_of(vtkxml("vts_ascii.vts"));
    EXPECT_HAS(parse_error(parse_vts, "mem.vts", replace_once(vts, "0 1 3 6.000000000000001", "0 1 3 inf")),
               "mem.vts: the selected scalar 'f' is not finite at vertex 3");
}

TEST(VtkXmlStructured, BadCompressionNamesTheByte) {
    std::string raw = bytes_of(vtkxml("vts_appended_raw_zlib.vts"));
    // Flip bytes in the first zlib stream (just after its 4-word header).
    const auto payload = raw.find("_", raw.find("<AppendedData")) + 1;
    std::uint32_t nblocks = 0;
    std::memcpy(&nblocks, raw.data() + payload, 4);
    const std::size_t first = payload + 4 * (3 + nblocks);
    for (std::size_t k = 2; k < 6; ++k) raw[first + k] = static_cast<char>(raw[first + k] ^ 0x5a);
    const std::string e = parse_error(parse_vts, "mem.vts", raw);
    EXPECT_TRUE(std::regex_search(e, std::regex("mem\\.vts: byte [0-9]+: DataArray 'f' \\(line [0-9]+\\): block 0"))) << e;
    // A compression header that claims more blocks than the file could hold.
    std::string blocks = bytes_of(vtkxml("vts_appended_raw_zlib.vts"));
    const std::uint32_t huge = 0x7fffffff;
    std::memcpy(blocks.data() + payload, &huge, 4);
    EXPECT_HAS(parse_error(parse_vts, "mem.vts", blocks), "the compression header declares 2147483647 blocks, but only");
}

TEST(VtkXmlStructured, EveryPrefixFailsCleanly) {
    for (const std::string file : {"vts_ascii.vts", "vti_appended_raw_zlib.vti", "vtr_binary.vtr"}) {
        const std::string text = bytes_of(vtkxml(file));
        const std::string ext = file.substr(file.size() - 3);
        for (std::size_t n = 0; n < text.size(); n += 7) {
            const std::string prefix = text.substr(0, n);
            auto r = ext == "vts" ? parse_vts("mem." + ext, prefix) : ext == "vti" ? parse_vti("mem." + ext, prefix)
                                                                                   : parse_vtr("mem." + ext, prefix);
            ASSERT_FALSE(r.ok()) << file << " prefix " << n;
            EXPECT_HAS(error_of(r), "mem." + ext);
        }
    }
}
