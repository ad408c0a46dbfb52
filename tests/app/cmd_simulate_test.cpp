// Tests of app/cmd_simulate.cpp, in process: a shortened Sim II writes its CSVs, summary.json and
// figures; the runs of the proposed law carry V (38), dVdt and rhs40 (40) (the CFB run does not),
// V of a row is (38) of the row's states, (40) holds after t1 and fails with mu3 = 0, and
// lyapunov_40.png is written; a bad scenario is a UsageError (exit code 2) naming file, line and
// key, and writes nothing.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "lemmas/control_law.hpp"
#include "numeric/control/scenario.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// sim2.toml with a 1.5 s horizon, written to a temporary file.
fs::path short_scenario(const fs::path& dir, const std::string& extra_replace_from = "",
                        const std::string& extra_replace_to = "") {
  std::string text = read_text(fs::path(PPFXT_SOURCE_DIR) / "scenarios" / "sim2.toml");
  const auto pos = text.find("horizon = 20.0");
  text.replace(pos, 14, "horizon = 1.5");
  if (!extra_replace_from.empty()) {
    const auto p2 = text.find(extra_replace_from);
    text.replace(p2, extra_replace_from.size(), extra_replace_to);
  }
  fs::create_directories(dir);
  const fs::path f = dir / "scenario.toml";
  std::ofstream(f) << text;
  return f;
}

int run_cli(std::vector<std::string> args) {
  CLI::App root;
  Command c = add_simulate_command(root);
  std::vector<const char*> argv{"ppfxt"};
  for (const auto& a : args) argv.push_back(a.c_str());
  root.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
  return c.run();
}

TEST(CmdSimulate, WritesCsvSummaryAndFigures) {
  const fs::path tmp = fs::temp_directory_path() / "ppfxt_cmd_simulate_ok";
  fs::remove_all(tmp);
  const fs::path scenario = short_scenario(tmp);
  const fs::path out = tmp / "out";
  ASSERT_EQ(run_cli({"simulate", scenario.string(), "--out", out.string(), "--threads", "1"}),
            kDone);
  for (const char* run : {"proposed", "no_pf", "cfb"}) {
    const std::string csv = read_text(out / (std::string(run) + ".csv"));
    EXPECT_EQ(csv.rfind("t,x1,x2,x1d,e1,K_l,K_u,z1,u1,Omega_hat,zeta1,zeta2", 0), 0u) << run;
  }
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  ASSERT_EQ(summary["runs"].size(), 3u);
  EXPECT_EQ(summary["runs"][0]["name"], "proposed");
  EXPECT_FALSE(summary["runs"][0]["funnel_left"].get<bool>());
  EXPECT_TRUE(summary["runs"][1]["funnel_left"].get<bool>());
  EXPECT_TRUE(summary["runs"][1]["funnel_exit"].contains("t"));
  for (const char* key :
       {"max_abs_e1_after_Ts", "overshoot", "integral_u1_sq", "peak_abs_u1", "t_enter_residual"}) {
    EXPECT_TRUE(summary["runs"][0].contains(key)) << key;
  }
  if (!summary["figures"].empty()) {
    EXPECT_TRUE(fs::exists(out / "fig3_tracking_errors.png"));
  }
  fs::remove_all(tmp);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();  // an empty last cell
  return out;
}

/// A CSV as its header and rows of cells.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
  double at(std::size_t row, const std::string& name) const {
    return std::stod(rows.at(row).at(col(name)));
  }
};

Csv read_csv(const fs::path& p) {
  std::ifstream in(p);
  Csv c;
  std::string line;
  if (std::getline(in, line)) c.header = split(line);
  while (std::getline(in, line)) c.rows.push_back(split(line));
  return c;
}

