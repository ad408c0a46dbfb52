// Tests of `ppfxt montecarlo` (app/cmd_montecarlo.cpp) and `ppfxt simulate --montecarlo-run`,
// running the real executable on sim2.toml with a short horizon: the files written, the shards
// that merge to the whole, the worst run re-simulated, and bad input (exit 2, nothing written).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;
using namespace exe_test;

/// sim2.toml with a 1.5 s horizon written into `dir`; returns its name there.
std::string short_scenario(const fs::path& dir) {
  std::string t = slurp(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
  const auto h = t.find("horizon = 20.0");
  EXPECT_NE(h, std::string::npos);
  t.replace(h, 14, "horizon = 1.5");
  std::ofstream(dir / "mc.toml") << t;
  return "mc.toml";
}

TEST(CmdMonteCarlo, WritesTheReportTheRunsAndTheFigures) {
  TempDir dir;
  const std::string sc = short_scenario(dir.path);
  const auto res = run_ppfxt({"montecarlo", sc, "--runs", "3", "--out", "mc"}, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto j = nlohmann::json::parse(slurp(dir.path / "mc" / "montecarlo.json"));
  EXPECT_EQ(j["runs"], 3);
  ASSERT_EQ(j["summary"].size(), 3u);
  EXPECT_EQ(j["records"].size(), 9u);
  for (const auto& law : {"proposed", "no_pf", "cfb"}) {
    EXPECT_TRUE(fs::exists(dir.path / "mc" / (std::string("worst_") + law + ".csv"))) << law;
  }
  EXPECT_TRUE(fs::exists(dir.path / "mc" / "runs.csv"));
  EXPECT_NE(res.out.find("Clopper-Pearson"), std::string::npos);
}

TEST(CmdMonteCarlo, TwoShardsHoldTheRecordsOfTheWholeCampaign) {
  TempDir dir;
  const std::string sc = short_scenario(dir.path);
  ASSERT_EQ(run_ppfxt({"montecarlo", sc, "--runs", "4", "--out", "all"}, dir.path).exit_code, 0);
  ASSERT_EQ(run_ppfxt({"montecarlo", sc, "--runs", "4", "--shard", "0/2", "--out", "s0"}, dir.path)
                .exit_code,
            0);
  ASSERT_EQ(run_ppfxt({"montecarlo", sc, "--runs", "4", "--shard", "1/2", "--out", "s1"}, dir.path)
                .exit_code,
            0);
  const auto all = nlohmann::json::parse(slurp(dir.path / "all" / "montecarlo.json"));
  const auto s0 = nlohmann::json::parse(slurp(dir.path / "s0" / "montecarlo.json"));
  const auto s1 = nlohmann::json::parse(slurp(dir.path / "s1" / "montecarlo.json"));
  for (const auto& rec : all["records"]) {
    const auto& part = rec["index"].get<int>() % 2 == 0 ? s0 : s1;
    bool found = false;
    for (const auto& r : part["records"]) found = found || r == rec;
    EXPECT_TRUE(found) << rec.dump();
  }
  EXPECT_EQ(s0["records"].size() + s1["records"].size(), all["records"].size());
}

TEST(CmdMonteCarlo, TheLaneStepIsNamedInTheReportAndShardsOfAnotherStepDoNotMerge) {
  // A run's last digits depend on the step (the lane step's vector functions or libm), so the
  // report names it and a merge of shards run with different steps is refused.
  TempDir dir;
  const std::string sc = short_scenario(dir.path);
  ASSERT_EQ(run_ppfxt({"montecarlo", sc, "--runs", "2", "--shard", "0/2", "--lanes", "off", "--out",
                       "s0"},
                      dir.path)
                .exit_code,
            0);
  ASSERT_EQ(run_ppfxt({"montecarlo", sc, "--runs", "2", "--shard", "1/2", "--out", "s1"}, dir.path)
                .exit_code,
            0);
  const auto s0 = nlohmann::json::parse(slurp(dir.path / "s0" / "montecarlo.json"));
  const auto s1 = nlohmann::json::parse(slurp(dir.path / "s1" / "montecarlo.json"));
  EXPECT_EQ(s0["lanes"], "off");
  EXPECT_NE(s1["lanes"], "auto");  // resolved: avx512, avx2, or off without either
  const auto merged = run_ppfxt({"merge", "s0", "s1", "--out", "m"}, dir.path);
  if (s1["lanes"] != "off") {
    EXPECT_EQ(merged.exit_code, 2) << merged.err;
    EXPECT_NE(merged.err.find("lanes"), std::string::npos) << merged.err;
    EXPECT_FALSE(fs::exists(dir.path / "m"));
  }
  const auto bad =
      run_ppfxt({"montecarlo", sc, "--runs", "2", "--lanes", "sse", "--out", "x"}, dir.path);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--lanes"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.path / "x"));
}

TEST(CmdMonteCarlo, SimulateReplaysOneRunOfTheCampaign) {
  TempDir dir;
  const std::string sc = short_scenario(dir.path);
  ASSERT_EQ(
      run_ppfxt({"montecarlo", sc, "--runs", "2", "--out", "mc", "--json"}, dir.path).exit_code, 0);
  const auto mc = nlohmann::json::parse(slurp(dir.path / "mc" / "montecarlo.json"));
  const auto res =
      run_ppfxt({"simulate", sc, "--montecarlo-run", "1", "--out", "one", "--json"}, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto sim = nlohmann::json::parse(res.out);
  for (const auto& rec : mc["records"]) {
    if (rec["index"] != 1) continue;
    for (const auto& run : sim["runs"]) {
      if (run["name"] == rec["law"]) {
        EXPECT_EQ(run["integral_u1_sq"], rec["integral_u1_sq"]) << rec["law"];
      }
    }
  }
}

TEST(CmdMonteCarlo, BadInputIsExit2AndWritesNothing) {
  TempDir dir;
  const std::string sc = short_scenario(dir.path);
  const std::string sim1 = std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim1.toml";
  const std::vector<std::vector<std::string>> bad{
      {"montecarlo", sim1, "--runs", "2", "--out", "x"},  // no [montecarlo]
      {"montecarlo", sc, "--runs", "0", "--out", "x"},
      {"montecarlo", sc, "--runs", "-1", "--out", "x"},
      {"montecarlo", sc, "--runs", "2", "--shard", "2/2", "--out", "x"},
      {"montecarlo", sc, "--runs", "2", "--seed", "1.5", "--out", "x"},
      {"montecarlo", sc, "--runs", "10000000", "--out", "x"},  // ~30 GB of records
      {"simulate", sim1, "--montecarlo-run", "0", "--out", "x"},
      {"simulate", sc, "--montecarlo-run", "-3", "--out", "x"}};
  for (const auto& args : bad) {
    const auto res = run_ppfxt(args, dir.path);
    EXPECT_EQ(res.exit_code, 2) << args[1] << " " << args[3] << ": " << res.err;
    EXPECT_FALSE(fs::exists(dir.path / "x")) << args[3];
  }
}

TEST(CmdMonteCarlo, X1RangeWhereTheFunnelCrossesIsExit2NamingTheKey) {
  TempDir dir;
  std::string t = slurp(dir.path / short_scenario(dir.path));
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto pos = t.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    t.replace(pos, from.size(), to);
  };
  // The sech funnel (23)-(24) with a_l = 0.1, a_u = 50 is ordered at Sim II's e1(0) = -0.244 rad
  // but crosses at x1(0) = 0 (e1(0) = 0.1745 rad), which the range reaches.
  replace("pf = \"exp\"", "pf = \"sech\"");
  replace("a_l = 1.0", "a_l = 0.1");
  replace("a_u = 1.0", "a_u = 50.0");
  replace("lo = -0.52, hi = -0.32", "lo = -0.52, hi = 0.0");
  std::ofstream(dir.path / "cross.toml") << t;
  const auto res = run_ppfxt({"montecarlo", "cross.toml", "--runs", "2", "--out", "x"}, dir.path);
  EXPECT_EQ(res.exit_code, 2) << res.err;
  EXPECT_NE(res.err.find("montecarlo.x1"), std::string::npos) << res.err;
  EXPECT_NE(res.err.find("[-0.52, 0]"), std::string::npos) << res.err;
  EXPECT_NE(res.err.find("the funnel crosses"), std::string::npos) << res.err;
  EXPECT_FALSE(fs::exists(dir.path / "x"));
}

}  // namespace
}  // namespace ppfxt::app
