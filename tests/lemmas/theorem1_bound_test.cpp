// Tests of lemmas/theorem1_bound.hpp: the coefficients of (39) printed and corrected, Young's mu3,
// mu1, mu2 of (40) and the bound (41) for the Sim I gains against tools/theorem1_mu3.py (mpmath).
#include "lemmas/theorem1_bound.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {
namespace {

ControlGains<double> sim1_gains() {
  ControlGains<double> g;
  g.k11 = 1, g.k12 = 1.5, g.k21 = 2, g.k22 = 6;
  g.delta1 = g.epsilon1 = g.delta2 = g.epsilon2 = 0.1;
  g.lambda1 = 1, g.lambda2 = 0.1, g.lambda3 = 0.1;
  return g;
}

ControlGains<ppfxt::mp50> sim1_gains_mp() {
  ControlGains<ppfxt::mp50> m;
  m.k11 = 1, m.k12 = ppfxt::mp50(3) / 2, m.k21 = 2, m.k22 = 6;
  m.delta1 = m.epsilon1 = m.delta2 = m.epsilon2 = ppfxt::mp50(1) / 10;
  m.lambda1 = 1, m.lambda2 = m.lambda3 = ppfxt::mp50(1) / 10;
  return m;
}

constexpr double kP = 0.6, kQ = 5.0 / 3;

TEST(Theorem1Bound, CoefficientsPrintedAndCorrected) {
  const auto pr = bound39_coefficients(sim1_gains(), kP, kQ, Bound39Form::printed);
  const auto co = bound39_coefficients(sim1_gains(), kP, kQ, Bound39Form::corrected);
  EXPECT_DOUBLE_EQ(pr.cp[kZeta1], 1 / 1.6 - 0.5);
  EXPECT_DOUBLE_EQ(co.cp[kZeta1], 1 / 1.6);
  EXPECT_DOUBLE_EQ(pr.cq[kOmega], kQ / (1 + kQ));
  // lambda3 / (2^q (1+q)) (python3: 0.1/(2**(5/3)*(8/3)))
  EXPECT_NEAR(co.cq[kOmega], 0.011811759842764436, 1e-17);
  EXPECT_DOUBLE_EQ(co.cp[kW2], 2 * kP / (1 + kP));
}

TEST(Theorem1Bound, YoungMu3AndRates) {
  const auto m = bound39_mu3_young(sim1_gains(), kP, kQ, 0.3);
  // python3 tools/theorem1_mu3.py: mu3 Young b1, b3
  EXPECT_NEAR(m.b1, 0.0707106781186547524, 1e-16);
  EXPECT_NEAR(m.b3, 0.0328341516395225119, 1e-16);
  EXPECT_EQ(m.b2, 0.0);
  const auto co = bound39_coefficients(sim1_gains(), kP, kQ, Bound39Form::corrected);
  const auto s =
      bound40_rates(co, 1.0, kP, kQ, 0.5, 0.0341007164196276427, power_mean_constant((1 + kQ) / 2));
  EXPECT_NEAR(s.mu1, 0.0870550563296124139, 1e-16);
  EXPECT_NEAR(s.mu2, 0.0174059581260479208, 1e-16);
  EXPECT_NEAR(residual_bound_41(s), 1.21412858485296238, 1e-13);
  // The power-mean constant 5^(1-h) is below 1 for h > 1 (misapplying (17) would use 1).
  EXPECT_LT(power_mean_constant(4.0 / 3), 1.0);
}

TEST(Theorem1Bound, BracketsAreTheWeightedPowers) {
  const auto co = bound39_coefficients(sim1_gains(), kP, kQ, Bound39Form::corrected);
  const ErrorState<double> s{0, 0, 0, 0, 0.3 + 2.0};  // only Omega_hat - dbar1 = 2
  const auto b = bound39_brackets(co, s, 0.3, kP, kQ);
  EXPECT_EQ(b.b1, 0.0);
  EXPECT_EQ(b.b2, 0.0);
  EXPECT_NEAR(b.b3, 0.05 * std::pow(2.0, 1.6) + co.cq[kOmega] * std::pow(2.0, 1 + kQ), 1e-15);
  const auto mp = bound39_mu3_young<ppfxt::mp50>(sim1_gains_mp(), ppfxt::mp50(3) / 5,
                                                 ppfxt::mp50(5) / 3, ppfxt::mp50(3) / 10);
  EXPECT_NEAR(static_cast<double>(mp.b3), 0.0328341516395225119, 1e-17);
}

}  // namespace
}  // namespace ppfxt::lemmas
