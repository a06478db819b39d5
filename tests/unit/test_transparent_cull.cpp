// Transparent tets (render.cull_transparent): a tet whose scalar interval
// lies in a zero-opacity run of the TF is left out in the classification.
// It must never drop a tet that contributes: the image with culling equals
// the image without it bit for bit, whatever the TF's zero runs do inside
// the tet's interval, and a TF change re-evaluates the test.
#include "VkTestSupport.hpp"

#include "mesh/Generators.hpp"
#include "scene/TfTexels.hpp"
#include "vk/Pipeline.hpp"

#include <algorithm>
#include <cmath>

namespace ptvk {
namespace {

using test::basic_scene;
using test::render_scene_once;
using test::VkTest;

// One tet filling the view, scalars 0.2, 0.4, 0.5, 0.6 at its corners on
// the normalised TF axis (the mesh's range is [0, 1] through the two extra
// unused vertices).
TetMesh one_tet() {
    TetMesh m;
    m.positions = {{-0.8, -0.7, -0.5}, {0.9, -0.6, -0.3}, {0.0, 0.9, -0.4}, {0.1, 0.0, 0.8},
                   {5.0, 5.0, 5.0}, {6.0, 6.0, 6.0}};
    m.tets = {{0, 1, 2, 3}};
    m.add_scalar("s", {0.2, 0.4, 0.5, 0.6, 0.0, 1.0});
    return m;
}

Scene tet_scene(Colouring c) {
    Scene s = basic_scene(40, 40, c);
    s.camera.eye = glm::dvec3(0.3, 0.2, 3.0);
    s.camera.target = glm::dvec3(0.0);
    s.camera.fov_y_deg = 40.0;
    return s;
}

double alpha_sum(const std::vector<float>& px) {
    double a = 0;
    for (std::size_t i = 3; i < px.size(); i += 4) a += px[i];
    return a;
}

struct CullResult {
    std::uint32_t transparent = 0;
    std::uint32_t classified = 0;  // with culling: the tets the classification pass saw
    double max_diff = 0, alpha = 0;
};

// Renders with and without culling; the difference and what was culled.
CullResult cull_vs_none(vk::Device& device, const TetMesh& mesh, Scene s) {
    CullResult out;
    s.render.cull_transparent = true;
    auto on = render_scene_once(device, mesh, s);
    EXPECT_TRUE(on.ok()) << on.error().message;
    s.render.cull_transparent = false;
    auto off = render_scene_once(device, mesh, s);
    EXPECT_TRUE(off.ok()) << off.error().message;
    if (!on.ok() || !off.ok()) return out;
    EXPECT_EQ(off->stats.per_class[6], 0u) << "nothing is culled with cull_transparent off";
    EXPECT_EQ(off->stats.classified, mesh.tet_count()) << "without culling the classification sees every tet";
    out.classified = on->stats.classified;
    EXPECT_EQ(on->stats.visible + on->stats.per_class[6], off->stats.visible);
    out.transparent = on->stats.per_class[6];
    for (std::size_t i = 0; i < on->pixels.size(); ++i)
        out.max_diff = std::max(out.max_diff, double(std::abs(on->pixels[i] - off->pixels[i])));
    out.alpha = alpha_sum(off->pixels);
    return out;
}

TEST_F(VkTest, ZeroRunCoveringTheTetLeavesItOut) {
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        Scene s = tet_scene(c);
        s.tf.points = {{0.0, {0.2, 0.4, 1.0}, 0.0}, {0.7, {0.2, 0.4, 1.0}, 0.0}, {1.0, {1.0, 0.2, 0.1}, 5.0}};
        const CullResult r = cull_vs_none(*device, one_tet(), s);
        EXPECT_EQ(r.transparent, 1u);
        EXPECT_EQ(r.max_diff, 0.0);
    }
}

// The zero run starts (or ends) inside the tet's interval [0.2, 0.6]: the
// tet contributes and must be drawn.
TEST_F(VkTest, ZeroRunStartingOrEndingInsideTheTetKeepsIt) {
    const TetMesh mesh = one_tet();
    Scene s = tet_scene(Colouring::Preintegrated);
    s.tf.points = {{0.0, {1.0, 0.5, 0.2}, 3.0}, {0.45, {1.0, 0.5, 0.2}, 3.0}, {0.45, {1.0, 0.5, 0.2}, 0.0},
                   {1.0, {1.0, 0.5, 0.2}, 0.0}};
    CullResult r = cull_vs_none(*device, mesh, s);
    EXPECT_EQ(r.transparent, 0u) << "zero run starting at 0.45";
    EXPECT_EQ(r.max_diff, 0.0);
    EXPECT_GT(r.alpha, 1.0);
    s.tf.points = {{0.0, {1.0, 0.5, 0.2}, 0.0}, {0.55, {1.0, 0.5, 0.2}, 0.0}, {0.55, {1.0, 0.5, 0.2}, 3.0},
                   {1.0, {1.0, 0.5, 0.2}, 3.0}};
    r = cull_vs_none(*device, mesh, s);
    EXPECT_EQ(r.transparent, 0u) << "zero run ending at 0.55";
    EXPECT_EQ(r.max_diff, 0.0);
    EXPECT_GT(r.alpha, 1.0);
}

// Opacity just past the end of the tet's interval, within one texel: the
// linear filter at the interval's end reads that texel, so the tet is kept.
TEST_F(VkTest, OpacityOneTexelPastTheIntervalKeepsTheTet) {
    Scene s = tet_scene(Colouring::Average);
    const double texel = 1.0 / (s.tf.resolution - 1);
    // tau is 0 up to 0.6 + texel / 2 and rises to 4 over the next half texel.
    s.tf.points = {{0.0, {0.3, 0.9, 0.3}, 0.0}, {0.6 + 0.5 * texel, {0.3, 0.9, 0.3}, 0.0},
                   {0.6 + texel, {0.3, 0.9, 0.3}, 4.0}, {1.0, {0.3, 0.9, 0.3}, 4.0}};
    const CullResult r = cull_vs_none(*device, one_tet(), s);
    EXPECT_EQ(r.transparent, 0u);
    EXPECT_EQ(r.max_diff, 0.0);
}

// A single zero texel between opaque ones: linear samples around it mix in
// the neighbours, so a tet whose whole interval maps into that texel is
// not transparent.
TEST_F(VkTest, SingleTexelZeroRunIsNotTransparent) {
    TetMesh mesh = one_tet();
    Scene s = tet_scene(Colouring::Preintegrated);
    const std::uint32_t n = s.tf.resolution;
    const double texel = 1.0 / (n - 1), x = 100 * texel;
    mesh.scalars[0].values = {x - 0.2 * texel, x, x + 0.1 * texel, x + 0.2 * texel, 0.0, 1.0};
    s.tf.points = {{0.0, {0.9, 0.9, 0.2}, 4.0}, {x - 0.9 * texel, {0.9, 0.9, 0.2}, 4.0}, {x, {0.9, 0.9, 0.2}, 0.0},
                   {x + 0.9 * texel, {0.9, 0.9, 0.2}, 4.0}, {1.0, {0.9, 0.9, 0.2}, 4.0}};
    const TfTexels t = sample_tf_texels(s.tf, 0.0, 1.0);
    ASSERT_EQ(t.rgba[4 * 100 + 3], 0.0f) << "texel 100 is the zero run";
    ASSERT_GT(t.rgba[4 * 99 + 3], 0.0f);
    ASSERT_GT(t.rgba[4 * 101 + 3], 0.0f);
    const CullResult r = cull_vs_none(*device, mesh, s);
    EXPECT_EQ(r.transparent, 0u);
    EXPECT_EQ(r.max_diff, 0.0);
    EXPECT_GT(r.alpha, 0.0);
}

// Changing the TF re-evaluates the test without re-uploading the mesh: the
// culled tet comes back, and the frame equals a fresh renderer's.
TEST_F(VkTest, TransferFunctionChangeTurnsACulledTetVisible) {
    const TetMesh mesh = one_tet();
    Scene s = tet_scene(Colouring::Average);
    s.tf.points = {{0.0, {0.5, 0.5, 0.5}, 0.0}, {0.8, {0.5, 0.5, 0.5}, 0.0}, {1.0, {0.5, 0.5, 0.5}, 2.0}};
    auto r = PtRenderer::create(*device, mesh, s);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const CameraState cam = make_camera(s.camera, mesh.bounds(), (*r)->origin(), 1.0);
    auto st = (*r)->render(cam);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_EQ(st->per_class[6], 1u);
    EXPECT_EQ(st->visible, 0u);
    const auto mesh_bytes = device->memory().bytes_by_purpose().at("mesh");
    Scene s2 = s;
    s2.tf.points = {{0.0, {0.5, 0.5, 0.5}, 2.0}, {1.0, {0.5, 0.5, 0.5}, 2.0}};
    ASSERT_TRUE((*r)->set_transfer_function(s2.tf).ok());
    EXPECT_EQ(device->memory().bytes_by_purpose().at("mesh"), mesh_bytes);
    st = (*r)->render(cam);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_EQ(st->per_class[6], 0u);
    EXPECT_EQ(st->visible, 1u);
    auto img = (*r)->read_image();
    ASSERT_TRUE(img.ok());
    auto fresh = render_scene_once(*device, mesh, s2);
    ASSERT_TRUE(fresh.ok()) << fresh.error().message;
    EXPECT_EQ(*img, fresh->pixels);
    EXPECT_GT(alpha_sum(*img), 1.0);
}

// The classification's transparency test is compiled in only while the TF
// has a texel of tau = 0 (ClassifyPass's variants): a TF change that brings
// a zero run builds the variant with the test, which then culls tets the
// CPU partition left for it, with the same image as a fresh renderer's.
TEST_F(VkTest, TheTransparencyTestIsBuiltOnlyForATfWithAZeroTexel) {
    GridGenerator g;
    g.cells = {12, 11, 10};
    g.field = GeneratorField::Blobs;
    const TetMesh mesh = generate_grid(g);
    Scene s = basic_scene(48, 48, Colouring::Average);
    s.tf.points = {{0.0, {0.1, 0.2, 1.0}, 0.5}, {1.0, {1.0, 0.15, 0.1}, 6.0}};
    auto r = PtRenderer::create(*device, mesh, s);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const auto& reg = vk::PipelineRegistry::instance();
    EXPECT_EQ(reg.count("classify_opaque_tf"), 1);
    EXPECT_EQ(reg.count("classify"), 0);
    const CameraState cam = make_camera(s.camera, mesh.bounds(), (*r)->origin(), 1.0);
    auto st = (*r)->render(cam);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_EQ(st->per_class[6], 0u);
    Scene s2 = s;
    s2.tf.points = {{0.0, {0.1, 0.2, 1.0}, 0.0}, {0.35, {0.1, 0.2, 1.0}, 0.0}, {0.6, {0.1, 1.0, 0.3}, 2.0},
                    {1.0, {1.0, 0.15, 0.1}, 6.0}};
    ASSERT_TRUE((*r)->set_transfer_function(s2.tf).ok());
    st = (*r)->render(cam);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_EQ(reg.count("classify"), 1);
    // Transparent = left out by the partition + culled by the pass itself.
    const auto partitioned = static_cast<std::uint32_t>(mesh.tet_count() - st->classified);
    EXPECT_GT(partitioned, 0u);
    EXPECT_GT(st->per_class[6], partitioned) << "the classification's own test culled nothing";
    auto img = (*r)->read_image();
    ASSERT_TRUE(img.ok());
    auto fresh = render_scene_once(*device, mesh, s2);
    ASSERT_TRUE(fresh.ok()) << fresh.error().message;
    EXPECT_EQ(*img, fresh->pixels);
    EXPECT_EQ(st->per_class, fresh->stats.per_class);
}

// A grid under a TF whose low third is transparent (the W2 workload's TF on
// a small mesh): most tets are culled, and the image is the same, for both
// draws, both colourings and the device sort. Most are left out before the
// classification runs (the TF's partition), the rest by its own test.
TEST_F(VkTest, CullingAGridChangesNoPixel) {
    GridGenerator g;
    g.cells = {12, 11, 10};
    g.field = GeneratorField::Blobs;
    const TetMesh mesh = generate_grid(g);
    struct Config {
        DrawPath draw;
        const char* sort;
    };
    for (const Config cfg : {Config{DrawPath::Silhouette, "radix"}, Config{DrawPath::Indexed, "radix"},
                             Config{DrawPath::Pull, "radix"}, Config{DrawPath::Pull, "gpu-radix"}})
        for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
            Scene s = basic_scene(64, 64, c);
            s.render.draw = cfg.draw;
            s.render.sort = cfg.sort;
            s.tf.points = {{0.0, {0.1, 0.2, 1.0}, 0.0}, {0.35, {0.1, 0.2, 1.0}, 0.0}, {0.6, {0.1, 1.0, 0.3}, 2.0},
                           {1.0, {1.0, 0.15, 0.1}, 6.0}};
            const CullResult r = cull_vs_none(*device, mesh, s);
            const std::string what = std::string(draw_path_name(cfg.draw)) + ", " + cfg.sort + ", " + colouring_name(c);
            EXPECT_GT(r.transparent, mesh.tet_count() / 4) << what;
            EXPECT_LT(r.classified, mesh.tet_count() - r.transparent / 2) << what << ": most culled tets never classified";
            EXPECT_EQ(r.max_diff, 0.0) << what;
            EXPECT_GT(r.alpha, 10.0);
        }
}

