// Uniform volumes: raw voxel files (options give dims/type) and AVS .fld
// fields with embedded data; both become structured tet grids.
#include "LoaderTestSupport.hpp"

#include "core/BinaryReader.hpp"
#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

using namespace ptvk;
using namespace ptvk::test;

namespace {

std::string message(const Result<TetMesh>& r) { return r.ok() ? std::string("(loaded)") : r.error().message; }

template <class T>
void put(std::string& out, T v, std::endian order) {
    if (order != std::endian::native) v = BinaryReader::byteswap_value(v);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
}

template <class T>
std::string pack(const std::vector<T>& values, std::endian order) {
    std::string out;
    for (T v : values) put(out, v, order);
    return out;
}

MeshLoadOptions raw_opts(std::array<std::uint32_t, 3> dims, const std::string& type) {
    MeshLoadOptions o;
    o.raw_dims = dims;
    o.raw_type = type;
    return o;
}

// 3x2x2 values, x fastest.
template <class T>
std::vector<T> sample_values(std::vector<double> src) {
    std::vector<T> out;
    for (double v : src) out.push_back(static_cast<T>(v));
    return out;
}

std::string avs_header(const std::string& data_type, const std::string& extra = "") {
    return "# AVS field file\n# a comment line\nndim = 3\ndim1 = 3\ndim2 = 2\ndim3 = 2 # trailing comment\n"
           "nspace = 3\nveclen = 1\ndata = " +
           data_type + "\nfield = uniform\n" + extra;
}

const std::string kFF = "\f\f";

}  // namespace

// ---- raw volumes -------------------------------------------------------------

TEST(RawVolumeLoader, NeghipSixSplit) {
    PTVK_NEED_SHARED_DATA("neghip/neghip_64x64x64_uint8.raw");
    const auto data = bytes_of(shared_data_path("neghip/neghip_64x64x64_uint8.raw"));
    auto o = raw_opts({64, 64, 64}, "uint8");
    o.split = HexSplit::Six;
    auto r = parse_raw_volume("neghip.raw", data, o);
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_EQ(r->vertex_count(), 64u * 64u * 64u);
    EXPECT_EQ(r->tet_count(), 1500282u);
    EXPECT_EQ(r->scalar_range()[0], 0.0);
    EXPECT_EQ(r->scalar_range()[1], 255.0);
    EXPECT_EQ(find_degenerate_tets(*r).total(), 0u);
    EXPECT_EQ(r->bounds().max, glm::dvec3(63.0));
}

TEST(RawVolumeLoader, EveryVoxelTypeLittleEndianWithHeaderAndSpacing) {
    const std::vector<double> sgn = {-128, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 127};
    struct Case {
        const char* type;
        std::string bytes;
        std::vector<double> expect;
    };
    const auto le = std::endian::little;
    std::vector<Case> cases = {
        {"uint8", pack(sample_values<std::uint8_t>({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 255}), le),
         {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 255}},
        {"int8", pack(sample_values<std::int8_t>(sgn), le), sgn},
        {"uint16", pack(sample_values<std::uint16_t>({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 65535}), le),
         {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 65535}},
        {"int16", pack(sample_values<std::int16_t>({-32768, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 300}), le),
         {-32768, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 300}},
        {"uint32", pack(sample_values<std::uint32_t>({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 4000000000.0}), le),
         {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 4000000000.0}},
        {"int32", pack(sample_values<std::int32_t>({-2000000000, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 70000}), le),
         {-2000000000, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 70000}},
        {"float32", pack(sample_values<float>({-1.5, 0.25, 2, 3, 4, 5, 6, 7, 8, 9, 10, 1e30}), le),
         {-1.5, 0.25, 2, 3, 4, 5, 6, 7, 8, 9, 10, static_cast<double>(1e30f)}},
        {"float64", pack(sample_values<double>({-1.5, 0.1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 1e300}), le),
         {-1.5, 0.1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 1e300}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.type);
        auto o = raw_opts({3, 2, 2}, c.type);
        o.raw_header_bytes = 5;
        o.spacing = {2.0, 3.0, 0.5};
        auto r = parse_raw_volume("v.raw", "HDR!!" + c.bytes, o);
        ASSERT_TRUE(r.ok()) << message(r);
        ASSERT_EQ(r->vertex_count(), 12u);
        EXPECT_EQ(r->tet_count(), 2u * 1u * 1u * 5u);
        EXPECT_EQ(r->scalars[r->active_scalar].name, "value");
        for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(r->scalar()[i], c.expect[i]) << i;
        // Point 11 = (2,1,1).
        EXPECT_EQ(r->positions[11], glm::dvec3(4.0, 3.0, 0.5));
        EXPECT_EQ(find_degenerate_tets(*r).total(), 0u);
    }
}

