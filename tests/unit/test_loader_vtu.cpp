// VTK XML (.vtu) loader. The test writes the same tiny mesh (two tets, a
// hexahedron and a triangle) in every encoding VTK uses: ascii, inline
// base64, appended raw, appended base64, each also zlib-compressed (with
// compress2, so no binary test data is committed), in both byte orders and
// header widths; all must load to identical meshes. Then bad input.
#include "LoaderTestSupport.hpp"

#include "core/FileBytes.hpp"
#include "mesh/Base64.hpp"
#include "mesh/MeshLoader.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace ptvk;
using namespace ptvk::test;

namespace {

Result<TetMesh> load_text(const std::string& text, const MeshLoadOptions& opts = {}) {
    return parse_vtu("mem.vtu", text, opts);
}

void expect_same_mesh(const TetMesh& a, const TetMesh& b, const std::string& what) {
    ASSERT_EQ(a.positions.size(), b.positions.size()) << what;
    for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]) << what;
    ASSERT_EQ(a.tets.size(), b.tets.size()) << what;
    for (std::size_t i = 0; i < a.tets.size(); ++i) EXPECT_EQ(a.tets[i], b.tets[i]) << what;
    ASSERT_EQ(a.scalars.size(), b.scalars.size()) << what;
    for (std::size_t i = 0; i < a.scalars.size(); ++i) {
        EXPECT_EQ(a.scalars[i].name, b.scalars[i].name) << what;
        EXPECT_EQ(a.scalars[i].values, b.scalars[i].values) << what << " " << a.scalars[i].name;
    }
}

// ------------------------------------------------------------------ writer

enum class Enc { Ascii, Base64, Base64OneChunk, AppendedRaw, AppendedBase64 };

struct WriteOptions {
    Enc enc = Enc::Ascii;
    bool zlib = false;
    bool big_endian = false;
    bool header64 = false;
    std::size_t block_size = 20;  // small, so arrays span several zlib blocks
};

struct ArraySpec {
    std::string section;  // PointData, CellData, Points, Cells
    std::string type;     // Int8 ... Float64
    std::string name;
    int ncomp = 1;
    std::vector<double> values;
};

template <class T>
void put(std::string& out, T v, bool big) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big != (std::endian::native == std::endian::big))
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

std::string packed(const ArraySpec& a, bool big) {
    std::string out;
    for (double v : a.values) {
        if (a.type == "Int8") put(out, static_cast<std::int8_t>(v), big);
        else if (a.type == "UInt8") put(out, static_cast<std::uint8_t>(v), big);
        else if (a.type == "Int16") put(out, static_cast<std::int16_t>(v), big);
        else if (a.type == "UInt16") put(out, static_cast<std::uint16_t>(v), big);
        else if (a.type == "Int32") put(out, static_cast<std::int32_t>(v), big);
        else if (a.type == "UInt32") put(out, static_cast<std::uint32_t>(v), big);
        else if (a.type == "Int64") put(out, static_cast<std::int64_t>(v), big);
        else if (a.type == "UInt64") put(out, static_cast<std::uint64_t>(v), big);
        else if (a.type == "Float32") put(out, static_cast<float>(v), big);
        else put(out, v, big);
    }
    return out;
}

std::string header_word(std::uint64_t v, const WriteOptions& o) {
    std::string out;
    if (o.header64) put(out, v, o.big_endian);
    else put(out, static_cast<std::uint32_t>(v), o.big_endian);
    return out;
}

// The binary form of one array: {header, body} (vtkXMLWriter's layout).
std::pair<std::string, std::string> binary_parts(const std::string& data, const WriteOptions& o) {
    if (!o.zlib) return {header_word(data.size(), o), data};
    const std::size_t bs = o.block_size;
    const std::size_t nblocks = (data.size() + bs - 1) / bs;
    std::string header = header_word(nblocks, o) + header_word(bs, o) + header_word(data.size() % bs, o);
    std::string body;
    for (std::size_t k = 0; k < nblocks; ++k) {
        const std::string block = data.substr(k * bs, bs);
        uLongf len = compressBound(static_cast<uLong>(block.size()));
        std::string c(len, '\0');
        EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(c.data()), &len, reinterpret_cast<const Bytef*>(block.data()),
                            static_cast<uLong>(block.size()), 6),
                  Z_OK);
        c.resize(len);
        header += header_word(len, o);
        body += c;
    }
    return {header, body};
}

std::string ascii_values(const ArraySpec& a) {
    std::string out;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", a.values[i]);
        out += buf;
        out += (i + 1) % 6 == 0 ? "\n" : " ";
    }
    return out;
}

