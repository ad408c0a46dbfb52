// ppfxt check (app/cmd_check.cpp) on the real executable: the paper's lemmas as claim files agree
// with verify's built-in verdicts, a wrong constant fails under --strict, and the report files
// are verify's.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;
using namespace exe_test;  // tests/app/run_exe.hpp

std::map<std::string, std::string> verdicts(const std::string& json_text) {
  std::map<std::string, std::string> v;
  const nlohmann::json report = nlohmann::json::parse(json_text);  // outlives the loop
  for (const auto& c : report.at("claims")) {
    v[c.at("id").get<std::string>()] = c.at("verdict").get<std::string>();
  }
  return v;
}

// The generic machinery decides less than the built-in claims (unbounded domains are only
// sampled, and points where abs(x)^g meets 0 stay of undecided sign), so on a shared claim it
// gives verify's verdict or `undecided`, never another.
TEST(CmdCheck, PaperClaimFileNeverContradictsVerifyOnASharedClaim) {
  TempDir dir;
  const std::string paper = std::string(PPFXT_SOURCE_DIR) + "/examples/claims/paper.toml";
  const ExeResult check = run_ppfxt({"check", paper, "--json", "--out", "ck"}, dir.path);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const ExeResult verify =
      run_ppfxt({"verify", "--only", "lemma[5678].*", "--json", "--out", "vr"}, dir.path);
  ASSERT_EQ(verify.exit_code, 0) << verify.err;
  const auto mine = verdicts(check.out), theirs = verdicts(verify.out);
  int shared = 0;
  for (const auto& [id, verdict] : mine) {
    const auto it = theirs.find(id);
    if (it == theirs.end()) continue;
    ++shared;
    EXPECT_TRUE(verdict == it->second || verdict == "undecided")
        << id << ": check " << verdict << ", verify " << it->second;
  }
  EXPECT_GE(shared, 5) << mine.size() << " check claims, " << theirs.size() << " verify claims";
  EXPECT_TRUE(fs::exists(dir.path / "ck" / "verification.json"));
  EXPECT_TRUE(fs::exists(dir.path / "ck" / "verification.md"));
}

TEST(CmdCheck, WrongConstantFailsAndStrictExitsOne) {
  TempDir dir;
  std::ofstream(dir.path / "wrong.toml") << R"toml([variables]
v = { domain = "[-50, 50]" }
[[claim]]
id = "lemma8.too_small"
source = "Lemma 8, (19)"
sup = "abs(v) - v^2*sqrt((v^2 + 1)/(v^4 + v^2 + 1))"
constant = "0.25"
)toml";
  const ExeResult r = run_ppfxt({"check", "wrong.toml", "--json", "--out", "ck"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& c = j.at("claims").at(0);
  EXPECT_EQ(c.at("verdict"), "fails");
  EXPECT_TRUE(c.at("witness").contains("constant_minus_value_ball_200_digits")) << c.dump();
  const ExeResult s = run_ppfxt({"check", "wrong.toml", "--strict", "--out", "ck2"}, dir.path);
  EXPECT_EQ(s.exit_code, 1) << s.err;
  EXPECT_NE(s.out.find("fails"), std::string::npos) << s.out;
}

TEST(CmdCheck, LiteratureFileHasVerdictsWithEvidence) {
  TempDir dir;
  const std::string lit = std::string(PPFXT_SOURCE_DIR) + "/examples/claims/literature.toml";
  const ExeResult r = run_ppfxt({"check", lit, "--json", "--out", "ck"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j.at("claims").size(), 8u);
  for (const auto& c : j.at("claims")) {
    EXPECT_FALSE(c.at("evidence").get<std::string>().empty()) << c.dump();
    EXPECT_NE(c.at("verdict"), "fails") << c.dump();
  }
}

}  // namespace
}  // namespace ppfxt::app
