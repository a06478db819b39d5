// The exact reference renderer (reference/ReferenceRenderer.hpp): analytic
// slabs (homogeneous, two separated slabs, a TF step, the camera inside), a
// single tet against an independent adaptive quadrature of the
// emission-absorption integral, the BVH against brute force, determinism
// across thread counts and the cache key. Its speed is a benchmark,
// tests/bench/bench_reference.cpp, never a test.
#include "QuadratureSupport.hpp"

#include "mesh/Generators.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "reference/TetBvh.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>

namespace ptvk {
namespace {

using glm::dvec3;
using glm::dvec4;

TetMesh slab(double z0, double z1, GeneratorField field = GeneratorField::Constant, double constant = 0.5) {
    GridGenerator g;
    g.cells = {6, 6, 3};
    g.min = {-1.0, -1.0, z0};
    g.max = {1.0, 1.0, z1};
    g.field = field;
    g.constant = constant;
    g.split = HexSplit::Five;
    return generate_grid(g);
}

// Concatenates meshes (one scalar field each, same name).
TetMesh merge(const TetMesh& a, const TetMesh& b) {
    TetMesh m = a;
    const auto off = static_cast<std::uint32_t>(a.positions.size());
    m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
    for (Tet t : b.tets) m.tets.push_back({t[0] + off, t[1] + off, t[2] + off, t[3] + off});
    auto& v = m.scalars[m.active_scalar].values;
    v.insert(v.end(), b.scalar().begin(), b.scalar().end());
    return m;
}

TransferFunction data_tf(std::vector<TfPoint> pts) {
    TransferFunction tf;
    tf.points = std::move(pts);
    tf.normalized = false;
    return tf;
}

// The default scene's mesh and transfer function (scenes/default.json).
TetMesh default_grid() {
    GridGenerator g;
    g.cells = {24, 24, 24};
    g.split = HexSplit::Six;
    g.field = GeneratorField::Blobs;
    return generate_grid(g);
}
// The default scene's camera framing.
CameraDesc default_camera() {
    CameraDesc d;
    d.direction = {0.6, 0.45, 1.0};
    d.distance = 1.4;
    d.fov_y_deg = 35.0;
    return d;
}
TransferFunction default_tf(const TetMesh& m) {
    TransferFunction tf;
    tf.points = {{0.0, {0.0, 0.0, 0.0}, 0.0},
                 {0.25, {0.1, 0.3, 1.0}, 0.6},
                 {0.55, {0.2, 1.0, 0.4}, 2.0},
                 {0.8, {1.0, 0.8, 0.1}, 5.0},
                 {1.0, {1.0, 0.2, 0.1}, 10.0}};
    const auto r = m.scalar_range();
    return tf.resolved(r[0], r[1]);
}

CameraState camera_for(const TetMesh& mesh, Projection proj, dvec3 eye, dvec3 target, double fov, double ortho_h,
                       double aspect, double near_plane = 0.0) {
    CameraDesc d;
    d.projection = proj;
    d.eye = eye;
    d.target = target;
    d.fov_y_deg = fov;
    d.ortho_height = ortho_h;
    d.near_plane = near_plane;
    if (near_plane > 0) d.far_plane = 5.0;
    return make_camera(d, mesh.bounds(), mesh.bounds().center(), aspect);
}

// The pixel-centre ray direction, written out here (unit length).
dvec3 pixel_dir(const CameraState& cam, std::uint32_t x, std::uint32_t y, std::uint32_t w, std::uint32_t h) {
    const glm::dmat4 inv = glm::inverse(cam.proj * cam.view);
    const double nx = (x + 0.5) / w * 2.0 - 1.0, ny = (y + 0.5) / h * 2.0 - 1.0;
    dvec4 a = inv * dvec4(nx, ny, 0.0, 1.0), b = inv * dvec4(nx, ny, 1.0, 1.0);
    a /= a.w;
    b /= b.w;
    return glm::normalize(dvec3(b - a));
}

ReferenceOptions options(std::uint32_t w, std::uint32_t h, unsigned threads = 2) {
    ReferenceOptions o;
    o.width = w;
    o.height = h;
    o.threads = threads;
    o.progress = false;
    return o;
}

// Checks every pixel of `img` against `want(x, y)` and the float image
// against the double one; returns the worst absolute error.
template <class F>
double worst_error(const ReferenceImage& img, F want) {
    double worst = 0.0;
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) {
            const dvec4 got = img.pixels[std::size_t(y) * img.width + x], w = want(x, y);
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(got[c] - w[c]));
        }
    return worst;
}

