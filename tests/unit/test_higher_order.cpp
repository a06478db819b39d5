// Quadratic cells (VTK legacy and gmsh): "corners" keeps the linear cell,
// "subdivide" cuts the cell at its nodes. A quadratic field q(x) sampled at
// the nodes of an affinely mapped cell is reproduced far better by the
// subdivided cell's piecewise-linear interpolant than by the corners'; the
// derived face and body nodes hold q exactly (serendipity reproduces
// complete quadratics); the sub-tets tile the cell exactly (volume and
// unpaired faces). A node table off by one node fails all three.
#include "LoaderTestSupport.hpp"

#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <glm/mat3x3.hpp>

#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <vector>

using namespace ptvk;
using namespace ptvk::test;

namespace {

using V = glm::dvec3;

// Affine map from reference to physical coordinates (sheared, stretched).
V to_physical(V r) { return {r.x + 0.2 * r.y + 0.3, r.y + 0.1 * r.z - 0.2, 1.5 * r.z + 0.1 * r.x}; }
double det_of_map() { return glm::determinant(glm::dmat3(1, 0, 0.1, 0.2, 1, 0, 0, 0.1, 1.5)); }

double q(V x) { return x.x * x.x + 2 * x.y * x.y - x.z * x.z + x.x * x.y + 3 * x.y * x.z - x.x + 0.5; }

V mid(std::initializer_list<V> ps) {
    V s(0.0);
    for (const V& p : ps) s += p;
    return s / double(ps.size());
}

// Reference nodes in VTK order, written out from the node lists of
// vtkCellType.h's cell classes.
std::vector<V> hex_nodes(int count) {
    const V c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    std::vector<V> n(c, c + 8);
    const int e[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (auto& ed : e) n.push_back(mid({c[ed[0]], c[ed[1]]}));
    const V faces[6] = {{0, .5, .5}, {1, .5, .5}, {.5, 0, .5}, {.5, 1, .5}, {.5, .5, 0}, {.5, .5, 1}};
    for (const V& f : faces) n.push_back(f);
    n.push_back({.5, .5, .5});
    n.resize(static_cast<std::size_t>(count));
    return n;
}

std::vector<V> wedge_nodes(int count) {
    const V c[6] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
    std::vector<V> n(c, c + 6);
    const int e[9][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}};
    for (auto& ed : e) n.push_back(mid({c[ed[0]], c[ed[1]]}));
    const int f[3][4] = {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
    for (auto& fa : f) n.push_back(mid({c[fa[0]], c[fa[1]], c[fa[2]], c[fa[3]]}));
    n.resize(static_cast<std::size_t>(count));
    return n;
}

std::vector<V> pyramid_nodes() {
    const V c[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {.5, .5, 1}};
    std::vector<V> n(c, c + 5);
    const int e[8][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}};
    for (auto& ed : e) n.push_back(mid({c[ed[0]], c[ed[1]]}));
    return n;
}

std::vector<V> tet_nodes() {
    const V c[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    std::vector<V> n(c, c + 4);
    const int e[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    for (auto& ed : e) n.push_back(mid({c[ed[0]], c[ed[1]]}));
    return n;
}

// One cell of `type` with physical nodes and the point field q, as ASCII
// legacy VTK.
std::string one_cell_vtk(int type, const std::vector<V>& ref) {
    std::string s = "# vtk DataFile Version 4.2\none quadratic cell\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " +
                    std::to_string(ref.size()) + " double\n";
    char buf[128];
    for (const V& r : ref) {
        const V p = to_physical(r);
        std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
        s += buf;
    }
    s += "CELLS 1 " + std::to_string(ref.size() + 1) + "\n" + std::to_string(ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) s += " " + std::to_string(i);
    s += "\nCELL_TYPES 1\n" + std::to_string(type) + "\nPOINT_DATA " + std::to_string(ref.size()) +
         "\nSCALARS q double\nLOOKUP_TABLE default\n";
    for (const V& r : ref) {
        std::snprintf(buf, sizeof buf, "%.17g\n", q(to_physical(r)));
        s += buf;
    }
    return s;
}

// The piecewise-linear interpolant of the selected scalar at p, or nothing
// if no tet contains p.
std::optional<double> interpolate(const TetMesh& m, V p) {
    for (const auto& t : m.tets) {
        const V a = m.positions[t[0]];
        const glm::dmat3 M(m.positions[t[1]] - a, m.positions[t[2]] - a, m.positions[t[3]] - a);
        if (std::abs(glm::determinant(M)) < 1e-15) continue;
        const V l = glm::inverse(M) * (p - a);
        const double l0 = 1 - l.x - l.y - l.z;
        if (l.x < -1e-9 || l.y < -1e-9 || l.z < -1e-9 || l0 < -1e-9) continue;
        const auto& s = m.scalar();
        return l0 * s[t[0]] + l.x * s[t[1]] + l.y * s[t[2]] + l.z * s[t[3]];
    }
    return std::nullopt;
}

// Largest |interpolant - q| over points spread through the reference cell
// (`inside` tests reference coordinates).
template <class Inside>
double max_error(const TetMesh& m, Inside inside) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.02, 0.98);
    double worst = 0;
    int tested = 0;
    while (tested < 300) {
        const V r(u(rng), u(rng), u(rng));
        if (!inside(r)) continue;
        const V p = to_physical(r);
        const auto v = interpolate(m, p);
        EXPECT_TRUE(v.has_value()) << "no tet holds " << p.x << " " << p.y << " " << p.z;
        if (!v) return 1e9;
        worst = std::max(worst, std::abs(*v - q(p)));
        ++tested;
    }
    return worst;
}

struct Case {
    const char* name;
    int type;
    std::vector<V> nodes;
    double ref_volume;
    bool (*inside)(V);
};

bool in_hex(V) { return true; }
bool in_wedge(V r) { return r.x + r.y < 0.98; }
bool in_pyramid(V r) {
    const double h = 1 - r.z;  // the square at height z is [z/2, 1 - z/2]^2
    return r.z < 0.97 && std::abs(r.x - 0.5) < 0.5 * h - 0.01 && std::abs(r.y - 0.5) < 0.5 * h - 0.01;
}
bool in_tet(V r) { return r.x + r.y + r.z < 0.98; }

std::vector<Case> cases() {
    return {{"quadratic hexahedron 25", 25, hex_nodes(20), 1.0, in_hex},
            {"triquadratic hexahedron 29", 29, hex_nodes(27), 1.0, in_hex},
            {"biquadratic quadratic hexahedron 33", 33, hex_nodes(24), 1.0, in_hex},
            {"quadratic wedge 26", 26, wedge_nodes(15), 0.5, in_wedge},
            {"biquadratic quadratic wedge 32", 32, wedge_nodes(18), 0.5, in_wedge},
            {"quadratic pyramid 27", 27, pyramid_nodes(), 1.0 / 3.0, in_pyramid},
            {"quadratic tetra 24", 24, tet_nodes(), 1.0 / 6.0, in_tet},
            {"Lagrange tetrahedron 71 (order 2)", 71, tet_nodes(), 1.0 / 6.0, in_tet},
            {"Lagrange hexahedron 72 (order 2)", 72, hex_nodes(27), 1.0, in_hex},
            {"Lagrange wedge 73 (order 2)", 73, wedge_nodes(18), 0.5, in_wedge}};
}

void expect_tiles_cell(const TetMesh& m, double volume) {
    EXPECT_NEAR(total_abs_volume(m), volume * det_of_map(), 1e-9);
    for (const auto& t : m.tets)
        EXPECT_GT(std::abs(signed_volume(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]])),
                  1e-6);
}

}  // namespace

