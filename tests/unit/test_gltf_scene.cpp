// glTF context scenes: world-space meshes under a node hierarchy, cameras
// and their conversion to the engine's CameraDesc, camera animation
// (LINEAR with slerp, STEP, CUBICSPLINE, animated ancestors), and errors
// that name the file and the glTF element. Every file is written by the
// test itself (JSON with a data: URI or a .bin beside it, and a .glb built
// byte by byte).
#include "scene/Camera.hpp"
#include "scene/GltfScene.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <source_location>
#include <string>
#include <unistd.h>
#include <vector>

namespace ptvk {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

constexpr double k_eps = 1e-6;  // float data in the files
const double k_s45 = std::sqrt(0.5);

std::string base64(const std::string& bytes) {
    static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (unsigned(static_cast<unsigned char>(bytes[i])) << 16) |
                           (unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8) |
                           unsigned(static_cast<unsigned char>(bytes[i + 2]));
        for (int s = 18; s >= 0; s -= 6) out += abc[(v >> s) & 63u];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        unsigned v = unsigned(static_cast<unsigned char>(bytes[i])) << 16;
        if (rest == 2) v |= unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8;
        out += abc[(v >> 18) & 63u];
        out += abc[(v >> 12) & 63u];
        out += rest == 2 ? abc[(v >> 6) & 63u] : '=';
        out += '=';
    }
    return out;
}

// Builds one glTF document with one binary buffer.
struct GltfBuilder {
    std::string bin;
    json doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", json::array()}, {"accessors", json::array()}};

    int add_view(const void* data, std::size_t bytes, std::size_t stride = 0) {
        while (bin.size() % 4 != 0) bin.push_back('\0');  // §3.6.2.4 alignment
        json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
        if (stride != 0) v["byteStride"] = stride;
        bin.append(static_cast<const char*>(data), bytes);
        doc["bufferViews"].push_back(v);
        return static_cast<int>(doc["bufferViews"].size()) - 1;
    }
    int add_accessor(int view, int component_type, std::size_t count, const char* type, std::size_t offset = 0) {
        doc["accessors"].push_back(
            {{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}, {"byteOffset", offset}});
        return static_cast<int>(doc["accessors"].size()) - 1;
    }
    int floats(const std::vector<float>& v, const char* type, std::size_t comps) {
        const int view = add_view(v.data(), v.size() * sizeof(float));
        return add_accessor(view, 5126, v.size() / comps, type);
    }
    int vec3(const std::vector<glm::dvec3>& v) {
        std::vector<float> f;
        for (const auto& p : v) f.insert(f.end(), {float(p.x), float(p.y), float(p.z)});
        return floats(f, "VEC3", 3);
    }
    int vec4(const std::vector<glm::dvec4>& v) {
        std::vector<float> f;
        for (const auto& p : v) f.insert(f.end(), {float(p.x), float(p.y), float(p.z), float(p.w)});
        return floats(f, "VEC4", 4);
    }
    int scalars(const std::vector<float>& v) { return floats(v, "SCALAR", 1); }
    int u8(const std::vector<std::uint8_t>& v) { return add_accessor(add_view(v.data(), v.size()), 5121, v.size(), "SCALAR"); }
    int u16(const std::vector<std::uint16_t>& v) {
        return add_accessor(add_view(v.data(), v.size() * 2), 5123, v.size(), "SCALAR");
    }
    int u32(const std::vector<std::uint32_t>& v) {
        return add_accessor(add_view(v.data(), v.size() * 4), 5125, v.size(), "SCALAR");
    }

    std::string padded_bin() const {
        std::string b = bin;
        while (b.size() % 4 != 0) b.push_back('\0');
        return b;
    }
    // .gltf text with the buffer as a data: URI.
    std::string embedded() const {
        json d = doc;
        const std::string b = padded_bin();
        if (b.empty()) return d.dump(1);  // no binary data: no buffer (byteLength must be >= 1)
        d["buffers"] = json::array({{{"byteLength", b.size()}, {"uri", "data:application/octet-stream;base64," + base64(b)}}});
        return d.dump(1);
    }
    // .gltf text naming `uri`, plus the bytes that file should hold.
    std::string external(const std::string& uri) const {
        json d = doc;
        d["buffers"] = json::array({{{"byteLength", padded_bin().size()}, {"uri", uri}}});
        return d.dump(1);
    }
    // A .glb (glTF 2.0 §4.4), byte by byte: header, JSON chunk, BIN chunk.
    std::string glb() const {
        json d = doc;
        const std::string b = padded_bin();
        d["buffers"] = json::array({{{"byteLength", b.size()}}});
        std::string js = d.dump();
        while (js.size() % 4 != 0) js.push_back(' ');  // §4.4.3.2: JSON is padded with spaces
        std::string out;
        auto u32le = [&out](std::uint32_t v) {
            for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
        };
        const std::uint32_t total = static_cast<std::uint32_t>(12 + 8 + js.size() + 8 + b.size());
        out += "glTF";
        u32le(2);
        u32le(total);
        u32le(static_cast<std::uint32_t>(js.size()));
        out += "JSON";
        out += js;
        u32le(static_cast<std::uint32_t>(b.size()));
        out.append("BIN\0", 4);
        out += b;
        return out;
    }
};

class GltfSceneTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / ("ptvk_gltf_" + std::to_string(::getpid())) / info->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& bytes) const {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << bytes;
        return p.string();
    }
    Result<GltfScene> load_text(const std::string& text, const std::string& name = "scene.gltf") {
        return load_gltf(write(name, text));
    }
    fs::path dir_;
};

// The unit quad in z = 0 (counter-clockwise seen from +Z), two triangles.
const std::vector<glm::dvec3> k_quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

json quad_mesh(int pos, int indices, int normals = -1, int material = -1) {
    json prim = {{"attributes", {{"POSITION", pos}}}, {"indices", indices}};
    if (normals >= 0) prim["attributes"]["NORMAL"] = normals;
    if (material >= 0) prim["material"] = material;
    return {{"name", "quad"}, {"primitives", json::array({prim})}};
}

glm::dvec4 ry(double deg) {  // rotation about +Y as glTF (x, y, z, w)
    const double h = glm::radians(deg) / 2;
    return {0.0, std::sin(h), 0.0, std::cos(h)};
}

glm::dmat4 trs(const glm::dvec3& t, const glm::dvec4& q, const glm::dvec3& s = glm::dvec3(1.0)) {
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(glm::dquat(q.w, q.x, q.y, q.z)) *
           glm::scale(glm::dmat4(1.0), s);
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double eps = k_eps) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

void expect_near(const glm::dmat4& a, const glm::dmat4& b, double eps = k_eps) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "column " << c << " row " << r;
}

void expect_error(const Result<GltfScene>& r, const std::vector<std::string>& parts,
                  const std::source_location where = std::source_location::current()) {
    ASSERT_FALSE(r.ok()) << "line " << where.line() << ": loaded although it should fail";
    for (const std::string& p : parts)
        EXPECT_NE(r.error().message.find(p), std::string::npos) << "line " << where.line() << ": " << r.error().message;
}

// ------------------------------------------------------------ meshes

TEST_F(GltfSceneTest, QuadUnderTranslatedRotatedParentIsInWorldSpace) {
    GltfBuilder b;
    const int pos = b.vec3(k_quad);
    const int nrm = b.vec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int idx = b.u16({0, 1, 2, 0, 2, 3});
    b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 0.8}}}}}};
    b.doc["meshes"] = {quad_mesh(pos, idx, nrm, 0)};
    const glm::dvec4 q = ry(90);
    b.doc["nodes"] = {{{"translation", {10, 20, 30}}, {"rotation", {q.x, q.y, q.z, q.w}}, {"children", {1}}},
                      {{"mesh", 0}, {"translation", {0, 0, 1}}, {"scale", {2, 2, 2}}}};
    b.doc["scenes"] = {{{"nodes", {0}}}};
    b.doc["scene"] = 0;
    auto r = load_text(b.embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->meshes.size(), 1u);
    const GltfMesh& m = r->meshes[0];
    EXPECT_EQ(m.name, "quad");
    EXPECT_EQ(m.node, 1u);
    ASSERT_EQ(m.positions.size(), 4u);
    ASSERT_EQ(m.normals.size(), 4u);
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    // child: 2p + (0,0,1); parent: Ry(90) maps (x,y,z) to (z,y,-x), then +(10,20,30).
    for (std::size_t i = 0; i < 4; ++i) {
        const glm::dvec3 c = 2.0 * k_quad[i] + glm::dvec3(0, 0, 1);
        expect_near(m.positions[i], glm::dvec3(c.z, c.y, -c.x) + glm::dvec3(10, 20, 30));
        expect_near(m.normals[i], {1, 0, 0});
    }
    // Counter-clockwise front faces agree with the normals.
    const glm::dvec3 face = glm::cross(m.positions[1] - m.positions[0], m.positions[2] - m.positions[0]);
    EXPECT_GT(glm::dot(face, m.normals[0]), 0.0);
    EXPECT_NEAR(m.base_colour.x, 0.2, 1e-12);
    EXPECT_NEAR(m.base_colour.w, 0.8, 1e-12);
    expect_near(r->bounds.min, {11, 20, 28});
    expect_near(r->bounds.max, {11, 22, 30});
    EXPECT_EQ(r->triangle_count(), 2u);
    EXPECT_TRUE(r->cameras.empty());
}

