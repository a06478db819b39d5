// Exodus II loader (parse_exodus / read_exodus): files written at test time
// through the netCDF C API (ExodusTestWriter.hpp), covering tet, hex,
// wedge and pyramid blocks and their quadratic forms, skipped shell blocks,
// nodal and element variables over time steps, both old and new layouts,
// netCDF-4, and bad files whose errors must name the file and the variable,
// block or element.
#include "ExodusTestWriter.hpp"
#include "LoaderTestSupport.hpp"

#include "mesh/ExodusLoader.hpp"
#include "mesh/MeshLoader.hpp"
#include "scene/Scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace ptvk;
using namespace ptvk::test;

namespace {

// Two tets sharing the face 2-3-4 (1-based), a nodal "temperature" at two
// time steps (step s: node value 10 s + node number) and an element
// "stress" (step s: 100 s + element number).
ExoSpec two_tets() {
    ExoSpec s;
    s.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    s.blocks = {{"TETRA", 4, {1, 2, 3, 4, 2, 3, 4, 5}}};
    s.times = {0.5, 1.5};
    s.nodal = {{"temperature", {{1, 2, 3, 4, 5}, {11, 12, 13, 14, 15}}}};
    s.element = {{"stress", {{{1, 2}, {101, 102}}}}};
    return s;
}

// The mixed-cell layout of tests/data/ucd/mixed_cells.inp (hex, wedge,
// pyramid, tet; see LoaderTestSupport.hpp) as four Exodus blocks, with the
// element variable "pressure" 5, 7, 9, 11 and a shell block in between.
ExoSpec mixed_cells() {
    ExoSpec s;
    s.nodes = {{0, 1, 0}, {0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0},   {1, 0, 1},
               {1, 1, 1}, {0, 1, 1}, {2, 0, 0}, {2, 0, 1}, {0.5, 2, 0.5}, {1.3, 0.3, 2}};
    s.blocks = {{"HEX8", 8, {3, 4, 5, 1, 2, 6, 7, 8}},
                {"SHELL4", 4, {3, 4, 5, 1}},
                {"WEDGE", 6, {4, 9, 5, 6, 10, 7}},
                {"PYRAMID5", 5, {1, 5, 7, 8, 11}},
                {"TET4", 4, {6, 10, 7, 12}}};
    s.times = {0.0};
    s.element = {{"pressure", {{{5}}, {{0}}, {{7}}, {{9}}, {{11}}}}};
    return s;
}

Result<TetMesh> load(const ExoSpec& spec, const MeshLoadOptions& opts = {}) {
    return parse_exodus("t.exo", write_exodus(spec), opts);
}

std::string error_for(const std::string& bytes, const MeshLoadOptions& opts = {}) {
    return error_of(parse_exodus("bad.exo", bytes, opts));
}
std::string error_for(const ExoSpec& spec, const MeshLoadOptions& opts = {}) {
    return error_for(write_exodus(spec), opts);
}

}  // namespace

TEST(LoaderExodus, TetBlockGivesNodesTetsAndTheLastTimeStepByDefault) {
    ExodusSummary sum;
    auto m = read_exodus("t.exo", write_exodus(two_tets()), {}, sum);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->vertex_count(), 5u);
    ASSERT_EQ(m->tet_count(), 2u);
    EXPECT_EQ(m->tets[0], (Tet{0, 1, 2, 3}));
    EXPECT_EQ(m->tets[1], (Tet{1, 2, 3, 4}));
    EXPECT_EQ(m->positions[4], glm::dvec3(1, 1, 1));
    EXPECT_EQ(sum.time_steps, 2u);
    EXPECT_EQ(sum.time_step, 1u);
    EXPECT_DOUBLE_EQ(sum.time, 1.5);
    const ScalarField* t = field(*m, "temperature");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->values, (std::vector<double>{11, 12, 13, 14, 15}));
    EXPECT_EQ(m->scalars[m->active_scalar].name, "temperature");
}

