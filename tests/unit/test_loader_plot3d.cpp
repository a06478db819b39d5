// PLOT3D loader: the real NASA grids (blunt fin, combustor, LOx post) and
// synthetic files written here in every layout the loader must detect.
#include "LoaderTestSupport.hpp"

#include "core/BinaryReader.hpp"
#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

using namespace ptvk;
using namespace ptvk::test;

namespace {

bool has_scalar(const TetMesh& m, const std::string& name) {
    for (const auto& s : m.scalars)
        if (s.name == name) return true;
    return false;
}

// ---- synthetic file writer -------------------------------------------------

struct Style {
    std::endian order = std::endian::little;
    bool markers = false;
    bool multi = false;
    bool doubles = false;
    bool iblank = false;
    std::string label() const {
        return std::string(order == std::endian::little ? "le" : "be") + (markers ? "_rec" : "_raw") +
               (multi ? "_multi" : "_single") + (doubles ? "_f64" : "_f32") + (iblank ? "_iblank" : "");
    }
};

struct Block {
    std::array<std::int32_t, 3> dims;
    std::vector<std::array<double, 3>> pos;
    std::vector<std::int32_t> iblank;
    std::array<std::vector<double>, 5> q;
};

// A slightly sheared grid (no degenerate cells) with values exact in float32.
Block make_block(std::array<std::int32_t, 3> d, double x0) {
    Block b;
    b.dims = d;
    int idx = 0;
    for (int k = 0; k < d[2]; ++k)
        for (int j = 0; j < d[1]; ++j)
            for (int i = 0; i < d[0]; ++i, ++idx) {
                b.pos.push_back({x0 + i + 0.25 * j, 2.0 * j, 0.5 * k + 0.125 * i});
                b.iblank.push_back(idx % 3 == 2 ? -1 : 1);  // -1 must NOT blank
                b.q[0].push_back(1.0 + 0.25 * idx);
                b.q[1].push_back(0.5 * i);
                b.q[2].push_back(0.25 * j);
                b.q[3].push_back(-0.5 * k);
                b.q[4].push_back(8.0 + idx);
            }
    return b;
}

class Writer {
public:
    explicit Writer(std::endian order) : order_(order) {}
    void i32(std::int32_t v) { put(v); }
    void real(double v, bool dbl) {
        if (dbl)
            put(v);
        else
            put(static_cast<float>(v));
    }
    void raw(const std::string& s) { out += s; }
    std::string out;

private:
    template <class T>
    void put(T v) {
        if (order_ != std::endian::native) v = BinaryReader::byteswap_value(v);
        char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        out.append(b, sizeof(T));
    }
    std::endian order_;
};

// Appends one Fortran record (markers when the style has them).
void record(Writer& w, const Style& s, const std::string& payload) {
    if (s.markers) w.i32(static_cast<std::int32_t>(payload.size()));
    w.raw(payload);
    if (s.markers) w.i32(static_cast<std::int32_t>(payload.size()));
}

void write_dims(Writer& w, const Style& s, const std::vector<Block>& blocks) {
    if (s.multi) {
        Writer p(s.order);
        p.i32(static_cast<std::int32_t>(blocks.size()));
        record(w, s, p.out);
    }
    Writer p(s.order);
    for (const auto& b : blocks)
        for (auto v : b.dims) p.i32(v);
    record(w, s, p.out);
}

std::string write_xyz(const std::vector<Block>& blocks, const Style& s) {
    Writer w(s.order);
    write_dims(w, s, blocks);
    for (const auto& b : blocks) {
        Writer p(s.order);
        for (int c = 0; c < 3; ++c)
            for (const auto& x : b.pos) p.real(x[static_cast<std::size_t>(c)], s.doubles);
        if (s.iblank)
            for (auto v : b.iblank) p.i32(v);
        record(w, s, p.out);
    }
    return w.out;
}

std::string write_q(const std::vector<Block>& blocks, const Style& s) {
    Writer w(s.order);
    write_dims(w, s, blocks);
    for (const auto& b : blocks) {
        Writer h(s.order);
        for (double v : {2.95, 0.0, 2.1e6, 1.5}) h.real(v, s.doubles);
        record(w, s, h.out);
        Writer p(s.order);
        for (const auto& f : b.q)
            for (double v : f) p.real(v, s.doubles);
        record(w, s, p.out);
    }
    return w.out;
}

std::filesystem::path temp_file(const std::string& name, const std::string& bytes) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "ptvk_plot3d_test";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
}

