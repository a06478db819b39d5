// End-to-end tests of the PT pipeline on lavapipe: analytic slabs, single
// tets against a CPU integration of the same ray segment, GPU vs CPU
// classification, and "leave out what the scene does not need".
#include "VkTestSupport.hpp"

#include "mesh/Generators.hpp"
#include "pt/CaseTable.hpp"
#include "pt/CpuClassifier.hpp"
#include "pt/OpticalModel.hpp"
#include "render/HalfFloatDrift.hpp"
#include "vk/Pipeline.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace ptvk::test {
namespace {

TetMesh slab(double d) {
    GridGenerator g;
    g.cells = {6, 6, 3};
    g.min = {-1.0, -1.0, 0.0};
    g.max = {1.0, 1.0, d};
    g.field = GeneratorField::Constant;
    g.split = HexSplit::Five;
    return generate_grid(g);
}

struct SlabCase {
    Colouring colouring;
    Projection projection;
};

class SlabTest : public VkTest, public ::testing::WithParamInterface<SlabCase> {};

// A homogeneous slab of known thickness d: alpha = 1 - exp(-tau * l) at every
// covered pixel, with l = d / |cos(angle to the slab normal)| (exact
// perspective thickness), and colour = C * alpha (premultiplied).
TEST_P(SlabTest, AlphaIsOneMinusExpTauD) {
    const double d = 0.37, tau = 2.0;
    const TetMesh mesh = slab(d);
    Scene s = basic_scene(64, 64, GetParam().colouring);
    s.camera.projection = GetParam().projection;
    look_down_at_slab(s);
    auto out = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(out.ok()) << out.error().message;
    const CameraState& cam = out->cam;
    const std::vector<float>* img = &out->pixels;
    double worst = 0;
    std::uint32_t wx = 0, wy = 0;
    for (std::uint32_t y = 0; y < 64; ++y)
        for (std::uint32_t x = 0; x < 64; ++x) {
            const Ray ray = pixel_ray(cam, x, y, 64, 64);
            const double l = d / std::abs(ray.dir.z);
            const double alpha = 1.0 - std::exp(-tau * l);
            const float* p = &(*img)[4 * (std::size_t(y) * 64 + x)];
            const double e = std::max({std::abs(p[3] - alpha), std::abs(p[0] - 1.0 * alpha),
                                       std::abs(p[1] - 0.5 * alpha), std::abs(p[2] - 0.25 * alpha)});
            if (e > worst) {
                worst = e;
                wx = x;
                wy = y;
            }
        }
    // Orthographic meets 1e-4. Perspective views with faces seen nearly
    // edge-on (the eye is 0.05 off the x = 0 face plane) measure up to
    // 2.4e-4: the float thickness of a tet whose projection is a sliver is
    // ill-conditioned (the stress suite's sliver cases bound it).
    const double bound = GetParam().projection == Projection::Orthographic ? 1e-4 : 5e-4;
    EXPECT_LT(worst, bound) << "at pixel " << wx << ", " << wy << ": alpha " << (*img)[4 * (wy * 64 + wx) + 3];
}

INSTANTIATE_TEST_SUITE_P(Both, SlabTest,
                         ::testing::Values(SlabCase{Colouring::Average, Projection::Orthographic},
                                           SlabCase{Colouring::Preintegrated, Projection::Orthographic},
                                           SlabCase{Colouring::Average, Projection::Perspective},
                                           SlabCase{Colouring::Preintegrated, Projection::Perspective}));

// The camera inside the mesh: tets crossing the near plane are drawn by the
// exact per-fragment path (class 5), not dropped. Looking down -z from
// inside the slab, every pixel's ray runs from the near plane to the slab's
// z = 0 face: l = (eye.z - near) / |dir.z|.
TEST_P(SlabTest, CameraInsideTheSlab) {
    const double d = 0.37, tau = 2.0, near = 0.01;
    const TetMesh mesh = slab(d);
    Scene s = basic_scene(64, 64, GetParam().colouring);
    s.camera.projection = GetParam().projection;
    s.camera.eye = glm::dvec3(0.05, -0.03, 0.2);
    s.camera.target = glm::dvec3(0.05, -0.03, -1.0);
    s.camera.fov_y_deg = 60.0;
    s.camera.ortho_height = 0.8;
    s.camera.near_plane = near;
    s.camera.far_plane = 5.0;
    auto out = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(out.ok()) << out.error().message;
    const CameraState& cam = out->cam;
    const std::vector<float>* img = &out->pixels;
    EXPECT_GT(out->stats.per_class[5], 0u) << "some tets must cross the near plane";
    double worst = 0;
    for (std::uint32_t y = 0; y < 64; ++y)
        for (std::uint32_t x = 0; x < 64; ++x) {
            const Ray ray = pixel_ray(cam, x, y, 64, 64);
            const double l = (0.2 - near) / std::abs(ray.dir.z);
            const double alpha = 1.0 - std::exp(-tau * l);
            worst = std::max(worst, std::abs((*img)[4 * (std::size_t(y) * 64 + x) + 3] - alpha));
        }
    EXPECT_LT(worst, 1e-4);
}

// Ray / tet intersection in double: entry and exit parameters.
bool clip_ray(const Ray& ray, const std::array<glm::dvec3, 4>& v, double& t0, double& t1) {
    t0 = -1e300;
    t1 = 1e300;
    static const int faces[4][4] = {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}};
    for (const auto& f : faces) {
        glm::dvec3 n = glm::cross(v[f[1]] - v[f[0]], v[f[2]] - v[f[0]]);
        if (glm::dot(n, v[f[3]] - v[f[0]]) > 0) n = -n;  // outward
        const double dn = glm::dot(n, ray.dir), dist = glm::dot(n, v[f[0]] - ray.origin);
        if (std::abs(dn) < 1e-300) {
            if (dist < 0) return false;
            continue;
        }
        const double t = dist / dn;
        if (dn > 0) t1 = std::min(t1, t);
        else t0 = std::max(t0, t);
    }
    return t1 > t0;
}

