// The three fan draws (render.draw): "indexed" (the CPU writes the frame's
// index stream over vertices the classification precomputes) and "pull"
// (every fan vertex rebuilt in the vertex stage) draw the same triangles
// with the same interpolants; "silhouette" draws each tet's outline and
// its fragments interpolate the same fan themselves. So their images agree
// to float rounding and all sit at the same distance from the exact
// reference.
#include "VkTestSupport.hpp"

#include "mesh/Generators.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "image/ImageIo.hpp"
#include "pt/FanIndexStream.hpp"

#include <algorithm>
#include <bit>
#include <random>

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

double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(double(a[i]) - double(b[i])));
    return m;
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

TEST_F(VkTest, EveryFanDrawDrawsTheSameImage) {
    const TetMesh mesh = blob_grid();
    for (const PathCase& c : {PathCase{Colouring::Average, Projection::Perspective, "average, perspective"},
                              PathCase{Colouring::Preintegrated, Projection::Perspective, "preint, perspective"},
                              PathCase{Colouring::Preintegrated, Projection::Orthographic, "preint, ortho"},
                              PathCase{Colouring::Average, Projection::Orthographic, "average, ortho"}}) {
        Scene s = basic_scene(64, 64, c.colouring);
        s.camera.projection = c.projection;
        s.tf.points = {{0.0, {0.1, 0.3, 1.0}, 0.5}, {0.6, {1.0, 0.8, 0.2}, 3.0}, {1.0, {1.0, 0.1, 0.1}, 6.0}};
        s.render.draw = DrawPath::Pull;
        auto pull = render_scene_once(*device, mesh, s);
        ASSERT_TRUE(pull.ok()) << pull.error().message;
        EXPECT_EQ(pull->stats.draw_path, "pull");
        ReferenceOptions opt;
        opt.width = s.image.width;
        opt.height = s.image.height;
        opt.progress = false;
        auto ref = render_reference(mesh, s.tf.resolved_for(mesh.scalar_range()), pull->cam, mesh.bounds().center(), opt);
        ASSERT_TRUE(ref.ok()) << ref.error().message;
        const double e_pull = rmse(pull->pixels, ref->pixels);
        EXPECT_GT(e_pull, 0.0);
        for (DrawPath d : {DrawPath::Indexed, DrawPath::Silhouette}) {
            s.render.draw = d;
            auto other = render_scene_once(*device, mesh, s);
            ASSERT_TRUE(other.ok()) << other.error().message;
            const std::string what = std::string(c.name) + ", " + draw_path_name(d);
            EXPECT_EQ(other->stats.draw_path, draw_path_name(d));
            EXPECT_EQ(other->stats.per_class, pull->stats.per_class) << what;
            EXPECT_EQ(other->stats.visible, pull->stats.visible) << what;
            if (d == DrawPath::Indexed) {
                // Rounding only: the thick vertex is formed in the
                // classification instead of the vertex stage (another
                // order of the same sums).
                EXPECT_LT(rmse(other->pixels, pull->pixels), 2e-6) << what;
                EXPECT_LT(max_abs_diff(other->pixels, pull->pixels), 1e-4) << what;
            } else {
                // The silhouette's fragments interpolate the fan from float
                // barycentrics, where the rasteriser snaps the fan's
                // vertices to 1/256 pixel (a thick vertex within a snap of
                // an outline edge folds the fan's triangle there): a few
                // pixels move by up to ~5e-4, in either direction from the
                // reference (measured: 3 to 10 of 4096 pixels here).
                EXPECT_LT(rmse(other->pixels, pull->pixels), 2e-5) << what;
                std::size_t moved = 0;
                for (std::size_t i = 0; i < other->pixels.size(); ++i)
                    moved += std::abs(other->pixels[i] - pull->pixels[i]) > 1e-4f;
                EXPECT_LT(moved, other->pixels.size() / 200) << what;
                EXPECT_LT(max_abs_diff(other->pixels, pull->pixels), 2e-3) << what;
            }
            // And the same error against the exact reference.
            EXPECT_NEAR(rmse(other->pixels, ref->pixels), e_pull, 1e-6) << what;
        }
    }
}

