// numeric/claims/funnel_order: the Arb certificate of K_l < K_u on a box proves a box inside the
// sufficient condition and never certifies a box that holds a crossing funnel (it fails with a
// witness there); the paper-condition check fails on crossing funnels and holds on ordered ones;
// the monotonicity certificate proves the printed shapes and refutes a rising one.
#include "numeric/claims/funnel_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lemmas/funnel_order.hpp"

namespace ppfxt::numeric {
namespace {

using lemmas::PfVariant;

lemmas::PfParams<double> sim2() {
  const double e0 = -2 * std::numbers::pi / 15 + std::numbers::pi / 18;
  return {e0, 0.05, 0.05, 0.01, 0.01, 1.2, 1, 1, 1, 1};
}

/// A small budget: the boxes below are decided in far fewer.
constexpr CertifyBudget kBudget{100'000, 0};

TEST(FunnelOrder, OrderedBoxIsCertified) {
  const auto p = sim2();
  const FunnelBox box{p, {p.e0 - 0.01, p.e0 + 0.01}, {0.5, 0.9}, {0.9, 0.95}, {1, 2}, {1, 1.05}};
  const ClaimResult r = certify_funnel_order(PfVariant::sech, box, kBudget);
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  EXPECT_TRUE(r.worst["box_satisfies_funnel_order_condition"].get<bool>());
  EXPECT_GT(r.worst["min_gap_Ku_minus_Kl"][0].get<double>(), 0);
}

TEST(FunnelOrder, CrossingBoxIsNeverCertified) {
  // a_l in [1.9, 2.1] against a_u = 1: every funnel of the box crosses near t = 0.41-0.62 s.
  const auto p = sim2();
  for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
    SCOPED_TRACE(std::string(lemmas::pf_name(v)));
    const FunnelBox box{p, {p.e0 - 1e-3, p.e0 + 1e-3}, {1.9, 2.1}, {1, 1.01}, {1, 1.01}, {1, 1.01}};
    const ClaimResult r = certify_funnel_order(v, box, kBudget);
    EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
    ASSERT_FALSE(r.witness.is_null());
    const double t = r.witness["point"]["t"];
    const double a_l = r.witness["point"]["a_l"];
    auto q = p;
    q.a_l = a_l;
    EXPECT_LT(lemmas::funnel_gap(v, t, q), 0);  // the witness crosses in double too
    EXPECT_FALSE(r.worst["box_satisfies_funnel_order_condition"].get<bool>());
  }
}

TEST(FunnelOrder, PaperConditionFailsOnCrossing) {
  auto cross = sim2();
  cross.a_l = 2;
  const ClaimResult bad = check_paper_funnel_condition({{PfVariant::sech, cross}});
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  ASSERT_EQ(bad.findings.size(), 1u);
  EXPECT_EQ(bad.findings[0].source, "(23)-(28)");
  EXPECT_NEAR(bad.witness[0]["t"].get<double>(), 0.41361143249541769, 1e-10);
  EXPECT_LT(bad.witness[0]["gap_ball"][1].get<double>(), 0);
  // The same check on ordered funnels holds and shows no finding.
  const ClaimResult good =
      check_paper_funnel_condition({{PfVariant::sech, sim2()}, {PfVariant::coth, sim2()}});
  EXPECT_EQ(good.verdict, Verdict::holds) << good.evidence;
  EXPECT_TRUE(good.findings.empty());
}

TEST(FunnelOrder, MonotoneCatchesRisingShape) {
  for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
    const ClaimResult r = certify_funnel_monotone(v, 1.2, {0.5, 2}, {0.5, 2}, kBudget);
    EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  }
  // a < 0: the argument of sech falls through 0, so the shape first rises.
  const ClaimResult r = certify_funnel_monotone(PfVariant::sech, 1.2, {-1, -0.5}, {1, 2}, kBudget);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_FALSE(r.witness.is_null());
}

}  // namespace
}  // namespace ppfxt::numeric
