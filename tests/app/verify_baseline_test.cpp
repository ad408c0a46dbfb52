// The behaviour check of the default `ppfxt verify` (default seed and sample counts) against the
// report saved in tests/app/data/verify_baseline.json (written by `ppfxt verify --json` at commit
// ff03203): every claim of the saved report is still there, by id, with every verdict and every
// number unchanged, and every saved finding is still reported. Claims added since are allowed
// (each is checked by the test it names); the verdict counts must then be the tally of the claims.
// Not compared: what may differ between runs and layouts: timings ("seconds", "wall_seconds") and
// the path of the test that checks each checker ("test").
// A later change that alters a saved claim on purpose replaces its entry in the file, and says so.
#include <algorithm>
#include <map>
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

/// The claims of a report by id.
std::map<std::string, json> claims_by_id(const json& report) {
  std::map<std::string, json> out;
  for (const auto& c : report.at("claims")) out.emplace(c.at("id").get<std::string>(), c);
  return out;
}

/// The report's verdict counts recomputed from its claims (every verdict name of `counts` kept).
json tally_of_claims(const json& report) {
  json counts = report.at("verdict_counts");
  for (auto& [k, v] : counts.items()) v = 0;
  for (const auto& c : report.at("claims")) {
    const auto verdict = c.at("verdict").get<std::string>();
    counts[verdict] = counts.value(verdict, 0) + 1;
  }
  return counts;
}

std::vector<std::string> differences(const json& want, const json& got) {
  std::vector<std::string> out;
  const auto got_claims = claims_by_id(got);
  for (const auto& [id, claim] : claims_by_id(want)) {
    const auto it = got_claims.find(id);
    if (it == got_claims.end())
      out.push_back("/claims[" + id + "]: missing");
    else
      collect_differences(claim, it->second, "/claims[" + id + "]", out);
  }
  for (const auto& finding : want.at("findings"))
    if (std::find(got.at("findings").begin(), got.at("findings").end(), finding) ==
        got.at("findings").end())
      out.push_back("/findings: missing " + finding.value("source", std::string()) + ": " +
                    finding.value("what", std::string()));
  if (got.at("verdict_counts") != tally_of_claims(got))
    out.push_back("/verdict_counts: " + got.at("verdict_counts").dump() +
                  " is not the tally of the claims " + tally_of_claims(got).dump());
  for (const auto& [k, v] : want.items())
    if (k != "claims" && k != "findings" && k != "verdict_counts") {
      if (!got.contains(k))
        out.push_back("/" + k + ": missing");
      else
        collect_differences(v, got[k], "/" + k, out);
    }
  return out;
}

TEST(VerifyBaseline, TheComparisonSeesAChangedNumberAVerdictAndAMissingClaim) {
  const json base = json::parse(R"j({"claims":[{"id":"a","verdict":"holds","worst":{"x":0.5},
      "seconds":1.0,"test":"x.cpp:A.B"}],"findings":[{"source":"(1)","what":"w"}],
      "verdict_counts":{"holds":1,"fails":0},"run":{"wall_seconds":2.0}})j");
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
  verdict["verdict_counts"] = {{"holds", 0}, {"fails", 1}};
  EXPECT_EQ(differences(base, verdict).size(), 1u);
  json fewer = base;
  fewer["claims"] = json::array();
  fewer["verdict_counts"]["holds"] = 0;
  EXPECT_EQ(differences(base, fewer).size(), 1u);
  json added = base;
  added["claims"].push_back(json::parse(R"({"id":"b","verdict":"fails"})"));
  added["verdict_counts"]["fails"] = 1;
  EXPECT_TRUE(differences(base, added).empty());
  json miscounted = added;
  miscounted["verdict_counts"]["fails"] = 0;
  EXPECT_EQ(differences(base, miscounted).size(), 1u);
  json lost_finding = base;
  lost_finding["findings"] = json::array();
  EXPECT_EQ(differences(base, lost_finding).size(), 1u);
}

TEST(VerifyBaseline, DefaultRunKeepsEverySavedClaimAndFinding) {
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
