// Scalar field and transfer function extremes, accumulation depth, and
// visibility ordering.
#include "stress/CaseMeshes.hpp"
#include "stress/CaseScenes.hpp"
#include "stress/ErrorModel.hpp"
#include "stress/Mutants.hpp"
#include "stress/StressCases.hpp"

#include "render/HalfFloatDrift.hpp"

#include <cmath>

namespace ptvk::stress {

namespace {

const glm::dvec3 kOrange(0.9, 0.5, 0.2);

// The 3-layer ramp slab with a linear TF (tau 0.5..6): as the extinction
// group's regimes (psi dC psi_err(q) + thickness rho (x e^-x + dC)).
void ramp_bound(StressCase& k, double tau_max) {
    const double rho = fan_thickness_rho(4.0, 0.05);
    k.rel = 27 * kFloatEps + 400.0 * kFloatEps;
    k.abs = 0.9 * psi_abs_error(0.1 * tau_max) + rho * (saturation(0.5 * tau_max) + 0.9 * saturation(0.1 * tau_max));
}

void add_accumulation(std::vector<StressCase>& out) {
    for (FramebufferFormat fb : {FramebufferFormat::Rgba32f, FramebufferFormat::Rgba16f}) {
        StressCase k;
        k.group = "accumulation";
        k.name = std::string("10^4 layers ") + (fb == FramebufferFormat::Rgba32f ? "RGBA32F" : "RGBA16F");
        k.make_mesh = [] { return grid({1, 1, 10000}, {-1.0, -1.0, 0.0}, {1.0, 1.0, 1.0}, GeneratorField::Constant); };
        k.scene = base_scene(Colouring::Average, flat_tf(kOrange, 2.0), 16);
        k.scene.render.framebuffer = fb;
        k.scene.camera.projection = Projection::Orthographic;
        k.scene.camera.direction = glm::dvec3(0.0, 0.0, 1.0);
        k.scene.camera.ortho_height = 1.5;  // every pixel inside the column
        if (fb == FramebufferFormat::Rgba32f) {
            // One rounding per blend, attenuated by the layers in front:
            // eps * min(N, 1/a) with a = 2e-4 per layer (N = 3e4 segments,
            // 1/a = 5e3), of the signal <= 1.
            k.rel = kFloatEps * 5e3 * 1.2;
            k.why = "one float rounding per blend, damped by the layers in front: eps min(N, 1/a)";
            k.mutant = rgba16f();
        } else {
            // Half: increments of 2e-4 * C are below half an ulp (2^-12) of
            // an accumulated value above 0.25: the drift is predicted and
            // warned about (HalfFloatDrift), and only alpha's range and
            // finiteness are bounded here.
            k.rel = 1.0;
            k.expect_half_float_warning = true;
            k.why = "RGBA16F: drift 2^-11 min(N, 1/a) ~ 1 predicted: the warning must be raised";
            k.mutant = blind_drift_predictor();
        }
        out.push_back(std::move(k));
    }
    {
        // A small depth complexity in RGBA16F: no warning, and a tight bound.
        StressCase k;
        k.group = "accumulation";
        k.name = "few layers RGBA16F";
        k.make_mesh = [] { return slab(0.5, GeneratorField::RampZ, 2); };
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(1.0, 4.0));
        k.scene.render.framebuffer = FramebufferFormat::Rgba16f;
        down_z(k.scene);
        k.skip_silhouettes = true;
        k.expect_half_float_warning = false;
        // ~6 segments: half rounding 2^-11 * 6 of the signal (HalfFloatDrift's
        // bound) + as the ramp slab (psi, thickness).
        ramp_bound(k, 4.0);
        k.rel += kHalfUnitRoundoff * 6.0;
        k.why = "half rounding 2^-11 per layer (6 layers) of the signal + psi + thickness";
        k.mutant = one_bucket_sort();
        out.push_back(std::move(k));
    }
}

void add_scalar_cases(std::vector<StressCase>& out) {
    {
        StressCase k;
        k.group = "scalar/TF";
        k.name = "constant scalar, preint (s_f = s_b)";
        k.make_mesh = [] { return grid({6, 6, 6}, glm::dvec3(-1.0), glm::dvec3(1.0), GeneratorField::Constant, 3.0); };
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.5, 3.0));
        k.skip_silhouettes = true;
        // s_f = s_b: C_f = C_b, so psi cancels exactly ((1 - psi) + (psi -
        // zeta) = 1 - zeta) and any psi table would pass: this case checks
        // float only (rho (x e^-x) + 3 eps per segment + 400 eps).
        k.rel = 60 * kFloatEps + 400.0 * kFloatEps;
        // tau = 0.5 (s = 3 is the TF's low end); perspective: the vertex
        // snap, cells of 0.58 over ~4 px (ErrorModel.hpp).
        k.abs = thickness_alpha_error(fan_thickness_rho(5.0, 0.05), 1.0) + snap_alpha_error(0.5, 0.58, 4.0);
        k.why = "C_f = C_b: psi cancels exactly, so float only: rho x e^-x + snap + 460 eps of the signal";
        k.mutant = rgba16f();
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
        k.skip_silhouettes = true;
        ramp_bound(k, 6.0);
        k.why = "normalised in double: as the unit ramp (psi dC psi_err + thickness)";
        k.mutant = coarse_psi_table(16);
        out.push_back(std::move(k));
    }
    {
        // s in [1e6, 1e6 + 1]; as raw floats the TF
        // coordinate moves in steps of 1/16.
        StressCase k;
        k.group = "scalar/TF";
        k.name = "scalar offset 1e6, range 1";
        k.make_mesh = [] {
            TetMesh m = slab(0.5, GeneratorField::RampZ, 3);
            for (auto& v : m.scalars[m.active_scalar].values) v += 1e6;
            return m;
        };
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.5, 6.0));
        down_z(k.scene);
        k.skip_silhouettes = true;
        ramp_bound(k, 6.0);
        k.why = "normalised in double: as the unit ramp (psi dC psi_err + thickness)";
        k.mutant = raw_scalars();
        out.push_back(std::move(k));
    }
    {
        // Control points between texels (256 texels at
        // u = i/255: 0.25, 0.5 and 0.75 fall between), each on a layer
        // boundary of the 4-layer ramp slab, so no kink lies inside a tet
        // and PT's linear-in-a-tet model is exact: what is left is the TF
        // texture's resampling, counted in the bound.
        StressCase k;
        k.group = "scalar/TF";
        k.name = "TF control points between texels";
        k.make_mesh = [] { return slab(0.5, GeneratorField::RampZ, 4); };
        TransferFunction tf;
        tf.points = {{0.0, {0.1, 0.3, 1.0}, 0.5}, {0.25, {1.0, 0.3, 0.1}, 5.0}, {0.5, {0.2, 1.0, 0.3}, 1.0},
                     {0.75, {0.9, 0.9, 0.2}, 3.0}, {1.0, {0.3, 0.2, 0.9}, 0.5}};
        tf.resolution = 256;
        k.scene = base_scene(Colouring::Preintegrated, tf);
        down_z(k.scene);
        k.skip_silhouettes = true;
        // The texture is linear between texel centres, the TF between its
        // points: near a point between two centres the texture deviates by
        // dtau, dC (tf_resampling_error). Over the ray (length <= 0.55)
        // alpha moves by <= dtau 0.55 and the colour by <= dC (weights sum
        // to alpha <= 1), on top of the ramp slab's psi and thickness terms.
        const TfResampling rs = tf_resampling_error(tf, 0.0, 1.0);
        ramp_bound(k, 5.0);
        k.abs += rs.tau * 0.55 + rs.colour;
        k.why = "TF texels between control points: dtau l + dC (tf_resampling_error) + psi + thickness";
        k.mutant = coarse_tf(16);
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "scalar/TF";
        k.name = "TF steps: convergence at 3, 24, 192 layers";
        k.refinements = {3, 24, 192};
        k.make_refined_mesh = [](std::uint32_t n) { return slab(0.5, GeneratorField::RampZ, n); };
        TransferFunction tf;
        // Steps at u = 8/21 and 16/21: at N = 3 * 8^k layers each falls at
        // the same fraction of its layer (1/7 and 2/7, as 8 = 1 mod 7), so
        // the refinements are self-similar and the error ratio is the
        // method's order, not the step's position.
        const double u1 = 8.0 / 21.0, u2 = 16.0 / 21.0;
        tf.points = {{0.0, {0.1, 0.3, 1.0}, 0.5}, {u1, {0.1, 0.3, 1.0}, 0.5}, {u1, {1.0, 0.2, 0.1}, 6.0},
                     {u2, {1.0, 0.2, 0.1}, 6.0}, {u2, {0.2, 1.0, 0.2}, 1.0}, {1.0, {0.2, 1.0, 0.2}, 1.0}};
        // 4096 texels: the texture turns each step into a ramp 1/4095 wide,
        // a floor of ~6 * 0.5 / 4095 / 2 = 4e-4 under the method error.
        tf.resolution = 4096;
        k.scene = base_scene(Colouring::Preintegrated, tf);
        // Straight down z: the grid's tets are seen edge-on (classes 3 and
        // 4, thickness = a vertical edge), so the thin layers of 192 add no
        // sliver rounding (tilted, a linear TF on the same mesh already
        // shows 2e-3 at 24 and 7e-3 at 192 layers: the thick vertex's
        // thickness in float) and what is measured is the
        // method error alone.
        down_z(k.scene);
        k.scene.camera.direction = glm::dvec3(0.0, 0.0, 1.0);
        k.skip_silhouettes = true;
        // PT takes the TF as linear inside a tet: the layer holding a step
        // gets a ramp, so a ray is off by at most that layer's opacity, 1 -
        // exp(-tau_max d / N) <= 6 * 0.55 / N: bound 3.3 / N per level
        // (StressRunner divides abs by N), and the error must fall at
        // least as fast as 1/N (first order).
        k.abs = 3.3;
        k.order = 1.0;
        k.why = "method error: a step in a tet becomes a ramp, <= one layer's opacity 3.3/N; order 1 asserted";
        k.mutant = coarse_tf(8);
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
        k.skip_silhouettes = true;
        // Constant TF: C alpha exactly (psi cancels); float only.
        k.rel = 60 * kFloatEps + 400.0 * kFloatEps;
        k.abs = thickness_alpha_error(fan_thickness_rho(5.0, 0.05), 1.0) + snap_alpha_error(1.5, 0.43, 3.0);
        k.why = "constant TF: psi cancels, float only: rho x e^-x + perspective snap + 460 eps of the signal";
        k.mutant = rgba16f();
        out.push_back(std::move(k));
    }
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        StressCase k;
        k.group = "scalar/TF";
        k.name = std::string("tau = 0 everywhere, ") + colouring_name(c);
        k.make_mesh = blobs;
        k.scene = base_scene(c, linear_tf(0.0, 0.0));
        k.exact = true;
        k.why = "exact: no extinction, the image is the background bit for bit (no mutant: nothing to miss)";
        out.push_back(std::move(k));
    }
}