std::string write_vtu(const std::vector<ArraySpec>& arrays, std::size_t np, std::size_t nc, const WriteOptions& o) {
    std::string appended;
    auto data_array = [&](const ArraySpec& a) {
        std::string s = "<DataArray type=\"" + a.type + "\" Name=\"" + a.name + "\" NumberOfComponents=\"" +
                        std::to_string(a.ncomp) + "\" format=\"";
        if (o.enc == Enc::Ascii) return s + "ascii\">\n" + ascii_values(a) + "</DataArray>\n";
        auto [head, body] = binary_parts(packed(a, o.big_endian), o);
        if (o.enc == Enc::Base64) return s + "binary\">" + encode_base64(head) + encode_base64(body) + "</DataArray>\n";
        if (o.enc == Enc::Base64OneChunk) return s + "binary\">\n  " + encode_base64(head + body) + "\n</DataArray>\n";
        s += "appended\" offset=\"" + std::to_string(appended.size()) + "\"/>\n";
        appended += o.enc == Enc::AppendedRaw ? head + body : encode_base64(head) + encode_base64(body);
        return s;
    };
    std::string x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
    x += o.big_endian ? "BigEndian" : "LittleEndian";
    x += std::string("\" header_type=\"") + (o.header64 ? "UInt64" : "UInt32") + "\"";
    if (o.zlib) x += " compressor=\"vtkZLibDataCompressor\"";
    x += ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" +
         std::to_string(nc) + "\">\n";
    for (const char* section : {"PointData", "CellData", "Points", "Cells"}) {
        x += std::string("<") + section + ">\n";
        for (const auto& a : arrays)
            if (a.section == section) x += data_array(a);
        x += std::string("</") + section + ">\n";
    }
    x += "</Piece>\n</UnstructuredGrid>\n";
    if (o.enc == Enc::AppendedRaw || o.enc == Enc::AppendedBase64)
        x += std::string("<AppendedData encoding=\"") + (o.enc == Enc::AppendedRaw ? "raw" : "base64") + "\">\n   _" +
             appended + "\n</AppendedData>\n";
    x += "</VTKFile>\n";
    return x;
}

// The mesh of tests/data/vtu/tets_and_hex_ascii.vtu.
std::vector<ArraySpec> tiny_mesh() {
    return {
        {"PointData", "Float64", "T", 1, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}},
        {"PointData", "Float32", "v", 3,
         {3, 4, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 2, 0, 2, 0, 2, 0, 0, 0, 0, 0, 6, 8, 0}},
        {"CellData", "Int32", "mat", 1, {4, 4, 4, 4}},
        {"Points", "Float32", "Points", 3,
         {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 0, 0, -1, 0, 0, 2}},
        {"Cells", "Int64", "connectivity", 1, {0, 1, 3, 8, 4, 5, 7, 9, 0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2}},
        {"Cells", "Int64", "offsets", 1, {4, 8, 16, 19}},
        {"Cells", "UInt8", "types", 1, {10, 10, 12, 5}},
    };
}

std::string tiny(const WriteOptions& o) { return write_vtu(tiny_mesh(), 10, 4, o); }

// One tet whose Points DataArray is given as XML (for payload errors).
std::string one_tet(const std::string& points_array, const std::string& root_attrs = "",
                    const std::string& appended = "") {
    return "<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\"" + root_attrs +
           ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<Points>\n" + points_array +
           "\n</Points>\n<Cells>\n"
           "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n"
           "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
           "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>\n"
           "</Cells>\n</Piece>\n</UnstructuredGrid>\n" +
           appended + "</VTKFile>\n";
}

std::string unit_tet_points() {
    std::string d;
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) put(d, v, false);
    return d;
}

std::string points_ascii(const std::string& values) {
    return "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">" + values + "</DataArray>";
}
std::string points_binary(const std::string& base64) {
    return "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">" + base64 + "</DataArray>";
}

std::string u32(std::uint32_t v) {
    std::string s;
    put(s, v, false);
    return s;
}

std::string deflate(const std::string& data) {
    uLongf len = compressBound(static_cast<uLong>(data.size()));
    std::string c(len, '\0');
    compress2(reinterpret_cast<Bytef*>(c.data()), &len, reinterpret_cast<const Bytef*>(data.data()),
              static_cast<uLong>(data.size()), 9);
    c.resize(len);
    return c;
}

}  // namespace

// ------------------------------------------------------------------ good files