// Scalar at a point inside a tet (barycentric).
double tet_scalar(const std::array<glm::dvec3, 4>& v, const std::array<double, 4>& s, const glm::dvec3& p) {
    const double vol = glm::dot(v[1] - v[0], glm::cross(v[2] - v[0], v[3] - v[0]));
    double w[4];
    w[1] = glm::dot(p - v[0], glm::cross(v[2] - v[0], v[3] - v[0])) / vol;
    w[2] = glm::dot(v[1] - v[0], glm::cross(p - v[0], v[3] - v[0])) / vol;
    w[3] = glm::dot(v[1] - v[0], glm::cross(v[2] - v[0], p - v[0])) / vol;
    w[0] = 1 - w[1] - w[2] - w[3];
    return w[0] * s[0] + w[1] * s[1] + w[2] * s[2] + w[3] * s[3];
}

class SingleTetTest : public VkTest, public ::testing::WithParamInterface<Colouring> {};

// One tet, many cameras: every pixel whose ray crosses the tet well inside
// it matches the CPU integration of that ray's segment. Colour and tau are
// linear in s, so the only differences are float rounding and, for
// pre-integration, the psi table's bilinear interpolation.
TEST_P(SingleTetTest, MatchesCpuSegmentIntegration) {
    const Colouring colouring = GetParam();
    TetMesh mesh;
    mesh.positions = {{0.1, -0.2, 0.0}, {1.0, 0.1, 0.2}, {0.2, 0.9, -0.1}, {0.4, 0.3, 0.9}};
    mesh.tets = {{0, 1, 2, 3}};
    mesh.add_scalar("s", {0.0, 1.0, 0.3, 0.7});
    Scene s = basic_scene(48, 48, colouring);
    s.tf.points = {{0.0, {1.0, 0.2, 0.0}, 0.5}, {1.0, {0.0, 0.4, 1.0}, 4.0}};
    std::array<glm::dvec3, 4> v;
    for (int i = 0; i < 4; ++i) v[i] = mesh.positions[i] - mesh.bounds().center();
    const std::array<double, 4> sc = {0.0, 1.0, 0.3, 0.7};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::array<int, 5> classes_seen{};
    const glm::dvec3 c_lo(1.0, 0.2, 0.0), c_hi(0.0, 0.4, 1.0);
    for (int view = 0; view < 6; ++view) {
        s.camera.projection = view % 2 ? Projection::Orthographic : Projection::Perspective;
        s.camera.direction = glm::dvec3(u(rng), u(rng), u(rng));
        s.camera.distance = 1.5;
        auto r = PtRenderer::create(*device, mesh, s);
        ASSERT_TRUE(r.ok()) << r.error().message;
        const CameraState cam = make_camera(s.camera, mesh.bounds(), (*r)->origin(), 1.0);
        auto st = (*r)->render(cam);
        ASSERT_TRUE(st.ok()) << st.error().message;
        for (int c = 1; c <= 4; ++c) classes_seen[c] += int(st->per_class[c]);
        auto img = (*r)->read_image();
        ASSERT_TRUE(img.ok());
        double worst = 0;
        int compared = 0;
        for (std::uint32_t y = 0; y < 48; ++y)
            for (std::uint32_t x = 0; x < 48; ++x) {
                // Only pixels whose whole neighbourhood hits the tet: edge
                // pixels differ by rasterisation coverage, not integration.
                bool inside = true;
                double t0 = 0, t1 = 0;
                for (int dy = -1; dy <= 1 && inside; ++dy)
                    for (int dx = -1; dx <= 1 && inside; ++dx) {
                        const int xx = int(x) + dx, yy = int(y) + dy;
                        if (xx < 0 || yy < 0 || xx >= 48 || yy >= 48) inside = false;
                        else {
                            double a0, a1;
                            inside = clip_ray(pixel_ray(cam, std::uint32_t(xx), std::uint32_t(yy), 48, 48), v, a0, a1);
                        }
                    }
                const Ray ray = pixel_ray(cam, x, y, 48, 48);
                if (!inside || !clip_ray(ray, v, t0, t1)) continue;
                const double sf = tet_scalar(v, sc, ray.origin + t0 * ray.dir);
                const double sb = tet_scalar(v, sc, ray.origin + t1 * ray.dir);
                const double l = t1 - t0;
                glm::dvec4 want;
                if (colouring == Colouring::Average) {
                    const double sm = 0.5 * (sf + sb);
                    const double tau = 0.5 + 3.5 * sm;
                    const double a = 1.0 - std::exp(-tau * l);
                    want = glm::dvec4(glm::mix(c_lo, c_hi, sm) * a, a);
                } else {
                    want = integrate_segment_linear(glm::mix(c_lo, c_hi, sf), 0.5 + 3.5 * sf, glm::mix(c_lo, c_hi, sb),
                                                    0.5 + 3.5 * sb, l);
                }
                const float* p = &(*img)[4 * (std::size_t(y) * 48 + x)];
                for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(double(p[k]) - want[k]));
                ++compared;
            }
        EXPECT_GT(compared, 20) << "view " << view;
        EXPECT_LT(worst, colouring == Colouring::Average ? 2e-4 : 2e-3) << "view " << view;
    }
    EXPECT_GT(classes_seen[1] + classes_seen[2], 0);
}