TEST_F(GltfSceneTest, MissingNormalsGiveFlatNormalsAndMirroringKeepsFrontFaces) {
    GltfBuilder b;
    const int pos = b.vec3(k_quad);
    const int idx = b.u16({0, 1, 2, 0, 2, 3});
    b.doc["meshes"] = {quad_mesh(pos, idx)};
    b.doc["nodes"] = {{{"mesh", 0}, {"scale", {-1, 1, 1}}}};  // determinant < 0: clockwise in world (§3.7.2.1)
    auto r = load_text(b.embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->meshes.size(), 1u);
    const GltfMesh& m = r->meshes[0];
    // Flat normals need one vertex per triangle corner.
    ASSERT_EQ(m.positions.size(), 6u);
    ASSERT_EQ(m.indices.size(), 6u);
    for (std::size_t t = 0; t < 6; t += 3) {
        const glm::dvec3 a = m.positions[m.indices[t]];
        const glm::dvec3 bb = m.positions[m.indices[t + 1]];
        const glm::dvec3 c = m.positions[m.indices[t + 2]];
        // The mirrored quad still faces +Z, and its winding was swapped to match.
        expect_near(glm::normalize(glm::cross(bb - a, c - a)), {0, 0, 1});
        for (std::size_t k = 0; k < 3; ++k) expect_near(m.normals[m.indices[t + k]], {0, 0, 1});
        EXPECT_LE(a.x, 0.0);
    }
    expect_near(r->bounds.min, {-1, 0, 0});
    expect_near(r->bounds.max, {0, 1, 0});
}

TEST_F(GltfSceneTest, NonUniformScaleTransformsNormalsByTheInverseTranspose) {
    GltfBuilder b;
    const glm::dvec3 n = glm::normalize(glm::dvec3(0, -1, 1));  // the plane through the three points
    const int pos = b.vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 1}});
    const int nrm = b.vec3({n, n, n});
    b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}}}}}};
    b.doc["nodes"] = {{{"mesh", 0}, {"scale", {1, 2, 1}}}};
    auto r = load_text(b.embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->meshes.size(), 1u);
    const GltfMesh& m = r->meshes[0];
    expect_near(m.positions[2], {0, 2, 1});
    // Still perpendicular to the scaled triangle: (0, -1, 2) / sqrt(5), not
    // the scaled normal's direction (0, -2, 1) / sqrt(5).
    const glm::dvec3 face = glm::normalize(glm::cross(m.positions[1] - m.positions[0], m.positions[2] - m.positions[0]));
    expect_near(face, glm::normalize(glm::dvec3(0, -1, 2)));
    for (const glm::dvec3& v : m.normals) expect_near(v, face);
}

TEST_F(GltfSceneTest, StripsFansAndEveryIndexTypeBecomeTriangleLists) {
    GltfBuilder b;
    const int pos = b.vec3(k_quad);
    const int nrm = b.vec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int fan_idx = b.u8({0, 1, 2, 3});
    const int list_idx = b.u32({3, 2, 1});
    json attrs = {{"POSITION", pos}, {"NORMAL", nrm}};
    b.doc["meshes"] = {{{"primitives",
                         {{{"attributes", attrs}, {"mode", 5}},  // non-indexed strip
                          {{"attributes", attrs}, {"mode", 6}, {"indices", fan_idx}},
                          {{"attributes", attrs}, {"indices", list_idx}}}}}};
    b.doc["nodes"] = {{{"mesh", 0}}};
    auto r = load_text(b.embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->meshes.size(), 3u);
    // §3.7.2.1: strip triangle i = {i, i+1+i%2, i+2-i%2}; fan triangle i = {i+1, i+2, 0}.
    EXPECT_EQ(r->meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2}));
    EXPECT_EQ(r->meshes[1].indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));
    EXPECT_EQ(r->meshes[2].indices, (std::vector<std::uint32_t>{3, 2, 1}));
    EXPECT_EQ(r->meshes[1].primitive, 1u);
    EXPECT_EQ(r->meshes[0].name, "meshes[0]");
    // No material: the default material's white (§3.9.6).
    EXPECT_EQ(r->meshes[2].base_colour, glm::dvec4(1.0));
}

