// Tests of numeric/control/cfb_controller.hpp, the command-filtered backstepping comparison law of
// Sim II: one state evaluated by hand (exact binary fractions), the Lyapunov identity its header
// states along the plant (1), the filter's start, status codes and the parameter checks.
#include "numeric/control/cfb_controller.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "numeric/control/plant.hpp"

namespace ppfxt::numeric {
namespace {

/// Parameters with exact binary values: J/L_a = 2, m_e = 0 (no gravity term, so cos x1 does not
/// enter the hand evaluation), x1d(t) = 0.5 sin(2t): x1d(0) = 0, dx1d/dt(0) = 1.
CfbParams exact_params() {
  CfbParams p;
  p.k1 = 2, p.k2 = 3, p.omega_c = 10, p.zeta_c = 0.5;
  p.reference = Reference{0.5, 2, 0};
  p.model.J_alpha = 0.5, p.model.L_a = 0.25, p.model.m_e = 0, p.model.g = 9.81;
  return p;
}

TEST(CfbController, OneStateByHand) {
  const CfbController c(exact_params());
  CfbEval ev;
  ASSERT_EQ(c.evaluate(0.0, 0.25, -0.5, CfbState{0.75, 0.125, 0.0625}, ev), StepStatus::ok);
  // e1 = 0.25 - 0 = 0.25; alpha1 = -2 (0.25) + 1 = 0.5; v1 = 0.25 - 0.0625 = 0.1875;
  // e2 = -0.5 - 0.75 = -1.25; u1 = 2 (-3 (-1.25) - 0.1875 + 0.125 + 0) = 7.375.
  EXPECT_EQ(ev.e1, 0.25);
  EXPECT_EQ(ev.alpha1, 0.5);
  EXPECT_EQ(ev.v1, 0.1875);
  EXPECT_EQ(ev.e2, -1.25);
  EXPECT_EQ(ev.u1, 7.375);
  // dx1c = x2c = 0.125; dx2c = -2 (0.5)(10)(0.125) - 100 (0.75 - 0.5) = -26.25;
  // dxi1 = -2 (0.0625) + (0.75 - 0.5) = 0.125.
  EXPECT_EQ(ev.dot.x1c, 0.125);
  EXPECT_EQ(ev.dot.x2c, -26.25);
  EXPECT_EQ(ev.dot.xi1, 0.125);
}

/// At the sampled states (|x1|, |x2|, the filter state <= 1) the terms of v1 dv1/dt + e2 de2/dt
/// are below ~20 (k2 |e2|^2 with |e2| <= 2), so their rounding is ~1e-14; 1e-10 absolute leaves
/// four decades for it while a wrong term of the law (size ~1e-2 and up) still fails.
constexpr double kLyapunovAbsTol = 1e-10;

TEST(CfbController, LyapunovIdentityAlongThePlant) {
  // The header's V = (v1^2 + e2^2)/2 has dV/dt = -k1 v1^2 - k2 e2^2 + e2 d1 along (1) with the
  // law's model equal to the plant (gravity and all).
  CfbParams p = exact_params();
  p.model.m_e = -0.18065;
  p.model.d_amp = 0.3, p.model.d_freq = 2;
  p.reference = Reference{0.17453292519943295, 0.94247779607693797, -1.5707963267948966};
  const CfbController c(p);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const double t = 3 * (u(rng) + 1), x1 = u(rng), x2 = u(rng);
    const CfbState s{u(rng), u(rng), u(rng)};
    CfbEval ev;
    ASSERT_EQ(c.evaluate(t, x1, x2, s, ev), StepStatus::ok);
    double dx1, dx2;
    plant_rhs(p.model, t, x1, x2, ev.u1, dx1, dx2);
    const double de1 = dx1 - p.reference.rate(t);
    const double dv1 = de1 - ev.dot.xi1;  // v1 = e1 - xi1
    const double de2 = dx2 - ev.dot.x1c;  // e2 = x2 - x1c
    const double vdot = ev.v1 * dv1 + ev.e2 * de2;
    const double d1 = disturbance(p.model, t);
    const double want = -p.k1 * ev.v1 * ev.v1 - p.k2 * ev.e2 * ev.e2 + ev.e2 * d1;
    EXPECT_NEAR(vdot, want, kLyapunovAbsTol) << "t = " << t;
  }
}

TEST(CfbController, FilterStartsOnItsInput) {
  const CfbParams p = exact_params();
  const CfbController c(p);
  const CfbState s = c.initial_state(0.25, 0.0);
  EXPECT_EQ(s.x1c, 0.5);  // alpha1(0) = -2 (0.25 - 0) + 1
  EXPECT_EQ(s.x2c, 0.0);
  EXPECT_EQ(s.xi1, 0.0);
  CfbEval ev;
  ASSERT_EQ(c.evaluate(0.0, 0.25, 0.0, s, ev), StepStatus::ok);
  EXPECT_EQ(ev.alpha1, s.x1c);  // no filter error at the start
  EXPECT_EQ(ev.dot.x2c, 0.0);
}

TEST(CfbController, NonFiniteIsAStatusWithZeroOutputs) {
  const CfbController c(exact_params());
  CfbEval ev;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.evaluate(0.0, 0.25, nan, CfbState{}, ev), StepStatus::non_finite);
  EXPECT_EQ(ev.u1, 0.0);
  EXPECT_EQ(ev.dot.x1c, 0.0);
  EXPECT_EQ(ev.dot.x2c, 0.0);
  EXPECT_EQ(ev.e1, 0.25);
  EXPECT_EQ(c.evaluate(0.0, 0.25, 0.0, CfbState{HUGE_VAL, 0, 0}, ev), StepStatus::non_finite);
  EXPECT_FALSE(std::isnan(ev.u1));
}

TEST(CfbController, ConstructorNamesTheBadGain) {
  for (const char* name : {"k1", "k2", "omega_c", "zeta_c"}) {
    for (double bad : {0.0, -1.0, HUGE_VAL, std::nan("")}) {
      CfbParams p = exact_params();
      const std::string n = name;
      (n == "k1" ? p.k1 : n == "k2" ? p.k2 : n == "omega_c" ? p.omega_c : p.zeta_c) = bad;
      try {
        CfbController c(p);
        ADD_FAILURE() << name << " = " << bad << " accepted";
      } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "cfb." + n + " must be > 0");
      }
    }
  }
  CfbParams p = exact_params();
  p.model.L_a = 0;
  EXPECT_THROW(CfbController{p}, std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