TEST(VtuLoader, ReadsTheAsciiDataFile) {
    const std::string path = std::string(PTVK_TEST_DATA) + "/vtu/tets_and_hex_ascii.vtu";
    auto bytes = read_file_bytes(path);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    auto r = parse_vtu(path, *bytes);
    ASSERT_TRUE(r.ok()) << error_of(r);
    const TetMesh& m = *r;
    ASSERT_EQ(m.vertex_count(), 10u);
    EXPECT_EQ(m.positions[8], glm::dvec3(0, 0, -1));
    ASSERT_GE(m.tet_count(), 2u);
    EXPECT_EQ(m.tets[0], (Tet{0, 1, 3, 8}));
    EXPECT_EQ(m.tets[1], (Tet{4, 5, 7, 9}));
    // T, v as magnitude, mat from the cells; the String array is skipped.
    ASSERT_EQ(m.scalars.size(), 3u);
    EXPECT_EQ(m.scalars[0].name, "T");
    EXPECT_EQ(m.scalars[0].values[9], 9.0);
    EXPECT_EQ(m.scalars[1].name, "v_magnitude");
    EXPECT_EQ(m.scalars[1].values, (std::vector<double>{5, 0, 1, 1, 1, 2, 2, 2, 0, 10}));
    EXPECT_EQ(m.scalars[2].name, "mat");
    EXPECT_EQ(m.active_scalar, 0u);
}

TEST(VtuLoader, HexIsSplitAndCellDataSpreadToPoints) {
    // Needs the real split_hex and cell_to_point (CellSplit.cpp).
    auto r = load_text(tiny({}));
    ASSERT_TRUE(r.ok()) << error_of(r);
    EXPECT_GE(r->tet_count(), 2u + 5u);
    EXPECT_NEAR(total_abs_volume(*r), 1.0 + 1.0 / 6.0 + 1.0 / 6.0, 1e-12);
    for (double v : r->scalars[2].values) EXPECT_DOUBLE_EQ(v, 4.0);
}

TEST(VtuLoader, AllEncodingsGiveIdenticalMeshes) {
    const std::string path = std::string(PTVK_TEST_DATA) + "/vtu/tets_and_hex_ascii.vtu";
    auto bytes = read_file_bytes(path);
    ASSERT_TRUE(bytes.ok());
    auto ref = parse_vtu(path, *bytes);
    ASSERT_TRUE(ref.ok()) << error_of(ref);
    int variants = 0;
    for (Enc enc : {Enc::Ascii, Enc::Base64, Enc::Base64OneChunk, Enc::AppendedRaw, Enc::AppendedBase64})
        for (bool zlib : {false, true})
            for (bool big : {false, true})
                for (bool h64 : {false, true}) {
                    if (enc == Enc::Ascii && (zlib || big || h64)) continue;
                    WriteOptions o;
                    o.enc = enc;
                    o.zlib = zlib;
                    o.big_endian = big;
                    o.header64 = h64;
                    const std::string what = "enc " + std::to_string(int(enc)) + " zlib " + std::to_string(zlib) +
                                             " big " + std::to_string(big) + " h64 " + std::to_string(h64);
                    auto r = load_text(tiny(o));
                    ASSERT_TRUE(r.ok()) << what << ": " << error_of(r);
                    expect_same_mesh(*r, *ref, what);
                    ++variants;
                }
    EXPECT_EQ(variants, 1 + 4 * 8);
}

TEST(VtuLoader, ZlibBlockSizesIncludingOneBlockAndExactMultiples) {
    auto ref = load_text(tiny({}));
    ASSERT_TRUE(ref.ok()) << error_of(ref);
    for (std::size_t bs : {1u, 4u, 8u, 19u, 32768u}) {
        WriteOptions o;
        o.enc = Enc::AppendedRaw;
        o.zlib = true;
        o.block_size = bs;
        auto r = load_text(tiny(o));
        ASSERT_TRUE(r.ok()) << "block size " << bs << ": " << error_of(r);
        expect_same_mesh(*r, *ref, "block size " + std::to_string(bs));
    }
}

