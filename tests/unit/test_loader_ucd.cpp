// AVS UCD ASCII loader (parse_ucd): the real Spx data set, a hand-written
// file with every supported cell type and data kind, and bad input whose
// errors must name the file and the line.
#include "LoaderTestSupport.hpp"

#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

using namespace ptvk;
using namespace ptvk::test;

namespace {

Result<TetMesh> load(const std::string& path, const MeshLoadOptions& opts = {}) {
    return load_with(parse_ucd, path, opts);
}

std::string ucd_error(const std::string& text, const MeshLoadOptions& opts = {}) {
    return parse_error(parse_ucd, "bad.inp", text, opts);
}

// A valid one-tet file; bad variants edit it.
const std::string kTet = "4 1 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n1 1\ns,\n1 1\n2 2\n3 3\n4 4\n";

}  // namespace

TEST(LoaderUcd, SpxLoadsWithTheDocumentedCountsRangeAndDegeneracy) {
    PTVK_NEED_SHARED_DATA("spx/spx.inp");
    auto m = load(shared_data_path("spx/spx.inp"));
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->vertex_count(), 2896u);
    EXPECT_EQ(m->tet_count(), 12936u);
    ASSERT_EQ(m->scalars.size(), 1u);
    EXPECT_EQ(m->scalars[0].name, "density");
    const auto range = m->scalar_range();
    EXPECT_DOUBLE_EQ(range[0], 0.2);
    EXPECT_DOUBLE_EQ(range[1], 1.0);
    const auto d = find_degenerate_tets(*m);
    EXPECT_EQ(d.repeated_vertex, 1u);
    EXPECT_EQ(d.zero_volume, 0u);
    EXPECT_EQ(d.total(), 1u);
    // README: 12924 negative and 11 positive tets (plus the degenerate one).
    EXPECT_EQ(d.negative, 12924u);
    EXPECT_EQ(d.positive, 11u);
    // The first tet is "1 1 2 21" (1-based ids): 0-based 0 0 1 20.
    EXPECT_EQ(m->tets[0], (Tet{0, 0, 1, 20}));
    const auto b = m->bounds();
    EXPECT_NEAR(b.min.x, 4.06067, 1e-5);
    EXPECT_NEAR(b.max.z, 0.725, 1e-9);
}

TEST(LoaderUcd, MixedCellsSplitIntoPositiveVolumeTetsThatFillTheCells) {
    auto m = load(std::string(PTVK_TEST_DATA) + "/ucd/mixed_cells.inp");
    ASSERT_TRUE(m.ok()) << m.error().message;
    // Wrong pyramid rotation (apex not first) or wrong hex order would
    // produce overlapping or flat tets and a different total.
    expect_mixed_cells_split(*m);
    EXPECT_EQ(find_degenerate_tets(*m).total(), 0u);
}

TEST(LoaderUcd, NodeAndCellDataBecomeNamedPointScalars) {
    auto m = load(std::string(PTVK_TEST_DATA) + "/ucd/mixed_cells.inp");
    ASSERT_TRUE(m.ok()) << m.error().message;
    std::vector<std::string> names;
    for (const auto& f : m->scalars) names.push_back(f.name);
    EXPECT_EQ(names, (std::vector<std::string>{"temperature", "velocity_0", "velocity_1", "velocity_2",
                                               "velocity_magnitude", "pressure"}));
    EXPECT_EQ(m->active_scalar, 0u);
    // Node data follows the ids, not the row order.
    const auto* temp = field(*m, "temperature");
    ASSERT_NE(temp, nullptr);
    EXPECT_EQ(temp->values[vertex_at(*m, {0, 0, 0})], 1.0);   // id 10
    EXPECT_EQ(temp->values[vertex_at(*m, {0, 0, 1})], 5.0);   // id 50
    EXPECT_EQ(temp->values[vertex_at(*m, {1.3, 0.3, 2})], 12.0);  // id 120
    const auto* mag = field(*m, "velocity_magnitude");
    ASSERT_NE(mag, nullptr);
    EXPECT_DOUBLE_EQ(mag->values[vertex_at(*m, {0, 0, 0})], 3.0);
    EXPECT_DOUBLE_EQ(mag->values[vertex_at(*m, {1, 0, 0})], 5.0);
    EXPECT_DOUBLE_EQ(mag->values[vertex_at(*m, {1.3, 0.3, 2})], 7.0);
    EXPECT_DOUBLE_EQ(field(*m, "velocity_2")->values[vertex_at(*m, {1.3, 0.3, 2})], -7.0);
    // Cell data: a vertex of one cell only takes that cell's value; a shared
    // vertex a volume-weighted mix.
    const auto* p = field(*m, "pressure");
    ASSERT_NE(p, nullptr);
    expect_mixed_cells_pressure(*m, *p);
    const double mixed = p->values[vertex_at(*m, {1, 1, 1})];        // all four cells
    EXPECT_GT(mixed, 5.0);
    EXPECT_LT(mixed, 11.0);
}

