// .vtu polyhedra (VTK type 42): the "faces" / "faceoffsets" arrays of
// <Cells>, split around the centroid like legacy polyhedra, and bad input.
#include "LoaderTestSupport.hpp"

#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace ptvk;
using namespace ptvk::test;

namespace {

std::string polyhedron_file() { return bytes_of(test_data_path("vtu/polyhedron.vtu")); }

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

}  // namespace

TEST(VtuPolyhedra, CubePolyhedronBesideATetSplitsAroundItsCentroid) {
    auto m = load_with(parse_vtu, test_data_path("vtu/polyhedron.vtu"));
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->tet_count(), 12u + 1u);
    EXPECT_EQ(m->vertex_count(), 9u + 1u);
    EXPECT_EQ(m->positions[9], glm::dvec3(0.5, 0.5, 0.5));
    EXPECT_DOUBLE_EQ(field(*m, "h")->values[9], 0.5);  // centroid: the mean of the cube's vertices
    EXPECT_NEAR(total_abs_volume(*m), 1.0 + 1.0 / 6.0, 1e-9);
    EXPECT_DOUBLE_EQ(field(*m, "p")->values[0], 3.0);  // cell data on a cube-only vertex
    EXPECT_DOUBLE_EQ(field(*m, "p")->values[8], 7.0);  // the tet's own vertex
    for (const auto& t : m->tets)
        EXPECT_GT(std::abs(signed_volume(m->positions[t[0]], m->positions[t[1]], m->positions[t[2]], m->positions[t[3]])),
                  1e-6);
}

TEST(VtuPolyhedra, BadFaceArraysNameTheLineAndCell) {
    const std::string good = polyhedron_file();
    const std::string no_faces = replaced(good, "Name=\"faces\"", "Name=\"facez\"");
    EXPECT_HAS(error_of(parse_vtu("mem.vtu", no_faces)),
               "mem.vtu:19: <Cells> holds polyhedra (VTK type 42) but no DataArray named 'faces'");
    const std::string empty_faces =
        replaced(replaced(good, ">31 -1<", ">-1 -1<"), ">6  4 0 3 2 1  4 4 5 6 7  4 0 1 5 4  4 1 2 6 5  4 2 3 7 6  4 3 0 4 7<", "><");
    EXPECT_HAS(error_of(parse_vtu("mem.vtu", empty_faces)),
               "mem.vtu:24: cell 0 (polyhedron, VTK type 42) has faceoffsets -1, so no faces");
    // The arrays' own counts: the reader's exact-count checks.
    EXPECT_HAS(error_of(parse_vtu("mem.vtu", replaced(good, ">31 -1<", ">31<"))), "mem.vtu:24: faceoffsets: 2 values");
    EXPECT_HAS(error_of(parse_vtu("mem.vtu", replaced(good, ">31 -1<", ">30 -1<"))),
               "mem.vtu:23: faces: more than the 30 values expected");
    // A face stream whose face count disagrees with its length.
    EXPECT_HAS(error_of(parse_vtu("mem.vtu", replaced(good, ">6  4 0 3 2 1", ">5  4 0 3 2 1"))),
               "mem.vtu:20: cell 0 (polyhedron, VTK type 42): its 5 faces use 26 of the 31 integers");
    EXPECT_HAS(error_of(parse_vtu("mem.vtu", replaced(good, "4 3 0 4 7<", "4 3 0 4 70<"))),
               "face 5 point 3 is 70, but there are only 9 points");
    // Far more faces than the file holds: refused before allocating.
    EXPECT_HAS(error_of(parse_vtu("mem.vtu", replaced(good, ">31 -1<", ">3100000000000 -1<"))),
               "faces: 3100000000000 values expected");
}
