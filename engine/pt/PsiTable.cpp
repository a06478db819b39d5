#include "pt/PsiTable.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ptvk {

namespace {

constexpr double kSqrtPi = 1.7724538509055160273;
constexpr double kTwoOverSqrtPi = 1.1283791670955125739;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// exp(+x^2) and exp(-x^2) with x^2 split exactly into hi + lo by an fma, so
// the rounding of x*x (relative 1e-16, absolute x^2 * 1e-16) does not become
// a relative error of x^2 * 1e-16 in the result: for x = 26 that is 7e-14.
double exp_sq(double x) {
    const double hi = x * x;
    const double lo = std::fma(x, x, -hi);
    return std::exp(hi) * (1.0 + lo);
}

double exp_neg_sq(double x) {
    const double hi = x * x;
    const double lo = std::fma(x, x, -hi);
    return std::exp(-hi) * (1.0 - lo);
}

// erfcx for |x| < 1 from the series exp(x^2) erf(x) = 2/sqrt(pi) *
// sum_n 2^n x^(2n+1) / (2n+1)!!  (all terms share the sign of x). For
// 0 <= x < 1 the subtraction exp(x^2) - that loses at most a factor
// e/erfcx(1) = 6.4 (three bits); for x < 0 it is an addition.
double erfcx_series(double x) {
    const double two_x2 = 2.0 * x * x;
    double term = x;
    double sum = x;
    for (int n = 1; n < 200; ++n) {
        term *= two_x2 / (2.0 * n + 1.0);
        sum += term;
        if (std::fabs(term) <= 1e-17 * std::fabs(sum)) break;
    }
    return exp_sq(x) - kTwoOverSqrtPi * sum;
}

// erfcx for x >= 1 from Laplace's continued fraction
//   sqrt(pi) erfcx(x) = 1/(x + (1/2)/(x + (2/2)/(x + (3/2)/(x + ...)))),
// evaluated forward with the modified Lentz method. Every partial numerator
// and denominator is positive, so there is no cancellation; the number of
// terms falls from ~100 at x = 1 to a handful for x > 10.
double erfcx_continued_fraction(double x) {
    constexpr double kTiny = 1e-300;
    double f = x;
    double c = x;
    double d = 0.0;
    for (int k = 1; k < 5000; ++k) {
        const double ak = 0.5 * k;
        d = x + ak * d;
        if (d == 0.0) d = kTiny;
        c = x + ak / c;
        if (c == 0.0) c = kTiny;
        d = 1.0 / d;
        const double delta = c * d;
        f *= delta;
        if (std::fabs(delta - 1.0) <= 1e-16) break;
    }
    return 1.0 / (kSqrtPi * f);
}

// Psi for |b - a| <= 1 by expanding exp(-d t^2/2), d = b - a:
//   Psi = sum_k (-d/2)^k / k! * M_2k(a),   M_n(a) = integral_0^1 t^n e^{-a t} dt.
// Since 0 <= M_2k <= M_0 and Psi >= e^{-|d|/2} M_0, the sum of |terms| is at
// most e^{|d|} <= e times Psi: this is well conditioned for every a, including
// the a ~ b and tiny a, b cases where the erfcx/Dawson forms cancel.
double psi_series(double a, double d) {
    if (d == 0.0) return a == 0.0 ? 1.0 : -std::expm1(-a) / a;
    constexpr int kTerms = 18;  // (1/2)^k / k! < 1e-17 from k = 15 on
    constexpr int kN = 2 * kTerms;
    double m[kN + 1];
    const double ea = std::exp(-a);
    if (a <= 48.0) {
        // M_N from the all-positive series e^{-a} sum_j a^j / ((N+1)...(N+1+j)),
        // then the backward recurrence M_{n-1} = (a M_n + e^{-a}) / n, which
        // only adds positive numbers and damps errors: stable for any a.
        double term = 1.0 / (kN + 1);
        double sum = term;
        for (int j = 1; j < 1000; ++j) {
            term *= a / (kN + 1 + j);
            sum += term;
            if (term <= 1e-17 * sum) break;
        }
        m[kN] = ea * sum;
        for (int n = kN; n >= 1; --n) m[n - 1] = (a * m[n] + ea) / n;
    } else {
        // For a > N the forward recurrence M_n = (n M_{n-1} - e^{-a}) / a is
        // the stable direction (each step multiplies errors by n/a < 1, and
        // e^{-a} < 1e-20 is negligible next to n M_{n-1}).
        m[0] = -std::expm1(-a) / a;
        for (int n = 1; n <= kN; ++n) m[n] = (n * m[n - 1] - ea) / a;
    }
    double sum = m[0];
    double coeff = 1.0;
    for (int k = 1; k <= kTerms; ++k) {
        coeff *= -0.5 * d / k;
        const double term = coeff * m[2 * k];
        sum += term;
        if (std::fabs(term) <= 1e-17 * std::fabs(sum)) break;
    }
    return sum;
}

}  // namespace

double erfcx(double x) {
    if (std::isnan(x)) return x;
    if (x < 0.0) {
        // erfcx(x) = 2 exp(x^2) - erfcx(-x); erfcx(-x) <= 1, so no cancellation.
        if (x <= -1.0) {
            if (x * x > 709.78) return kInf;  // exp overflows (also x = -inf)
            return 2.0 * exp_sq(x) - erfcx_continued_fraction(-x);
        }
        return erfcx_series(x);
    }
    if (x < 1.0) return erfcx_series(x);
    // Beyond 1e8 the next asymptotic term, 1/(2x^2), is below 5e-17.
    if (x > 1e8) return std::isinf(x) ? 0.0 : 1.0 / (kSqrtPi * x);
    return erfcx_continued_fraction(x);
}

