// The two fan draws (render.draw): "indexed" (the CPU writes the frame's
// index stream over vertices the classification precomputes) and "pull"
// (every fan vertex rebuilt in the vertex stage) draw the same triangles
// with the same interpolants, so their images agree to float rounding and
// both sit at the same distance from the exact reference.
#include "VkTestSupport.hpp"

#include "mesh/Generators.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "image/ImageIo.hpp"

#include <algorithm>

#include <cmath>

namespace ptvk {
namespace {

using test::basic_scene;
using test::render_scene_once;
using test::VkTest;

TetMesh blob_grid() {
    GridGenerator g;
    g.cells = {9, 8, 7};
    g.field = GeneratorField::Blobs;
    return generate_grid(g);
}

double rmse(const std::vector<float>& a, const std::vector<float>& b) {
    double e = 0;
    for (std::size_t i = 0; i < a.size(); ++i) e += double(a[i] - b[i]) * double(a[i] - b[i]);
    return std::sqrt(e / double(a.size()));
}

struct PathCase {
    Colouring colouring;
    Projection projection;
    const char* name;
};

TEST_F(VkTest, IndexedAndPulledFansDrawTheSameImage) {
    const TetMesh mesh = blob_grid();
    for (const PathCase& c : {PathCase{Colouring::Average, Projection::Perspective, "average, perspective"},
                              PathCase{Colouring::Preintegrated, Projection::Perspective, "preint, perspective"},
                              PathCase{Colouring::Preintegrated, Projection::Orthographic, "preint, ortho"}}) {
        Scene s = basic_scene(64, 64, c.colouring);
        s.camera.projection = c.projection;
        s.tf.points = {{0.0, {0.1, 0.3, 1.0}, 0.5}, {0.6, {1.0, 0.8, 0.2}, 3.0}, {1.0, {1.0, 0.1, 0.1}, 6.0}};
        s.render.draw = DrawPath::Pull;
        auto pull = render_scene_once(*device, mesh, s);
        ASSERT_TRUE(pull.ok()) << pull.error().message;
        s.render.draw = DrawPath::Indexed;
        auto indexed = render_scene_once(*device, mesh, s);
        ASSERT_TRUE(indexed.ok()) << indexed.error().message;
        EXPECT_EQ(pull->stats.draw_path, "pull");
        EXPECT_EQ(indexed->stats.draw_path, "indexed");
        EXPECT_EQ(indexed->stats.per_class, pull->stats.per_class) << c.name;
        EXPECT_EQ(indexed->stats.visible, pull->stats.visible) << c.name;
        // Rounding only: the thick vertex is formed in the classification
        // instead of the vertex stage (another order of the same sums).
        EXPECT_LT(rmse(indexed->pixels, pull->pixels), 2e-6) << c.name;
        // And the same error against the exact reference.
        ReferenceOptions opt;
        opt.width = s.image.width;
        opt.height = s.image.height;
        opt.progress = false;
        auto ref = render_reference(mesh, s.tf.resolved_for(mesh.scalar_range()), indexed->cam, mesh.bounds().center(), opt);
        ASSERT_TRUE(ref.ok()) << ref.error().message;
        const double e_pull = rmse(pull->pixels, ref->pixels), e_indexed = rmse(indexed->pixels, ref->pixels);
        EXPECT_GT(e_pull, 0.0);
        EXPECT_NEAR(e_indexed, e_pull, 1e-6) << c.name;
    }
}

// A camera inside the mesh: near-plane (class 5) tets go through the
// indexed draw's corner ids and ray-cast per fragment, as in the pulled one.
TEST_F(VkTest, IndexedFansDrawNearPlaneTetsLikePulledOnes) {
    const TetMesh mesh = blob_grid();
    Scene s = basic_scene(48, 48, Colouring::Preintegrated);
    s.camera.eye = glm::dvec3(0.1, 0.05, 0.2);
    s.camera.target = glm::dvec3(1.0, 0.3, 0.6);
    s.camera.near_plane = 0.05;
    s.render.draw = DrawPath::Pull;
    auto pull = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(pull.ok()) << pull.error().message;
    s.render.draw = DrawPath::Indexed;
    auto indexed = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(indexed.ok()) << indexed.error().message;
    ASSERT_GT(indexed->stats.per_class[5], 0u) << "the camera must sit inside the mesh";
    EXPECT_EQ(indexed->stats.per_class, pull->stats.per_class);
    EXPECT_LT(rmse(indexed->pixels, pull->pixels), 2e-6);
}

// The indexed draw is the default; the pulled one builds neither the index
// stream nor the thick vertices, the indexed one no order buffer or static
// fan pattern.
TEST_F(VkTest, EachFanDrawCreatesOnlyItsOwnResources) {
    const TetMesh mesh = blob_grid();
    Scene s = basic_scene(16, 16, Colouring::Average);
    EXPECT_EQ(s.render.draw, DrawPath::Indexed);
    auto indexed = PtRenderer::create(*device, mesh, s);
    ASSERT_TRUE(indexed.ok()) << indexed.error().message;
    auto has = [](const std::vector<std::string>& names, const char* n) {
        return std::find(names.begin(), names.end(), n) != names.end();
    };
    const auto ri = (*indexed)->resource_names();
    EXPECT_TRUE(has(ri, "index_stream") && has(ri, "thick") && has(ri, "case_words"));
    EXPECT_FALSE(has(ri, "order") || has(ri, "draw_command"));
    s.render.draw = DrawPath::Pull;
    auto pull = PtRenderer::create(*device, mesh, s);
    ASSERT_TRUE(pull.ok()) << pull.error().message;
    const auto rp = (*pull)->resource_names();
    EXPECT_TRUE(has(rp, "order") && has(rp, "draw_command"));
    EXPECT_FALSE(has(rp, "index_stream") || has(rp, "thick") || has(rp, "case_words"));
}

}  // namespace
}  // namespace ptvk