class ReferenceSlabTest : public ::testing::TestWithParam<Projection> {};

// (a) A homogeneous slab of thickness d: alpha = 1 - exp(-tau d / |cos|)
// and colour C * alpha at every pixel, to 1e-12. A non-square image checks
// the row-major, top-first layout; the eye is off the symmetry planes.
TEST_P(ReferenceSlabTest, HomogeneousSlabIsOneMinusExpTauD) {
    const double d = 0.37, tau = 2.0;
    const dvec3 c(1.0, 0.5, 0.25);
    const TetMesh mesh = slab(0.0, d);
    const TransferFunction tf = data_tf({{0.5, c, tau}});
    const std::uint32_t W = 40, H = 24;
    const CameraState cam = camera_for(mesh, GetParam(), {0.05, -0.03, 3.0}, {0.0, 0.0, 0.0}, 12.0, 0.8, double(W) / H);
    auto img = render_reference_double(mesh, tf, cam, mesh.bounds().center(), options(W, H));
    ASSERT_TRUE(img.ok()) << img.error().message;
    const double worst = worst_error(*img, [&](std::uint32_t x, std::uint32_t y) {
        const double l = d / std::abs(pixel_dir(cam, x, y, W, H).z);
        const double alpha = 1.0 - std::exp(-tau * l);
        return dvec4(c * alpha, alpha);
    });
    EXPECT_LT(worst, 1e-12);
    // The float image is the double one rounded.
    auto fimg = render_reference(mesh, tf, cam, mesh.bounds().center(), options(W, H));
    ASSERT_TRUE(fimg.ok());
    ASSERT_EQ(fimg->pixels.size(), std::size_t(W) * H * 4);
    for (std::size_t i = 0; i < img->pixels.size(); ++i)
        for (int k = 0; k < 4; ++k) ASSERT_EQ(fimg->pixels[4 * i + k], static_cast<float>(img->pixels[i][k]));
}

// Consecutive segments of a conforming mesh abut bit-exactly (the shared
// face's plane is computed once, canonically) and add up to the thickness.
TEST_P(ReferenceSlabTest, SegmentsAbutExactly) {
    const double d = 0.37;
    const TetMesh mesh = slab(0.0, d);
    auto tracer = ReferenceTracer::create(mesh, data_tf({{0.5, dvec3(1.0), 1.0}}), mesh.bounds().center());
    ASSERT_TRUE(tracer.ok()) << tracer.error().message;
    const CameraState cam = camera_for(mesh, GetParam(), {0.05, -0.03, 3.0}, {0.0, 0.0, 0.0}, 12.0, 0.8, 1.0);
    const glm::dmat4 inv = glm::inverse(cam.proj * cam.view);
    ReferenceScratch scratch;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::size_t total = 0;
    for (int i = 0; i < 200; ++i) {
        const ReferenceRay ray = reference_camera_ray(cam, inv, u(rng), u(rng));
        (void)tracer->trace(ray.origin, ray.dir, 0.0, scratch);
        const auto& seg = scratch.segments;
        ASSERT_GE(seg.size(), 3u);
        for (std::size_t k = 0; k + 1 < seg.size(); ++k) ASSERT_EQ(seg[k].t1, seg[k + 1].t0) << "ray " << i;
        EXPECT_NEAR(seg.back().t1 - seg.front().t0, d / std::abs(ray.dir.z), 1e-13);
        total += seg.size();
    }
    EXPECT_GT(total, 600u);
}

