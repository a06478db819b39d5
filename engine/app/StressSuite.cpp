#include "app/StressSuite.hpp"

#include "image/ImageIo.hpp"
#include "metrics/ImageMetrics.hpp"
#include "mesh/Generators.hpp"
#include "pt/CaseTable.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "render/PtRenderer.hpp"
#include "scene/Camera.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace ptvk::app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kFloatEps = 1.0 / (1 << 24);  // unit roundoff of float

// ---------------------------------------------------------------- meshes

TetMesh grid(std::array<std::uint32_t, 3> cells, glm::dvec3 lo, glm::dvec3 hi, GeneratorField field,
             double constant = 0.5) {
    GridGenerator g;
    g.cells = cells;
    g.min = lo;
    g.max = hi;
    g.field = field;
    g.constant = constant;
    g.split = HexSplit::Six;
    return generate_grid(g);
}

// The unit test slab: x, y in [-1, 1], z in [0, d].
TetMesh slab(double d, GeneratorField field, std::uint32_t layers = 2) {
    return grid({4, 4, layers}, {-1.0, -1.0, 0.0}, {1.0, 1.0, d}, field);
}

TetMesh transformed(TetMesh m, double scale, glm::dvec3 offset, glm::dvec3 axis_scale = glm::dvec3(1.0)) {
    for (auto& p : m.positions) p = p * axis_scale * scale + offset;
    return m;
}

TetMesh single(std::array<glm::dvec3, 4> v, double scalar = 0.5) {
    TetMesh m;
    m.positions.assign(v.begin(), v.end());
    m.tets = {{0, 1, 2, 3}};
    m.add_scalar("s", std::vector<double>(4, scalar));
    return m;
}

// Every class-3 and class-4 ternary pattern (24 + 12), each realised by a
// tet seen exactly edge-on along -z: 2D templates with a vertex on an edge
// or two vertices coincident (integer coordinates, exact in float), all 24
// relabellings and the mirror image, lifted to 3D with distinct depths.
// Laid out on a grid so no two overlap on screen.
TetMesh edge_on_tets() {
    using P = std::array<int, 2>;
    const std::array<std::array<P, 4>, 4> templates = {{
        {{{0, 0}, {4, 0}, {2, 0}, {0, 3}}},  // class 3: 2 inside 0-1
        {{{0, 0}, {4, 0}, {1, 0}, {3, 4}}},  // class 3, off vertex beyond the edge
        {{{0, 0}, {0, 0}, {2, 0}, {0, 2}}},  // class 4
        {{{2, 2}, {-1, 2}, {2, 2}, {4, -1}}},  // class 4
    }};
    auto sign = [](long long v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); };
    auto cross = [](P o, P a, P b) {
        return (long long)(a[0] - o[0]) * (b[1] - o[1]) - (long long)(a[1] - o[1]) * (b[0] - o[0]);
    };
    std::map<std::uint32_t, std::array<P, 4>> found;
    for (const auto& t : templates)
        for (int mirror = 0; mirror < 2; ++mirror) {
            std::array<int, 4> perm{0, 1, 2, 3};
            do {
                std::array<P, 4> p;
                for (int i = 0; i < 4; ++i) {
                    p[i] = t[perm[i]];
                    if (mirror) p[i][0] = -p[i][0];
                }
                const std::uint32_t idx = case_index(sign(cross(p[0], p[1], p[2])), sign(cross(p[0], p[1], p[3])),
                                                     sign(cross(p[0], p[2], p[3])), sign(cross(p[1], p[2], p[3])));
                const std::uint32_t cls = case_class(case_table()[idx]);
                if ((cls == 3 || cls == 4) && !found.count(idx)) found[idx] = p;
            } while (std::next_permutation(perm.begin(), perm.end()));
        }
    TetMesh m;
    std::vector<double> s;
    int slot = 0;
    for (const auto& [idx, p] : found) {
        const double ox = 8.0 * (slot % 6), oy = 8.0 * (slot / 6);
        ++slot;
        // Depths: distinct, and a non-zero volume (tried in turn).
        const std::array<std::array<double, 4>, 3> depths = {
            {{0.0, 1.0, 2.5, 1.5}, {2.0, 0.0, 1.0, 3.0}, {1.0, 3.0, 0.0, 2.0}}};
        for (const auto& z : depths) {
            std::array<glm::dvec3, 4> v;
            for (int i = 0; i < 4; ++i) v[i] = {ox + p[i][0], oy + p[i][1], z[i]};
            if (std::abs(signed_volume(v[0], v[1], v[2], v[3])) < 1e-9) continue;
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            m.positions.insert(m.positions.end(), v.begin(), v.end());
            m.tets.push_back({base, base + 1, base + 2, base + 3});
            break;
        }
    }
    m.add_scalar("s", std::vector<double>(m.positions.size(), 0.5));
    return m;
}