TEST(RawVolumeLoader, SizeMustMatchExactly) {
    const std::string data(12, '\x01');
    auto o = raw_opts({3, 2, 2}, "uint8");
    EXPECT_TRUE(parse_raw_volume("v.raw", data, o).ok());
    for (const std::string& d : {data + "x", data.substr(0, 11), std::string()}) {
        auto r = parse_raw_volume("v.raw", d, o);
        ASSERT_FALSE(r.ok());
        EXPECT_NE(message(r).find("v.raw: byte "), std::string::npos) << message(r);
        EXPECT_NE(message(r).find("expected 12 bytes"), std::string::npos) << message(r);
        EXPECT_NE(message(r).find("has " + std::to_string(d.size()) + " bytes"), std::string::npos) << message(r);
    }
    o.raw_type = "uint16";
    auto r16 = parse_raw_volume("v.raw", data, o);
    ASSERT_FALSE(r16.ok());
    EXPECT_NE(message(r16).find("expected 24 bytes"), std::string::npos) << message(r16);
    o.raw_type = "uint8";
    o.raw_header_bytes = 100;  // larger than the file
    auto rh = parse_raw_volume("v.raw", data, o);
    ASSERT_FALSE(rh.ok());
    EXPECT_NE(message(rh).find("expected 112 bytes"), std::string::npos) << message(rh);
    o.raw_header_bytes = std::numeric_limits<std::uint64_t>::max();
    EXPECT_FALSE(parse_raw_volume("v.raw", data, o).ok());
}

TEST(RawVolumeLoader, BadOptions) {
    const std::string data(12, '\0');
    auto r = parse_raw_volume("v.raw", data, raw_opts({0, 0, 0}, "uint8"));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("v.raw"), std::string::npos);
    EXPECT_NE(message(r).find("raw_dims"), std::string::npos) << message(r);
    auto t = parse_raw_volume("v.raw", data, raw_opts({3, 2, 2}, "complex64"));
    ASSERT_FALSE(t.ok());
    EXPECT_NE(message(t).find("float64"), std::string::npos) << message(t);
    // Huge dims: rejected before any allocation.
    auto h = parse_raw_volume("v.raw", data, raw_opts({65536, 65536, 65536}, "uint8"));
    ASSERT_FALSE(h.ok());
    EXPECT_NE(message(h).find("v.raw"), std::string::npos);
    auto h2 = parse_raw_volume("v.raw", data, raw_opts({4000000000u, 4000000000u, 4000000000u}, "float64"));
    ASSERT_FALSE(h2.ok());
    auto h3 = parse_raw_volume("v.raw", data, raw_opts({60000, 60000, 1}, "float64"));
    ASSERT_FALSE(h3.ok());
    EXPECT_NE(message(h3).find("expected 28800000000 bytes"), std::string::npos) << message(h3);
    for (double s : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        auto o = raw_opts({3, 2, 2}, "uint8");
        o.spacing = {1.0, s, 1.0};
        auto rs = parse_raw_volume("v.raw", data, o);
        ASSERT_FALSE(rs.ok());
        EXPECT_NE(message(rs).find("spacing"), std::string::npos) << message(rs);
    }
    // A single slab of points has no cells.
    auto flat = parse_raw_volume("v.raw", data, raw_opts({12, 1, 1}, "uint8"));
    ASSERT_FALSE(flat.ok());
    EXPECT_NE(message(flat).find("zero tetrahedra"), std::string::npos) << message(flat);
    auto o = raw_opts({3, 2, 2}, "uint8");
    o.scalar = "density";
    auto sel = parse_raw_volume("v.raw", data, o);
    ASSERT_FALSE(sel.ok());
    EXPECT_NE(message(sel).find("'value'"), std::string::npos) << message(sel);
}