// Pairs of tets, one per 8-pixel cell of a 128^2 orthographic view (one
// world unit a pixel, looking down -z): A = (a, b, c, d) with d projecting
// a hair inside its outline edge bc (a piece d b c 0.0003 to 0.0043 px
// high, at the scale of the rasteriser's 1/256-pixel snap) and d raised
// above the plane abc, and B = (b, c, d, e) across the face bcd with e
// beyond bc. Face bcd is seen almost edge-on: the two tets' thicknesses
// change by hundreds per pixel near it, and which of them a pixel there
// belongs to is the snapped geometry's decision.
TetMesh sliver_pairs() {
    std::mt19937 rng(20261217);
    auto uniform = [&] { return double(rng() >> 8) / double(1u << 24); };  // [0, 1), the same on every library
    TetMesh m;
    std::vector<double> s;
    for (int cy = 0; cy < 16; ++cy)
        for (int cx = 0; cx < 16; ++cx) {
            const glm::dvec2 o(cx * 8.0, cy * 8.0);
            const glm::dvec2 b = o + glm::dvec2(1.0 + uniform(), 4.0 + uniform());
            const glm::dvec2 c = o + glm::dvec2(7.0 + 0.5 * uniform(), 4.0 + uniform());
            const glm::dvec2 n = glm::normalize(glm::dvec2(b.y - c.y, c.x - b.x));
            const glm::dvec2 a = 0.5 * (b + c) - 3.5 * n;
            const double t = 0.25 + 0.5 * uniform(), height = 0.0003 + 0.004 * uniform();
            const glm::dvec2 d = b + t * (c - b) - height * n;
            const glm::dvec2 e = 0.5 * (b + c) + 3.0 * n;
            const double zd = 1.0 + uniform(), ze = 0.5 * uniform();
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            for (const auto& [p, z] : {std::pair{a, 0.0}, {b, 0.0}, {c, 0.0}, {d, zd}, {e, ze}}) {
                m.positions.push_back({p.x, p.y, z});
                s.push_back(0.3 * z);
            }
            m.tets.push_back({base, base + 1, base + 2, base + 3});
            m.tets.push_back({base + 1, base + 2, base + 3, base + 4});
        }
    m.add_scalar("z", std::move(s));
    return m;
}

// The silhouette draw draws a tet whose fan has a piece thinner than the
// snap as its fan triangles (PT_SLIVER_FAN), so the rasteriser covers its
// pieces as it covers the neighbour's outline, as in the fan draw. Choosing
// the piece on float positions instead (the outline for every tet) put
// pixels in slivers whose neighbour the snapped outline left out: 0.018 off
// the indexed fans' image at a pixel of this mesh (0.03 to 0.21 on meshes
// of other seeds).
TEST_F(VkTest, SilhouetteDrawsSliverFansAsTheFans) {
    const TetMesh mesh = sliver_pairs();
    Scene s = basic_scene(128, 128, Colouring::Average);
    s.tf.points = {{0.0, {1.0, 0.5, 0.2}, 0.4}, {1.0, {1.0, 0.5, 0.2}, 0.4}};
    s.camera.projection = Projection::Orthographic;
    s.camera.eye = glm::dvec3(64.0, 64.0, 10.0);
    s.camera.target = glm::dvec3(64.0, 64.0, 0.0);
    s.camera.ortho_height = 128.0;
    s.camera.near_plane = 1.0;
    s.camera.far_plane = 30.0;
    s.render.draw = DrawPath::Indexed;
    auto fans = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(fans.ok()) << fans.error().message;
    s.render.draw = DrawPath::Silhouette;
    auto outlines = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(outlines.ok()) << outlines.error().message;
    EXPECT_EQ(outlines->stats.per_class, fans->stats.per_class);
    EXPECT_EQ(outlines->stats.sliver_fans, 512u) << "both tets of every pair have the sliver d b c";
    EXPECT_EQ(fans->stats.sliver_fans, 0u);
    EXPECT_LT(max_abs_diff(outlines->pixels, fans->pixels), 5e-3);
    // A mesh of ordinary cells has next to none: the outlines stay the draw.
    Scene g = basic_scene(64, 64, Colouring::Average);
    g.render.draw = DrawPath::Silhouette;
    auto grid = render_scene_once(*device, blob_grid(), g);
    ASSERT_TRUE(grid.ok()) << grid.error().message;
    EXPECT_LT(grid->stats.sliver_fans, grid->stats.visible / 100) << grid->stats.visible << " visible";
}

// A camera inside the mesh: near-plane (class 5) tets go through the
// index streams' corner ids and ray-cast per fragment, as in the pulled draw.
TEST_F(VkTest, IndexedFansDrawNearPlaneTetsLikePulledOnes) {
    const TetMesh mesh = blob_grid();
    Scene s = basic_scene(48, 48, Colouring::Preintegrated);
    s.camera.eye = glm::dvec3(0.1, 0.05, 0.2);
    s.camera.target = glm::dvec3(1.0, 0.3, 0.6);
    s.camera.near_plane = 0.05;
    s.render.draw = DrawPath::Pull;
    auto pull = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(pull.ok()) << pull.error().message;
    for (DrawPath d : {DrawPath::Indexed, DrawPath::Silhouette}) {
        s.render.draw = d;
        auto other = render_scene_once(*device, mesh, s);
        ASSERT_TRUE(other.ok()) << other.error().message;
        ASSERT_GT(other->stats.per_class[5], 0u) << "the camera must sit inside the mesh";
        EXPECT_EQ(other->stats.per_class, pull->stats.per_class) << draw_path_name(d);
        EXPECT_LT(rmse(other->pixels, pull->pixels), 2e-6) << draw_path_name(d);
    }
}