// Three thin tets in a cycle of visibility (each passes over the next, as
// three sticks in a pinwheel): no order of whole tets is right.
TetMesh stick_cycle() {
    TetMesh m;
    std::vector<double> s;
    const double r = 1.0, L = 3.0, h = 0.3, w = 0.6, lift = 0.3;
    for (int k = 0; k < 3; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / 3.0;
        const glm::dvec3 n(std::cos(phi), std::sin(phi), 0.0), d(-std::sin(phi), std::cos(phi), 0.0);
        const glm::dvec3 c = r * n;
        // The long edge rises along d, so where stick k crosses stick k+1
        // (at t = +1.73 r on k and -1.73 r on k+1) stick k is the higher one.
        const glm::dvec3 a = c - L * d + glm::dvec3(0, 0, -h * L), b = c + L * d + glm::dvec3(0, 0, h * L);
        const glm::dvec3 q0 = c + w * n + glm::dvec3(0, 0, lift), q1 = c - w * n + glm::dvec3(0, 0, lift);
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        m.positions.insert(m.positions.end(), {a, b, q0, q1});
        m.tets.push_back({base, base + 1, base + 2, base + 3});
        for (int i = 0; i < 4; ++i) s.push_back(0.5 * k);
    }
    m.add_scalar("s", s);
    return m;
}

// A U shape: a block with a notch cut out of its top.
TetMesh notched_block() {
    TetMesh g = grid({10, 4, 8}, {-1.0, -0.5, -1.0}, {1.0, 0.5, 1.0}, GeneratorField::Blobs);
    std::vector<Tet> kept;
    for (const Tet& t : g.tets) {
        glm::dvec3 c(0.0);
        for (auto i : t) c += g.positions[i] * 0.25;
        if (!(std::abs(c.x) < 0.5 && c.z > -0.2)) kept.push_back(t);
    }
    g.tets = kept;
    return g;
}

// ---------------------------------------------------------------- scenes

TransferFunction flat_tf(glm::dvec3 c, double tau) {
    TransferFunction tf;
    tf.points = {{0.0, c, tau}, {1.0, c, tau}};
    tf.resolution = 256;
    return tf;
}

// Colour and tau both linear in s: with no control point inside a
// segment, partial pre-integration is exact up to its psi table.
TransferFunction linear_tf(double tau0, double tau1) {
    TransferFunction tf;
    tf.points = {{0.0, {0.1, 0.3, 1.0}, tau0}, {1.0, {1.0, 0.6, 0.1}, tau1}};
    tf.resolution = 256;
    return tf;
}

Scene base_scene(Colouring c, TransferFunction tf, std::uint32_t size = 40) {
    Scene s;
    s.image.width = s.image.height = size;
    s.render.colouring = c;
    s.render.sort = "exact";
    s.tf = std::move(tf);
    return s;
}

// Looking down -z at the slab, slightly tilted so no face is edge-on.
void down_z(Scene& s, Projection p = Projection::Orthographic) {
    s.camera.projection = p;
    s.camera.direction = glm::dvec3(0.05, -0.03, 1.0);
    s.camera.distance = 1.2;
    s.camera.fov_y_deg = 30.0;
}

std::string sci(double v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.0e", v);
    return b;
}

// Error budgets (one line each in the table). Float rounding of a
// per-tet alpha 1 - exp(-tau l): l comes from float positions through the
// projection, the interpolation parameters and the fan's surfaces, good to
// a few tens of ulps of the tet's extent E; so |d alpha| <= 32 eps tau E,
// plus a few ulps of exp and the blend per layer.
double float_budget(double tau, double extent, int layers) {
    return 32.0 * kFloatEps * tau * extent + 4.0 * kFloatEps * layers + 1e-6;
}
// The rasteriser snaps fan vertices to its subpixel grid (1/256 pixel on
// llvmpipe, coarser on no GPU we know of), which moves the planes the
// thickness is interpolated from: where l changes by l_max over w pixels
// (grazing rays, needles seen end-on), alpha moves by up to
// tau * l_max / w / 128.
double snap_budget(double tau, double l_max, double width_px) { return tau * l_max / width_px / 128.0; }
// The psi table (512 x 512, bilinear in gamma = x / (1 + x)): measured
// against the closed form over the regimes below (test_psi_table), its
// interpolation error stays below 3e-4 of the colour; the TF texture adds
// its own linear-interpolation error, none for a linear TF.
constexpr double kPsiBudget = 1e-3;

}  // namespace