std::vector<Block> single_block() { return {make_block({3, 4, 2}, 0.0)}; }
std::vector<Block> two_blocks() { return {make_block({3, 4, 2}, 0.0), make_block({2, 2, 3}, 10.0)}; }

std::string message(const Result<TetMesh>& r) { return r.ok() ? std::string("(loaded)") : r.error().message; }

}  // namespace

// ---- real data ---------------------------------------------------------------

TEST(Plot3dLoader, BluntFinCountsRangeAndDegenerates) {
    PTVK_NEED_SHARED_DATA("blunt/bluntfinq.bin");
    const auto xyz = bytes_of(shared_data_path("blunt/bluntfinxyz.bin"));
    const auto q = bytes_of(shared_data_path("blunt/bluntfinq.bin"));  // 484 trailing zero bytes
    auto r = parse_plot3d("bluntfinxyz.bin", xyz, "bluntfinq.bin", q);
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_EQ(r->vertex_count(), 40960u);
    EXPECT_EQ(r->tet_count(), 187395u);
    EXPECT_EQ(r->scalars[r->active_scalar].name, "density");
    const auto range = r->scalar_range();
    EXPECT_NEAR(range[0], 0.1926, 1e-4);
    EXPECT_NEAR(range[1], 4.9775, 1e-4);
    for (const char* n : {"density", "momentum_x", "momentum_y", "momentum_z", "energy", "velocity_magnitude",
                          "pressure", "x", "y", "z"})
        EXPECT_TRUE(has_scalar(*r, n)) << n;
    const auto b = r->bounds();
    EXPECT_NEAR(b.min.x, -7.8157, 1e-3);
    EXPECT_NEAR(b.max.x, 14.3622, 1e-3);
    // 38 hexes have a collapsed edge: degenerate tets are reported, not fatal.
    EXPECT_GT(find_degenerate_tets(*r).total(), 0u);

    MeshLoadOptions six;
    six.split = HexSplit::Six;
    auto r6 = parse_plot3d("bluntfinxyz.bin", xyz, "bluntfinq.bin", q, six);
    ASSERT_TRUE(r6.ok()) << message(r6);
    EXPECT_EQ(r6->tet_count(), 39u * 31u * 31u * 6u);
}

TEST(Plot3dLoader, BluntFinGridAloneDefaultsToX) {
    PTVK_NEED_SHARED_DATA("blunt/bluntfinxyz.bin");
    const auto xyz = bytes_of(shared_data_path("blunt/bluntfinxyz.bin"));
    auto r = parse_plot3d("bluntfinxyz.bin", xyz, "", "");
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_EQ(r->scalars.size(), 3u);
    EXPECT_EQ(r->scalars[r->active_scalar].name, "x");
    EXPECT_NEAR(r->scalar_range()[0], -7.8157, 1e-3);
    MeshLoadOptions o;
    o.q_variable = "z";
    auto rz = parse_plot3d("bluntfinxyz.bin", xyz, "", "", o);
    ASSERT_TRUE(rz.ok()) << message(rz);
    EXPECT_EQ(rz->scalars[rz->active_scalar].name, "z");
    EXPECT_NEAR(rz->scalar_range()[1], 5.724, 1e-3);
    o.q_variable = "vorticity";
    auto bad = parse_plot3d("bluntfinxyz.bin", xyz, "", "", o);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(message(bad).find("bluntfinxyz.bin"), std::string::npos) << message(bad);
    EXPECT_NE(message(bad).find("'x'"), std::string::npos) << message(bad);
}

