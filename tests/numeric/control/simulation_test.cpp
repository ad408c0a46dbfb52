// Tests of numeric/control/simulation.hpp on the shipped scenarios: the proposed law respects the
// funnel, a deliberately bad gain set is caught leaving it (time and state), the step-size study
// behind the scenarios' h = 1e-4 s, and RK4 against the adaptive Dormand-Prince.
#include "numeric/control/simulation.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "numeric/control/scenario.hpp"

namespace ppfxt::numeric {
namespace {

Scenario load(const char* name) {
  return load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/" + name);
}

RunResult run(const Scenario& sc, const RunSpec& r, const SimOptions& o) {
  return simulate(make_law(r), sc.plant, r.funnel, sc.x1_0, sc.x2_0, o);
}

TEST(Simulation, ProposedLawRespectsTheFunnel) {
  const Scenario sc = load("sim2.toml");
  const RunSpec& r = sc.runs.at(0);
  const RunResult res = run(sc, r, sc.sim);
  const auto& m = res.metrics;
  EXPECT_TRUE(m.completed);
  EXPECT_FALSE(m.funnel_exit.has_value());
  EXPECT_FALSE(m.law_failure.has_value());
  EXPECT_GE(m.min_e1_after_Ts, -r.funnel.params.einf_l);
  EXPECT_LE(m.max_e1_after_Ts, r.funnel.params.einf_u);
  ASSERT_TRUE(m.t_enter_residual.has_value());
  EXPECT_LT(*m.t_enter_residual, r.funnel.params.Ts);
  EXPECT_EQ(m.overshoot, 0.0);
  EXPECT_NEAR(m.t_end, sc.sim.horizon, 1e-9);
  // The stored samples are inside the funnel too.
  for (const auto& s : res.samples) ASSERT_TRUE(s.Kl < s.e1 && s.e1 < s.Ku) << s.t;
}

TEST(Simulation, ComparisonLawsAreMeasuredAgainstTheSameFunnel) {
  const Scenario sc = load("sim2.toml");
  const RunResult no_pf = run(sc, sc.runs.at(1), sc.sim);
  // Without the PF the law does not see the funnel: it runs to the horizon and leaves it early.
  EXPECT_TRUE(no_pf.metrics.completed);
  ASSERT_TRUE(no_pf.metrics.funnel_exit.has_value());
  EXPECT_LT(no_pf.metrics.funnel_exit->t, sc.runs[1].funnel.params.Ts);
  EXPECT_GT(no_pf.metrics.overshoot, 0.0);
}

TEST(Simulation, BadGainSetIsCaughtLeavingTheFunnel) {
  Scenario sc = load("sim2.toml");
  RunSpec r = sc.runs.at(0);
  // A differentiator far too slow for alpha1 and a weak second loop.
  r.proposed.k1f = r.proposed.k2f = r.proposed.mu_f = 0.01;
  r.proposed.k21 = r.proposed.k22 = 0.05;
  const RunResult res = run(sc, r, sc.sim);
  const auto& m = res.metrics;
  EXPECT_FALSE(m.completed);
  ASSERT_TRUE(m.funnel_exit.has_value());
  const FunnelExit& f = *m.funnel_exit;
  EXPECT_GT(f.t, 0.0);
  EXPECT_LT(f.t, sc.sim.horizon);
  // The recorded state is the one at which e1 is outside (K_l, K_u).
  EXPECT_NEAR(f.e1, f.x1 - sc.reference.value(f.t), 1e-15);
  EXPECT_FALSE(f.Kl < f.e1 && f.e1 < f.Ku) << f.cause << " t=" << f.t;
}

/// Every field of two runs' metrics, compared bit for bit.
void expect_same_metrics(const RunMetrics& a, const RunMetrics& b) {
  EXPECT_EQ(a.completed, b.completed);
  EXPECT_EQ(a.funnel_exit.has_value(), b.funnel_exit.has_value());
  if (a.funnel_exit && b.funnel_exit) {
    EXPECT_EQ(a.funnel_exit->t, b.funnel_exit->t);
    EXPECT_EQ(a.funnel_exit->x1, b.funnel_exit->x1);
    EXPECT_EQ(a.funnel_exit->cause, b.funnel_exit->cause);
  }
  EXPECT_EQ(a.law_failure.has_value(), b.law_failure.has_value());
  EXPECT_EQ(a.max_abs_e1_after_Ts, b.max_abs_e1_after_Ts);
  EXPECT_EQ(a.min_e1_after_Ts, b.min_e1_after_Ts);
  EXPECT_EQ(a.max_e1_after_Ts, b.max_e1_after_Ts);
  EXPECT_EQ(a.max_e1, b.max_e1);
  EXPECT_EQ(a.integral_u1_sq, b.integral_u1_sq);
  EXPECT_EQ(a.peak_abs_u1, b.peak_abs_u1);
  EXPECT_EQ(a.t_enter_residual, b.t_enter_residual);
  EXPECT_EQ(a.max_abs_x2, b.max_abs_x2);
  EXPECT_EQ(a.max_abs_x2f, b.max_abs_x2f);
  EXPECT_EQ(a.max_abs_omega_hat, b.max_abs_omega_hat);
  EXPECT_EQ(a.t_end, b.t_end);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.rhs_calls, b.rhs_calls);
  EXPECT_EQ(a.halvings, b.halvings);
}

TEST(SimulateMetrics, AreThoseOfSimulateBitForBitAndTheSinkGetsEveryStoredRow) {
  Scenario sc = load("sim2.toml");
  SimOptions o = sc.sim;
  o.horizon = 1.5;  // past Ts = 1.2 s and the no-PF law's funnel exit
  o.noise = MeasurementNoise{1e-4, 1e-3, 1e-3, 7, 3};
  RunSpec bad = sc.runs.at(0);  // the gain set of BadGainSet...: halved steps, then a stage exit
  bad.proposed.k1f = bad.proposed.k2f = bad.proposed.mu_f = 0.01;
  bad.proposed.k21 = bad.proposed.k22 = 0.05;
  SimOptions long_o = o;
  long_o.horizon = sc.sim.horizon;
  PlantParams limited = sc.plant;  // the thrust limit of ThrustLimit...: stages leave the funnel
  limited.saturate = true;
  limited.V_max = 3.0;
  struct Case {
    RunSpec law;
    SimOptions o;
    PlantParams plant;
  };
  const std::vector<Case> cases{{sc.runs.at(0), o, sc.plant},
                                {sc.runs.at(1), o, sc.plant},
                                {sc.runs.at(2), o, sc.plant},
                                {bad, long_o, sc.plant},
                                {sc.runs.at(0), o, limited}};
  bool some_halving = false;
  for (const auto& [r, opt, plant] : cases) {
    SCOPED_TRACE(r.name);
    const RunResult full = simulate(make_law(r), plant, r.funnel, sc.x1_0, sc.x2_0, opt);
    std::vector<Sample> rows;
    const SampleSink sink = [&rows](const Sample& s) { rows.push_back(s); };
    const RunMetrics m =
        simulate_metrics(make_law(r), plant, r.funnel, sc.x1_0, sc.x2_0, opt, sink);
    expect_same_metrics(m, full.metrics);
    some_halving = some_halving || m.halvings > 0;
    ASSERT_EQ(rows.size(), full.samples.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      ASSERT_EQ(rows[k].t, full.samples[k].t) << k;
      ASSERT_EQ(rows[k].e1, full.samples[k].e1) << k;
      ASSERT_EQ(rows[k].u1, full.samples[k].u1) << k;
    }
  }
  EXPECT_TRUE(some_halving) << "no case exercised the halved steps";
}

TEST(Simulation, ThrustLimitMakesTheLawLeaveTheFunnel) {
  Scenario sc = load("sim2.toml");
  sc.plant.saturate = true;
  sc.plant.V_max = 3.0;  // |u1| <= 1.32 N, less than the transient needs
  const RunResult res = run(sc, sc.runs.at(0), sc.sim);
  ASSERT_TRUE(res.metrics.funnel_exit.has_value());
  EXPECT_LT(res.metrics.funnel_exit->t, 1.2);
  // At the real limit (24 V per motor, 10.56 N) the law never saturates: peak |u1| = 3.2 N.
  sc.plant.V_max = 24.0;
  const RunResult ok = run(sc, sc.runs.at(0), sc.sim);
  EXPECT_FALSE(ok.metrics.funnel_exit.has_value());
  EXPECT_LT(ok.metrics.peak_abs_u1, 2 * sc.plant.K_f * sc.plant.V_max);
}

/// Relative change |a - b| / |b|.
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// Step-size study: the metrics at h and h/2 agree to these tolerances for every run of both
// scenarios (transient horizon 5 s for Sim I, where all its differences are; 20 s for Sim II).
constexpr double kEnergyRelTol = 5e-3;  // int u1^2: the m = n = 1 run oscillates at ~eta1
constexpr double kPeakRelTol = 1e-2;    // peak |u1| sampled at the step points
constexpr double kErrorAbsTol = 2e-5;   // max |e1| after Ts [rad]
constexpr double kEntryAbsTol = 2e-4;   // entry time into [-e_inf, ebar_inf] [s]

void step_study(const char* file, double horizon) {
  const Scenario sc = load(file);
  for (const auto& r : sc.runs) {
    SimOptions coarse = sc.sim, fine = sc.sim;
    coarse.horizon = fine.horizon = horizon;
    coarse.step = 1e-4;
    fine.step = 5e-5;
    fine.output_every = 2 * coarse.output_every;
    const auto a = run(sc, r, coarse).metrics, b = run(sc, r, fine).metrics;
    SCOPED_TRACE(std::string(file) + " " + r.name);
    EXPECT_EQ(a.completed, b.completed);
    EXPECT_EQ(a.funnel_exit.has_value(), b.funnel_exit.has_value());
    EXPECT_LT(rel(a.integral_u1_sq, b.integral_u1_sq), kEnergyRelTol);
    EXPECT_LT(rel(a.peak_abs_u1, b.peak_abs_u1), kPeakRelTol);
    EXPECT_LT(std::fabs(a.max_abs_e1_after_Ts - b.max_abs_e1_after_Ts), kErrorAbsTol);
    if (a.t_enter_residual && b.t_enter_residual) {
      EXPECT_LT(std::fabs(*a.t_enter_residual - *b.t_enter_residual), kEntryAbsTol);
    } else {
      EXPECT_EQ(a.t_enter_residual.has_value(), b.t_enter_residual.has_value());
    }
  }
}

TEST(StepStudy, SimIMetricsConvergedAtTheScenarioStep) { step_study("sim1.toml", 5.0); }
TEST(StepStudy, SimIIMetricsConvergedAtTheScenarioStep) { step_study("sim2.toml", 20.0); }

TEST(StepStudy, TooCoarseAStepIsVisible) {
  // The study can fail: at h = 2e-3 s the m = n = 1 run (oscillating at ~900 rad/s) is not
  // resolved and its control energy is far from the converged value.
  const Scenario sc = load("sim1.toml");
  SimOptions coarse = sc.sim, fine = sc.sim;
  coarse.horizon = fine.horizon = 2.0;
  coarse.step = 2e-3;
  coarse.output_every = 1;
  const auto a = run(sc, sc.runs.at(0), coarse).metrics;
  const auto b = run(sc, sc.runs.at(0), fine).metrics;
  EXPECT_TRUE(!a.completed || rel(a.integral_u1_sq, b.integral_u1_sq) > kEnergyRelTol);
}

TEST(Simulation, DormandPrinceAgreesWithRk4) {
  const Scenario sc = load("sim2.toml");
  SimOptions rk = sc.sim, dp = sc.sim;
  rk.horizon = dp.horizon = 3.0;
  dp.integrator = Integrator::dopri5;
  dp.step = 1e-3;  // maximum step; the controller picks smaller ones
  dp.abs_tol = dp.rel_tol = 1e-9;
  const auto a = run(sc, sc.runs.at(0), rk).metrics;
  const auto b = run(sc, sc.runs.at(0), dp).metrics;
  EXPECT_TRUE(b.completed);
  EXPECT_FALSE(b.funnel_exit.has_value());
  EXPECT_LT(rel(a.integral_u1_sq, b.integral_u1_sq), kEnergyRelTol);
  EXPECT_LT(std::fabs(a.max_abs_e1_after_Ts - b.max_abs_e1_after_Ts), kErrorAbsTol);
  ASSERT_TRUE(a.t_enter_residual && b.t_enter_residual);
  EXPECT_LT(std::fabs(*a.t_enter_residual - *b.t_enter_residual), 2e-3);
}

TEST(Simulation, OptionsAreValidated) {
  SimOptions o;
  o.step = 0;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = SimOptions{};
  o.output_every = 0;
  EXPECT_THROW(validate(o), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
