// VTK XML files made of other files: parallel headers (.pvtu .pvts .pvtr
// .pvti), multiblock (.vtm) and time series (.pvd). The good files are
// written by VTK 9.1 (tests/data/vtkxml/generate.py); the bad ones are
// copies in a temporary folder with one thing changed.
#include "LoaderTestSupport.hpp"

#include "scene/Scene.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <fstream>

using namespace ptvk;
using namespace ptvk::test;

namespace {

const nlohmann::json& expected() {
    static const nlohmann::json j = nlohmann::json::parse(bytes_of(test_data_path("vtkxml/expected.json")));
    return j;
}

std::string vtkxml(const std::string& rel) { return test_data_path("vtkxml/" + rel); }

void expect_f_is_the_position(const TetMesh& m, const std::string& what) {
    const ScalarField* f = field(m, "f");
    ASSERT_TRUE(f) << what;
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::dvec3 p = m.positions[i];
        ASSERT_NEAR(f->values[i], p.x + 10 * p.y + 100 * p.z, 1e-4) << what << " vertex " << i;  // Float32 points
    }
}

void expect_bounds(const TetMesh& m, const nlohmann::json& eb, const std::string& what) {
    const Bounds b = m.bounds();
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(b.min[a], eb[2 * a].get<double>(), 1e-6) << what;
        EXPECT_NEAR(b.max[a], eb[2 * a + 1].get<double>(), 1e-6) << what;
    }
}

// A fresh folder holding copies of `files` (relative to tests/data/vtkxml,
// kept flat), for variants of a header.
class Scratch {
public:
    explicit Scratch(const std::string& name) {
        dir_ = std::filesystem::temp_directory_path() /
               ("ptvk_vtkxml_" + name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    ~Scratch() { std::filesystem::remove_all(dir_); }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;

    void copy(const std::string& rel, const std::string& as) {
        std::filesystem::create_directories((dir_ / as).parent_path());
        std::filesystem::copy_file(vtkxml(rel), dir_ / as);
    }
    std::string write(const std::string& as, const std::string& text) {
        std::ofstream(dir_ / as, std::ios::binary) << text;
        return (dir_ / as).string();
    }
    std::string path(const std::string& as) const { return (dir_ / as).string(); }

private:
    std::filesystem::path dir_;
};

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << "'" << from << "' not in the text";
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
}

}  // namespace

// ------------------------------------------------------------- parallel

TEST(VtkXmlParallel, UnstructuredPiecesAreMergedAndCounted) {
    MeshSourceInfo info;
    auto m = load_mesh_file(vtkxml("pvtu/tets.pvtu"), {}, &info);
    ASSERT_TRUE(m.ok()) << error_of(m);
    const auto& e = expected()["pvtu/tets.pvtu"];
    EXPECT_EQ(info.pieces, 2u);
    EXPECT_EQ(m->tet_count(), e["cells"].get<std::size_t>());  // VTK's tets, each kept as it is
    expect_bounds(*m, e["bounds"], "pvtu");
    expect_f_is_the_position(*m, "pvtu");
    // The pieces share a plane of points, kept twice: more vertices than
    // the 4 x 3 x 3 grid they were cut from.
    EXPECT_GT(m->vertex_count(), 36u);
    EXPECT_TRUE(field(*m, "RTData"));
}

TEST(VtkXmlParallel, StructuredPiecesGiveTheSerialGrid) {
    for (const std::string ext : {"pvts", "pvtr", "pvti"}) {
        const std::string file = ext + "/grid." + ext;
        MeshSourceInfo info;
        auto m = load_mesh_file(vtkxml(file), {}, &info);
        ASSERT_TRUE(m.ok()) << error_of(m);
        const auto& e = expected()[file];
        EXPECT_EQ(info.pieces, 2u) << file;
        // The pieces' cells together are the serial grid's, split the same way.
        EXPECT_EQ(m->tet_count(), e["cells"].get<std::size_t>() * 5) << file;
        EXPECT_GT(m->vertex_count(), e["points"].get<std::size_t>()) << file;  // the shared plane twice
        expect_bounds(*m, e["bounds"], file);
        expect_f_is_the_position(*m, file);
        const std::string serial = ext.substr(1) + "_ascii." + ext.substr(1);
        auto s = load_mesh_file(vtkxml(serial));
        ASSERT_TRUE(s.ok());
        EXPECT_NEAR(total_abs_volume(*m), total_abs_volume(*s), 1e-12) << file;
    }
}