// (c) A TF with a step at s = 0.5 over a slab whose scalar ramps 0 -> 1 in
// z: the ray sees constant (C_B, tau_B) for the upper half, then (C_A,
// tau_A), so the image is the closed-form composite of two homogeneous
// layers of length l/2 each.
TEST_P(ReferenceSlabTest, TransferFunctionStepIsExact) {
    const double d = 0.37, ta = 0.7, tb = 3.0;
    const dvec3 ca(0.9, 0.1, 0.2), cb(0.1, 0.6, 1.0);
    const TetMesh mesh = slab(0.0, d, GeneratorField::RampZ);
    const TransferFunction tf = data_tf({{0.0, ca, ta}, {0.5, ca, ta}, {0.5, cb, tb}, {1.0, cb, tb}});
    const std::uint32_t W = 24, H = 24;
    const CameraState cam = camera_for(mesh, GetParam(), {0.05, -0.03, 3.0}, {0.0, 0.0, 0.0}, 12.0, 0.8, 1.0);
    auto img = render_reference_double(mesh, tf, cam, mesh.bounds().center(), options(W, H));
    ASSERT_TRUE(img.ok()) << img.error().message;
    const double worst = worst_error(*img, [&](std::uint32_t x, std::uint32_t y) {
        const double h = 0.5 * d / std::abs(pixel_dir(cam, x, y, W, H).z);
        const double tr_b = std::exp(-tb * h), tr_a = std::exp(-ta * h);
        return dvec4(cb * (1.0 - tr_b) + tr_b * ca * (1.0 - tr_a), 1.0 - tr_a * tr_b);
    });
    EXPECT_LT(worst, 1e-12);
}

// (e) A non-convex mesh: two slabs with a gap between them (different
// constant scalars, so different colours and extinctions). The image is the
// front slab over the back one.
TEST_P(ReferenceSlabTest, TwoSeparatedSlabsComposite) {
    const double ta = 1.5, tb = 3.0;
    const dvec3 ca(1.0, 0.0, 0.0), cb(0.0, 0.5, 1.0);
    const TetMesh mesh = merge(slab(0.0, 0.2, GeneratorField::Constant, 0.2), slab(0.5, 0.8, GeneratorField::Constant, 0.8));
    const TransferFunction tf = data_tf({{0.2, ca, ta}, {0.8, cb, tb}});
    const std::uint32_t W = 24, H = 24;
    const CameraState cam = camera_for(mesh, GetParam(), {0.05, -0.03, 3.0}, {0.0, 0.0, 0.4}, 12.0, 0.8, 1.0);
    auto img = render_reference_double(mesh, tf, cam, mesh.bounds().center(), options(W, H));
    ASSERT_TRUE(img.ok()) << img.error().message;
    const double worst = worst_error(*img, [&](std::uint32_t x, std::uint32_t y) {
        const double inv_cos = 1.0 / std::abs(pixel_dir(cam, x, y, W, H).z);
        const double tr_b = std::exp(-tb * 0.3 * inv_cos), tr_a = std::exp(-ta * 0.2 * inv_cos);
        return dvec4(cb * (1.0 - tr_b) + tr_b * ca * (1.0 - tr_a), 1.0 - tr_a * tr_b);
    });
    EXPECT_LT(worst, 1e-12);
}

