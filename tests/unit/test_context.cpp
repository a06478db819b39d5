// glTF context geometry and cameras: an opaque quad cuts a slab
// of tets at its exact depth (analytic: the covered half shows
// 1 - exp(-tau d_front) of volume over the surface), a glTF camera gives
// the image of the same camera written in the scene, an animation of N
// keyframes gives N cameras, and none of it exists in scenes without one.
#include "VkTestSupport.hpp"

#include "mesh/Generators.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "scene/SceneContext.hpp"
#include "vk/Pipeline.hpp"

#include <cmath>
#include <filesystem>

namespace ptvk {
namespace {

using test::VkTest;
namespace fs = std::filesystem;

const fs::path kGltf = fs::path(PTVK_TEST_DATA) / "gltf";

TetMesh test_slab() {
    GridGenerator g;
    g.cells = {4, 4, 2};
    g.min = {-1.0, -1.0, 0.0};
    g.max = {1.0, 1.0, 0.5};
    g.field = GeneratorField::Constant;
    return generate_grid(g);
}

Scene slab_scene(const std::string& gltf) {
    Scene s = test::basic_scene(64, 64, Colouring::Average);
    s.camera.projection = Projection::Orthographic;
    test::look_down_at_slab(s);
    // Tilted ~13 degrees: the grid's vertical inner faces project to strips
    // a few pixels wide, not to sub-pixel slivers (whose float thickness
    // is ill-conditioned; the stress suite covers those).
    s.camera.eye = glm::dvec3(0.6, -0.4, 3.0);
    s.camera.ortho_height = 1.5;
    if (!gltf.empty()) {
        ContextDesc c;
        c.gltf = kGltf / gltf;
        s.context = c;
    }
    return s;
}

struct ContextRender {
    CameraState cam;
    glm::dvec3 origin{0.0};  // the renderer's recentring origin
    std::vector<float> pixels;
};

Result<ContextRender> render_with_context(vk::Device& device, const TetMesh& mesh, const Scene& s) {
    PTVK_TRY(auto setup, RenderSetup::create_on(device, s, mesh));
    ContextRender out;
    out.cam = setup->frame_camera(0, 1);
    out.origin = setup->origin();
    PTVK_TRY(FrameStats st, setup->renderer().render(out.cam));
    (void)st;
    PTVK_TRY(out.pixels, setup->renderer().read_image());
    return out;
}

// The quad lies at z = 0.3, inside the upper layer of tets of the slab (z
// in [0, 0.5]), over x < 0: tets are cut per fragment, not culled. Per
// pixel ray: 0.2 of volume in front of the quad, then the quad. Both index
// stream draws: the silhouette's fragments find the front depth themselves.
TEST_F(VkTest, OpaqueQuadCutsTheSlabAtItsDepth) {
    const TetMesh mesh = test_slab();
    for (DrawPath d : {DrawPath::Indexed, DrawPath::Silhouette})
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        Scene s = slab_scene("quad_half.gltf");
        s.render.colouring = c;
        s.render.draw = d;
        auto got = render_with_context(*device, mesh, s);
        ASSERT_TRUE(got.ok()) << got.error().message;
        const double tau = 2.0;
        const glm::dvec3 colour(1.0, 0.5, 0.25), base(0.2, 0.8, 0.4);
        int covered = 0, open = 0;
        double worst = 0.0;
        for (std::uint32_t y = 0; y < 64; ++y)
            for (std::uint32_t x = 0; x < 64; ++x) {
                const test::Ray ray = test::pixel_ray(got->cam, x, y, 64, 64);
                // Recentred frame: the slab's middle, z = 0.25, is z = 0.
                const double t_quad = (0.05 - ray.origin.z) / ray.dir.z;
                const glm::dvec3 hit = ray.origin + t_quad * ray.dir;
                if (std::abs(hit.x) < 0.03) continue;  // the quad's edge
                const double per_z = 1.0 / std::abs(ray.dir.z);  // path length per unit of z
                const float* px = &got->pixels[4 * (y * 64 + x)];
                glm::dvec4 want;
                if (hit.x < 0.0) {
                    // 0.2 of slab in front, then the quad facing the view:
                    // shaded base * (0.25 + 0.75 |n.l|), |n.l| = |dir.z|.
                    const double a = 1.0 - std::exp(-tau * 0.2 * per_z);
                    const glm::dvec3 surface = base * (0.25 + 0.75 * std::abs(ray.dir.z));
                    want = glm::dvec4(colour * a + (1.0 - a) * surface, 1.0);
                    ++covered;
                } else {
                    const double a = 1.0 - std::exp(-tau * 0.5 * per_z);
                    want = glm::dvec4(colour * a, a);
                    ++open;
                }
                for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(double(px[k]) - want[k]));
            }
        EXPECT_GT(covered, 1000);
        EXPECT_GT(open, 1000);
        EXPECT_LT(worst, 1e-4) << (c == Colouring::Average ? "average, " : "preintegrated, ") << draw_path_name(d);
    }
}

