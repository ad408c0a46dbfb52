// Tests of app/cmd_eta.cpp and app/cmd_codegen.cpp, in process: known values at t >= Ts (K = K_inf
// exactly, dK/dt = 0, z1 of (29) in closed form), bad input and points outside the funnel are
// UsageError (exit 2, no output), codegen writes the generated header.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"

namespace ppfxt::app {
namespace {

int run_cmd(Command (*add)(CLI::App&), const char* name, std::vector<std::string> args) {
  CLI::App root{"ppfxt"};
  root.require_subcommand(1);
  Command c = add(root);
  args.insert(args.begin(), name);
  std::vector<const char*> argv{"ppfxt"};
  for (const auto& a : args) argv.push_back(a.c_str());
  root.parse(static_cast<int>(argv.size()), argv.data());
  return c.run();
}

std::vector<std::string> base_args(const std::string& t, const std::string& e1) {
  return {"--ubf",    "29",      "--pf",      "sech", "--t",       t,      "--e1",     e1,
          "--e0",     "-0.2443", "--delta-l", "0.05", "--delta-u", "0.05", "--einf-l", "0.03",
          "--einf-u", "0.03",    "--Ts",      "1.2",  "--c1",      "1",    "--c2",     "1",
          "--m",      "1/3",     "--n",       "1/5",  "--json"};
}

TEST(CmdEta, AfterTsTheFunnelIsConstantAndZ1IsClosedForm) {
  testing::internal::CaptureStdout();
  const int rc = run_cmd(add_eta_command, "eta", base_args("2", "0.01"));
  const auto j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  EXPECT_EQ(rc, kDone);
  EXPECT_EQ(j["Kl"].get<double>(), -0.03);
  EXPECT_EQ(j["Ku"].get<double>(), 0.03);
  EXPECT_EQ(j["dKl"].get<double>(), 0.0);
  EXPECT_EQ(j["eta2"].get<double>(), 0.0);
  // (29) on the positive distances: z1 = -c1 s_l^-m + c2 s_u^-n, s_l = 0.04, s_u = 0.02.
  const double z1 = -std::pow(0.04, -1.0 / 3) + std::pow(0.02, -1.0 / 5);
  EXPECT_NEAR(j["z1"].get<double>(), z1, 1e-14 * std::fabs(z1));
  const double eta1 = (1.0 / 3) * std::pow(0.04, -4.0 / 3) + (1.0 / 5) * std::pow(0.02, -6.0 / 5);
  EXPECT_NEAR(j["eta1"].get<double>(), eta1, 1e-13 * eta1);
}

TEST(CmdEta, OutsideTheFunnelIsBadInputWithNoNumbers) {
  testing::internal::CaptureStdout();
  EXPECT_THROW(run_cmd(add_eta_command, "eta", base_args("2", "0.05")), UsageError);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

TEST(CmdEta, EvenExponentNumeratorIsBadInput) {
  auto a = base_args("0.3", "-0.23");
  for (std::size_t i = 0; i + 1 < a.size(); ++i)
    if (a[i] == "--m") a[i + 1] = "2/3";
  EXPECT_THROW(run_cmd(add_eta_command, "eta", a), UsageError);
}

TEST(CmdCodegen, WritesTheGeneratedCHeader) {
  const auto dir = std::filesystem::path(PPFXT_BINARY_DIR) / "test-scratch" / "app-codegen";
  std::filesystem::remove_all(dir);
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_cmd(add_codegen_command, "codegen", {"--out", dir.string(), "--json"}), kDone);
  const auto j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  std::ifstream f(dir / "ppfxt_eta.h");
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(j["bytes"].get<std::size_t>(), ss.str().size());
  EXPECT_NE(ss.str().find("int ppfxt_eta_ubf29_sech("), std::string::npos);
  EXPECT_THROW(run_cmd(add_codegen_command, "codegen", {"--out", dir.string(), "--lang", "f77"}),
               UsageError);
}

}  // namespace
}  // namespace ppfxt::app