TEST_F(GltfSceneTest, GlbWithInterleavedStrideAndExternalBinBothLoad) {
    GltfBuilder b;
    // Interleaved position + normal, 24 bytes a vertex, in one strided view.
    std::vector<float> inter;
    for (const auto& p : k_quad) inter.insert(inter.end(), {float(p.x), float(p.y), float(p.z), 0.f, 0.f, 1.f});
    const int view = b.add_view(inter.data(), inter.size() * 4, 24);
    const int pos = b.add_accessor(view, 5126, 4, "VEC3", 0);
    const int nrm = b.add_accessor(view, 5126, 4, "VEC3", 12);
    const int idx = b.u32({0, 1, 2, 0, 2, 3});
    b.doc["meshes"] = {quad_mesh(pos, idx, nrm)};
    b.doc["nodes"] = {{{"mesh", 0}, {"translation", {0, 0, -5}}}};

    auto check = [](const Result<GltfScene>& r) {
        ASSERT_TRUE(r.ok()) << r.error().message;
        ASSERT_EQ(r->meshes.size(), 1u);
        const GltfMesh& m = r->meshes[0];
        ASSERT_EQ(m.positions.size(), 4u);
        for (std::size_t i = 0; i < 4; ++i) {
            expect_near(m.positions[i], k_quad[i] + glm::dvec3(0, 0, -5));
            expect_near(m.normals[i], {0, 0, 1});
        }
    };
    check(load_gltf(write("scene.glb", b.glb())));
    // A .bin beside the .gltf, its name percent-encoded in the URI.
    write("my quad.bin", b.padded_bin());
    check(load_text(b.external("my%20quad.bin")));
}

// ------------------------------------------------------------ cameras

TEST_F(GltfSceneTest, CameraNodesGiveEyeForwardUpAndProjection) {
    GltfBuilder b;
    b.doc["cameras"] = {
        {{"name", "main"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"aspectRatio", 1.5}, {"znear", 0.1}, {"zfar", 100}}}},
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 1.5}, {"znear", 0.5}, {"zfar", 50}}}}};
    const glm::dvec4 q = ry(90);
    b.doc["nodes"] = {{{"name", "head"}, {"camera", 0}, {"translation", {1, 2, 3}}, {"rotation", {q.x, q.y, q.z, q.w}}},
                      {{"translation", {0, 10, 0}}, {"children", {2}}},
                      {{"name", "top"}, {"camera", 1}, {"translation", {0, 0, 4}}}};
    auto r = load_text(b.embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->cameras.size(), 2u);
    ASSERT_EQ(r->find_camera("main"), std::optional<std::size_t>(0));
    ASSERT_EQ(r->find_camera("top"), std::optional<std::size_t>(1));
    EXPECT_EQ(r->find_camera("head"), std::optional<std::size_t>(0));  // by its node's name
    EXPECT_EQ(r->cameras[0].name, "main");
    EXPECT_FALSE(r->find_camera("nope").has_value());

    const GltfCamera& c = r->cameras[0];
    EXPECT_FALSE(c.ortho);
    EXPECT_EQ(c.node, 0u);
    EXPECT_DOUBLE_EQ(c.yfov_rad, 0.8);
    EXPECT_DOUBLE_EQ(c.aspect, 1.5);
    const CameraDesc d = camera_desc_from_gltf(c, c.world);
    EXPECT_EQ(d.projection, Projection::Perspective);
    ASSERT_TRUE(d.eye && d.target);
    expect_near(*d.eye, {1, 2, 3});
    // Local -Z turned 90 degrees about +Y is world -X (§3.10.1).
    expect_near(glm::normalize(*d.target - *d.eye), {-1, 0, 0});
    expect_near(d.up, {0, 1, 0});
    EXPECT_NEAR(d.fov_y_deg, 0.8 * 180.0 / glm::pi<double>(), 1e-9);
    EXPECT_DOUBLE_EQ(d.near_plane, 0.1);
    EXPECT_DOUBLE_EQ(d.far_plane, 100.0);
    // Through the engine's camera: the view matrix undoes the camera node's transform.
    Bounds bounds{{-1, -1, -1}, {1, 1, 1}};
    const CameraState st = make_camera(d, bounds, glm::dvec3(0.0), 1.5);
    expect_near(st.view * c.world, glm::dmat4(1.0));

    const GltfCamera& o = r->cameras[1];
    EXPECT_TRUE(o.ortho);
    EXPECT_EQ(o.node, 2u);
    const CameraDesc od = camera_desc_from_gltf(o, o.world);
    EXPECT_EQ(od.projection, Projection::Orthographic);
    expect_near(*od.eye, {0, 10, 4});  // the parent's translation applies
    expect_near(glm::normalize(*od.target - *od.eye), {0, 0, -1});
    EXPECT_DOUBLE_EQ(od.ortho_height, 3.0);
    EXPECT_DOUBLE_EQ(od.near_plane, 0.5);
    EXPECT_DOUBLE_EQ(od.far_plane, 50.0);
    EXPECT_TRUE(r->camera_tracks.empty());
}

// ------------------------------------------------------------ animation

