// Tests of numeric/claims/settling_lemma4.* (Lemma 4): the registered claims reach their
// verdicts (loose, misprint) on small runs, and each checker catches a wrong tight bound.
#include "numeric/claims/settling_lemma4.hpp"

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

TEST(ClaimsSettling, Lemma4PrintedVsTight) {
  const auto rec = run_one("lemma4.printed_vs_tight", 500);
  EXPECT_EQ(rec.result.verdict, Verdict::loose) << rec.result.evidence;
  EXPECT_GT(rec.result.tight["max_ratio"].get<double>(), 1.0);
  EXPECT_GE(rec.result.tight["min_ratio"].get<double>(), 1.0);
  ASSERT_EQ(rec.result.findings.size(), 1u);
  EXPECT_EQ(rec.result.findings[0].source, "Lemma 4");
}

TEST(ClaimsSettling, Lemma4WithLemma23) {
  const auto rec = run_one("lemma4.with_lemma2_3", 500);
  EXPECT_EQ(rec.result.verdict, Verdict::misprint) << rec.result.evidence;
  EXPECT_TRUE(rec.result.tight["tight_equals_lemma2_3"].get<bool>());
}

TEST(ClaimsSettling, Lemma4PrintedVsTightCatchesTightAbovePrinted) {
  // A "tight" bound 2 T1 lies above printed (14): loose must turn into fails. Every sample is
  // then a violation rechecked at 50 digits (quadrature), hence the small count.
  const Formula above{
      [](const Params& s) { return 2 * ppfxt::lemmas::settling_time_lemma1(s); },
      [](const ParamsMp& m) { return mp50(2 * ppfxt::lemmas::settling_time_lemma1(m)); }};
  const ClaimResult bad = check_printed_vs_tight(ctx_samples(40, "lemma4.printed_vs_tight"), above);
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  ASSERT_TRUE(bad.witness.contains("margin_mp50")) << bad.witness.dump();
  EXPECT_LT(bad.witness["margin_mp50"].get<double>(), 0.0);  // printed - tight < 0
  EXPECT_LT(bad.witness["point"]["printed"].get<double>(),
            bad.witness["point"]["tight"].get<double>());
}

TEST(ClaimsSettling, Lemma4WithLemma23CatchesTightOffClosedForm) {
  // The tight bound 1e-6 relative off Lemma 2/3: misprint must turn into fails.
  static constexpr double kOff = 1e-6;
  const Formula off{
      [](const Params& s) { return ppfxt::lemmas::settling_time_lemma4_tight(s) * (1 + kOff); },
      [](const ParamsMp& m) {
        return mp50(ppfxt::lemmas::settling_time_lemma4_tight(m) * (1 + mp50(kOff)));
      }};
  const ClaimResult bad = check_with_lemma23(ctx_samples(300, "lemma4.with_lemma2_3"), off);
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  EXPECT_FALSE(bad.tight["tight_equals_lemma2_3"].get<bool>());
  ASSERT_TRUE(bad.witness.contains("tight_vs_lemma2_3_dev")) << bad.witness.dump();
  EXPECT_GT(bad.witness["tight_vs_lemma2_3_dev"].get<double>(), 1e-10);
  EXPECT_NE(bad.witness["tight"].get<double>(), bad.witness["closed_form"].get<double>());
}

TEST(ClaimsSettling, Lemma4ReportIsTheSameOnOneAndTwoThreads) {
  // The geometric mean of printed/tight is a floating-point sum of logarithms: its last bits
  // depend on the order of the additions, which the campaign fixes whatever the thread count
  // (with the default seed and 20000 samples, one sequential sum and two half sums give geometric
  // means 7.4343348685217752 and 7.4343348685217165).
  RunContext one = RunContext{}.for_claim("lemma4.printed_vs_tight");
  one.samples = 20'000;
  one.threads = 1;
  RunContext two = one;
  two.threads = 2;
  const ClaimResult a = check_printed_vs_tight(one), b = check_printed_vs_tight(two);
  EXPECT_EQ(a.tight, b.tight);
  EXPECT_EQ(a.worst, b.worst);
  EXPECT_EQ(a.evidence, b.evidence);
}

}  // namespace
