// Tests of numeric/control/montecarlo: the statistics against known values (Clopper-Pearson from
// tools/tabulate_clopper_pearson.py, mpmath at 40 digits; type-7 quantiles by hand), the draws
// (inside their ranges, each quantity on its own stream, a pure function of (seed, index)), the
// campaign (the same records for 1 and 2 threads and for two merged shards), the funnel verdict
// per run (the law without PF leaves it, the proposed law does not) and measurement noise.
#include "numeric/control/montecarlo.hpp"
#include "numeric/control/montecarlo_range.hpp"
#include "numeric/report/montecarlo_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace ppfxt::numeric {
namespace {

/// The Clopper-Pearson ends are inverse regularised incomplete betas (Boost ibeta_inv, about
/// 1e-15 relative): compared to 1e-12 relative.
constexpr double kClopperPearsonRel = 1e-12;
/// A horizon of 1.5 s (past Ts = 1.2 s and the no-PF law's funnel exit at 0.196 s) keeps a
/// campaign of a few runs under a second per law.
constexpr const char* kShortHorizon = "horizon = 1.5";

std::string sim2_text() {
  std::ifstream in(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// sim2.toml with its horizon cut short, and `edit` applied (old -> new, once).
Scenario short_sim2(const std::string& old_text = "", const std::string& new_text = "") {
  std::string t = sim2_text();
  const auto h = t.find("horizon = 20.0");
  EXPECT_NE(h, std::string::npos);
  t.replace(h, std::string("horizon = 20.0").size(), kShortHorizon);
  if (!old_text.empty()) {
    const auto at = t.find(old_text);
    EXPECT_NE(at, std::string::npos) << old_text;
    t.replace(at, old_text.size(), new_text);
  }
  return parse_scenario(t, "sim2_short.toml");
}

TEST(MonteCarloStatistics, ClopperPearsonMatchesTheMpmathTable) {
  struct Row {
    std::uint64_t k, n;
    double lo, hi;
  };
  const Row rows[] = {
      // python3 tools/tabulate_clopper_pearson.py
      {0, 10, 0.0, 3.0849710781876082e-1},
      {10, 10, 6.9150289218123918e-1, 1.0},
      {5, 10, 1.8708602844739853e-1, 8.1291397155260147e-1},
      {97, 100, 9.1482394702571996e-1, 9.9377002846169361e-1},
      {1, 1000, 2.5317487491294043e-5, 5.5589242798266729e-3},
      {999, 1000, 9.9444107572017333e-1, 9.9997468251250871e-1},
  };
  for (const auto& r : rows) {
    const auto [lo, hi] = clopper_pearson_95(r.k, r.n);
    EXPECT_NEAR(lo, r.lo, kClopperPearsonRel * r.lo) << r.k << "/" << r.n;
    EXPECT_NEAR(hi, r.hi, kClopperPearsonRel * r.hi) << r.k << "/" << r.n;
  }
  EXPECT_THROW(clopper_pearson_95(3, 2), std::invalid_argument);
  EXPECT_THROW(clopper_pearson_95(0, 0), std::invalid_argument);
}

TEST(MonteCarloStatistics, QuantilesInterpolateBetweenOrderStatistics) {
  std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4);
  std::vector<double> none;
  EXPECT_THROW(quantile(none, 0.5), std::invalid_argument);
}

TEST(MonteCarloDraws, StayInTheirRangesWithTheRightMeans) {
  const ParamRange uni{Distribution::uniform, 2, 3, 0, 0};
  const ParamRange logu{Distribution::log_uniform, 1e-3, 1e3, 0, 0};
  const ParamRange norm{Distribution::normal, 0.15, 0.45, 0.3, 0.05};
  const ParamRange cut{Distribution::normal, 0.3, 0.45, 0.3, 0.05};  // one-sided truncation
  constexpr int kDraws = 20000;
  double su = 0, slog = 0, sn = 0, scut = 0;
  for (int i = 0; i < kDraws; ++i) {
    SampleStream s(1, "test.draws", static_cast<std::uint64_t>(i));
    const double u = draw_value(uni, s), l = draw_value(logu, s), n = draw_value(norm, s),
                 c = draw_value(cut, s);
    ASSERT_TRUE(u >= 2 && u <= 3 && l >= 1e-3 && l <= 1e3 && n >= 0.15 && n <= 0.45 && c >= 0.3);
    su += u, slog += std::log10(l), sn += n, scut += c;
  }
  // Means within 5 standard errors: uniform sd 0.289, log10 sd 1.73, normal sd 0.05.
  EXPECT_NEAR(su / kDraws, 2.5, 5 * 0.289 / std::sqrt(kDraws));
  EXPECT_NEAR(slog / kDraws, 0.0, 5 * 1.73 / std::sqrt(kDraws));
  EXPECT_NEAR(sn / kDraws, 0.3, 5 * 0.05 / std::sqrt(kDraws));
  // Half-normal above the mean: mean + sd sqrt(2/pi) = 0.3399 (truncation at 3 sd is negligible).
  EXPECT_NEAR(scut / kDraws, 0.3 + 0.05 * std::sqrt(2 / M_PI), 5 * 0.03 / std::sqrt(kDraws));
}

TEST(MonteCarloDraws, ANormalFarFromItsRangeIsDrawnFromItsTailOrRefused) {
  // Mean 0, sd 1 on [10, 11] (and mirrored, [-11, -10]): Phi(10) rounds to 1, where erfc_inv
  // overflowed; drawn in the tail, the mean is E[X | 10 < X < 11] = (phi(10) - phi(11)) /
  // (Phi(11) - Phi(10)) = 10.098068 (mpmath), its sd 0.097058.
  const ParamRange above{Distribution::normal, 10, 11, 0, 1};
  const ParamRange below{Distribution::normal, -11, -10, 0, 1};
  constexpr int kDraws = 4000;
  double sa = 0, sb = 0;
  for (int i = 0; i < kDraws; ++i) {
    SampleStream s(3, "test.tail", static_cast<std::uint64_t>(i));
    const double a = draw_value(above, s), b = draw_value(below, s);
    ASSERT_TRUE(a >= 10 && a <= 11 && b >= -11 && b <= -10) << a << " " << b;
    sa += a, sb += b;
  }
  EXPECT_NEAR(sa / kDraws, 10.098068, 5 * 0.097058 / std::sqrt(kDraws));
  EXPECT_NEAR(sb / kDraws, -10.098068, 5 * 0.097058 / std::sqrt(kDraws));
  // 40 sd away, the mass on the range is below the least normal double: refused, not drawn.
  EXPECT_EQ(normal_range_problem(above), "");
  EXPECT_NE(normal_range_problem({Distribution::normal, 40, 41, 0, 1}).find("cannot be drawn"),
            std::string::npos);
  EXPECT_NE(normal_range_problem({Distribution::normal, -41, -40, 0, 1}).find("cannot be drawn"),
            std::string::npos);
  // A uniform range wider than double is drawn inside it, not at infinity.
  const ParamRange wide{Distribution::uniform, -1e308, 1e308, 0, 0};
  for (int i = 0; i < 100; ++i) {
    SampleStream s(3, "test.wide", static_cast<std::uint64_t>(i));
    const double w = draw_value(wide, s);
    ASSERT_TRUE(std::isfinite(w) && w >= -1e308 && w <= 1e308) << w;
  }
}

TEST(MonteCarloDraws, ARunIsAPureFunctionOfSeedAndIndexAndEachQuantityHasItsOwnStream) {
  const Scenario sc = short_sim2();
  const MonteCarloDraw a = draw_run(sc, 7, 3), b = draw_run(sc, 7, 3), c = draw_run(sc, 7, 4);
  EXPECT_EQ(a.plant.J_alpha, b.plant.J_alpha);
  EXPECT_EQ(a.x1_0, b.x1_0);
  EXPECT_NE(a.plant.J_alpha, c.plant.J_alpha);
  EXPECT_NE(a.plant.J_alpha, draw_run(sc, 8, 3).plant.J_alpha);
  // Without a J_alpha range, J_alpha is nominal and every other draw is unchanged.
  const Scenario fewer = short_sim2("J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }", "");
  const MonteCarloDraw f = draw_run(fewer, 7, 3);
  EXPECT_EQ(f.plant.J_alpha, sc.plant.J_alpha);
  EXPECT_EQ(f.plant.d_amp, a.plant.d_amp);
  EXPECT_EQ(f.x1_0, a.x1_0);
  // m_e is derived from the drawn masses and arm.
  EXPECT_DOUBLE_EQ(a.plant.m_e, derive_effective_mass(a.masses, a.plant.L_a));
  EXPECT_NE(a.plant.m_e, sc.plant.m_e);
}

TEST(MonteCarloCampaign, ThreadsAndShardsGiveTheSameRecords) {
  const Scenario sc = short_sim2();
  MonteCarloOptions o;
  o.runs = 4;
  o.seed = 11;
  o.threads = 1;
  const nlohmann::json one = to_json(run_montecarlo(sc, o));
  o.threads = 2;
  EXPECT_EQ(to_json(run_montecarlo(sc, o)), one);
  std::vector<MonteCarloResult> parts;
  for (std::uint64_t k = 0; k < 2; ++k) {
    o.shard = Shard{k, 2};
    parts.push_back(run_montecarlo(sc, o));
    EXPECT_EQ(parts.back().records.size(), 2 * sc.montecarlo->runs.size());
  }
  EXPECT_EQ(to_json(merge(parts)), one);
  // Through the JSON files the shards write: the same again.
  std::vector<MonteCarloResult> read;
  for (const auto& p : parts) read.push_back(from_json(to_json(p)));
  EXPECT_EQ(to_json(merge(read)), one);
  // A run in two parts is an overlap, not silently counted twice.
  EXPECT_THROW(merge({parts[0], parts[0]}), std::invalid_argument);
}

TEST(MonteCarloCampaign, TheLawWithoutPfLeavesTheFunnelAndTheProposedLawDoesNot) {
  const Scenario sc = short_sim2();
  MonteCarloOptions o;
  o.runs = 3;
  const MonteCarloResult r = run_montecarlo(sc, o);
  const nlohmann::json s = summary_json(r);
  ASSERT_EQ(s.size(), 3u);
  for (const auto& law : s) {
    if (law["name"] == "proposed") {
      EXPECT_EQ(law["in_funnel"], 3);
      EXPECT_EQ(law["fraction"], 1.0);
    }
    if (law["name"] == "no_pf") {
      EXPECT_EQ(law["in_funnel"], 0);
      EXPECT_LT(law["clopper_pearson_95"][1].get<double>(), 0.71);  // 1 - 0.025^(1/3)
    }
  }
  for (const auto& rec : r.records) {
    if (rec.law == "no_pf") {
      ASSERT_TRUE(rec.exit_time.has_value());
      EXPECT_LT(*rec.exit_time, 1.0);
    }
  }
}

TEST(MonteCarloCampaign, TheWorstRunIsReSimulatedToTheSameMetrics) {
  const Scenario sc = short_sim2();
  MonteCarloOptions o;
  o.runs = 3;
  const MonteCarloResult r = run_montecarlo(sc, o);
  const RunSpec& proposed = *campaign_laws(sc).front();
  for (const auto& rec : r.records) {
    if (rec.law != proposed.name) continue;
    const RunResult again = resimulate(sc, proposed, o.seed, rec.index, o.lanes);
    EXPECT_EQ(again.metrics.integral_u1_sq, rec.integral_u1_sq);
    ASSERT_TRUE(rec.max_abs_e1_after_Ts.has_value());
    EXPECT_EQ(again.metrics.max_abs_e1_after_Ts, *rec.max_abs_e1_after_Ts);
  }
}

/// Every record and envelope of a campaign against the full simulate() of its run: bit for bit
/// with the scalar step (lanes off), within the lane bounds of lane_simulation_test.cpp with the
/// lane step (kLaneEnergyRel, kLanePeakRel, kLaneErrorAbs there; the envelopes to 1e-6 rad).
void expect_records_of_full_runs(LaneIsa lanes) {
  // The campaign keeps no samples (simulate_metrics streams e1 into the envelopes) and runs its
  // jobs on two threads; each record must still be the full simulate() of its own run: a record
  // that took another run's draw (plant, disturbance, start or noise) would differ.
  const bool exact = lanes == LaneIsa::off;
  const auto near = [exact](double a, double b, double rel, double abs) {
    return exact ? a == b : std::fabs(a - b) <= std::max(abs, rel * std::fabs(b));
  };
  const Scenario sc = short_sim2();
  MonteCarloOptions o;
  o.runs = 4;
  o.seed = 5;
  o.threads = 2;
  o.lanes = lanes;
  const MonteCarloResult r = run_montecarlo(sc, o);
  const auto laws = campaign_laws(sc);
  ASSERT_EQ(r.records.size(), o.runs * laws.size());
  std::vector<Envelope> env(laws.size(), Envelope{r.envelopes.at(0).dt, {}, {}});
  for (const auto& rec : r.records) {
    const auto l =
        static_cast<std::size_t>(std::find(r.laws.begin(), r.laws.end(), rec.law) - r.laws.begin());
    ASSERT_LT(l, laws.size());
    SCOPED_TRACE(rec.law + " run " + std::to_string(rec.index));
    const RunResult full = resimulate(sc, *laws[l], o.seed, rec.index);
    const RunMetrics& m = full.metrics;
    EXPECT_EQ(rec.in_funnel, m.completed && !m.funnel_exit && !m.law_failure);
    EXPECT_EQ(rec.exit_time.has_value(), m.funnel_exit.has_value() || m.law_failure.has_value());
    if (rec.exit_time && m.funnel_exit) {
      EXPECT_EQ(*rec.exit_time, m.funnel_exit->t);
    }
    EXPECT_TRUE(near(rec.integral_u1_sq, m.integral_u1_sq, 5e-5, 0));
    EXPECT_TRUE(near(rec.peak_abs_u1, m.peak_abs_u1, 1e-4, 0));
    EXPECT_EQ(rec.max_abs_e1_after_Ts.has_value(), m.after_Ts);
    if (rec.max_abs_e1_after_Ts) {
      EXPECT_TRUE(near(*rec.max_abs_e1_after_Ts, m.max_abs_e1_after_Ts, 0, 2e-7));
    }
    EXPECT_EQ(rec.t_enter_residual.has_value(), m.t_enter_residual.has_value());
    if (rec.t_enter_residual && m.t_enter_residual) {
      EXPECT_TRUE(near(*rec.t_enter_residual, *m.t_enter_residual, 0, 2e-4));
    }
    env[l].add(full);
  }
  for (std::size_t l = 0; l < laws.size(); ++l) {
    ASSERT_EQ(r.envelopes[l].e1_min.size(), env[l].e1_min.size()) << r.laws[l];
    for (std::size_t i = 0; i < env[l].e1_min.size(); ++i) {
      EXPECT_TRUE(near(r.envelopes[l].e1_min[i], env[l].e1_min[i], 0, 1e-6)) << r.laws[l] << i;
      EXPECT_TRUE(near(r.envelopes[l].e1_max[i], env[l].e1_max[i], 0, 1e-6)) << r.laws[l] << i;
    }
  }
}

TEST(MonteCarloCampaign, EveryRecordAndEnvelopeIsThatOfTheFullSimulationOfItsRun) {
  expect_records_of_full_runs(LaneIsa::off);
}

TEST(MonteCarloCampaign, WithTheLaneStepEveryRecordIsItsFullSimulationWithinTheLaneBounds) {
  expect_records_of_full_runs(LaneIsa::automatic);
}

TEST(MeasurementNoiseTest, OffIsBitIdenticalAndOnChangesTheRun) {
  const Scenario sc = short_sim2();
  const RunSpec& run = sc.runs.front();
  SimOptions o = sc.sim;
  const RunResult plain = simulate(make_law(run), sc.plant, run.funnel, sc.x1_0, sc.x2_0, o);
  o.noise = MeasurementNoise{0, 0, 1e-3, 5, 0};
  const RunResult off = simulate(make_law(run), sc.plant, run.funnel, sc.x1_0, sc.x2_0, o);
  EXPECT_EQ(off.metrics.integral_u1_sq, plain.metrics.integral_u1_sq);
  o.noise = MeasurementNoise{1e-4, 1e-3, 1e-3, 5, 0};
  const RunResult on = simulate(make_law(run), sc.plant, run.funnel, sc.x1_0, sc.x2_0, o);
  EXPECT_NE(on.metrics.integral_u1_sq, plain.metrics.integral_u1_sq);
  // Held over each period: the same value inside one period, independent between periods.
  double a1, a2, b1, b2, c1, c2;
  o.noise.at(0.0101, a1, a2);
  o.noise.at(0.0109, b1, b2);
  o.noise.at(0.0111, c1, c2);
  EXPECT_EQ(a1, b1);
  EXPECT_NE(a1, c1);
  o.noise.period = 0;
  EXPECT_THROW(validate(o), std::invalid_argument);
}

TEST(MonteCarloSpecParse, BadRangesNameTheKeyAndTheConstraint) {
  const auto error_of = [](const std::string& old_text, const std::string& new_text) {
    try {
      short_sim2(old_text, new_text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string j = "J_alpha = { dist = \"uniform\", lo = 0.82, hi = 1.0 }";
  EXPECT_NE(error_of(j, "J_alpha = { dist = \"uniform\", lo = 1.0, hi = 0.82 }")
                .find("montecarlo.J_alpha.hi"),
            std::string::npos);
  EXPECT_NE(error_of(j, "J_alpha = { dist = \"uniform\", lo = 0.0, hi = 1.0 }")
                .find("montecarlo.J_alpha.lo"),
            std::string::npos);
  EXPECT_NE(error_of(j, "J_alpha = { dist = \"gauss\", lo = 0.8, hi = 1.0 }").find("dist"),
            std::string::npos);
  EXPECT_NE(error_of(j, "J_alpha = { dist = \"normal\", lo = 0.8, hi = 1.0, mean = 0.9 }")
                .find("montecarlo.J_alpha.sd"),
            std::string::npos);
  EXPECT_NE(error_of(j, "J_alpha = { dist = \"uniform\", lo = 0.8, hi = 1.0, width = 2 }")
                .find("unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("d_freq = { dist = \"log_uniform\", lo = 0.63",
                     "d_freq = { dist = \"log_uniform\", lo = 0.0")
                .find("montecarlo.d_freq.lo"),
            std::string::npos);
  EXPECT_NE(error_of("runs = [\"proposed\", \"no_pf\", \"cfb\"]", "runs = [\"proposed\", \"nope\"]")
                .find("'nope' is not the name of a [[run]]"),
            std::string::npos);
  EXPECT_NE(error_of("noise_x1 = 1e-4", "noise_x1 = -1e-4").find("montecarlo.noise_x1"),
            std::string::npos);
  EXPECT_NE(error_of("noise_period = 1e-3", "noise_pariod = 1e-3").find("unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace ppfxt::numeric
