// lemmas/funnel_order.hpp: the funnel gap K_u - K_l against mpmath
// (tools/tabulate_funnel_order.py), the crossing time found by funnel_order, and the sufficient
// condition: every sampled funnel that satisfies it is ordered, and the crossing witnesses violate
// it.
#include "lemmas/funnel_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace ppfxt::lemmas {
namespace {

/// Sim II's funnel (scenarios/sim2.toml): e1(0) = -2 pi/15 + pi/18.
PfParams<double> sim2(double a_l, double b_l, double a_u, double b_u) {
  const double e0 = -2 * std::numbers::pi / 15 + std::numbers::pi / 18;
  return {e0, 0.05, 0.05, 0.01, 0.01, 1.2, a_l, b_l, a_u, b_u};
}

/// Relative tolerance of the gap in double against mpmath: 2^-44 of the terms' size (~0.6), the
/// PF test's 64 ulp with room for the three terms.
constexpr double kGapAbs = 0x1.0p-44;
/// The crossing time to 1e-10 s: the bisection goes to Ts 2^-48.
constexpr double kCrossT = 1e-10;

struct Known {
  PfVariant v;
  double gap03, gap06, first_zero;
};

// tools/tabulate_funnel_order.py: a_l = 2, b_l = 1, a_u = 1, b_u = 1 on Sim II.
constexpr Known kKnown[] = {
    {PfVariant::sech, 0.024600375418197372, -0.02023141320781466, 0.41361143249541769},
    {PfVariant::csch, 0.014842215195879662, -0.012856918088195893, 0.39487280210478985},
    {PfVariant::coth, -0.010283473765578467, 0.00015569518393254658, 0.23205263484095329},
};

TEST(FunnelOrder, GapMatchesMpmathAndTheEnds) {
  for (const auto& k : kKnown) {
    const auto p = sim2(2, 1, 1, 1);
    EXPECT_NEAR(funnel_gap(k.v, 0.3, p), k.gap03, kGapAbs);
    EXPECT_NEAR(funnel_gap(k.v, 0.6, p), k.gap06, kGapAbs);
    // K_u - K_l = Delta + Delta_bar at t = 0 and e_inf + ebar_inf from Ts on, and it is the
    // difference of the PFs themselves.
    EXPECT_NEAR(funnel_gap(k.v, 0.0, p), 0.1, kGapAbs);
    EXPECT_EQ(funnel_gap(k.v, 1.2, p), 0.02);
    EXPECT_NEAR(funnel_gap(k.v, 0.5, p),
                pf(k.v, PfSide::upper, 0.5, p) - pf(k.v, PfSide::lower, 0.5, p), kGapAbs);
  }
}

TEST(FunnelOrder, StableShapeIsThePrintedOne) {
  // The exp(-x) form the ball searches use, against (23)-(28) as printed, in double.
  for (PfVariant v : {PfVariant::exp, PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
    for (double t : {0.0, 0.1, 0.4, 0.8, 1.1}) {
      for (double a : {0.3, 1.0, 3.0}) {
        for (double b : {0.2, 1.0, 4.0}) {
          const double printed = pf_shape_pre(v, t, 1.2, a, b, b);
          EXPECT_NEAR(funnel_shape_stable(v, t, 1.2, a, b), printed, 1e-13 * printed + 1e-300)
              << pf_name(v) << " t " << t << " a " << a << " b " << b;
        }
      }
    }
  }
}

TEST(FunnelOrder, FindsTheFirstCrossing) {
  for (const auto& k : kKnown) {
    SCOPED_TRACE(std::string(pf_name(k.v)));
    const auto p = sim2(2, 1, 1, 1);
    const FunnelOrder o = funnel_order(k.v, p);
    ASSERT_EQ(o.outcome, FunnelOrder::Outcome::crosses);
    EXPECT_NEAR(o.t, k.first_zero, kCrossT);
    EXPECT_LE(o.gap, 1e-13);  // at most the rounding margin
    EXPECT_FALSE(funnel_order_condition(k.v, p));
  }
}

TEST(FunnelOrder, EqualShapesAndExpNeverCross) {
  for (PfVariant v : {PfVariant::exp, PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
    for (double e0 : {-3.0, -0.2443, 0.0, 0.03, 2.0}) {
      auto p = sim2(3, 0.2, 3, 0.2);
      p.e0 = e0;
      EXPECT_EQ(funnel_order(v, p).outcome, FunnelOrder::Outcome::ordered);
      EXPECT_TRUE(funnel_order_condition(v, p));
    }
  }
}

TEST(FunnelOrder, ConditionImpliesOrderedOnSampledFunnels) {
  // Random funnels over decades of every parameter; those inside the sufficient condition must
  // be ordered (funnel_order), and some outside it must cross (the condition is not vacuous).
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> dec(-1.5, 1.5), e0d(-2, 2);
  const auto draw = [&] { return std::pow(10.0, dec(rng)); };
  int inside = 0, crossing_outside = 0;
  for (int i = 0; i < 4000; ++i) {
    const PfVariant v = std::array{PfVariant::sech, PfVariant::csch, PfVariant::coth}[i % 3];
    PfParams<double> p{e0d(rng), draw() / 10, draw() / 10, draw() / 100, draw() / 100,
                       draw(),   draw(),      draw(),      draw(),       draw()};
    const bool cond = funnel_order_condition(v, p);
    const FunnelOrder o = funnel_order(v, p);
    if (cond) {
      ++inside;
      EXPECT_EQ(o.outcome, FunnelOrder::Outcome::ordered)
          << pf_name(v) << " e0 " << p.e0 << " a_l " << p.a_l << " b_l " << p.b_l << " a_u "
          << p.a_u << " b_u " << p.b_u << " t " << o.t << " gap " << o.gap;
    } else if (o.outcome == FunnelOrder::Outcome::crosses) {
      ++crossing_outside;
      EXPECT_LE(funnel_gap(v, o.t, p), 0 + 1e-12);
    }
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(crossing_outside, 100);
}

TEST(FunnelOrder, PrintedCothIsCheckedByTheSearchOnly) {
  // (28) as printed: the upper shape uses a_l, b_l; the condition does not vouch for it.
  const auto p = sim2(1, 1, 1, 2);
  EXPECT_FALSE(funnel_order_condition(PfVariant::coth, p, true));
  const FunnelOrder o = funnel_order(PfVariant::coth, p, true);
  EXPECT_NE(o.outcome, FunnelOrder::Outcome::unresolved);
  EXPECT_NEAR(funnel_gap(PfVariant::coth, 0.0, p, true),
              pf(PfVariant::coth, PfSide::upper, 0.0, p, true) -
                  pf(PfVariant::coth, PfSide::lower, 0.0, p, true),
              kGapAbs);
}

TEST(FunnelOrder, RefusalNamesTimeAndParameters) {
  const auto p = sim2(2, 1, 1, 1);
  const std::string m =
      funnel_crossing_message(PfVariant::sech, p, funnel_order(PfVariant::sech, p));
  for (const char* s : {"the funnel crosses", "at t = 0.41361143", "a_l = 2", "b_u = 1", "sech"}) {
    EXPECT_NE(m.find(s), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