TEST(VtuLoader, EveryValueTypeDecodes) {
    const std::vector<std::string> types = {"Int8",  "UInt8",  "Int16", "UInt16",  "Int32",
                                            "UInt32", "Int64", "UInt64", "Float32", "Float64"};
    for (bool big : {false, true}) {
        std::vector<ArraySpec> arrays = {
            {"Points", "Float64", "Points", 3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}},
            {"Cells", "UInt16", "connectivity", 1, {3, 2, 1, 0}},
            {"Cells", "Int8", "offsets", 1, {4}},
            {"Cells", "Int32", "types", 1, {10}},
        };
        for (const auto& t : types) arrays.push_back({"PointData", t, "a_" + t, 1, {0, 1, 100, 127}});
        WriteOptions o;
        o.enc = Enc::AppendedBase64;
        o.big_endian = big;
        auto r = load_text(write_vtu(arrays, 4, 1, o));
        ASSERT_TRUE(r.ok()) << error_of(r);
        EXPECT_EQ(r->tets[0], (Tet{3, 2, 1, 0}));
        ASSERT_EQ(r->scalars.size(), types.size());
        for (std::size_t i = 0; i < types.size(); ++i) {
            EXPECT_EQ(r->scalars[i].name, "a_" + types[i]);
            EXPECT_EQ(r->scalars[i].values, (std::vector<double>{0, 1, 100, 127})) << types[i];
        }
    }
}

TEST(VtuLoader, SelectsScalarAndDecodesNameReferences) {
    auto arrays = tiny_mesh();
    arrays[0].name = "T&amp;&#x3C;&#65;";  // "T&<A"
    MeshLoadOptions opts;
    opts.scalar = "mat";
    auto r = load_text(write_vtu(arrays, 10, 4, {}), opts);
    ASSERT_TRUE(r.ok()) << error_of(r);
    EXPECT_EQ(r->scalars[0].name, "T&<A");
    EXPECT_EQ(r->scalars[r->active_scalar].name, "mat");
    opts.scalar = "missing";
    auto bad = load_text(write_vtu(arrays, 10, 4, {}), opts);
    EXPECT_HAS(error_of(bad), "mem.vtu: no point scalar named 'missing'");
}

TEST(VtuLoader, QuadraticTetCornersOrEight) {
    std::vector<ArraySpec> arrays = {
        {"Points", "Float32", "Points", 3,
         {0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 2, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1}},
        {"Cells", "Int32", "connectivity", 1, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}},
        {"Cells", "Int32", "offsets", 1, {10}},
        {"Cells", "UInt8", "types", 1, {24}},
    };
    auto corners = load_text(write_vtu(arrays, 10, 1, {}));
    ASSERT_TRUE(corners.ok()) << error_of(corners);
    EXPECT_EQ(corners->tet_count(), 1u);
    MeshLoadOptions opts;
    opts.higher_order = HigherOrder::Subdivide;
    auto eight = load_text(write_vtu(arrays, 10, 1, {}), opts);
    ASSERT_TRUE(eight.ok()) << error_of(eight);
    EXPECT_EQ(eight->tet_count(), 8u);
    EXPECT_NEAR(total_abs_volume(*eight), 8.0 / 6.0, 1e-12);
}

TEST(VtuLoader, MultiplePiecesAreMerged) {
    const std::string piece = "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<PointData>\n"
                              "<DataArray type=\"Float32\" Name=\"T\" format=\"ascii\">1 2 3 4</DataArray>\n%EXTRA%"
                              "</PointData>\n<Points>\n"
                              "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
                              "%PTS%</DataArray>\n"
                              "</Points>\n<Cells>\n"
                              "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n"
                              "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
                              "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>\n"
                              "</Cells>\n</Piece>\n";
    auto make = [&](const std::string& pts, const std::string& extra) {
        std::string p = piece;
        p.replace(p.find("%EXTRA%"), 7, extra);
        p.replace(p.find("%PTS%"), 5, pts);
        return p;
    };
    const std::string text =
        "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n" +
        make("0 0 0 1 0 0 0 1 0 0 0 1",
             "<DataArray type=\"Float32\" Name=\"only_first\" format=\"ascii\">1 1 1 1</DataArray>\n") +
        make("5 0 0 6 0 0 5 1 0 5 0 1", "") + "</UnstructuredGrid>\n</VTKFile>\n";
    auto r = load_text(text);
    ASSERT_TRUE(r.ok()) << error_of(r);
    ASSERT_EQ(r->vertex_count(), 8u);
    ASSERT_EQ(r->tet_count(), 2u);
    EXPECT_EQ(r->tets[1], (Tet{4, 5, 6, 7}));
    EXPECT_EQ(r->positions[5], glm::dvec3(6, 0, 0));
    ASSERT_EQ(r->scalars.size(), 1u);  // "only_first" is not in every piece
    EXPECT_EQ(r->scalars[0].values, (std::vector<double>{1, 2, 3, 4, 1, 2, 3, 4}));
}