TEST(LoaderExodus, TimeStepOptionPicksThatStepForNodalAndElementVariables) {
    MeshLoadOptions o;
    o.time_step = 0;
    auto m = load(two_tets(), o);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(field(*m, "temperature")->values, (std::vector<double>{1, 2, 3, 4, 5}));
    // Node 1 (index 0) touches only element 1, node 5 only element 2.
    const ScalarField* st = field(*m, "stress");
    ASSERT_NE(st, nullptr);
    EXPECT_DOUBLE_EQ(st->values[0], 1.0);
    EXPECT_DOUBLE_EQ(st->values[4], 2.0);
    o.time_step = 1;
    auto last = load(two_tets(), o);
    ASSERT_TRUE(last.ok());
    EXPECT_DOUBLE_EQ(field(*last, "stress")->values[4], 102.0);
}

TEST(LoaderExodus, TimeStepBeyondTheFileNamesTheStepCount) {
    MeshLoadOptions o;
    o.time_step = 2;
    const std::string e = error_for(two_tets(), o);
    EXPECT_HAS(e, "bad.exo: time step 2 was asked for, but the file has 2 (0..1)");
    ExoSpec none = two_tets();
    none.times.clear();
    none.nodal.clear();
    none.element.clear();
    o.time_step = 0;
    EXPECT_HAS(error_for(none, o), "the file has no time steps");
    auto plain = load(none);
    ASSERT_TRUE(plain.ok()) << plain.error().message;
    EXPECT_TRUE(plain->scalars.empty());
}

TEST(LoaderExodus, MixedBlocksSplitConformingAndTheShellBlockIsSkippedAndCounted) {
    ExodusSummary sum;
    auto m = read_exodus("m.exo", write_exodus(mixed_cells()), {}, sum);
    ASSERT_TRUE(m.ok()) << m.error().message;
    expect_mixed_cells_split(*m);
    EXPECT_EQ(sum.volume_blocks, 4u);
    EXPECT_EQ(sum.skipped_blocks, 1u);
    const ScalarField* p = field(*m, "pressure");
    ASSERT_NE(p, nullptr);
    expect_mixed_cells_pressure(*m, *p);
}

TEST(LoaderExodus, NetCdf4AndClassicFilesGiveTheSameMesh) {
    ExoSpec s = mixed_cells();
    s.format = NC_NETCDF4;
    auto h5 = load(s);
    ASSERT_TRUE(h5.ok()) << h5.error().message;
    s.format = NC_CLASSIC_MODEL;
    auto classic = load(s);
    ASSERT_TRUE(classic.ok()) << classic.error().message;
    EXPECT_EQ(h5->tets, classic->tets);
    EXPECT_EQ(field(*h5, "pressure")->values, field(*classic, "pressure")->values);
}

TEST(LoaderExodus, OldCombinedCoordAndNodalArraysReadLikeTheSplitOnes) {
    ExoSpec s = two_tets();
    s.nodal.push_back({"pressure", {{5, 4, 3, 2, 1}, {50, 40, 30, 20, 10}}});
    auto split = load(s);
    s.combined_coord = true;
    s.combined_nodal = true;
    auto combined = load(s);
    ASSERT_TRUE(split.ok()) << split.error().message;
    ASSERT_TRUE(combined.ok()) << combined.error().message;
    EXPECT_EQ(split->positions, combined->positions);
    EXPECT_EQ(field(*combined, "pressure")->values, (std::vector<double>{50, 40, 30, 20, 10}));
    EXPECT_EQ(field(*combined, "temperature")->values, field(*split, "temperature")->values);
}

TEST(LoaderExodus, QuadraticHexAndWedgeAreReducedToTheirCorners) {
    ExoSpec s;
    // Unit hex corners 1..8, then 12 edge nodes (positions irrelevant, but
    // far away so that a tet using one would change the volume).
    s.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    std::vector<long long> hex20;
    for (int i = 1; i <= 20; ++i) hex20.push_back(i);
    for (int i = 0; i < 12; ++i) s.nodes.push_back({5.0 + i, 5, 5});
    s.blocks = {{"HEX20", 20, hex20}};
    auto m = load(s);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_NEAR(total_abs_volume(*m), 1.0, 1e-12);
    for (const auto& t : m->tets)
        for (auto v : t) EXPECT_LT(v, 8u);
    // A quadratic wedge: corners 1..6 of the bottom half of that hex.
    ExoSpec w = s;
    w.blocks = {{"WEDGE15", 15, {1, 2, 3, 5, 6, 7, 9, 10, 11, 12, 13, 14, 15, 16, 17}}};
    auto wm = load(w);
    ASSERT_TRUE(wm.ok()) << wm.error().message;
    EXPECT_NEAR(total_abs_volume(*wm), 0.5, 1e-12);
    EXPECT_EQ(wm->tet_count(), 3u);
}