TEST(VtkXmlParallel, ArraysMustMatchTheHeaderInEveryPiece) {
    Scratch d("arrays");
    d.copy("pvtu/tets_0.vtu", "tets_0.vtu");
    d.copy("pvtu/tets_1.vtu", "tets_1.vtu");
    d.copy("pvts/grid_0.vts", "grid_0.vts");
    const std::string header = bytes_of(vtkxml("pvtu/tets.pvtu"));
    auto err = [&](const std::string& text) {
        return error_of(load_mesh_file(d.write("h.pvtu", text)));
    };
    const std::string h = d.path("h.pvtu");
    EXPECT_HAS(err(replaced(header, "Name=\"f\"/>", "Name=\"f\" NumberOfComponents=\"3\"/>")),
               h + ":10: piece 0 (" + d.path("tets_0.vtu") + "): point array 'f' has 1 components, the header declares 3");
    EXPECT_HAS(err(replaced(header, "<PDataArray type=\"Float32\" Name=\"RTData\"/>", "")),
               "piece 0 (" + d.path("tets_0.vtu") + ") has point array 'RTData', which the header does not declare");
    EXPECT_HAS(err(replaced(header, "</PPointData>", "<PDataArray type=\"Float64\" Name=\"g\"/></PPointData>")),
               "has no point array 'g', which the header declares");
    EXPECT_HAS(err(replaced(header, "</PPointData>", "</PPointData><PCellData><PDataArray type=\"Int32\" Name=\"f\"/></PCellData>")),
               "has no cell array 'f'");
    // A piece that differs from the others is found in its own place.
    std::string piece1 = bytes_of(vtkxml("pvtu/tets_1.vtu"));
    d.write("tets_1.vtu", replaced(piece1, "Name=\"f\"", "Name=\"F\""));
    EXPECT_HAS(err(header), h + ":11: piece 1 (" + d.path("tets_1.vtu") + ") has no point array 'f'");
    d.write("tets_1.vtu", piece1);
    EXPECT_HAS(err(replaced(header, "tets_1.vtu", "nope.vtu")), h + ":11: piece 1: " + d.path("nope.vtu") + ": cannot open");
    EXPECT_HAS(err(replaced(header, "tets_1.vtu", "tets_0.vtu")), h + ":11: <Piece> names 'tets_0.vtu', which an earlier element names too");
    EXPECT_HAS(err(replaced(header, "tets_1.vtu", "grid_0.vts")), "grid_0.vts:2: VTKFile type 'StructuredGrid' is not supported (only UnstructuredGrid)");
    EXPECT_HAS(err(replaced(header, "<Piece Source=\"tets_1.vtu\"/>", "<Piece/>")), h + ":11: <Piece> has no Source file name");
    EXPECT_HAS(err(replaced(header, "GhostLevel=\"0\"", "GhostLevel=\"1\"")), h + ":2: GhostLevel 1: the pieces overlap by ghost cells");
    EXPECT_HAS(err(replaced(replaced(header, "<Piece Source=\"tets_0.vtu\"/>", ""), "<Piece Source=\"tets_1.vtu\"/>", "")),
               h + ":2: <PUnstructuredGrid> has no <Piece>");
    // The pieces load, and the scalar is selected on the merged mesh.
    MeshLoadOptions o;
    o.scalar = "f";
    auto ok = load_mesh_file(d.write("ok.pvtu", header), o);
    ASSERT_TRUE(ok.ok()) << error_of(ok);
    EXPECT_EQ(ok->scalars[ok->active_scalar].name, "f");
}

TEST(VtkXmlParallel, StructuredPieceExtentsLieInTheWholeExtent) {
    Scratch d("extent");
    d.copy("pvts/grid_0.vts", "grid_0.vts");
    d.copy("pvts/grid_1.vts", "grid_1.vts");
    const std::string header = bytes_of(vtkxml("pvts/grid.pvts"));
    const std::string h = d.path("h.pvts");
    EXPECT_HAS(error_of(load_mesh_file(d.write("h.pvts", replaced(header, "Extent=\"1 3 0 2 0 2\"", "Extent=\"1 4 0 2 0 2\"")))),
               h + ":15: piece 1 Extent '1 4 0 2 0 2' lies outside the WholeExtent '0 3 0 2 0 2'");
    EXPECT_HAS(error_of(load_mesh_file(d.write("h.pvts", replaced(header, "<PStructuredGrid WholeExtent=\"0 3 0 2 0 2\"", "<PStructuredGrid")))),
               h + ":3: <PStructuredGrid> has no WholeExtent attribute");
}

// ------------------------------------------------------------- multiblock