TEST(VtuLoader, CommentsProcessingInstructionsAndCdata) {
    auto r = load_text("\xEF\xBB\xBF<?xml version='1.0'?><!-- c1 -->\n" +
                       one_tet("<DataArray type='Float32' NumberOfComponents='3' format='ascii'>"
                               "<![CDATA[0 0 0 1 0 0]]> <!-- in the middle -->0 1 0 0 0 1</DataArray>") +
                       "<!-- trailing -->\n");
    ASSERT_TRUE(r.ok()) << error_of(r);
    EXPECT_EQ(r->positions[3], glm::dvec3(0, 0, 1));
}

// ------------------------------------------------------------------ bad files

TEST(VtuLoader, TruncatedBase64) {
    const std::string b64 = encode_base64(u32(48)) + encode_base64(unit_tet_points());
    auto r = load_text(one_tet(points_binary(b64.substr(0, b64.size() - 3))));
    ASSERT_FALSE(r.ok());
    EXPECT_HAS(error_of(r), "mem.vtu: byte ");
    EXPECT_HAS(error_of(r), "truncated base64");
    // A whole group missing: the data is 3 bytes short.
    auto s = load_text(one_tet(points_binary(b64.substr(0, b64.size() - 4))));
    EXPECT_HAS(error_of(s), "truncated: 48 bytes of data expected, only 45 present");
    auto bad = load_text(one_tet(points_binary("AAAA*AAA" + b64)));
    EXPECT_HAS(error_of(bad), "invalid base64 character '*'");
    // The header says 40 bytes, but 4 points need 48.
    auto hdr = load_text(one_tet(points_binary(encode_base64(u32(40)) + encode_base64(unit_tet_points()))));
    EXPECT_HAS(error_of(hdr), "the header declares 40 bytes, expected 48");
}

TEST(VtuLoader, WrongAppendedOffsets) {
    WriteOptions o;
    o.enc = Enc::AppendedRaw;
    const std::string good = tiny(o);
    ASSERT_TRUE(load_text(good).ok());
    std::string past = good;
    past.replace(past.find("offset=\"0\""), 10, "offset=\"99999\"");
    auto r = load_text(past);
    EXPECT_HAS(error_of(r), "mem.vtu: byte ");
    EXPECT_HAS(error_of(r), "offset 99999 is past the end of the appended data");
    std::string shifted = good;
    shifted.replace(shifted.find("offset=\"0\""), 10, "offset=\"4\"");
    EXPECT_HAS(error_of(load_text(shifted)), "DataArray 'T' (line 6): the header declares");
    std::string negative = good;
    negative.replace(negative.find("offset=\"0\""), 10, "offset=\"-8\"");
    EXPECT_HAS(error_of(load_text(negative)), "mem.vtu:6: offset must be a non-negative integer");
    std::string noappended = good.substr(0, good.find("<AppendedData")) + "</VTKFile>\n";
    EXPECT_HAS(error_of(load_text(noappended)), "there is no <AppendedData>");
}

TEST(VtuLoader, DecompressionSizeMismatch) {
    const std::string pts = unit_tet_points();  // 48 bytes
    const std::string zattr = " compressor=\"vtkZLibDataCompressor\"";
    auto zblob = [&](std::uint32_t nblocks, std::uint32_t bs, std::uint32_t last,
                     const std::vector<std::string>& blocks) {
        std::string h = u32(nblocks) + u32(bs) + u32(last), body;
        for (const auto& b : blocks) {
            h += u32(static_cast<std::uint32_t>(b.size()));
            body += b;
        }
        return encode_base64(h) + encode_base64(body);
    };
    // Correct: two blocks of 24.
    auto ok = load_text(
        one_tet(points_binary(zblob(2, 24, 0, {deflate(pts.substr(0, 24)), deflate(pts.substr(24))})), zattr));
    ASSERT_TRUE(ok.ok()) << error_of(ok);
    EXPECT_EQ(ok->positions[1], glm::dvec3(1, 0, 0));
    // Block 0 inflates to 20 bytes but is declared as 24.
    auto shorter = load_text(one_tet(
        points_binary(zblob(2, 24, 0, {deflate(pts.substr(0, 20)), deflate(pts.substr(24))})), zattr));
    EXPECT_HAS(error_of(shorter), "block 0 decompressed to 20 bytes, but the header declares 24");
    // Block 0 inflates to more than its declared 24 bytes: stopped, not grown.
    auto longer = load_text(one_tet(
        points_binary(zblob(2, 24, 0, {deflate(pts.substr(0, 30)), deflate(pts.substr(24))})), zattr));
    EXPECT_HAS(error_of(longer), "block 0: does not fit the declared size");
    // Header total disagrees with the array size.
    auto total = load_text(one_tet(points_binary(zblob(1, 64, 40, {deflate(pts.substr(0, 40))})), zattr));
    EXPECT_HAS(error_of(total), "declares 40 uncompressed bytes, expected 48");
    // Corrupt zlib data.
    std::string junk = deflate(pts);
    junk[junk.size() / 2] ^= 0x55;
    junk[2] ^= 0x7f;
    auto corrupt = load_text(one_tet(points_binary(zblob(1, 48, 0, {junk})), zattr));
    EXPECT_HAS(error_of(corrupt), "block 0");
    // A compressed size past the data.
    std::string h = u32(1) + u32(48) + u32(0) + u32(5000);
    auto past = load_text(one_tet(points_binary(encode_base64(h) + encode_base64(deflate(pts))), zattr));
    EXPECT_HAS(error_of(past), "ends past the end of the file");
}