// The silhouette draw region by region of the screen (pt/ScreenRegions)
// gives the image of one draw bit for bit: every pixel blends the same
// fragments in the same order. 300 x 260 is 5 x 5 regions, the last ones
// cut, and tets cross their borders; with a near plane through the mesh's
// corner, class-5 tets (listed in every region) too. A region that dropped
// a tet near its border (a negative margin) fails here.
TEST_F(VkTest, ScreenRegionsDrawTheImageOfOneDraw) {
    const TetMesh mesh = blob_grid();
    for (const bool near_plane : {false, true}) {
        for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
            Scene s = basic_scene(300, 260, Colouring::Preintegrated);
            s.camera.projection = projection;
            s.tf.points = {{0.0, {0.1, 0.3, 1.0}, 0.5}, {0.6, {1.0, 0.8, 0.2}, 3.0}, {1.0, {1.0, 0.1, 0.1}, 6.0}};
            if (near_plane) {
                // The near plane just past the mesh's corner (-1, -1, -1),
                // 0.87 from the eye: the corner cell's tets are class 5.
                s.camera.eye = glm::dvec3(-1.5, -1.5, -1.5);
                s.camera.target = glm::dvec3(0.0);
                s.camera.near_plane = 0.9;
            }
            const std::string what = std::string(near_plane ? "near plane, " : "") +
                                     (projection == Projection::Perspective ? "perspective" : "ortho");
            ASSERT_TRUE(s.render.screen_regions) << "the default";
            auto regions = render_scene_once(*device, mesh, s);
            ASSERT_TRUE(regions.ok()) << regions.error().message;
            s.render.screen_regions = false;
            auto whole = render_scene_once(*device, mesh, s);
            ASSERT_TRUE(whole.ok()) << whole.error().message;
            EXPECT_GT(regions->stats.region_draws, 1u) << what;
            EXPECT_EQ(whole->stats.region_draws, 0u) << what;
            if (near_plane) {
                EXPECT_GT(regions->stats.per_class[5], 0u) << what;
            }
            EXPECT_EQ(max_abs_diff(regions->pixels, whole->pixels), 0.0) << what;
        }
    }
}

// The silhouette draw is the default; the pulled one builds neither the index
// stream nor the thick vertices, the indexed draw no order buffer, the
// silhouette its draw records and no thick vertex, neither a static fan
// pattern, and the silhouette's index stream holds half the indices.
TEST_F(VkTest, EachFanDrawCreatesOnlyItsOwnResources) {
    const TetMesh mesh = blob_grid();
    Scene s = basic_scene(16, 16, Colouring::Average);
    EXPECT_EQ(s.render.draw, DrawPath::Silhouette);
    auto has = [](const std::vector<std::string>& names, const char* n) {
        return std::find(names.begin(), names.end(), n) != names.end();
    };
    auto device_bytes = [&] {
        std::uint64_t total = 0;
        for (const auto& [purpose, bytes] : device->memory().bytes_by_purpose()) total += bytes;
        return total;
    };
    std::uint64_t bytes[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
        const bool silhouette = i == 0;
        s.render.draw = silhouette ? DrawPath::Silhouette : DrawPath::Indexed;
        auto r = PtRenderer::create(*device, mesh, s);
        ASSERT_TRUE(r.ok()) << r.error().message;
        bytes[i] = device_bytes();
        const auto names = (*r)->resource_names();
        EXPECT_TRUE(has(names, "index_stream") && has(names, "case_words"));
        EXPECT_FALSE(has(names, "draw_command"));
        // The silhouette's vertex stage reads its records in draw order
        // (gathered by tet from the sort's order); the classification writes
        // the indexed draw's thick vertex only.
        EXPECT_EQ(has(names, "draw_records"), silhouette);
        EXPECT_EQ(has(names, "order"), silhouette);
        EXPECT_EQ(has(names, "thick"), !silhouette);
    }
    // The silhouette's index stream: 6 indices a tet at most instead of 12,
    // 4 bytes each, with room for 1/64 of the tets as sliver fans; its
    // records (48 bytes a grid texel) instead of the thick vertex (32), and
    // the order (4 bytes a tet). Allocations round up to their alignment.
    const double saved = double(bytes[1]) - double(bytes[0]);
    const auto n = static_cast<std::uint32_t>(mesh.tet_count());
    const std::uint32_t grid_w = std::bit_ceil(static_cast<std::uint32_t>(std::ceil(std::sqrt(double(n)))));
    const double texels = double(grid_w) * double((n + grid_w - 1) / grid_w);
    const double want = 4.0 * (double(kFanIndicesPerTet) * n - double(silhouette_index_capacity(n, n / 64))) +
                        (32.0 - 48.0) * texels - 4.0 * n;
    EXPECT_NEAR(saved, want, 0.02 * std::abs(want) + 1024.0);
    s.render.draw = DrawPath::Pull;
    auto pull = PtRenderer::create(*device, mesh, s);
    ASSERT_TRUE(pull.ok()) << pull.error().message;
    const auto rp = (*pull)->resource_names();
    EXPECT_TRUE(has(rp, "order") && has(rp, "draw_command"));
    EXPECT_FALSE(has(rp, "index_stream") || has(rp, "thick") || has(rp, "case_words"));
}

}  // namespace
}  // namespace ptvk
