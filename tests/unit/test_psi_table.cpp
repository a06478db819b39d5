// Psi (Moreland & Angel 2004 partial pre-integration), erfcx, Dawson and the
// 512^2 Psi table: closed forms against independent references (long-double
// erfc, adaptive Gauss-Legendre quadrature), six entries of the classic
// 512^2 table as they are usually quoted (truncated to 7 decimals, checked
// below against the closed form), and the table's orientation: row = front
// depth, column = back (PTINT, the authors' code, samples its table with the
// axes swapped).
#include "QuadratureSupport.hpp"

#include "pt/PsiTable.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace {

using ptvk::PsiTable;
using ptvk::test::integrate;
using ptvk::test::rel_err;

// ---------------------------------------------------------------- reference quadrature

double psi_quadrature(double a, double b) {
    return integrate([=](double t) { return std::exp(-a * t - (b - a) * t * t * 0.5); }, 0.0, 1.0);
}

double dawson_quadrature(double x) {
    // F(x) = integral_0^x exp(t^2 - x^2) dt; with u = x - t the integrand
    // exp(-u (2x - u)) peaks at u = 0.
    const double ax = std::fabs(x);
    const double v = integrate([=](double u) { return std::exp(-u * (2.0 * ax - u)); }, 0.0, ax);
    return x < 0 ? -v : v;
}

// 0, then 1e-8 .. 1e5 at 4 points per decade.
std::vector<double> depth_grid() {
    std::vector<double> g{0.0};
    for (int k = -32; k <= 20; ++k) g.push_back(std::pow(10.0, k / 4.0));
    return g;
}

// ---------------------------------------------------------------- erfcx / Dawson

TEST(Erfcx, MatchesLongDoubleReference) {
    // erfcl * expl carries 64 mantissa bits; x*x is exact enough in long
    // double up to x = 100 (relative 5e-20 * 1e4 in the exponent).
    double worst = 0.0;
    for (double x = -26.0; x <= 100.0; x += 0.01237) {
        const long double lx = x;
        const double want = static_cast<double>(erfcl(lx) * expl(lx * lx));
        const double e = rel_err(ptvk::erfcx(x), want);
        worst = std::max(worst, e);
        ASSERT_LT(e, 2e-14) << "x = " << x;
    }
    for (double x : {-1.0, -0.5, -1e-9, 0.0, 1e-9, 0.5, 0.999999, 1.0, 1.000001, 2.0}) {
        const long double lx = x;
        EXPECT_LT(rel_err(ptvk::erfcx(x), static_cast<double>(erfcl(lx) * expl(lx * lx))), 2e-14) << x;
    }
    std::printf("erfcx worst relative error vs long double on [-26, 100]: %.2e\n", worst);
}