INSTANTIATE_TEST_SUITE_P(Both, SingleTetTest, ::testing::Values(Colouring::Average, Colouring::Preintegrated));

// n separate random tets: each centre from `centre()`, its four vertices
// within `spread` of it per axis, scalars in [0, 1] (the draws interleaved
// in that order, so a seed gives one mesh).
template <class Centre>
TetMesh random_tet_soup(int n, double spread, std::mt19937& rng, Centre centre) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), small(-spread, spread);
    TetMesh mesh;
    std::vector<double> values;
    for (int t = 0; t < n; ++t) {
        const glm::dvec3 c = centre();
        for (int k = 0; k < 4; ++k) {
            mesh.positions.push_back(c + glm::dvec3(small(rng), small(rng), small(rng)));
            values.push_back(0.5 + 0.5 * u(rng));
        }
        const auto b = static_cast<std::uint32_t>(4 * t);
        mesh.tets.push_back({b, b + 1, b + 2, b + 3});
    }
    mesh.add_scalar("s", values);
    return mesh;
}

// One frame of `s` from its own camera, and the classification it wrote
// (read back from the device).
struct Classified {
    std::unique_ptr<PtRenderer> renderer;
    CameraState cam;
    FrameStats stats;
    PtRenderer::Classification cls;
};
Result<Classified> classify_once(vk::Device& device, const TetMesh& mesh, const Scene& s) {
    Classified out;
    PTVK_TRY(out.renderer, PtRenderer::create(device, mesh, s));
    out.cam = make_camera(s.camera, mesh.bounds(), out.renderer->origin(), 1.0);
    PTVK_TRY(out.stats, out.renderer->render(out.cam));
    PTVK_TRY(out.cls, out.renderer->read_classification());
    return out;
}