TEST(VtuLoader, DecompressionBombIsRefusedBeforeAllocating) {
    // 10^8 points = 1.2 GB of Float32, claimed from a few compressed bytes.
    const std::string z = deflate(std::string(100, '\0'));
    std::string h = u32(1) + u32(1200000000) + u32(0) + u32(static_cast<std::uint32_t>(z.size()));
    std::string text =
        one_tet(points_binary(encode_base64(h) + encode_base64(z)), " compressor=\"vtkZLibDataCompressor\"");
    text.replace(text.find("NumberOfPoints=\"4\""), 18, "NumberOfPoints=\"100000000\"");
    auto r = load_text(text);
    EXPECT_HAS(error_of(r), "more than zlib can produce");
}

// Numbers in an ascii DataArray are split by the text formats' white space
// (core/Tokenizer.hpp: all six of the C locale, \v and \f too, as the
// legacy reader and the ASCII mesh formats do), not only by the four
// bytes of XML's S production.
TEST(VtuLoader, AsciiArraysSplitOnEveryAsciiWhiteSpace) {
    auto r = load_text(one_tet(points_ascii("0\v0\f0 1\t0\r\n0\n0 1 0 0 0 1")));
    ASSERT_TRUE(r.ok()) << error_of(r);
    ASSERT_EQ(r->vertex_count(), 4u);
    EXPECT_EQ(r->positions[1], glm::dvec3(1, 0, 0));
    EXPECT_EQ(r->positions[3], glm::dvec3(0, 0, 1));
    // A value's line is counted from the newlines before it, whatever else
    // separates the numbers.
    auto bad = load_text(one_tet(points_ascii("0\v0\f0\n1 x 0 0 1 0 0 0 1")));
    EXPECT_HAS(error_of(bad), "mem.vtu:6: expected a number for Points value 4, got 'x'");
}

TEST(VtuLoader, UnknownTypes) {
    auto t = load_text(one_tet("<DataArray type=\"Float16\" NumberOfComponents=\"3\" format=\"ascii\">0</DataArray>"));
    EXPECT_HAS(error_of(t), "mem.vtu:5: DataArray '' has unknown type 'Float16'");
    std::string cell = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    cell.replace(cell.find(">10<"), 4, ">99<");
    EXPECT_HAS(error_of(load_text(cell)), "mem.vtu:10: cell 0 has unknown VTK cell type 99");
    std::string quad = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    quad.replace(quad.find(">10<"), 4, ">37<");
    EXPECT_HAS(error_of(load_text(quad)), "(triquadratic pyramid, VTK type 37) is not supported");
    auto fmt = load_text(one_tet("<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"hex\">0</DataArray>"));
    EXPECT_HAS(error_of(fmt), "unknown format 'hex'");
    auto poly = load_text("<VTKFile type=\"PolyData\"><PolyData/></VTKFile>");
    EXPECT_HAS(error_of(poly), "mem.vtu:1: VTKFile type 'PolyData' is not supported");
    auto hdr = load_text(one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"), " header_type=\"UInt16\""));
    EXPECT_HAS(error_of(hdr), "header_type must be UInt32 or UInt64");
    auto lz4 = load_text(one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"), " compressor=\"vtkLZ4DataCompressor\""));
    EXPECT_HAS(error_of(lz4), "'vtkLZ4DataCompressor' is not supported");
    auto bo = load_text("<VTKFile type=\"UnstructuredGrid\" byte_order=\"Middle\"/>");
    EXPECT_HAS(error_of(bo), "byte_order must be");
}