// The same with the eye inside the grid: the near-plane tets' corners are
// vertex ids past every thick vertex of the mesh (FanIndexStream.hpp), also
// when the classification covers fewer tets than the mesh has.
TEST_F(VkTest, CullingWithTheEyeInsideChangesNoPixel) {
    GridGenerator g;
    g.cells = {12, 11, 10};
    g.field = GeneratorField::Blobs;
    const TetMesh mesh = generate_grid(g);
    for (DrawPath d : {DrawPath::Silhouette, DrawPath::Indexed, DrawPath::Pull}) {
        Scene s = basic_scene(64, 64, Colouring::Preintegrated);
        s.render.draw = d;
        // The eye at the most opaque vertex (the peak of a blob), so the
        // near-plane tets around it contribute.
        const auto& sv = mesh.scalar();
        const std::size_t peak = std::size_t(std::max_element(sv.begin(), sv.end()) - sv.begin());
        const glm::dvec3 eye = mesh.positions[peak] + glm::dvec3(0.013, 0.007, 0.011);
        s.camera.eye = eye;
        s.camera.target = eye + glm::dvec3(0.9, 0.25, -0.7);
        s.camera.fov_y_deg = 90.0;
        s.tf.points = {{0.0, {0.1, 0.2, 1.0}, 0.0}, {0.35, {0.1, 0.2, 1.0}, 0.0}, {0.6, {0.1, 1.0, 0.3}, 2.0},
                       {1.0, {1.0, 0.15, 0.1}, 6.0}};
        auto on = render_scene_once(*device, mesh, s);
        ASSERT_TRUE(on.ok()) << on.error().message;
        EXPECT_GT(on->stats.per_class[5], 0u) << "the eye must be inside: near-plane tets";
        EXPECT_LT(on->stats.classified, mesh.tet_count());
        const CullResult r = cull_vs_none(*device, mesh, s);
        EXPECT_EQ(r.max_diff, 0.0) << draw_path_name(d);
        EXPECT_GT(r.alpha, 1.0);
    }
}

}  // namespace
}  // namespace ptvk