// The classification images read back from the GPU agree with the CPU
// classifier in double for a few thousand random tets and several cameras,
// in the classification of each draw: the silhouette draw's (the default),
// which writes no thickness (its record gather rebuilds the segment), and
// the indexed draw's, whose thickness is checked too.
TEST_F(VkTest, GpuClassificationMatchesCpu) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const TetMesh mesh = random_tet_soup(3000, 0.15, rng, [&] { return glm::dvec3(u(rng), u(rng), u(rng)); });
    const int n = static_cast<int>(mesh.tet_count());
    const std::vector<double>& values = mesh.scalar();
    Scene s = basic_scene(32, 32, Colouring::Average);
    for (int view = 0; view < 8; ++view) {
        s.render.draw = view < 4 ? DrawPath::Silhouette : DrawPath::Indexed;
        s.camera.projection = view % 2 ? Projection::Orthographic : Projection::Perspective;
        s.camera.direction = glm::dvec3(u(rng), u(rng), u(rng));
        auto run = classify_once(*device, mesh, s);
        ASSERT_TRUE(run.ok()) << run.error().message;
        const CameraState& cam = run->cam;
        const PtRenderer::Classification* cls = &run->cls;
        const auto& r = run->renderer;
        const CpuCamera cc{cam.view, cam.proj, cam.eye, cam.ortho};
        int mismatches = 0;
        double worst_l = 0, worst_key = 0;
        for (int t = 0; t < n; ++t) {
            std::array<glm::dvec3, 4> v;
            std::array<double, 4> sv;
            for (int k = 0; k < 4; ++k) {
                // The GPU sees float positions relative to the origin.
                const glm::dvec3 q = mesh.positions[mesh.tets[t][k]] - r->origin();
                v[k] = glm::dvec3(glm::vec3(q));
                sv[k] = values[mesh.tets[t][k]];
            }
            const CpuTetClass want = classify_tet(v, sv, cc, s.render.zero_tolerance);
            std::uint32_t word;
            std::memcpy(&word, &cls->geom[4 * t + 3], 4);
            const std::uint32_t got_cls = word & 7u;
            if (got_cls != want.cls) {
                ++mismatches;
                continue;
            }
            if (want.cls >= 1 && want.cls <= 4) {
                EXPECT_EQ(word & 0xffffu, want.word & 0xffffu) << "tet " << t;
                if (s.render.draw == DrawPath::Indexed)
                    worst_l = std::max(worst_l, std::abs(cls->geom[4 * t + 2] - want.thickness) / (1e-3 + want.thickness));
                worst_key = std::max(worst_key, std::abs(cls->keys[t] - want.key) / want.key);
            }
        }
        EXPECT_EQ(mismatches, 0) << "view " << view;
        EXPECT_LT(worst_l, 1e-3) << "view " << view;
        EXPECT_LT(worst_key, 1e-5) << "view " << view;
    }
}

// Tets straddling the near plane (a vertex between the eye and the near
// plane: clip w > 0 but clip z < 0, or behind the eye) go to the near-plane
// path on the GPU and in the CPU classifier alike, and tets wholly beyond it
// get the same class: one definition, so that the classifier the tests
// trust is the one the renderer runs. Before, the CPU sent a tet there only
// for w <= 0 and classified the rest.
TEST_F(VkTest, GpuAndCpuAgreeOnTetsStraddlingTheNearPlane) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0), depth(-0.6, 0.6);
    // Centres at view depths 0.4..1.6 in front of an eye at z = 3 looking
    // down -z with the near plane at 1: many tets cross it.
    const TetMesh mesh =
        random_tet_soup(2000, 0.3, rng, [&] { return glm::dvec3(0.3 * u(rng), 0.3 * u(rng), 2.0 + depth(rng)); });
    const int n = static_cast<int>(mesh.tet_count());
    const std::vector<double>& values = mesh.scalar();
    Scene s = basic_scene(32, 32, Colouring::Average);
    s.camera.projection = Projection::Perspective;
    s.camera.eye = glm::dvec3(0.0, 0.0, 3.0);
    s.camera.target = glm::dvec3(0.0, 0.0, 0.0);
    s.camera.near_plane = 1.0;
    s.camera.fov_y_deg = 60.0;
    auto run = classify_once(*device, mesh, s);
    ASSERT_TRUE(run.ok()) << run.error().message;
    const CameraState& cam = run->cam;
    const PtRenderer::Classification* cls = &run->cls;
    const auto& r = run->renderer;
    const CpuCamera cc{cam.view, cam.proj, cam.eye, cam.ortho};
    int mismatches = 0, near_tets = 0, cpu_w_only = 0;
    for (int t = 0; t < n; ++t) {
        std::array<glm::dvec3, 4> v;
        std::array<double, 4> sv;
        bool w_nonpositive = false;
        for (int k = 0; k < 4; ++k) {
            const glm::dvec3 q = mesh.positions[mesh.tets[t][k]] - r->origin();
            v[k] = glm::dvec3(glm::vec3(q));
            sv[k] = values[mesh.tets[t][k]];
            w_nonpositive = w_nonpositive || !((cc.proj * cc.view * glm::dvec4(v[k], 1.0)).w > 0.0);
        }
        const CpuTetClass want = classify_tet(v, sv, cc, s.render.zero_tolerance);
        std::uint32_t word;
        std::memcpy(&word, &cls->geom[4 * t + 3], 4);
        mismatches += (word & 7u) != want.cls ? 1 : 0;
        near_tets += want.cls == ptvk::kClassNearPlane ? 1 : 0;
        cpu_w_only += want.cls == ptvk::kClassNearPlane && !w_nonpositive ? 1 : 0;
    }
    EXPECT_EQ(mismatches, 0);
    // The case exercises what it claims: tets in front of the near plane
    // that the old w <= 0 rule would have classified.
    EXPECT_GT(cpu_w_only, 100);
    EXPECT_LT(near_tets, n);
}

