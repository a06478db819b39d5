// Partial pre-integration (Moreland & Angel 2004, "A Fast High Accuracy
// Volume Renderer for Unstructured Data"): the Psi function and its 2D table.
//
// For a ray segment of length l whose extinction goes linearly from tau_f
// (front, nearest the eye) to tau_b (back), let a = tau_f*l and b = tau_b*l.
// With t in [0,1] along the segment the transmittance from the front is
//     T(t) = exp(-a t - (b-a) t^2 / 2),
// and Psi(a,b) = integral_0^1 T(t) dt is the one non-trivial quantity of the
// emission-absorption integral over the segment (see OpticalModel.hpp for how
// it becomes colour and alpha). Psi is NOT symmetric: Psi(a,b) > Psi(b,a)
// when a < b, which is why the table orientation matters (PTINT, the paper's
// code, samples its [front][back] table with the axes swapped: Psi(b, a)).
//
// Everything here is computed in double with closed forms that stay stable
// over the whole range 0 <= a, b < inf (no erf differences, which cancel
// catastrophically for large arguments).
#pragma once

#include <cstdint>
#include <vector>

namespace ptvk {

// Scaled complementary error function erfcx(x) = exp(x^2) * erfc(x), for all
// real x. Finite and about 1/(x sqrt(pi)) for large positive x, where
// std::erfc has long underflowed; overflows to +inf below x ~ -26.6 (where
// 2 exp(x^2) does). NaN in, NaN out. Relative error ~1e-15.
double erfcx(double x);

// Dawson's integral F(x) = exp(-x^2) * integral_0^x exp(y^2) dy, odd in x,
// maximum 0.5410442 at x = 0.9241389, ~1/(2x) for large x. Relative error
// ~1e-14 or better.
double dawson(double x);

// Psi(a,b) = integral_0^1 exp(-a t - (b-a) t^2 / 2) dt for a, b >= 0 (a =
// front optical depth, b = back optical depth). Psi(0,0) = 1, Psi(a,a) =
// (1-e^-a)/a, Psi -> 0 when either argument is +inf. Negative or NaN input
// is outside the model and returns NaN. Relative error below 1e-13.
double psi(double a, double b);

// The classic size x size Psi table, indexed on each axis by
// gamma = x/(1+x) (x = optical depth), gamma_i = i/size for i = 0..size-1.
//
// Storage is row-major: data()[i*size + j] = Psi(a_i, b_j) with
//   row    i = FRONT optical depth a_i = gamma_to_x(i/size),
//   column j = BACK  optical depth b_j = gamma_to_x(j/size).
// Entry [0][0] = 1; the last row/column is gamma = (size-1)/size, i.e. an
// optical depth of size-1 (511 for the default): deeper segments clamp to it.
//
// How a shader must sample it (so texel centres hit the grid points and the
// axes are not swapped):
//   * Upload data() as a 2D image of width = height = size, R32_SFLOAT,
//     rows in order: texel (x = column = BACK index j, y = row = FRONT index i).
//   * Sampler: linear filter, CLAMP_TO_EDGE, unnormalised = false.
//   * For optical depths (a, b): g_f = a/(1+a), g_b = b/(1+b), then
//       uv = vec2((g_b * size + 0.5) / size,    // u (x) from the BACK depth
//                 (g_f * size + 0.5) / size);   // v (y) from the FRONT depth
//     psi = texture(psiTex, uv).r.
//   (Texel k's centre is at (k+0.5)/size, and g = k/size there.)
// sample() below does exactly this on the CPU, as a reference for the shader.
class PsiTable {
public:
    // size 0 is treated as 1 (a single entry Psi(0,0) = 1). Build time is
    // O(size^2) evaluations of psi(), on one thread.
    explicit PsiTable(std::uint32_t size = 512);

    std::uint32_t size() const { return size_; }

    // Entry [front_i][back_j]; indices beyond the edge clamp to it, like the
    // CLAMP_TO_EDGE sampler.
    float at(std::uint32_t front_i, std::uint32_t back_j) const;

    // Row-major, size*size floats (see the class comment for orientation).
    const std::vector<float>& data() const { return data_; }

    // Bilinear lookup at optical depths (a = front, b = back) with the
    // texel-centre mapping and clamp-to-edge described above: a CPU mirror of
    // what the fragment shader computes.
    double sample(double a, double b) const;

    // Psi(a, b) as the fragment shader evaluates it (fan_common.glsl,
    // psi_lookup): sample() where a + b <= kTailDepth, and past it the exact
    // rescaling t = k u of the integral,
    //   Psi(a, b) = k Psi(k a, k a + k^2 (b - a)) + E,  0 <= E <= e^{-kTailDepth/2},
    // with k chosen so the rescaled depths sum to kTailDepth: the table is
    // read where it is accurate (below 2e-4 relative) instead of clamping
    // at its last texel (optical depth size - 1), which for a transparent
    // front and b = 5000 gives Psi(0, 511) = 0.055 instead of 0.018.
    // Why E is that small: for k < 1 the integrand of the rescaled form is
    // decreasing on [1, 1/k] (its slope -a' + (a' - b') u <= 0 there, as
    // b >= 0), so the part past u = 1 is at most (1/k - 1) exp(-(a'+b')/2),
    // times k: below e^{-20} = 2e-9.
    double lookup(double a, double b) const;
    static constexpr double kTailDepth = 40.0;
    // The rescaling factor k for depths (a, b) with a + b > kTailDepth: the
    // positive root of (b - a) k^2 + 2 a k - kTailDepth = 0, written without
    // cancellation.
    static double tail_scale(double a, double b);

    // x = g/(1-g): g = 1 gives +inf.
    static double gamma_to_x(double g);
    // g = x/(1+x): x = +inf gives 1.
    static double x_to_gamma(double x);

private:
    std::uint32_t size_;
    std::vector<float> data_;
};

}  // namespace ptvk
