// Tests of numeric/control/section4.hpp, the Section IV runner, on Sim II cut to a short horizon:
// every run in the file's order and identical to simulate() of that run whatever the thread
// count, the progress atomics, the summary JSON against the run's metrics, the CSV read back
// value for value, the refusals (bad law before any thread, unwritable CSV), and the figures.
#include "numeric/control/section4.hpp"
#include "numeric/report/scenario_output.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/temp_dir.hpp"

namespace ppfxt::numeric {
namespace {

/// Sim II's three laws (proposed, without PF, CFB) over 0.3 s: past the start-up transient of
/// the differentiator, 3000 RK4 steps per run, 60 samples each.
constexpr double kShortHorizon = 0.3;
constexpr unsigned kOutputEvery = 50;

Scenario short_sim2() {
  Scenario sc = load_scenario(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
  sc.sim.horizon = kShortHorizon;
  sc.sim.output_every = kOutputEvery;
  return sc;
}

void expect_same_samples(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const Sample &x = a.samples[i], &y = b.samples[i];
    ASSERT_EQ(x.t, y.t);
    ASSERT_EQ(x.x1, y.x1) << "t = " << x.t;
    ASSERT_EQ(x.u1, y.u1) << "t = " << x.t;
    ASSERT_EQ(x.omega_hat, y.omega_hat) << "t = " << x.t;
  }
  EXPECT_EQ(a.metrics.integral_u1_sq, b.metrics.integral_u1_sq);
  EXPECT_EQ(a.metrics.steps, b.metrics.steps);
}

TEST(Section4, RunsInFileOrderAsSimulateRunsThemWhateverTheThreads) {
  const Scenario sc = short_sim2();
  const ScenarioResult one = run_scenario(sc, 1);
  const ScenarioResult many = run_scenario(sc, 3);
  ASSERT_EQ(one.runs.size(), sc.runs.size());
  ASSERT_EQ(many.runs.size(), sc.runs.size());
  for (std::size_t i = 0; i < sc.runs.size(); ++i) {
    SCOPED_TRACE(sc.runs[i].name);
    EXPECT_EQ(one.runs[i].spec, &sc.runs[i]);
    EXPECT_EQ(many.runs[i].spec, &sc.runs[i]);
    const RunResult direct =
        simulate(make_law(sc.runs[i]), sc.plant, sc.runs[i].funnel, sc.x1_0, sc.x2_0, sc.sim);
    expect_same_samples(one.runs[i].result, direct);
    expect_same_samples(many.runs[i].result, direct);
    EXPECT_TRUE(one.runs[i].result.metrics.completed);
    EXPECT_GE(one.runs[i].seconds, 0.0);
  }
  EXPECT_GE(one.seconds, 0.0);
}

TEST(Section4, ProgressAtomicsReachTheHorizon) {
  const Scenario sc = short_sim2();
  std::vector<std::atomic<double>> reached(sc.runs.size());
  for (auto& r : reached) r = -1;
  (void)run_scenario(sc, 2, reached.data());
  for (const auto& r : reached) EXPECT_NEAR(r.load(), kShortHorizon, 1e-9);
}

TEST(Section4, BadLawIsRefusedBeforeAnyRun) {
  Scenario sc = short_sim2();
  sc.runs.at(2).cfb.k2 = 0;  // the last run: built up front, so nothing is simulated
  std::vector<std::atomic<double>> reached(sc.runs.size());
  for (auto& r : reached) r = -1;
  try {
    (void)run_scenario(sc, 2, reached.data());
    FAIL() << "cfb.k2 = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cfb.k2"), std::string::npos) << e.what();
  }
  for (const auto& r : reached) EXPECT_EQ(r.load(), -1.0);
}

