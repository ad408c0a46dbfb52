// The bridge from a model file's GiNaC expressions to Arb expression trees
// (numeric/claims/model_trees.hpp): known values first (a tree's enclosure against mpmath at 40
// digits; a shipped model's funnel at t = 0 and t >= Ts, and in w = (Ts - t)/Ts up to w -> 0+),
// then the symbolic positivity evidence of eta1 (shown for (29), refused for a barrier with a
// negative term or a parameter that may be <= 0), then the broken invariants it reports.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "numeric/claims/model_trees.hpp"
#include "numeric/proof/expr_ball.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/model.hpp"

namespace ppfxt::symbolic {
namespace {

using GiNaC::ex;

// A model file in the form of models/exp_ubf29.toml, its barrier and the range of c1 given.
std::string model_text(const std::string& barrier, const std::string& c1) {
  return "name = \"t\"\n"
         "parameters = [\"e0\", \"delta_l\", \"delta_u\", \"einf_l\", \"einf_u\", \"Ts\", \"c1\", "
         "\"m\"]\n"
         "settling_time = \"Ts\"\ninitial_error = \"e0\"\n"
         "lower = \"(e0 - delta_l + einf_l) * (Ts - t)/Ts * exp(1 - Ts/(Ts - t)) - einf_l\"\n"
         "upper = \"(e0 + delta_u - einf_u) * (Ts - t)/Ts * exp(1 - Ts/(Ts - t)) + einf_u\"\n"
         "lower_settled = \"-einf_l\"\nupper_settled = \"einf_u\"\n"
         "barrier = \"" +
         barrier +
         "\"\n[values]\ne0 = \"-1/10\"\ndelta_l = \"1/20\"\ndelta_u = \"1/20\"\n"
         "einf_l = \"3/100\"\neinf_u = \"3/100\"\nTs = \"6/5\"\nc1 = " +
         c1 + "\nm = \"1/7\"\n";
}

Model model(const std::string& barrier, const std::string& c1 = "1") {
  return parse_model(model_text(barrier, c1), "test.toml");
}

TEST(ModelTrees, TreeEnclosesItsKnownValue) {
  const GiNaC::symbol t("t"), s("s_l");
  // (t^2 + 1/3) e^t - expm1(-s) + log(1 + s)/s at t = 1/2, s = 1/10; mpmath at 60 digits
  // (mp.dps = 60), printed to 55: the reference ball carries that rounding.
  const ex e = (GiNaC::pow(t, 2) + GiNaC::numeric(1, 3)) * GiNaC::exp(t) - expm1_fn(-s) +
               GiNaC::log(1 + s) / s;
  const proof::ExprTree tree = expr_tree(e, {{"t", 0}, {"s_l", 1}});
  const Ball ref =
      Ball::from_string("[2.010018454582363779603651799586143051142717684186960713 +/- 1e-54]");
  const Ball v = proof::eval_ball(tree, {Ball::ratio(1, 2), Ball::ratio(1, 10)});
  EXPECT_TRUE((v - ref).contains_zero()) << v.str(40);
  EXPECT_LT(v.radius(), 1e-14);
  // A tree of another expression does not meet that value.
  const Ball w = proof::eval_ball(expr_tree(GiNaC::exp(t), {{"t", 0}}), {Ball::ratio(1, 2)});
  EXPECT_FALSE((w - ref).contains_zero()) << w.str();
}

TEST(ModelTrees, AxiomModelOfAModelFileGivesItsFunnel) {
  const Model m = model("-c1 * s_l^(-m) + s_u^(-m)");
  const numeric::AxiomModel a = axiom_model(m);
  ASSERT_EQ(a.parameters.size(), 8u);
  EXPECT_EQ(a.settling, 5u);
  EXPECT_EQ(a.initial, 0u);
  EXPECT_EQ(a.dlower.size(), static_cast<std::size_t>(numeric::kMaxSettleOrder));
  // Variables: the parameters, then t, s_l, s_u, e1 (numeric::ModelVar).
  std::vector<Ball> vars = a.values;
  vars.push_back(Ball::ratio(0, 1));
  vars.push_back(Ball::ratio(1, 10));
  vars.push_back(Ball::ratio(1, 10));
  vars.push_back(Ball::ratio(0, 1));
  // K_l(0) = e0 - delta_l = -3/20 and K_u(0) = e0 + delta_u = -1/20 exactly.
  EXPECT_TRUE(proof::eval_ball(a.lower, vars).contains(Ball::ratio(-3, 20)));
  EXPECT_TRUE(proof::eval_ball(a.upper, vars).contains(Ball::ratio(-1, 20)));
  EXPECT_FALSE(proof::eval_ball(a.upper, vars).contains(Ball::ratio(-3, 20)));
  EXPECT_TRUE(proof::eval_ball(a.lower_settled, vars).contains(Ball::ratio(-3, 100)));
  // z1 at s_l = s_u: -c1 s^-m + s^-m = 0.
  EXPECT_TRUE(proof::eval_ball(a.barrier, vars).contains(Ball::ratio(0, 1)));
}

TEST(ModelTrees, TheFunnelInWReachesTs) {
  // lower_w is K_l at t = Ts (1 - w): at w = 1 it is K_l(0) = -3/20, at w = 1/4 it agrees with
  // K_l at t = 9/10; over the whole box w in (0, 1/1000] the extended balls enclose it around
  // the settled -3/100 (the term (e0 - delta_l + einf_l) w e^(1 - 1/w) is below e^-999 there),
  // where the balls in t give no bound at all.
  const Model m = model("-c1 * s_l^(-m) + s_u^(-m)");
  const numeric::AxiomModel a = axiom_model(m);
  ASSERT_EQ(a.dlower_w.size(), static_cast<std::size_t>(numeric::kMaxSettleOrder));
  std::vector<Ball> vars = a.values;
  vars.resize(a.values.size() + 4, Ball(0));
  const std::size_t t = a.values.size();
  vars[t] = Ball(1);
  EXPECT_TRUE(proof::eval_ball(a.lower_w, vars).contains(Ball::ratio(-3, 20)));
  vars[t] = Ball::ratio(1, 4);
  const Ball kw = proof::eval_ball(a.lower_w, vars);
  vars[t] = Ball::ratio(9, 10);
  const Ball kt = proof::eval_ball(a.lower, vars);
  EXPECT_TRUE((kw - kt).contains_zero()) << kw.str() << " " << kt.str();
  EXPECT_LT(kw.radius(), 1e-30);
  std::vector<proof::ExtBall> ext;
  for (const Ball& b : vars) ext.push_back(proof::ExtBall::of(b));
  ext[t] = proof::ExtBall::positive_var(0, 1e-3);
  const proof::ExtBall tail = proof::eval_extended(a.lower_w, ext);
  ASSERT_TRUE(tail.bounded());
  EXPECT_LE(tail.lower(), -0.03);
  EXPECT_GE(tail.upper(), -0.03);
  EXPECT_LT(tail.upper() - tail.lower(), 1e-15);  // the doubles around -3/100
  std::vector<Ball> box = vars;
  box[t] = Ball::interval(Ball::ratio(6, 5).lower() * (1 - 1e-3), 1.2);
  EXPECT_FALSE(proof::eval_ball(a.lower, box).is_finite());
}

TEST(ModelTrees, Eta1PositivityIsShownOnlyWhereEveryTermIsPositive) {
  // (29): eta1 = c1 m s_l^(-m-1) + m s_u^(-m-1), every term positive with c1, m > 0.
  const Model ok = model("-c1 * s_l^(-m) + s_u^(-m)");
  const numeric::AxiomModel a = axiom_model(ok);
  EXPECT_TRUE(a.eta1_terms_positive);
  EXPECT_NE(a.eta1_symbolic.find("eta1 = "), std::string::npos);
  // A barrier with a negative term: eta1 = -c1 m s_l^(-m-1) + ... is not shown positive.
  const Model bad = model("c1 * s_l^(-m) + s_u^(-m)");
  EXPECT_FALSE(axiom_model(bad).eta1_terms_positive);
  EXPECT_TRUE(axiom_model(bad).eta1_symbolic.empty());
  // c1 may be 0 (range [0, 1]): its factor is not positive for every admissible value.
  const Model range = model("-c1 * s_l^(-m) + s_u^(-m)", "[0, 1]");
  EXPECT_FALSE(
      eta1_terms_positive(range.barrier.diff(range.s_l) - range.barrier.diff(range.s_u), range));
}

TEST(ModelTrees, NodesAModelFileCannotProduceAreBrokenInvariants) {
  const GiNaC::symbol t("t");
  const std::map<std::string, int> index{{"t", 0}};
  EXPECT_THROW(expr_tree(GiNaC::zeta(t), index), std::logic_error);
  EXPECT_THROW(expr_tree(t * GiNaC::numeric(0.5), index), std::logic_error);
  EXPECT_THROW(expr_tree(GiNaC::symbol("u"), index), std::out_of_range);
  EXPECT_NO_THROW(expr_tree(t * GiNaC::numeric(1, 2), index));
}

}  // namespace
}  // namespace ppfxt::symbolic