TEST(CmdSimulate, ProposedRunsCarryVdVdtAndRhs40) {
  const fs::path tmp = fs::temp_directory_path() / "ppfxt_cmd_simulate_lyapunov";
  fs::remove_all(tmp);
  const fs::path scenario = short_scenario(tmp);
  const fs::path out = tmp / "out";
  ASSERT_EQ(run_cli({"simulate", scenario.string(), "--out", out.string(), "--threads", "1"}),
            kDone);
  const numeric::Scenario sc = numeric::load_scenario(scenario);
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  const auto& columns = summary.at("csv_columns");
  for (const char* c : {"V", "dVdt", "rhs40"}) {
    EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
  }
  const std::vector<std::string> tail{"V", "dVdt", "rhs40"};
  for (std::size_t k = 0; k < sc.runs.size(); ++k) {
    const auto& spec = sc.runs[k];
    SCOPED_TRACE(spec.name);
    const Csv csv = read_csv(out / (spec.name + ".csv"));
    const auto& rj = summary.at("runs").at(k);
    if (spec.kind == numeric::LawKind::cfb) {  // V of (38) is not defined for the comparison law
      EXPECT_EQ(csv.header.size(), numeric::sample_columns().size());
      EXPECT_FALSE(rj.contains("lyapunov_40"));
      continue;
    }
    ASSERT_EQ(csv.header.size(), numeric::sample_columns().size() + 3);
    EXPECT_EQ(std::vector<std::string>(csv.header.end() - 3, csv.header.end()), tail);
    const auto& ly = rj.at("lyapunov_40");
    const double mu3 = ly.at("mu3").get<double>(), t1 = ly.at("t1").get<double>();
    EXPECT_GT(mu3, 0);
    EXPECT_GE(t1, 0);  // 0 when |x1f - alpha1| never exceeds kEpsFLevel (no_pf here)
    ASSERT_FALSE(csv.rows.empty());
    // V of a row is (38) of the row's own states (17 digits: the doubles written).
    const std::size_t mid = csv.rows.size() / 2;
    const lemmas::ErrorState<double> st{csv.at(mid, "w1"), csv.at(mid, "w2"), csv.at(mid, "zeta1"),
                                        csv.at(mid, "zeta2"), csv.at(mid, "Omega_hat")};
    EXPECT_EQ(csv.at(mid, "V"),
              lemmas::lyapunov_function(st, sc.plant.d_amp, spec.proposed.lambda1));
    // (40) at every row after t1 with the summary's mu3 (to the rounding of rhs40 = mu3 - decay:
    // 4 ulps of |dV/dt| + decay + mu3), and not with mu3 = 0.
    std::size_t after = 0, fails_without_mu3 = 0;
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      if (csv.at(i, "t") <= t1) continue;
      ++after;
      const double vdot = csv.at(i, "dVdt"), rhs = csv.at(i, "rhs40");
      const double tol = 4 * std::numeric_limits<double>::epsilon() *
                         (std::fabs(vdot) + std::fabs(rhs - mu3) + mu3);
      EXPECT_LE(vdot, rhs + tol) << "row " << i;
      if (vdot > rhs - mu3 + tol) ++fails_without_mu3;
    }
    EXPECT_EQ(after, ly.at("steps_after_t1").get<std::size_t>());
    EXPECT_GT(fails_without_mu3, 0u);
  }
  const auto& figures = summary.at("figures");
  if (!figures.empty()) {
    EXPECT_TRUE(fs::exists(out / "lyapunov_40.png"));
    EXPECT_TRUE(std::any_of(figures.begin(), figures.end(), [](const nlohmann::json& f) {
      return fs::path(f.get<std::string>()).filename() == "lyapunov_40.png";
    }));
  }
  fs::remove_all(tmp);
}

TEST(CmdSimulate, BadScenarioIsUsageErrorAndWritesNothing) {
  const fs::path tmp = fs::temp_directory_path() / "ppfxt_cmd_simulate_bad";
  fs::remove_all(tmp);
  const fs::path scenario = short_scenario(tmp, "lambda2 = 0.1", "lambda2 = 0.0");
  const fs::path out = tmp / "out";
  try {
    run_cli({"simulate", scenario.string(), "--out", out.string()});
    FAIL() << "lambda2 = 0 accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("law.lambda2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scenario.toml:"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace ppfxt::app