TEST(Erfcx, LargeArgumentsAndLimits) {
    // Where std::erfc underflows (x > 27) erfcx must follow its asymptotic
    // series 1/(x sqrt(pi)) (1 - 1/(2x^2) + 3/(4x^4) - ...).
    for (double x : {150.0, 1e3, 1e5, 1e8, 1e12, 1e100, 1e300}) {
        const double r = 1.0 / (2.0 * x * x);
        double term = 1.0, series = 1.0;
        for (int n = 1; n <= 6; ++n) series += (term *= -(2.0 * n - 1.0) * r);
        const double want = series / (x * std::sqrt(M_PI));
        EXPECT_LT(rel_err(ptvk::erfcx(x), want), 1e-15) << x;
    }
    EXPECT_EQ(ptvk::erfcx(0.0), 1.0);
    EXPECT_EQ(ptvk::erfcx(std::numeric_limits<double>::infinity()), 0.0);
    EXPECT_EQ(ptvk::erfcx(-30.0), std::numeric_limits<double>::infinity());
    EXPECT_EQ(ptvk::erfcx(-std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isnan(ptvk::erfcx(std::nan(""))));
    // Monotone decreasing everywhere.
    double prev = ptvk::erfcx(-25.0);
    for (double x = -25.0; x < 50.0; x += 0.003) {
        const double v = ptvk::erfcx(x);
        ASSERT_LE(v, prev) << x;
        prev = v;
    }
}

TEST(Dawson, MatchesQuadratureAndKnownValues) {
    double worst = 0.0;
    for (double x : {1e-300, 1e-12, 1e-6, 1e-3, 0.1, 0.5, 0.9241388730, 1.0, 1.5, 2.0, 3.0, 4.5, 5.0, 6.0,
                     6.4999999, 6.5, 6.5000001, 7.0, 10.0, 30.0, 100.0, 1e4}) {
        const double want = dawson_quadrature(x);
        const double e = rel_err(ptvk::dawson(x), want);
        worst = std::max(worst, e);
        EXPECT_LT(e, 1e-13) << "x = " << x;
        EXPECT_EQ(ptvk::dawson(-x), -ptvk::dawson(x));  // odd
    }
    std::printf("Dawson worst relative error vs quadrature: %.2e\n", worst);
    // F(1) and the maximum (Abramowitz & Stegun 7.1.17 / Table 7.5).
    EXPECT_NEAR(ptvk::dawson(1.0), 0.5380795069127684, 2e-16);
    EXPECT_NEAR(ptvk::dawson(0.9241388730), 0.5410442246, 1e-10);
    EXPECT_LT(ptvk::dawson(0.92), ptvk::dawson(0.9241388730));
    EXPECT_LT(ptvk::dawson(0.93), ptvk::dawson(0.9241388730));
    // ~1/(2x) for huge x, 0 at infinity, x for tiny x.
    EXPECT_LT(rel_err(ptvk::dawson(1e200), 0.5e-200), 1e-15);
    EXPECT_EQ(ptvk::dawson(std::numeric_limits<double>::infinity()), 0.0);
    EXPECT_EQ(ptvk::dawson(1e-200), 1e-200);
    EXPECT_TRUE(std::isnan(ptvk::dawson(std::nan(""))));
}

// ---------------------------------------------------------------- psi

TEST(Psi, MatchesQuadratureOverTheGrid) {
    const std::vector<double> g = depth_grid();
    double worst = 0.0, wa = 0.0, wb = 0.0;
    auto check = [&](double a, double b) {
        const double want = psi_quadrature(a, b);
        ASSERT_GT(want, 1e-300);
        const double got = ptvk::psi(a, b);
        const double e = rel_err(got, want);
        if (e > worst) worst = e, wa = a, wb = b;
        ASSERT_LT(e, 1e-10) << "a = " << a << " b = " << b << " got " << got << " want " << want;
    };
    for (double a : g)
        for (double b : g) check(a, b);
    // Near the diagonal (the series branch), across the |b-a| = 1 switch
    // between the series and the erfcx/Dawson forms, and a >> b, a << b.
    for (double a : g) {
        for (double r : {1e-12, 1e-8, 1e-4, 1e-2, 0.3}) {
            check(a, a * (1.0 + r));
            check(a * (1.0 + r), a);
        }
        for (double d : {1.0 - 1e-9, 1.0, 1.0 + 1e-9, 1.5, 3.0}) {
            check(a, a + d);
            check(a + d, a);
        }
    }
    std::printf("psi worst relative error vs quadrature: %.2e at a = %g, b = %g\n", worst, wa, wb);
}

TEST(Psi, ClosedFormSpecialCases) {
    EXPECT_EQ(ptvk::psi(0.0, 0.0), 1.0);
    // a = b: (1 - e^-a)/a, tending to 1.
    for (double a : depth_grid()) {
        if (a == 0.0) continue;
        EXPECT_LT(rel_err(ptvk::psi(a, a), -std::expm1(-a) / a), 1e-15) << a;
    }
    EXPECT_LT(rel_err(ptvk::psi(1e-300, 1e-300), 1.0), 1e-16);
    // a = 0: integral of exp(-b t^2/2) = sqrt(pi/(2b)) erf(sqrt(b/2)), an
    // independent closed form (no cancellation in erf itself).
    for (double b : {1.5, 2.0, 10.0, 100.0, 511.0, 1e4, 1e5}) {
        const double want = std::sqrt(M_PI / (2.0 * b)) * std::erf(std::sqrt(b / 2.0));
        EXPECT_LT(rel_err(ptvk::psi(0.0, b), want), 1e-13) << b;
    }
    // Outside the model: NaN; infinite depth: nothing transmits.
    EXPECT_TRUE(std::isnan(ptvk::psi(-1.0, 0.5)));
    EXPECT_TRUE(std::isnan(ptvk::psi(0.5, -1e-300)));
    EXPECT_TRUE(std::isnan(ptvk::psi(std::nan(""), 0.5)));
    EXPECT_EQ(ptvk::psi(std::numeric_limits<double>::infinity(), 1.0), 0.0);
    EXPECT_EQ(ptvk::psi(1.0, std::numeric_limits<double>::infinity()), 0.0);
    // Huge but finite: still finite and ~1/a for a >> b.
    EXPECT_LT(rel_err(ptvk::psi(1e300, 0.0), 1e-300), 1e-12);
    EXPECT_TRUE(std::isfinite(ptvk::psi(1e308, 1e308)));
}

TEST(Psi, IsAsymmetricFrontBeforeBack) {
    // A transparent front and opaque back transmits more than the reverse.
    for (double a : {0.0, 1e-3, 0.5, 2.0, 50.0})
        for (double b : {1e-2, 1.0, 3.0, 100.0}) {
            if (a >= b) continue;
            EXPECT_GT(ptvk::psi(a, b), ptvk::psi(b, a)) << a << " " << b;
        }
    EXPECT_NEAR(ptvk::psi(0.0, 10.0), std::sqrt(M_PI / 20.0) * std::erf(std::sqrt(5.0)), 1e-15);
    EXPECT_NEAR(ptvk::psi(10.0, 0.0), psi_quadrature(10.0, 0.0), 1e-15);
    EXPECT_GT(ptvk::psi(0.0, 10.0) - ptvk::psi(10.0, 0.0), 0.2);
}

TEST(Psi, DecreasesInBothArguments) {
    // dPsi/da = -int (t - t^2/2) T < 0 and dPsi/db = -int t^2/2 T < 0. The
    // decrease is strict wherever a double can resolve it; for a tiny step
    // next to a huge other depth (e.g. b: 6e-8 -> 1e-7 at a = 1e5, a change of
    // 1e-18 relative) only non-increase to within rounding (a few ulp).
    const std::vector<double> g = depth_grid();
    constexpr double kUlps = 1.0 - 1e-15;
    for (std::size_t i = 0; i + 1 < g.size(); ++i)
        for (double other : g) {
            const bool resolvable = other <= 1e3;
            const double a0 = ptvk::psi(g[i], other), a1 = ptvk::psi(g[i + 1], other);
            const double b0 = ptvk::psi(other, g[i]), b1 = ptvk::psi(other, g[i + 1]);
            EXPECT_GE(a0, a1 * kUlps) << g[i] << " " << other;
            EXPECT_GE(b0, b1 * kUlps) << other << " " << g[i];
            if (resolvable) {
                EXPECT_GT(a0, a1) << g[i] << " " << other;
                EXPECT_GT(b0, b1) << other << " " << g[i];
            }
        }
}

// ---------------------------------------------------------------- table

const PsiTable& table512() {
    static const PsiTable t(512);
    return t;
}

// Two separate builds give the same bits (no uninitialised entries, no
// order-dependent threading), size x size of them.
TEST(PsiTableTest, HasTheRightShapeAndIsDeterministic) {
    const PsiTable t(512);
    EXPECT_EQ(t.size(), 512u);
    EXPECT_EQ(t.data().size(), 512u * 512u);
    EXPECT_EQ(t.data(), table512().data());
    EXPECT_EQ(PsiTable(0).data(), std::vector<float>{1.0f}) << "size 0 is treated as 1";
}

TEST(PsiTableTest, PublishedValues) {
    const PsiTable& t = table512();
    struct Ref {
        std::uint32_t i, j;
        double value;
    };
    for (const Ref r : {Ref{0, 0, 1.0}, Ref{0, 1, 0.9996739}, Ref{0, 511, 0.0554433}, Ref{1, 0, 0.9993479},
                        Ref{256, 0, 0.7247784}, Ref{256, 511, 0.0535900}}) {
        EXPECT_NEAR(t.at(r.i, r.j), r.value, 1e-7) << "[" << r.i << "][" << r.j << "]";
        // The published values are truncated: the exact Psi lies in [v, v + 1e-7).
        const double exact = ptvk::psi(PsiTable::gamma_to_x(r.i / 512.0), PsiTable::gamma_to_x(r.j / 512.0));
        EXPECT_GE(exact, r.value) << "[" << r.i << "][" << r.j << "]";
        EXPECT_LT(exact, r.value + 1e-7) << "[" << r.i << "][" << r.j << "]";
    }
    EXPECT_EQ(t.at(0, 0), 1.0f);
}

TEST(PsiTableTest, EntriesAreRowFrontColumnBack) {
    const PsiTable& t = table512();
    const std::uint32_t n = t.size();
    for (std::uint32_t i = 0; i < n; i += 37)
        for (std::uint32_t j = 0; j < n; j += 41) {
            const double a = PsiTable::gamma_to_x(static_cast<double>(i) / n);
            const double b = PsiTable::gamma_to_x(static_cast<double>(j) / n);
            ASSERT_EQ(t.at(i, j), static_cast<float>(ptvk::psi(a, b))) << i << " " << j;
            ASSERT_EQ(t.data()[static_cast<std::size_t>(i) * n + j], t.at(i, j));
        }
    // Transparent front, opaque back (row 0, last column) transmits ~0.055;
    // the transpose ~1/511. A transposed upload swaps these.
    EXPECT_NEAR(t.at(0, 511), 0.0554433, 1e-7);
    EXPECT_NEAR(t.at(511, 0), ptvk::psi(511.0, 0.0), 1e-9);
    EXPECT_LT(t.at(511, 0), 0.0021f);
    // Upper triangle (front < back) dominates the lower one everywhere.
    for (std::uint32_t i = 0; i < n; i += 7)
        for (std::uint32_t j = i + 1; j < n; j += 5) ASSERT_GE(t.at(i, j), t.at(j, i)) << i << " " << j;
    // Clamp-to-edge indexing.
    EXPECT_EQ(t.at(600, 3), t.at(511, 3));
    EXPECT_EQ(t.at(3, 9999), t.at(3, 511));
}

TEST(PsiTableTest, FiniteInUnitIntervalAndMonotone) {
    const PsiTable& t = table512();
    const std::uint32_t n = t.size();
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < n; ++j) {
            const float v = t.at(i, j);
            ASSERT_TRUE(std::isfinite(v));
            ASSERT_GT(v, 0.0f);
            ASSERT_LE(v, 1.0f);
            if (j + 1 < n) {
                ASSERT_GE(v, t.at(i, j + 1)) << i << " " << j;  // along a row (back)
            }
            if (i + 1 < n) {
                ASSERT_GE(v, t.at(i + 1, j)) << i << " " << j;  // along a column (front)
            }
        }
    // Strict in double, away from float resolution.
    EXPECT_GT(t.at(0, 10), t.at(0, 11));
    EXPECT_GT(t.at(10, 0), t.at(11, 0));
}

