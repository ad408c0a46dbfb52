// numeric/claims/inequality_campaign.*: the verdict of a sampled inequality is `fails` only on a
// confirmed counterexample, `undecided` where a near miss's sign is beyond the recheck ladder, and
// `holds` otherwise.
#include "numeric/claims/inequality_campaign.hpp"

#include <gtest/gtest.h>

namespace ppfxt::numeric::inequalities {
namespace {

template <class T>
T fixed_margin(T, double value) {
  return T(value);
}

Campaign one_point(double margin) {
  Campaign c = make_campaign({{"lower", Strictness::strict}});
  record(
      c.sides[0], 0, 1.0, [margin](auto x) { return fixed_margin(x, margin); },
      [] { return nlohmann::json::object(); }, Rounding::cancels);
  return c;
}

TEST(InequalityCampaign, VerdictFollowsTheRecheckLadder) {
  EXPECT_EQ(summarise(one_point(0.5)).verdict, Verdict::holds);
  EXPECT_EQ(summarise(one_point(1e-100)).verdict, Verdict::holds);  // 200 digits decide
  const ClaimResult beyond = summarise(one_point(1e-170));
  EXPECT_EQ(beyond.verdict, Verdict::undecided);
  EXPECT_TRUE(beyond.witness.is_null());
  EXPECT_EQ(beyond.worst["lower"]["unresolved_at_200_digits"], 1);
  EXPECT_EQ(summarise(one_point(-1e-100)).verdict, Verdict::fails);
  Campaign both = one_point(1e-170);
  both.merge(one_point(-0.5));
  EXPECT_EQ(summarise(both).verdict, Verdict::fails);
}

}  // namespace
}  // namespace ppfxt::numeric::inequalities
