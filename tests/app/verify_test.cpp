// Tests of `ppfxt verify` (app/cmd_verify.cpp), running the real executable on one cheap claim
// with a small --samples: both report files and the figures are written, --json is only the
// report JSON, --strict turns a `fails` verdict into exit code 1, bad input exits 2 and writes
// nothing.
#include <array>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "numeric/report/gnuplot.hpp"
#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;
using namespace exe_test;  // tests/app/run_exe.hpp

/// Samples for the verify runs of these tests: enough to exercise the sampling path, small
/// enough to keep each run well under a second.
constexpr const char* kFewSamples = "2000";

/// The claims of this build, from `ppfxt verify --list --json`.
nlohmann::json list_claims(const std::string& only = "*") {
  TempDir dir;
  const auto res = run_ppfxt({"verify", "--list", "--json", "--only", only}, dir.path);
  EXPECT_EQ(res.exit_code, 0) << res.err;
  EXPECT_EQ(dir.entries(), 0u);  // listing writes nothing
  return nlohmann::json::parse(res.out);
}

/// A cheap claim to run: the first of Lemma 1 / Remark 2 if there is one, else the first listed.
std::string cheap_claim() {
  const auto all = list_claims();
  for (const auto& c : all) {
    const std::string id = c["id"];
    if (id.rfind("remark2", 0) == 0 || id.rfind("lemma1", 0) == 0) return id;
  }
  return all.at(0)["id"];
}

