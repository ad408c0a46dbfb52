// Tests of numeric/claims/settling_lemma2_3.* (Lemmas 2 and 3): the registered claims reach
// their verdicts on small runs, and each checker catches a deliberately wrong formula.
#include "numeric/claims/settling_lemma2_3.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma4.hpp"
#include "lemmas/remark1.hpp"
#include "lemmas/scalar.hpp"
#include "numeric/claims/all_claims.hpp"
#include "tests/numeric/claims/settling_test_support.hpp"

namespace {

using namespace ppfxt::numeric;
using namespace ppfxt::numeric::settling;
using ppfxt::mp50;

TEST(ClaimsSettling, Lemma2Relation) {
  const auto rec = run_one("lemma2.relation", 3000);
  EXPECT_EQ(rec.result.verdict, Verdict::holds) << rec.result.evidence;
}

TEST(ClaimsSettling, IaClosedForm) {
  const auto rec = run_one("lemma3.ia_closed_form", 60);
  EXPECT_EQ(rec.result.verdict, Verdict::holds) << rec.result.evidence;
  const auto full = run_one("lemma3.full_integral", 1);
  EXPECT_EQ(full.result.verdict, Verdict::holds) << full.result.evidence;
}

TEST(ClaimsSettling, Lemma2RelationCatchesBoundAboveT1) {
  // 1.5 x (10): above T1 wherever R6 is small (then (10) -> T1).
  const Formula scaled{
      [](const Params& s) { return 1.5 * ppfxt::lemmas::settling_time_lemma2(s); },
      [](const ParamsMp& m) { return mp50(mp50(1.5) * ppfxt::lemmas::settling_time_lemma2(m)); }};
  const ClaimResult bad = check_lemma2_relation(ctx_samples(3000, "lemma2.relation"), scaled);
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  ASSERT_TRUE(bad.witness.contains("margin_mp50")) << bad.witness.dump();
  EXPECT_LT(bad.witness["margin_mp50"].get<double>(), 0.0);  // T1 - bound < 0 at 50 digits
  EXPECT_GT(bad.witness["point"]["lemma2"].get<double>(), bad.witness["point"]["T1"].get<double>());
}

/// I_a of (13) with 1/a instead of 2/a on the atan sum.
template <class T>
T ia_half_atan(int a, const T& x) {
  using std::atan, std::cos, std::log, std::sin;
  const T A(a);
  T sum_atan(0), sum_log(0);
  for (int k = 1; k <= a / 2; ++k) {
    const T phi = ppfxt::lemmas::pi<T>() * T(2 * k - 1) / A;
    const T s = sin(phi), c = cos(phi);
    sum_atan += s * atan((x - c) / s);
    sum_log += c * log(x * x - T(2) * x * c + T(1));
  }
  return T(a % 2) / A * log(x + T(1)) + T(1) / A * sum_atan - sum_log / A;
}

TEST(ClaimsSettling, IaCatchesWrongAtanCoefficient) {
  const IaFormula wrong{[](int a, double x) { return ia_half_atan(a, x); },
                        [](int a, const mp50& x) { return ia_half_atan(a, x); }};
  const ClaimResult bad = check_ia_closed_form(ctx_samples(60, "lemma3.ia_closed_form"), wrong);
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  EXPECT_GT(bad.worst["max_deviation_mp50_rel_full"].get<double>(), 1e-3);
  ASSERT_TRUE(bad.witness.contains("x")) << bad.witness.dump();
  EXPECT_GT(bad.witness["x"].get<double>(), 0.0);
  const ClaimResult full = check_full_integral(ctx_samples(1, "lemma3.full_integral"), wrong);
  EXPECT_EQ(full.verdict, Verdict::fails) << full.evidence;
  ASSERT_TRUE(full.witness.contains("lhs")) << full.witness.dump();
  EXPECT_GT(std::abs(full.witness["lhs"].get<double>() - full.witness["rhs"].get<double>()),
            1e-3 * full.witness["rhs"].get<double>());
}

}  // namespace