TEST(Section4, SummaryJsonReportsTheRunsMetrics) {
  const Scenario sc = short_sim2();
  const ScenarioResult res = run_scenario(sc, 1);
  const nlohmann::json j = scenario_summary_json(sc, res);
  EXPECT_EQ(j.at("scenario"), sc.name);
  EXPECT_EQ(j.at("integrator"), "rk4");
  EXPECT_EQ(j.at("step").get<double>(), sc.sim.step);
  EXPECT_EQ(j.at("horizon").get<double>(), kShortHorizon);
  EXPECT_EQ(j.at("m_e").get<double>(), sc.plant.m_e);
  ASSERT_EQ(j.at("runs").size(), sc.runs.size());
  const char* controllers[] = {"proposed", "proposed_no_pf", "cfb"};
  for (std::size_t i = 0; i < sc.runs.size(); ++i) {
    const nlohmann::json& r = j["runs"][i];
    const RunMetrics& m = res.runs[i].result.metrics;
    SCOPED_TRACE(r.dump());
    EXPECT_EQ(r.at("name"), sc.runs[i].name);
    EXPECT_EQ(r.at("controller"), controllers[i]);
    EXPECT_EQ(r.at("completed").get<bool>(), m.completed);
    EXPECT_EQ(r.at("t_end").get<double>(), m.t_end);
    EXPECT_EQ(r.at("funnel_left").get<bool>(), m.funnel_exit.has_value());
    EXPECT_EQ(r.at("funnel_exit").is_null(), !m.funnel_exit.has_value());
    EXPECT_EQ(r.at("max_e1").get<double>(), m.max_e1);
    EXPECT_EQ(r.at("integral_u1_sq").get<double>(), m.integral_u1_sq);
    EXPECT_EQ(r.at("peak_abs_u1").get<double>(), m.peak_abs_u1);
    EXPECT_EQ(r.at("bounded").at("max_abs_zeta1").get<double>(), m.max_abs_zeta1);
    EXPECT_EQ(r.at("steps").get<std::uint64_t>(), m.steps);
    EXPECT_EQ(r.at("Ts").get<double>(), sc.runs[i].funnel.params.Ts);
    // The proposed laws report their barrier and the z2 reading; the comparison law has none.
    EXPECT_EQ(r.contains("ubf"), sc.runs[i].kind != LawKind::cfb);
    EXPECT_EQ(r.contains("z2_reading"), sc.runs[i].kind != LawKind::cfb);
  }
  EXPECT_EQ(j["runs"][0].at("ubf"), "ubf29");
  EXPECT_EQ(j["runs"][0].at("m"), "1/7");
  EXPECT_EQ(j["runs"][0].at("z2_reading"), "z1");
  EXPECT_EQ(j["runs"][1].at("ubf"), "none");
  // Without the PF the run leaves the funnel early (Fig. 3): the exit is reported with its time.
  ASSERT_TRUE(res.runs[1].result.metrics.funnel_exit.has_value());
  EXPECT_EQ(j["runs"][1].at("funnel_exit").at("t").get<double>(),
            res.runs[1].result.metrics.funnel_exit->t);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

TEST(Section4, CsvReadsBackToTheSamples) {
  const Scenario sc = short_sim2();
  const ScenarioResult res = run_scenario(sc, 1);
  const test::TempDir dir;
  const RunResult& r = res.runs[0].result;
  const auto path = dir.path / "proposed.csv";
  write_run_csv(path, r);
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(split(line), sample_columns());
  std::size_t rows = 0;
  for (; std::getline(in, line); ++rows) {
    ASSERT_LT(rows, r.samples.size());
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), sample_columns().size());
    const Sample& s = r.samples[rows];
    const double want[] = {s.t,      s.x1, s.x2,        s.x1d,   s.e1,    s.Kl,  s.Ku,
                           s.z1,     s.u1, s.omega_hat, s.zeta1, s.zeta2, s.x1f, s.x2f,
                           s.alpha1, s.w1, s.w2,        s.eta1,  s.eta2};
    for (std::size_t k = 0; k < cells.size(); ++k) {
      // 17 significant digits round-trip: the value read is the double written.
      ASSERT_EQ(std::strtod(cells[k].c_str(), nullptr), want[k])
          << sample_columns()[k] << " at row " << rows;
    }
  }
  EXPECT_EQ(rows, r.samples.size());
  EXPECT_GT(rows, 0u);
}

TEST(Section4, UnwritableCsvIsAnErrorNamingThePath) {
  const test::TempDir dir;
  const auto path = dir.path / "missing" / "run.csv";
  try {
    write_run_csv(path, RunResult{});
    FAIL() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Section4, FiguresAreWrittenAsPng) {
#ifndef PPFXT_GNUPLOT
  GTEST_SKIP() << "built without gnuplot";
#else
  const Scenario sc = short_sim2();
  const ScenarioResult res = run_scenario(sc, 1);
  const test::TempDir dir;
  const auto written = draw_scenario_figures(sc, res, dir.path);
  ASSERT_EQ(written.size(), sc.figures.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(written[i], dir.path / (sc.figures[i].name + ".png"));
    std::ifstream png(written[i], std::ios::binary);
    char magic[8] = {};
    png.read(magic, sizeof magic);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << written[i];
  }
#endif
}

}  // namespace
}  // namespace ppfxt::numeric