double dawson(double x) {
    if (std::isnan(x)) return x;
    const double ax = std::fabs(x);
    if (std::isinf(ax)) return x > 0.0 ? 0.0 : -0.0;
    if (ax < 6.5) {
        // F(x) = x e^{-x^2} sum_n x^{2n} / (n! (2n+1)): integrate exp(y^2)
        // term by term. All terms are positive, so the only error is
        // accumulated rounding (<~100 terms); the product never over- or
        // underflows for |x| < 6.5 (x^2 < 43).
        const double x2 = x * x;
        double p = 1.0;
        double sum = 1.0;
        for (int n = 1; n < 400; ++n) {
            p *= x2 / n;
            const double term = p / (2.0 * n + 1.0);
            sum += term;
            if (term <= 1e-17 * sum) break;
        }
        return x * exp_neg_sq(x) * sum;
    }
    // Asymptotic series F(x) ~ 1/(2x) sum_n (2n-1)!! / (2x^2)^n. Its smallest
    // term, near n = x^2, is ~ e^{-x^2} < 5e-19 relative for |x| >= 6.5.
    const double inv = 1.0 / (2.0 * ax * ax);  // 0 when ax^2 overflows: F = 1/(2x)
    double term = 1.0;
    double sum = 1.0;
    for (int n = 1; n < 200; ++n) {
        const double next = term * (2.0 * n - 1.0) * inv;
        if (next >= term) break;  // the asymptotic series starts to diverge
        term = next;
        sum += term;
        if (term <= 1e-17 * sum) break;
    }
    return sum / (2.0 * x);
}

double psi(double a, double b) {
    if (!(a >= 0.0) || !(b >= 0.0)) return kNaN;  // negative or NaN
    if (std::isinf(a) || std::isinf(b)) return 0.0;
    const double d = b - a;
    if (std::fabs(d) <= 1.0) return psi_series(a, d);
    // Completing the square in a t + d t^2/2 gives an integral of exp(-u^2)
    // (d > 0) or exp(+v^2) (d < 0) between a/s and b/s, s = sqrt(2|d|). Both
    // reduce to F(a/s) - zeta F(b/s) with zeta = exp(-(a+b)/2) and F = erfcx
    // or Dawson. For |d| > 1, zeta <= e^{-1/2} and F(b/s)/F(a/s) is bounded,
    // so the difference loses at most a couple of bits.
    const double zeta = std::exp(-0.5 * a - 0.5 * b);
    const double s = std::sqrt(2.0) * std::sqrt(std::fabs(d));  // no overflow of 2d
    if (d > 0.0) return (kSqrtPi / s) * (erfcx(a / s) - zeta * erfcx(b / s));
    return (2.0 / s) * (dawson(a / s) - zeta * dawson(b / s));
}

double PsiTable::gamma_to_x(double g) { return g >= 1.0 ? kInf : g / (1.0 - g); }

double PsiTable::x_to_gamma(double x) { return std::isinf(x) && x > 0.0 ? 1.0 : x / (1.0 + x); }

PsiTable::PsiTable(std::uint32_t size) : size_(std::max<std::uint32_t>(size, 1u)) {
    const std::size_t n = size_;
    std::vector<double> depth(n);
    for (std::size_t i = 0; i < n; ++i) depth[i] = gamma_to_x(static_cast<double>(i) / static_cast<double>(n));
    data_.resize(n * n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) data_[i * n + j] = static_cast<float>(psi(depth[i], depth[j]));
}

float PsiTable::at(std::uint32_t front_i, std::uint32_t back_j) const {
    const std::uint32_t last = size_ - 1;
    const std::size_t i = std::min(front_i, last);
    const std::size_t j = std::min(back_j, last);
    return data_[i * size_ + j];
}

double PsiTable::sample(double a, double b) const {
    if (!(a >= 0.0) || !(b >= 0.0)) return kNaN;
    // Texel-space coordinates: uv * size - 0.5 = g * size, so texel k's
    // centre is g = k/size. Clamp to the first/last centre (CLAMP_TO_EDGE).
    const double last = static_cast<double>(size_ - 1);
    const double fy = std::clamp(x_to_gamma(a) * size_, 0.0, last);  // row: front
    const double fx = std::clamp(x_to_gamma(b) * size_, 0.0, last);  // column: back
    const auto i0 = static_cast<std::uint32_t>(fy);
    const auto j0 = static_cast<std::uint32_t>(fx);
    const double ty = fy - i0;
    const double tx = fx - j0;
    const double v00 = at(i0, j0), v01 = at(i0, j0 + 1);
    const double v10 = at(i0 + 1, j0), v11 = at(i0 + 1, j0 + 1);
    return (1.0 - ty) * ((1.0 - tx) * v00 + tx * v01) + ty * ((1.0 - tx) * v10 + tx * v11);
}

double PsiTable::tail_scale(double a, double b) {
    // (b - a) k^2 + 2 a k - M = 0 with M = kTailDepth; the root
    // k = M / (a + sqrt(a^2 + M (b - a))) adds positive terms only: with
    // b > M - a, a^2 + M (b - a) > a^2 + M (M - 2a) = (a - M)^2 >= 0.
    return kTailDepth / (a + std::sqrt(a * a + kTailDepth * (b - a)));
}

double PsiTable::lookup(double a, double b) const {
    if (!(a >= 0.0) || !(b >= 0.0)) return kNaN;
    if (!(a + b > kTailDepth)) return sample(a, b);
    const double k = tail_scale(a, b);
    if (!(k > 0.0)) return 0.0;  // a^2 overflowed: Psi is below 1e-150 there
    const double ka = k * a;
    return k * sample(ka, ka + k * k * (b - a));
}

}  // namespace ptvk
