// Tests of `ppfxt merge` (app/cmd_merge.cpp) on the real executable: the shards 0/3, 1/3, 2/3 of
// a verify run and of a montecarlo campaign merge to the single run's output (timings aside),
// and sets of shards that are not one campaign are refused with exit 2, nothing written.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "numeric/report/report_digest.hpp"
#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;
using namespace exe_test;

/// a + b (GCC 12's -Wrestrict misfires on `"literal" + std::string&&`).
std::string cat(std::string a, const std::string& b) {
  a += b;
  return a;
}

/// Sampled claims (their campaigns' states merge), and a claim computed whole on every shard (no
/// campaign).
const std::string kMergeable = "lemma?.valid_bound";
const std::string kWhole = "lemma3.full_integral";

/// verification.json without its timings.
nlohmann::json untimed_report(const fs::path& file) {
  auto j = nlohmann::json::parse(slurp(file));
  j["run"].erase("wall_seconds");
  for (auto& c : j["claims"]) c.erase("seconds");
  return j;
}

/// verification.md without the lines that print timings.
std::string untimed_markdown(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("| wall time", 0) == 0 || line.rfind("Verdict **", 0) == 0) continue;
    out += line;
    out += '\n';
  }
  return out;
}

std::vector<std::string> files_below(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void run_ok(const std::vector<std::string>& args, const fs::path& cwd) {
  const auto res = run_ppfxt(args, cwd);
  ASSERT_EQ(res.exit_code, 0) << res.err;
}

std::vector<std::string> verify_args(const std::string& only, const std::string& out) {
  return {"verify", "--only", only, "--samples", "3000", "--seed", "11", "--out", out};
}

void expect_merged_verify_equals_single(const std::string& only, bool sampled) {
  TempDir dir;
  run_ok(verify_args(only, "single"), dir.path);
  for (int k = 0; k < 3; ++k) {
    auto args = verify_args(only, cat("s", std::to_string(k)));
    args.insert(args.end(), {"--shard", cat(std::to_string(k), "/3")});
    run_ok(args, dir.path);
  }
  // Given out of order: the merge sorts the shards.
  run_ok({"merge", "s2", "s0", "s1", "--out", "merged"}, dir.path);
  EXPECT_EQ(untimed_report(dir.path / "merged" / "verification.json"),
            untimed_report(dir.path / "single" / "verification.json"));
  EXPECT_EQ(untimed_markdown(dir.path / "merged" / "verification.md"),
            untimed_markdown(dir.path / "single" / "verification.md"));
  EXPECT_EQ(files_below(dir.path / "merged"), files_below(dir.path / "single"));
  // A sampled claim's shard is not the whole: it holds a third of the samples.
  const auto s0 = nlohmann::json::parse(slurp(dir.path / "s0" / "verification.json"));
  const auto single = nlohmann::json::parse(slurp(dir.path / "single" / "verification.json"));
  if (sampled) {
    EXPECT_LT(s0["claims"][0]["samples"], single["claims"][0]["samples"]);
  }
}

TEST(CmdMerge, ThreeVerifyShardsOfSampledClaimsMergeToTheSingleRun) {
  expect_merged_verify_equals_single(kMergeable, true);
}

TEST(CmdMerge, ThreeVerifyShardsOfAWholeClaimMergeToTheSingleRun) {
  expect_merged_verify_equals_single(kWhole, false);
}

TEST(CmdMerge, TwoVerifyShardsOfTheDefaultClaimSetMergeToTheSingleRun) {
  // Every claim of this build (--only '*'), sampled ones and whole ones, symbolic ones included.
  TempDir dir;
  const auto args = [](const std::string& out) {
    return std::vector<std::string>{"verify", "--samples", "600", "--seed", "11", "--out", out};
  };
  run_ok(args("single"), dir.path);
  for (int k = 0; k < 2; ++k) {
    auto a = args(cat("s", std::to_string(k)));
    a.insert(a.end(), {"--shard", cat(std::to_string(k), "/2")});
    run_ok(a, dir.path);
  }
  run_ok({"merge", "s1", "s0", "--out", "merged"}, dir.path);
  EXPECT_EQ(untimed_report(dir.path / "merged" / "verification.json"),
            untimed_report(dir.path / "single" / "verification.json"));
  EXPECT_EQ(untimed_markdown(dir.path / "merged" / "verification.md"),
            untimed_markdown(dir.path / "single" / "verification.md"));
}

TEST(CmdMerge, AShardWithoutSamplesIsUndecidedAndTheMergeStillDecides) {
  // --samples 3 on 10 shards: shards 3..9 own no sample, so they cannot say holds; the merge of
  // all ten replays the three samples and gives the single run's verdict.
  TempDir dir;
  const auto args = [](const std::string& out) {
    return std::vector<std::string>{"verify", "--only", kMergeable, "--samples", "3", "--out", out};
  };
  run_ok(args("single"), dir.path);
  std::vector<std::string> merge{"merge"};
  for (int k = 0; k < 10; ++k) {
    auto a = args(cat("s", std::to_string(k)));
    a.insert(a.end(), {"--shard", cat(std::to_string(k), "/10")});
    run_ok(a, dir.path);
    merge.push_back(cat("s", std::to_string(k)));
  }
  const auto s5 = nlohmann::json::parse(slurp(dir.path / "s5" / "verification.json"));
  for (const auto& c : s5["claims"]) {
    EXPECT_EQ(c["samples"], 0) << c["id"];
    EXPECT_EQ(c["verdict"], "undecided") << c["id"];
    EXPECT_EQ(c["evidence"].get<std::string>().rfind("no samples in this shard", 0), 0u);
  }
  merge.insert(merge.end(), {"--out", "merged"});
  run_ok(merge, dir.path);
  const auto merged = nlohmann::json::parse(slurp(dir.path / "merged" / "verification.json"));
  const auto single = nlohmann::json::parse(slurp(dir.path / "single" / "verification.json"));
  ASSERT_EQ(merged["claims"].size(), single["claims"].size());
  for (std::size_t i = 0; i < single["claims"].size(); ++i) {
    EXPECT_EQ(single["claims"][i]["verdict"], "holds");
    EXPECT_EQ(merged["claims"][i]["verdict"], single["claims"][i]["verdict"]);
    EXPECT_EQ(merged["claims"][i]["samples"], 3);
  }
}

/// sim2.toml with a 1.5 s horizon written into `dir` as mc.toml.
void write_short_scenario(const fs::path& dir) {
  std::string t = slurp(std::string(PPFXT_SOURCE_DIR) + "/scenarios/sim2.toml");
  const auto h = t.find("horizon = 20.0");
  ASSERT_NE(h, std::string::npos);
  t.replace(h, 14, "horizon = 1.5");
  std::ofstream(dir / "mc.toml") << t;
}

std::vector<std::string> mc_args(const std::string& out, const std::string& runs = "5") {
  return {"montecarlo", "mc.toml", "--runs", runs, "--seed", "9", "--out", out};
}

TEST(CmdMerge, ThreeMonteCarloShardsMergeToTheSingleRunByteForByte) {
  TempDir dir;
  write_short_scenario(dir.path);
  run_ok(mc_args("single"), dir.path);
  for (int k = 0; k < 3; ++k) {
    auto args = mc_args(cat("s", std::to_string(k)));
    args.insert(args.end(), {"--shard", cat(std::to_string(k), "/3")});
    run_ok(args, dir.path);
  }
  run_ok({"merge", "s0", "s1", "s2", "--out", "merged"}, dir.path);
  const auto files = files_below(dir.path / "single");
  EXPECT_EQ(files_below(dir.path / "merged"), files);
  EXPECT_NE(std::find(files.begin(), files.end(), "runs.csv"), files.end());
  for (const auto& f : files) {
    EXPECT_EQ(slurp(dir.path / "merged" / f), slurp(dir.path / "single" / f)) << f;
  }
  // A shard alone is not the campaign.
  EXPECT_NE(slurp(dir.path / "s0" / "montecarlo.json"),
            slurp(dir.path / "single" / "montecarlo.json"));
}

/// Shard folders of one campaign and of its variants, for the refusals.
struct Shards {
  TempDir dir;
  Shards() {
    write_short_scenario(dir.path);
    for (int k = 0; k < 2; ++k) {
      auto args = mc_args(cat("m", std::to_string(k)), "2");
      args.insert(args.end(), {"--shard", cat(std::to_string(k), "/2")});
      run_ok(args, dir.path);
    }
    run_ok({"montecarlo", "mc.toml", "--runs", "2", "--seed", "10", "--shard", "1/2", "--out",
            "m1_seed"},
           dir.path);
    run_ok({"montecarlo", "mc.toml", "--runs", "3", "--seed", "9", "--shard", "1/2", "--out",
            "m1_runs"},
           dir.path);
    run_ok({"montecarlo", "mc.toml", "--runs", "2", "--seed", "9", "--shard", "1/3", "--out",
            "m1_of3"},
           dir.path);
    for (int k = 0; k < 2; ++k) {
      auto args = verify_args(kMergeable, cat("v", std::to_string(k)));
      args.insert(args.end(), {"--shard", cat(std::to_string(k), "/2")});
      run_ok(args, dir.path);
    }
    run_ok({"verify", "--only", kMergeable, "--samples", "2000", "--seed", "11", "--shard", "1/2",
            "--out", "v1_samples"},
           dir.path);
    run_ok({"verify", "--only", "lemma1.valid_bound", "--samples", "3000", "--seed", "11",
            "--shard", "1/2", "--out", "v1_claims"},
           dir.path);
  }
};

struct Refusal {
  std::vector<std::string> args;
  std::vector<std::string> expect;
};

TEST(CmdMerge, ShardsThatAreNotOneCampaignAreRefusedNamingThem) {
  Shards s;
  const std::vector<Refusal> cases = {
      {{"merge", "m0", "--out", "x"}, {"shard 1/2 missing"}},
      {{"merge", "m0", "m0", "m1", "--out", "x"}, {"'m0' and 'm0' are both shard 0/2"}},
      {{"merge", "m0", "m1_seed", "--out", "x"}, {"'m0' and 'm1_seed'", "seed 9 against 10"}},
      {{"merge", "m0", "m1_runs", "--out", "x"}, {"'m0' and 'm1_runs'", "runs 2 against 3"}},
      {{"merge", "m0", "m1_of3", "--out", "x"}, {"'m1_of3' is shard 1/3", "shard count"}},
      {{"merge", "m0", "v1", "--out", "x"}, {"'m0' and 'v1'", "verify and a montecarlo"}},
      {{"merge", "v0", "v1_samples", "--out", "x"}, {"'v0' and 'v1_samples'", "samples"}},
      {{"merge", "v0", "v1_claims", "--out", "x"}, {"'v0' and 'v1_claims'", "claim"}},
      {{"merge", "m0", "m1", "--out", "x", "--scenario", "other.toml"}, {"--scenario"}},
      {{"merge", "nowhere", "--out", "x"}, {"'nowhere' is not a folder"}},
  };
  std::ofstream(s.dir.path / "other.toml") << slurp(s.dir.path / "mc.toml") << "\n# edited\n";
  for (const auto& c : cases) {
    std::string line;
    for (const auto& a : c.args) line.append(" ").append(a);
    SCOPED_TRACE(cat("ppfxt", line));
    const auto res = run_ppfxt(c.args, s.dir.path);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    for (const auto& e : c.expect) EXPECT_NE(res.err.find(e), std::string::npos) << res.err;
    EXPECT_FALSE(fs::exists(s.dir.path / "x"));
  }
  // The whole set merges.
  run_ok({"merge", "m1", "m0", "--out", "x"}, s.dir.path);
  EXPECT_TRUE(fs::exists(s.dir.path / "x" / "montecarlo.json"));
}

/// `dir/file` read as JSON, changed by `edit`, written back; `reseal` recomputes the digest, as
/// a forger would.
template <class Edit>
void edit_report(const fs::path& file, Edit edit, bool reseal = false) {
  auto j = nlohmann::json::parse(slurp(file));
  edit(j);
  if (reseal) numeric::seal_report(j);
  std::ofstream(file) << j.dump(1);
}

TEST(CmdMerge, AnEditedShardIsRefusedNamingIt) {
  // A shard edited after its run (a record value, a record of law "bogus", a duplicated record,
  // a header field) must not merge into a result that differs from the single run.
  Shards s;
  const fs::path pristine = s.dir.path / "m1_pristine";
  fs::copy(s.dir.path / "m1", pristine);
  const fs::path mc = s.dir.path / "m1" / "montecarlo.json";
  const auto restore = [&] {
    fs::copy_file(pristine / "montecarlo.json", mc, fs::copy_options::overwrite_existing);
  };
  struct Edit {
    std::string what;
    std::function<void(nlohmann::json&)> edit;
    bool reseal;
    std::string expect;
  };
  const std::vector<Edit> edits = {
      {"a record value",
       [](nlohmann::json& j) {
         j["records"][0]["integral_u1_sq"] = j["records"][0]["integral_u1_sq"].get<double>() * 2;
       },
       false, "'m1' does not match its digest"},
      {"a record's draw", [](nlohmann::json& j) { j["records"][0]["draw"]["J_alpha"] = 0.5; },
       false, "'m1' does not match its digest"},
      {"a record of law bogus",
       [](nlohmann::json& j) {
         auto r = j["records"][0];
         r["law"] = "bogus";
         j["records"].push_back(r);
       },
       false, "'m1' does not match its digest"},
      {"a duplicated record", [](nlohmann::json& j) { j["records"].push_back(j["records"][0]); },
       false, "'m1' does not match its digest"},
      {"the seed", [](nlohmann::json& j) { j["seed"] = 10; }, false,
       "'m1' does not match its digest"},
      {"the version", [](nlohmann::json& j) { j["version"] = "0.0.1"; }, false,
       "'m1' does not match its digest"},
      {"the scenario hash", [](nlohmann::json& j) { j["scenario_fnv1a"] = "0123456789abcdef"; },
       false, "'m1' does not match its digest"},
      {"the shard", [](nlohmann::json& j) { j["shard"] = "0/2"; }, false,
       "'m1' does not match its digest"},
      {"the digest removed", [](nlohmann::json& j) { j.erase("digest"); }, false,
       "'m1' has no digest"},
      // Re-sealed (the digest is no signature): what the merge can check itself still holds.
      {"a record of law bogus, resealed",
       [](nlohmann::json& j) { j["records"][0]["law"] = "bogus"; }, true,
       "'m1' holds a record of run 1 of law 'bogus'"},
      {"a duplicated record replacing another, resealed",
       [](nlohmann::json& j) { j["records"][1] = j["records"][0]; }, true,
       "'m1' holds two records of run 1"},
      {"a record of another shard, resealed",
       [](nlohmann::json& j) { j["records"][0]["index"] = 0; }, true,
       "'m1' holds a record of run 0, not a run of shard 1/2"},
  };
  for (const auto& e : edits) {
    SCOPED_TRACE(e.what);
    restore();
    edit_report(mc, e.edit, e.reseal);
    const auto res = run_ppfxt({"merge", "m0", "m1", "--out", "x"}, s.dir.path);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_NE(res.err.find(e.expect), std::string::npos) << res.err;
    EXPECT_FALSE(fs::exists(s.dir.path / "x"));
  }
  // Both shards resealed with a law renamed: consistent with each other, not with the scenario
  // (the figures are indexed by the scenario's laws).
  restore();
  const fs::path mc0 = s.dir.path / "m0" / "montecarlo.json";
  const std::string m0_pristine = slurp(mc0);
  for (const fs::path& f : {mc0, mc}) {
    edit_report(
        f,
        [](nlohmann::json& j) {
          for (auto& l : j["laws"]) {
            if (l == "cfb") l = "cfb_renamed";
          }
          for (auto& r : j["records"]) {
            if (r["law"] == "cfb") r["law"] = "cfb_renamed";
          }
          j["envelopes"]["cfb_renamed"] = j["envelopes"]["cfb"];
          j["envelopes"].erase("cfb");
        },
        true);
  }
  const auto renamed = run_ppfxt({"merge", "m0", "m1", "--out", "x"}, s.dir.path);
  EXPECT_EQ(renamed.exit_code, 2) << renamed.err;
  EXPECT_NE(renamed.err.find("are not the campaign laws of"), std::string::npos) << renamed.err;
  EXPECT_FALSE(fs::exists(s.dir.path / "x"));
  std::ofstream(mc0) << m0_pristine;
  // Its layout rewritten, the values the same: it still merges.
  restore();
  edit_report(mc, [](nlohmann::json&) {});
  run_ok({"merge", "m0", "m1", "--out", "x"}, s.dir.path);
}

TEST(CmdMerge, AnEditedVerifyShardIsRefusedNamingIt) {
  Shards s;
  const fs::path v = s.dir.path / "v1" / "verification.json";
  const std::string pristine = slurp(v);
  const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> edits = {
      {"an evidence",
       [](nlohmann::json& j) {
         j["claims"][0]["evidence"] = j["claims"][0]["evidence"].get<std::string>() + " (edited)";
       }},
      {"a campaign state",
       [](nlohmann::json& j) {
         auto& st = j["shard_state"].begin().value()["campaigns"];
         st.push_back(st.at(0));
       }},
      {"the seed", [](nlohmann::json& j) { j["seed"] = 12; }},
      {"the samples", [](nlohmann::json& j) { j["run"]["samples"] = 1; }},
  };
  for (const auto& [what, edit] : edits) {
    SCOPED_TRACE(what);
    std::ofstream(v) << pristine;
    edit_report(v, edit);
    const auto res = run_ppfxt({"merge", "v0", "v1", "--out", "x"}, s.dir.path);
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_NE(res.err.find("'v1' does not match its digest"), std::string::npos) << res.err;
    EXPECT_FALSE(fs::exists(s.dir.path / "x"));
  }
  std::ofstream(v) << pristine;
  run_ok({"merge", "v0", "v1", "--out", "x"}, s.dir.path);
}

}  // namespace
}  // namespace ppfxt::app