TEST(LoaderExodus, Tetra10KeepsCornersOrSubdividesWhenAsked) {
    ExoSpec s;
    s.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    // Edge midpoints in Exodus/VTK order: 01 12 20 03 13 23.
    const int e[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    for (const auto& p : e) s.nodes.push_back(0.5 * (s.nodes[p[0]] + s.nodes[p[1]]));
    s.blocks = {{"TETRA10", 10, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}}};
    auto corners = load(s);
    ASSERT_TRUE(corners.ok()) << corners.error().message;
    EXPECT_EQ(corners->tet_count(), 1u);
    MeshLoadOptions o;
    o.higher_order = HigherOrder::Subdivide;
    auto sub = load(s, o);
    ASSERT_TRUE(sub.ok()) << sub.error().message;
    ASSERT_EQ(sub->tet_count(), 8u);
    EXPECT_NEAR(total_abs_volume(*sub), 1.0 / 6.0, 1e-12);
    for (const auto& t : sub->tets)
        EXPECT_NEAR(std::abs(signed_volume(sub->positions[t[0]], sub->positions[t[1]], sub->positions[t[2]],
                                           sub->positions[t[3]])),
                    1.0 / 48.0, 1e-12);
}

TEST(LoaderExodus, ElementVariableMissingOnOneVolumeBlockIsSkippedAndReported) {
    ExoSpec s = mixed_cells();
    s.element.push_back({"damage", {{{1}}, {}, {{2}}, {}, {{4}}}});
    ExodusSummary sum;
    auto m = read_exodus("m.exo", write_exodus(s), {}, sum);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(field(*m, "damage"), nullptr);
    EXPECT_NE(field(*m, "pressure"), nullptr);
    EXPECT_EQ(sum.skipped_element_variables, (std::vector<std::string>{"damage"}));
}

TEST(LoaderExodus, LoadMeshFileDispatchesTheExodusExtensions) {
    const auto dir = std::filesystem::temp_directory_path() / "ptvk_exodus_test";
    std::filesystem::create_directories(dir);
    for (const char* ext : {".exo", ".e", ".EX2"}) {
        const auto path = dir / (std::string("two") + ext);
        std::ofstream(path, std::ios::binary) << write_exodus(two_tets());
        auto m = load_mesh_file(path);
        ASSERT_TRUE(m.ok()) << ext << ": " << m.error().message;
        EXPECT_EQ(m->tet_count(), 2u);
    }
    std::filesystem::remove_all(dir);
}

TEST(LoaderExodus, SceneTimeStepKeyIsValidatedAndReachesTheLoadOptions) {
    // The key belongs to files with time steps: the scene names an Exodus file.
    const auto dir = std::filesystem::temp_directory_path() / "ptvk_exodus_scene_test";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "two.exo", std::ios::binary) << write_exodus(two_tets());
    const std::string scene = R"({ "version": 1, "mesh": { "file": "two.exo" },
      "transfer_function": { "points": [ { "s": 0, "color": [1, 0, 0], "tau": 1 } ] } })";
    SceneLoadOptions o;
    auto dflt = parse_scene(scene, "s.json", dir, o);
    ASSERT_TRUE(dflt.ok()) << dflt.error().message;
    EXPECT_EQ(dflt->mesh.options.time_step, -1);
    o.overrides = {"mesh.time_step=3"};
    auto three = parse_scene(scene, "s.json", dir, o);
    ASSERT_TRUE(three.ok()) << three.error().message;
    EXPECT_EQ(three->mesh.options.time_step, 3);
    for (const char* bad : {"mesh.time_step=-1", "mesh.time_step=1.5", "mesh.time_step=\"last\""}) {
        o.overrides = {bad};
        auto r = parse_scene(scene, "s.json", dir, o);
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_HAS(r.error().message, "s.json: $.mesh.time_step: must be an integer");
    }
    std::filesystem::remove_all(dir);
}

