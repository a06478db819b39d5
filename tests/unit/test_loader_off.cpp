// OFF tetrahedral mesh loader (parse_off): good files, variants, and bad
// input whose errors must name the file and the line.
#include "LoaderTestSupport.hpp"

#include "core/FileBytes.hpp"
#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace ptvk;
using namespace ptvk::test;

namespace {

TetMesh load_test_file(const std::string& rel, const MeshLoadOptions& opts = {}) {
    const std::string path = test_data_path(rel);
    auto bytes = read_file_bytes(path);
    EXPECT_TRUE(bytes.ok()) << (bytes.ok() ? "" : bytes.error().message);
    if (!bytes.ok()) return {};
    auto mesh = parse_off(path, *bytes, opts);
    EXPECT_TRUE(mesh.ok()) << (mesh.ok() ? "" : mesh.error().message);
    if (!mesh.ok()) return {};
    return std::move(mesh).value();
}

// Parses inline text that must fail; returns the error message.
std::string off_error(const std::string& text, const MeshLoadOptions& opts = {}) {
    return parse_error(parse_off, "bad.off", text, opts);
}

const char* kGood = "OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 3\n";

}  // namespace

TEST(LoaderOff, ReadsKeywordCommentsAndScalars) {
    const TetMesh m = load_test_file("off/two_tets.off");
    ASSERT_EQ(m.vertex_count(), 5u);
    ASSERT_EQ(m.tet_count(), 2u);
    EXPECT_EQ(m.tets[0], (Tet{0, 1, 2, 3}));
    EXPECT_EQ(m.tets[1], (Tet{2, 1, 3, 4}));
    EXPECT_EQ(m.positions[4], glm::dvec3(1, 1, 1));
    ASSERT_EQ(m.scalars.size(), 1u);
    EXPECT_EQ(m.scalars[0].name, "scalar");
    EXPECT_EQ(m.scalars[0].values, (std::vector<double>{0.5, 1.0, 1.5, 2.0, -1.0}));
    EXPECT_EQ(m.scalar_range(), (std::array<double, 2>{-1.0, 2.0}));
    // Mixed orientation is accepted as is.
    const auto d = find_degenerate_tets(m);
    EXPECT_EQ(d.positive, 1u);
    EXPECT_EQ(d.negative, 1u);
}

TEST(LoaderOff, ReadsCountedTetLinesWithoutKeywordAndKeepsDegenerateTets) {
    const TetMesh m = load_test_file("off/counted_no_keyword.off");
    ASSERT_EQ(m.tet_count(), 2u);
    EXPECT_EQ(m.tets[0], (Tet{0, 1, 2, 3}));
    EXPECT_EQ(m.tets[1], (Tet{0, 0, 1, 2}));
    EXPECT_EQ(find_degenerate_tets(m).repeated_vertex, 1u);
    EXPECT_EQ(m.scalar()[3], 4.0);
}

TEST(LoaderOff, VerticesWithoutScalarGiveNoField) {
    const TetMesh m = load_test_file("off/no_scalar.off");
    EXPECT_EQ(m.vertex_count(), 4u);
    EXPECT_TRUE(m.scalars.empty());
    EXPECT_EQ(m.tets[0], (Tet{3, 2, 1, 0}));
}

TEST(LoaderOff, SelectsScalarByNameOrListsTheAvailableOnes) {
    MeshLoadOptions opts;
    opts.scalar = "scalar";
    EXPECT_TRUE(parse_off("a.off", kGood, opts).ok());
    opts.scalar = "pressure";
    const std::string e = off_error(kGood, opts);
    EXPECT_NE(e.find("bad.off"), std::string::npos) << e;
    EXPECT_NE(e.find("'pressure'"), std::string::npos) << e;
    EXPECT_NE(e.find("'scalar'"), std::string::npos) << e;
}

TEST(LoaderOff, MatchesSpxUcdWhenBuiltFromTheKvsmlTriple) {
    // spx_coord.dat / spx_value.dat / spx_connect.dat hold the same mesh as
    // spx.inp (shared/data/spx/README.md), with 0-based connectivity: as an
    // OFF file it must load to the same mesh.
    PTVK_NEED_SHARED_DATA("spx");
    const std::string dir = shared_data_path("spx/");
    auto coords = read_file_bytes(dir + "spx_coord.dat");
    auto values = read_file_bytes(dir + "spx_value.dat");
    auto connect = read_file_bytes(dir + "spx_connect.dat");
    auto inp = read_file_bytes(dir + "spx.inp");
    ASSERT_TRUE(coords.ok() && values.ok() && connect.ok() && inp.ok());
    auto numbers = [](std::string s) {
        for (char& c : s)
            if (c == ',') c = ' ';
        std::istringstream in(s);
        std::vector<std::string> out;
        for (std::string t; in >> t;) out.push_back(t);
        return out;
    };
    const auto c = numbers(*coords), v = numbers(*values), t = numbers(*connect);
    ASSERT_EQ(c.size(), 3 * v.size());
    ASSERT_EQ(t.size() % 4, 0u);
    std::string off = "OFF\n" + std::to_string(v.size()) + " " + std::to_string(t.size() / 4) + "\n";
    for (std::size_t i = 0; i < v.size(); ++i)
        off += c[3 * i] + " " + c[3 * i + 1] + " " + c[3 * i + 2] + " " + v[i] + "\n";
    for (std::size_t i = 0; i < t.size(); i += 4) off += t[i] + " " + t[i + 1] + " " + t[i + 2] + " " + t[i + 3] + "\n";
    auto a = parse_off("spx.off", off);
    ASSERT_TRUE(a.ok()) << a.error().message;
    auto b = parse_ucd("spx.inp", *inp);
    ASSERT_TRUE(b.ok()) << b.error().message;
    EXPECT_EQ(a->vertex_count(), 2896u);
    EXPECT_EQ(a->tet_count(), 12936u);
    EXPECT_EQ(a->tets, b->tets);
    ASSERT_EQ(a->positions.size(), b->positions.size());
    for (std::size_t i = 0; i < a->positions.size(); ++i) ASSERT_EQ(a->positions[i], b->positions[i]) << i;
    EXPECT_EQ(a->scalar(), b->scalar());
}