// (f) The camera inside the slab, looking down -z: a perspective ray
// integrates from the eye, l = eye.z / |dir.z|; an orthographic one from
// the near plane, l = (eye.z - near) / |dir.z|.
TEST_P(ReferenceSlabTest, CameraInsideTheSlab) {
    const double d = 0.37, tau = 2.0, near = 0.01, ez = 0.2;
    const TetMesh mesh = slab(0.0, d);
    const TransferFunction tf = data_tf({{0.5, dvec3(1.0, 0.5, 0.25), tau}});
    const std::uint32_t W = 24, H = 24;
    const CameraState cam =
        camera_for(mesh, GetParam(), {0.05, -0.03, ez}, {0.05, -0.03, -1.0}, 60.0, 0.8, 1.0, near);
    auto img = render_reference_double(mesh, tf, cam, mesh.bounds().center(), options(W, H));
    ASSERT_TRUE(img.ok()) << img.error().message;
    const double start = GetParam() == Projection::Orthographic ? ez - near : ez;
    const double worst = worst_error(*img, [&](std::uint32_t x, std::uint32_t y) {
        const double alpha = 1.0 - std::exp(-tau * start / std::abs(pixel_dir(cam, x, y, W, H).z));
        return dvec4(dvec3(1.0, 0.5, 0.25) * alpha, alpha);
    });
    EXPECT_LT(worst, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Both, ReferenceSlabTest, ::testing::Values(Projection::Perspective, Projection::Orthographic),
                         [](const auto& tp) {
                             return std::string(tp.param == Projection::Perspective ? "Perspective" : "Ortho");
                         });

// ---------------------------------------------------------------- one tet

// Independent integration of one ray through one tet: the crossing from
// barycentric coordinates (matrix inverse, not face planes), and the
// emission-absorption integral
//     I = integral C(s(t)) tau(s(t)) exp(-integral_t0^t tau) dt
// by in-order adaptive Gauss-Legendre bisection using only the TF's own
// color_at / tau_at (no knowledge of where its control points are).
struct Quadrature {
    const TransferFunction& tf;
    std::function<double(double)> s_of_t;

    struct Panel {
        dvec3 e{0.0};    // emission, relative to the transmittance at the panel start
        double dd = 0.0; // optical depth across the panel
    };
    Panel estimate(double lo, double hi) const {
        static const test::GaussLegendre g(20);
        const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        Panel p;
        for (std::size_t i = 0; i < g.x.size(); ++i) {
            const double t = mid + half * g.x[i];
            // Optical depth from lo to t by a nested rule on [lo, t].
            const double m2 = 0.5 * (lo + t), h2 = 0.5 * (t - lo);
            double depth = 0.0;
            for (std::size_t k = 0; k < g.x.size(); ++k) depth += g.w[k] * tf.tau_at(s_of_t(m2 + h2 * g.x[k]));
            depth *= h2;
            const double s = s_of_t(t), tau = tf.tau_at(s);
            p.e += g.w[i] * half * tf.color_at(s) * tau * std::exp(-depth);
            p.dd += g.w[i] * half * tau;
        }
        return p;
    }
    static Panel join(const Panel& a, const Panel& b) { return {a.e + std::exp(-a.dd) * b.e, a.dd + b.dd}; }
    // Accepts a panel only when its halves agree with it AND the parent's
    // halves agreed with the parent: at a jump of the TF (a step) a single
    // agreement can be a coincidence of the rule, two in a row are not.
    Panel adapt(double lo, double hi, const Panel& whole, int depth, bool parent_agreed) const {
        const double mid = 0.5 * (lo + hi);
        const Panel l = estimate(lo, mid), r = estimate(mid, hi), both = join(l, r);
        const double diff = std::max({std::abs(both.dd - whole.dd), std::abs(both.e.x - whole.e.x),
                                      std::abs(both.e.y - whole.e.y), std::abs(both.e.z - whole.e.z)});
        const bool agreed = diff <= 1e-15;
        if (depth >= 60 || (agreed && parent_agreed)) return both;
        return join(adapt(lo, mid, l, depth + 1, agreed), adapt(mid, hi, r, depth + 1, agreed));
    }
    dvec4 run(double t0, double t1) const {
        const Panel p = adapt(t0, t1, estimate(t0, t1), 0, false);
        return dvec4(p.e, 1.0 - std::exp(-p.dd));
    }
};

struct TetRayCase {
    const char* name;
    std::vector<TfPoint> points;
};

class ReferenceSingleTetTest : public ::testing::TestWithParam<TetRayCase> {};

// (b) One tet, random rays through it, against the quadrature above. The
// scalar spans [0, 1] and the TF's points at 0.2 / 0.5 / 0.7 (or a step at
// 0.5) force one to three splits per segment, with constant ends.
TEST_P(ReferenceSingleTetTest, MatchesAdaptiveQuadrature) {
    TetMesh mesh;
    mesh.positions = {{0.0, 0.0, 0.0}, {1.0, 0.1, 0.0}, {0.2, 0.9, 0.1}, {0.3, 0.2, 0.8}};
    mesh.tets = {{0, 2, 1, 3}};  // negative orientation on purpose
    mesh.add_scalar("s", {0.0, 1.0, 0.35, 0.8});
    TransferFunction tf = data_tf(GetParam().points);
    tf.opacity_scale = 1.7;
    auto tracer = ReferenceTracer::create(mesh, tf, dvec3(0.0));
    ASSERT_TRUE(tracer.ok()) << tracer.error().message;

    const glm::dmat3 m(mesh.positions[1] - mesh.positions[0], mesh.positions[2] - mesh.positions[0],
                       mesh.positions[3] - mesh.positions[0]);
    const glm::dmat3 minv = glm::inverse(m);
    auto bary = [&](const dvec3& p) {
        const dvec3 l = minv * (p - mesh.positions[0]);
        return dvec4(1.0 - l.x - l.y - l.z, l.x, l.y, l.z);
    };
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto interior = [&] {
        dvec4 w(u(rng), u(rng), u(rng), u(rng));
        w /= w.x + w.y + w.z + w.w;
        return w.x * mesh.positions[0] + w.y * mesh.positions[1] + w.z * mesh.positions[2] + w.w * mesh.positions[3];
    };
    ReferenceScratch scratch;
    double worst = 0.0;
    int splits = 0;
    for (int i = 0; i < 40; ++i) {
        const dvec3 p = interior(), q = interior();
        const dvec3 dir = glm::normalize(q - p), o = p - 3.0 * dir;
        // Crossing: every barycentric lambda_k(t) = a_k + b_k t >= 0.
        const dvec4 a = bary(o), b = bary(o + dir) - a;
        double t0 = 0.0, t1 = 1e300;
        for (int k = 0; k < 4; ++k) {
            if (b[k] > 0) t0 = std::max(t0, -a[k] / b[k]);
            if (b[k] < 0) t1 = std::min(t1, -a[k] / b[k]);
        }
        ASSERT_LT(t0, t1);
        const std::function<double(double)> s_of_t = [&](double t) {
            const dvec4 l = bary(o + t * dir);
            return l.x * 0.0 + l.y * 1.0 + l.z * 0.35 + l.w * 0.8;
        };
        const double s0 = s_of_t(t0), s1 = s_of_t(t1);
        for (const auto& pt : tf.points) splits += (pt.s - s0) * (pt.s - s1) < 0;
        const dvec4 want = Quadrature{tf, s_of_t}.run(t0, t1);
        const dvec4 got = tracer->trace(o, dir, 0.0, scratch);
        ASSERT_EQ(scratch.segments.size(), 1u);
        EXPECT_NEAR(scratch.segments[0].t0, t0, 1e-13);
        EXPECT_NEAR(scratch.segments[0].t1, t1, 1e-13);
        for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(got[c] - want[c]));
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(splits, 40) << "the rays must cross control points";
}

INSTANTIATE_TEST_SUITE_P(
    Tfs, ReferenceSingleTetTest,
    ::testing::Values(TetRayCase{"ThreePoints",
                                 {{0.2, {1.0, 0.0, 0.0}, 1.0}, {0.5, {0.0, 1.0, 0.2}, 4.0}, {0.7, {0.1, 0.2, 1.0}, 0.5}}},
                      TetRayCase{"Step",
                                 {{0.2, {1.0, 0.3, 0.0}, 0.5},
                                  {0.5, {0.6, 0.3, 0.1}, 1.0},
                                  {0.5, {0.0, 0.4, 1.0}, 5.0},
                                  {0.7, {0.2, 0.9, 0.6}, 2.0}}}),
    [](const auto& tp) { return std::string(tp.param.name); });

// The segment integral on its own, including a descending scalar, both ends
// beyond the TF's range, a zero-length and a constant-scalar segment.
TEST(ReferenceSegment, IntegrateSegmentMatchesQuadrature) {
    TetMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.tets = {{0, 1, 2, 3}};
    mesh.add_scalar("s", {0, 0, 0, 0});
    const TransferFunction tf =
        data_tf({{0.2, {1.0, 0.0, 0.0}, 1.0}, {0.5, {0.0, 1.0, 0.2}, 4.0}, {0.7, {0.1, 0.2, 1.0}, 0.5}});
    auto tracer = ReferenceTracer::create(mesh, tf, dvec3(0.0));
    ASSERT_TRUE(tracer.ok());
    const double cases[][3] = {{0.0, 1.0, 0.8}, {1.0, -0.5, 1.3}, {0.45, 0.3, 2.0}, {0.5, 0.5, 0.7}, {0.9, 0.1, 0.0}};
    for (const auto& c : cases) {
        const double s0 = c[0], s1 = c[1], l = c[2];
        const dvec4 got = tracer->integrate_segment(s0, s1, l);
        if (l == 0.0) {
            EXPECT_EQ(got, dvec4(0.0));
            continue;
        }
        const dvec4 want = Quadrature{tf, [&](double t) { return s0 + (s1 - s0) * t / l; }}.run(0.0, l);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << s0 << " -> " << s1;
        EXPECT_NEAR(1.0 - std::exp(-got.w), want.w, 1e-12);
    }
}

// A zero-volume tet (four coplanar points) added to a tet changes nothing and
// is left out of the BVH.
TEST(ReferenceTracer, ZeroVolumeTetContributesNothing) {
    TetMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, 0.5, 0.0}};
    mesh.tets = {{0, 1, 2, 3}};
    mesh.add_scalar("s", {0.0, 0.3, 0.6, 1.0, 0.5});
    const TransferFunction tf = data_tf({{0.0, {1, 0, 0}, 2.0}, {1.0, {0, 0, 1}, 6.0}});
    TetMesh flat = mesh;
    flat.tets.push_back({0, 1, 2, 4});  // in the z = 0 plane
    flat.tets.push_back({0, 0, 2, 3});  // repeated vertex
    auto a = ReferenceTracer::create(mesh, tf, dvec3(0.0));
    auto b = ReferenceTracer::create(flat, tf, dvec3(0.0));
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(b->bvh().skipped_degenerate(), 2u);
    EXPECT_EQ(b->bvh().order().size(), 1u);
    ReferenceScratch s;
    for (double x : {0.1, 0.2, 0.3}) {
        const dvec3 o(x, 0.15, 2.0), d(0.0, 0.0, -1.0);  // straight through the flat tet's plane
        const dvec4 ia = a->trace(o, d, 0.0, s), ib = b->trace(o, d, 0.0, s);
        EXPECT_EQ(ia, ib);
        EXPECT_GT(ia.w, 0.1);
    }
}