TEST(LoaderUcd, SelectsScalarByNameOrListsTheAvailableOnes) {
    MeshLoadOptions opts;
    opts.scalar = "pressure";
    auto m = load(std::string(PTVK_TEST_DATA) + "/ucd/mixed_cells.inp", opts);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->scalars[m->active_scalar].name, "pressure");
    opts.scalar = "density";
    auto bad = load(std::string(PTVK_TEST_DATA) + "/ucd/mixed_cells.inp", opts);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("mixed_cells.inp"), std::string::npos) << bad.error().message;
    EXPECT_NE(bad.error().message.find("'velocity_magnitude'"), std::string::npos) << bad.error().message;
}

TEST(LoaderUcd, ZeroBasedIdsCommentsAndNoData) {
    auto m = parse_ucd("a.inp", "# c\n# d\n4 1 0 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n7 mat1 tet 0 1 2 3\n");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->tets[0], (Tet{0, 1, 2, 3}));
    EXPECT_TRUE(m->scalars.empty());
    // Duplicate labels do not overwrite each other.
    auto d = parse_ucd("b.inp", "4 1 2 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n"
                                "2 1 1\np,\np,\n1 1 5\n2 2 6\n3 3 7\n4 4 8\n");
    ASSERT_TRUE(d.ok()) << d.error().message;
    ASSERT_EQ(d->scalars.size(), 2u);
    EXPECT_EQ(d->scalars[0].name, "p");
    EXPECT_EQ(d->scalars[1].name, "p_2");
    EXPECT_EQ(d->scalars[1].values[3], 8.0);
}

TEST(LoaderUcdErrors, TruncatedFiles) {
    // Cut the one-tet file after every line: all must fail cleanly.
    std::size_t pos = 0;
    int cut = 0;
    while ((pos = kTet.find('\n', pos + 1)) != std::string::npos && pos + 1 < kTet.size()) {
        auto r = parse_ucd("bad.inp", kTet.substr(0, pos + 1));
        EXPECT_FALSE(r.ok()) << "cut at " << pos;
        if (!r.ok()) {
            EXPECT_NE(r.error().message.find("bad.inp:"), std::string::npos) << r.error().message;
        }
        ++cut;
    }
    EXPECT_GE(cut, 10);
    const std::string e = ucd_error("4 1 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3\n");
    EXPECT_NE(e.find("bad.inp:7: unexpected end of file, expected cell 1 node 3"), std::string::npos) << e;
}

