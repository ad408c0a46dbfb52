// Tests of numeric/claims/inequality_lemma5_6.* (Lemmas 5 and 6, (16)-(17)) and of the stable
// forms of lemmas/lemma5.hpp and lemma6.hpp: the forms agree with the printed ones, the claims
// hold as printed, and a wrong statement is caught with a 50-digit-rechecked witness; the
// campaigns merge over shards and threads.
#include "numeric/claims/inequality_lemma5_6.hpp"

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

TEST(Lemma5Forms, LogAndRelativeFormsAgreeWithPrinted) {
  for (const char* p1 : {"0.3", "1.7", "12.5"}) {
    for (const char* p2 : {"-0.001", "0.9", "4"}) {
      for (const char* g1 : {"1e-3", "0.5", "3"}) {
        for (const char* g2 : {"0.01", "2"}) {
          const mp50 a(p1), b(p2), x(g1), y(g2);
          const mp50 lhs = lm::lemma5_lhs(a, b, x, y), rhs = lm::lemma5_rhs(a, b, x, y);
          const mp50 la = log(abs(a)), lb = log(abs(b));
          EXPECT_LT(abs(lm::lemma5_log_lhs(la, lb, x, y) - log(lhs)), mp50(1e-45));
          EXPECT_LT(abs(lm::lemma5_log_rhs(la, lb, x, y) - log(rhs)), mp50(1e-45));
          EXPECT_LT(abs(lm::lemma5_relative_gap(a, b, x, y) - (1 - lhs / rhs)), mp50(1e-45));
          // Swapped weights, against the printed right side with the exponents' roles swapped.
          const mp50 swapped = lm::lemma5_rhs(a, b, y, x);
          EXPECT_LT(abs(lm::lemma5_relative_gap_weighted(a, b, x, y, y / (x + y), x / (x + y)) -
                        (1 - lhs / swapped)),
                    mp50(1e-45));
        }
      }
    }
  }
}

TEST(Lemma5Forms, EqualityCaseIsExactAndExtremesStayFinite) {
  EXPECT_EQ(lm::lemma5_relative_gap(3.25, -3.25, 1e-6, 1e3), 0.0);
  EXPECT_EQ(lm::lemma5_relative_gap(mp50("1e-300"), mp50("-1e-300"), mp50(7), mp50("1e-6")), 0);
  EXPECT_EQ(lm::lemma5_relative_gap(0.0, 0.0, 1.0, 2.0), 0.0);
  EXPECT_EQ(lm::lemma5_relative_gap(0.0, 5.0, 1.0, 2.0), 1.0);
  // |psi|^g overflows double here; the log form does not.
  const double g = lm::lemma5_relative_gap(1e300, 1e-300, 1e3, 1e3);
  EXPECT_DOUBLE_EQ(g, 1.0);
  const double ll = lm::lemma5_log_lhs(std::log(1e300), std::log(1e200), 1e3, 1e3);
  const double lr = lm::lemma5_log_rhs(std::log(1e300), std::log(1e200), 1e3, 1e3);
  EXPECT_TRUE(std::isfinite(ll) && std::isfinite(lr));
  EXPECT_LT(ll, lr);
  // Second order near the tie: 1 - lhs/rhs ~ w1 w2 D^2 / 2 for D = g ln(b/a) -> 0.
  const mp50 a(2), b = a * (1 + mp50("1e-12")), x(1), y(3);
  const mp50 D = (x + y) * log(b / a), w1 = x / (x + y), w2 = y / (x + y);
  EXPECT_LT(rel_err(lm::lemma5_relative_gap(a, b, x, y), w1 * w2 * D * D / 2), mp50(1e-10));
}

TEST(Lemma6Forms, UpperRelativeGapAgreesAndIsExactForEqualEntries) {
  const std::vector<mp50> chi = {mp50("0.5"), mp50("-3"), mp50(0), mp50("1e-7"), mp50("22")};
  for (const char* hs : {"1e-9", "0.3", "0.999", "1"}) {
    const mp50 h(hs);
    const std::span<const mp50> sp(chi);
    EXPECT_LT(abs(lm::lemma6_upper_relative_gap(sp, h) -
                  (1 - lm::lemma6_middle(sp, h) / lm::lemma6_right(sp, h))),
              mp50(1e-45))
        << hs;
  }
  // 64 equal doubles: their sum is exact in mp50, so the form is exactly 0 (header comment).
  const std::vector<mp50> eq(64, mp50(-0.1));
  EXPECT_EQ(lm::lemma6_upper_relative_gap(std::span<const mp50>(eq), mp50("0.37")), 0);
  const std::vector<double> zeros(5, 0.0);
  EXPECT_EQ(lm::lemma6_upper_relative_gap(std::span<const double>(zeros), 0.5), 0.0);
}

