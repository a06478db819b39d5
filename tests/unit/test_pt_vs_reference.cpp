// PT against the exact reference where centroid order is exact (a slab
// seen from outside, a single tet): the only difference left is the
// integration, so it must stay within the integration error of each
// colouring.
#include "VkTestSupport.hpp"

#include "metrics/ImageMetrics.hpp"
#include "mesh/Generators.hpp"
#include "reference/ReferenceRenderer.hpp"

namespace ptvk::test {
namespace {

Result<MetricsPair> pt_vs_reference(vk::Device& device, const TetMesh& mesh, const Scene& s) {
    PTVK_TRY(Rendered pt, render_scene_once(device, mesh, s));
    ReferenceOptions opt;
    opt.width = s.image.width;
    opt.height = s.image.height;
    opt.progress = false;
    PTVK_TRY(RgbaImage ref, render_reference(mesh, s.tf.resolved_for(mesh.scalar_range()), pt.cam,
                                             mesh.bounds().center(), opt));
    const RgbaImage img{s.image.width, s.image.height, std::move(pt.pixels)};
    return compare_images(img, ref, s.image.background);
}

// A slab, 6 x 6 x 3 cells of 5 tets, 0.37 thick in z, whose scalar ramps
// along z: it varies along every ray of the view down the slab.
TetMesh ramp_slab() {
    GridGenerator g;
    g.cells = {6, 6, 3};
    g.min = {-1.0, -1.0, 0.0};
    g.max = {1.0, 1.0, 0.37};
    g.field = GeneratorField::RampZ;
    g.split = HexSplit::Five;
    return generate_grid(g);
}

// The slab seen from above, orthographic, at 48 x 48.
Scene slab_view(Colouring c) {
    Scene s = basic_scene(48, 48, c);
    s.camera.projection = Projection::Orthographic;
    look_down_at_slab(s);
    return s;
}

TEST_F(VkTest, SlabAgreesWithTheReference) {
    const TetMesh mesh = ramp_slab();
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        Scene s = slab_view(c);
        // Linear colour and tau over the whole range: no control point
        // inside any segment, so pre-integration is exact up to its table.
        s.tf.points = {{0.0, {1.0, 0.2, 0.0}, 0.5}, {1.0, {0.0, 0.4, 1.0}, 4.0}};
        auto m = pt_vs_reference(*device, mesh, s);
        ASSERT_TRUE(m.ok()) << m.error().message;
        // Average colouring evaluates the TF at the mean scalar, so it
        // misses the correlation of colour and tau along each segment:
        // about dC * dtau * l / 12 = 1 * 1.2 * 0.12 / 12 = 0.012 per layer
        // here (measured 0.0117). Pre-integration is exact but for the psi
        // table's bilinear interpolation (measured below 1e-3).
        const double bound = c == Colouring::Average ? 0.02 : 1e-3;
        EXPECT_LT(m->linear.max_abs, bound) << (c == Colouring::Average ? "average" : "preintegrated");
        EXPECT_EQ(m->linear.nonfinite, 0u);
    }
}

// Under a TF of one tau, pre-integration reads no psi table: Psi(q, q) =
// (1 - e^-q) / q in closed form (FanPass's kConstantTau variant), which the
// frame names. The slab's colour varies along every ray, so the colour
// weights 1 - Psi and Psi - e^-q matter: a wrong closed form (Psi off by
// even 1%) moves the image by ~1e-3, far above the 2e-5 measured (1.5e-5;
// the table path gives the same there, its interpolation is that good on
// these layers). A TF whose tau changes anywhere draws with the table.
TEST_F(VkTest, ConstantTauSlabIsExactWithoutThePsiTable) {
    const TetMesh mesh = ramp_slab();
    Scene s = slab_view(Colouring::Preintegrated);
    s.tf.points = {{0.0, {1.0, 0.2, 0.0}, 6.0}, {1.0, {0.0, 0.4, 1.0}, 6.0}};
    auto frame = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->stats.draw_variant, "draw_fans_preintegrated_constant_tau");
    auto m = pt_vs_reference(*device, mesh, s);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_LT(m->linear.max_abs, 2e-5);
    EXPECT_EQ(m->linear.nonfinite, 0u);

    s.tf.points.back().tau = 6.5;
    frame = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->stats.draw_variant, "draw_fans_preintegrated");
    s.render.colouring = Colouring::Average;
    frame = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->stats.draw_variant, "draw_fans_average");
}

