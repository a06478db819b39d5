// The stress suite's error model: what float PT can be expected to get
// wrong against the exact reference, term by term. Every case's bound is a
// sum of these, written as rel * signal + abs (StressCase), with the
// derivation beside the case.
//
// Saturation. A thickness error dl changes a segment's alpha 1 - e^{-tau l}
// by tau dl e^{-tau l}. For a relative thickness error rho (dl = rho l) and
// optical depth x = tau l that is rho x e^{-x}, at most rho / e (at x = 1):
// deep segments are saturated and their alpha error vanishes. The bound
// grows with tau only while x < 1, not (as a budget of 32 eps tau E did)
// without limit.
#pragma once

#include "scene/Scene.hpp"

#include <string>

namespace ptvk::stress {

inline constexpr double kFloatEps = 1.0 / (1 << 24);  // unit roundoff of float
inline constexpr double kHalfEps = 1.0 / (1 << 11);   // unit roundoff of half

// max over x in [0, x_max] of x e^{-x}: x_max e^{-x_max} below 1, 1/e above.
double saturation(double x_max);

// Alpha error of a relative thickness error rho at optical depths up to
// x_max: rho * saturation(x_max).
double thickness_alpha_error(double rho, double x_max);

// Relative thickness error of the fan draw in float: the thickness is a
// difference of view depths interpolated over the fan (each good to a few
// ulps of the view depth D of the tet), so rho = 16 eps (1 + D / h) for a
// tet of thickness h (16: the interpolation of A and r, the division by
// r w and the length of the pixel's ray, each a few ulps).
double fan_thickness_rho(double view_depth, double thickness);

// The psi table (512^2, bilinear in gamma) with its rescaled tail: relative
// error below kPsiRelative of psi over every depth (test_psi_table asserts
// it), which moves colour weight between C_f and C_b: |dI| <= |C_b - C_f|
// kPsiRelative psi per segment, psi <= 1.
inline constexpr double kPsiRelative = 2e-4;

// The psi lookup's absolute error (table and tail; test_psi_table asserts
// it over the whole range): below 2e-6 (1 + q) and below 4e-5, q = (a+b)/2,
// and 0 where q < 1e-2 (the series replaces the table there). A segment's
// colour moves by |C_b - C_f| times it, so a ray whose colour varies by
// dC in all moves by at most dC * psi_abs_error(q_max).
double psi_abs_error(double q_max);

// Perspective fan draws: the rasteriser snaps fan vertices to 1/256 pixel,
// which moves the planes the thickness is interpolated from, so a pixel
// centre near a fan edge sees l off by up to |grad l| / 256 px, |grad l| <=
// l_cell / cell_px for cells of l_cell world units across cell_px pixels;
// alpha moves by tau_max times that (unsaturated worst case). (Measured:
// isolated pixels of 2.2e-4 on a 6^3 grid at 40 px, against 2.8e-4 from
// this; orthographic draws of the same grid stay 100x below it.)
double snap_alpha_error(double tau_max, double l_cell, double cell_px);

// Float blending: each back-to-front blend rounds once (eps relative to the
// accumulated value <= signal); N layers add up to N eps of the signal.
double blend_rounding(int layers);

// The TF texture (n texels, linear between texel centres) against the
// piecewise-linear TF, in data units [lo, hi]: the largest |tau| and
// |colour| deviations over the domain (zero when every control point falls
// on a texel centre, i.e. the resampling is exact).
struct TfResampling {
    double tau = 0.0;
    double colour = 0.0;
};
TfResampling tf_resampling_error(const TransferFunction& tf, double lo, double hi);

}  // namespace ptvk::stress