TEST(VtkXmlMultiblock, EveryVolumeBlockNestedTooAndTheRestSkipped) {
    MeshSourceInfo info;
    auto m = load_mesh_file(vtkxml("blocks.vtm"), {}, &info);
    ASSERT_TRUE(m.ok()) << error_of(m);
    const auto& e = expected()["blocks.vtm"];
    EXPECT_EQ(info.blocks_read, 2u);
    EXPECT_EQ(info.blocks_skipped, e["skipped"].get<std::size_t>());
    ASSERT_EQ(info.skipped.size(), 2u);
    EXPECT_HAS(info.skipped[0], "dataset 1 'skin'");
    EXPECT_HAS(info.skipped[0], "polygonal data");
    EXPECT_HAS(info.skipped[1], "dataset 3 'flat'");
    EXPECT_HAS(info.skipped[1], "not 3D");
    EXPECT_EQ(m->vertex_count(), e["solid_points"].get<std::size_t>() + e["image_points"].get<std::size_t>());
    EXPECT_EQ(m->tet_count(), e["solid_cells"].get<std::size_t>() + 5 * e["image_cells"].get<std::size_t>());
    // Only the array both volumes have is kept.
    ASSERT_EQ(m->scalars.size(), 1u);
    expect_f_is_the_position(*m, "vtm");
}

TEST(VtkXmlMultiblock, BlocksSelectedByNameOrIndex) {
    const auto& e = expected()["blocks.vtm"];
    auto load = [&](std::vector<MeshLoadOptions::BlockSelector> sel, MeshSourceInfo* info = nullptr) {
        MeshLoadOptions o;
        o.blocks = std::move(sel);
        return load_mesh_file(vtkxml("blocks.vtm"), o, info);
    };
    MeshSourceInfo info;
    auto solid = load({{"solid", -1}}, &info);
    ASSERT_TRUE(solid.ok()) << error_of(solid);
    EXPECT_EQ(solid->tet_count(), e["solid_cells"].get<std::size_t>());
    EXPECT_EQ(info.blocks_read, 1u);
    EXPECT_EQ(info.blocks_skipped, 0u);
    EXPECT_TRUE(field(*solid, "RTData"));  // one block keeps all its arrays
    // "nested" names the enclosing block: the image and the flat grid, which is skipped.
    MeshSourceInfo ninfo;
    auto nested = load({{"nested", -1}}, &ninfo);
    ASSERT_TRUE(nested.ok()) << error_of(nested);
    EXPECT_EQ(nested->tet_count(), 5 * e["image_cells"].get<std::size_t>());
    EXPECT_EQ(ninfo.blocks_skipped, 1u);
    auto image = load({{"", 2}});
    ASSERT_TRUE(image.ok()) << error_of(image);
    EXPECT_EQ(image->tet_count(), 5 * e["image_cells"].get<std::size_t>());
    auto both = load({{"image", -1}, {"", 0}});
    ASSERT_TRUE(both.ok()) << error_of(both);
    EXPECT_EQ(both->tet_count(), e["solid_cells"].get<std::size_t>() + 5 * e["image_cells"].get<std::size_t>());
    EXPECT_HAS(error_of(load({{"nope", -1}})), "blocks.vtm: no block named 'nope' (the datasets are: 0 'solid', 1 'skin', 2 'image', 3 'flat')");
    EXPECT_HAS(error_of(load({{"", 9}})), "no block 9");
    EXPECT_HAS(error_of(load({{"skin", -1}})), "none of the 1 selected datasets holds a volume");
}

