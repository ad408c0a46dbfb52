// numeric/claims/funnel_order: the Arb certificate of K_l < K_u on a box proves a box inside the
// sufficient condition and never certifies a box that holds a crossing funnel (it fails with a
// witness there), and its statement is the box searched, with balls of the exact decimals; the
// paper-condition check is unstated on crossing funnels and holds on ordered ones;
// the monotonicity certificate proves the printed shapes and refutes a rising one.
#include "numeric/claims/funnel_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <string>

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

DecimalRange range(const char* lo, const char* hi) { return {{lo}, {hi}}; }

TEST(FunnelOrder, OrderedBoxIsCertified) {
  const auto p = sim2();
  const FunnelBox box{
      funnel_fixed(p),
      range("-0.2544", "-0.2343"),
      {range("0.5", "0.9"), range("0.9", "0.95"), range("1", "2"), range("1", "1.05")}};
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
    const FunnelBox box{
        funnel_fixed(p),
        range("-0.2454", "-0.2433"),
        {range("1.9", "2.1"), range("1", "1.01"), range("1", "1.01"), range("1", "1.01")}};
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

/// The number a statement or certificate gives for an end: a JSON number or a decimal text.
double end_value(const nlohmann::json& j) {
  return j.is_string() ? std::stod(j.get<std::string>()) : j.get<double>();
}

TEST(FunnelOrder, TheCertifiedStatementStatesTheBoxTheSearchUsed) {
  // Every "name in [lo, hi]" of the registered statement is the range of the certificate's
  // domain, which the search read: no statement can name another box.
  Registry reg;
  register_funnel_order_claims(reg);
  int checked = 0;
  for (const auto& spec : reg.specs()) {
    if (spec.id.find(".certified") == std::string::npos) continue;
    SCOPED_TRACE(spec.id);
    const ClaimRecord rec = Registry::run_one(spec, {});
    const nlohmann::json& domain = rec.result.certificate.at("domain");
    const std::regex in_range(R"(\b(a_l|b_l|a_u|b_u) in \[([^,\]]+), ([^\]]+)\])");
    int names = 0;
    for (std::sregex_iterator it(spec.statement.begin(), spec.statement.end(), in_range), end;
         it != end; ++it, ++names) {
      const std::string name = (*it)[1];
      EXPECT_EQ(std::stod((*it)[2]), end_value(domain.at(name)[0])) << name;
      EXPECT_EQ(std::stod((*it)[3]), end_value(domain.at(name)[1])) << name;
    }
    EXPECT_EQ(names, 4) << spec.statement;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
  // And the statement is the text of the box the claim's search reads.
  for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
    const FunnelBox box = certified_box(v, sim2());
    EXPECT_EQ(shape_box_text(box.shape), shape_box_text(certified_shape_box(v)));
  }
}

TEST(FunnelOrder, TheBallsHoldTheExactDecimalsNotTheirDoubles) {
  const FunnelBox box = certified_box(PfVariant::sech, sim2());
  EXPECT_EQ(box.base.Ts.text, "1.2");
  EXPECT_EQ(box.base.delta_l.text, "0.05");
  EXPECT_EQ(box.base.einf_l.text, "0.01");
  BallPrecision precision(64);
  const lemmas::PfParams<Ball> P = funnel_box_balls(box);
  EXPECT_TRUE(P.Ts.contains(Ball::ratio(12, 10)));  // 6/5 itself ...
  EXPECT_FALSE(P.Ts.contains(1.2));                 // ... not the double 1.1999999999999999556
  EXPECT_TRUE(P.delta_l.contains(Ball::ratio(1, 20)));
  EXPECT_FALSE(P.delta_l.contains(0.05));
  EXPECT_TRUE(P.einf_u.contains(Ball::ratio(1, 100)));
  EXPECT_FALSE(P.einf_u.contains(0.01));
  // The ranges enclose their decimal ends: 0.95 (the double 0.95 is below it).
  EXPECT_TRUE(P.b_l.contains(Ball::ratio(95, 100)));
  // e1(0) within 0.02 of Sim II's, the range's decimals outward.
  const Ball e0(sim2().e0);
  EXPECT_TRUE(P.e0.contains(e0 - Ball::ratio(2, 100)));
  EXPECT_TRUE(P.e0.contains(e0 + Ball::ratio(2, 100)));
  // A double that is no short decimal stands for itself, every digit.
  EXPECT_GT(decimal_of(0.1 + 0.2).text.size(), 20u);
  EXPECT_TRUE(Ball::from_string(decimal_of(0.1 + 0.2).text).contains(0.1 + 0.2));
  EXPECT_EQ(std::stod(decimal_of(0.1 + 0.2).text), 0.1 + 0.2);
  EXPECT_EQ(decimal_of(1e-5).text, "1e-05");
}

TEST(FunnelOrder, PaperConditionIsUnstatedOnCrossing) {
  auto cross = sim2();
  cross.a_l = 2;
  const ClaimResult bad = check_paper_funnel_condition({{PfVariant::sech, cross}});
  // a, b "need to be designed": the paper never says any a, b > 0 works, so a crossing shows an
  // unstated condition, not a false statement.
  EXPECT_EQ(bad.verdict, Verdict::unstated) << bad.evidence;
  ASSERT_EQ(bad.findings.size(), 1u);
  EXPECT_EQ(bad.findings[0].source, "(23)-(28)");
  EXPECT_NE(bad.findings[0].what.find("unstated"), std::string::npos);
  EXPECT_NEAR(bad.witness[0]["t"].get<double>(), 0.41361143249541769, 1e-10);
  EXPECT_LT(bad.witness[0]["gap_ball"][1].get<double>(), 0);
  // The printed witness time is the time the ball was evaluated at.
  const std::string t = bad.witness[0]["t_witness"];
  EXPECT_NE(bad.evidence.find("at t = " + t + " s"), std::string::npos) << bad.evidence;
  // The finding's amplitudes are computed from the candidate: Sim II's e1(0) = -0.2443,
  // A_u = e1(0) + 0.05 - 0.01 = -0.2043, A_l = e1(0) - 0.05 + 0.01 = -0.2843, both < 0, and the
  // sufficient condition (a_u = 1 < a_l = 2) evaluated false.
  const std::string& what = bad.findings[0].what;
  EXPECT_NE(what.find("A_u in [-0.204"), std::string::npos) << what;
  EXPECT_NE(what.find("A_l in [-0.284"), std::string::npos) << what;
  EXPECT_NE(what.find("both < 0"), std::string::npos) << what;
  EXPECT_EQ(what.find("Sim II starts with"), std::string::npos) << what;
  EXPECT_NE(bad.evidence.find("sufficient condition of lemmas/funnel_order.hpp evaluates to false"),
            std::string::npos)
      << bad.evidence;
  EXPECT_FALSE(bad.witness[0]["condition_ball"].get<bool>());
  // Positive amplitudes (e1(0) = 0.3) that cross: the sentence follows their signs.
  auto up = sim2();
  up.e0 = 0.3;
  up.a_u = 2;
  const ClaimResult pos = check_paper_funnel_condition({{PfVariant::sech, up}});
  ASSERT_EQ(pos.findings.size(), 1u) << pos.evidence;
  EXPECT_NE(pos.findings[0].what.find("A_u in [0.339999, 0.340001] (> 0)"), std::string::npos)
      << pos.findings[0].what;
  EXPECT_NE(pos.findings[0].what.find("both > 0"), std::string::npos) << pos.findings[0].what;
  EXPECT_EQ(pos.findings[0].what.find("both < 0"), std::string::npos) << pos.findings[0].what;
  // The same check on ordered funnels holds and shows no finding.
  const ClaimResult good =
      check_paper_funnel_condition({{PfVariant::sech, sim2()}, {PfVariant::coth, sim2()}});
  EXPECT_EQ(good.verdict, Verdict::holds) << good.evidence;
  EXPECT_TRUE(good.findings.empty());
}

TEST(FunnelOrder, MonotoneCatchesRisingShape) {
  for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
    const ClaimResult r =
        certify_funnel_monotone(v, {"1.2"}, range("0.5", "2"), range("0.5", "2"), kBudget);
    EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  }
  // a < 0: the argument of sech falls through 0, so the shape first rises.
  const ClaimResult r = certify_funnel_monotone(PfVariant::sech, {"1.2"}, range("-1", "-0.5"),
                                                range("1", "2"), kBudget);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_FALSE(r.witness.is_null());
}

}  // namespace
}  // namespace ppfxt::numeric