TEST(PsiTableTest, GammaMappingAndSmallSizes) {
    EXPECT_EQ(PsiTable::gamma_to_x(0.0), 0.0);
    EXPECT_EQ(PsiTable::gamma_to_x(0.5), 1.0);
    EXPECT_EQ(PsiTable::gamma_to_x(0.75), 3.0);
    EXPECT_EQ(PsiTable::gamma_to_x(1.0), std::numeric_limits<double>::infinity());
    EXPECT_EQ(PsiTable::x_to_gamma(0.0), 0.0);
    EXPECT_EQ(PsiTable::x_to_gamma(3.0), 0.75);
    EXPECT_EQ(PsiTable::x_to_gamma(std::numeric_limits<double>::infinity()), 1.0);
    for (double x : {1e-8, 0.3, 7.0, 511.0}) EXPECT_NEAR(PsiTable::gamma_to_x(PsiTable::x_to_gamma(x)), x, 1e-12 * x);

    // Size 4: gamma = 0, 1/4, 1/2, 3/4 -> depth 0, 1/3, 1, 3.
    const PsiTable t4(4);
    ASSERT_EQ(t4.data().size(), 16u);
    const double depth[4] = {0.0, 1.0 / 3.0, 1.0, 3.0};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            EXPECT_EQ(t4.at(i, j), static_cast<float>(ptvk::psi(depth[i], depth[j]))) << i << " " << j;
    const PsiTable t0(0);
    EXPECT_EQ(t0.size(), 1u);
    EXPECT_EQ(t0.at(0, 0), 1.0f);
}

