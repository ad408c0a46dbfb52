// Tests of numeric/claims/theorem1_runs.hpp, (40) and (41) along simulated runs: (40) holds on a
// short Sim I run; each checker on a case where it must fail (a mu3 too small for (40); a run
// whose V stays above the residual level (4) past T1 for (41), with (41)'s bound against
// tools/theorem1_mu3.py); (41) is undecided on a run that starts inside it and loose on a
// far-start run that enters it.
#include "numeric/claims/theorem1_runs.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "numeric/control/scenario.hpp"
#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric::theorem1 {
namespace {

// python3 tools/theorem1_mu3.py (Sim I / II gains, dbar1 = 0.3): mu3 of the corrected (39).
constexpr double kSupTotal = 0.0341007164196276427;

Scenario load(const char* name) {
  return load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/" + name);
}

TEST(Theorem1Runs, AlongRunsFailsWithSmallMu3) {
  const Scenario sc = load("sim1.toml");
  const RunSpec& spec = sc.runs.at(0);
  SimOptions o = sc.sim;
  o.horizon = 3.0;
  const RunResult res = simulate(make_law(spec), sc.plant, spec.funnel, sc.x1_0, sc.x2_0, o);
  const std::vector<RunEvidence> runs{{"sim1", &spec, &res}};
  const auto ok = check_40_along_runs(runs, {sc.plant}, {kSupTotal}, 0.5);
  EXPECT_EQ(ok.verdict, Verdict::holds);
  EXPECT_LT(ok.tight["largest_mu3_run_over_mu3_39"].get<double>(), 1.0);
  const auto bad = check_40_along_runs(runs, {sc.plant}, {1e-9}, 0.5);
  EXPECT_EQ(bad.verdict, Verdict::fails);
}

TEST(Theorem1Runs, Residual41FailsForLateRun) {
  const Scenario sc = load("sim1.toml");
  const RunSpec& spec = sc.runs.at(0);
  // V = w1^2/2 = 2 > the residual level 0.737 until t = 900 s, beyond T1 (~207 s): must fail.
  RunResult late;
  for (int i = 0; i <= 1000; ++i) {
    Sample s{};
    s.t = i;
    s.omega_hat = sc.plant.d_amp;
    s.w1 = i < 900 ? 2.0 : 0.01;
    s.eta1 = 1;
    late.samples.push_back(s);
  }
  const auto bad = check_41({{"sim1", &spec, &late}}, {sc.plant}, {kSupTotal}, 0.5, 0.05);
  EXPECT_EQ(bad.verdict, Verdict::fails);
  EXPECT_NEAR(bad.witness["residual_bound_41"].get<double>(), 1.21412858485296238, 1e-12);
  SimOptions o = sc.sim;
  o.horizon = 3.0;
  const RunResult res = simulate(make_law(spec), sc.plant, spec.funnel, sc.x1_0, sc.x2_0, o);
  // The Sim I run starts inside (41): no entry time, nothing measured against T1.
  const auto inside = check_41({{"sim1", &spec, &res}}, {sc.plant}, {kSupTotal}, 0.5, 0.25);
  EXPECT_EQ(inside.verdict, Verdict::undecided) << inside.evidence;
  EXPECT_TRUE(inside.worst["t_states_enter_41"].is_null());
}

TEST(Theorem1Runs, Residual41IsLooseOnlyWithAMeasuredEntry) {
  // A far-start run (|zeta_i(0)| >= 2 > the bound 1.21) enters (41) within the horizon: loose,
  // with the entry time against T1.
  const Scenario far = far_start_scenario(load("sim1.toml"), 7, 1);
  const RunSpec& spec = far.runs.at(0);
  const RunResult res =
      simulate(make_law(spec), far.plant, spec.funnel, far.x1_0, far.x2_0, far.sim);
  const auto r = check_41({{far.name, &spec, &res}}, {far.plant}, {kSupTotal}, 0.5, 0.25);
  EXPECT_EQ(r.verdict, Verdict::loose) << r.evidence;
  ASSERT_FALSE(r.tight.is_null());
  EXPECT_GT(r.worst["max_abs_w_zeta_0"].get<double>(), r.worst["residual_bound_41"].get<double>());
  const double t_enter = r.tight["t_states_enter_41"].get<double>();
  EXPECT_GT(t_enter, 0.0);
  EXPECT_LT(t_enter, r.tight["T1"].get<double>());
}

}  // namespace
}  // namespace ppfxt::numeric::theorem1