TEST(VtuLoader, MissingPointsCellsAndPieces) {
    std::string text = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    const std::string no_points = text.substr(0, text.find("<Points>")) + text.substr(text.find("<Cells>"));
    EXPECT_HAS(error_of(load_text(no_points)), "mem.vtu:3: <Piece> has NumberOfPoints 4 but no <Points>");
    std::string no_conn = text;
    no_conn.replace(no_conn.find("Name=\"connectivity\""), 19, "Name=\"conn\"");
    EXPECT_HAS(error_of(load_text(no_conn)), "<Cells> has no DataArray named 'connectivity'");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid/></VTKFile>")),
               "has no <Piece>");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"UnstructuredGrid\"/>")), "has no <UnstructuredGrid>");
    EXPECT_HAS(error_of(load_text("<Foo/>")), "the root element is <Foo>");
    std::string no_count = text;
    no_count.replace(no_count.find("NumberOfCells=\"1\""), 17, "");
    EXPECT_HAS(error_of(load_text(no_count)), "mem.vtu:3: <Piece> has no NumberOfCells attribute");
}

TEST(VtuLoader, XmlStructureErrorsNameTheLine) {
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n</Piece>\n</VTKFile>")),
               "mem.vtu:3: end tag </Piece> does not match <UnstructuredGrid> opened at line 2");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n")),
               "<UnstructuredGrid> opened at line 2 is not closed");
    EXPECT_HAS(error_of(load_text("<?xml version=\"1.0\"?>\n<!DOCTYPE x [<!ENTITY a \"aaaa\">]>\n<VTKFile/>")),
               "mem.vtu:2: DOCTYPE");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"a\" type=\"b\"/>")), "duplicate attribute 'type'");
    EXPECT_HAS(error_of(load_text("<VTKFile type=UnstructuredGrid/>")), "must be quoted");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"UnstructuredGrid\"/>\njunk")), "mem.vtu:2: content after the root");
    EXPECT_HAS(error_of(load_text("<VTKFile/><VTKFile/>")), "more than one root element");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"&bogus;\"/>")), "invalid character reference");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"a\"x=\"b\"/>")), "expected whitespace before an attribute");
    EXPECT_HAS(error_of(load_text("<VTKFile\n\n type=\"a\" <")), "mem.vtu:3:");
    EXPECT_HAS(error_of(load_text("")), "no root element");
    EXPECT_HAS(error_of(load_text("<!-- never closed")), "unterminated comment");
    std::string attrs;
    for (int i = 0; i < 65; ++i) attrs += " a" + std::to_string(i) + "=\"\"";
    EXPECT_HAS(error_of(load_text("<VTKFile" + attrs + "/>")), "has more than 64 attributes");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"" + std::string(60000, '&') + "\"/>")),
               "invalid character reference");
    std::string deep;
    for (int i = 0; i < 100; ++i) deep += "<a>";
    EXPECT_HAS(error_of(load_text(deep)), "nested more than");
    std::string many;
    for (int i = 0; i < 70000; ++i) many += "<a/>";
    EXPECT_HAS(error_of(load_text("<r>" + many + "</r>")), "more than 65536 XML elements");
    EXPECT_HAS(error_of(load_text(
                   "<VTKFile type=\"UnstructuredGrid\"><AppendedData encoding=\"raw\">xx</AppendedData></VTKFile>")),
               "must start with '_'");
    EXPECT_HAS(error_of(load_text("<VTKFile type=\"UnstructuredGrid\"><AppendedData encoding=\"raw\">_xx")),
               "<AppendedData> is not closed");
}