TEST(PsiTableTest, SampleHitsTexelCentresWithTheRightOrientation) {
    const PsiTable& t = table512();
    const double n = t.size();
    auto depth = [&](double texel) { return PsiTable::gamma_to_x(texel / n); };
    // At grid points: exactly the entry (front -> row, back -> column).
    for (std::uint32_t i : {0u, 1u, 100u, 256u, 510u, 511u})
        for (std::uint32_t j : {0u, 3u, 255u, 511u}) EXPECT_NEAR(t.sample(depth(i), depth(j)), t.at(i, j), 1e-7);
    // Halfway between texel centres: the mean of the neighbours.
    const double mid = t.sample(depth(100.5), depth(200.5));
    const double mean = 0.25 * (double(t.at(100, 200)) + t.at(100, 201) + t.at(101, 200) + t.at(101, 201));
    EXPECT_NEAR(mid, mean, 1e-7);
    // Off the grid the lookup approximates psi(front, back), not the transpose.
    for (double a : {0.0, 0.05, 0.7})
        for (double b : {2.5, 9.0, 40.0, 300.0}) {
            EXPECT_NEAR(t.sample(a, b), ptvk::psi(a, b), 1.5e-2 * ptvk::psi(a, b)) << a << " " << b;
            EXPECT_GT(std::fabs(t.sample(a, b) - ptvk::psi(b, a)), 0.01) << a << " " << b;
        }
    // Past the last row/column the sampler clamps.
    EXPECT_EQ(t.sample(1e9, 0.0), t.at(511, 0));
    EXPECT_EQ(t.sample(0.0, std::numeric_limits<double>::infinity()), t.at(0, 511));
    EXPECT_TRUE(std::isnan(t.sample(-1.0, 0.0)));
}

