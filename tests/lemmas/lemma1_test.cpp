// Lemma 1 (4), (5) and Remark 2 (9) against the 55-digit table, then properties.
#include "lemmas/lemma1.hpp"

#include <gtest/gtest.h>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance for T1, (9) and R6/R7: 2^-44 (~5.7e-14, 256 ulp). The formulas chain two
/// Gamma calls (std::tgamma, a few ulp), a pow whose exponent l times ln(c1/c2) (up to ~20 in the
/// table) multiplies the base's rounding, and a few divisions; the condition numbers that grow
/// past that are handled separately (residual_rel, reflection_rel).
inline constexpr double kLemma1Rel = 0x1.0p-44;
/// R6 = (mu3/((1-tau) mu1))^(1/p): the relative error of the base is multiplied by 1/p; the table
/// has p = 1e-3, so allow 1/p times kLemma1Rel there.
double residual_rel(double p) { return kLemma1Rel * std::max(1.0, 1.0 / p); }
/// The reflection form (9) divides by sin(l pi): near l = 1 the rounding of l pi (absolute
/// ~eps) is relative eps/(1-l) in the sine, so its condition number is 1/(1-l).
double reflection_rel(double l) { return kLemma1Rel * std::max(1.0, 1.0 / (1.0 - l)); }

/// A reference below the smallest normal double underflows in double: the formula must then
/// return 0 or a subnormal (R6 = 2.9e-1699 at p = 1e-3 in the table), which is what we check.
::testing::AssertionResult near_rel_or_underflow(double got, const nlohmann::json& want,
                                                 double rel) {
  if (abs(test::ref(want)) < mp50(std::numeric_limits<double>::min())) {
    if (got >= 0 && got < std::numeric_limits<double>::min()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << got << " should underflow like " << want;
  }
  return near_rel(got, want, rel);
}

TEST(Lemma1Table, DoubleMatchesTable) {
  for (const auto& r : table().at("lemma1")) {
    const auto s = settling_row<double>(r);
    SCOPED_TRACE(r.at("params").dump());
    EXPECT_TRUE(near_rel(reflection_l(s.p, s.q), r["l"], kLemma1Rel));
    EXPECT_TRUE(near_rel(settling_time_lemma1_split7(s), r["T1_split7"], kLemma1Rel));
    EXPECT_TRUE(near_rel(settling_time_lemma1_split6(s), r["T1_split6"], kLemma1Rel));
    EXPECT_TRUE(near_rel(settling_time_lemma1(s), r["T1"], kLemma1Rel));
    EXPECT_TRUE(near_rel(settling_time_lemma1_reflection(s), r["T1_reflection"],
                         reflection_rel(reflection_l(s.p, s.q))));
    EXPECT_TRUE(near_rel_or_underflow(residual_level_split6(s), r["R6"], residual_rel(s.p)));
    EXPECT_TRUE(near_rel_or_underflow(residual_level_split7(s), r["R7"], residual_rel(s.q)));
    EXPECT_TRUE(
        near_rel_or_underflow(residual_bound_lemma1(s), r["residual_bound"], residual_rel(s.p)));
  }
}

TEST(Lemma1Table, Mp50AgreesTo45Digits) {
  for (const auto& r : table().at("lemma1")) {
    const auto s = settling_row<mp50>(r);
    SCOPED_TRACE(r.at("params").dump());
    EXPECT_TRUE(agrees_digits(settling_time_lemma1_split7(s), r["T1_split7"]));
    EXPECT_TRUE(agrees_digits(settling_time_lemma1_split6(s), r["T1_split6"]));
    EXPECT_TRUE(agrees_digits(settling_time_lemma1(s), r["T1"]));
    EXPECT_TRUE(agrees_digits(settling_time_lemma1_reflection(s), r["T1_reflection"]));
    EXPECT_TRUE(agrees_digits(residual_level_split6(s), r["R6"]));
    EXPECT_TRUE(agrees_digits(residual_level_split7(s), r["R7"]));
  }
}

TEST(Lemma1Properties, ReflectionFormEqualsGammaFormInMp50) {
  // Remark 2: Gamma(l) Gamma(1-l) = pi/sin(l pi), on a grid of l in (0, 1).
  for (int i = 1; i < 40; ++i) {
    const mp50 p = mp50(i) / 41, q = mp50(1) + mp50(i * i) / 7;
    const mp50 a = full_integral_gamma(mp50(2), mp50(3), p, q);
    const mp50 b = full_integral_reflection(mp50(2), mp50(3), p, q);
    EXPECT_LT(static_cast<double>(abs(a - b) / b), 1e-45) << "p=" << p << " q=" << q;
  }
}

TEST(Lemma1Properties, T1IsTheLargerEntryAndTheirRatioIsATauPower) {
  for (double q : {1.2, 5.0 / 3.0, 4.0}) {
    SettlingParams<double> s{0.6, q, 2.0, 3.0, 0.1, 0.3};
    EXPECT_EQ(settling_time_lemma1(s),
              std::max(settling_time_lemma1_split6(s), settling_time_lemma1_split7(s)));
    // Entry 2 / entry 1 = tau^(2l - 1): the split (6) entry is the larger one iff l < 1/2.
    const double l = reflection_l(s.p, s.q);
    const double ratio = settling_time_lemma1_split6(s) / settling_time_lemma1_split7(s);
    EXPECT_NEAR(ratio, std::pow(s.tau, 2 * l - 1), 1e-14);
    EXPECT_EQ(ratio > 1, l < 0.5) << "q=" << q;
  }
}

TEST(Lemma1Properties, ResidualBoundIsTheSmallerLevel) {
  SettlingParams<double> s{0.6, 5.0 / 3.0, 2.0, 3.0, 0.1, 0.5};
  EXPECT_EQ(residual_bound_lemma1(s), std::min(residual_level_split6(s), residual_level_split7(s)));
  // At V = R6 the term (1-tau) mu1 V^p equals mu3 exactly (the level where split (6) stops).
  EXPECT_NEAR((1 - s.tau) * s.mu1 * std::pow(residual_level_split6(s), s.p), s.mu3, 1e-15);
  EXPECT_NEAR((1 - s.tau) * s.mu2 * std::pow(residual_level_split7(s), s.q), s.mu3, 1e-15);
}

}  // namespace
}  // namespace ppfxt::lemmas
