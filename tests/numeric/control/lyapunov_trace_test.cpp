// Tests of numeric/control/lyapunov_trace.hpp on Sim I's first run cut to 3 s: V against (38)
// written out, dV/dt against the change of V along the run (trapezoid of dV/dt between samples),
// (40) with the run's mu3 at every sample after t1 and its failure with mu3 = 0, mu3 attained
// (the smallest), and the same mu3 as the claim theorem1.bound40.along_runs.
#include "numeric/control/lyapunov_trace.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lemmas/theorem1_bound.hpp"
#include "numeric/claims/theorem1_runs.hpp"
#include "numeric/control/scenario.hpp"

namespace ppfxt::numeric {
namespace {

/// 3 s of Sim I: past t1 (~0.1 s) and the fast transient, 3e4 RK4 steps.
constexpr double kHorizon = 3.0;
/// tau of the traces (does not enter mu1, mu2 or rhs40).
constexpr double kTau = 0.5;
/// rhs40 = mu3 - decay with mu3 = max(dV/dt + decay): at the sample where the maximum is attained
/// the two roundings may leave rhs40 an ulp or two of (|dV/dt| + decay + mu3) below dV/dt; 4 ulps
/// cover them.
constexpr double kRoundingUlps = 4;

double rounding(double vdot, double decay, double mu3) {
  return kRoundingUlps * std::numeric_limits<double>::epsilon() *
         (std::fabs(vdot) + decay + std::fabs(mu3));
}

struct SimI {
  Scenario sc = load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim1.toml");
  const RunSpec& spec = sc.runs.at(0);
  RunResult run;
  SimI(unsigned output_every = 10) {
    SimOptions o = sc.sim;
    o.horizon = kHorizon;
    o.output_every = output_every;
    run = simulate(make_law(spec), sc.plant, spec.funnel, sc.x1_0, sc.x2_0, o);
  }
};

TEST(LyapunovTrace, VIsThatOf38AtEverySample) {
  const SimI s;
  ASSERT_EQ(s.spec.kind, LawKind::proposed);
  const LyapunovTrace tr = lyapunov_trace(s.spec.proposed, s.sc.plant, s.run, kTau);
  ASSERT_EQ(tr.at.size(), s.run.samples.size());
  const double l1 = s.spec.proposed.lambda1, dbar1 = s.sc.plant.d_amp;
  for (std::size_t i = 0; i < tr.at.size(); ++i) {
    const Sample& x = s.run.samples[i];
    // (38) written out: (Omega_hat - dbar1)^2 / (2 lambda1) + (w1^2 + zeta1^2 + w2^2 + zeta2^2)/2.
    const double om = x.omega_hat - dbar1;
    const double V = om * om / (2 * l1) +
                     (x.w1 * x.w1 + x.zeta1 * x.zeta1 + x.w2 * x.w2 + x.zeta2 * x.zeta2) / 2;
    // A sum of five non-negative terms: the two orders of summation agree to a few ulps.
    ASSERT_NEAR(tr.at[i].V, V, 8 * std::numeric_limits<double>::epsilon() * V) << "t = " << x.t;
  }
}

TEST(LyapunovTrace, DerivativeIntegratesToTheChangeOfV) {
  // Every step recorded (h = 1e-4 s): the trapezoid integral of dV/dt over (t1, 3 s] against
  // V(3 s) - V(t1+), in windows of kWindow samples. Before t1 the differentiator's start-up
  // makes dx1f/dt of (36) jump with sgn.
  const SimI s(1);
  const LyapunovTrace tr = lyapunov_trace(s.spec.proposed, s.sc.plant, s.run, kTau);
  // 0.1 s windows: long enough that the local errors at the sgn switchings of (34) (V'' jumps
  // there, so a step's trapezoid error is h^2 |jump|, not h^3) average out, short enough that a
  // wrong term of dV/dt cannot cancel over the run.
  constexpr std::size_t kWindow = 1000;
  std::size_t first = 0;
  while (first < tr.at.size() && s.run.samples[first].t <= tr.t1) ++first;
  ASSERT_LT(first + kWindow, tr.at.size());
  // The check must be able to fail: dV/dt off by 1 % is caught in some window.
  constexpr double kWrongFactor = 0.99;
  std::size_t windows = 0, caught = 0;
  for (std::size_t w = first; w + kWindow < tr.at.size(); w += kWindow) {
    double integral = 0, variation = 0, wrong = 0;
    for (std::size_t i = w; i < w + kWindow; ++i) {
      const double h = s.run.samples[i + 1].t - s.run.samples[i].t;
      const double trap = h * (tr.at[i].vdot + tr.at[i + 1].vdot) / 2;
      integral += trap;
      wrong += kWrongFactor * trap;
      variation += std::fabs(trap);
    }
    const double dV = tr.at[w + kWindow].V - tr.at[w].V;
    // The trapezoid's error is O(h^2) of the variation; a wrong dV/dt (a sign, a missing term)
    // is off by a fraction of the variation itself. 1e-3 of it separates the two.
    EXPECT_LE(std::fabs(dV - integral), 1e-3 * variation)
        << "window at t = " << s.run.samples[w].t << ": dV = " << dV << ", integral " << integral;
    if (std::fabs(dV - wrong) > 1e-3 * variation) ++caught;
    ++windows;
  }
  EXPECT_GE(windows, 20u);
  EXPECT_GT(caught, 0u);
}

TEST(LyapunovTrace, Bound40HoldsAfterT1WithTheRunsMu3AndFailsWithoutIt) {
  const SimI s;
  const LyapunovTrace tr = lyapunov_trace(s.spec.proposed, s.sc.plant, s.run, kTau);
  ASSERT_GT(tr.steps_after_t1, 0u);
  EXPECT_GT(tr.t1, 0);
  EXPECT_GT(tr.mu3_run, 0);
  std::size_t without_mu3 = 0, attained = 0;
  for (std::size_t i = 0; i < tr.at.size(); ++i) {
    if (s.run.samples[i].t <= tr.t1) continue;
    const double vdot = tr.at[i].vdot, decay = lemmas::bound40_decay(tr.s40, tr.at[i].V);
    const double tol = rounding(vdot, decay, tr.mu3_run);
    EXPECT_LE(vdot, tr.rhs40(i) + tol) << "t = " << s.run.samples[i].t;
    // mu3 = 0: (40) fails where the disturbance keeps V from decaying.
    if (vdot > -decay + tol) ++without_mu3;
    // mu3 is the smallest: (40) is tight where it is attained.
    if (std::fabs(vdot - tr.rhs40(i)) <= tol) ++attained;
  }
  EXPECT_GT(without_mu3, 0u);
  EXPECT_GE(attained, 1u);
}

TEST(LyapunovTrace, SameMu3AsTheClaimAlongRuns) {
  const SimI s;
  const LyapunovTrace tr = lyapunov_trace(s.spec.proposed, s.sc.plant, s.run, kTau);
  const std::vector<RunEvidence> runs{{"sim1", &s.spec, &s.run}};
  const auto r = theorem1::check_40_along_runs(runs, {s.sc.plant}, {1.0}, kTau);
  EXPECT_EQ(r.worst.at("mu3_run").get<double>(), tr.mu3_run);
  EXPECT_EQ(r.worst.at("t1").get<double>(), tr.t1);
  EXPECT_EQ(r.worst.at("mu1").get<double>(), tr.s40.mu1);
  EXPECT_EQ(r.worst.at("mu2").get<double>(), tr.s40.mu2);
}

}  // namespace
}  // namespace ppfxt::numeric
