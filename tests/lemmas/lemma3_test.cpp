// Lemma 3 (11)-(13): I_a against the table for a = 2..16 and x in [0, 1e6], the full integral,
// T3/T4; then I_a' = 1/(1+x^a) by finite differences in mp50, and the bound against the tight
// Lemma 4 (both are the branches of (6)/(7) integrated down to their residual levels).
#include "lemmas/lemma3.hpp"

#include <gtest/gtest.h>

#include "lemmas/lemma4.hpp"
#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance of I_a(x), relative to the size of its terms: 2^-46 (64 ulp). (13) sums up
/// to 8 atan and 8 log terms of size up to ln(x^2) ~ 28 (x = 1e6) that cancel to O(1), so its
/// error is a few ulps of the largest term, and `ia_terms` is that size.
inline constexpr double kIaRel = 0x1.0p-46;
/// double tolerance of T3/T4, relative to the size of their terms (the bracket of (11) is a
/// difference pi/(a sin(pi/a)) - I_a(x) + I_a(0) that cancels when x is large): 2^-44.
inline constexpr double kLemma3Rel = 0x1.0p-44;

/// The size of the terms of (13) at x: sum of the absolute values of every summand, and at least
/// 1: the angles phi_k are O(1), so the rounding of cos(phi_k), sin(phi_k) enters I_a as an
/// absolute error of a few eps even where the summands vanish (I_a(0) = 0 for even a; at a = 2
/// the double cos(pi/2) = 6e-17 shifts atan(x - cos(pi/2)) by 6e-17 absolutely).
template <class T>
T ia_terms(int a, const T& x) {
  T sum = T(1) + T(a % 2) / T(a) * log(x + T(1));
  for (int k = 1; k <= a / 2; ++k) {
    const T phi = pi<T>() * T(2 * k - 1) / T(a);
    sum += T(2) / T(a) * abs(sin(phi) * atan((x - cos(phi)) / sin(phi)));
    sum += abs(cos(phi) * log(x * x - T(2) * x * cos(phi) + T(1))) / T(a);
  }
  return sum;
}

TEST(Lemma3Table, IaMatchesTableForAFrom2To16) {
  int checked = 0;
  for (const auto& row : table().at("lemma3_Ia")) {
    const int a = row["a"].get<int>();
    EXPECT_TRUE(near_rel(lemma3_full_integral<double>(a), row["full_integral"], kIaRel));
    EXPECT_TRUE(agrees_digits(lemma3_full_integral<mp50>(a), row["full_integral"]));
    const mp50 scale0 = ia_terms(a, mp50(0));
    EXPECT_TRUE(agrees_digits(lemma3_Ia(a, mp50(0)), row["Ia0"], test::kMp50AgreeDigits, &scale0));
    for (const auto& [xs, v] : row["x"].items()) {
      SCOPED_TRACE("a=" + std::to_string(a) + " x=" + xs);
      const double x = std::stod(xs);
      const mp50 scale = ia_terms(a, mp50(x));
      EXPECT_TRUE(near_rel(lemma3_Ia(a, x), v["Ia"], kIaRel, &scale));
      EXPECT_TRUE(agrees_digits(lemma3_Ia(a, mp50(x)), v["Ia"], test::kMp50AgreeDigits, &scale));
      // I_a(x) - I_a(0) is the integral of 1/(1+s^a) over [0, x] (tabulated by quadrature).
      const mp50 definite = lemma3_Ia(a, mp50(x)) - lemma3_Ia(a, mp50(0));
      EXPECT_TRUE(agrees_digits(definite, v["integral_0_x"], test::kMp50AgreeDigits, &scale));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 15 * 8);
}

TEST(Lemma3Table, T3T4MatchTable) {
  for (const auto& r : table().at("lemma3")) {
    const int a = r["a"].get<int>();
    SCOPED_TRACE("a=" + std::to_string(a) + " " + r.at("params").dump());
    const auto sd = settling_row<double>(r);
    const auto sm = settling_row<mp50>(r);
    const mp50 s3 = test::ref(r["T3_terms"]), s4 = test::ref(r["T4_terms"]);
    EXPECT_TRUE(near_rel(lemma3_x3(a, sd), r["x3"], kLemma3Rel));
    EXPECT_TRUE(near_rel(lemma3_x4(a, sd), r["x4"], kLemma3Rel));
    EXPECT_TRUE(near_rel(settling_time_lemma3_T3(a, sd), r["T3"], kLemma3Rel, &s3));
    EXPECT_TRUE(near_rel(settling_time_lemma3_T4(a, sd), r["T4"], kLemma3Rel, &s4));
    EXPECT_TRUE(
        agrees_digits(settling_time_lemma3_T3(a, sm), r["T3"], test::kMp50AgreeDigits, &s3));
    EXPECT_TRUE(
        agrees_digits(settling_time_lemma3_T4(a, sm), r["T4"], test::kMp50AgreeDigits, &s4));
  }
}

TEST(Lemma3Properties, DerivativeOfIaIsTheIntegrandInMp50) {
  // Central difference with step h: error h^2 |I_a'''|/6 + eps * terms / h (absolute; the terms
  // of (13) are up to ~30). h = 1e-15 in mp50 (eps 1e-50) gives ~1e-30 + 3e-34: kDerivAbs = 1e-28
  // is a margin of two digits. Points where 1/(1+x^a) < kDerivFloor are skipped (there the check
  // would only say that the difference is near 0).
  constexpr double kDerivAbs = 1e-28, kDerivFloor = 1e-12;
  const mp50 h("1e-15");
  for (int a = 2; a <= 16; ++a) {
    for (const char* xs : {"0.001", "0.3", "1", "2.5", "10", "1000"}) {
      const mp50 x(xs);
      const mp50 d = (lemma3_Ia(a, x + h) - lemma3_Ia(a, x - h)) / (2 * h);
      const mp50 want = 1 / (1 + pow(x, a));
      if (want < kDerivFloor) continue;
      EXPECT_LT(static_cast<double>(abs(d - want)), kDerivAbs) << "a=" << a << " x=" << xs;
    }
  }
}

TEST(Lemma3Properties, IaApproachesTheFullIntegral) {
  for (int a = 2; a <= 16; ++a) {
    const mp50 x("1e12");
    const mp50 rest = lemma3_full_integral<mp50>(a) - (lemma3_Ia(a, x) - lemma3_Ia(a, mp50(0)));
    // int_x^inf ds/(1+s^a) ~ x^(1-a)/(a-1)
    const mp50 want = pow(x, 1 - a) / (a - 1);
    EXPECT_LT(static_cast<double>(abs(rest - want)), 1e-24 + static_cast<double>(want) * 1e-6)
        << "a=" << a;
  }
}

TEST(Lemma3Properties, EqualsTightLemma4) {
  for (const auto& r : table().at("lemma3")) {
    const int a = r["a"].get<int>();
    const auto s = settling_row<double>(r);
    EXPECT_NEAR(settling_time_lemma3(a, s) / settling_time_lemma4_tight(s), 1.0, 1e-11)
        << "a=" << a;
  }
}

TEST(Lemma3Properties, RejectsAOutsideTheLemma) {
  EXPECT_THROW(lemma3_Ia(1, 0.5), std::invalid_argument);
  try {
    lemma3_full_integral<double>(0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a must be an integer >= 2"), std::string::npos);
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