TEST(VtkXmlMultiblock, BadBlocksNameTheirFile) {
    Scratch d("vtm");
    d.copy("blocks/blocks_0.vtu", "blocks/blocks_0.vtu");
    const std::string vtm = bytes_of(vtkxml("blocks.vtm"));
    const std::string h = d.path("m.vtm");
    EXPECT_HAS(error_of(load_mesh_file(d.write("m.vtm", vtm))), h + ":6: dataset 2 'image': " + d.path("blocks/blocks_2.vti") + ": cannot open");
    std::string piece = bytes_of(vtkxml("blocks/blocks_0.vtu"));
    d.write("blocks/blocks_0.vtu", piece.substr(0, piece.size() / 2));
    EXPECT_HAS(error_of(load_mesh_file(d.write("m.vtm", replaced(vtm, "<Block name=\"nested\"", "<Block name=\"nested\"><!-- -->")))),
               h + ":3: dataset 0 'solid': " + d.path("blocks/blocks_0.vtu"));
    d.write("blocks/blocks_0.vtu", piece);
    EXPECT_HAS(error_of(load_mesh_file(d.write("m.vtm", replaced(vtm, "blocks/blocks_0.vtu", "blocks/x.obj")))),
               "x.obj: a collection member of type '.obj' is not supported");
    // A file naming itself ends at the nesting bound, not in a stack overflow.
    EXPECT_HAS(error_of(load_mesh_file(d.write("m.vtm", replaced(vtm, "blocks/blocks_0.vtu", "m.vtm")))),
               "multiblock files nest more than 8 deep");
    EXPECT_HAS(error_of(load_mesh_file(d.write("m.vtm", "<VTKFile type=\"vtkMultiBlockDataSet\"><vtkMultiBlockDataSet/></VTKFile>"))),
               h + ":1: <vtkMultiBlockDataSet> holds no <DataSet>");
    EXPECT_HAS(error_of(load_mesh_file(d.write("m.vtm", "<VTKFile type=\"vtkMultiBlockDataSet\"><vtkMultiBlockDataSet>\n<DataSet name=\"e\"/></vtkMultiBlockDataSet></VTKFile>"))),
               "none of the 1 selected datasets holds a volume:\n  dataset 0 'e': empty (no file)");
}

// ------------------------------------------------------------- time series

TEST(VtkXmlTimeSeries, StepsAreSortedAndSelectedByIndexOrTime) {
    const auto& e = expected()["series.pvd"];
    auto load = [&](std::optional<std::uint32_t> step, std::optional<double> time, MeshSourceInfo* info = nullptr) {
        MeshLoadOptions o;
        o.scalar = "s";
        o.time_step = step ? std::int64_t(*step) : -1;
        o.time = time;
        return load_mesh_file(vtkxml("series.pvd"), o, info);
    };
    MeshSourceInfo info;
    auto first = load(std::nullopt, std::nullopt, &info);
    ASSERT_TRUE(first.ok()) << error_of(first);
    EXPECT_EQ(info.times, e["times"].get<std::vector<double>>());  // sorted, though the file lists 2, 0, 0.5
    EXPECT_EQ(info.time_index, 0u);
    EXPECT_EQ(first->tet_count(), e["cells"].get<std::size_t>());
    // Step n has s = t_n (x + 1).
    for (const auto& [step, t] : std::vector<std::pair<std::uint32_t, double>>{{0, 0.0}, {1, 0.5}, {2, 2.0}}) {
        for (const bool by_time : {false, true}) {
            MeshSourceInfo si;
            auto m = by_time ? load(std::nullopt, t, &si) : load(step, std::nullopt, &si);
            ASSERT_TRUE(m.ok()) << error_of(m);
            EXPECT_EQ(si.time_index, step);
            const auto& s = m->scalar();
            for (std::size_t i = 0; i < m->vertex_count(); ++i)
                ASSERT_NEAR(s[i], t * (m->positions[i].x + 1.0), 1e-5) << "step " << step << " vertex " << i;
        }
    }
    EXPECT_HAS(error_of(load(3u, std::nullopt)), "series.pvd: time step 3 does not exist: there are 3 (0: 0, 1: 0.5, 2: 2)");
    EXPECT_HAS(error_of(load(std::nullopt, 0.7)), "series.pvd: no time step at time 0.7 (the steps are 0: 0, 1: 0.5, 2: 2)");
    EXPECT_HAS(error_of(load(1u, 0.5)), "give a time step or a time, not both");
}

TEST(VtkXmlTimeSeries, BadCollectionsNameThePlace) {
    Scratch d("pvd");
    const std::string pvd = bytes_of(vtkxml("series.pvd"));
    const std::string h = d.path("s.pvd");
    EXPECT_HAS(error_of(load_mesh_file(d.write("s.pvd", pvd))), h + ":5: time step 0: " + d.path("series/step_0.vtu") + ": cannot open");
    EXPECT_HAS(error_of(load_mesh_file(d.write("s.pvd", replaced(pvd, "timestep=\"0.5\"", "timestep=\"soon\"")))),
               h + ":6: timestep must be a finite number, got 'soon'");
    EXPECT_HAS(error_of(load_mesh_file(d.write("s.pvd", replaced(pvd, "series/step_0.vtu", "s.pvd")))), "a .pvd may not name another .pvd");
    EXPECT_HAS(error_of(load_mesh_file(d.write("s.pvd", "<VTKFile type=\"Collection\"><Collection/></VTKFile>"))),
               h + ":1: <Collection> holds no <DataSet>");
}

// ------------------------------------------------------------- scene keys

