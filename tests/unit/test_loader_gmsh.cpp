// gmsh .msh 4.1 ASCII loader (parse_gmsh): hand-written files with every
// supported volume element, data sections, skipped sections, quadratic
// tets, and bad input whose errors must name the file and the line.
#include "LoaderTestSupport.hpp"

#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

using namespace ptvk;
using namespace ptvk::test;

namespace {

Result<TetMesh> load(const std::string& rel, const MeshLoadOptions& opts = {}) {
    return load_with(parse_gmsh, test_data_path(rel), opts);
}

std::string msh_error(const std::string& text, const MeshLoadOptions& opts = {}) {
    return parse_error(parse_gmsh, "bad.msh", text, opts);
}

// A valid one-tet file, line by line (line 1 = "$MeshFormat"); bad
// variants replace one piece.
const std::string kHead = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
const std::string kNodes = "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n";
const std::string kElements = "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n";

std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
}

}  // namespace

TEST(LoaderGmsh, MinimalTet) {
    auto m = parse_gmsh("one.msh", kHead + kNodes + kElements);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->vertex_count(), 4u);
    ASSERT_EQ(m->tet_count(), 1u);
    EXPECT_EQ(m->tets[0], (Tet{0, 1, 2, 3}));
    EXPECT_TRUE(m->scalars.empty());
}

TEST(LoaderGmsh, MixedCellsSkipBoundaryElementsAndFillTheVolume) {
    auto m = load("gmsh/mixed_cells.msh");
    ASSERT_TRUE(m.ok()) << m.error().message;
    // The triangles and the point element are skipped. A wrong corner order
    // for any cell type gives overlapping or flat tets and another total.
    expect_mixed_cells_split(*m);
    // Parametric coordinates were skipped, not read as the next node.
    EXPECT_EQ(m->positions[9], glm::dvec3(2, 0, 1));
    EXPECT_EQ(m->positions[11], glm::dvec3(1.3, 0.3, 2));
}

TEST(LoaderGmsh, LinearCellsKeepTheirOrientationLikeVtk) {
    // gmsh's hex, prism and pyramid use VTK's corner order: a right-handed
    // reference cell must give only positive tets.
    const std::string nodes =
        "$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n$EndNodes\n";
    struct Case {
        const char* elements;
        double volume;
    };
    const Case cases[] = {
        {"$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n$EndElements\n", 1.0},
        {"$Elements\n1 1 1 1\n3 1 6 1\n1 1 2 4 5 6 8\n$EndElements\n", 0.5},
        {"$Elements\n1 1 1 1\n3 1 7 1\n1 1 2 3 4 7\n$EndElements\n", 1.0 / 3.0},
    };
    for (const auto& c : cases) {
        auto m = parse_gmsh("cell.msh", kHead + nodes + c.elements);
        ASSERT_TRUE(m.ok()) << m.error().message;
        double sum = 0;
        for (const auto& t : m->tets) {
            const double v = signed_volume(m->positions[t[0]], m->positions[t[1]], m->positions[t[2]], m->positions[t[3]]);
            EXPECT_GT(v, 0) << c.elements;
            sum += v;
        }
        EXPECT_NEAR(sum, c.volume, 1e-12) << c.elements;
    }
}

TEST(LoaderGmsh, NodeAndElementDataBecomePointScalars) {
    auto m = load("gmsh/mixed_cells.msh");
    ASSERT_TRUE(m.ok()) << m.error().message;
    // The 3-component "velocity" is skipped without error.
    std::vector<std::string> names;
    for (const auto& f : m->scalars) names.push_back(f.name);
    EXPECT_EQ(names, (std::vector<std::string>{"temperature", "pressure"}));
    const auto* t = field(*m, "temperature");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->values[vertex_at(*m, {2, 0, 0})], 9.0);      // tag 101
    EXPECT_EQ(t->values[vertex_at(*m, {1.3, 0.3, 2})], 12.0);  // tag 300
    const auto* p = field(*m, "pressure");
    ASSERT_NE(p, nullptr);
    expect_mixed_cells_pressure(*m, *p);
    // Triangle 20 carries 100, which must not leak into the volume field.
    for (double v : p->values) EXPECT_LE(v, 11.0);

    MeshLoadOptions opts;
    opts.scalar = "pressure";
    auto sel = load("gmsh/mixed_cells.msh", opts);
    ASSERT_TRUE(sel.ok()) << sel.error().message;
    EXPECT_EQ(sel->scalars[sel->active_scalar].name, "pressure");
    opts.scalar = "velocity";
    auto missing = load("gmsh/mixed_cells.msh", opts);
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("mixed_cells.msh"), std::string::npos);
    EXPECT_NE(missing.error().message.find("'temperature'"), std::string::npos) << missing.error().message;
}