std::vector<StressCase> stress_cases() {
    std::vector<StressCase> out;
    const glm::dvec3 orange(0.9, 0.5, 0.2);

    // 1. Extinction extremes: tau * d from 1e-8 (opacity vanishing) to 1e5
    // (saturating), constant scalar so both colourings are exact in real
    // arithmetic.
    for (double x : {1e-8, 1e-4, 1e-1, 1.0, 10.0, 1e2, 1e5})
        for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
            const double d = 0.5, tau = x / d;
            StressCase k;
            k.group = "extinction";
            k.name = std::string("tau*d=") + sci(x) + " " + colouring_name(c);
            k.make_mesh = [d] { return slab(d, GeneratorField::Constant); };
            k.scene = base_scene(c, flat_tf(orange, tau));
            down_z(k.scene);
            // The thickness in float is good to ~eps * extent; the psi
            // lookup adds its table error for pre-integration.
            k.bound = float_budget(tau, 2.0, 4) + (c == Colouring::Preintegrated ? kPsiBudget : 0.0);
            k.why = c == Colouring::Average ? "float thickness: 32 eps tau E + 4 eps per layer"
                                            : "float thickness + psi table (512^2 bilinear) <= 1e-3";
            out.push_back(std::move(k));
        }
    // Partial pre-integration across its table: tau varies along each ray
    // (scalar ramp in z), from a = b to a >> b and a << b, gamma -> 0 and -> 1.
    const std::array<std::pair<double, double>, 6> regimes = {
        {{1e-8, 2e-8}, {0.5, 0.5}, {1e-3, 1e4}, {1e4, 1e-3}, {1e5, 1e5}, {2.0, 40.0}}};
    for (auto [t0, t1] : regimes) {
        StressCase k;
        k.group = "extinction";
        k.name = "preint tau " + sci(t0) + ".." + sci(t1);
        k.make_mesh = [] { return slab(0.5, GeneratorField::RampZ, 3); };
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(t0, t1));
        down_z(k.scene);
        k.bound = kPsiBudget + float_budget(std::max(t0, t1), 2.0, 6);
        k.why = "linear TF: exact up to the psi table (<= 1e-3) and float thickness";
        out.push_back(std::move(k));
    }

    // 2. Thickness extremes.
    for (double eps : {1e-3, 1e-6}) {
        StressCase k;
        k.group = "thickness";
        k.name = "sliver h=" + sci(eps);
        k.make_mesh = [eps] { return single({glm::dvec3(0, 0, 0), {1, 0, 0}, {0, 1, 0}, {1, 1, eps}}); };
        const double tau = 0.7 / eps;  // alpha ~ 0.5 at the thickest point
        k.scene = base_scene(Colouring::Average, flat_tf(orange, tau));
        down_z(k.scene);
        k.bound = float_budget(tau, 1.0, 1);
        k.why = "float thickness of a sliver: 32 eps tau E, i.e. relative 32 eps E / h";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "thickness";
        k.name = "needle 1e-3 x 10";
        k.make_mesh = [] { return single({glm::dvec3(0, 0, 0), {1e-3, 0, 0}, {0, 1e-3, 0}, {0.3, 0.2, 10.0}}); };
        k.scene = base_scene(Colouring::Average, flat_tf(orange, 0.3));
        // Seen end-on (orthographic, along the needle, the base filling the
        // view): every covered pixel's ray runs ~10 units inside a tet whose
        // cross-section is 1e-3, the thickest path a 1e-3 projection can
        // hide. (From the side it would cover no pixel centre at all.)
        const glm::dvec3 axis = glm::dvec3(0.3, 0.2, 10.0) - glm::dvec3(1e-3 / 3.0, 1e-3 / 3.0, 0.0);
        k.scene.camera.projection = Projection::Orthographic;
        k.scene.camera.direction = glm::normalize(axis);
        k.scene.camera.target = glm::dvec3(1e-3 / 3.0, 1e-3 / 3.0, 0.0);
        k.scene.camera.ortho_height = 1.6e-3;
        // l goes from 0 to 10 across the ~25 pixels of the cross-section.
        k.bound = float_budget(0.3, 10.0, 1) + snap_budget(0.3, 10.0, 25.0);
        k.why = "subpixel snapping: l varies 10 over 25 px, so tau l / 25 px / 128";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "thickness";
        k.name = "cap h=1e-4";
        k.make_mesh = [] { return single({glm::dvec3(0, 0, 0), {1, 0, 0}, {0.5, 0.9, 0}, {0.5, 0.3, 1e-4}}); };
        k.scene = base_scene(Colouring::Preintegrated, flat_tf(orange, 5e3));
        down_z(k.scene);
        k.bound = float_budget(5e3, 1.0, 1) + kPsiBudget;
        k.why = "class 1 with a thin apex: float thickness + psi table";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "thickness";
        k.name = "edge-on: all 24 class-3 and 12 class-4 cases";
        k.make_mesh = edge_on_tets;
        k.scene = base_scene(Colouring::Average, flat_tf(orange, 0.4), 96);
        k.scene.camera.projection = Projection::Orthographic;
        k.scene.camera.direction = glm::dvec3(0.0, 0.0, 1.0);
        k.scene.camera.ortho_height = 64.0;  // a power of two: the projection is exact
        k.bound = 2e-5;
        k.why = "exact zero tests (integer coordinates): only float thickness, 32 eps tau E";
        k.class_counts = {{3, 24}, {4, 12}, {0, 0}};
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "thickness";
        k.name = "collinear vertices (discarded)";
        k.make_mesh = [] { return single({glm::dvec3(0, 0, 0), {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}); };
        k.scene = base_scene(Colouring::Preintegrated, flat_tf(orange, 50.0));
        k.scene.camera.direction = glm::dvec3(0.3, -0.5, 1.0);
        k.exact_zero = true;
        k.why = "no volume: nothing may be drawn";
        k.class_counts = {{0, 1}};
        out.push_back(std::move(k));
    }
    {
        // Spx has tets with a repeated vertex: they have no volume and must
        // add nothing, next to ordinary tets.
        StressCase k;
        k.group = "thickness";
        k.name = "repeated vertices (Spx-like) in a slab";
        k.make_mesh = [] {
            TetMesh m = slab(0.5, GeneratorField::Constant);
            const std::size_t n = m.tets.size();
            for (std::size_t i = 0; i < n; i += 3) {
                const Tet t = m.tets[i];
                m.tets.push_back({t[0], t[1], t[2], t[0]});
                m.tets.push_back({t[1], t[1], t[3], t[2]});
            }
            return m;
        };
        k.scene = base_scene(Colouring::Preintegrated, flat_tf(orange, 3.0));
        down_z(k.scene);
        k.bound = float_budget(3.0, 2.0, 4) + kPsiBudget;
        k.why = "degenerate tets add nothing: as the plain slab";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "thickness";
        k.name = "only repeated-vertex tets (discarded)";
        k.make_mesh = [] {
            TetMesh m = single({glm::dvec3(0, 0, 0), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
            m.tets = {{0, 1, 2, 0}, {1, 1, 1, 3}, {2, 3, 3, 2}};
            return m;
        };
        k.scene = base_scene(Colouring::Average, flat_tf(orange, 10.0));
        k.exact_zero = true;
        k.why = "no volume: nothing may be drawn";
        k.class_counts = {{0, 3}};
        out.push_back(std::move(k));
    }

    // 3. Coordinates. The slab again, moved and scaled; tau scales inversely
    // so the optical depth is the same. Recentring in double before the
    // float upload is what makes the offset case work.
    struct Placement {
        const char* name;
        double scale;
        glm::dvec3 offset;
        glm::dvec3 axes;
    };
    const Placement placements[] = {
        {"offset 1e6, extent 1e-2", 5e-3, glm::dvec3(1e6, -1e6, 1e6), glm::dvec3(1.0)},
        {"scale 1e-6", 1e-6, glm::dvec3(0.0), glm::dvec3(1.0)},
        {"scale 1e6", 1e6, glm::dvec3(0.0), glm::dvec3(1.0)},
        {"anisotropic 1000:1:0.05", 1.0, glm::dvec3(0.0), glm::dvec3(1000.0, 1.0, 0.1)},
    };
    for (const Placement& pl : placements) {
        StressCase k;
        k.group = "coordinates";
        k.name = pl.name;
        k.make_mesh = [pl] { return transformed(slab(0.5, GeneratorField::RampZ, 3), pl.scale, pl.offset, pl.axes); };
        const double thick = 0.5 * pl.scale * pl.axes.z;
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.5 / thick, 3.0 / thick));
        down_z(k.scene);
        // Frame the y extent (2 units before scaling): an anisotropic slab
        // 1000 times wider than tall would otherwise cover no pixel.
        k.scene.camera.ortho_height = 2.5 * pl.scale * pl.axes.y;
        k.bound = kPsiBudget + float_budget(3.0 / thick, 2.0 * pl.scale * std::max(pl.axes.x, pl.axes.y), 6);
        k.why = "recentred in double: as the unit slab (psi table + float thickness)";
        out.push_back(std::move(k));
    }

    // 4. Camera. A blob field with a linear TF, pre-integrated.
    auto blobs = [] { return grid({8, 8, 8}, glm::dvec3(-1.0), glm::dvec3(1.0), GeneratorField::Blobs); };
    for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
        StressCase k;
        k.group = "camera";
        k.name = p == Projection::Perspective ? "outside, perspective" : "outside, orthographic";
        k.make_mesh = blobs;
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.2, 4.0));
        k.scene.camera.projection = p;
        k.bound = kPsiBudget * 4;
        k.why = "psi table over ~20 tets per ray (<= 1e-3 each, mostly cancelling)";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "camera";
        k.name = "inside the mesh (auto near plane)";
        k.make_mesh = blobs;
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.2, 4.0));
        k.scene.camera.eye = glm::dvec3(0.1, 0.05, 0.2);
        k.scene.camera.target = glm::dvec3(1.0, 0.3, -0.5);
        k.scene.camera.fov_y_deg = 60.0;
        // The reference starts at the eye; PT at the near plane (1e-4 of
        // the radius): that gap holds at most tau_max * near of opacity.
        k.bound = kPsiBudget * 4 + 4.0 * 1e-4 * std::sqrt(3.0);
        k.why = "near-plane path (exact ray-tet) + psi table; the eye-near gap adds <= tau near";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "camera";
        k.name = "inside, near plane 1e-7";
        k.make_mesh = blobs;
        k.scene = base_scene(Colouring::Average, linear_tf(0.2, 4.0));
        k.scene.tf = flat_tf(orange, 2.0);
        k.scene.camera.eye = glm::dvec3(-0.3, 0.1, 0.0);
        k.scene.camera.target = glm::dvec3(1.0, 0.0, 0.2);
        k.scene.camera.near_plane = 1e-7;
        k.scene.camera.fov_y_deg = 70.0;
        k.bound = 1e-4;
        k.why = "constant TF: exact; near-plane path in float over a depth range of 1e7";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "camera";
        k.name = "near plane cutting the mesh";
        k.make_mesh = blobs;
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.2, 4.0));
        k.scene.camera.eye = glm::dvec3(0.4, 0.3, 2.2);
        k.scene.camera.target = glm::dvec3(0.0);
        k.scene.camera.near_plane = 1.6;  // 0.6 into the mesh
        k.reference_from_near_plane = true;
        k.bound = kPsiBudget * 4;
        k.why = "reference also clipped at the near plane: psi table only";
        out.push_back(std::move(k));
    }

    // 5. Accumulation: 10^4 thin layers on every ray.
    for (FramebufferFormat fb : {FramebufferFormat::Rgba32f, FramebufferFormat::Rgba16f}) {
        StressCase k;
        k.group = "accumulation";
        k.name = std::string("10^4 layers ") + (fb == FramebufferFormat::Rgba32f ? "RGBA32F" : "RGBA16F");
        k.make_mesh = [] { return grid({1, 1, 10000}, {-1.0, -1.0, 0.0}, {1.0, 1.0, 1.0}, GeneratorField::Constant); };
        k.scene = base_scene(Colouring::Average, flat_tf(orange, 2.0), 16);
        k.scene.render.framebuffer = fb;
        k.scene.camera.projection = Projection::Orthographic;
        k.scene.camera.direction = glm::dvec3(0.0, 0.0, 1.0);
        k.scene.camera.ortho_height = 1.5;  // every pixel inside the column
        if (fb == FramebufferFormat::Rgba32f) {
            // Each blend rounds once (eps relative); 1e4 of them in the
            // worst case add up to 1e4 * eps = 6e-4.
            k.bound = 1e4 * kFloatEps;
            k.why = "one float rounding per blend: N eps = 6e-4 worst case";
        } else {
            // Half floats have 11 significant bits: a layer's alpha (2e-4)
            // is below half an ulp of an accumulated value above 0.25, so
            // most increments round away: only range and finiteness are
            // bounded; the drift is reported.
            k.bound = 1.0;
            k.why = "RGBA16F: per-layer alpha 2e-4 < ulp/2 (2^-12..): drift expected, reported";
        }
        out.push_back(std::move(k));
    }

    // 6. Scalar field and transfer function.
    {
        StressCase k;
        k.group = "scalar/TF";
        k.name = "constant scalar, preint (s_f = s_b)";
        k.make_mesh = [] { return grid({6, 6, 6}, glm::dvec3(-1.0), glm::dvec3(1.0), GeneratorField::Constant, 3.0); };
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.5, 3.0));
        k.bound = kPsiBudget * 2;
        k.why = "psi on its diagonal (a = b): table error only";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "scalar/TF";
        k.name = "huge scalar range [-1e30, 1e30]";
        k.make_mesh = [] {
            TetMesh m = slab(0.5, GeneratorField::RampZ, 3);
            for (auto& v : m.scalars[m.active_scalar].values) v = (v * 2.0 - 1.0) * 1e30;
            return m;
        };
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.5, 6.0));
        down_z(k.scene);
        k.bound = kPsiBudget + float_budget(6.0, 2.0, 6);
        k.why = "normalised in float (1e30 fits); as the unit ramp";
        out.push_back(std::move(k));
    }
    for (std::uint32_t layers : {3u, 24u}) {
        StressCase k;
        k.group = "scalar/TF";
        k.name = "TF with steps, " + std::to_string(layers) + " layers";
        k.make_mesh = [layers] { return slab(0.5, GeneratorField::RampZ, layers); };
        TransferFunction tf;
        tf.points = {{0.0, {0.1, 0.3, 1.0}, 0.5}, {0.4, {0.1, 0.3, 1.0}, 0.5}, {0.4, {1.0, 0.2, 0.1}, 6.0},
                     {0.7, {1.0, 0.2, 0.1}, 6.0}, {0.7, {0.2, 1.0, 0.2}, 1.0}, {1.0, {0.2, 1.0, 0.2}, 1.0}};
        tf.resolution = 1024;
        k.scene = base_scene(Colouring::Preintegrated, tf);
        down_z(k.scene);
        // PT assumes the TF linear inside a tet (both colourings do): the
        // layer that holds a step gets a ramp instead, so a ray can be off
        // by at most the opacity of that layer, 1 - exp(-tau_max d / N);
        // the error must shrink as the mesh is refined.
        k.bound = 1.1 * (1.0 - std::exp(-6.0 * 0.5 / layers));
        k.why = "method error: a step inside a tet becomes a ramp; <= opacity of one layer, 1-exp(-tau_max d/N)";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "scalar/TF";
        k.name = "TF with a single control point";
        k.make_mesh = blobs;
        TransferFunction tf;
        tf.points = {{0.3, {0.4, 0.9, 0.6}, 1.5}};
        k.scene = base_scene(Colouring::Preintegrated, tf);
        // Exact in real arithmetic (psi cancels when C_f = C_b); what is left
        // is float, worst at the silhouette, where a grazing ray's length
        // through the boundary tet changes fast across the pixel.
        k.bound = 2e-3;
        k.why = "constant TF: float, plus subpixel snapping on silhouette pixels (grazing rays, large grad l)";
        out.push_back(std::move(k));
    }
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        StressCase k;
        k.group = "scalar/TF";
        k.name = std::string("tau = 0 everywhere, ") + colouring_name(c);
        k.make_mesh = blobs;
        TransferFunction tf = linear_tf(0.0, 0.0);
        k.scene = base_scene(c, tf);
        k.exact_zero = true;
        k.why = "no extinction: the image is the background, exactly";
        out.push_back(std::move(k));
    }

    // 7. Ordering.
    {
        StressCase k;
        k.group = "ordering";
        k.name = "non-convex (notched block)";
        k.make_mesh = notched_block;
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.3, 5.0), 48);
        k.scene.camera.direction = glm::dvec3(0.2, 0.5, 1.0);
        // Centroid order is not a visibility order where the notch hides
        // one arm behind the other; small cells keep the misordering local.
        k.bound = 0.05;
        k.why = "centroid order across the gap: misordered neighbours, alpha_i alpha_j abs(dC) per pair";
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "ordering";
        k.name = "visibility cycle (3 sticks)";
        k.make_mesh = stick_cycle;
        TransferFunction tf;
        tf.points = {{0.0, {1.0, 0.1, 0.1}, 2.0}, {0.5, {0.1, 1.0, 0.1}, 2.0}, {1.0, {0.1, 0.1, 1.0}, 2.0}};
        k.scene = base_scene(Colouring::Average, tf, 64);
        k.scene.camera.projection = Projection::Orthographic;
        k.scene.camera.direction = glm::dvec3(0.0, 0.0, 1.0);
        // No whole-tet order exists: at one crossing the wrong stick is on
        // top, an error of a_i a_j |C_i - C_j| <= 0.45^2 * 1.3.
        k.bound = 0.3;
        k.why = "one crossing composited in the wrong order: <= a_i a_j abs(C_i - C_j)";
        out.push_back(std::move(k));
    }
    return out;
}