// Class 3 with d off the edge ab by less than the zero-test tolerance: the
// thick vertex's parameter on ab is where the line cd meets ab (the affine
// dependency), on the GPU as in the CPU classifier (class 3 of Marroquim et
// al. 2006, Section 3.1). The GPU used to project d perpendicularly onto ab
// instead, 8e-5 away here. In the silhouette and the indexed draws'
// classifications; the indexed one's thickness too (the silhouette's
// writes none).
TEST_F(VkTest, GpuClass3ParameterIsTheCpuClassifiers) {
    TetMesh mesh;
    mesh.positions = {{0.0, 0.0, 0.0}, {4.0, 0.0, 1.0}, {1.0, 3.0, 0.5}, {1.5, 0.002, 2.0}};
    mesh.tets = {{0, 1, 2, 3}};
    mesh.add_scalar("s", {0.0, 1.0, 0.5, 0.25});
    for (const DrawPath draw : {DrawPath::Silhouette, DrawPath::Indexed}) {
        Scene s = basic_scene(32, 32, Colouring::Average);
        s.render.draw = draw;
        s.render.zero_tolerance = 1e-3;  // |cross| / S^2 = 5e-4 here: d counts as on ab
        s.camera.projection = Projection::Orthographic;
        s.camera.direction = glm::dvec3(0.0, 0.0, 1.0);
        auto run = classify_once(*device, mesh, s);
        ASSERT_TRUE(run.ok()) << run.error().message;
        const CameraState& cam = run->cam;
        const PtRenderer::Classification* cls = &run->cls;
        const auto& r = run->renderer;
        std::array<glm::dvec3, 4> v;
        for (int k = 0; k < 4; ++k) v[k] = glm::dvec3(glm::vec3(mesh.positions[k] - r->origin()));
        const CpuTetClass want = classify_tet(v, {0.0, 1.0, 0.5, 0.25}, {cam.view, cam.proj, cam.eye, cam.ortho},
                                              s.render.zero_tolerance);
        std::uint32_t word;
        std::memcpy(&word, &cls->geom[3], 4);
        ASSERT_EQ(want.cls, 3u);
        ASSERT_EQ(word & 0xffffu, want.word & 0xffffu);
        EXPECT_NEAR(cls->geom[0], want.params.x, 2e-6);
        if (draw == DrawPath::Indexed) {
            EXPECT_NEAR(cls->geom[2], want.thickness, 1e-5);
        }
        // The perpendicular projection of d onto ab, the old GPU parameter, is
        // measurably elsewhere: the check above tells the two apart.
        const auto o = ptvk::case_order(want.word);
        const glm::dvec2 pa(v[o[0]]), pb(v[o[1]]), pd(v[o[3]]);
        const double u_perp = glm::dot(pd - pa, pb - pa) / glm::dot(pb - pa, pb - pa);
        EXPECT_GT(std::abs(u_perp - want.params.x), 2e-5);
    }
}