TEST(RawVolumeLoader, NonFiniteVoxelNamesItsIndex) {
    std::vector<float> v(12, 1.0f);
    v[7] = std::numeric_limits<float>::quiet_NaN();
    auto o = raw_opts({3, 2, 2}, "float32");
    o.raw_header_bytes = 4;
    auto r = parse_raw_volume("nan.raw", "head" + pack(v, std::endian::little), o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("nan.raw: byte " + std::to_string(4 + 7 * 4)), std::string::npos) << message(r);
    EXPECT_NE(message(r).find("voxel 7 (x 1, y 0, z 1)"), std::string::npos) << message(r);
    EXPECT_NE(message(r).find("NaN"), std::string::npos) << message(r);
    std::vector<double> d(12, 1.0);
    d[11] = -std::numeric_limits<double>::infinity();
    auto ri = parse_raw_volume("inf.raw", pack(d, std::endian::little), raw_opts({3, 2, 2}, "float64"));
    ASSERT_FALSE(ri.ok());
    EXPECT_NE(message(ri).find("voxel 11"), std::string::npos) << message(ri);
}

// ---- AVS fields --------------------------------------------------------------

TEST(AvsFieldLoader, LobsterSixSplit) {
    PTVK_NEED_SHARED_DATA("lobster/lobster.fld");
    const auto data = bytes_of(shared_data_path("lobster/lobster.fld"));
    MeshLoadOptions o;
    o.split = HexSplit::Six;
    auto r = parse_avs_field("lobster.fld", data, o);
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_EQ(r->vertex_count(), 120u * 120u * 34u);
    EXPECT_EQ(r->tet_count(), 2803878u);
    EXPECT_EQ(r->scalar_range()[0], 0.0);
    EXPECT_EQ(r->scalar_range()[1], 255.0);
    EXPECT_EQ(r->bounds().max, glm::dvec3(119.0, 119.0, 33.0));
    MeshLoadOptions five;
    auto r5 = parse_avs_field("lobster.fld", data, five);
    ASSERT_TRUE(r5.ok()) << message(r5);
    EXPECT_EQ(r5->tet_count(), 2336565u);
}

TEST(AvsFieldLoader, MultiByteTypesAreBigEndian) {
    const auto be = std::endian::big;
    struct Case {
        const char* type;
        std::string bytes;
        std::vector<double> expect;
    };
    const std::vector<double> vals = {-300, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 20000};
    std::vector<Case> cases = {
        {"short", pack(sample_values<std::int16_t>(vals), be), vals},
        {"xdr_short", pack(sample_values<std::int16_t>(vals), be), vals},
        {"integer", pack(sample_values<std::int32_t>(vals), be), vals},
        {"float", pack(sample_values<float>(vals), be), vals},
        {"xdr_float", pack(sample_values<float>(vals), be), vals},
        {"double", pack(sample_values<double>(vals), be), vals},
        {"xdr_double", pack(sample_values<double>(vals), be), vals},
        {"byte", std::string("\x00\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\xff", 12),
         {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 255}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.type);
        auto r = parse_avs_field("f.fld", avs_header(c.type) + kFF + c.bytes);
        ASSERT_TRUE(r.ok()) << message(r);
        ASSERT_EQ(r->vertex_count(), 12u);
        EXPECT_EQ(r->tet_count(), 10u);
        for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(r->scalar()[i], c.expect[i]) << i;
    }
}