TEST(HigherOrderCells, SubdividedQuadraticCellsMatchAQuadraticFieldFarBetterThanCorners) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const std::string text = one_cell_vtk(c.type, c.nodes);
        MeshLoadOptions corners, sub;
        sub.higher_order = HigherOrder::Subdivide;
        auto mc = parse_vtk_legacy("mem.vtk", text, corners);
        auto ms = parse_vtk_legacy("mem.vtk", text, sub);
        ASSERT_TRUE(mc.ok()) << error_of(mc);
        ASSERT_TRUE(ms.ok()) << error_of(ms);
        expect_tiles_cell(*ms, c.ref_volume);
        // Corners: a linear cell on the corner nodes only.
        EXPECT_LE(mc->tet_count(), 6u);
        const double e_corners = max_error(*mc, c.inside), e_sub = max_error(*ms, c.inside);
        EXPECT_GT(e_corners, 0.05);
        // Halving the cell size quarters a linear interpolant's error on a
        // quadratic; allow for the different tet shapes.
        EXPECT_LT(e_sub, 0.4 * e_corners) << "corners " << e_corners << ", subdivided " << e_sub;
        std::printf("%-40s max |interpolant - q|: corners %.4f, subdivided %.4f\n", c.name, e_corners, e_sub);
    }
}