bool is_png(const fs::path& p) {
  constexpr std::array<unsigned char, 8> sig{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::ifstream in(p, std::ios::binary);
  std::array<unsigned char, 8> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  return in.gcount() == 8 && head == sig;
}

TEST(Verify, OnlyWritesBothReportFilesAndTheFigures) {
  const std::string id = cheap_claim();
  TempDir dir;
  const auto res =
      run_ppfxt({"verify", "--only", id, "--samples", kFewSamples, "--out", "rep"}, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto j = nlohmann::json::parse(slurp(dir.path / "rep" / "verification.json"));
  EXPECT_EQ(j["tool"], "ppfxt");
  EXPECT_TRUE(j.contains("version"));
  EXPECT_TRUE(j.contains("seed"));
  EXPECT_TRUE(j["findings"].is_array());
  ASSERT_EQ(j["claims"].size(), 1u);
  EXPECT_EQ(j["claims"][0]["id"], id);
  const std::string md = slurp(dir.path / "rep" / "verification.md");
  EXPECT_NE(md.find("| claim | source | verdict | evidence |"), std::string::npos);
  std::string quoted_id = "`";  // built in steps: GCC 12 -Wrestrict misfires on "`" + id + "`"
  quoted_id += id;
  quoted_id += '`';
  EXPECT_NE(md.find(quoted_id), std::string::npos);
  // The summary table goes to stdout.
  EXPECT_NE(res.out.find(id), std::string::npos) << res.out;
  if (numeric::gnuplot_available()) {
    for (const char* f : {"settling_bounds_vs_tau.png", "settling_tradeoff.png"}) {
      EXPECT_TRUE(is_png(dir.path / "rep" / "figures" / f)) << f;
    }
  }
}

TEST(Verify, JsonStdoutIsOnlyTheReport) {
  const std::string id = cheap_claim();
  TempDir dir;
  const auto res = run_ppfxt(
      {"verify", "--only", id, "--samples", kFewSamples, "--out", "rep", "--json"}, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto from_stdout = nlohmann::json::parse(res.out);  // throws unless stdout is pure JSON
  const auto from_file = nlohmann::json::parse(slurp(dir.path / "rep" / "verification.json"));
  EXPECT_EQ(from_stdout["claims"][0]["id"], from_file["claims"][0]["id"]);
  EXPECT_EQ(from_stdout["claims"][0]["verdict"], from_file["claims"][0]["verdict"]);
}

TEST(Verify, SameSeedSameResult) {
  const std::string id = cheap_claim();
  TempDir dir;
  const std::vector<std::string> args{"verify",    "--only", id,       "--samples",
                                      kFewSamples, "--json", "--seed", "7"};
  auto a = nlohmann::json::parse(run_ppfxt(args, dir.path).out)["claims"][0];
  auto b = nlohmann::json::parse(run_ppfxt(args, dir.path).out)["claims"][0];
  a.erase("seconds");
  b.erase("seconds");
  EXPECT_EQ(a, b);
}

TEST(Verify, StrictExitCodeFollowsTheVerdicts) {
  // One run of every claim with few samples gives each claim's verdict; --strict on a claim that
  // does not fail exits 0, on one that fails (if this build has one) exits 1. The rule itself
  // is tested on synthetic records in verify_outcome_test.cpp.
  TempDir dir;
  const auto all =
      run_ppfxt({"verify", "--samples", kFewSamples, "--json", "--out", "all"}, dir.path);
  ASSERT_EQ(all.exit_code, 0) << all.err;
  std::string failing, holding;
  const auto report = nlohmann::json::parse(all.out);
  for (const auto& c : report["claims"]) {
    if (c["verdict"] == "fails" && failing.empty()) failing = c["id"];
    if (c["verdict"] != "fails" && holding.empty()) holding = c["id"];
  }
  ASSERT_FALSE(holding.empty());
  EXPECT_EQ(run_ppfxt({"verify", "--only", holding, "--samples", kFewSamples, "--strict"}, dir.path)
                .exit_code,
            0);
  if (failing.empty()) GTEST_SKIP() << "no claim of this build fails; exit code 1 not reachable";
  EXPECT_EQ(run_ppfxt({"verify", "--only", failing, "--samples", kFewSamples, "--strict"}, dir.path)
                .exit_code,
            1);
  EXPECT_EQ(run_ppfxt({"verify", "--only", failing, "--samples", kFewSamples}, dir.path).exit_code,
            0);
}

/// The report without its timings (the only fields allowed to differ between two runs).
nlohmann::json without_timings(nlohmann::json j) {
  j["run"].erase("wall_seconds");
  for (auto& c : j["claims"]) c.erase("seconds");
  return j;
}

TEST(Verify, SameSeedSameReportByteForByte) {
  // Two processes (different address layouts): the Lemma 3 claims include the symbolic
  // lemma3.Ia_derivative, whose 60-digit residual's trailing digits follow GiNaC's term order.
  TempDir dir;
  const std::vector<std::string> args{"verify",    "--only", "lemma3.*", "--samples",
                                      kFewSamples, "--json", "--out",    "rep"};
  const auto a = run_ppfxt(args, dir.path);
  const auto b = run_ppfxt(args, dir.path);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(without_timings(nlohmann::json::parse(a.out)).dump(),
            without_timings(nlohmann::json::parse(b.out)).dump());
}

TEST(Verify, TheReportDoesNotDependOnTheThreadCount) {
  // Sampled claims whose accumulators hold floating-point sums and ties (Lemma 4's ratios, the
  // Remark 1 tally), on 1 and 3 threads.
  TempDir dir;
  const auto run = [&](const char* threads) {
    const auto res = run_ppfxt({"verify", "--only", "lemma4.printed_vs_tight", "--samples",
                                kFewSamples, "--threads", threads, "--json", "--out", "rep"},
                               dir.path);
    EXPECT_EQ(res.exit_code, 0) << res.err;
    return without_timings(nlohmann::json::parse(res.out)).dump();
  };
  EXPECT_EQ(run("1"), run("3"));
}

TEST(Verify, BadInputExitsTwoAndWritesNothing) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--samples", "abc"}, "--samples"},      {{"--seed", "x"}, "--seed"},
      {{"--shard", "2/2"}, "--shard"},          {{"--shard", "1"}, "--shard"},
      {{"--only", "no.such.claim*"}, "--only"}, {{"--bogus"}, "--bogus"},
      {{"--threads", "-1"}, "--threads"},       {{"--threads", "4097"}, "--threads"},
      {{"--threads", "x"}, "--threads"},
  };
  for (const auto& [extra, named] : cases) {
    SCOPED_TRACE(named);
    TempDir dir;
    std::vector<std::string> args{"verify", "--out", "rep", "--samples", kFewSamples};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto res = run_ppfxt(args, dir.path);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_NE(res.err.find(named), std::string::npos) << res.err;
    EXPECT_EQ(dir.entries(), 0u);
  }
}

}  // namespace
}  // namespace ppfxt::app
