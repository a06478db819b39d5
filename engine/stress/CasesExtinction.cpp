// Extinction extremes: optical depth from 1e-8 to 1e5, the psi table
// across its whole range and past its edge, optically thin media.
#include "stress/CaseMeshes.hpp"
#include "stress/CaseScenes.hpp"
#include "stress/ErrorModel.hpp"
#include "stress/Mutants.hpp"
#include "stress/StressCases.hpp"

#include <algorithm>
#include <cmath>

namespace ptvk::stress {

namespace {

// The slab's geometry as the error model needs it: seen from ~4 units
// (1.2 diagonals of its bounds), each ray crosses up to 6 segments (2
// layers of six-tet cells) of thickness >= 0.08 where they matter.
constexpr double kViewDepth = 4.0;
constexpr int kSegments = 6;

void add_constant_tf(std::vector<StressCase>& out) {
    const glm::dvec3 orange(0.9, 0.5, 0.2);
    for (double x : {1e-8, 1e-4, 1e-1, 1.0, 10.0, 1e2, 1e5})
        for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
            const double d = 0.5, tau = x / d;
            StressCase k;
            k.group = "extinction";
            k.name = std::string("tau*d=") + sci(x) + " " + colouring_name(c);
            k.make_mesh = [d] { return slab(d, GeneratorField::Constant); };
            k.scene = base_scene(c, flat_tf(orange, tau));
            down_z(k.scene);
            // Constant TF: C_f = C_b, so both colourings give C alpha
            // exactly in real arithmetic (psi cancels: (1 - psi) + (psi -
            // zeta) = 1 - zeta); what is left is float.
            //  rel: a rounding per blend and per exp/series (3 per segment);
            //       pre-integration forms 1 - psi and psi - zeta with an
            //       absolute 2 eps each where q >= 1e-2, i.e. where the
            //       segment's alpha >= 1e-2: 400 eps relative.
            //  abs: the thickness's relative error rho, saturated:
            //       rho * x e^-x over the ray (<= rho / e).
            const double rho = fan_thickness_rho(kViewDepth, 0.08);
            k.rel = 3 * kSegments * kFloatEps + (c == Colouring::Preintegrated ? 400.0 * kFloatEps : 0.0);
            k.abs = thickness_alpha_error(rho, 1.1 * x);
            k.why = "C alpha exactly; float: 3 eps/segment (+400 eps preint) of the signal, + rho x e^-x (thickness)";
            // Below q = 1e-2 the series is what makes alpha right (1 -
            // exp(-1e-8) is 0 or 6e-8 in float); above it, float itself.
            k.mutant = x < 1e-2 ? plain_float_exp() : rgba16f();
            out.push_back(std::move(k));
        }
}

// Partial pre-integration across its table: tau varies along each ray
// (scalar ramp in z), from a ~ b to a >> b and a << b; a TF of one tau,
// whose Psi(q, q) = (1 - e^-q) / q is taken in closed form; and small, close
// depths, where Psi comes from its series in the slope (FanPass's
// kPsiSeries: every segment's q <= 1 and |b - a| / 2 <= 0.15).
void add_psi_regimes(std::vector<StressCase>& out) {
    struct Regime {
        double t0, t1;
        StressMutant (*mutant)();
        bool series = false;  // the slab's tets are within the series' bounds
    };
    // a ~ b: tau changes by 10% along each ray, so the table is read near
    // its diagonal at tau 5..6 (a TF of one tau exactly takes Psi in closed
    // form, where a table mutant could not fail; at tau 0.5..0.6 the depths
    // are within the series' bounds, and its mutant flips the slope).
    // For one tau the sort order is what a defect can still get wrong (the
    // colour ramps along each ray): its mutant composites front to back.
    const Regime regimes[] = {{1e-8, 2e-8, plain_float_exp},
                              {5.0, 6.0, [] { return coarse_psi_table(16); }},
                              {0.5, 0.6, psi_series_flipped, true},
                              {1e-3, 1e4, psi_no_tail},
                              {1e4, 1e-3, psi_transposed},
                              {1e5, 2e5, psi_no_tail},
                              {2.0, 40.0, psi_transposed},
                              {0.5, 0.5, reversed_sort},
                              {1e5, 1e5, reversed_sort}};
    for (const Regime& g : regimes) {
        StressCase k;
        k.group = "extinction";
        k.name = "preint tau " + sci(g.t0) + ".." + sci(g.t1);
        k.make_mesh = [] { return slab(0.5, GeneratorField::RampZ, 3); };
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(g.t0, g.t1));
        down_z(k.scene);
        // Linear TF, no control point inside a segment: exact up to psi.
        //  abs: the psi lookup, dC * psi_abs_error(q_max) (dC = 0.9 over
        //       the ray, q_max = tau_max * 0.2 / 2 for segments <= 0.2);
        //       the thickness, rho (x e^-x + dC) (alpha and the colour
        //       weights, whose psi moves with a and b).
        //  rel: 3 eps per segment (9 segments) + 400 eps (1 - psi, psi - zeta).
        const double tmax = std::max(g.t0, g.t1), q_max = 0.1 * tmax;
        const double rho = fan_thickness_rho(kViewDepth, 0.05);
        k.rel = 27 * kFloatEps + 400.0 * kFloatEps;
        const bool one_tau = g.t0 == g.t1;  // Psi in closed form: no lookup error
        // The series: Psi within 1e-7 (fan_common.glsl, psi_series).
        const double psi_error = one_tau ? 0.0 : g.series ? 0.9 * 1e-7 : 0.9 * psi_abs_error(q_max);
        k.abs = psi_error + rho * (saturation(0.5 * tmax) + 0.9 * saturation(q_max));
        k.why = one_tau    ? "one tau, Psi in closed form: thickness rho (x e^-x + dC) + 430 eps of the signal"
                : g.series ? "small depths, Psi's series: dC*1e-7 + thickness rho (x e^-x + dC) + 430 eps of the signal"
                           : "linear TF: psi lookup dC*psi_err(q) + thickness rho (x e^-x + dC) + 430 eps of the signal";
        k.mutant = g.mutant();
        out.push_back(std::move(k));
    }
}