// The shader's lookup (PsiTable::lookup, fan_common.glsl psi_lookup): the
// table up to a + b = 40, the exact rescaling past it. Its error, asserted
// here over the whole range and used by the stress suite's error model
// (engine/stress/ErrorModel.hpp): absolute below min(2e-6 (1 + q), 4e-5)
// with q = (a + b) / 2, relative below 2e-4.
TEST(PsiTableTest, LookupIsAccurateOverTheWholeRangeIncludingTheTail) {
    const PsiTable& t = table512();
    const double sums[] = {1e-3, 0.1, 1.0, 4.0, 10.0, 20.0, 39.9, 40.1, 80.0, 511.0, 2000.0, 1e4, 1e5, 1e7};
    for (double sum : sums)
        for (int j = 0; j <= 50; ++j) {
            const double a = sum * j / 50.0, b = sum - a;
            const double want = ptvk::psi(a, b), got = t.lookup(a, b);
            const double q = 0.5 * sum;
            EXPECT_LE(std::fabs(got - want), std::min(2e-6 * (1.0 + q), 4e-5)) << a << " " << b;
            EXPECT_LE(std::fabs(got - want), 2e-4 * want) << a << " " << b;
        }
}

// Why the tail exists: with a transparent front and b >> 511 the table alone
// clamps to Psi(0, 511) = 0.055 while Psi(0, 5000) = sqrt(pi / 10000) =
// 0.0177; the tail gets it right.
TEST(PsiTableTest, TailReplacesTheClampPastTheTableEdge) {
    const PsiTable& t = table512();
    const double want = std::sqrt(M_PI / (2.0 * 5000.0));
    EXPECT_NEAR(ptvk::psi(0.0, 5000.0), want, 1e-12);
    EXPECT_NEAR(t.lookup(0.0, 5000.0), want, 2e-4 * want);
    EXPECT_GT(std::fabs(t.sample(0.0, 5000.0) - want), 0.03);  // the clamp the tail replaces
    // The rescaling factor puts the depths on a + b = 40.
    const double k = PsiTable::tail_scale(3.0, 900.0);
    EXPECT_NEAR(2.0 * k * 3.0 + k * k * (900.0 - 3.0), PsiTable::kTailDepth, 1e-9);
    EXPECT_TRUE(std::isnan(t.lookup(-1.0, 50.0)));
    EXPECT_EQ(t.lookup(0.0, std::numeric_limits<double>::infinity()), 0.0);
}

}  // namespace
