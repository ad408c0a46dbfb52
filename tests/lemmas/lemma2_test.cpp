// Lemma 2 (10) against the table; equality with Lemma 3 at a = 2 and with the tight Lemma 4.
#include "lemmas/lemma2.hpp"

#include <gtest/gtest.h>

#include "lemmas/lemma3.hpp"
#include "lemmas/lemma4.hpp"
#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance for (10), measured against the size of its terms Tbar pi/2: 2^-44 (256 ulp).
/// (10) is Tbar (pi/2 - atan x); for large x the difference is ~1/x while atan(x) carries about
/// one ulp of pi/2, so the rounding error is proportional to the terms, not to the result.
inline constexpr double kLemma2Rel = 0x1.0p-44;

/// The tight Lemma 4 by tanh-sinh quadrature (lemmas/power_integral.hpp) in double: 2^-40
/// (~9e-13): the quadrature stops at sqrt(eps) on its error estimate, leaving about eps times
/// the condition of the integrand's evaluation (pow with exponents up to (q-p)/(q-1) ~ 2).
inline constexpr double kTightQuadratureRel = 0x1.0p-40;

/// The size of the terms (10) is a difference of: Tbar pi/2.
mp50 terms(const nlohmann::json& r) {
  return test::ref(r["Tbar"]) * boost::math::constants::pi<mp50>() / 2;
}

TEST(Lemma2Table, DoubleMatchesTable) {
  for (const auto& r : table().at("lemma2")) {
    const auto s = settling_row<double>(r);
    SCOPED_TRACE(r.at("params").dump());
    const mp50 scale = terms(r);
    EXPECT_TRUE(near_rel(lemma2_tbar(s), r["Tbar"], kLemma2Rel));
    EXPECT_TRUE(near_rel(settling_time_lemma2_split6(s), r["split6"], kLemma2Rel, &scale));
    EXPECT_TRUE(near_rel(settling_time_lemma2_split7(s), r["split7"], kLemma2Rel, &scale));
    EXPECT_TRUE(near_rel(settling_time_lemma2(s), r["bound"], kLemma2Rel, &scale));
  }
}

TEST(Lemma2Table, Mp50AgreesTo45Digits) {
  for (const auto& r : table().at("lemma2")) {
    const auto s = settling_row<mp50>(r);
    SCOPED_TRACE(r.at("params").dump());
    const mp50 scale = terms(r);
    EXPECT_TRUE(agrees_digits(lemma2_tbar(s), r["Tbar"]));
    EXPECT_TRUE(
        agrees_digits(settling_time_lemma2_split6(s), r["split6"], test::kMp50AgreeDigits, &scale));
    EXPECT_TRUE(
        agrees_digits(settling_time_lemma2_split7(s), r["split7"], test::kMp50AgreeDigits, &scale));
  }
}

TEST(Lemma2Properties, EqualsLemma3WithAEquals2) {
  for (const auto& r : table().at("lemma2")) {
    const auto s = settling_row<mp50>(r);
    const mp50 l2 = settling_time_lemma2(s), l3 = settling_time_lemma3(2, s);
    EXPECT_LT(static_cast<double>(abs(l2 - l3) / terms(r)), 1e-45) << r.at("params").dump();
  }
}

TEST(Lemma2Properties, EqualsTightLemma4WhenPPlusQIsTwo) {
  // Lemma 2 is each branch of (6)/(7) integrated down to its residual level, which is what the
  // tight Lemma 4 computes by quadrature for any p, q: compared with the table's Lemma 2 value
  // (the double arctan form cancels for large arguments, the quadrature does not).
  for (const auto& r : table().at("lemma2")) {
    SCOPED_TRACE(r.at("params").dump());
    EXPECT_TRUE(near_rel(settling_time_lemma4_tight(settling_row<double>(r)), r["bound"],
                         kTightQuadratureRel));
    EXPECT_TRUE(agrees_digits(settling_time_lemma4_tight(settling_row<mp50>(r)), r["bound"]));
  }
}

TEST(Lemma2Properties, BelowT1WhenMu3IsPositiveAndEqualAtMu3Zero) {
  for (const auto& r : table().at("lemma2")) {
    auto s = settling_row<double>(r);
    EXPECT_LT(settling_time_lemma2(s), settling_time_lemma1(s) * (1 + 1e-12));
    s.mu3 = 0;  // arctan(0): (10) becomes Tbar pi/2, which is T1 of (5) for p + q = 2
    EXPECT_NEAR(settling_time_lemma2(s) / settling_time_lemma1(s), 1.0, 1e-13);
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