// The psi table is computed and uploaded only when a frame reads it: never
// under a TF of one tau or of small, close optical depths (their closed
// form and series; the scene's TF here is of one tau, so the renderer is
// built without it), and on the first frame after a TF change that needs
// it, whose image is then a fresh renderer's bit for bit (a stand-in table
// left bound would give Psi = 1 everywhere).
TEST_F(VkTest, PsiTableOnlyWhenAFrameReadsIt) {
    const TetMesh mesh = slab(0.3);
    Scene s = basic_scene(16, 16, Colouring::Preintegrated);
    auto r = PtRenderer::create(*device, mesh, s);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const CameraState cam = make_camera(s.camera, mesh.bounds(), (*r)->origin(), 1.0);
    const std::uint64_t table = std::uint64_t(512) * 512 * 4;
    for (double tau_end : {2.0, 2.2}) {  // one tau; then a gentle ramp (the series)
        TransferFunction tf = s.tf;
        tf.points.back().tau = tau_end;
        ASSERT_TRUE((*r)->set_transfer_function(tf).ok());
        auto st = (*r)->render(cam);
        ASSERT_TRUE(st.ok()) << st.error().message;
        EXPECT_LT(device->memory().bytes_by_purpose().at("psi_table"), table) << st->draw_variant;
    }
    Scene steep = s;
    steep.tf.points.back().tau = 30.0;
    ASSERT_TRUE((*r)->set_transfer_function(steep.tf).ok());
    auto st = (*r)->render(cam);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_EQ(st->draw_variant, "draw_fans_preintegrated");
    EXPECT_EQ(device->memory().bytes_by_purpose().at("psi_table"), table);
    auto img = (*r)->read_image();
    ASSERT_TRUE(img.ok());
    auto fresh = render_scene_once(*device, mesh, steep);
    ASSERT_TRUE(fresh.ok()) << fresh.error().message;
    EXPECT_EQ(*img, fresh->pixels);
}

// Leave out what the scene does not need: with average colouring there is
// no psi table and no pre-integration pipeline, and the reverse.
TEST_F(VkTest, OnlyTheSelectedColouringIsBuilt) {
    const TetMesh mesh = slab(0.3);
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        const auto before = device->memory().bytes_by_purpose();
        Scene s = basic_scene(16, 16, c);
        // tau varies steeply, so pre-integration reads its table (a TF of
        // one tau builds the closed-form variant instead, and one of small,
        // close optical depths the series variant).
        s.tf.points.back().tau = 30.0;
        auto r = PtRenderer::create(*device, mesh, s);
        ASSERT_TRUE(r.ok()) << r.error().message;
        const auto& reg = vk::PipelineRegistry::instance();
        const auto mem = device->memory().bytes_by_purpose();
        if (c == Colouring::Average) {
            EXPECT_EQ(reg.count("draw_fans_average"), 1);
            EXPECT_EQ(reg.count("draw_fans_preintegrated"), 0);
            EXPECT_EQ(mem.count("psi_table"), 0u);
        } else {
            EXPECT_EQ(reg.count("draw_fans_average"), 0);
            EXPECT_EQ(reg.count("draw_fans_preintegrated"), 1);
            // The scene's own TF reads the table: it is built with the renderer.
            EXPECT_EQ(mem.at("psi_table"), std::uint64_t(512) * 512 * 4);
        }
        // The TF has no texel of tau = 0: the classification's
        // transparency test is compiled out.
        EXPECT_EQ(reg.count("classify_opaque_tf"), 1);
        EXPECT_EQ(reg.count("classify"), 0);
        // Benchmark-only and on-demand pieces are absent by default.
        EXPECT_EQ(reg.count("raster_baseline"), 0);
        EXPECT_EQ(reg.count("capture_fans"), 0);
        EXPECT_EQ(mem.count("baseline"), 0u);
        EXPECT_EQ(reg.count("draw_fans_average_near") + reg.count("draw_fans_preintegrated_near"), 0)
            << "the near-plane pipeline is built only when a frame needs it";
        (void)before;
    }
    EXPECT_EQ(vk::PipelineRegistry::instance().live().size(), 0u) << "pipelines outlived their renderer";
}