// The BVH returns every tet a ray crosses (brute force over all tets with
// the same exact test), on an 8x7x6 six-tet grid with random rays.
TEST(TetBvh, FindsEveryCrossedTet) {
    GridGenerator g;
    g.cells = {8, 7, 6};
    g.split = HexSplit::Six;
    const TetMesh mesh = generate_grid(g);
    const TetBvh bvh = TetBvh::build(mesh.positions, mesh.tets);
    EXPECT_EQ(bvh.order().size(), mesh.tets.size());
    EXPECT_LT(bvh.depth(), 40u);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<std::uint32_t> stack, cand;
    std::size_t crossings = 0;
    for (int i = 0; i < 100; ++i) {
        const dvec3 o(3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng));
        const dvec3 d = glm::normalize(dvec3(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)) - o);
        cand.clear();
        bvh.candidates(o, d, 0.0, 1e300, stack, cand);
        std::vector<char> found(mesh.tets.size(), 0);
        for (auto t : cand) found[t] = 1;
        for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
            TetInterval iv;
            if (ray_tet_interval(mesh.positions, mesh.tets[t], o, d, iv) && iv.t_exit > std::max(0.0, iv.t_enter)) {
                ++crossings;
                EXPECT_TRUE(found[t]) << "ray " << i << " tet " << t;
            }
        }
        EXPECT_LT(cand.size(), mesh.tets.size() / 4) << "the BVH must prune";
    }
    EXPECT_GT(crossings, 1000u);
}