// A camera (node 1) under a rig (node 0), with these animations:
//  0 "fly":  camera translation + rotation, LINEAR, 3 keys at t = 0, 1, 3
//  1 "jump": camera translation, STEP, the same keys
//  2 "rig":  rig translation LINEAR at t = 0, 2, camera rotation at 0, 1, 3
//  3 "spline": camera translation, CUBICSPLINE at t = 0, 2
GltfBuilder animated_camera() {
    GltfBuilder b;
    const int t3 = b.scalars({0, 1, 3});
    const int t2 = b.scalars({0, 2});
    const int trans = b.vec3({{0, 0, 0}, {2, 0, 0}, {2, 4, 0}});
    // The last key is Ry(180) with the sign that makes plain interpolation
    // take the long way round; slerp must take the short one.
    const int rot = b.vec4({ry(0), ry(90), {0, -1, 0, 0}});
    const int rig = b.vec3({{0, 0, 5}, {4, 0, 5}});
    const int spline = b.vec3({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {4, 0, 0}, {0, 0, 0}});
    b.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.01}}}}};
    b.doc["nodes"] = {{{"name", "rig"}, {"translation", {0, 0, 5}}, {"children", {1}}}, {{"name", "cam"}, {"camera", 0}}};
    auto channel = [](int sampler, int node, const char* path) {
        return json{{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}};
    };
    auto sampler = [](int in, int out, const char* interp) {
        return json{{"input", in}, {"output", out}, {"interpolation", interp}};
    };
    b.doc["animations"] = {
        {{"name", "fly"},
         {"channels", {channel(0, 1, "translation"), channel(1, 1, "rotation")}},
         {"samplers", {sampler(t3, trans, "LINEAR"), sampler(t3, rot, "LINEAR")}}},
        {{"name", "jump"}, {"channels", {channel(0, 1, "translation")}}, {"samplers", {sampler(t3, trans, "STEP")}}},
        {{"name", "rig"},
         {"channels", {channel(0, 0, "translation"), channel(1, 1, "rotation")}},
         {"samplers", {sampler(t2, rig, "LINEAR"), sampler(t3, rot, "LINEAR")}}},
        {{"name", "spline"},
         {"channels", {channel(0, 1, "translation")}},
         {"samplers", {sampler(t2, spline, "CUBICSPLINE")}}}};
    return b;
}

TEST_F(GltfSceneTest, LinearAnimationInterpolatesAndSlerpsBetweenThreeKeyframes) {
    auto r = load_text(animated_camera().embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->cameras.size(), 1u);
    ASSERT_EQ(r->camera_tracks.size(), 4u);
    const CameraTrack* t = r->track_for(0, "fly");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->animation, 0u);
    EXPECT_EQ(t->keyframe_times(), (std::vector<double>{0, 1, 3}));
    const glm::dmat4 rig = trs({0, 0, 5}, ry(0));
    // At the keys.
    expect_near(t->world_at(0), rig * trs({0, 0, 0}, ry(0)));
    expect_near(t->world_at(1), rig * trs({2, 0, 0}, ry(90)));
    expect_near(t->world_at(3), rig * trs({2, 4, 0}, ry(180)));
    // Between them: translation is linear, rotation the short slerp.
    expect_near(t->world_at(0.5), rig * trs({1, 0, 0}, ry(45)));
    expect_near(t->world_at(2), rig * trs({2, 2, 0}, ry(135)));
    // Held outside the keys.
    expect_near(t->world_at(-1), t->world_at(0));
    expect_near(t->world_at(10), t->world_at(3));
    // The camera at a frame: forward is local -Z turned by Ry(45).
    const CameraDesc d = camera_desc_from_gltf(r->cameras[0], t->world_at(0.5));
    expect_near(*d.eye, {1, 0, 5});
    expect_near(glm::normalize(*d.target - *d.eye), {-k_s45, 0, -k_s45});
    EXPECT_NEAR(d.fov_y_deg, glm::degrees(0.7), 1e-9);
    // The rest pose is unanimated.
    expect_near(r->cameras[0].world, rig);
}