// Tets viewed exactly edge-on: with an orthographic camera looking down -z,
// a vertex straight above another projects onto it (class 4, two zero
// tests) and a vertex above the middle of an edge projects onto that edge
// (class 3, one zero test). Coordinates are exact in float after
// recentring, so the zero tests are exactly zero on the GPU too; the image
// matches the CPU ray integration like any other tet, in the silhouette
// and the indexed draw (whose classification writes the thickness).
TEST_F(VkTest, EdgeOnTetsAreClass3And4) {
    struct Case {
        std::array<glm::dvec3, 4> v;
        std::uint32_t cls;
    };
    const Case cases[] = {
        {{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)}, 4u},
        {{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0.5, 0, 1)}, 3u},
    };
    for (const DrawPath draw : {DrawPath::Silhouette, DrawPath::Indexed}) {
        for (const Case& c : cases) {
            TetMesh mesh;
            mesh.positions.assign(c.v.begin(), c.v.end());
            mesh.tets = {{0, 1, 2, 3}};
            mesh.add_scalar("s", {0.0, 1.0, 0.5, 0.25});
            Scene s = basic_scene(48, 48, Colouring::Average);
            s.render.draw = draw;
            s.tf.points = {{0.0, {1.0, 0.2, 0.0}, 0.5}, {1.0, {0.0, 0.4, 1.0}, 4.0}};
            s.camera.projection = Projection::Orthographic;
            s.camera.direction = glm::dvec3(0, 0, 1);
            s.camera.up = glm::dvec3(0, 1, 0);
            auto run = classify_once(*device, mesh, s);
            ASSERT_TRUE(run.ok()) << run.error().message;
            const CameraState& cam = run->cam;
            const PtRenderer::Classification* cls = &run->cls;
            const auto& r = run->renderer;
            EXPECT_EQ(run->stats.per_class[c.cls], 1u) << "expected class " << c.cls;
            if (draw == DrawPath::Indexed) {
                EXPECT_NEAR(cls->geom[2], 1.0, 1e-6) << "thickness of the edge-on segment";
            }
            auto img = r->read_image();
            ASSERT_TRUE(img.ok());
            std::array<glm::dvec3, 4> v;
            for (int i = 0; i < 4; ++i) v[i] = c.v[i] - r->origin();
            const std::array<double, 4> sc = {0.0, 1.0, 0.5, 0.25};
            double worst = 0;
            int compared = 0;
            for (std::uint32_t y = 1; y + 1 < 48; ++y)
                for (std::uint32_t x = 1; x + 1 < 48; ++x) {
                    bool inside = true;
                    for (int dy = -1; dy <= 1 && inside; ++dy)
                        for (int dx = -1; dx <= 1 && inside; ++dx) {
                            double a0, a1;
                            inside = clip_ray(pixel_ray(cam, x + dx, y + dy, 48, 48), v, a0, a1);
                        }
                    double t0, t1;
                    const Ray ray = pixel_ray(cam, x, y, 48, 48);
                    if (!inside || !clip_ray(ray, v, t0, t1)) continue;
                    const double sm = 0.5 * (tet_scalar(v, sc, ray.origin + t0 * ray.dir) + tet_scalar(v, sc, ray.origin + t1 * ray.dir));
                    const double a = 1.0 - std::exp(-(0.5 + 3.5 * sm) * (t1 - t0));
                    worst = std::max(worst, std::abs(double((*img)[4 * (std::size_t(y) * 48 + x) + 3]) - a));
                    ++compared;
                }
            EXPECT_GT(compared, 50);
            EXPECT_LT(worst, 2e-4) << "class " << c.cls << ", " << draw_path_name(draw);
        }
    }
}

// RGBA16F accumulation: the slab still matches 1 - exp(-tau d), to half
// precision.
TEST_F(VkTest, HalfFloatFramebuffer) {
    const TetMesh mesh = slab(0.37);
    Scene s = basic_scene(32, 32, Colouring::Average);
    s.render.framebuffer = FramebufferFormat::Rgba16f;
    s.camera.projection = Projection::Orthographic;
    look_down_at_slab(s);
    auto out = render_scene_once(*device, mesh, s);
    ASSERT_TRUE(out.ok()) << out.error().message;
    const CameraState& cam = out->cam;
    const std::vector<float>* img = &out->pixels;
    const double l = 0.37 / std::abs(pixel_ray(cam, 16, 16, 32, 32).dir.z);
    const double alpha = 1.0 - std::exp(-2.0 * l);
    double worst = 0;
    for (std::size_t i = 3; i < img->size(); i += 4) worst = std::max(worst, std::abs((*img)[i] - alpha));
    EXPECT_LT(worst, 2e-3);
    EXPECT_GT(worst, 0.0) << "half-float accumulation cannot be exact here";
}

