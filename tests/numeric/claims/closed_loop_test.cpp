// Tests of numeric/claims/closed_loop.hpp: each checker on runs where it must hold and on runs
// where it must fail, the (40) rates for the Sim I gains, and the registered claims.
#include "numeric/claims/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "numeric/claims/all_claims.hpp"
#include "numeric/control/overshoot.hpp"

namespace ppfxt::numeric {
namespace {

Scenario load(const char* name) {
  return load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/" + name);
}

RunResult run(const Scenario& sc, const RunSpec& r, double horizon) {
  SimOptions o = sc.sim;
  o.horizon = horizon;
  return simulate(make_law(r), sc.plant, r.funnel, sc.x1_0, sc.x2_0, o);
}

TEST(ClosedLoopClaims, FunnelCheckerCatchesExit) {
  const Scenario sc = load("sim2.toml");
  const RunSpec& good = sc.runs.at(0);
  const RunResult ok = run(sc, good, 5.0);
  EXPECT_EQ(check_funnel_runs({{"sim2", &good, &ok}}).verdict, Verdict::holds);

  RunSpec bad = good;
  bad.name = "bad_gains";
  bad.proposed.k1f = bad.proposed.k2f = bad.proposed.mu_f = 0.01;
  bad.proposed.k21 = bad.proposed.k22 = 0.05;
  const RunResult left = run(sc, bad, 5.0);
  const ClaimResult r = check_funnel_runs({{"sim2", &good, &ok}, {"sim2", &bad, &left}});
  EXPECT_EQ(r.verdict, Verdict::fails);
  EXPECT_EQ(r.witness["run"], "sim2/bad_gains");
  ASSERT_TRUE(r.witness.contains("exit"));
  EXPECT_GT(r.witness["exit"]["t"].get<double>(), 0.0);
  EXPECT_TRUE(r.witness["exit"].contains("x1"));
}

TEST(ClosedLoopClaims, FunnelCheckerCatchesResidualViolation) {
  // The law without PF stays finite but does not meet [-e_inf, ebar_inf] after Ts.
  const Scenario sc = load("sim2.toml");
  const RunSpec& nopf = sc.runs.at(1);
  const RunResult res = run(sc, nopf, 5.0);
  EXPECT_EQ(check_funnel_runs({{"sim2", &nopf, &res}}).verdict, Verdict::fails);
}

TEST(ClosedLoopClaims, EffortCheckerFailsWithoutGain) {
  const Scenario sc = load("sim1.toml");
  const RunSpec& m1 = sc.runs.at(0);  // m = n = 1
  const RunSpec& m7 = sc.runs.at(3);  // m = n = 1/7
  const RunSpec& classical = sc.runs.at(4);
  ASSERT_EQ(classical.proposed.ubf, lemmas::UbfVariant::ppc);
  const RunResult r1 = run(sc, m1, 5.0), r7 = run(sc, m7, 5.0), rc = run(sc, classical, 5.0);
  const RunEvidence c{"sim1", &classical, &rc};
  // m = n = 1 alone costs more than the classical barrier: the claim cannot be shown with it.
  const ClaimResult bad = check_control_effort({{"sim1", &m1, &r1}}, c);
  EXPECT_EQ(bad.verdict, Verdict::fails);
  const ClaimResult good = check_control_effort({{"sim1", &m1, &r1}, {"sim1", &m7, &r7}}, c);
  EXPECT_EQ(good.verdict, Verdict::holds);
  EXPECT_EQ(good.tight["m"], "1/7");
  EXPECT_LT(good.tight["energy_ratio_to_classical"].get<double>(), 1.0);
}

/// e1(t) = e0 (1 - t/t1) for t < t1, then a far-side bump of height `peak` over [t1, t1 + 1]
/// (sin^2 shape), then 0: 2 ms samples as a run records them.
RunResult bump_run(double e0, double peak) {
  RunResult r;
  constexpr double kDt = 2e-3, kT1 = 0.5, kEnd = 3.0;
  for (int i = 0; i * kDt <= kEnd; ++i) {
    const double t = i * kDt;
    Sample x{};
    x.t = t;
    const double u = t - kT1;
    x.e1 = t < kT1 ? e0 * (1 - t / kT1)
                   : (u < 1 ? -std::copysign(peak, e0) * std::pow(std::sin(M_PI * u), 2) : 0.0);
    r.samples.push_back(x);
  }
  return r;
}

TEST(ClosedLoopClaims, OvershootCheckerCatchesLarger) {
  const Scenario sc = load("sim2.toml");
  const RunSpec& mine = sc.runs.at(0);
  const RunSpec& other = sc.runs.at(2);
  const RunResult small = bump_run(-0.24, 0.002), large = bump_run(-0.24, 0.005);
  // The proposed law overshooting more than a comparison law must fail.
  const ClaimResult bad =
      check_small_overshoot({"sim2", &mine, &large}, {{"sim2", &other, &small}}, 1.0);
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  ASSERT_FALSE(bad.witness.is_null());
  EXPECT_NEAR(bad.witness["proposed"]["approach_overshoot"].get<double>(), 0.005, 1e-9);
  // Equal overshoot is not "better" either.
  EXPECT_EQ(check_small_overshoot({"sim2", &mine, &small}, {{"sim2", &other, &small}}, 1.0).verdict,
            Verdict::fails);
  const ClaimResult good =
      check_small_overshoot({"sim2", &mine, &small}, {{"sim2", &other, &large}}, 1.0);
  EXPECT_EQ(good.verdict, Verdict::holds) << good.evidence;
  // 5 mrad peak against ebar_inf = 10 mrad: not past the funnel's final value.
  EXPECT_EQ(good.worst["runs"][1]["past_final_value"].get<double>(), 0.0);
}

TEST(ClosedLoopClaims, NoPfApproachTurnsBeforeItCrossesZero) {
  // Sim II's run without PF approaches 0 from below and turns back before reaching it; it first
  // crosses 0 seconds later, inside its steady oscillation. The approach's overshoot is 0, not
  // the far-side peak of that later excursion (about 3.645 mrad, which the measure took before).
  const Scenario sc = load("sim2.toml");
  const RunSpec& nopf = sc.runs.at(1);
  ASSERT_EQ(nopf.kind, LawKind::proposed_no_pf);
  const RunResult res = run(sc, nopf, sc.sim.horizon);
  const auto& f = nopf.funnel.params;
  const Overshoot o = measure_overshoot(res.samples, f.einf_l, f.einf_u, 10.0);
  ASSERT_LT(o.e0, 0.0);
  EXPECT_TRUE(o.turned);
  EXPECT_FALSE(o.crossed);
  EXPECT_EQ(o.peak, 0.0);
  EXPECT_LT(o.e1_turn, 0.0);
  // The first zero crossing and the far-side peak of the excursion that follows it.
  std::size_t k = 0;
  while (k < res.samples.size() && res.samples[k].e1 < 0) ++k;
  ASSERT_LT(k, res.samples.size());
  EXPECT_GT(res.samples[k].t, o.t_turn + 1.0);
  double later = 0;
  for (std::size_t i = k; i < res.samples.size() && res.samples[i].e1 >= 0; ++i) {
    later = std::max(later, res.samples[i].e1);
  }
  EXPECT_GT(later, 1e-3);
  EXPECT_NE(o.peak, later);
  // The oscillation is reported apart: at least that later excursion, inside the funnel's end.
  EXPECT_GT(o.oscillation, 0.0);
  EXPECT_LE(o.window_from, o.window_to);
}

TEST(ClosedLoopClaims, LyapunovRatesForSimIGains) {
  const Scenario sc = load("sim1.toml");
  const auto s = lyapunov_rates(sc.runs.at(0).proposed, 0.5);
  // c(p) = {1/1.6 - 1/2, 2/1.6, 0.6/1.6, 1.2/1.6, 0.1/2} -> 0.05;  mu1 = 2^0.8 * 0.05
  // c(q) = {1.5/(8/3) - 1/2, 6/(8/3), 2.5/(8/3), 10/(8/3), (5/3)/(8/3)} -> 0.0625;
  // mu2 = 5^(-1/3) 2^(4/3) 0.0625 (python3: 2**0.8*0.05, 5**(-1/3)*2**(4/3)*0.0625)
  EXPECT_NEAR(s.mu1, 0.08705505632961241, 1e-15);
  EXPECT_NEAR(s.mu2, 0.09210078746600968, 1e-15);
  EXPECT_DOUBLE_EQ(s.p, 0.8);
  EXPECT_NEAR(s.q, 4.0 / 3, 1e-15);
  ProposedLawParams weak = sc.runs.at(0).proposed;
  weak.k11 = 0.7;  // k11/(1+p) - 1/2 < 0: (39) has no negative zeta1 term
  EXPECT_THROW(lyapunov_rates(weak, 0.5), std::domain_error);
}

// python3 tools/theorem1_mu3.py (Sim I / II gains, dbar1 = 0.3): mu3 of the corrected (39).
constexpr double kSupTotal = 0.0341007164196276427;

TEST(ClosedLoopClaims, SettlingFailsWhenEntryIsAfterT1) {
  const Scenario sc = load("sim1.toml");
  const RunSpec& spec = sc.runs.at(3);
  // A synthetic run whose V = w1^2/2 = 2 stays above the residual level 0.737 until t = 900 s,
  // far beyond T1 (~207 s), through the registered path (mu3 of the corrected (39)): must fail.
  RunResult late;
  for (int i = 0; i <= 1000; ++i) {
    Sample s{};
    s.t = i;
    s.omega_hat = sc.plant.d_amp;
    s.w1 = i < 900 ? 2.0 : 0.01;
    late.samples.push_back(s);
  }
  const ClaimResult r =
      check_settling_bound({{"sim1", &spec, &late}}, sc.plant.d_amp, 0.5, {kSupTotal});
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_EQ(r.witness["t_enter"].get<double>(), 900.0);
  EXPECT_EQ(r.witness["t_last_outside"].get<double>(), 899.0);
  EXPECT_GT(r.witness["t_last_outside"].get<double>(), r.witness["T1"].get<double>());
  EXPECT_LT(r.witness["T1"].get<double>(), 899.0);
}

TEST(ClosedLoopClaims, SettlingIsUndecidedForRunsStartingInside) {
  // The Sim I run starts inside the residual set (V0 = 0.128 < 0.737): no entry time, and so
  // nothing measured against T1.
  const Scenario sc = load("sim1.toml");
  const RunSpec& spec = sc.runs.at(3);
  const RunResult real = run(sc, spec, 5.0);
  const ClaimResult r =
      check_settling_bound({{"sim1", &spec, &real}}, sc.plant.d_amp, 0.5, {kSupTotal});
  EXPECT_EQ(r.verdict, Verdict::undecided) << r.evidence;
  EXPECT_TRUE(r.tight.is_null());
  EXPECT_EQ(r.worst["status"], "inside from the start");
  EXPECT_TRUE(r.worst["t_enter"].is_null());
}

TEST(ClosedLoopClaims, SettlingIsLooseOnlyWithAMeasuredEntry) {
  // A far-start run (Omega_hat(0), zeta(0) drawn) starts well outside the residual set and
  // enters it within the horizon: loose, with the entry time and T1 both in the result.
  const Scenario sc = load("sim1.toml");
  const Scenario far = far_start_scenario(sc, 7, 1);
  ASSERT_EQ(far.runs.size(), 1u);
  const RunSpec& spec = far.runs[0];
  EXPECT_GE(spec.proposed.omega_hat_0, kFarOmegaLo);
  EXPECT_LE(spec.proposed.omega_hat_0, kFarOmegaHi);
  EXPECT_GE(std::abs(spec.proposed.zeta1_0), kFarZetaLo);
  EXPECT_EQ(spec.name, sc.runs.at(0).name + "_far0");
  const RunResult res = run(far, spec, far.sim.horizon);
  const ClaimResult r =
      check_settling_bound({{far.name, &spec, &res}}, sc.plant.d_amp, 0.5, {kSupTotal});
  EXPECT_EQ(r.verdict, Verdict::loose) << r.evidence;
  ASSERT_FALSE(r.tight.is_null());
  const double t_enter = r.tight["t_enter"].get<double>(), T1 = r.tight["T1"].get<double>();
  EXPECT_GT(t_enter, 0.0);
  EXPECT_GT(T1, kLooseFactor * t_enter);
  EXPECT_GT(r.worst["V0_over_residual_level"].get<double>(), 2.0);
  // The draws are a function of the seed: the same seed, the same start.
  EXPECT_EQ(far_start_scenario(sc, 7, 1).runs[0].proposed.omega_hat_0, spec.proposed.omega_hat_0);
  EXPECT_NE(far_start_scenario(sc, 8, 1).runs[0].proposed.omega_hat_0, spec.proposed.omega_hat_0);
}

TEST(ClosedLoopClaims, RegisteredClaimsRunOnTheShippedScenarios) {
  Registry reg;
  register_closed_loop_claims(reg);
  const auto records = reg.run(RunContext{});
  ASSERT_EQ(records.size(), 6u);
  for (const auto& rec : records) {
    SCOPED_TRACE(rec.spec->id);
    EXPECT_FALSE(rec.result.evidence.empty());
    EXPECT_GT(rec.result.samples, 0u);
  }
  EXPECT_EQ(records[0].spec->id, "theorem1.funnel");
  EXPECT_EQ(records[0].result.verdict, Verdict::holds) << records[0].result.evidence;
  EXPECT_EQ(records[1].result.verdict, Verdict::holds) << records[1].result.evidence;
}

}  // namespace
}  // namespace ppfxt::numeric