// A ray lying exactly in a face plane shared by two tets is given to one of
// them only, not both.
TEST(TetBvh, RayInSharedFaceCountsOnce) {
    const std::vector<dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
    const Tet up{0, 1, 2, 3}, down{2, 1, 0, 4};  // share face (0,1,2) in z = 0
    const dvec3 o(-1.0, 0.25, 0.0), d(1.0, 0.0, 0.0);
    TetInterval a, b;
    const bool ha = ray_tet_interval(p, up, o, d, a) && a.t_exit > a.t_enter;
    const bool hb = ray_tet_interval(p, down, o, d, b) && b.t_exit > b.t_enter;
    EXPECT_NE(ha, hb);
    const TetInterval& hit = ha ? a : b;
    EXPECT_DOUBLE_EQ(hit.t_enter, 1.0);
    EXPECT_DOUBLE_EQ(hit.t_exit, 1.75);
}

// ---------------------------------------------------------------- images

// (d) The same bits with 1 and 4 threads (and with supersampling).
TEST(ReferenceRender, DeterministicAcrossThreadCounts) {
    const TetMesh mesh = default_grid();
    const TransferFunction tf = default_tf(mesh);
    const CameraDesc d = default_camera();
    const CameraState cam = make_camera(d, mesh.bounds(), mesh.bounds().center(), 48.0 / 40.0);
    for (std::uint32_t ss : {1u, 2u}) {
        ReferenceOptions o1 = options(48, 40, 1), o4 = options(48, 40, 4);
        o1.supersample = o4.supersample = ss;
        auto a = render_reference(mesh, tf, cam, mesh.bounds().center(), o1);
        auto b = render_reference(mesh, tf, cam, mesh.bounds().center(), o4);
        ASSERT_TRUE(a.ok() && b.ok());
        ASSERT_EQ(a->pixels.size(), b->pixels.size());
        EXPECT_EQ(std::memcmp(a->pixels.data(), b->pixels.data(), a->pixels.size() * sizeof(float)), 0);
        float max_alpha = 0.0f;
        for (std::size_t i = 3; i < a->pixels.size(); i += 4) max_alpha = std::max(max_alpha, a->pixels[i]);
        EXPECT_GT(max_alpha, 0.5f) << "the image must not be empty";
    }
}

