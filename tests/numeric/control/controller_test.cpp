// Tests of numeric/control/controller.hpp and numeric/control/differentiator.hpp: the law
// (32)-(37) assembled from the generated eta kernels, its status codes, the z2 reading, and the
// differentiator.
#include "numeric/control/controller.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"
#include "numeric/control/differentiator.hpp"
#include "numeric/control/scenario.hpp"

namespace ppfxt::numeric {
namespace {

// Generated kernels against the lemmas templates: same formula, different operation order, so a
// few hundred ulps at most near the funnel edges; 1e-12 relative leaves room for that.
constexpr double kKernelRelTol = 1e-12;

ProposedLawParams sim2_law() {
  const Scenario s = load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
  return s.runs.at(0).proposed;
}

/// x1 whose e1 lies at `frac` of the way from K_l(t) to K_u(t).
double x1_inside(const ProposedLawParams& p, double t, double frac) {
  const double Kl = lemmas::pf(p.pf, lemmas::PfSide::lower, t, p.pf_params);
  const double Ku = lemmas::pf(p.pf, lemmas::PfSide::upper, t, p.pf_params);
  return Kl + frac * (Ku - Kl) + p.reference.value(t);
}

TEST(Controller, FunnelAndBarrierMatchTheLemmaTemplates) {
  for (auto ubf : {lemmas::UbfVariant::ubf29, lemmas::UbfVariant::ubf30, lemmas::UbfVariant::ppc}) {
    ProposedLawParams p = sim2_law();
    p.ubf = ubf;
    const ProposedController c(p);
    const lemmas::PfParams<double>& pf = p.pf_params;
    const lemmas::UbfParams<double>& u = p.ubf_params;
    for (double t : {0.0, 0.3, 1.1, 1.2, 5.0}) {
      const double Kl = lemmas::pf(p.pf, lemmas::PfSide::lower, t, pf);
      const double Ku = lemmas::pf(p.pf, lemmas::PfSide::upper, t, pf);
      const double e1 = Kl + 0.3 * (Ku - Kl);
      const double x1 = e1 + p.reference.value(t);
      ProposedEval ev;
      ASSERT_EQ(c.evaluate(t, x1, 0.1, ProposedState{0.2, 0.0, 0.01, -0.02, 0.05}, ev),
                StepStatus::ok);
      const double z1 = lemmas::ubf(ubf, e1, Kl, Ku, u);
      EXPECT_NEAR(ev.z1, z1, kKernelRelTol * std::fabs(z1)) << lemmas::ubf_name(ubf) << " t=" << t;
      EXPECT_NEAR(ev.Kl, Kl, kKernelRelTol * std::fabs(Kl));
      EXPECT_NEAR(ev.Ku, Ku, kKernelRelTol * std::fabs(Ku));
      EXPECT_GT(ev.eta1, 0);  // dz1/de1 > 0 inside the funnel for every barrier
    }
  }
}

TEST(Controller, ControlAssemblesEquation36) {
  const ProposedLawParams p = sim2_law();
  const ProposedController c(p);
  const double t = 0.4, x1 = x1_inside(p, t, 0.35), x2 = 0.3;
  const ProposedState s{0.25, -0.1, 0.02, -0.03, 0.07};
  ProposedEval ev;
  ASSERT_EQ(c.evaluate(t, x1, x2, s, ev), StepStatus::ok);
  // (36)-(37) typed here once, from the eval's eta1, eta2, z1 (p = 3/5, q = 5/3).
  auto sig = [](double x, double a) { return std::copysign(std::pow(std::fabs(x), a), x); };
  const double pp = 0.6, q = 5.0 / 3;
  const double w1 = ev.z1 - s.zeta1, w2 = x2 - s.x1f - s.zeta2;
  EXPECT_DOUBLE_EQ(ev.w1, w1);
  EXPECT_DOUBLE_EQ(ev.w2, w2);
  const double a = std::pow(std::fabs(w1), 2 + 2 * pp);
  const double d1 = p.delta1 * p.delta1, e1 = p.epsilon1 * p.epsilon1;
  const double alpha1 =
      p.reference.rate(t) -
      (ev.eta2 + p.k12 * sig(w1, q) +
       p.k11 * sig(w1, 1 + 2 * pp) * std::sqrt((a + d1 + e1) / ((a + e1) * (a + d1)))) /
          ev.eta1;
  EXPECT_NEAR(ev.alpha1, alpha1, 1e-12 * std::fabs(alpha1));
  const DifferentiatorRates dr =
      differentiator_rhs(DifferentiatorParams{p.k1f, p.k2f, p.mu_f}, s.x1f, s.x2f, alpha1);
  const double b = w2 * w2, d2 = p.delta2 * p.delta2, e2 = p.epsilon2 * p.epsilon2;
  const double S2 = std::sqrt((b + d2 + e2) / ((b + e2) * (b + d2)));
  const auto& m = p.model;
  const double u1 =
      m.J_alpha / m.L_a *
      (-p.k21 * sig(w2, pp) - p.k22 * sig(w2, q) + m.g / m.J_alpha * m.m_e * m.L_a * std::cos(x1) +
       dr.dx1f - ev.eta1 * ev.z1 - s.omega_hat * w2 * S2);
  EXPECT_NEAR(ev.u1, u1, 1e-11 * std::fabs(u1));
  const double dom =
      p.lambda1 * (b * S2 - p.lambda2 * s.omega_hat - p.lambda3 * sig(s.omega_hat, q));
  EXPECT_NEAR(ev.dot.omega_hat, dom, 1e-13);
  const double dz2 = -p.k21 * sig(s.zeta2, pp) - p.k22 * sig(s.zeta2, q) - ev.eta1 * s.zeta1;
  EXPECT_NEAR(ev.dot.zeta2, dz2, 1e-12 * std::fabs(dz2));
}

TEST(Controller, Z2ReadingChangesOnlyTheCrossTerm) {
  ProposedLawParams p = sim2_law();
  const ProposedState s{0.25, -0.1, 0.02, -0.03, 0.07};
  ProposedEval a, b;
  const double x1 = x1_inside(p, 0.4, 0.35);
  ASSERT_EQ(ProposedController(p).evaluate(0.4, x1, 0.3, s, a), StepStatus::ok);
  p.z2 = Z2Reading::w1;
  ASSERT_EQ(ProposedController(p).evaluate(0.4, x1, 0.3, s, b), StepStatus::ok);
  // u(z2 = z1) - u(z2 = w1) = -(J/L_a) eta1 (z1 - w1) = -(J/L_a) eta1 zeta1
  const double expect = -p.model.J_alpha / p.model.L_a * a.eta1 * s.zeta1;
  EXPECT_NEAR(a.u1 - b.u1, expect, 1e-12 * std::fabs(expect));
  EXPECT_NE(a.u1, b.u1);
}

TEST(Controller, OutsideTheFunnelIsAStatusNotANaN) {
  const ProposedLawParams p = sim2_law();
  const ProposedController c(p);
  const double Ku = lemmas::pf(p.pf, lemmas::PfSide::upper, 0.5, p.pf_params);
  ProposedEval ev;
  const double x1 = Ku + 1e-9 + p.reference.value(0.5);
  EXPECT_EQ(c.evaluate(0.5, x1, 0.0, ProposedState{}, ev), StepStatus::outside_funnel);
  EXPECT_EQ(ev.u1, 0.0);
  EXPECT_EQ(ev.dot.zeta1, 0.0);
  EXPECT_EQ(c.evaluate(0.5, x1 - 1.0, 0.0, ProposedState{}, ev), StepStatus::outside_funnel);
}

TEST(Controller, NonFiniteInputIsAStatus) {
  const ProposedLawParams p = sim2_law();
  const ProposedController c(p);
  ProposedEval ev;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.evaluate(0.5, x1_inside(p, 0.5, 0.5), nan, ProposedState{}, ev),
            StepStatus::non_finite);
  EXPECT_EQ(ev.u1, 0.0);
  EXPECT_FALSE(std::isnan(ev.dot.x1f));
  // A NaN e1 is no point of the funnel's plane: the kernel's invalid input, not "outside".
  EXPECT_EQ(c.evaluate(0.5, nan, 0.0, ProposedState{}, ev), StepStatus::non_finite);
  EXPECT_FALSE(std::isnan(ev.u1));
}

TEST(Controller, KernelResultBeyondDoubleIsNonFinite) {
  // e_inf = 1e-200 at t >= Ts with m = n = 3 (odd ratio 3/1): eta1 = 3 s^-4 + ... > 1e800.
  ProposedLawParams p = sim2_law();
  p.pf_params.einf_l = p.pf_params.einf_u = 1e-200;
  p.ubf_params.m = p.ubf_params.n = 3;
  const ProposedController c(p);
  ProposedEval ev;
  EXPECT_EQ(c.evaluate(5.0, p.reference.value(5.0), 0.0, ProposedState{}, ev),
            StepStatus::non_finite);
  EXPECT_EQ(ev.u1, 0.0);
}

TEST(Controller, ConstructorRefusesANonFiniteFunnelParameter) {
  ProposedLawParams p = sim2_law();
  p.pf_params.Ts = HUGE_VAL;
  try {
    ProposedController c(p);
    ADD_FAILURE() << "Ts = inf accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Ts"), std::string::npos) << e.what();
  }
}

