// Tests of app/cmd_simulate.cpp, in process: a shortened Sim II writes its CSVs, summary.json and
// figures; a bad scenario is a UsageError (exit code 2) naming file, line and key, and writes
// nothing.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli.hpp"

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