// Small, close optical depths (every segment's q <= 1 and |b - a| / 2 <=
// 0.15 by SegmentDepthBounds) take Psi from its series in the slope, not
// the table (FanPass's kPsiSeries variant), and the frame names it. Here
// tau ramps from 0.5 to 1.5 along every ray through the slab (depth bound
// 0.72, slope bound 0.08), with the colour changing too, so the slope's
// share of the colour weights matters: a series with g's sign flipped moves
// the image by 5.0e-3, against the bound of 2e-5 (measured 8.2e-6). A steeper ramp
// (tau 0.5 to 6) is past the slope bound and reads the table.
TEST_F(VkTest, GentleTauRampIsExactWithoutThePsiTable) {
    const TetMesh mesh = ramp_slab();
    Scene s = slab_view(Colouring::Preintegrated);
    s.tf.points = {{0.0, {1.0, 0.2, 0.0}, 0.5}, {1.0, {0.0, 0.4, 1.0}, 1.5}};
    auto frame = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->stats.draw_variant, "draw_fans_preintegrated_psi_series");
    auto m = pt_vs_reference(*device, mesh, s);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_LT(m->linear.max_abs, 2e-5);
    EXPECT_EQ(m->linear.nonfinite, 0u);

    s.tf.points.back().tau = 6.0;
    frame = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->stats.draw_variant, "draw_fans_preintegrated");
}

// A TF whose texels are all equal (a homogeneous medium, the PTINT
// workloads' W1 and W3) is drawn without reading the TF texture
// (FanPass's kConstantTf variant, either colouring), and the frame names it.
// Its image is the texture path's: the same TF with one end's red moved by
// 1e-6 (texels no longer equal, so the texture is read again, on the same
// renderer) moves no pixel by more than 2e-6. A constant path that read the
// wrong texel, swapped channels or lost the opacity scale (1.7 here) would
// move the slab by ~1e-1.
TEST_F(VkTest, ConstantTfDrawsWithoutTheTexture) {
    const TetMesh mesh = ramp_slab();
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        const char* name = c == Colouring::Average ? "average" : "preintegrated";
        Scene s = slab_view(c);
        s.tf.points = {{0.0, {0.2, 0.5, 0.9}, 1.3}, {1.0, {0.2, 0.5, 0.9}, 1.3}};
        s.tf.opacity_scale = 1.7;
        auto r = PtRenderer::create(*device, mesh, s);
        ASSERT_TRUE(r.ok()) << r.error().message;
        const CameraState cam = make_camera(s.camera, mesh.bounds(), (*r)->origin(), 1.0);
        auto st = (*r)->render(cam);
        ASSERT_TRUE(st.ok()) << st.error().message;
        EXPECT_NE(st->draw_variant.find("_constant_tf"), std::string::npos) << st->draw_variant;
        auto constant = (*r)->read_image();
        ASSERT_TRUE(constant.ok());

        TransferFunction textured = s.tf;
        textured.points.back().color.x += 1e-6;
        ASSERT_TRUE((*r)->set_transfer_function(textured).ok());
        st = (*r)->render(cam);
        ASSERT_TRUE(st.ok()) << st.error().message;
        EXPECT_EQ(st->draw_variant.find("_constant_tf"), std::string::npos) << st->draw_variant;
        auto sampled = (*r)->read_image();
        ASSERT_TRUE(sampled.ok());
        const RgbaImage a{s.image.width, s.image.height, *constant}, b{s.image.width, s.image.height, *sampled};
        auto m = compare_images(a, b, s.image.background);
        ASSERT_TRUE(m.ok()) << m.error().message;
        EXPECT_LT(m->linear.max_abs, 2e-6) << name;
        double alpha = 0.0;
        for (std::size_t i = 3; i < constant->size(); i += 4) alpha += (*constant)[i];
        EXPECT_GT(alpha, 100.0) << name << ": the slab covers most of the 48x48 image";
    }
}

TEST_F(VkTest, SingleTetAgreesWithTheReference) {
    TetMesh mesh;
    mesh.positions = {{0.1, -0.2, 0.0}, {1.0, 0.1, 0.2}, {0.2, 0.9, -0.1}, {0.4, 0.3, 0.9}};
    mesh.tets = {{0, 1, 2, 3}};
    mesh.add_scalar("s", {0.0, 1.0, 0.3, 0.7});
    Scene s = basic_scene(48, 48, Colouring::Preintegrated);
    s.tf.points = {{0.0, {1.0, 0.2, 0.0}, 0.5}, {1.0, {0.0, 0.4, 1.0}, 4.0}};
    s.camera.direction = glm::dvec3(0.3, 0.5, 1.0);
    auto m = pt_vs_reference(*device, mesh, s);
    ASSERT_TRUE(m.ok()) << m.error().message;
    // Inside the tet only integration differs; along the silhouette,
    // rasterisation coverage adds up to one pixel's worth, so compare RMSE
    // and the share of pixels above 1/255 rather than the maximum.
    EXPECT_LT(m->linear.rmse, 5e-3);
    EXPECT_LT(m->linear.frac_above_1_255, 0.05);
}

}  // namespace
}  // namespace ptvk::test