// ------------------------------------------------------------- bad files

TEST(LoaderExodus, NotANetCdfFileSaysWhatItStartsWith) {
    EXPECT_HAS(error_for(std::string("# vtk DataFile\n")), "bad.exo: not a netCDF file");
    EXPECT_HAS(error_for(std::string("# vtk DataFile\n")), "starts with '# vtk Da' (15 bytes)");
    EXPECT_HAS(error_for(std::string()), "is empty");
}

TEST(LoaderExodus, TruncatedFileIsAnErrorNotGarbage) {
    for (int format : {NC_64BIT_OFFSET, NC_NETCDF4}) {
        ExoSpec s = mixed_cells();
        s.format = format;
        const std::string bytes = write_exodus(s);
        // The classic file ends with its last value; HDF5 pads its in-memory
        // image, so the netCDF-4 cuts start at half.
        std::vector<std::size_t> cuts{bytes.size() / 2, 100, 5};
        if (format != NC_NETCDF4) cuts.push_back(bytes.size() - 8);
        for (std::size_t keep : cuts) {
            const std::string e = error_for(bytes.substr(0, keep));
            EXPECT_HAS(e, "bad.exo: ") << "format " << format << " cut to " << keep;
        }
    }
}

TEST(LoaderExodus, MissingConnectNamesTheBlock) {
    ExoSpec s = mixed_cells();
    s.blocks[2].omit_connect = true;
    EXPECT_HAS(error_for(s), "bad.exo: element block 3 (id 30): has 1 elements but no 'connect3' variable");
}

TEST(LoaderExodus, MissingElemTypeNamesTheBlock) {
    ExoSpec s = mixed_cells();
    s.blocks[0].omit_type = true;
    EXPECT_HAS(error_for(s), "bad.exo: element block 1 (id 10): 'connect1' has no elem_type text attribute");
}

TEST(LoaderExodus, NodeNumbersOutOfRangeNameTheBlockElementAndNode) {
    ExoSpec s = two_tets();
    s.blocks[0].connect[6] = 6;
    EXPECT_HAS(error_for(s), "bad.exo: element block 1 (id 10, TETRA): element 2 node 3 is 6, outside the node "
                             "numbers 1..5 ('connect1')");
    s.blocks[0].connect[6] = 0;
    EXPECT_HAS(error_for(s), "element 2 node 3 is 0, outside the node numbers 1..5");
}

TEST(LoaderExodus, WrongNodesPerElementIsAnError) {
    ExoSpec s = two_tets();
    s.blocks[0] = {"HEX8", 4, {1, 2, 3, 4, 2, 3, 4, 5}};
    EXPECT_HAS(error_for(s), "bad.exo: element block 1 (id 10, HEX8): 'connect1' has 4 nodes per element; a "
                             "hexahedron named HEX8 has 8");
    s.blocks[0].type = "HEX";
    EXPECT_HAS(error_for(s), "a hexahedron has 8, 9, 20, 27");
    // A count Exodus allows for hexes, but not the one the type names.
    s.blocks[0] = {"HEX8", 20, std::vector<long long>(20, 1)};
    s.element.clear();
    EXPECT_HAS(error_for(s), "'connect1' has 20 nodes per element; a hexahedron named HEX8 has 8");
}

TEST(LoaderExodus, WrongSizesOfCountsAndVariablesAreErrors) {
    ExoSpec s = two_tets();
    s.num_elem = 3;
    EXPECT_HAS(error_for(s), "bad.exo: num_elem = 3, but the element blocks hold 2 elements");
    s = two_tets();
    s.nodal_var_length = 4;
    EXPECT_HAS(error_for(s), "bad.exo: variable 'vals_nod_var1' should be [time_step][5], one value per node");
}

TEST(LoaderExodus, TwoDimensionalFileIsAClearError) {
    ExoSpec s = two_tets();
    s.num_dim = 2;
    EXPECT_HAS(error_for(s), "bad.exo: the mesh is 2D (num_dim = 2); only 3D Exodus meshes hold volumes");
}