TEST(Plot3dLoader, BluntFinForcedEndianness) {
    PTVK_NEED_SHARED_DATA("blunt/bluntfinxyz.bin");
    const auto xyz = bytes_of(shared_data_path("blunt/bluntfinxyz.bin"));
    MeshLoadOptions o;
    o.endian = "big";
    EXPECT_TRUE(parse_plot3d("bluntfinxyz.bin", xyz, "", "", o).ok());
    o.endian = "little";
    auto r = parse_plot3d("bluntfinxyz.bin", xyz, "", "", o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("bluntfinxyz.bin: byte "), std::string::npos) << message(r);
    o.endian = "middle";
    EXPECT_FALSE(parse_plot3d("bluntfinxyz.bin", xyz, "", "", o).ok());
}

TEST(Plot3dLoader, CombustorCounts) {
    PTVK_NEED_SHARED_DATA("comb/combq.bin");
    const auto xyz = bytes_of(shared_data_path("comb/combxyz.bin"));
    const auto q = bytes_of(shared_data_path("comb/combq.bin"));
    MeshLoadOptions o;
    o.q_variable = "velocity_magnitude";
    auto r = parse_plot3d("combxyz.bin", xyz, "combq.bin", q, o);
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_EQ(r->vertex_count(), 47025u);
    EXPECT_EQ(r->tet_count(), 215040u);
    EXPECT_EQ(r->scalars[r->active_scalar].name, "velocity_magnitude");
    EXPECT_GT(r->scalar_range()[1], 0.0);
    ASSERT_TRUE(r->select_scalar("density").ok());
    EXPECT_NEAR(r->scalar_range()[0], 0.198, 1e-3);
    EXPECT_NEAR(r->scalar_range()[1], 0.710, 1e-3);
}

TEST(Plot3dLoader, PostIblankMinusOneDoesNotBlank) {
    PTVK_NEED_SHARED_DATA("post/postq.bin");
    const auto xyz = bytes_of(shared_data_path("post/postxyz.bin"));
    const auto q = bytes_of(shared_data_path("post/postq.bin"));
    auto r = parse_plot3d("postxyz.bin", xyz, "postq.bin", q);
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_EQ(r->vertex_count(), 109744u);
    EXPECT_EQ(r->tet_count(), 513375u);
    EXPECT_DOUBLE_EQ(r->scalar_range()[0], 1.0);  // incompressible: density 1
    EXPECT_DOUBLE_EQ(r->scalar_range()[1], 1.0);
    const auto b = r->bounds();
    EXPECT_NEAR(b.max.z, 4.821, 1e-3);
}

// ---- synthetic: every layout -------------------------------------------------