TEST(HigherOrderCells, DerivedFaceAndBodyNodesHoldTheQuadraticFieldExactly) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        MeshLoadOptions sub;
        sub.higher_order = HigherOrder::Subdivide;
        auto m = parse_vtk_legacy("mem.vtk", one_cell_vtk(c.type, c.nodes), sub);
        ASSERT_TRUE(m.ok()) << error_of(m);
        // 20-node hex: 6 faces + body; 24-node: 2 + body; 15-node wedge: 3
        // faces; 13-node pyramid: the base centre.
        const std::size_t expected_new = c.type == 25 ? 7 : c.type == 33 ? 3 : c.type == 26 ? 3 : c.type == 27 ? 1 : 0;
        ASSERT_EQ(m->vertex_count(), c.nodes.size() + expected_new);
        for (std::size_t i = c.nodes.size(); i < m->vertex_count(); ++i)
            EXPECT_NEAR(m->scalar()[i], q(m->positions[i]), 1e-12) << "derived vertex " << i;
    }
}

TEST(HigherOrderCells, TwoQuadraticHexesShareTheirDerivedFaceNodeAndConform) {
    // Two 20-node hexes side by side share the face x = 1 (4 corners, 4
    // edge nodes): one derived centre for it, and no unpaired inner face.
    std::vector<V> a = hex_nodes(20), pts = a;
    std::vector<int> ida(20), idb(20);
    for (int i = 0; i < 20; ++i) ida[static_cast<std::size_t>(i)] = i;
    for (int i = 0; i < 20; ++i) {
        const V p = a[static_cast<std::size_t>(i)] + V(1, 0, 0);
        int found = -1;
        for (int j = 0; j < 20; ++j)
            if (a[static_cast<std::size_t>(j)] == p) found = j;
        if (found < 0) {
            found = static_cast<int>(pts.size());
            pts.push_back(p);
        }
        idb[static_cast<std::size_t>(i)] = found;
    }
    std::string s = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " +
                    std::to_string(pts.size()) + " double\n";
    for (const V& p : pts) s += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    s += "CELLS 2 42\n20";
    for (int i : ida) s += " " + std::to_string(i);
    s += "\n20";
    for (int i : idb) s += " " + std::to_string(i);
    s += "\nCELL_TYPES 2\n25\n25\n";
    MeshLoadOptions sub;
    sub.higher_order = HigherOrder::Subdivide;
    auto m = parse_vtk_legacy("mem.vtk", s, sub);
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->vertex_count(), pts.size() + 13);  // 6 + 6 faces, one shared, + 2 bodies
    EXPECT_NEAR(total_abs_volume(*m), 2.0, 1e-12);
    EXPECT_NEAR(unpaired_face_area(*m), 10.0, 1e-12);  // the 2x1x1 box's surface
}