TEST(LoaderOffErrors, TruncatedFileNamesTheLine) {
    // The second tet line is missing: the error is reported at the end (line 8).
    const std::string e = off_error("OFF\n4 2\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 3\n");
    EXPECT_NE(e.find("bad.off:8:"), std::string::npos) << e;
    EXPECT_NE(e.find("end of file"), std::string::npos) << e;
    EXPECT_NE(e.find("tet 1"), std::string::npos) << e;
    const std::string e2 = off_error(std::string(kGood).substr(0, std::string(kGood).size() - 3));
    EXPECT_NE(e2.find("bad.off:7: unexpected end of file, expected tet 0 vertex 3"), std::string::npos) << e2;
    // Every strict prefix fails cleanly with the file name (the last one only
    // lacks the final newline, which is fine).
    const std::string good = kGood;
    for (std::size_t n = 0; n + 1 < good.size(); ++n) {
        auto r = parse_off("bad.off", good.substr(0, n));
        ASSERT_FALSE(r.ok()) << n;
        EXPECT_NE(r.error().message.find("bad.off"), std::string::npos) << r.error().message;
    }
}

TEST(LoaderOffErrors, OutOfRangeAndNegativeIndices) {
    std::string e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 4\n");
    EXPECT_NE(e.find("bad.off:7:"), std::string::npos) << e;
    EXPECT_NE(e.find("tet 0 vertex 3 is 4"), std::string::npos) << e;
    e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 -1 2 3\n");
    EXPECT_NE(e.find("bad.off:7:"), std::string::npos) << e;
    EXPECT_NE(e.find("-1"), std::string::npos) << e;
    e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 x 3\n");
    EXPECT_NE(e.find("bad.off:7: expected an integer for tet 0 vertex 2, got 'x'"), std::string::npos) << e;
    e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 99999999999999999999\n");
    EXPECT_NE(e.find("bad.off:7:"), std::string::npos) << e;
}

TEST(LoaderOffErrors, NonFiniteCoordinatesAndScalars) {
    std::string e = off_error("OFF\n4 1\n0 0 0 1\n1 nan 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 3\n");
    EXPECT_NE(e.find("bad.off:4: vertex 1 y is not finite"), std::string::npos) << e;
    e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 inf\n0 0 1 4\n0 1 2 3\n");
    EXPECT_NE(e.find("bad.off:5: vertex 2 scalar is not finite"), std::string::npos) << e;
    e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 -Infinity\n0 0 1 4\n0 1 2 3\n");
    EXPECT_NE(e.find("bad.off:5:"), std::string::npos) << e;
}

TEST(LoaderOffErrors, HeaderCountsLargerThanTheFile) {
    std::string e = off_error("OFF\n1000000000 1\n0 0 0 1\n");
    EXPECT_NE(e.find("bad.off:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("1000000000"), std::string::npos) << e;
    e = off_error("OFF\n4 18446744073709551615\n0 0 0 1\n");
    EXPECT_NE(e.find("bad.off:2:"), std::string::npos) << e;
    e = off_error("4 -3\n");
    EXPECT_NE(e.find("bad.off:1:"), std::string::npos) << e;
}

TEST(LoaderOffErrors, ZeroTetsAndEmptyFile) {
    std::string e = off_error("OFF\n1 0\n0 0 0 1\n");
    EXPECT_NE(e.find("bad.off"), std::string::npos) << e;
    EXPECT_NE(e.find("zero tetrahedra"), std::string::npos) << e;
    e = off_error("");
    EXPECT_NE(e.find("bad.off:1:"), std::string::npos) << e;
    e = off_error("# only a comment\n");
    EXPECT_NE(e.find("bad.off:2:"), std::string::npos) << e;
}

TEST(LoaderOffErrors, WrongKeywordAndLayout) {
    std::string e = off_error("COFF\n4 1\n");
    EXPECT_NE(e.find("bad.off:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("'COFF'"), std::string::npos) << e;
    // Scalar on some vertex lines only.
    e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0\n0 1 0 3\n0 0 1 4\n0 1 2 3\n");
    EXPECT_NE(e.find("bad.off:4: vertex 1 has no scalar"), std::string::npos) << e;
    // Extra values on a line.
    e = off_error("OFF\n4 1\n0 0 0 1 7\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 3\n");
    EXPECT_NE(e.find("bad.off:3: unexpected extra value '7'"), std::string::npos) << e;
    e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n4 0 1 2 3 3\n");
    EXPECT_NE(e.find("bad.off:7:"), std::string::npos) << e;
    // A surface-OFF face line.
    e = off_error("OFF\n4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n3 0 1 2 3\n");
    EXPECT_NE(e.find("bad.off:7: tet 0 starts with vertex count 3"), std::string::npos) << e;
    // More tets than declared.
    e = off_error(std::string(kGood) + "0 1 2 3\n");
    EXPECT_NE(e.find("bad.off:8:"), std::string::npos) << e;
    EXPECT_NE(e.find("after the last tet"), std::string::npos) << e;
}