TEST(LoaderExodus, UnsupportedAndAllSurfaceBlocksAreErrorsThatSaySo) {
    ExoSpec s = two_tets();
    s.blocks[0].type = "NFACED";
    EXPECT_HAS(error_for(s), "bad.exo: element block 1 (id 10, NFACED): element type 'NFACED' is not supported");
    s.blocks = {{"SHELL4", 4, {1, 2, 3, 4}}, {"BAR2", 2, {1, 5}}};
    s.element.clear();
    EXPECT_HAS(error_for(s), "bad.exo: no volume element blocks (2 blocks of shells, faces or bars were skipped");
}

TEST(LoaderExodus, NonFiniteNodalValueIsRefusedWithItsName) {
    ExoSpec s = two_tets();
    s.nodal[0].steps[1][2] = std::nan("");
    EXPECT_HAS(error_for(s), "bad.exo");
    EXPECT_HAS(error_for(s), "temperature");
}

TEST(LoaderExodus, HeaderLengthsBeyondTheFileAreRefusedBeforeNetCdfAllocates) {
    // netCDF 4.9.0 would calloc a name of the stated length (fuzz_exodus
    // found it); the first dimension's name length sits at byte 16 of a
    // classic header: magic, numrecs, the dimension tag and count.
    std::string bytes = write_exodus(two_tets());
    ASSERT_EQ(bytes.substr(8, 4), std::string("\0\0\0\x0a", 4));
    bytes.replace(16, 4, std::string("\x7f\xff\xff\xf0", 4));
    EXPECT_HAS(error_for(bytes), "bad.exo: byte 20: netCDF header: dimension name declares 2147483632 bytes");
    // A variable count no file of this size can hold: the variable tag
    // follows the absent global attribute list (two zero words).
    std::string vars = write_exodus(two_tets());
    const std::size_t tag = vars.find(std::string("\0\0\0\0\0\0\0\0\0\0\0\x0b", 12));
    ASSERT_NE(tag, std::string::npos);
    vars.replace(tag + 12, 4, std::string("\x10\0\0\0", 4));
    EXPECT_HAS(error_for(vars), "268435456 variables declared, more than the remaining");
}

TEST(LoaderExodus, HugeNodeCountInTheHeaderIsAnErrorNotAnAllocation) {
    // num_nodes is a header number; fuzz_exodus found the positions sized
    // from it before any coordinate was read (a 2 KB file, 88 GB asked).
    std::string bytes = write_exodus(two_tets());
    const std::string dim("num_nodes\0\0\0", 12);
    const std::size_t at = bytes.find(dim);
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at + dim.size(), 4, std::string("\x7f\0\0\0", 4));
    EXPECT_HAS(error_for(bytes), "bad.exo: ");
}

TEST(LoaderExodus, HeaderThatWouldMakeNetCdfDivideByZeroIsRefused) {
    // netCDF 4.9.0's NC_check_vlen divides by the variable type's size and
    // by the product of its dimensions (SIGFPE; fuzz_exodus found both).
    std::string bytes = write_exodus(two_tets());
    const std::string time_whole("\0\0\0\x0atime_whole\0\0", 16);
    const std::size_t tw = bytes.find(time_whole);
    ASSERT_NE(tw, std::string::npos);
    // name, rank 1, one dimension id, absent attribute list, then the type.
    const std::size_t type_at = tw + time_whole.size() + 4 + 4 + 8;
    ASSERT_EQ(bytes.substr(type_at, 4), std::string("\0\0\0\x06", 4));  // NC_DOUBLE
    bytes.replace(type_at, 4, std::string("\0\0\0\x0c", 4));
    EXPECT_HAS(error_for(bytes), "netCDF header: variable type 12 is not a netCDF type");

    // vals_nod_var1 [time_step][num_nodes] with its second dimension made
    // the unlimited time_step (dimension id 5 in the writer's order).
    std::string rec = write_exodus(two_tets());
    const std::string var("\0\0\0\x0dvals_nod_var1\0\0\0", 20);
    const std::size_t v = rec.find(var);
    ASSERT_NE(v, std::string::npos);
    const std::size_t second_dim = v + var.size() + 4 + 4;
    ASSERT_EQ(rec.substr(second_dim, 4), std::string("\0\0\0\x02", 4));  // num_nodes
    rec.replace(second_dim, 4, std::string("\0\0\0\x05", 4));
    EXPECT_HAS(error_for(rec), "variable dimension 1 is the unlimited dimension");
}
