#include "stress/ErrorModel.hpp"
#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace ptvk::stress {

double saturation(double x_max) { return x_max < 1.0 ? x_max * std::exp(-x_max) : std::exp(-1.0); }

double thickness_alpha_error(double rho, double x_max) { return rho * saturation(x_max); }

double fan_thickness_rho(double view_depth, double thickness) {
    return 16.0 * kFloatEps * (1.0 + view_depth / thickness);
}

double psi_abs_error(double q_max) { return q_max < 1e-2 ? 0.0 : std::min(2e-6 * (1.0 + q_max), 4e-5); }

double snap_alpha_error(double tau_max, double l_cell, double cell_px) { return tau_max * l_cell / cell_px / 256.0; }

double blend_rounding(int layers) { return layers * kFloatEps; }

TfResampling tf_resampling_error(const TransferFunction& tf_in, double lo, double hi) {
    const TransferFunction tf = tf_in.resolved(lo, hi);
    const std::uint32_t n = tf.resolution;
    TfResampling r;
    // Between texel centres i and i+1 the texture is linear; the TF is
    // piecewise linear, so the largest deviation is at a control point
    // (or a texel centre, where it is 0 by construction): sample each
    // interval densely enough to land on every control point's neighbourhood.
    auto texel = [&](std::uint32_t i) { return lo + (hi - lo) * double(i) / double(n - 1); };
    auto check = [&](double s) {
        const double u = std::clamp((s - lo) / (hi - lo), 0.0, 1.0) * double(n - 1);
        const auto i = std::min<std::uint32_t>(static_cast<std::uint32_t>(u), n - 2);
        const double w = u - i;
        const double tau = (1.0 - w) * tf.tau_at(texel(i)) + w * tf.tau_at(texel(i + 1));
        const glm::dvec3 c = (1.0 - w) * tf.color_at(texel(i)) + w * tf.color_at(texel(i + 1));
        r.tau = std::max(r.tau, std::abs(tau - tf.tau_at(s)));
        const glm::dvec3 dc = glm::abs(c - tf.color_at(s));
        r.colour = std::max({r.colour, dc.x, dc.y, dc.z});
    };
    for (const TfPoint& p : tf.points)
        for (double e : {-1e-9, 0.0, 1e-9}) check(p.s + e * (hi - lo));
    return r;
}

}  // namespace ptvk::stress
