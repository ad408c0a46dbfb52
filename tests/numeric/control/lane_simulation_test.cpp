// Tests of numeric/control/lane_simulation: a lane's metrics against simulate_metrics of its run
// within the stated bounds (for every law and every width the processor has), and the bounds
// tight enough to catch a wrong formula; every width giving the same bits; a lane's result
// independent of its group; the runs
// the lane step cannot follow (a stage that needs a smaller step, the Dormand-Prince integrator, a
// saturated actuator) simulated by the scalar step bit for bit; the precondition and the --lanes
// names.
#include "numeric/control/lane_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "numeric/control/montecarlo.hpp"

namespace ppfxt::numeric {
namespace {

// A lane differs from the scalar step only by SLEEF's elementary functions for the law and the
// plant (within 1 ulp, where libm's are within 1 ulp too) and by the shared root of two powers
// (SignedPowerOps<Lane>), and the closed loop carries such differences along without growing them
// much: over
// Sim II's campaign runs the largest relative differences seen were 2e-7 (int u1^2), 3e-6 (peak
// |u1|, sampled where the differentiator switches) and 1e-7 (max |e1| after Ts), entry times
// equal. The bounds sit between that and the step-size study's own tolerances
// (tests/numeric/control/simulation_test.cpp: 5e-3, 1e-2, 2e-5 rad, 2e-4 s), which say how well
// RK4 at h = 1e-4 s gets these numbers at all: a lane is 100 times closer to the scalar step.
constexpr double kLaneEnergyRel = 5e-5;  ///< int u1^2, relative
constexpr double kLanePeakRel = 1e-4;    ///< peak |u1|, relative
constexpr double kLaneErrorAbs = 2e-7;   ///< max |e1| after Ts [rad]
constexpr double kLaneEntryAbs = 2e-4;   ///< entry time into the residual band, exit times [s]
constexpr double kLaneRowE1Abs = 1e-6;   ///< e1 of each stored row [rad]

std::string sim2_text() {
  std::ifstream in(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// sim2.toml with the horizon `horizon` and `edit` applied (old -> new, once).
Scenario sim2_with(const std::string& horizon, const std::string& old_text = "",
                   const std::string& new_text = "") {
  std::string t = sim2_text();
  const auto h = t.find("horizon = 20.0");
  EXPECT_NE(h, std::string::npos);
  t.replace(h, std::string("horizon = 20.0").size(), "horizon = " + horizon);
  if (!old_text.empty()) {
    const auto at = t.find(old_text);
    EXPECT_NE(at, std::string::npos) << old_text;
    t.replace(at, old_text.size(), new_text);
  }
  return parse_scenario(t, "sim2_lanes.toml");
}

/// The campaign runs [first, first + n) of one law, held for simulate_metrics_lanes.
struct Runs {
  std::vector<MonteCarloDraw> draws;
  std::vector<RunSpec> specs;
  std::vector<Law> laws;
  std::vector<SimOptions> options;
  std::vector<std::vector<Sample>> rows;
  std::vector<SampleSink> sinks;
  std::vector<LaneRun> runs;

  Runs(const Scenario& sc, const RunSpec& law, std::uint64_t seed,
       const std::vector<std::uint64_t>& index) {
    const std::size_t n = index.size();
    draws.reserve(n), specs.reserve(n), laws.reserve(n), options.reserve(n);
    rows.resize(n);
    sinks.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      draws.push_back(draw_run(sc, seed, index[k]));
      specs.push_back(run_spec_for(sc, law, draws[k]));
      laws.push_back(make_law(specs[k]));
      options.push_back(sc.sim);
      options[k].noise = draws[k].noise;
      auto* out = &rows[k];
      sinks.emplace_back([out](const Sample& s) { out->push_back(s); });
    }
    for (std::size_t k = 0; k < n; ++k) {
      runs.push_back(LaneRun{&laws[k], &draws[k].plant, &specs[k].funnel, draws[k].x1_0,
                             draws[k].x2_0, &options[k], &sinks[k]});
    }
  }
};

double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

/// Where a lane's metrics leave the bounds against the scalar run's ("" when they do not).
std::string lane_mismatch(const RunMetrics& a, const RunMetrics& s) {
  std::ostringstream why;
  if (a.completed != s.completed) why << " completed";
  if (a.funnel_exit.has_value() != s.funnel_exit.has_value()) {
    why << " funnel_exit";
  } else if (a.funnel_exit && std::fabs(a.funnel_exit->t - s.funnel_exit->t) > kLaneEntryAbs) {
    why << " funnel_exit.t " << a.funnel_exit->t << " " << s.funnel_exit->t;
  }
  if (a.law_failure.has_value() != s.law_failure.has_value()) why << " law_failure";
  if (rel(a.integral_u1_sq, s.integral_u1_sq) > kLaneEnergyRel) {
    why << " int u1^2 " << rel(a.integral_u1_sq, s.integral_u1_sq);
  }
  if (rel(a.peak_abs_u1, s.peak_abs_u1) > kLanePeakRel) {
    why << " peak |u1| " << rel(a.peak_abs_u1, s.peak_abs_u1);
  }
  if (std::fabs(a.max_abs_e1_after_Ts - s.max_abs_e1_after_Ts) > kLaneErrorAbs) {
    why << " max |e1| after Ts " << std::fabs(a.max_abs_e1_after_Ts - s.max_abs_e1_after_Ts);
  }
  if (a.t_enter_residual.has_value() != s.t_enter_residual.has_value()) {
    why << " t_enter_residual";
  } else if (a.t_enter_residual &&
             std::fabs(*a.t_enter_residual - *s.t_enter_residual) > kLaneEntryAbs) {
    why << " t_enter_residual " << *a.t_enter_residual << " " << *s.t_enter_residual;
  }
  if (a.steps != s.steps && a.completed) why << " steps";
  return why.str();
}

/// Every width this processor runs: avx512, avx2 where it has them, and off (one lane).
std::vector<LaneIsa> available_isas() {
  std::vector<LaneIsa> out;
  for (LaneIsa isa : {LaneIsa::avx512, LaneIsa::avx2, LaneIsa::off}) {
    try {
      out.push_back(resolve_lane_isa(isa));
    } catch (const std::invalid_argument&) {
    }
  }
  return out;
}

TEST(LaneSimulation, EveryLawsLanesAreItsScalarRunsWithinTheStatedBounds) {
  const auto isas = available_isas();
  // 2.5 s: past Ts = 1.2 s, the no-PF law's funnel exit (about 0.2 s) and the settling of all.
  const Scenario sc = sim2_with("2.5");
  for (LaneIsa isa : isas) {
    const std::size_t width = static_cast<std::size_t>(lane_width(isa));
    std::vector<std::uint64_t> index;
    for (std::uint64_t i = 0; i < width; ++i) index.push_back(i);
    for (const RunSpec* law : campaign_laws(sc)) {
      SCOPED_TRACE(std::string(lane_isa_name(isa)) + " " + law->name);
      Runs r(sc, *law, 20261221, index);
      const std::vector<LaneRunResult> got = simulate_metrics_lanes(r.runs, isa);
      ASSERT_EQ(got.size(), width);
      for (std::size_t k = 0; k < width; ++k) {
        SCOPED_TRACE("run " + std::to_string(k));
        EXPECT_TRUE(got[k].in_lanes);
        std::vector<Sample> scalar_rows;
        const SampleSink keep = [&](const Sample& s) { scalar_rows.push_back(s); };
        const RunMetrics s = simulate_metrics(r.laws[k], r.draws[k].plant, r.specs[k].funnel,
                                              r.draws[k].x1_0, r.draws[k].x2_0, r.options[k], keep);
        EXPECT_EQ(lane_mismatch(got[k].metrics, s), "");
        EXPECT_EQ(got[k].metrics.rhs_calls, s.rhs_calls);
        ASSERT_EQ(r.rows[k].size(), scalar_rows.size());
        for (std::size_t j = 0; j < scalar_rows.size(); ++j) {
          ASSERT_EQ(r.rows[k][j].t, scalar_rows[j].t);
          ASSERT_NEAR(r.rows[k][j].e1, scalar_rows[j].e1, kLaneRowE1Abs)
              << "t " << scalar_rows[j].t;
        }
      }
    }
  }
}

TEST(LaneSimulation, EveryWidthGivesTheSameBits) {
  // 8 runs of each law at every width (one group of 8, two of 4, eight of 1): the metrics and
  // every stored row are the same bits, as the campaign's records must be for any --lanes.
  const Scenario sc = sim2_with("1.5");
  const std::vector<std::uint64_t> index{0, 1, 2, 3, 4, 5, 6, 7};
  const auto isas = available_isas();
  ASSERT_EQ(isas.back(), LaneIsa::off);
  for (const RunSpec* law : campaign_laws(sc)) {
    SCOPED_TRACE(law->name);
    Runs one(sc, *law, 20261225, index);
    std::vector<RunMetrics> want;
    for (const LaneRun& r : one.runs) {
      const auto got = simulate_metrics_lanes({r}, LaneIsa::off);
      EXPECT_TRUE(got[0].in_lanes);
      want.push_back(got[0].metrics);
    }
    for (LaneIsa isa : isas) {
      SCOPED_TRACE(std::string(lane_isa_name(isa)));
      const std::size_t width = static_cast<std::size_t>(lane_width(isa));
      Runs r(sc, *law, 20261225, index);
      for (std::size_t first = 0; first < index.size(); first += width) {
        const std::vector<LaneRun> group(r.runs.begin() + first, r.runs.begin() + first + width);
        const auto got = simulate_metrics_lanes(group, isa);
        for (std::size_t k = 0; k < width; ++k) {
          const RunMetrics& a = got[k].metrics;
          const RunMetrics& b = want[first + k];
          SCOPED_TRACE("run " + std::to_string(first + k));
          EXPECT_EQ(a.integral_u1_sq, b.integral_u1_sq);
          EXPECT_EQ(a.peak_abs_u1, b.peak_abs_u1);
          EXPECT_EQ(a.max_abs_e1_after_Ts, b.max_abs_e1_after_Ts);
          EXPECT_EQ(a.t_enter_residual, b.t_enter_residual);
          EXPECT_EQ(a.funnel_exit.has_value(), b.funnel_exit.has_value());
          if (a.funnel_exit && b.funnel_exit) {
            EXPECT_EQ(a.funnel_exit->t, b.funnel_exit->t);
          }
          EXPECT_EQ(a.steps, b.steps);
        }
      }
      for (std::size_t k = 0; k < index.size(); ++k) {
        ASSERT_EQ(r.rows[k].size(), one.rows[k].size()) << "run " << k;
        for (std::size_t j = 0; j < r.rows[k].size(); ++j) {
          const Sample &a = r.rows[k][j], &b = one.rows[k][j];
          ASSERT_EQ(a.e1, b.e1) << "run " << k << " t " << a.t;
          ASSERT_EQ(a.u1, b.u1) << "run " << k << " t " << a.t;
          ASSERT_EQ(a.eta1, b.eta1) << "run " << k << " t " << a.t;
          ASSERT_EQ(a.omega_hat, b.omega_hat) << "run " << k << " t " << a.t;
        }
      }
    }
  }
}

TEST(LaneSimulation, TheBoundsCatchALawOffByOnePartInAThousand) {
  // The comparison above must be able to fail: the same runs against a scalar law whose k11 is
  // 0.1 % larger leave the bounds.
  const auto isas = available_isas();
  const Scenario sc = sim2_with("2.5");
  const RunSpec& law = *campaign_laws(sc).front();
  ASSERT_EQ(law.kind, LawKind::proposed);
  Runs r(sc, law, 20261221, {0, 1});
  const std::vector<LaneRunResult> got = simulate_metrics_lanes(r.runs, isas.front());
  for (std::size_t k = 0; k < 2; ++k) {
    RunSpec off = r.specs[k];
    off.proposed.k11 *= 1.001;
    const RunMetrics s =
        simulate_metrics(make_law(off), r.draws[k].plant, off.funnel, r.draws[k].x1_0,
                         r.draws[k].x2_0, r.options[k], SampleSink([](const Sample&) {}));
    EXPECT_NE(lane_mismatch(got[k].metrics, s), "") << "run " << k;
  }
}

TEST(LaneSimulation, ARunsResultDoesNotDependOnTheRunsItIsGroupedWith) {
  const auto isas = available_isas();
  const Scenario sc = sim2_with("1.5");
  const RunSpec& law = *campaign_laws(sc).front();
  Runs a(sc, law, 3, {0, 1, 2, 3}), b(sc, law, 3, {2}), c(sc, law, 3, {3, 2, 9});
  const auto ra = simulate_metrics_lanes(a.runs, isas.front());
  const auto rb = simulate_metrics_lanes(b.runs, isas.front());
  const auto rc = simulate_metrics_lanes(c.runs, isas.front());
  for (const auto* other : {&rb[0], &rc[1]}) {
    EXPECT_EQ(other->metrics.integral_u1_sq, ra[2].metrics.integral_u1_sq);
    EXPECT_EQ(other->metrics.peak_abs_u1, ra[2].metrics.peak_abs_u1);
    EXPECT_EQ(other->metrics.max_abs_e1_after_Ts, ra[2].metrics.max_abs_e1_after_Ts);
    EXPECT_EQ(other->metrics.t_enter_residual, ra[2].metrics.t_enter_residual);
  }
  EXPECT_EQ(b.rows[0].size(), a.rows[2].size());
  for (std::size_t j = 0; j < b.rows[0].size(); ++j) ASSERT_EQ(b.rows[0][j].e1, a.rows[2][j].e1);
  // ... and it is its own run's: run 3 is not run 2.
  EXPECT_NE(rc[0].metrics.integral_u1_sq, ra[2].metrics.integral_u1_sq);
}

TEST(LaneSimulation, ARunWhoseStageNeedsASmallerStepIsTheScalarRunBitForBit) {
  const auto isas = available_isas();
  // A disturbance 100 times the paper's drives e1 out of the funnel: some runs leave it at a
  // step point (they stop there, in their lanes), one needs a halved step on the way (the
  // scalar step's retry): it leaves the lanes, and simulate_metrics must then be its result.
  const Scenario sc =
      sim2_with("1.5", "d_amp = { dist = \"normal\", mean = 0.3, sd = 0.05, lo = 0.15, hi = 0.45 }",
                "d_amp = { dist = \"uniform\", lo = 30.0, hi = 30.1 }");
  const RunSpec& law = *campaign_laws(sc).front();
  Runs r(sc, law, 20261221, {0, 1, 2, 3});
  const auto got = simulate_metrics_lanes(r.runs, isas.front());
  int diverted = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    const RunMetrics s =
        simulate_metrics(r.laws[k], r.draws[k].plant, r.specs[k].funnel, r.draws[k].x1_0,
                         r.draws[k].x2_0, r.options[k], SampleSink([](const Sample&) {}));
    if (got[k].in_lanes) {
      EXPECT_EQ(s.halvings, 0u) << "run " << k << " needed halved steps but stayed in its lane";
      EXPECT_EQ(lane_mismatch(got[k].metrics, s), "") << "run " << k;
      continue;
    }
    ++diverted;
    EXPECT_GT(s.halvings, 0u);
    EXPECT_EQ(got[k].metrics.integral_u1_sq, s.integral_u1_sq);
    EXPECT_EQ(got[k].metrics.halvings, s.halvings);
    EXPECT_EQ(got[k].metrics.max_abs_e1_after_Ts, s.max_abs_e1_after_Ts);
  }
  EXPECT_GT(diverted, 0) << "no run needed a smaller step: the case does not test the diversion";
}

TEST(LaneSimulation, RunsTheLaneStepDoesNotCoverTakeTheScalarStep) {
  const Scenario dopri = sim2_with("0.3", "integrator = \"rk4\"", "integrator = \"dopri5\"");
  const Scenario saturated = sim2_with("0.3", "saturate = false", "saturate = true");
  for (const Scenario* sc : {&dopri, &saturated}) {
    const RunSpec& law = *campaign_laws(*sc).front();
    Runs r(*sc, law, 5, {0, 1});
    EXPECT_FALSE(lane_step_applies(r.laws[0], r.draws[0].plant, r.options[0]));
    const auto got = simulate_metrics_lanes(r.runs, LaneIsa::automatic);
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_FALSE(got[k].in_lanes);
      const RunMetrics s =
          simulate_metrics(r.laws[k], r.draws[k].plant, r.specs[k].funnel, r.draws[k].x1_0,
                           r.draws[k].x2_0, r.options[k], SampleSink([](const Sample&) {}));
      EXPECT_EQ(got[k].metrics.integral_u1_sq, s.integral_u1_sq);
    }
  }
}

TEST(LaneSimulation, TheCampaignsTablesChangeNoRunAndAreCheckedAgainstTheirRuns) {
  const auto isas = available_isas();
  const Scenario sc = sim2_with("0.3");
  const RunSpec& law = *campaign_laws(sc).front();
  Runs plain(sc, law, 11, {0, 1, 2}), tabled(sc, law, 11, {0, 1, 2});
  ASSERT_TRUE(plain.options[0].noise.active()) << "the case needs Sim II's noise";
  std::vector<NoiseTable> noise;
  for (const SimOptions& o : tabled.options) noise.emplace_back(o.noise, sc.sim.horizon);
  const ReferenceTable reference(law_reference(tabled.laws[0]), sc.sim.step, sc.sim.rk4_steps());
  for (std::size_t k = 0; k < tabled.runs.size(); ++k) {
    tabled.runs[k].noise_table = &noise[k];
    tabled.runs[k].reference_table = &reference;
  }
  const auto a = simulate_metrics_lanes(plain.runs, isas.front());
  const auto b = simulate_metrics_lanes(tabled.runs, isas.front());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].metrics.integral_u1_sq, b[k].metrics.integral_u1_sq) << k;
    EXPECT_EQ(a[k].metrics.peak_abs_u1, b[k].metrics.peak_abs_u1) << k;
    ASSERT_EQ(plain.rows[k].size(), tabled.rows[k].size());
    for (std::size_t j = 0; j < plain.rows[k].size(); ++j) {
      ASSERT_EQ(plain.rows[k][j].e1, tabled.rows[k][j].e1) << k << " " << j;
      ASSERT_EQ(plain.rows[k][j].x1d, tabled.rows[k][j].x1d) << k << " " << j;
    }
  }
  // Run 1's noise table given to run 0, and a table of another reference: refused.
  Runs swapped(sc, law, 11, {0, 1});
  swapped.runs[0].noise_table = &noise[1];
  EXPECT_THROW(simulate_metrics_lanes(swapped.runs, isas.front()), std::logic_error);
  Reference shifted = law_reference(tabled.laws[0]);
  shifted.phase += 0.1;
  const ReferenceTable wrong(shifted, sc.sim.step, sc.sim.rk4_steps());
  Runs other(sc, law, 11, {0, 1});
  for (LaneRun& r : other.runs) r.reference_table = &wrong;
  EXPECT_THROW(simulate_metrics_lanes(other.runs, isas.front()), std::logic_error);
  other.runs[0].reference_table = &reference;  // two tables in one group
  EXPECT_THROW(simulate_metrics_lanes(other.runs, isas.front()), std::logic_error);
}