// One layer, tau 0 -> 1e4 over l = 0.5, with a colour ramp: b = 5000 >>
// 511, past the psi table's last entry, where a table without its rescaled
// tail clamps (colour weight off by ~0.04 |C_b - C_f|).
void add_psi_tail(std::vector<StressCase>& out) {
    StressCase k;
    k.group = "extinction";
    k.name = "psi tail: one layer, tau 0..1e4, l = 0.5";
    k.make_mesh = [] { return grid({2, 2, 1}, {-1.0, -1.0, 0.0}, {1.0, 1.0, 0.5}, GeneratorField::RampZ); };
    k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.0, 1e4));
    down_z(k.scene);
    // abs: psi lookup past the edge (rescaled tail: <= 4e-5 + e^-20) times
    // dC = 0.9, and the thickness (saturated, rho / e, and rho dC).
    const double rho = fan_thickness_rho(kViewDepth, 0.05);
    k.rel = 9 * kFloatEps + 400.0 * kFloatEps;
    k.abs = 0.9 * psi_abs_error(1e4) + rho * (saturation(1e4) + 0.9);
    k.why = "rescaled psi tail <= 4e-5 of dC + thickness rho (1/e + dC)";
    k.mutant = psi_no_tail();
    out.push_back(std::move(k));
}

// Gap 3: optical depth 1e-7 with a colour ramp, both colourings, with a
// bound relative to the signal (1e-7): an all-zero image fails it.
void add_thin_media(std::vector<StressCase>& out) {
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        StressCase k;
        k.group = "extinction";
        k.name = std::string("thin medium, optical depth 1e-7, ") + colouring_name(c);
        k.make_mesh = [] { return slab(0.5, GeneratorField::RampZ, 3); };
        k.scene = base_scene(c, linear_tf(2e-7, 2e-7));
        down_z(k.scene);
        // rel: series to 4e-8, blends 9 eps, the thickness rho; the average
        // colouring's method error (colour at the mean scalar against the
        // exact emission: alpha tiny, so emission ~ integral of C tau dl,
        // which the mean-scalar colour gets exactly for a linear C and
        // constant tau).
        const double rho = fan_thickness_rho(kViewDepth, 0.05);
        k.rel = 1e-6 + 27 * kFloatEps + rho;
        k.abs = 0.0;
        k.why = "relative: series (4e-8) + 27 eps + rho of the 1e-7 signal";
        k.mutant = plain_float_exp();
        out.push_back(std::move(k));
    }
}

}  // namespace

void add_extinction_cases(std::vector<StressCase>& out) {
    add_constant_tf(out);
    add_psi_regimes(out);
    add_psi_tail(out);
    add_thin_media(out);
}

}  // namespace ptvk::stress