TEST(LoaderGmsh, PartialElementDataAveragesOnlyCoveredCells) {
    // Two tets sharing face (1, 2, 3); only element 1 has data: the shared
    // vertices take its value rather than being pulled towards 0.
    const std::string nodes = "$Nodes\n1 5 1 5\n3 1 0 5\n1\n2\n3\n4\n5\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n$EndNodes\n";
    const std::string elements = "$Elements\n1 2 1 2\n3 1 4 2\n1 1 2 3 4\n2 5 2 3 4\n$EndElements\n";
    const std::string data = "$ElementData\n1\n\"e\"\n0\n3\n0\n1\n1\n1 6.5\n$EndElementData\n";
    auto m = parse_gmsh("p.msh", kHead + nodes + elements + data);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->scalar(), (std::vector<double>{6.5, 6.5, 6.5, 6.5, 0.0}));
}

TEST(LoaderGmsh, RepeatedNodeDataSectionsMerge) {
    const std::string d1 = "$NodeData\n1\n\"t\"\n1\n0.0\n3\n0\n1\n2\n1 1\n2 2\n$EndNodeData\n";
    const std::string d2 = "$NodeData\n1\n\"t\"\n1\n1.0\n4\n1\n1\n2\n0\n2 20\n3 30\n$EndNodeData\n";
    auto m = parse_gmsh("d.msh", kHead + kNodes + kElements + d1 + d2);
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_EQ(m->scalars.size(), 1u);
    EXPECT_EQ(m->scalar(), (std::vector<double>{1, 20, 30, 0}));
}

TEST(LoaderGmsh, QuadraticTetKeepsCornersOrSubdividesIntoEight) {
    auto corners = load("gmsh/tet10.msh");
    ASSERT_TRUE(corners.ok()) << corners.error().message;
    EXPECT_EQ(corners->vertex_count(), 10u);
    ASSERT_EQ(corners->tet_count(), 1u);
    EXPECT_EQ(corners->tets[0], (Tet{0, 1, 2, 3}));
    EXPECT_EQ(corners->scalar()[0], 42.0);

    MeshLoadOptions opts;
    opts.higher_order = HigherOrder::Subdivide;
    auto fine = load("gmsh/tet10.msh", opts);
    ASSERT_TRUE(fine.ok()) << fine.error().message;
    ASSERT_EQ(fine->tet_count(), 8u);
    const auto& p = fine->positions;
    const double parent = signed_volume(p[0], p[1], p[2], p[3]);
    ASSERT_GT(parent, 0);
    // Red refinement: eight children of equal volume and the parent's
    // orientation. Reading gmsh's nodes 8/9 (edges 2-3, 1-3) in VTK's order
    // would overlap children and break this.
    for (const auto& t : fine->tets) {
        EXPECT_NEAR(signed_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]), parent / 8, 1e-12);
    }
    for (double v : fine->scalar()) EXPECT_DOUBLE_EQ(v, 42.0);
}

TEST(LoaderGmsh, SkipsUnknownSectionsAndUnknownLowerDimensionalTypes) {
    const std::string extra = "$Periodic\n0\n$EndPeriodic\n$Comments\nanything $Nodes here\n$EndComments\n";
    // Type 99 is unknown to us but lives in a 2D block: skipped by lines.
    const std::string elements = "$Elements\n2 3 1 3\n2 1 99 2\n2 1 2 3 4 5\n3 1 2 3\n3 1 4 1\n1 1 2 3 4\n$EndElements\n";
    auto m = parse_gmsh("s.msh", kHead + extra + kNodes + elements);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->tet_count(), 1u);
}