TEST(Lemma5Young, HoldsAsPrinted) {
  const ClaimResult r = check_lemma5_young(test_ctx("lemma5.young"));
  EXPECT_EQ(r.verdict, Verdict::holds) << r.witness.dump();
  EXPECT_EQ(r.samples, kTestSamples);
  EXPECT_GT(r.rechecks, 0u);  // the equality cases are always rechecked
  EXPECT_EQ(r.worst["young"]["relative_margin"].get<double>(), 0.0);  // equality is reached
  expect_all_resolved(r);
}

TEST(Lemma5Young, SwappedWeightsAreCaught) {
  YoungOptions o;
  o.swap_weights = true;
  const ClaimResult r = check_lemma5_young(test_ctx("lemma5.young"), o);
  expect_confirmed_witness(r);
  const auto& p = r.witness["point"];
  // The witness violates the swapped inequality at 50 digits, recomputed here from the printed
  // sides (not the log form the checker used).
  const mp50 a(p["psi1"].get<double>()), b(p["psi2"].get<double>());
  const mp50 x(p["gamma1"].get<double>()), y(p["gamma2"].get<double>());
  const mp50 g = x + y;
  const mp50 la = log(abs(a)), lb = log(abs(b));
  const mp50 log_swapped_rhs = lm::lemma5_log_rhs(la, lb, y, x);
  EXPECT_GT(lm::lemma5_log_lhs(la, lb, x, y), log_swapped_rhs) << p.dump() << g;
}

TEST(Lemma6PowerSum, HoldsAsPrinted) {
  for (bool upper : {false, true}) {
    const RunContext c =
        test_ctx(upper ? "lemma6.power_sum_upper" : "lemma6.power_sum_lower", kPowerSumTestSamples);
    const ClaimResult r = upper ? check_lemma6_upper(c) : check_lemma6_lower(c);
    EXPECT_EQ(r.verdict, Verdict::holds) << upper << r.witness.dump();
    // The equality cases (h = 1, one nonzero entry / equal magnitudes) are recognised from the
    // inputs, not from a margin that is 0 to 50 and 200 digits (which would decide nothing):
    // counted apart, every sampled margin is resolved and > 0.
    const auto& side = r.worst[upper ? "upper" : "lower"];
    EXPECT_GT(side.value("equality_cases_not_sampled", 0), 0) << side.dump();
    EXPECT_GT(side["relative_margin"].get<double>(), 0.0);
    expect_all_resolved(r);
  }
}

TEST(Lemma6PowerSum, HAboveOneIsCaught) {
  PowerSumOptions o;
  o.h_max = 1.5;
  for (bool upper : {false, true}) {
    const RunContext c = test_ctx(upper ? "lemma6.power_sum_upper" : "lemma6.power_sum_lower",
                                  kPowerSumTestSamples / 4);  // nearly every point is rechecked
    const ClaimResult r = upper ? check_lemma6_upper(c, o) : check_lemma6_lower(c, o);
    expect_confirmed_witness(r);
    EXPECT_GT(r.witness["point"]["h"].get<double>(), 1.0);
  }
  EXPECT_THROW(check_lemma6_lower(test_ctx("lemma6.power_sum_lower"), PowerSumOptions{0.0}),
               std::invalid_argument);
}

TEST(Lemma56Shards, MergeToTheSingleRunWhateverTheThreads) {
  expect_shards_merge("lemma5.young", [](const RunContext& c) { return run_lemma5_young(c); });
  expect_shards_merge("lemma5.young",
                      [](const RunContext& c) { return run_lemma5_young(c, YoungOptions{true}); });
  expect_shards_merge(
      "lemma6.power_sum_lower", [](const RunContext& c) { return run_lemma6_power_sum(c, false); },
      kPowerSumTestSamples);
  expect_shards_merge(
      "lemma6.power_sum_upper",
      [](const RunContext& c) { return run_lemma6_power_sum(c, true, PowerSumOptions{1.5}); },
      kPowerSumTestSamples / 4);
}

}  // namespace