// The RGBA16F drift prediction reads the same frame statistics whichever
// draw ran: the silhouette draw's classification writes no thickness
// (geom z = 0), and its per-layer alpha read 0 (a prediction of N layers
// where 1/alpha bounds them). The alpha bound below is what catches that;
// the draws' agreement checks that they drew the same tets.
TEST_F(VkTest, HalfFloatDriftIsTheSameInEveryDraw) {
    const TetMesh mesh = slab(0.37);
    std::vector<HalfFloatDrift> drifts;
    for (DrawPath d : {DrawPath::Silhouette, DrawPath::Indexed, DrawPath::Pull}) {
        Scene s = basic_scene(32, 32, Colouring::Average);
        s.render.framebuffer = FramebufferFormat::Rgba16f;
        s.render.draw = d;
        look_down_at_slab(s);
        auto setup = RenderSetup::create_on(*device, s, mesh);
        ASSERT_TRUE(setup.ok()) << setup.error().message;
        const CameraState cam = (*setup)->frame_camera(0, 1);
        ASSERT_TRUE((*setup)->renderer().render(cam).ok());
        auto pixels = (*setup)->renderer().read_image();
        auto cls = (*setup)->renderer().read_classification();
        ASSERT_TRUE(pixels.ok() && cls.ok());
        drifts.push_back(predict_half_float_drift(mesh, s, cam, (*setup)->origin(), *cls, *pixels));
    }
    EXPECT_GT(drifts[0].layer_alpha, 0.01) << "tau 2 over cells 0.12 thick";
    for (std::size_t i = 1; i < drifts.size(); ++i) {
        EXPECT_NEAR(drifts[i].layer_alpha, drifts[0].layer_alpha, 1e-9 + 1e-6 * drifts[0].layer_alpha) << i;
        EXPECT_DOUBLE_EQ(drifts[i].depth_complexity, drifts[0].depth_complexity) << i;
    }
}

// Changing the transfer function re-uploads the 1D texture only: the psi
// table and every other allocation stay as they were, and the image follows.
TEST_F(VkTest, TransferFunctionChangeReuploadsOnlyTheTexture) {
    const TetMesh mesh = slab(0.37);
    Scene s = basic_scene(16, 16, Colouring::Preintegrated);
    s.camera.projection = Projection::Orthographic;
    s.camera.eye = glm::dvec3(0.0, 0.0, 3.0);
    s.camera.target = glm::dvec3(0.0);
    s.camera.ortho_height = 0.8;
    auto r = PtRenderer::create(*device, mesh, s);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const CameraState cam = make_camera(s.camera, mesh.bounds(), (*r)->origin(), 1.0);
    ASSERT_TRUE((*r)->render(cam).ok());
    const auto before = device->memory().bytes_by_purpose();
    TransferFunction tf = s.tf;
    for (auto& p : tf.points) p.tau *= 2.0;
    ASSERT_TRUE((*r)->set_transfer_function(tf).ok());
    EXPECT_EQ(device->memory().bytes_by_purpose(), before);
    ASSERT_TRUE((*r)->render(cam).ok());
    auto img = (*r)->read_image();
    ASSERT_TRUE(img.ok());
    EXPECT_NEAR((*img)[4 * (8 * 16 + 8) + 3], 1.0 - std::exp(-4.0 * 0.37), 1e-4);
}

// The benchmark's raster-only baseline: built only on request, redraws the
// captured triangles validation-clean, and the PT frame after it is intact.
TEST_F(VkTest, RasterBaselineOnRequest) {
    const TetMesh mesh = slab(0.3);
    Scene s = basic_scene(32, 32, Colouring::Average);
    s.render.raster_baseline = true;
    auto r = PtRenderer::create(*device, mesh, s);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(vk::PipelineRegistry::instance().count("raster_baseline"), 1);
    EXPECT_GT(device->memory().bytes_by_purpose().at("baseline"), 0u);
    const CameraState cam = make_camera(s.camera, mesh.bounds(), (*r)->origin(), 1.0);
    ASSERT_TRUE((*r)->render(cam).ok());
    auto ms = (*r)->render_raster_baseline();
    ASSERT_TRUE(ms.ok()) << ms.error().message;
    EXPECT_GT(*ms, 0.0);
    // The baseline image: every fan triangle blended once with alpha 0.02.
    auto base = (*r)->read_image();
    ASSERT_TRUE(base.ok());
    double max_alpha = 0;
    for (std::size_t i = 3; i < base->size(); i += 4) max_alpha = std::max(max_alpha, double((*base)[i]));
    EXPECT_GT(max_alpha, 0.02);
    EXPECT_LT(max_alpha, 0.5);
}

}  // namespace
}  // namespace ptvk::test