TEST(Plot3dLoader, EveryLayoutCombination) {
    int combos = 0;
    for (auto order : {std::endian::little, std::endian::big})
        for (bool markers : {false, true})
            for (bool multi : {false, true})
                for (bool iblank : {false, true})
                    for (bool doubles : {false, true}) {
                        Style s{order, markers, multi, doubles, iblank};
                        SCOPED_TRACE(s.label());
                        auto blocks = multi ? two_blocks() : single_block();
                        // Block 0, point (1,1,0) = index 4: blanked when IBLANK is on.
                        blocks[0].iblank[4] = 0;
                        const auto xyz_path = temp_file(s.label() + ".xyz", write_xyz(blocks, s));
                        const auto q_path = temp_file(s.label() + ".q", write_q(blocks, s));
                        const auto xyz = bytes_of(xyz_path.string());
                        const auto q = bytes_of(q_path.string());
                        auto r = parse_plot3d(xyz_path.string(), xyz, q_path.string(), q);
                        ASSERT_TRUE(r.ok()) << message(r);
                        ++combos;
                        const std::size_t points = multi ? 24 + 12 : 24;
                        ASSERT_EQ(r->vertex_count(), points);
                        // 3x4x2 grid: 6 cells; blanking (1,1,0) drops the 4 cells
                        // around it. 2x2x3 grid: 2 cells. 5 tets per cell.
                        const std::size_t cells0 = iblank ? 2 : 6;
                        const std::size_t cells1 = multi ? 2 : 0;
                        EXPECT_EQ(r->tet_count(), 5 * (cells0 + cells1));
                        EXPECT_EQ(find_degenerate_tets(*r).total(), 0u);
                        // Every coordinate exactly as written, block after block.
                        std::size_t base = 0;
                        for (const auto& b : blocks) {
                            for (std::size_t i = 0; i < b.pos.size(); ++i) {
                                EXPECT_EQ(r->positions[base + i].x, b.pos[i][0]);
                                EXPECT_EQ(r->positions[base + i].y, b.pos[i][1]);
                                EXPECT_EQ(r->positions[base + i].z, b.pos[i][2]);
                            }
                            base += b.pos.size();
                        }
                        // No tet mixes the blocks; the second block keeps its 10 tets.
                        std::size_t in_second = 0;
                        for (const auto& t : r->tets) {
                            const bool second = t[0] >= 24;
                            for (auto v : t) EXPECT_EQ(v >= 24, second);
                            in_second += second;
                        }
                        EXPECT_EQ(in_second, multi ? 10u : 0u);
                        // Solution values and derived quantities at the last point.
                        const std::size_t last = points - 1;
                        const auto& bl = blocks.back();
                        const std::size_t li = bl.pos.size() - 1;
                        ASSERT_TRUE(r->select_scalar("density").ok());
                        EXPECT_EQ(r->scalar()[last], bl.q[0][li]);
                        ASSERT_TRUE(r->select_scalar("momentum_z").ok());
                        EXPECT_EQ(r->scalar()[last], bl.q[3][li]);
                        ASSERT_TRUE(r->select_scalar("energy").ok());
                        EXPECT_EQ(r->scalar()[last], bl.q[4][li]);
                        const double rho = bl.q[0][li];
                        const double m2 = bl.q[1][li] * bl.q[1][li] + bl.q[2][li] * bl.q[2][li] +
                                          bl.q[3][li] * bl.q[3][li];
                        ASSERT_TRUE(r->select_scalar("velocity_magnitude").ok());
                        EXPECT_NEAR(r->scalar()[last], std::sqrt(m2) / rho, 1e-12);
                        ASSERT_TRUE(r->select_scalar("pressure").ok());
                        EXPECT_NEAR(r->scalar()[last], 0.4 * (bl.q[4][li] - 0.5 * m2 / rho), 1e-12);
                        ASSERT_TRUE(r->select_scalar("y").ok());
                        EXPECT_EQ(r->scalar()[last], bl.pos[li][1]);

                        // The forced byte order works when right and fails when wrong.
                        MeshLoadOptions o;
                        o.endian = order == std::endian::little ? "little" : "big";
                        EXPECT_TRUE(parse_plot3d("a.xyz", xyz, "a.q", q, o).ok());
                        o.endian = order == std::endian::little ? "big" : "little";
                        auto wrong = parse_plot3d("a.xyz", xyz, "a.q", q, o);
                        ASSERT_FALSE(wrong.ok());
                        EXPECT_NE(message(wrong).find("a.xyz: byte "), std::string::npos) << message(wrong);
                    }
    EXPECT_EQ(combos, 32);
}

TEST(Plot3dLoader, SixSplitAndScalarOption) {
    Style s;
    const auto blocks = single_block();
    MeshLoadOptions o;
    o.split = HexSplit::Six;
    o.scalar = "z";  // the generic option wins over q_variable
    auto r = parse_plot3d("g.xyz", write_xyz(blocks, s), "g.q", write_q(blocks, s), o);
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_EQ(r->tet_count(), 36u);
    EXPECT_EQ(r->scalars[r->active_scalar].name, "z");
    o.scalar = "";
    o.q_variable = "mach";
    auto bad = parse_plot3d("g.xyz", write_xyz(blocks, s), "g.q", write_q(blocks, s), o);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(message(bad).find("g.q"), std::string::npos) << message(bad);
    EXPECT_NE(message(bad).find("'pressure'"), std::string::npos) << message(bad);
    EXPECT_NE(message(bad).find("'velocity_magnitude'"), std::string::npos) << message(bad);
}

TEST(Plot3dLoader, AllBlankedIsZeroTetsError) {
    Style s;
    s.iblank = true;
    auto blocks = single_block();
    for (auto& v : blocks[0].iblank) v = 0;
    auto r = parse_plot3d("blank.xyz", write_xyz(blocks, s), "", "");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("blank.xyz"), std::string::npos);
    EXPECT_NE(message(r).find("zero tetrahedra"), std::string::npos) << message(r);
}

