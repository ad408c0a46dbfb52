// The behaviour check of the numeric/ restructure: the default `ppfxt verify` (default seed and
// sample counts) gives the report saved before the move, tests/app/data/verify_baseline.json
// (written by `ppfxt verify --json` at commit ff03203), in every verdict and every number.
// Compared: everything except what is allowed to differ between runs and layouts: timings
// ("seconds", "wall_seconds") and the path of the test that checks each checker ("test").
// A later change that alters numbers on purpose replaces the baseline file, and says so.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

using namespace exe_test;  // tests/app/run_exe.hpp
using nlohmann::json;

/// Keys of the report whose values may differ between two runs of the same build, or name files.
bool ignored_key(const std::string& key) {
  return key == "seconds" || key == "wall_seconds" || key == "test";
}

/// Every place where `got` differs from `want`, as "path: want -> got", ignored keys left out.
void collect_differences(const json& want, const json& got, const std::string& path,
                         std::vector<std::string>& out) {
  if (want.is_object() && got.is_object()) {
    for (const auto& [k, v] : want.items()) {
      if (ignored_key(k)) continue;
      if (!got.contains(k))
        out.push_back(path + "/" + k + ": missing");
      else
        collect_differences(v, got[k], path + "/" + k, out);
    }
    for (const auto& [k, v] : got.items())
      if (!ignored_key(k) && !want.contains(k)) out.push_back(path + "/" + k + ": new key");
    return;
  }
  if (want.is_array() && got.is_array()) {
    if (want.size() != got.size()) {
      out.push_back(path + ": " + std::to_string(want.size()) + " entries -> " +
                    std::to_string(got.size()));
      return;
    }
    for (std::size_t i = 0; i < want.size(); ++i) {
      // Claims are named by id, so a difference says which claim it is in.
      const std::string step = want[i].is_object() && want[i].contains("id")
                                   ? want[i]["id"].get<std::string>()
                                   : std::to_string(i);
      collect_differences(want[i], got[i], path + "[" + step + "]", out);
    }
    return;
  }
  if (want != got) out.push_back(path + ": " + want.dump() + " -> " + got.dump());
}

std::vector<std::string> differences(const json& want, const json& got) {
  std::vector<std::string> out;
  collect_differences(want, got, "", out);
  return out;
}

TEST(VerifyBaseline, TheComparisonSeesAChangedNumberAVerdictAndAMissingClaim) {
  const json base = json::parse(R"({"claims":[{"id":"a","verdict":"holds","worst":{"x":0.5},
      "seconds":1.0,"test":"x.cpp:A.B"}],"run":{"wall_seconds":2.0}})");
  json same = base;
  same["claims"][0]["seconds"] = 9.0;
  same["claims"][0]["test"] = "y.cpp:A.B";
  same["run"]["wall_seconds"] = 3.0;
  EXPECT_TRUE(differences(base, same).empty());
  json number = base;
  number["claims"][0]["worst"]["x"] = 0.5000000000000001;
  ASSERT_EQ(differences(base, number).size(), 1u);
  EXPECT_EQ(differences(base, number)[0].rfind("/claims[a]/worst/x", 0), 0u);
  json verdict = base;
  verdict["claims"][0]["verdict"] = "fails";
  EXPECT_EQ(differences(base, verdict).size(), 1u);
  json fewer = base;
  fewer["claims"] = json::array();
  EXPECT_EQ(differences(base, fewer).size(), 1u);
}

TEST(VerifyBaseline, DefaultRunMatchesTheReportSavedBeforeTheRestructure) {
  const json want =
      json::parse(slurp(std::string(PPFXT_SOURCE_DIR) + "/tests/app/data/verify_baseline.json"));
  TempDir dir;
  const auto res = run_ppfxt({"verify", "--json", "--out", "rep"}, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto diff = differences(want, json::parse(res.out));
  std::string shown;
  for (const auto& d : diff) shown += d + "\n";
  EXPECT_TRUE(diff.empty()) << diff.size() << " differences from the saved report:\n" << shown;
}

}  // namespace
}  // namespace ppfxt::app