void add_ordering(std::vector<StressCase>& out) {
    {
        StressCase k;
        k.group = "ordering";
        k.name = "non-convex (notched block)";
        k.make_mesh = notched_block;
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.3, 5.0), 48);
        k.scene.camera.direction = glm::dvec3(0.2, 0.5, 1.0);
        k.skip_silhouettes = true;
        // Centroid order is not a visibility order where the notch hides
        // one arm behind the other; small cells keep the misordering local:
        // a misordered pair of neighbours costs a_i a_j |C_i - C_j|, with
        // a ~ 0.1 per cell and |dC| ~ 0.1 between neighbours: 1e-3, plus
        // psi and thickness as the blobs.
        k.rel = 60 * kFloatEps + 400.0 * kFloatEps;
        k.abs = 1e-3 + 0.9 * psi_abs_error(0.7) + fan_thickness_rho(5.0, 0.05) * (1.0 / std::exp(1.0) + 0.9);
        k.why = "misordered neighbours at the notch: a_i a_j dC ~ 1e-3, + psi + thickness";
        k.mutant = one_bucket_sort();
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
        k.skip_silhouettes = true;
        // No whole-tet order exists: at one crossing the wrong stick is on
        // top, a_i a_j |C_i - C_j| <= 0.2^2 * 1.0 with the sticks' alpha
        // <= 0.2 where they cross (measured thickness there ~0.1, tau 2).
        k.abs = 0.05;
        k.why = "colour: one crossing in the wrong order, <= a_i a_j |C_i - C_j| ~ 0.2^2; alpha: float thickness only";
        // Alpha does not depend on the order: it must be right to the float
        // thickness (sticks of extent 6, thickness >= 0.05 where it
        // matters: rho = 16 eps (1 + 6 / 0.05)), saturated. No sort mutant
        // can fail this case (every order gets a crossing wrong; reversed,
        // 51 pixels are off against 63), so the mutant is the one that
        // breaks the alpha claim: half-float accumulation.
        k.alpha_bound = thickness_alpha_error(16.0 * kFloatEps * (1.0 + 6.0 / 0.05), 2.0) + 3 * kFloatEps;
        k.mutant = rgba16f();
        out.push_back(std::move(k));
    }
}

}  // namespace

void add_field_cases(std::vector<StressCase>& out) {
    add_accumulation(out);
    add_scalar_cases(out);
    add_ordering(out);
}

}  // namespace ptvk::stress