Result<StressResult> run_stress_case(vk::Device& device, const StressCase& c) {
    StressResult r;
    r.group = c.group;
    r.name = c.name;
    r.bound = c.bound;
    r.why = c.why;
    const TetMesh mesh = c.make_mesh();
    PTVK_CHECK_OK(mesh.validate(c.name));
    r.tets = mesh.tet_count();
    const Scene& s = c.scene;

    auto t0 = Clock::now();
    PTVK_TRY(auto renderer, PtRenderer::create(device, mesh, s));
    const CameraState cam =
        make_camera(s.camera, mesh.bounds(), renderer->origin(), double(s.image.width) / s.image.height);
    PTVK_TRY(FrameStats stats, renderer->render(cam));
    PTVK_TRY(std::vector<float> pixels, renderer->read_image());
    r.pt_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();

    t0 = Clock::now();
    ReferenceOptions opt;
    opt.width = s.image.width;
    opt.height = s.image.height;
    opt.progress = false;
    opt.start_at_near_plane = c.reference_from_near_plane;
    PTVK_TRY(RgbaImage ref, render_reference(mesh, s.tf.resolved_for(mesh.scalar_range()), cam, renderer->origin(), opt));
    r.reference_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();

    const RgbaImage img{s.image.width, s.image.height, pixels};
    PTVK_TRY(MetricsPair m, compare_images(img, ref, s.image.background));
    r.max_error = m.linear.max_abs;
    r.rmse = m.linear.rmse;
    r.min_alpha = 1e300;
    r.max_alpha = -1e300;
    bool all_zero = true;
    for (std::size_t i = 0; i < pixels.size(); i += 4) {
        bool finite = true;
        for (int k = 0; k < 4; ++k) {
            finite = finite && std::isfinite(pixels[i + k]);
            all_zero = all_zero && pixels[i + k] == 0.0f;
        }
        r.nonfinite += finite ? 0 : 1;
        if (finite) {
            r.min_alpha = std::min(r.min_alpha, double(pixels[i + 3]));
            r.max_alpha = std::max(r.max_alpha, double(pixels[i + 3]));
        }
    }

    std::string why_not;
    auto fail = [&](const std::string& w) { why_not += (why_not.empty() ? "" : "; ") + w; };
    if (r.nonfinite) fail(std::to_string(r.nonfinite) + " non-finite pixels");
    if (r.min_alpha < 0.0 || r.max_alpha > 1.0) fail("alpha outside [0, 1]");
    // Colour may not exceed alpha in a premultiplied image (emission of a
    // segment is at most its opacity times a colour <= 1).
    if (c.exact_zero) {
        if (!all_zero) fail("the image is not exactly the background");
    } else if (!(r.max_error <= c.bound)) {
        fail("max error above the bound");
    }
    for (auto [slot, count] : c.class_counts)
        if (stats.per_class[slot] != count)
            fail("class " + std::to_string(slot) + ": " + std::to_string(stats.per_class[slot]) + " tets, expected " +
                 std::to_string(count));
    if (device.message_count() > 0) fail("Vulkan validation messages");
    r.pass = why_not.empty();
    r.failure = why_not;
    return r;
}

}  // namespace ptvk::app