// The exact reference stops its rays at the same surface: PT and reference
// agree with the quad in the scene.
TEST_F(VkTest, ReferenceSeesTheOpaqueQuadToo) {
    const TetMesh mesh = test_slab();
    Scene s = slab_scene("quad_half.gltf");
    auto got = render_with_context(*device, mesh, s);
    ASSERT_TRUE(got.ok()) << got.error().message;
    auto ctx = load_scene_context(s);
    ASSERT_TRUE(ctx.ok());
    ReferenceOptions opt;
    opt.width = opt.height = 64;
    opt.progress = false;
    opt.opaque = ctx->opaque();
    auto ref = render_reference(mesh, s.tf.resolved_for(mesh.scalar_range()), got->cam, got->origin, opt);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    double worst = 0.0;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < got->pixels.size(); ++i) {
        const double e = std::abs(double(got->pixels[i]) - ref->pixels[i]);
        worst = std::max(worst, e);
        differing += e > 1e-4;
    }
    // Only pixels whose centre falls on the quad's edge may differ (the
    // rasteriser and the ray test decide that edge independently): at most
    // a column of pixels, 4 channels each.
    EXPECT_LT(differing, 2u * 64u * 4u) << "worst " << worst;
}

TEST_F(VkTest, GltfCameraGivesTheSceneCamerasImage) {
    const TetMesh mesh = test_slab();
    Scene from_gltf = slab_scene("quad_half.gltf");
    from_gltf.camera = CameraDesc{};
    from_gltf.context->geometry = false;
    from_gltf.context->camera = "Top";
    // The same camera written in the scene: quad_half.gltf's node "TopNode"
    // is at (0, 0, 3) looking down -z, yfov 0.6 rad, znear 0.5, zfar 10.
    Scene written = slab_scene("");
    written.camera = CameraDesc{};
    written.camera.eye = glm::dvec3(0.0, 0.0, 3.0);
    written.camera.target = glm::dvec3(0.0, 0.0, 2.0);
    written.camera.up = glm::dvec3(0.0, 1.0, 0.0);
    written.camera.fov_y_deg = 0.6 * 180.0 / 3.14159265358979323846;
    written.camera.near_plane = 0.5;
    written.camera.far_plane = 10.0;
    auto a = render_with_context(*device, mesh, from_gltf);
    ASSERT_TRUE(a.ok()) << a.error().message;
    auto b = render_with_context(*device, mesh, written);
    ASSERT_TRUE(b.ok()) << b.error().message;
    double worst = 0.0, coverage = 0.0;
    for (std::size_t i = 0; i < a->pixels.size(); ++i) {
        worst = std::max(worst, double(std::abs(a->pixels[i] - b->pixels[i])));
        if (i % 4 == 3) coverage += a->pixels[i] > 0.1f;
    }
    EXPECT_LE(worst, 1e-6);
    EXPECT_GT(coverage, 64.0 * 64.0 * 0.5) << "the slab should fill most of the view";
}