TEST_F(GltfSceneTest, StepAnimationHoldsEachKeyUntilTheNext) {
    auto r = load_text(animated_camera().embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    const CameraTrack* t = r->track_for(0, "jump");
    ASSERT_NE(t, nullptr);
    auto eye = [&](double time) { return glm::dvec3(t->world_at(time)[3]); };
    expect_near(eye(0.0), {0, 0, 5});
    expect_near(eye(0.99), {0, 0, 5});
    expect_near(eye(1.0), {2, 0, 5});
    expect_near(eye(2.9), {2, 0, 5});
    expect_near(eye(3.0), {2, 4, 5});
}

TEST_F(GltfSceneTest, AnimatedAncestorMovesTheCameraAndKeyTimesAreTheUnion) {
    auto r = load_text(animated_camera().embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    const CameraTrack* t = r->track_for(0, "rig");
    ASSERT_NE(t, nullptr);
    ASSERT_EQ(t->path.size(), 2u);
    EXPECT_EQ(t->path[0].node, 0u);
    EXPECT_EQ(t->keyframe_times(), (std::vector<double>{0, 1, 2, 3}));
    expect_near(t->world_at(1), trs({2, 0, 5}, ry(0)) * trs({0, 0, 0}, ry(90)));
    expect_near(t->world_at(2.5), trs({4, 0, 5}, ry(0)) * trs({0, 0, 0}, ry(157.5)));
    // Without a name, the first track of the camera.
    EXPECT_EQ(r->track_for(0), r->track_for(0, "fly"));
    EXPECT_EQ(r->track_for(1), nullptr);
}

TEST_F(GltfSceneTest, CubicSplineFollowsTheHermiteCurve) {
    auto r = load_text(animated_camera().embedded());
    ASSERT_TRUE(r.ok()) << r.error().message;
    const CameraTrack* t = r->track_for(0, "spline");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->keyframe_times(), (std::vector<double>{0, 2}));
    auto x = [&](double time) { return t->world_at(time)[3].x; };
    EXPECT_NEAR(x(0), 0.0, k_eps);
    EXPECT_NEAR(x(2), 4.0, k_eps);
    // s = 1/2, td = 2: h10 * td * b0 + h01 * v1 = 0.125 * 2 * 1 + 0.5 * 4.
    EXPECT_NEAR(x(1), 2.25, k_eps);
    // s = 1/4: (s^3 - 2s^2 + s) * 2 * 1 + (-2s^3 + 3s^2) * 4.
    const double s = 0.25;
    EXPECT_NEAR(x(0.5), (s * s * s - 2 * s * s + s) * 2 + (-2 * s * s * s + 3 * s * s) * 4, k_eps);
}

// ------------------------------------------------------------ errors

GltfBuilder plain_quad() {
    GltfBuilder b;
    const int pos = b.vec3(k_quad);
    const int idx = b.u16({0, 1, 2, 0, 2, 3});
    b.doc["meshes"] = {quad_mesh(pos, idx)};
    b.doc["nodes"] = {{{"mesh", 0}}};
    return b;
}

TEST_F(GltfSceneTest, MissingBufferFileNamesTheBuffer) {
    auto r = load_text(plain_quad().external("nothere.bin"));
    expect_error(r, {"scene.gltf: buffers[0]: file 'nothere.bin' not found"});
}

TEST_F(GltfSceneTest, BufferTooShortForTheAccessorNamesAccessorAndView) {
    GltfBuilder b = plain_quad();
    b.doc["accessors"][0]["count"] = 5;  // 5 VEC3 floats need 60 bytes; the view holds 48
    expect_error(load_text(b.embedded()),
                 {"scene.gltf: meshes[0].primitives[0].attributes.POSITION: accessors[0]", "bufferViews[0] holds 48"});
    GltfBuilder c = plain_quad();
    c.doc["bufferViews"][1]["byteOffset"] = 4096;  // past the end of the buffer
    expect_error(load_text(c.embedded()), {"scene.gltf: bufferViews[1]: bytes [4096, ", "buffers[0]"});
    GltfBuilder d = plain_quad();
    d.doc["bufferViews"][0]["byteStride"] = 8;  // shorter than a VEC3 float
    expect_error(load_text(d.embedded()), {"scene.gltf: bufferViews[0]: byteStride 8"});
}

TEST_F(GltfSceneTest, IndexOutOfRangeNamesTheIndices) {
    GltfBuilder b;
    const int pos = b.vec3(k_quad);
    const int idx = b.u16({0, 1, 7});
    b.doc["meshes"] = {quad_mesh(pos, idx)};
    b.doc["nodes"] = {{{"mesh", 0}}};
    expect_error(load_text(b.embedded()),
                 {"scene.gltf: meshes[0].primitives[0].indices: index 7 (element 2) is out of range (4 vertices)"});
    GltfBuilder c = plain_quad();
    c.doc["meshes"][0]["primitives"][0]["indices"] = 9;  // no such accessor
    expect_error(load_text(c.embedded()), {"scene.gltf: meshes[0].primitives[0].indices: accessor 9 does not exist"});
}

TEST_F(GltfSceneTest, LinesPrimitiveIsRejectedByName) {
    GltfBuilder b = plain_quad();
    json lines = b.doc["meshes"][0]["primitives"][0];
    lines["mode"] = 1;
    b.doc["meshes"][0]["primitives"].push_back(lines);
    expect_error(load_text(b.embedded()),
                 {"scene.gltf: meshes[0].primitives[1]: mode 1 (lines) is not supported; only triangles (4)"});
}

TEST_F(GltfSceneTest, FileNotFoundAndWrongExtensionNameTheFile) {
    const std::string missing = (dir_ / "absent.gltf").string();
    expect_error(load_gltf(missing), {missing, "cannot open"});
    expect_error(load_gltf((dir_ / "mesh.obj").string()), {"mesh.obj: expected a .gltf or .glb file"});
}

TEST_F(GltfSceneTest, MalformedJsonNamesFileAndLine) {
    expect_error(load_text("{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [ {,\n"),
                 {"scene.gltf: malformed JSON", "line 3"});
    expect_error(load_text("[1, 2, 3]"), {"scene.gltf: the top level is not a JSON object"});
    expect_error(load_text(std::string(1000, '[') + std::string(1000, ']')), {"scene.gltf:1: JSON nested deeper"});
}

TEST_F(GltfSceneTest, BadGlbContainerNamesTheByte) {
    const std::string glb = plain_quad().glb();
    expect_error(load_gltf(write("cut.glb", glb.substr(0, glb.size() - 4))), {"cut.glb: byte 8: the header says"});
    std::string bad = glb;
    bad[0] = 'x';
    expect_error(load_gltf(write("magic.glb", bad)), {"magic.glb: byte 0: not a GLB file"});
    std::string bin_short = glb;
    const std::size_t bin_at = 20 + (static_cast<unsigned char>(glb[12]) | static_cast<unsigned char>(glb[13]) << 8);
    bin_short[bin_at] = static_cast<char>(static_cast<unsigned char>(bin_short[bin_at]) + 4);  // BIN length +4
    expect_error(load_gltf(write("bin.glb", bin_short)),
                 {"bin.glb: byte " + std::to_string(bin_at) + ": the BIN chunk's"});
}

TEST_F(GltfSceneTest, UnsupportedContentIsRejectedByElement) {
    GltfBuilder sparse = plain_quad();
    sparse.doc["accessors"][0]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", 1}, {"componentType", 5123}}},
        {"values", {{"bufferView", 0}}}};
    expect_error(load_text(sparse.embedded()), {"scene.gltf: meshes[0].primitives[0].attributes.POSITION: accessors[0]: sparse accessors are not supported"});

    GltfBuilder shorts = plain_quad();
    shorts.doc["accessors"][0]["componentType"] = 5122;
    expect_error(load_text(shorts.embedded()), {"accessors[0]: componentType 5122 (SHORT) is not allowed here"});

    GltfBuilder ext = plain_quad();
    ext.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    ext.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    expect_error(load_text(ext.embedded()), {"scene.gltf: extensionsRequired[0]: extension 'KHR_draco_mesh_compression'"});

    GltfBuilder odd = plain_quad();
    odd.doc["accessors"][1]["count"] = 4;  // 4 indices make no triangle list
    expect_error(load_text(odd.embedded()), {"scene.gltf: meshes[0].primitives[0]: 4 indices is not a multiple of 3"});

    GltfBuilder skin = plain_quad();
    skin.doc["nodes"][0]["skin"] = 0;
    skin.doc["skins"] = {{{"joints", {0}}}};
    expect_error(load_text(skin.embedded()), {"scene.gltf: nodes[0]: skinned meshes are not supported"});
}