// Supersampling averages the s x s sub-pixel rays: a 2x2-supersampled
// 12x12 image equals the 2x2 box average of the 24x24 image.
TEST(ReferenceRender, SupersampleIsBoxAverageOfFinerImage) {
    const TetMesh mesh = default_grid();
    const TransferFunction tf = default_tf(mesh);
    CameraDesc d;
    d.projection = Projection::Orthographic;
    const CameraState cam = make_camera(d, mesh.bounds(), mesh.bounds().center(), 1.0);
    ReferenceOptions coarse = options(12, 12);
    coarse.supersample = 2;
    auto a = render_reference_double(mesh, tf, cam, mesh.bounds().center(), coarse);
    auto b = render_reference_double(mesh, tf, cam, mesh.bounds().center(), options(24, 24));
    ASSERT_TRUE(a.ok() && b.ok());
    double worst = 0.0;
    for (std::uint32_t y = 0; y < 12; ++y)
        for (std::uint32_t x = 0; x < 12; ++x) {
            dvec4 avg(0.0);
            for (std::uint32_t j = 0; j < 2; ++j)
                for (std::uint32_t i = 0; i < 2; ++i) avg += b->pixels[(2 * y + j) * 24 + 2 * x + i];
            const dvec4 diff = a->pixels[y * 12 + x] - 0.25 * avg;
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(diff[c]));
        }
    EXPECT_LT(worst, 1e-12);
}

TEST(ReferenceRender, RejectsBadInput) {
    const TetMesh mesh = slab(0.0, 0.3);
    const CameraState cam = camera_for(mesh, Projection::Perspective, {0, 0, 3}, {0, 0, 0}, 20, 0, 1.0);
    const glm::dvec3 o = mesh.bounds().center();
    TransferFunction norm = data_tf({{0.5, dvec3(1.0), 1.0}});
    norm.normalized = true;
    EXPECT_FALSE(render_reference(mesh, norm, cam, o, options(4, 4)).ok());
    EXPECT_FALSE(render_reference(mesh, data_tf({}), cam, o, options(4, 4)).ok());
    EXPECT_FALSE(render_reference(mesh, data_tf({{0.6, dvec3(1), 1}, {0.5, dvec3(1), 1}}), cam, o, options(4, 4)).ok());
    EXPECT_FALSE(render_reference(mesh, data_tf({{0.5, dvec3(1), -1}}), cam, o, options(4, 4)).ok());
    EXPECT_FALSE(render_reference(mesh, data_tf({{0.5, dvec3(1), 1}}), cam, o, options(0, 4)).ok());
    ReferenceOptions ss = options(4, 4);
    ss.supersample = 0;
    EXPECT_FALSE(render_reference(mesh, data_tf({{0.5, dvec3(1), 1}}), cam, o, ss).ok());
    TetMesh bad = mesh;
    bad.tets.push_back({0, 1, 2, 999999});
    EXPECT_FALSE(render_reference(bad, data_tf({{0.5, dvec3(1), 1}}), cam, o, options(4, 4)).ok());
    CameraState singular = cam;
    singular.proj = glm::dmat4(0.0);
    EXPECT_FALSE(render_reference(mesh, data_tf({{0.5, dvec3(1), 1}}), singular, o, options(4, 4)).ok());
}