TEST(LaneSimulation, RefusesRunsOfDifferentLaws) {
  const Scenario sc = sim2_with("0.3");
  const auto laws = campaign_laws(sc);
  ASSERT_GE(laws.size(), 3u);
  Runs a(sc, *laws[0], 5, {0}), b(sc, *laws[2], 5, {1});
  std::vector<LaneRun> mixed{a.runs[0], b.runs[0]};
  EXPECT_THROW(simulate_metrics_lanes(mixed, LaneIsa::automatic), std::logic_error);
}

TEST(LaneIsaNames, ParseResolveAndWidth) {
  EXPECT_EQ(parse_lane_isa("auto", "--lanes"), LaneIsa::automatic);
  EXPECT_EQ(parse_lane_isa("avx512", "--lanes"), LaneIsa::avx512);
  EXPECT_EQ(parse_lane_isa("avx2", "--lanes"), LaneIsa::avx2);
  EXPECT_EQ(parse_lane_isa("off", "--lanes"), LaneIsa::off);
  try {
    parse_lane_isa("sse", "--lanes");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--lanes"), std::string::npos);
  }
  EXPECT_EQ(resolve_lane_isa(LaneIsa::off), LaneIsa::off);
  EXPECT_NE(resolve_lane_isa(LaneIsa::automatic), LaneIsa::automatic);
  EXPECT_EQ(lane_width(LaneIsa::avx512), 8);
  EXPECT_EQ(lane_width(LaneIsa::avx2), 4);
  EXPECT_EQ(lane_width(LaneIsa::off), 1);
  for (LaneIsa isa : {LaneIsa::automatic, LaneIsa::avx512, LaneIsa::avx2, LaneIsa::off}) {
    EXPECT_EQ(parse_lane_isa(lane_isa_name(isa), "--lanes"), isa);
  }
}

TEST(LaneIsaNames, TheEnvironmentCapsAutomaticOnly) {
  const char* old = std::getenv(kLaneIsaCapVariable);
  const std::string saved = old ? old : "";
  ::setenv(kLaneIsaCapVariable, "off", 1);
  EXPECT_EQ(resolve_lane_isa(LaneIsa::automatic), LaneIsa::off);
  ::setenv(kLaneIsaCapVariable, "auto", 1);
  EXPECT_NE(resolve_lane_isa(LaneIsa::automatic), LaneIsa::automatic);
  ::setenv(kLaneIsaCapVariable, "sse", 1);
  try {
    resolve_lane_isa(LaneIsa::automatic);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(kLaneIsaCapVariable), std::string::npos) << e.what();
  }
  // An explicit request is not capped.
  EXPECT_EQ(resolve_lane_isa(LaneIsa::off), LaneIsa::off);
  if (old) {
    ::setenv(kLaneIsaCapVariable, saved.c_str(), 1);
  } else {
    ::unsetenv(kLaneIsaCapVariable);
  }
}

}  // namespace
}  // namespace ppfxt::numeric