TEST(AvsFieldLoader, ExtentsLabelAndTrailingExtents) {
    const std::string data(12, '\x05');
    auto r = parse_avs_field("e.fld", avs_header("byte", "min_ext = 1 2 3\nmax_ext = 5, 4, 3.5\nlabel = density\n") + kFF +
                                          data);
    ASSERT_TRUE(r.ok()) << message(r);
    EXPECT_EQ(r->scalars[r->active_scalar].name, "density");
    EXPECT_EQ(r->positions[0], glm::dvec3(1.0, 2.0, 3.0));
    EXPECT_EQ(r->positions[11], glm::dvec3(5.0, 4.0, 3.5));
    // Without extents the caller's spacing applies.
    MeshLoadOptions o;
    o.spacing = {0.5, 0.5, 2.0};
    auto rs = parse_avs_field("e.fld", avs_header("byte") + kFF + data, o);
    ASSERT_TRUE(rs.ok()) << message(rs);
    EXPECT_EQ(rs->positions[11], glm::dvec3(1.0, 0.5, 2.0));
    // 2*nspace float32 extents after the data are accepted; other trailing bytes are not.
    EXPECT_TRUE(parse_avs_field("e.fld", avs_header("byte") + kFF + data + std::string(24, '\0')).ok());
    auto extra = parse_avs_field("e.fld", avs_header("byte") + kFF + data + "xyz");
    ASSERT_FALSE(extra.ok());
    const std::size_t data_at = avs_header("byte").size() + 2;
    EXPECT_NE(message(extra).find("e.fld: byte " + std::to_string(data_at + 12)), std::string::npos) << message(extra);
    // Bad extents.
    auto half = parse_avs_field("e.fld", avs_header("byte", "min_ext = 0 0 0\n") + kFF + data);
    ASSERT_FALSE(half.ok());
    EXPECT_NE(message(half).find("e.fld:11:"), std::string::npos) << message(half);
    auto inverted = parse_avs_field("e.fld", avs_header("byte", "min_ext = 0 0 0\nmax_ext = -1 1 1\n") + kFF + data);
    ASSERT_FALSE(inverted.ok());
    EXPECT_NE(message(inverted).find("e.fld:12:"), std::string::npos) << message(inverted);
    auto nan_ext = parse_avs_field("e.fld", avs_header("byte", "min_ext = 0 nan 0\nmax_ext = 1 1 1\n") + kFF + data);
    ASSERT_FALSE(nan_ext.ok());
    EXPECT_NE(message(nan_ext).find("e.fld:11:"), std::string::npos) << message(nan_ext);
}

TEST(AvsFieldLoader, TruncatedData) {
    PTVK_NEED_SHARED_DATA("lobster/lobster.fld");
    const auto data = bytes_of(shared_data_path("lobster/lobster.fld"));
    auto r = parse_avs_field("lobster.fld", data.substr(0, data.size() - 1000));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("lobster.fld: byte "), std::string::npos) << message(r);
    EXPECT_NE(message(r).find("truncated"), std::string::npos) << message(r);
    auto hdr_only = parse_avs_field("lobster.fld", data.substr(0, 100));
    ASSERT_FALSE(hdr_only.ok());
    EXPECT_NE(message(hdr_only).find("lobster.fld:"), std::string::npos) << message(hdr_only);
    auto s = parse_avs_field("s.fld", avs_header("short") + kFF + std::string(23, '\0'));
    ASSERT_FALSE(s.ok());
    EXPECT_NE(message(s).find("need 24 bytes"), std::string::npos) << message(s);
}