TEST(LoaderUcdErrors, UnknownAndDuplicateIds) {
    std::string e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 5\n");
    EXPECT_NE(e.find("bad.inp:6: cell 1 node 3 refers to unknown node id 5"), std::string::npos) << e;
    e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 0 0\n2 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n");
    EXPECT_NE(e.find("bad.inp:4: node id 2 appears twice"), std::string::npos) << e;
    e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 0 0\n-3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n");
    EXPECT_NE(e.find("bad.inp:4:"), std::string::npos) << e;
    EXPECT_NE(e.find("negative"), std::string::npos) << e;
    e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 -4\n");
    EXPECT_NE(e.find("bad.inp:6:"), std::string::npos) << e;
    // Node data for an unknown node, and twice for the same node.
    e = ucd_error("4 1 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n1 1\ns,\n1 1\n2 2\n9 3\n4 4\n");
    EXPECT_NE(e.find("bad.inp:11:"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown node id 9"), std::string::npos) << e;
    e = ucd_error("4 1 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n1 1\ns,\n1 1\n2 2\n2 3\n4 4\n");
    EXPECT_NE(e.find("bad.inp:11: node data for node id 2 appears twice"), std::string::npos) << e;
    // Duplicate cell ids matter only when cell data refers to them.
    e = ucd_error("4 2 0 1 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n1 1 tet 1 2 4 3\n1 1\nc,\n1 1\n1 2\n");
    EXPECT_NE(e.find("bad.inp:7: cell id 1 appears twice"), std::string::npos) << e;
}

TEST(LoaderUcdErrors, UnsupportedCellTypesNameTheTypeAndLine) {
    std::string e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tri 1 2 3\n");
    EXPECT_NE(e.find("bad.inp:6: cell 1 has type 'tri'"), std::string::npos) << e;
    for (const char* t : {"pt 1", "line 1 2", "quad 1 2 3 4"}) {
        e = ucd_error(std::string("4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 1 ") + t + "\n");
        EXPECT_NE(e.find("bad.inp:6: cell 5 has type"), std::string::npos) << e;
    }
    e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet2 1 2 3 4\n");
    EXPECT_NE(e.find("bad.inp:6:"), std::string::npos) << e;
    EXPECT_NE(e.find("'tet2'"), std::string::npos) << e;
}

TEST(LoaderUcdErrors, NonFiniteCoordinatesAndData) {
    std::string e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 NaN 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n");
    EXPECT_NE(e.find("bad.inp:3: node 2 y is not finite"), std::string::npos) << e;
    // A non-finite value in the selected scalar names it and the first vertex.
    e = ucd_error("4 1 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n1 1\ns,\n1 1\n2 2\n3 inf\n4 4\n");
    EXPECT_NE(e.find("bad.inp: the selected scalar 's' is not finite at vertex 2"), std::string::npos) << e;
    e = ucd_error("4 1 0 1 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n1 1\nc,\n1 -inf\n");
    EXPECT_NE(e.find("the selected scalar 'c' is not finite"), std::string::npos) << e;
}

TEST(LoaderUcd, NonFiniteDataOutsideTheSelectedScalarLoads) {
    // Two node components; the NaN is in the one not selected.
    const std::string text = "4 1 2 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n"
                             "2 1 1\ngood,\nbad,\n1 1 1\n2 2 nan\n3 3 3\n4 4 4\n";
    auto m = parse_ucd("two.inp", text);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->scalars[m->active_scalar].name, "good");
    MeshLoadOptions o;
    o.scalar = "bad";
    auto bad = parse_ucd("two.inp", text, o);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("the selected scalar 'bad' is not finite at vertex 1"), std::string::npos)
        << bad.error().message;
    // "drop" reaches UCD files too: the one tet touches the NaN vertex.
    o.non_finite = MeshLoadOptions::NonFinite::Drop;
    auto dropped = parse_ucd("two.inp", text, o);
    ASSERT_FALSE(dropped.ok());
    EXPECT_NE(dropped.error().message.find("none is left to render"), std::string::npos) << dropped.error().message;
}

TEST(LoaderUcdErrors, HeaderCountsLargerThanTheFile) {
    std::string e = ucd_error("400000000 1 0 0 0\n1 0 0 0\n");
    EXPECT_NE(e.find("bad.inp:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("400000000"), std::string::npos) << e;
    e = ucd_error("4 1 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n1 1000000000\ns,\n1 1\n");
    EXPECT_NE(e.find("bad.inp:7:"), std::string::npos) << e;
    e = ucd_error("4 1 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n999999999 1\n");
    EXPECT_NE(e.find("bad.inp:7:"), std::string::npos) << e;
    e = ucd_error("4 1 0 0\n");
    EXPECT_NE(e.find("bad.inp:"), std::string::npos) << e;
}

TEST(LoaderUcdErrors, ZeroCellsBinaryAndGarbage) {
    std::string e = ucd_error("1 0 0 0 0\n1 0 0 0\n");
    EXPECT_NE(e.find("bad.inp"), std::string::npos) << e;
    EXPECT_NE(e.find("zero tetrahedra"), std::string::npos) << e;
    e = ucd_error(std::string("\x07\x00\x00\x00", 4));
    EXPECT_NE(e.find("bad.inp: is a binary AVS UCD file (4 bytes, starting with the byte 0x07"), std::string::npos) << e;
    EXPECT_NE(e.find("only ASCII UCD is read"), std::string::npos) << e;
    e = ucd_error("# header\nnodes cells\n");
    EXPECT_NE(e.find("bad.inp:2: expected an integer for the node count, got 'nodes'"), std::string::npos) << e;
    e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 0 0 9\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n");
    EXPECT_NE(e.find("bad.inp:3: unexpected extra value '9' after node 2"), std::string::npos) << e;
    e = ucd_error("4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4 4\n");
    EXPECT_NE(e.find("bad.inp:6: unexpected extra value '4' after cell 1"), std::string::npos) << e;
}