TEST_F(GltfSceneTest, BadAccessorAndViewMembersNameTheElement) {
    GltfBuilder a = plain_quad();
    a.doc["accessors"][1]["type"] = "VEC9";
    expect_error(load_text(a.embedded()), {"scene.gltf: accessors[1]: type is missing or not SCALAR"});
    GltfBuilder c = plain_quad();
    c.doc["accessors"][0]["count"] = 0;
    expect_error(load_text(c.embedded()), {"scene.gltf: accessors[0]: count 0 is outside [1, "});
    GltfBuilder t = plain_quad();
    t.doc["accessors"][0].erase("componentType");
    expect_error(load_text(t.embedded()), {"scene.gltf: accessors[0]: componentType is missing"});
    GltfBuilder v = plain_quad();
    v.doc["bufferViews"][0]["byteStride"] = 14;
    expect_error(load_text(v.embedded()), {"scene.gltf: bufferViews[0]: byteStride 14 is not a multiple of 4"});
    GltfBuilder n = plain_quad();
    n.doc["bufferViews"][0]["buffer"] = -1;
    expect_error(load_text(n.embedded()), {"scene.gltf: bufferViews[0]: buffer -1 is outside [0, "});
    GltfBuilder w = plain_quad();
    w.doc["bufferViews"][0]["buffer"] = 3;
    expect_error(load_text(w.embedded()), {"scene.gltf: bufferViews[0]: buffer 3 is outside [0, 0]"});
    GltfBuilder x = plain_quad();
    x.doc["accessors"][1]["bufferView"] = 2;
    expect_error(load_text(x.embedded()), {"scene.gltf: accessors[1]: bufferView 2 is outside [0, 1]"});
}

