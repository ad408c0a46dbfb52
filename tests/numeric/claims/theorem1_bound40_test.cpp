// Tests of numeric/claims/theorem1_bound40.hpp: (40) from the corrected (39) holds at sampled
// gains and states with the constant 5^(1-h') that Lemma 6 gives for h' > 1 (with h = 2/(1+q) on
// chi_k^h'), and fails with the constant 1 of the left side of (17) used with h' > 1 (at equal
// chi_j, where the power-mean step is tight); no finding says Lemma 6 does not give the step.
#include "numeric/claims/theorem1_bound40.hpp"

#include <gtest/gtest.h>

namespace ppfxt::numeric::theorem1 {
namespace {

RunContext ctx_for(const char* id) {
  RunContext c;
  return c.for_claim(id);
}

TEST(Theorem1Bound40, From39FailsWithLemma6ConstantForHAbove1) {
  const auto ctx = ctx_for("theorem1.test.from39");
  EXPECT_EQ(check_40_from_39(ctx, 5000).verdict, Verdict::holds);
  // (17) misapplied for h' > 1 (constant 1 instead of 5^(1-h')): fails at equal chi_j.
  const auto bad = check_40_from_39(ctx, 5000, [](double) { return 1.0; });
  EXPECT_EQ(bad.verdict, Verdict::fails);
  EXPECT_FALSE(bad.witness.is_null());
}

TEST(Theorem1Bound40, NoFindingThatLemma6DoesNotGiveTheStep) {
  const auto r = check_40_from_39(ctx_for("theorem1.test.from39"), 3000);
  EXPECT_EQ(r.verdict, Verdict::holds) << r.evidence;
  // 5^(1-h') is (17) with h = 2/(1+q) <= 1 on chi_k^((1+q)/2): nothing the paper got wrong.
  EXPECT_TRUE(r.findings.empty());
  EXPECT_NE(r.evidence.find("(17) with h = 2/(1+q) <= 1 applied to chi_k^((1+q)/2)"),
            std::string::npos)
      << r.evidence;
  // The printed (39)'s mu1, mu2 <= 0 exactly where the unstated gain condition fails.
  EXPECT_GT(r.worst["printed_39_mu_nonpositive"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(r.worst["printed_39_mu_nonpositive_not_the_gain_condition"].get<std::uint64_t>(), 0u);
}

}  // namespace
}  // namespace ppfxt::numeric::theorem1
