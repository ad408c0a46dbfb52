// Tests of `ppfxt montecarlo` (app/cmd_montecarlo.cpp) and `ppfxt simulate --montecarlo-run`,
// running the real executable on sim2.toml with a short horizon: the files written, the shards
// that merge to the whole, the worst run re-simulated, and bad input (exit 2, nothing written).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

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

/// The files of a montecarlo output folder (the figures aside: gnuplot's PNGs carry no run
/// values beyond the records') and their bytes.
std::map<std::string, std::string> output_bytes(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".png") out[e.path().filename().string()] = slurp(e.path());
  }
  return out;
}

TEST(CmdMonteCarlo, EveryLaneSettingWritesTheSameBytes) {
  // The lane step is the same arithmetic at 8, 4 and 1 lanes (SLEEF's deterministic functions,
  // no contraction), so the width is the speed only: runs.csv, montecarlo.json and the worst
  // runs' CSVs are the same bytes for every setting this processor runs, the cap of
  // PPFXT_LANE_ISA included, and shards run with different settings merge into them.
  TempDir dir;
  const std::string sc = short_scenario(dir.path);
  const auto run = [&](const std::vector<std::string>& extra, const std::string& out) {
    std::vector<std::string> args{"montecarlo", sc, "--runs", "5", "--seed", "11"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--out", out});
    const auto r = run_ppfxt(args, dir.path);
    EXPECT_EQ(r.exit_code, 0) << out << ": " << r.err;
  };
  run({"--lanes", "off"}, "off");
  const auto reference = output_bytes(dir.path / "off");
  ASSERT_TRUE(reference.count("runs.csv"));
  ASSERT_TRUE(reference.count("montecarlo.json"));
  std::vector<std::string> settings{"auto"};
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) settings.push_back("avx2");
  if (__builtin_cpu_supports("avx512f")) settings.push_back("avx512");
  for (const std::string& l : settings) {
    run({"--lanes", l}, l);
    EXPECT_EQ(output_bytes(dir.path / l), reference) << "--lanes " << l;
  }
  for (const std::string cap : {"off", "avx2"}) {
    if (cap == "avx2" && settings.size() < 2) continue;
    ::setenv("PPFXT_LANE_ISA", cap.c_str(), 1);
    run({}, "cap_" + cap);
    ::unsetenv("PPFXT_LANE_ISA");
    EXPECT_EQ(output_bytes(dir.path / ("cap_" + cap)), reference) << "PPFXT_LANE_ISA=" << cap;
  }
  run({"--shard", "0/2", "--lanes", "off"}, "s0");
  run({"--shard", "1/2", "--lanes", settings.back()}, "s1");
  const auto merged = run_ppfxt({"merge", "s0", "s1", "--out", "m"}, dir.path);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(output_bytes(dir.path / "m"), reference);
}

TEST(CmdMonteCarlo, RefusesAnUnknownLaneSetting) {
  TempDir dir;
  const std::string sc = short_scenario(dir.path);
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