TEST(Controller, ConstructorNamesTheBadParameter) {
  ProposedLawParams p = sim2_law();
  p.k11 = 0;
  try {
    ProposedController c(p);
    FAIL() << "k11 = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("k11"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("(35)"), std::string::npos);
  }
  p = sim2_law();
  p.p = lemmas::Ratio::make(2, 3);  // even numerator: not an odd ratio
  EXPECT_THROW(ProposedController{p}, std::invalid_argument);
  p = sim2_law();
  p.pf_params.Ts = -1;
  EXPECT_THROW(ProposedController{p}, std::invalid_argument);
}

TEST(Controller, InitialStateStartsTheDifferentiatorOnItsInput) {
  const ProposedController c(sim2_law());
  const ProposedState s = c.initial_state(-2 * std::acos(-1.0) / 15, 0.0);
  ProposedEval ev;
  ASSERT_EQ(c.evaluate(0.0, -2 * std::acos(-1.0) / 15, 0.0, s, ev), StepStatus::ok);
  EXPECT_DOUBLE_EQ(ev.sigma_f, 0.0);
  EXPECT_EQ(s.x2f, 0.0);
  EXPECT_THROW(c.initial_state(0.5, 0.0), std::domain_error);  // e1(0) outside the funnel
}

/// Max tracking errors |x1f - sin|, |x2f - cos| over t in [t_settle, T] for input sin(t), RK4.
std::pair<double, double> differentiator_errors(const DifferentiatorParams& d, double h) {
  double x1 = 0, x2 = 0, t = 0;
  double err1 = 0, err2 = 0;
  const double T = 10, t_settle = 3;
  auto f = [&](double tt, double a, double b) { return differentiator_rhs(d, a, b, std::sin(tt)); };
  while (t < T - 1e-12) {
    const auto k1 = f(t, x1, x2);
    const auto k2 = f(t + h / 2, x1 + h / 2 * k1.dx1f, x2 + h / 2 * k1.dx2f);
    const auto k3 = f(t + h / 2, x1 + h / 2 * k2.dx1f, x2 + h / 2 * k2.dx2f);
    const auto k4 = f(t + h, x1 + h * k3.dx1f, x2 + h * k3.dx2f);
    x1 += h / 6 * (k1.dx1f + 2 * k2.dx1f + 2 * k3.dx1f + k4.dx1f);
    x2 += h / 6 * (k1.dx2f + 2 * k2.dx2f + 2 * k3.dx2f + k4.dx2f);
    t += h;
    if (t >= t_settle) {
      err1 = std::max(err1, std::fabs(x1 - std::sin(t)));
      err2 = std::max(err2, std::fabs(x2 - std::cos(t)));
    }
  }
  return {err1, err2};
}

TEST(Differentiator, TracksAKnownSignalAndItsDerivative) {
  // The scenario gains k1f = 20, k2f = 200, mu_f = 1; |d^2 sin/dt^2| <= 1 is well inside them.
  const auto [e1, e2] = differentiator_errors(DifferentiatorParams{20, 200, 1}, 1e-4);
  EXPECT_LT(e1, 1e-4);
  EXPECT_LT(e2, 1e-2);
}

TEST(Differentiator, TooSmallGainsAreCaught) {
  // k2f / 2 = 0.25 < sup |d^2 sin/dt^2| = 1: the sgn term cannot follow, x2f misses cos(t).
  const auto [e1, e2] = differentiator_errors(DifferentiatorParams{0.5, 0.5, 0.01}, 1e-3);
  EXPECT_GT(e2, 0.1);
  (void)e1;
}

}  // namespace
}  // namespace ppfxt::numeric