TEST(Plot3dLoader, TrailingPaddingRule) {
    Style s{std::endian::big, false, false, false, false};
    const auto blocks = single_block();  // 24 points: padding must stay < 96 bytes
    const auto xyz = write_xyz(blocks, s);
    const auto q = write_q(blocks, s);
    EXPECT_TRUE(parse_plot3d("p.xyz", xyz, "p.q", q + std::string(95, '\0')).ok());
    EXPECT_TRUE(parse_plot3d("p.xyz", xyz + std::string(40, '\0'), "p.q", q).ok());
    auto too_much = parse_plot3d("p.xyz", xyz, "p.q", q + std::string(96, '\0'));
    ASSERT_FALSE(too_much.ok());
    EXPECT_NE(message(too_much).find("p.q: byte "), std::string::npos) << message(too_much);
    auto not_zero = parse_plot3d("p.xyz", xyz, "p.q", q + std::string(8, '\x01'));
    ASSERT_FALSE(not_zero.ok());
    EXPECT_NE(message(not_zero).find("but the file has"), std::string::npos) << message(not_zero);
    auto xyz_junk = parse_plot3d("p.xyz", xyz + "junk!!!", "", "");
    ASSERT_FALSE(xyz_junk.ok());
    EXPECT_NE(message(xyz_junk).find("p.xyz: byte "), std::string::npos) << message(xyz_junk);
}

// ---- bad files -------------------------------------------------------------

TEST(Plot3dLoader, TruncatedFiles) {
    for (bool markers : {false, true}) {
        Style s{std::endian::big, markers, false, false, false};
        const auto blocks = single_block();
        const auto xyz = write_xyz(blocks, s);
        const auto q = write_q(blocks, s);
        for (std::size_t cut : {std::size_t(1), std::size_t(4), std::size_t(50), xyz.size() - 8}) {
            auto r = parse_plot3d("t.xyz", xyz.substr(0, xyz.size() - cut), "", "");
            ASSERT_FALSE(r.ok()) << cut;
            EXPECT_NE(message(r).find("t.xyz: byte "), std::string::npos) << message(r);
        }
        auto rq = parse_plot3d("t.xyz", xyz, "t.q", q.substr(0, q.size() - 3));
        ASSERT_FALSE(rq.ok());
        EXPECT_NE(message(rq).find("t.q: byte "), std::string::npos) << message(rq);
    }
    auto empty = parse_plot3d("e.xyz", "", "", "");
    ASSERT_FALSE(empty.ok());
    EXPECT_NE(message(empty).find("e.xyz: byte 0"), std::string::npos) << message(empty);
}

TEST(Plot3dLoader, DimsMismatchBetweenGridAndSolution) {
    Style s{std::endian::little, false, false, false, false};
    const auto grid = single_block();
    const std::vector<Block> other = {make_block({3, 2, 4}, 0.0)};  // same point count, other dims
    auto r = parse_plot3d("m.xyz", write_xyz(grid, s), "m.q", write_q(other, s));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("m.q: byte "), std::string::npos) << message(r);
    EXPECT_NE(message(r).find("3x2x4"), std::string::npos) << message(r);
    EXPECT_NE(message(r).find("3x4x2"), std::string::npos) << message(r);
    // Block count mismatch.
    Style m = s;
    m.multi = true;
    auto rb = parse_plot3d("m.xyz", write_xyz(two_blocks(), m), "m.q", write_q(grid, m));
    ASSERT_FALSE(rb.ok());
    EXPECT_NE(message(rb).find("block"), std::string::npos) << message(rb);
}