TEST(LoaderGmshErrors, FormatHeader) {
    std::string e = msh_error("$MeshFormat\n4.1 1 8\n$EndMeshFormat\n");
    EXPECT_NE(e.find("bad.msh:2: binary .msh not supported"), std::string::npos) << e;
    e = msh_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n" + kNodes + kElements);
    EXPECT_NE(e.find("bad.msh:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("'2.2'"), std::string::npos) << e;
    e = msh_error("solid cube\n");
    EXPECT_NE(e.find("bad.msh:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("$MeshFormat"), std::string::npos) << e;
    e = msh_error("");
    EXPECT_NE(e.find("bad.msh:1:"), std::string::npos) << e;
    e = msh_error(kHead);
    EXPECT_NE(e.find("bad.msh: no $Nodes section"), std::string::npos) << e;
    e = msh_error(kHead + kNodes);
    EXPECT_NE(e.find("bad.msh: no $Elements section"), std::string::npos) << e;
}

TEST(LoaderGmshErrors, TruncatedFilesAndMissingEndMarkers) {
    const std::string good = kHead + kNodes + kElements;
    std::size_t pos = 0;
    int cuts = 0;
    while ((pos = good.find('\n', pos + 1)) != std::string::npos && pos + 1 < good.size()) {
        auto r = parse_gmsh("bad.msh", good.substr(0, pos + 1));
        EXPECT_FALSE(r.ok()) << "cut at " << pos;
        if (!r.ok()) {
            EXPECT_NE(r.error().message.find("bad.msh"), std::string::npos);
        }
        ++cuts;
    }
    EXPECT_GE(cuts, 15);
    std::string e = msh_error(replace(good, "$EndNodes\n", "$Elements\n"));
    EXPECT_NE(e.find("bad.msh:15: expected $EndNodes, got '$Elements'"), std::string::npos) << e;
    e = msh_error(kHead + "$Foo\n1 2 3\n" + kNodes + kElements);
    EXPECT_NE(e.find("bad.msh:4: section $Foo has no $EndFoo"), std::string::npos) << e;
    e = msh_error(kHead + "$EndFoo\n" + kNodes + kElements);
    EXPECT_NE(e.find("bad.msh:4:"), std::string::npos) << e;
}

TEST(LoaderGmshErrors, BadNodesAndElements) {
    const std::string good = kHead + kNodes + kElements;
    // Unknown node tag in an element (line 19).
    std::string e = msh_error(replace(good, "1 1 2 3 4\n$EndElements", "1 1 2 3 9\n$EndElements"));
    EXPECT_NE(e.find("bad.msh:19: element 1 node 3 refers to unknown node tag 9"), std::string::npos) << e;
    e = msh_error(replace(good, "1 1 2 3 4\n$EndElements", "1 1 2 -3 4\n$EndElements"));
    EXPECT_NE(e.find("bad.msh:19:"), std::string::npos) << e;
    // Duplicate node tag (line 10).
    e = msh_error(replace(good, "1\n2\n3\n4\n", "1\n2\n3\n3\n"));
    EXPECT_NE(e.find("bad.msh:10: node tag 3 appears twice"), std::string::npos) << e;
    // Non-finite coordinate (line 12).
    e = msh_error(replace(good, "1 0 0\n0 1 0", "1 nan 0\n0 1 0"));
    EXPECT_NE(e.find("bad.msh:12: node 1 y is not finite"), std::string::npos) << e;
    // Unsupported 3D type (a number gmsh does not define) in a 3D block.
    e = msh_error(replace(good, "3 1 4 1\n", "3 1 1000 1\n"));
    EXPECT_NE(e.find("bad.msh:18: element block 0 has unsupported 3D element type 1000"), std::string::npos) << e;
    // Blocks holding more nodes / elements than the header declares.
    e = msh_error(replace(good, "3 1 0 4\n", "3 1 0 5\n"));
    EXPECT_NE(e.find("bad.msh:6:"), std::string::npos) << e;
    e = msh_error(replace(good, "1 1 1 1\n3 1 4 1", "1 2 1 1\n3 1 4 1"));
    EXPECT_NE(e.find("declares 2 elements, but its blocks hold 1"), std::string::npos) << e;
    // Only boundary elements: no tets.
    e = msh_error(replace(good, "3 1 4 1\n1 1 2 3 4\n", "2 1 2 1\n1 1 2 3\n"));
    EXPECT_NE(e.find("zero tetrahedra"), std::string::npos) << e;
    // Bad parametric flag and entity dimension.
    e = msh_error(replace(good, "3 1 0 4\n", "3 1 2 4\n"));
    EXPECT_NE(e.find("bad.msh:6:"), std::string::npos) << e;
    e = msh_error(replace(good, "3 1 0 4\n", "7 1 0 4\n"));
    EXPECT_NE(e.find("bad.msh:6:"), std::string::npos) << e;
    // $Elements before $Nodes.
    e = msh_error(kHead + kElements + kNodes);
    EXPECT_NE(e.find("bad.msh:4: $Elements before $Nodes"), std::string::npos) << e;
}

TEST(LoaderGmshErrors, HeaderCountsLargerThanTheFile) {
    const std::string good = kHead + kNodes + kElements;
    std::string e = msh_error(replace(good, "1 4 1 4\n", "1 4000000000 1 4\n"));
    EXPECT_NE(e.find("bad.msh:5:"), std::string::npos) << e;
    e = msh_error(replace(good, "1 1 1 1\n3 1 4 1", "1 1 1 1\n3 1 4 100000000"));
    EXPECT_NE(e.find("bad.msh:18:"), std::string::npos) << e;
    e = msh_error(replace(good, "1 1 1 1\n3 1 4 1", "1 99999999999 1 1\n3 1 4 1"));
    EXPECT_NE(e.find("bad.msh:17:"), std::string::npos) << e;
    e = msh_error(kHead + "$Entities\n100000000 0 0 0\n$EndEntities\n" + kNodes + kElements);
    EXPECT_NE(e.find("bad.msh:5:"), std::string::npos) << e;
    const std::string data = "$NodeData\n1\n\"t\"\n1\n0.0\n3\n0\n1\n999999999\n1 1\n$EndNodeData\n";
    e = msh_error(good + data);
    EXPECT_NE(e.find("bad.msh:29:"), std::string::npos) << e;
}

TEST(LoaderGmshErrors, BadDataSections) {
    const std::string good = kHead + kNodes + kElements;
    // Lines 21.. are the data section.
    std::string e = msh_error(good + "$NodeData\n1\n\"t\"\n1\n0.0\n3\n0\n1\n1\n7 1\n$EndNodeData\n");
    EXPECT_NE(e.find("bad.msh:30: node data for unknown node tag 7"), std::string::npos) << e;
    // A non-finite value in the selected scalar (the only one) is refused
    // after reading, naming the array and the vertex.
    e = msh_error(good + "$NodeData\n1\n\"t\"\n1\n0.0\n3\n0\n1\n1\n1 inf\n$EndNodeData\n");
    EXPECT_NE(e.find("bad.msh: the selected scalar 't' is not finite at vertex 0"), std::string::npos) << e;
    e = msh_error(good + "$NodeData\n1\n\"t\"\n1\n0.0\n2\n0\n1\n1 1\n$EndNodeData\n");
    EXPECT_NE(e.find("at least 3 are needed"), std::string::npos) << e;
    e = msh_error(kHead + "$NodeData\n0\n0\n3\n0\n1\n0\n$EndNodeData\n" + kNodes + kElements);
    EXPECT_NE(e.find("bad.msh:4: $NodeData before $Nodes"), std::string::npos) << e;
    e = msh_error(good + "$ElementData\n1\n\"t\"\n1\n0.0\n3\n0\n1\n2\n1 1.000\n");
    EXPECT_NE(e.find("bad.msh:31: unexpected end of file"), std::string::npos) << e;
    // An unclosed skipped vector section.
    e = msh_error(good + "$NodeData\n1\n\"v\"\n1\n0.0\n3\n0\n3\n1\n1 1 2 3\n");
    EXPECT_NE(e.find("has no $EndNodeData"), std::string::npos) << e;
}

TEST(LoaderGmshErrors, ManyTinyDistinctFieldsCannotAllocateWithoutBound) {
    // 2000 nodes, then data sections that each name a new field but list
    // a single value: each would cost 2000 doubles. A few are fine; hundreds
    // exceed the budget proportional to the file size.
    std::string nodes = "$Nodes\n1 2000 1 2000\n3 1 0 2000\n";
    for (int i = 1; i <= 2000; ++i) nodes += std::to_string(i) + "\n";
    for (int i = 0; i < 2000; ++i) nodes += std::to_string(i % 7) + " " + std::to_string(i / 7) + " 0\n";
    nodes += "$EndNodes\n";
    auto sections = [](int n) {
        std::string s;
        for (int i = 0; i < n; ++i)
            s += "$NodeData\n1\n\"f" + std::to_string(i) + "\"\n0\n3\n0\n1\n1\n1 1\n$EndNodeData\n";
        return s;
    };
    const std::string base = kHead + nodes + kElements;
    auto few = parse_gmsh("few.msh", base + sections(10));
    ASSERT_TRUE(few.ok()) << few.error().message;
    EXPECT_EQ(few->scalars.size(), 10u);
    const std::string e = msh_error(base + sections(5000));
    EXPECT_NE(e.find("too many distinct data fields"), std::string::npos) << e;
    EXPECT_NE(e.find("bad.msh:"), std::string::npos) << e;
}

TEST(LoaderGmsh, NonFiniteValuesInAnUnselectedFieldDoNotStopLoading) {
    // Two node fields; "bad" has an Inf, "t" (selected) is clean.
    const std::string data = "$NodeData\n1\n\"t\"\n1\n0.0\n3\n0\n1\n4\n1 1\n2 2\n3 3\n4 4\n$EndNodeData\n"
                             "$NodeData\n1\n\"bad\"\n1\n0.0\n3\n0\n1\n4\n1 1\n2 inf\n3 3\n4 4\n$EndNodeData\n";
    MeshLoadOptions opts;
    opts.scalar = "t";
    auto m = parse_gmsh("ok.msh", kHead + kNodes + kElements + data, opts);
    ASSERT_TRUE(m.ok()) << error_of(m);
    ASSERT_EQ(m->scalars.size(), 2u);
    EXPECT_EQ(non_finite_count(m->scalars[1]), 1u);
    opts.scalar = "bad";
    EXPECT_NE(msh_error(kHead + kNodes + kElements + data, opts).find("bad.msh: the selected scalar 'bad' is not finite at vertex 1"),
              std::string::npos);
}

TEST(LoaderGmsh, ThirdOrderTetKeepsItsCornersAndRefusesSubdivision) {
    // tet20 (type 29): 4 corners first, then 16 more nodes (placed at the
    // centroid here; corners mode never reads them).
    std::string nodes = "$Nodes\n1 20 1 20\n3 1 0 20\n";
    for (int i = 1; i <= 20; ++i) nodes += std::to_string(i) + "\n";
    nodes += "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    for (int i = 4; i < 20; ++i) nodes += "0.25 0.25 0.25\n";
    nodes += "$EndNodes\n";
    std::string elements = "$Elements\n1 1 1 1\n3 1 29 1\n1";
    for (int i = 1; i <= 20; ++i) elements += " " + std::to_string(i);
    elements += "\n$EndElements\n";
    auto m = parse_gmsh("t.msh", kHead + nodes + elements);
    ASSERT_TRUE(m.ok()) << error_of(m);
    ASSERT_EQ(m->tet_count(), 1u);
    EXPECT_EQ(m->tets[0], (Tet{0, 1, 2, 3}));
    MeshLoadOptions sub;
    sub.higher_order = HigherOrder::Subdivide;
    const std::string e = msh_error(kHead + nodes + elements, sub);
    EXPECT_NE(e.find("bad.msh:50: element block 0 has element type 29 of order 3 or more"), std::string::npos) << e;
}
