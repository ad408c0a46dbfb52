// Tests of numeric/claims/inequality_lemma8.* (Lemma 8, (19)-(20)) and of the stable forms of
// lemmas/lemma8.hpp: the supremum and margins against mpmath, the verdict rule, a smaller
// constant or bound and a wrong stable form caught, far-out double alarms settled; the campaigns
// merge over shards and threads.
#include "numeric/claims/inequality_lemma8.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lemmas/lemma5.hpp"
#include "lemmas/lemma6.hpp"
#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "numeric/claims/all_claims.hpp"
#include "tests/numeric/claims/inequality_test_support.hpp"

namespace {

using ppfxt::mp50;
using namespace ppfxt::numeric;
using namespace ppfxt::numeric::inequalities;
using namespace ppfxt::numeric::inequalities::test_support;
namespace lm = ppfxt::lemmas;

TEST(KnownValues, Lemma8SupMatchesMpmath) {
  const Lemma8Sup s = lemma8_sqrt_sup();
  EXPECT_LT(rel_err(s.sup, table().at("lemma8_sup")), mp50(kSupTol)) << s.sup.str(50);
  EXPECT_LT(rel_err(s.argmax, table().at("lemma8_argmax")), mp50(kArgmaxTol)) << s.argmax.str(30);
  // Against the printed constant: below it, by less than one unit of its 4th decimal.
  EXPECT_LT(s.sup, mp50("0.2576"));
  EXPECT_GT(s.sup, mp50("0.2575"));
}

TEST(KnownValues, Lemma8AtanMarginMatchesMpmath) {
  for (int k : {1, 3, 10, 30}) {
    const mp50 v = pow(mp50(10), k);
    const mp50 want = table().at("lemma8_atan_margin_v_1e" + std::to_string(k));
    EXPECT_LT(rel_err(lm::lemma8_atan_margin(v, mp50(1)), want), mp50(1e-45)) << k;
    EXPECT_LT(rel_err(lm::lemma8_atan_margin(-v, mp50(1)), want), mp50(1e-45)) << k;
  }
  // At v = 0 the distance is the whole bound.
  EXPECT_EQ(lm::lemma8_atan_margin(0.0, 2.0), lm::lemma8_atan_bound(2.0));
}

TEST(Lemma8Forms, AtanMarginSlopeAndAsymptote) {
  for (int k = -3; k <= 20; ++k) {
    const mp200 v = pow(mp200(10), k), one(1);
    // The printed form at 200 digits still resolves the margin to 1e-100 up to v ~ 1e30.
    const mp200 printed = lm::lemma8_atan_bound(one) - lm::lemma8_atan_gap_as_printed(v, one);
    EXPECT_LT(abs(lm::lemma8_atan_margin(v, one) - printed) / printed, mp200(1e-100)) << k;
    // Slope: central difference of h.
    const mp200 dx = v * mp200("1e-40");
    const mp200 num =
        (lm::lemma8_atan_gap(mp200(v + dx), one) - lm::lemma8_atan_gap(mp200(v - dx), one)) /
        (2 * dx);
    EXPECT_LT(abs(lm::lemma8_atan_gap_slope(v, one) - num) / num, mp200(1e-30)) << k;
    EXPECT_GT(lm::lemma8_atan_gap_slope(v, one), 0);
  }
  const mp50 v("1e8"), one(1);
  EXPECT_LT(rel_err(lm::lemma8_atan_margin(v, one), lm::lemma8_atan_margin_asymptote(v, one)),
            mp50(1e-15));
}

TEST(Lemma8Sqrt, AWrongStableFormFailsTheClaim) {
  Lemma8SqrtOptions o;
  o.stable_form = [](const mp50& v, const mp50& dv) {
    return lm::lemma8_sqrt_gap(v, dv) + mp50("1e-30") * abs(v);
  };
  const ClaimResult r = check_lemma8_sqrt(test_ctx("lemma8.sqrt_bound"), o);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_EQ(r.witness["side"], "stable form vs printed form");
}

TEST(Lemma8Sqrt, HoldsAsPrinted) {
  const ClaimResult r = check_lemma8_sqrt(test_ctx("lemma8.sqrt_bound"));
  EXPECT_EQ(r.verdict, Verdict::holds) << r.witness.dump();
  EXPECT_NEAR(r.tight["sup"].get<double>(), 0.25759796240152180, 1e-16);
  expect_all_resolved(r);
}

TEST(Lemma8Sqrt, SmallerConstantIsCaught) {
  Lemma8SqrtOptions o;
  o.constant_num = 2575;
  const ClaimResult r = check_lemma8_sqrt(test_ctx("lemma8.sqrt_bound"), o);
  expect_confirmed_witness(r);
  const auto& p = r.witness["point"];
  const mp50 v(p["v"].get<double>()), dv(p["delta_v"].get<double>());
  EXPECT_GT(lm::lemma8_sqrt_gap_as_printed(v, dv), mp50("0.2575") * dv);
}

TEST(Lemma8Sqrt, VerdictRule) {
  const mp50 sup = table().at("lemma8_sup");
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 2576, 10000, false), Verdict::holds);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 2576, 10000, true), Verdict::fails);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 2575, 10000, false), Verdict::fails);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 2577, 10000, false), Verdict::loose);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 26, 100, false), Verdict::holds);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 27, 100, false), Verdict::loose);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 257598, 1000000, false), Verdict::holds);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 257597, 1000000, false), Verdict::fails);
}