TEST(AvsFieldLoader, HeaderErrorsNameTheLine) {
    const std::string d(12, '\0');
    struct Case {
        std::string text;
        std::string expect;
    };
    const std::vector<Case> cases = {
        {"AVS field\nndim=3\n" + kFF + d, "w.fld:1: not an AVS field file"},
        {"# AVS\nndim = 3\ndim1 = 3\ndim3 = 2\ndata = byte\nfield = uniform\n" + kFF + d, "w.fld:6: missing 'dim2'"},
        {"# AVS\ndim1 = 3\ndim2 = 2\ndim3 = 2\ndata = byte\nfield = uniform\n" + kFF + d, "missing 'ndim'"},
        {"# AVS\nndim = 3\ndim1 = 3\ndim2 = 2\ndim3 = 2\nfield = uniform\n" + kFF + d, "missing 'data'"},
        {"# AVS\nndim = 3\ndim1 = 3\ndim2 = 2\ndim3 = 2\ndata = byte\n" + kFF + d, "missing 'field'"},
        {"# AVS\nndim = 2\ndim1 = 3\ndim2 = 2\ndata = byte\nfield = uniform\n" + kFF + d, "w.fld:2: ndim = 2"},
        {"# AVS\nndim = 3\ndim1 = x3\n" + kFF + d, "w.fld:3: expected an integer for 'dim1'"},
        {"# AVS\nndim = 3\ndim1 = -3\ndim2 = 2\ndim3 = 2\ndata = byte\nfield = uniform\n" + kFF + d, "w.fld:3: dim1 = -3"},
        {"# AVS\nndim = 3\ndim1 = 0\ndim2 = 2\ndim3 = 2\ndata = byte\nfield = uniform\n" + kFF + d, "w.fld:3: dim1 = 0"},
        {avs_header("byte") + "field = rectilinear\n" + kFF + d, "w.fld:11: field = rectilinear is not supported"},
        {avs_header("byte") + "field = irregular\n" + kFF + d, "w.fld:11: field = irregular is not supported"},
        {avs_header("complex") + kFF + d, "w.fld:9: unknown data type 'complex'"},
        {"# AVS\nndim = 3\ndim1 = 3\ndim2 = 2\ndim3 = 2\nveclen = 3\ndata = byte\nfield = uniform\n" + kFF + d,
         "w.fld:6: veclen = 3"},
        {"# AVS\nndim = 3\ndim1 = 3\ndim2 = 2\ndim3 = 2\nnspace = 2\ndata = byte\nfield = uniform\n" + kFF + d,
         "w.fld:6: nspace = 2"},
        {avs_header("byte") + "variable 1 file=lobster.dat filetype=binary skip=0\n",
         "w.fld:11: external data files are not supported"},
        {avs_header("byte") + "coord 1 file=x.dat filetype=ascii\n", "w.fld:11: external data files are not supported"},
        {avs_header("byte") + "dim4 is here\n" + kFF + d, "w.fld:11: expected 'key = value'"},
        {avs_header("byte") + " , ,\n" + kFF + d, "w.fld:11: expected 'key = value'"},  // fuzz: no words
        {avs_header("byte") + d, "w.fld:11: binary bytes in the header"},
        {avs_header("byte"), "w.fld:10: no embedded data"},
        {avs_header("byte") + "\f" + d, "w.fld:11: binary bytes in the header"},
    };
    for (const auto& c : cases) {
        auto r = parse_avs_field("w.fld", c.text);
        ASSERT_FALSE(r.ok()) << c.expect;
        EXPECT_NE(message(r).find(c.expect), std::string::npos) << message(r) << " / wanted " << c.expect;
    }
}

TEST(AvsFieldLoader, HugeDimsDoNotAllocate) {
    for (const char* dims : {"dim1 = 2000000000\ndim2 = 2000000000\ndim3 = 2000000000\n",
                             "dim1 = 60000\ndim2 = 60000\ndim3 = 1\n", "dim1 = 99999999999\ndim2 = 1\ndim3 = 1\n"}) {
        auto r = parse_avs_field("h.fld", "# AVS\nndim = 3\n" + std::string(dims) + "data = double\nfield = uniform\n" +
                                              kFF + std::string(64, '\0'));
        ASSERT_FALSE(r.ok()) << dims;
        EXPECT_NE(message(r).find("h.fld"), std::string::npos) << message(r);
    }
}

TEST(AvsFieldLoader, NonFiniteValueNamesTheByte) {
    std::vector<float> v(12, 1.0f);
    v[3] = std::numeric_limits<float>::infinity();
    const std::string header = avs_header("float");
    auto r = parse_avs_field("n.fld", header + kFF + pack(v, std::endian::big));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(message(r).find("n.fld: byte " + std::to_string(header.size() + 2 + 12)), std::string::npos)
        << message(r);
    EXPECT_NE(message(r).find("value 3"), std::string::npos) << message(r);
}