TEST(Plot3dLoader, NegativeZeroAndHugeDims) {
    for (auto order : {std::endian::little, std::endian::big}) {
        for (std::array<std::int32_t, 3> d : {std::array<std::int32_t, 3>{-5, 4, 2}, {3, 0, 2},
                                               {std::numeric_limits<std::int32_t>::max(), 1000000, 1000000},
                                               {65536, 65536, 65536}}) {
            Writer w(order);
            for (auto v : d) w.i32(v);
            for (int i = 0; i < 72; ++i) w.real(1.0, false);  // enough bytes for 24 points
            auto r = parse_plot3d("d.xyz", w.out, "", "");
            ASSERT_FALSE(r.ok());
            EXPECT_NE(message(r).find("d.xyz: byte "), std::string::npos) << message(r);
        }
        // Multi-block headers that lie about the block count.
        for (std::int32_t nb : {-1, 0, 1000000, std::numeric_limits<std::int32_t>::max()}) {
            Writer w(order);
            w.i32(nb);
            for (int i = 0; i < 30; ++i) w.i32(2);
            auto r = parse_plot3d("nb.xyz", w.out, "", "");
            ASSERT_FALSE(r.ok());
            EXPECT_NE(message(r).find("nb.xyz: byte "), std::string::npos) << message(r);
        }
    }
}

TEST(Plot3dLoader, TwoDimensionalGridIsRejectedClearly) {
    Writer w(std::endian::big);
    w.i32(3);
    w.i32(4);
    for (int c = 0; c < 2; ++c)
        for (int i = 0; i < 12; ++i) w.real(i * 0.5 + c, false);
    auto r = parse_plot3d("flat.xyz", w.out, "", "");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("flat.xyz: byte 0"), std::string::npos) << message(r);
    EXPECT_NE(message(r).find("2D"), std::string::npos) << message(r);
}

TEST(Plot3dLoader, BadRecordMarkers) {
    Style s{std::endian::little, true, false, false, false};
    const auto blocks = single_block();
    auto xyz = write_xyz(blocks, s);
    // Corrupt the trailing marker of the coordinate record (last 4 bytes).
    xyz[xyz.size() - 4] = 7;
    auto r = parse_plot3d("rm.xyz", xyz, "", "");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("rm.xyz: byte " + std::to_string(xyz.size() - 4)), std::string::npos) << message(r);
    EXPECT_NE(message(r).find("marker"), std::string::npos) << message(r);
}

TEST(Plot3dLoader, NonFiniteValuesNameTheByte) {
    Style s{std::endian::little, false, false, false, false};
    auto blocks = single_block();
    blocks[0].pos[5][1] = std::numeric_limits<double>::quiet_NaN();  // y of point 5
    auto r = parse_plot3d("nan.xyz", write_xyz(blocks, s), "", "");
    ASSERT_FALSE(r.ok());
    // 12-byte dims, then 24 x, then y[5].
    EXPECT_NE(message(r).find("nan.xyz: byte " + std::to_string(12 + 4 * (24 + 5))), std::string::npos) << message(r);
    EXPECT_NE(message(r).find("point 5"), std::string::npos) << message(r);

    blocks = single_block();
    blocks[0].q[4][2] = std::numeric_limits<double>::infinity();  // energy of point 2
    auto rq = parse_plot3d("inf.xyz", write_xyz(blocks, s), "inf.q", write_q(blocks, s));
    ASSERT_FALSE(rq.ok());
    EXPECT_NE(message(rq).find("inf.q: byte " + std::to_string(12 + 16 + 4 * (4 * 24 + 2))), std::string::npos)
        << message(rq);
    EXPECT_NE(message(rq).find("energy"), std::string::npos) << message(rq);
}

TEST(Plot3dLoader, ZeroDensityDropsDerivedQuantities) {
    Style s;
    auto blocks = single_block();
    blocks[0].q[0][7] = 0.0;
    const auto xyz = write_xyz(blocks, s);
    const auto q = write_q(blocks, s);
    auto r = parse_plot3d("z.xyz", xyz, "z.q", q);
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_FALSE(has_scalar(*r, "velocity_magnitude"));
    EXPECT_FALSE(has_scalar(*r, "pressure"));
    MeshLoadOptions o;
    o.q_variable = "pressure";
    auto rp = parse_plot3d("z.xyz", xyz, "z.q", q, o);
    ASSERT_FALSE(rp.ok());
    EXPECT_NE(message(rp).find("z.q"), std::string::npos) << message(rp);
    EXPECT_NE(message(rp).find("point 7"), std::string::npos) << message(rp);
}