// Camera rays: perspective ones start at the eye, orthographic ones are all
// parallel to the view direction and start on the near plane.
TEST(ReferenceRender, CameraRays) {
    const TetMesh mesh = slab(0.0, 0.3);
    for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
        const CameraState cam = camera_for(mesh, p, {0.3, 0.2, 3.0}, {0.0, 0.0, 0.0}, 30, 1.0, 1.0);
        const glm::dmat4 inv = glm::inverse(cam.proj * cam.view);
        const dvec3 fwd = glm::normalize(cam.target - cam.eye);
        for (double nx : {-0.9, 0.2, 0.7})
            for (double ny : {-0.8, 0.3}) {
                const ReferenceRay r = reference_camera_ray(cam, inv, nx, ny);
                EXPECT_NEAR(glm::length(r.dir), 1.0, 1e-15);
                const dvec3 eye_space = dvec3(cam.view * dvec4(r.origin, 1.0));
                if (p == Projection::Perspective) {
                    EXPECT_LT(glm::length(r.origin - cam.eye), 1e-12);
                } else {
                    EXPECT_LT(glm::length(r.dir - fwd), 1e-12);
                    EXPECT_NEAR(-eye_space.z, cam.near_plane, 1e-12);
                }
                // Vulkan NDC: x right, y down. Perspective rays fan out from
                // the eye; orthographic ones are offset on the near plane.
                const dvec3 offset = p == Projection::Perspective
                                         ? dvec3(cam.view * dvec4(r.origin + r.dir, 1.0)) - eye_space
                                         : eye_space;
                EXPECT_EQ(offset.x > 0, nx > 0) << nx;
                EXPECT_EQ(offset.y < 0, ny > 0) << ny;
            }
    }
}

TEST(ReferenceCacheKey, StableAndSensitive) {
    const TetMesh mesh = slab(0.0, 0.3);
    const TransferFunction tf = data_tf({{0.5, dvec3(1.0), 1.0}});
    const CameraState cam = camera_for(mesh, Projection::Perspective, {0, 0, 3}, {0, 0, 0}, 20, 0, 1.0);
    const ReferenceOptions opt = options(32, 32);
    const std::string key = reference_cache_key(mesh, tf, cam, opt);
    ASSERT_EQ(key.size(), 16u);
    EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_EQ(reference_cache_key(mesh, tf, cam, opt), key);
    ReferenceOptions threads = opt;
    threads.threads = 7;
    threads.progress = true;
    EXPECT_EQ(reference_cache_key(mesh, tf, cam, threads), key) << "the thread count does not change the bits";

    std::vector<std::string> keys{key};
    TransferFunction t2 = tf;
    t2.opacity_scale = 2.0;
    keys.push_back(reference_cache_key(mesh, t2, cam, opt));
    t2 = tf;
    t2.points[0].color.z = 0.5;
    keys.push_back(reference_cache_key(mesh, t2, cam, opt));
    CameraState c2 = cam;
    c2.view[3][0] += 1e-9;
    keys.push_back(reference_cache_key(mesh, tf, c2, opt));
    c2 = cam;
    c2.ortho = true;
    keys.push_back(reference_cache_key(mesh, tf, c2, opt));
    ReferenceOptions o2 = opt;
    o2.width = 33;
    keys.push_back(reference_cache_key(mesh, tf, cam, o2));
    o2 = opt;
    o2.supersample = 2;
    keys.push_back(reference_cache_key(mesh, tf, cam, o2));
    TetMesh m2 = mesh;
    m2.scalars[m2.active_scalar].values[5] += 1e-12;
    keys.push_back(reference_cache_key(m2, tf, cam, opt));
    m2 = mesh;
    m2.positions[3].y = std::nextafter(m2.positions[3].y, 1.0);
    keys.push_back(reference_cache_key(m2, tf, cam, opt));
    m2 = mesh;
    std::swap(m2.tets[0][0], m2.tets[0][1]);
    keys.push_back(reference_cache_key(m2, tf, cam, opt));
    for (std::size_t i = 0; i < keys.size(); ++i)
        for (std::size_t j = i + 1; j < keys.size(); ++j) EXPECT_NE(keys[i], keys[j]) << i << " vs " << j;
}

}  // namespace
}  // namespace ptvk