namespace {
Result<Scene> scene_with_mesh(const std::string& mesh) {
    const std::string text = R"({ "version": 1, "mesh": )" + mesh +
                             R"(, "transfer_function": { "points": [ { "s": 0, "color": [1, 0, 0], "tau": 1 } ] } })";
    return parse_scene(text, "t.json", test_data_path("vtkxml"), {});
}
}  // namespace

TEST(VtkXmlScene, BlocksTimeStepAndTimeAreStrictKeys) {
    auto s = scene_with_mesh(R"({ "file": "blocks.vtm", "blocks": ["solid", 2] })");
    ASSERT_TRUE(s.ok()) << s.error().message;
    ASSERT_EQ(s->mesh.options.blocks.size(), 2u);
    EXPECT_EQ(s->mesh.options.blocks[0].name, "solid");
    EXPECT_EQ(s->mesh.options.blocks[1].index, 2);
    auto m = load_scene_mesh(s->mesh);
    ASSERT_TRUE(m.ok()) << error_of(m);
    EXPECT_EQ(m->tet_count(), 120u);
    auto bad = [](const std::string& mesh) {
        auto r = scene_with_mesh(mesh);
        return r.ok() ? std::string("<no error>") : r.error().message;
    };
    EXPECT_HAS(bad(R"({ "file": "blocks.vtm", "blocks": [-1] })"), "t.json: $.mesh.blocks[0]: must be a block name (a non-empty string) or an index");
    EXPECT_HAS(bad(R"({ "file": "blocks.vtm", "blocks": [""] })"), "$.mesh.blocks[0]: must be a block name");
    EXPECT_HAS(bad(R"({ "file": "blocks.vtm", "blocks": [1.5] })"), "$.mesh.blocks[0]: must be a block name");
    EXPECT_HAS(bad(R"({ "file": "blocks.vtm", "blocks": [] })"), "$.mesh.blocks: must be a non-empty array");
    EXPECT_HAS(bad(R"({ "file": "blocks.vtm", "blocks": "solid" })"), "$.mesh.blocks: must be a non-empty array");
    EXPECT_HAS(bad(R"({ "file": "vts_ascii.vts", "blocks": ["solid"] })"), "$.mesh.blocks: applies only to multiblock .vtm files, not '.vts'");
    auto t = scene_with_mesh(R"({ "file": "series.pvd", "time_step": 2 })");
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(t->mesh.options.time_step, 2);
    auto tv = scene_with_mesh(R"({ "file": "series.pvd", "time": 0.5 })");
    ASSERT_TRUE(tv.ok()) << tv.error().message;
    EXPECT_EQ(tv->mesh.options.time, 0.5);
    EXPECT_HAS(bad(R"({ "file": "series.pvd", "time_step": -1 })"), "$.mesh.time_step: must be an integer");
    EXPECT_HAS(bad(R"({ "file": "series.pvd", "time": "late" })"), "$.mesh.time: must be a number");
    EXPECT_HAS(bad(R"({ "file": "series.pvd", "time": 1, "time_step": 1 })"), "$.mesh: give 'time_step' or 'time', not both");
    EXPECT_HAS(bad(R"({ "file": "blocks.vtm", "time_step": 1 })"), "$.mesh.time_step: applies only to .pvd time series and Exodus files, not '.vtm'");
}

TEST(VtkXmlParallel, StructuredPiecesSplitExactlyAsTheSerialGrid) {
    // The second piece of each file starts at an odd i+j+k (x from 1, or y
    // from 1): with the 5-tet parity taken from the whole extent, the
    // pieces' tets are the serial grid's tets, corner for corner.
    auto corners = [](const TetMesh& m) {
        std::vector<std::array<std::array<double, 3>, 4>> out;
        for (const auto& t : m.tets) {
            std::array<std::array<double, 3>, 4> c;
            for (int k = 0; k < 4; ++k) c[k] = {m.positions[t[k]].x, m.positions[t[k]].y, m.positions[t[k]].z};
            std::sort(c.begin(), c.end());
            out.push_back(c);
        }
        std::sort(out.begin(), out.end());
        return out;
    };
    for (const std::string ext : {"vts", "vtr", "vti"}) {
        auto pieces = load_mesh_file(vtkxml("p" + ext + "/grid.p" + ext));
        auto serial = load_mesh_file(vtkxml(ext + "_ascii." + ext));
        ASSERT_TRUE(pieces.ok() && serial.ok()) << error_of(pieces) << error_of(serial);
        EXPECT_EQ(corners(*pieces), corners(*serial)) << ext;
    }
}