TEST(Lemma8Atan, FarOutDoubleAlarmsAreSettled) {
  const ClaimResult r = check_lemma8_atan(test_ctx("lemma8.atan_bound"));
  EXPECT_EQ(r.verdict, Verdict::holds) << r.witness.dump();
  EXPECT_TRUE(r.witness.is_null());
  // The printed form in double reaches or passes the bound far out: the recheck settles it.
  EXPECT_GT(r.worst["upper"]["double_violations"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(r.worst["upper"]["confirmed_violations"].get<std::uint64_t>(), 0u);
  expect_all_resolved(r);
  // The worst upper margin is positive at 50 digits, though far below double's range.
  EXPECT_GT(mp50(r.worst["upper"]["margin_mp50_text"].get<std::string>()), 0);
  const auto& t = r.tight;
  EXPECT_TRUE(t["slope_positive_on_1e-6_to_1e30"].get<bool>());
  EXPECT_TRUE(t["h_increasing_on_1e-6_to_1e30"].get<bool>());
  EXPECT_TRUE(t["asymptote_within_alternating_series_bound"].get<bool>());
  // (ratio - 1)/t^2 -> -3/5; at v = 1e20 dv, t^2 = 1e-40 and 50-digit rounding of the ratio
  // (~1e-50) leaves ~1e-10 of it.
  EXPECT_NEAR(t["asymptote"].back()["ratio_minus_1_over_t2"].get<double>(), -0.6, 1e-9);
  // The printed form loses ~3 log10(v/dv) digits: 50 digits resolve it to v ~ 1e15 dv, 200
  // digits to v ~ 1e65 dv.
  const double up50 = t["printed_form_agrees_1e-3_at_50_digits_up_to_v_over_dv"];
  const double up200 = t["printed_form_agrees_1e-3_at_200_digits_up_to_v_over_dv"];
  EXPECT_GE(up50, 1e13);
  EXPECT_LE(up50, 1e17);
  EXPECT_GE(up200, 1e62);
  EXPECT_LE(up200, 1e68);
}

TEST(Lemma8Atan, SmallerBoundIsCaught) {
  Lemma8AtanOptions o;
  o.bound_factor = 0.999;
  const ClaimResult r = check_lemma8_atan(test_ctx("lemma8.atan_bound"), o);
  expect_confirmed_witness(r);
  EXPECT_EQ(r.witness["side"], "upper");
}

TEST(Lemma8Shards, MergeToTheSingleRunWhateverTheThreads) {
  expect_shards_merge("lemma8.sqrt_bound", [](const RunContext& c) { return run_lemma8_sqrt(c); });
  expect_shards_merge("lemma8.atan_bound", [](const RunContext& c) { return run_lemma8_atan(c); });
}

}  // namespace