TEST(SceneContext, AnimationGivesOneCameraPerKeyframe) {
    Scene s;
    ContextDesc c;
    c.gltf = kGltf / "camera_anim.gltf";
    c.camera = "Mover";
    c.animation = "Dolly";
    s.context = c;
    auto ctx = load_scene_context(s);
    ASSERT_TRUE(ctx.ok()) << ctx.error().message;
    EXPECT_EQ(ctx->keyframes(), 3u);
    EXPECT_EQ(ctx->opaque(), nullptr) << "a file without meshes draws nothing";
    const glm::dvec3 keys[3] = {{0.0, 0.0, 4.0}, {1.0, 0.5, 4.0}, {1.0, 0.5, 2.5}};
    const double a = 20.0 * 3.14159265358979323846 / 180.0;
    const glm::dvec3 forward(-std::sin(a), 0.0, -std::cos(a));  // -z rotated 20 degrees about +y
    for (std::uint32_t f = 0; f < 3; ++f) {
        const CameraDesc d = ctx->camera_for_frame(CameraDesc{}, f, 3);
        ASSERT_TRUE(d.eye && d.target);
        EXPECT_LT(glm::length(*d.eye - keys[f]), 1e-9) << "frame " << f;
        EXPECT_LT(glm::length(glm::normalize(*d.target - *d.eye) - forward), 1e-9) << "frame " << f;
        EXPECT_NEAR(d.fov_y_deg, 0.5 * 180.0 / 3.14159265358979323846, 1e-9);
    }
    // 5 frames over t in [0, 3]: t = 0.75 and 2.25 interpolate linearly.
    const CameraDesc q1 = ctx->camera_for_frame(CameraDesc{}, 1, 5), q3 = ctx->camera_for_frame(CameraDesc{}, 3, 5);
    EXPECT_LT(glm::length(*q1.eye - glm::mix(keys[0], keys[1], 0.75)), 1e-9);
    EXPECT_LT(glm::length(*q3.eye - glm::mix(keys[1], keys[2], 0.625)), 1e-9);
}

TEST(SceneContext, BadFilesAndNamesAreClearErrors) {
    Scene s;
    ContextDesc c;
    c.gltf = kGltf / "lines.gltf";
    s.context = c;
    auto bad = load_scene_context(s);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("lines.gltf"), std::string::npos) << bad.error().message;
    EXPECT_NE(bad.error().message.find("meshes[0].primitives[0]"), std::string::npos) << bad.error().message;

    c.gltf = kGltf / "quad_half.gltf";
    c.camera = "Side";
    s.context = c;
    auto unknown = load_scene_context(s);
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().message.find("'Top'"), std::string::npos) << unknown.error().message;

    c.camera = "Top";
    c.animation = "Spin";
    s.context = c;
    auto no_anim = load_scene_context(s);
    ASSERT_FALSE(no_anim.ok());
    EXPECT_NE(no_anim.error().message.find("Spin"), std::string::npos) << no_anim.error().message;

    Scene none;
    auto empty = load_scene_context(none);
    ASSERT_TRUE(empty.ok());
    EXPECT_FALSE(empty->gltf.has_value()) << "nothing is loaded without a context";
}

// Leave out what the scene does not need: no glTF, no opaque pass, depth
// image, context buffers or pipeline.
TEST_F(VkTest, ContextPassExistsOnlyWithAGltf) {
    const TetMesh mesh = test_slab();
    const auto& reg = vk::PipelineRegistry::instance();
    for (bool with : {false, true}) {
        Scene s = slab_scene(with ? "quad_half.gltf" : "");
        auto ctx = load_scene_context(s);
        ASSERT_TRUE(ctx.ok()) << ctx.error().message;
        auto r = PtRenderer::create(*device, mesh, s, ctx->opaque());
        ASSERT_TRUE(r.ok()) << r.error().message;
        const auto mem = device->memory().bytes_by_purpose();
        EXPECT_EQ(reg.count("opaque_context"), with ? 1 : 0);
        // basic_scene's TF is one colour and tau: the constant-TF variant.
        EXPECT_EQ(reg.count("draw_fans_average_context_constant_tf"), with ? 1 : 0);
        EXPECT_EQ(reg.count("draw_fans_average_constant_tf"), with ? 0 : 1);
        EXPECT_EQ(mem.count("context"), with ? 1u : 0u);
        const auto names = (*r)->resource_names();
        EXPECT_EQ(std::count(names.begin(), names.end(), "opaque_depth"), with ? 1 : 0);
    }
}

}  // namespace
}  // namespace ptvk
