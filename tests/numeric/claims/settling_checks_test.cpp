// Tests of numeric/claims/settling_checks.*: the check of a bound against T_exact catches half
// of T1 with a 50-digit-rechecked witness, and the same seed gives the same worst case whatever
// the thread count.
#include "numeric/claims/settling_checks.hpp"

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

Params benign_sample(SampleStream& rng) {
  return {rng.uniform(0.1, 0.9),    1 + rng.log_uniform(0.05, 20), rng.log_uniform(0.1, 10),
          rng.log_uniform(0.1, 10), rng.log_uniform(0.1, 10),      rng.uniform(0.1, 0.9)};
}
ParamsMp lift(const Params& s) { return ppfxt::lemmas::convert<mp50>(s); }

Bound scaled_t1(double k) {
  return {[k](const Params& s) { return k * ppfxt::lemmas::settling_time_lemma1(s); },
          [k](const ParamsMp& m) { return mp50(k) * ppfxt::lemmas::settling_time_lemma1(m); },
          [](const Params& s) { return ppfxt::lemmas::settling_time_lemma1(s); }};
}

TEST(ClaimsSettling, BoundVsTruthCatchesHalfT1) {
  const auto ctx = ctx_with(2);
  const auto good =
      check_bound_vs_truth(ctx.for_claim("test.t1"), 300, benign_sample, scaled_t1(1.0), lift);
  EXPECT_EQ(good.violations(), 0u);
  EXPECT_GT(good.worst_relative_margin(), 0.0);
  const auto bad =
      check_bound_vs_truth(ctx.for_claim("test.t1"), 300, benign_sample, scaled_t1(0.5), lift);
  EXPECT_GT(bad.violations(), 0u);
  const ClaimResult r = result_from_tally(bad, "half T1");
  EXPECT_EQ(r.verdict, Verdict::fails);
  ASSERT_TRUE(r.witness.contains("margin_mp50"));
  EXPECT_LT(r.witness["margin_mp50"].get<double>(), 0.0);
  EXPECT_GT(bad.rechecks(), 0u);
}

TEST(ClaimsSettling, UnresolvedNearMissesMakeTheClaimUndecidedNeverHoldsOrFails) {
  MarginTally t(Strictness::strict);
  t.add(
      0.5, 1.0, [] { return mp50(0.5); }, [] { return nlohmann::json::object(); }, 0);
  EXPECT_EQ(result_from_tally(t, "").verdict, Verdict::holds);
  t.add(
      0.0, 1.0, [] { return Rechecked::unresolved(); }, [] { return nlohmann::json::object(); }, 1);
  const ClaimResult r = result_from_tally(t, "");
  EXPECT_EQ(r.verdict, Verdict::undecided);
  EXPECT_TRUE(r.witness.is_null());
  t.add(
      -1.0, 1.0, [] { return mp50(-1); }, [] { return nlohmann::json::object(); }, 2);
  EXPECT_EQ(result_from_tally(t, "").verdict, Verdict::fails);
}

TEST(ClaimsSettling, SameSeedSameWorstCase) {
  const auto a = check_bound_vs_truth(ctx_with(2).for_claim("test.seed"), 200, benign_sample,
                                      scaled_t1(1.0), lift);
  const auto b = check_bound_vs_truth(ctx_with(1).for_claim("test.seed"), 200, benign_sample,
                                      scaled_t1(1.0), lift);
  EXPECT_EQ(a.worst(), b.worst());
  auto other = ctx_with(2);
  other.seed = 4243;
  const auto c =
      check_bound_vs_truth(other.for_claim("test.seed"), 200, benign_sample, scaled_t1(1.0), lift);
  EXPECT_NE(a.worst(), c.worst());
}

}  // namespace
