// head(X) and tail(R) of lemmas/power_integral.hpp against mpmath.quad (table), then
// head + tail = the closed form (9), and continuity of tail across its crossover switch.
#include "lemmas/power_integral.hpp"

#include <gtest/gtest.h>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance of the tanh-sinh integrals: 2^-40 (~9e-13). The quadrature stops at
/// sqrt(eps) on its error estimate (the error left is a few eps), and the prefactor
/// X^(1-p)/(1-p) or R^(1-q)/(q-1) multiplies the rounding of X, R by up to |1-q| = 39 here.
inline constexpr double kQuadratureRel = 0x1.0p-40;

TEST(PowerIntegralTable, HeadAndTailMatchQuadrature) {
  for (const auto& r : table().at("power_integral")) {
    SCOPED_TRACE(r.at("params").dump());
    auto get = [&](const char* k) { return param<double>(r, k); };
    auto getm = [&](const char* k) { return param<mp50>(r, k); };
    EXPECT_TRUE(near_rel(power_integral_head(get("c1"), get("c2"), get("p"), get("q"), get("X")),
                         r["head"], kQuadratureRel));
    EXPECT_TRUE(near_rel(power_integral_tail(get("c1"), get("c2"), get("p"), get("q"), get("R")),
                         r["tail"], kQuadratureRel));
    EXPECT_TRUE(agrees_digits(
        power_integral_head(getm("c1"), getm("c2"), getm("p"), getm("q"), getm("X")), r["head"]));
    EXPECT_TRUE(agrees_digits(
        power_integral_tail(getm("c1"), getm("c2"), getm("p"), getm("q"), getm("R")), r["tail"]));
  }
}

TEST(PowerIntegralProperties, HeadPlusTailIsTheFullIntegral) {
  const mp50 c1(2), c2(3), p = mp50(3) / 5, q = mp50(5) / 3;
  for (const char* xs : {"1e-30", "0.01", "0.7", "1", "5", "1e20"}) {
    const mp50 x(xs);
    const mp50 sum = power_integral_head(c1, c2, p, q, x) + power_integral_tail(c1, c2, p, q, x);
    const mp50 full = full_integral_reflection(c1, c2, p, q);
    EXPECT_LT(static_cast<double>(abs(sum - full) / full), 1e-45) << xs;
  }
}

TEST(PowerIntegralProperties, EdgeValues) {
  EXPECT_EQ(power_integral_head(2.0, 3.0, 0.6, 5.0 / 3.0, 0.0), 0.0);
  const double full = full_integral_reflection(2.0, 3.0, 0.6, 5.0 / 3.0);
  EXPECT_NEAR(power_integral_tail(2.0, 3.0, 0.6, 5.0 / 3.0, 0.0) / full, 1.0, 1e-15);
  // Underflowed residual levels (R6 for p -> 0) and huge ones stay finite.
  EXPECT_TRUE(std::isfinite(power_integral_tail(1.0, 1.0, 0.001, 1.001, 1e-300)));
  EXPECT_GT(power_integral_tail(1.0, 1.0, 0.5, 3.0, 1e100), 0.0);
}

TEST(PowerIntegralProperties, TailIsContinuousAcrossTheCrossover) {
  const double c1 = 2, c2 = 3, p = 0.6, q = 5.0 / 3.0;
  const double vs = std::pow(c1 / c2, 1 / (q - p));
  const double below = power_integral_tail(c1, c2, p, q, std::nextafter(vs, 0.0));
  const double above = power_integral_tail(c1, c2, p, q, std::nextafter(vs, 2 * vs));
  EXPECT_NEAR(below / above, 1.0, kQuadratureRel);
}

/// The log-space J at 50 digits against its closed form: a few 50-digit roundings.
inline constexpr double kLogJRel = 1e-40;

TEST(PowerIntegralLogJ, ClosedFormForLOneHalfJustAboveZero) {
  // l = m = 1/2: J(1/2, S) = int_0^{e^S} u^{-1/2} / (1 + u) du = 2 atan(e^{S/2}). For S = 1e-15
  // the S > 0 branch integrates u^m/(1+u) over [e^-S, 1], an interval 1e-15 long (the
  // quadrature's error estimate must be taken on [0, 1]: on the short interval it did not
  // converge and `settle` refused, e.g. Lemma 4 at p = 1 - 1e-8, q = 1e25).
  const mp50 half("0.5");
  for (const char* S_text : {"1e-15", "1e-40", "1e-3", "2"}) {
    SCOPED_TRACE(S_text);
    const mp50 S(S_text);
    const mp50 expected = log(2 * atan(exp(S / 2)));
    EXPECT_LE(abs(power_integral_log_J(half, half, S) - expected), kLogJRel);
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