TEST_F(GltfSceneTest, BadBuffersAndHierarchyNameTheElement) {
    GltfBuilder b = plain_quad();
    json d = json::parse(b.embedded());
    d["buffers"][0]["byteLength"] = 1000;
    expect_error(load_text(d.dump()), {"scene.gltf: buffers[0]: the data: URI decodes to", "byteLength is 1000"});

    write("short.bin", "abcd");
    json e = json::parse(b.external("short.bin"));
    expect_error(load_text(e.dump()), {"scene.gltf: buffers[0]: 'short.bin' holds 4 bytes but byteLength is"});

    GltfBuilder cyc = plain_quad();
    cyc.doc["nodes"] = {{{"children", {1}}}, {{"children", {0}}}};
    expect_error(load_text(cyc.embedded()), {"scene.gltf: nodes[0]: lies on a cycle"});

    GltfBuilder two = plain_quad();
    two.doc["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
    expect_error(load_text(two.embedded()), {"scene.gltf: nodes[2]: is a child of both nodes[0] and nodes[1]"});

    GltfBuilder root = plain_quad();
    root.doc["nodes"] = {{{"children", {1}}}, {{"mesh", 0}}};
    root.doc["scenes"] = {{{"nodes", {1}}}};
    expect_error(load_text(root.embedded()), {"scene.gltf: scenes[0].nodes[0]: nodes[1] is not a root"});

    GltfBuilder mat = plain_quad();
    mat.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    mat.doc["nodes"][0]["translation"] = {1, 2, 3};
    expect_error(load_text(mat.embedded()), {"scene.gltf: nodes[0]: has both a matrix and translation"});
}

TEST_F(GltfSceneTest, BadAnimationsNameTheSampler) {
    GltfBuilder b = animated_camera();
    b.doc["accessors"][0]["count"] = 2;  // "fly" input then has 2 times for 3 outputs
    expect_error(load_text(b.embedded()),
                 {"scene.gltf: animations[0].samplers[0].output: accessors[2]: has 3 elements; expected 2"});

    GltfBuilder c = animated_camera();
    c.doc["animations"][3]["samplers"][0]["output"] = 2;  // CUBICSPLINE needs 3 outputs per key
    expect_error(load_text(c.embedded()), {"scene.gltf: animations[3].samplers[0].output: accessors[2]: has 3 elements; expected 6"});

    GltfBuilder t;
    const int times = t.scalars({0, 1, 1});
    const int out = t.vec3({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    t.doc["nodes"] = {{{"camera", 0}}};
    t.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.01}}}}};
    t.doc["animations"] = {{{"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}},
                            {"samplers", {{{"input", times}, {"output", out}}}}}};
    expect_error(load_text(t.embedded()),
                 {"scene.gltf: animations[0].samplers[0].input: accessors[0]: time 2 (1.000000) is not greater"});

    GltfBuilder m = animated_camera();
    m.doc["nodes"][0].erase("translation");
    m.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1};
    expect_error(load_text(m.embedded()), {"scene.gltf: nodes[0]: has a matrix but animations[2].channels[0]"});

    GltfBuilder n = animated_camera();
    n.doc["animations"][0]["channels"][0]["target"]["node"] = 7;
    expect_error(load_text(n.embedded()), {"scene.gltf: animations[0].channels[0].target.node: node 7 does not exist"});

    GltfBuilder cam = animated_camera();
    cam.doc["cameras"][0]["perspective"]["yfov"] = 4.0;
    expect_error(load_text(cam.embedded()), {"scene.gltf: cameras[0].perspective.yfov"});
}

TEST_F(GltfSceneTest, ParseFromMemoryNeverReadsFiles) {
    // A buffer file beside nothing: from memory without a folder it cannot be named.
    const std::string text = plain_quad().external("quad.bin");
    expect_error(parse_gltf(text, "mem.gltf", {}, false), {"mem.gltf: buffers[0]: names the file 'quad.bin'"});
    auto ok = parse_gltf(plain_quad().embedded(), "mem.gltf", {}, false);
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    EXPECT_EQ(ok->triangle_count(), 2u);
    auto glb = parse_gltf(plain_quad().glb(), "mem.glb", {}, true);
    ASSERT_TRUE(glb.ok()) << glb.error().message;
    EXPECT_EQ(glb->triangle_count(), 2u);
}

}  // namespace
}  // namespace ptvk