TEST(HigherOrderCells, GmshSecondOrderVolumesMatchTheirVtkCounterparts) {
    // The same cells written in gmsh's node order (gmsh manual, "Node
    // ordering"): edges and faces listed as gmsh lists them.
    struct G {
        int type;
        int vtk_type;
        std::vector<V> nodes;
    };
    const V h[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    std::vector<V> hex(h, h + 8);
    for (auto e : {std::pair{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 5}, {2, 3}, {2, 6}, {3, 7}, {4, 5}, {4, 7}, {5, 6}, {6, 7}})
        hex.push_back(mid({h[e.first], h[e.second]}));
    std::vector<V> hex27 = hex;
    for (auto f : {std::array{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 3, 7, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}})
        hex27.push_back(mid({h[f[0]], h[f[1]], h[f[2]], h[f[3]]}));
    hex27.push_back({.5, .5, .5});
    const V w[6] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
    std::vector<V> prism(w, w + 6);
    for (auto e : {std::pair{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 4}, {2, 5}, {3, 4}, {3, 5}, {4, 5}})
        prism.push_back(mid({w[e.first], w[e.second]}));
    std::vector<V> prism18 = prism;
    for (auto f : {std::array{0, 1, 4, 3}, {0, 3, 5, 2}, {1, 2, 5, 4}})
        prism18.push_back(mid({w[f[0]], w[f[1]], w[f[2]], w[f[3]]}));
    const V y[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {.5, .5, 1}};
    std::vector<V> pyr(y, y + 5);
    for (auto e : {std::pair{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}})
        pyr.push_back(mid({y[e.first], y[e.second]}));
    std::vector<V> pyr14 = pyr;
    pyr14.push_back({.5, .5, 0});
    const std::vector<G> gs = {{17, 25, hex}, {12, 29, hex27}, {18, 26, prism}, {13, 32, prism18},
                               {19, 27, pyr}, {14, 27, pyr14}};
    for (const G& g : gs) {
        SCOPED_TRACE("gmsh type " + std::to_string(g.type));
        std::string s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 " + std::to_string(g.nodes.size()) + " 1 " +
                        std::to_string(g.nodes.size()) + "\n3 1 0 " + std::to_string(g.nodes.size()) + "\n";
        for (std::size_t i = 0; i < g.nodes.size(); ++i) s += std::to_string(i + 1) + "\n";
        char buf[128];
        for (const V& r : g.nodes) {
            const V p = to_physical(r);
            std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
            s += buf;
        }
        s += "$EndNodes\n$Elements\n1 1 1 1\n3 1 " + std::to_string(g.type) + " 1\n1";
        for (std::size_t i = 0; i < g.nodes.size(); ++i) s += " " + std::to_string(i + 1);
        s += "\n$EndElements\n$NodeData\n1\n\"q\"\n1\n0.0\n3\n0\n1\n" + std::to_string(g.nodes.size()) + "\n";
        for (std::size_t i = 0; i < g.nodes.size(); ++i) {
            std::snprintf(buf, sizeof buf, "%zu %.17g\n", i + 1, q(to_physical(g.nodes[i])));
            s += buf;
        }
        s += "$EndNodeData\n";
        MeshLoadOptions sub;
        sub.higher_order = HigherOrder::Subdivide;
        auto m = parse_gmsh("mem.msh", s, sub);
        ASSERT_TRUE(m.ok()) << error_of(m);
        const double vol = g.vtk_type == 27 ? 1.0 / 3.0 : (g.vtk_type == 26 || g.vtk_type == 32) ? 0.5 : 1.0;
        expect_tiles_cell(*m, vol);
        auto inside = g.vtk_type == 27 ? in_pyramid : (g.vtk_type == 26 || g.vtk_type == 32) ? in_wedge : in_hex;
        auto mc = parse_gmsh("mem.msh", s, {});
        ASSERT_TRUE(mc.ok()) << error_of(mc);
        EXPECT_LT(max_error(*m, inside), 0.4 * max_error(*mc, inside));
        for (std::size_t i = g.nodes.size(); i < m->vertex_count(); ++i)
            EXPECT_NEAR(m->scalar()[i], q(m->positions[i]), 1e-12) << "derived vertex " << i;
    }
}

TEST(HigherOrderCells, LagrangeCellsOfHigherOrderKeepTheirCornersAndRefuseSubdivision) {
    // An order-3 Lagrange hexahedron has 64 points; corners are the first 8.
    std::vector<V> nodes = hex_nodes(8);
    while (nodes.size() < 64) nodes.push_back({0.5, 0.5, 0.5});
    const std::string text = one_cell_vtk(72, nodes);
    auto m = parse_vtk_legacy("mem.vtk", text);
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_NEAR(total_abs_volume(*m), det_of_map(), 1e-9);
    MeshLoadOptions sub;
    sub.higher_order = HigherOrder::Subdivide;
    const std::string e = error_of(parse_vtk_legacy("mem.vtk", text, sub));
    EXPECT_HAS(e, "mem.vtk:70: cell 0 (Lagrange hexahedron, VTK type 72) has order 3");
    EXPECT_HAS(e, "use \"corners\"");
    // 63 points fit no order.
    nodes.pop_back();
    EXPECT_HAS(error_of(parse_vtk_legacy("mem.vtk", one_cell_vtk(72, nodes))), "has 63 points, which is no order's");
}

TEST(HigherOrderCells, WrongPointCountsNameTheCell) {
    std::vector<V> nodes = hex_nodes(19);
    const std::string e = error_of(parse_vtk_legacy("mem.vtk", one_cell_vtk(25, nodes)));
    EXPECT_HAS(e, "mem.vtk:25: cell 0 (quadratic hexahedron, VTK type 25) has 19 points, expected 20");
    // A biquadratic quad is 2D: skipped, so the file has no volume.
    EXPECT_HAS(error_of(parse_vtk_legacy("mem.vtk", one_cell_vtk(28, hex_nodes(9)))), "no 3D cells");
}

TEST(HigherOrderCells, CommittedFilesOfMixedQuadraticCellsFillTheirVolume) {
    // tests/data: a 20-node hex, 15-node wedge and 13-node pyramid (legacy
    // VTK), and the same shapes as gmsh hex20, prism15 and pyramid14.
    MeshLoadOptions sub;
    sub.higher_order = HigherOrder::Subdivide;
    for (const char* rel : {"vtk/quadratic_cells.vtk", "gmsh/second_order.msh"}) {
        SCOPED_TRACE(rel);
        const std::string path = test_data_path(rel);
        const bool vtk = std::string(rel).starts_with("vtk");
        auto corners = vtk ? load_with(parse_vtk_legacy, path) : load_with(parse_gmsh, path);
        auto fine = vtk ? load_with(parse_vtk_legacy, path, sub) : load_with(parse_gmsh, path, sub);
        ASSERT_TRUE(corners.ok()) << error_of(corners);
        ASSERT_TRUE(fine.ok()) << error_of(fine);
        EXPECT_NEAR(total_abs_volume(*corners), 1.0 + 0.5 + 1.0 / 3.0, 1e-12);
        EXPECT_NEAR(total_abs_volume(*fine), 1.0 + 0.5 + 1.0 / 3.0, 1e-12);
        EXPECT_EQ(fine->tet_count(), vtk ? 8 * 6 + 8 * 3 + 6 * 2 + 4 : 8 * 6 + 8 * 3 + 6 * 2 + 4);
        EXPECT_GT(fine->tet_count(), 4 * corners->tet_count());
    }
}

TEST(HigherOrderCells, Order2LagrangeCellsWrittenByVtkSubdivideAlongVtksOwnNodeOrder) {
    // scripts/make_vtk_cells_data.py: VTK 9.1 placed every node at its own
    // parametric coordinates (unit-cube hex, wedge beside it at x in [1,2]),
    // with q = x^2 + y z. A node order that differs from VTK's overlaps the
    // sub-cells: more volume, unpaired inner faces, a worse interpolant.
    const std::string path = test_data_path("vtk/written_by_vtk/lagrange_order2.vtk");
    MeshLoadOptions sub;
    sub.higher_order = HigherOrder::Subdivide;
    auto m = load_with(parse_vtk_legacy, path, sub);
    auto c = load_with(parse_vtk_legacy, path);
    ASSERT_TRUE(m.ok()) << error_of(m);
    ASSERT_TRUE(c.ok()) << error_of(c);
    EXPECT_EQ(m->vertex_count(), 45u);  // complete node sets: nothing to derive
    EXPECT_NEAR(total_abs_volume(*m), 1.5, 1e-6);
    // The cube's surface and the wedge's (they do not share vertex ids).
    EXPECT_NEAR(unpaired_face_area(*m), 6.0 + (1.0 + 2.0 + std::sqrt(2.0)), 1e-5);
    auto err = [](const TetMesh& mesh) {
        double worst = 0;
        for (double x = 0.05; x < 1.0; x += 0.1)
            for (double y = 0.05; y < 1.0; y += 0.1)
                for (double z = 0.05; z < 1.0; z += 0.1) {
                    const auto v = interpolate(mesh, {x, y, z});
                    EXPECT_TRUE(v.has_value());
                    if (v) worst = std::max(worst, std::abs(*v - (x * x + y * z)));
                }
        return worst;
    };
    EXPECT_LT(err(*m), 0.4 * err(*c));
}

TEST(HigherOrderCells, EveryQuadraticVtkCellSubdividesAlongVtksOwnNodeOrder) {
    // scripts/make_vtk_cells_data.py: one cell of each of VTK 24, 25, 26,
    // 27, 29, 32, 33, every node where VTK's GetParametricCoords puts it
    // (cell k shifted by 2k in x), q = x^2 + y z. Against VTK's layout,
    // not this file's: the sub-tets must tile each cell exactly, every face
    // inside a cell must pair up, and derived nodes must hold q exactly.
    const std::string path = test_data_path("vtk/written_by_vtk/quadratic_cells_vtk.vtk");
    MeshLoadOptions sub;
    sub.higher_order = HigherOrder::Subdivide;
    auto m = load_with(parse_vtk_legacy, path, sub);
    ASSERT_TRUE(m.ok()) << error_of(m);
    // tet 1/6, hex 1, wedge 1/2, pyramid (apex over corner 0) 1/3, hex, wedge, hex.
    EXPECT_NEAR(total_abs_volume(*m), 1.0 / 6 + 1 + 0.5 + 1.0 / 3 + 1 + 0.5 + 1, 1e-6);
    const double tet = 1.5 + std::sqrt(3.0) / 2, hex = 6, wedge = 3 + std::sqrt(2.0),
                 pyramid = 2 + std::sqrt(2.0);
    EXPECT_NEAR(unpaired_face_area(*m), tet + hex + wedge + pyramid + hex + wedge + hex, 1e-5);
    // Derived: 25 gets 7, 26 gets 3, 27 gets 1, 33 gets 3.
    EXPECT_EQ(m->vertex_count(), 10u + 20 + 15 + 13 + 27 + 18 + 24 + 7 + 3 + 1 + 3);
    for (std::size_t i = 127; i < m->vertex_count(); ++i) {
        const glm::dvec3 p = m->positions[i];
        EXPECT_NEAR(m->scalar()[i], p.x * p.x + p.y * p.z, 1e-5) << "derived vertex " << i;
    }
}
