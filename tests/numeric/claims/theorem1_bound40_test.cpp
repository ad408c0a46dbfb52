// Tests of numeric/claims/theorem1_bound40.hpp: (40) from the corrected (39) holds at sampled
// gains and states with Lemma 6's reverse constant for h' > 1, and fails with the constant 1 of
// (17) as stated (at equal chi_j, where the power-mean step is tight).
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

}  // namespace
}  // namespace ppfxt::numeric::theorem1