TEST(VtuLoader, NonFiniteAndOutOfRangeValues) {
    auto nan = load_text(one_tet(points_ascii("0 0 0\n1 0 0\n0 nan 0\n0 0 1")));
    EXPECT_HAS(error_of(nan), "mem.vtu:7: Points value 7 is not finite");
    std::string inf_bin;
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, std::numeric_limits<float>::infinity(), 0.f, 0.f, 0.f, 1.f})
        put(inf_bin, v, false);
    auto inf = load_text(one_tet(points_binary(encode_base64(u32(48)) + encode_base64(inf_bin))));
    EXPECT_HAS(error_of(inf), "mem.vtu:5: Points value 7 is not finite");
    std::string range = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    range.replace(range.find(">0 1 2 3<"), 9, ">0 1 2 4<");
    EXPECT_HAS(error_of(load_text(range)), "mem.vtu:8: cell 0 point 3 is 4, but there are only 4 points");
    std::string neg = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    neg.replace(neg.find(">0 1 2 3<"), 9, ">0 -1 2 3<");
    EXPECT_HAS(error_of(load_text(neg)), "cell 0 point 1 is -1");
    std::string offs = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    offs.replace(offs.find(">4<"), 3, ">-4<");
    EXPECT_HAS(error_of(load_text(offs)), "mem.vtu:9: offsets value 0 (-4) is negative");
    auto scal = load_text(write_vtu({{"Points", "Float32", "Points", 3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}},
                                     {"Cells", "Int32", "connectivity", 1, {0, 1, 2, 3}},
                                     {"Cells", "Int32", "offsets", 1, {4}},
                                     {"Cells", "UInt8", "types", 1, {10}},
                                     {"PointData", "Float64", "s", 1, {1, 2, std::nan(""), 4}}},
                                    4, 1, {.enc = Enc::AppendedRaw}));
    // A NaN in the selected scalar names the array and the first vertex.
    EXPECT_HAS(error_of(scal), "mem.vtu: the selected scalar 's' is not finite at vertex 2");
    // In an array that is not selected it does not stop loading.
    const std::vector<ArraySpec> two = {{"Points", "Float32", "Points", 3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}},
                                       {"Cells", "Int32", "connectivity", 1, {0, 1, 2, 3}},
                                       {"Cells", "Int32", "offsets", 1, {4}},
                                       {"Cells", "UInt8", "types", 1, {10}},
                                       {"PointData", "Float64", "good", 1, {1, 2, 3, 4}},
                                       {"PointData", "Float64", "s", 1, {1, 2, std::nan(""), 4}}};
    auto other = load_text(write_vtu(two, 4, 1, {.enc = Enc::AppendedRaw}));
    ASSERT_TRUE(other.ok()) << error_of(other);
    EXPECT_EQ(other->scalars[other->active_scalar].name, "good");
}

TEST(VtuLoader, CountsLargerThanTheDataAreRejected) {
    std::string text = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    text.replace(text.find("NumberOfPoints=\"4\""), 18, "NumberOfPoints=\"1000000000\"");
    EXPECT_HAS(error_of(load_text(text)), "mem.vtu:5: Points: 3000000000 values expected, but the text has");
    std::string short_text = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0"));
    EXPECT_HAS(error_of(load_text(short_text)), "mem.vtu:5: Points: 12 values expected, but the text has 21 bytes");
    std::string few = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0\n    "));
    EXPECT_HAS(error_of(load_text(few)), "mem.vtu:6: Points: only 11 of 12 values");
    std::string more = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1 5"));
    EXPECT_HAS(error_of(load_text(more)), "more than the 12 values expected");
    std::string huge = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    huge.replace(huge.find("NumberOfPoints=\"4\""), 18, "NumberOfPoints=\"99999999999\"");
    EXPECT_HAS(error_of(load_text(huge)), "NumberOfPoints 99999999999 is too large");
    WriteOptions o;
    o.enc = Enc::AppendedRaw;
    std::string raw = tiny(o);
    raw.replace(raw.find("NumberOfPoints=\"10\""), 19, "NumberOfPoints=\"100000\"");
    EXPECT_HAS(error_of(load_text(raw)), "the header declares 120 bytes, expected 1200000");
}

TEST(VtuLoader, ZeroTets) {
    std::string tri = one_tet(points_ascii("0 0 0 1 0 0 0 1 0 0 0 1"));
    tri.replace(tri.find(">0 1 2 3<"), 9, ">0 1 2<");
    tri.replace(tri.find(">4<"), 3, ">3<");
    tri.replace(tri.find(">10<"), 4, ">5<");
    auto r = load_text(tri);
    EXPECT_HAS(error_of(r), "mem.vtu: no 3D cells (1 cells of lower dimension were skipped)");
}

TEST(VtuLoader, EveryPrefixOfEachEncodingFailsCleanly) {
    for (Enc enc : {Enc::Base64, Enc::AppendedRaw, Enc::AppendedBase64}) {
        WriteOptions o;
        o.enc = enc;
        o.zlib = true;
        const std::string full = tiny(o);
        for (std::size_t cut = 0; cut + 1 < full.size(); cut += 5) {
            auto r = load_text(full.substr(0, cut));
            ASSERT_FALSE(r.ok()) << "cut " << cut;
            EXPECT_HAS(error_of(r), "mem.vtu");
        }
    }
}
