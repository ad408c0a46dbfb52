// `ppfxt model check` (app/cmd_model.cpp, numeric/claims/model_axioms.hpp), the real
// executable: every model file of models/ passes every axiom (exit 0); each deliberately broken
// model of tests/app/data/models/ (a crossing funnel, one crossing at t = Ts (1 - 3e-7) next to
// Ts, a barrier with eta1 < 0 mid-funnel, an e1(0) outside the funnel, a funnel that does not
// settle, a barrier without limits) exits 1 with exactly the axiom it breaks failing, with a
// witness; parameter ranges are checked over the whole range (a k, c1 or m, n range that breaks
// an axiom away from its midpoint fails with the parameter values of the witness; ranges that
// keep every axiom pass); --out writes the report; a malformed file exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "tests/app/run_exe.hpp"
#include "tests/temp_dir.hpp"

namespace ppfxt::app {
namespace {

using namespace exe_test;  // tests/app/run_exe.hpp

std::map<std::string, std::string> verdicts(const nlohmann::json& j) {
  std::map<std::string, std::string> v;
  for (const auto& c : j.at("claims")) v[c.at("id")] = c.at("verdict");
  return v;
}

/// The midpoint of a ball printed as "[m +/- r]" or "m".
double ball_mid(const std::string& s) { return std::stod(s.substr(s.front() == '[' ? 1 : 0)); }

nlohmann::json check_json(const std::string& file, int expected_exit) {
  const std::string path = std::string(PPFXT_SOURCE_DIR) + "/tests/app/data/models/" + file;
  const ExeResult r = run_ppfxt({"model", "check", path, "--json"}, PPFXT_SOURCE_DIR);
  EXPECT_EQ(r.exit_code, expected_exit) << file << ": " << r.err << r.out;
  return r.exit_code == 0 || r.exit_code == 1 ? nlohmann::json::parse(r.out) : nlohmann::json{};
}

const nlohmann::json& claim(const nlohmann::json& j, const std::string& id) {
  for (const auto& c : j.at("claims")) {
    if (c.at("id") == id) return c;
  }
  throw std::out_of_range("no claim " + id);
}

TEST(ModelCheck, TheShippedModelsSatisfyEveryAxiom) {
  for (const char* m :
       {"exp_ubf29", "exp_ubf30", "exp_ppc", "sech_ubf29", "csch_ubf29", "coth_ubf29"}) {
    const std::string path = std::string(PPFXT_SOURCE_DIR) + "/models/" + m + ".toml";
    const ExeResult r = run_ppfxt({"model", "check", path, "--json"}, PPFXT_SOURCE_DIR);
    ASSERT_EQ(r.exit_code, 0) << m << ": " << r.err << r.out;
    const auto v = verdicts(nlohmann::json::parse(r.out));
    ASSERT_EQ(v.size(), 5u) << m;
    EXPECT_EQ(v.at("model.initial_inside"), "certified") << m;
    EXPECT_EQ(v.at("model.funnel_open"), "certified") << m;
    EXPECT_EQ(v.at("model.settles"), "holds") << m;
    EXPECT_EQ(v.at("model.barrier_limits"), "holds") << m;
    // (29), (30) and ppc: GiNaC shows every term of eta1 positive.
    EXPECT_EQ(v.at("model.eta1_positive"), "certified") << m;
  }
}

TEST(ModelCheck, EachBrokenModelIsCaughtByTheAxiomItBreaks) {
  const std::map<std::string, std::string> broken = {
      {"crossing", "model.funnel_open"},        {"late_crossing", "model.funnel_open"},
      {"eta1_negative", "model.eta1_positive"}, {"start_outside", "model.initial_inside"},
      {"not_settling", "model.settles"},        {"no_limits", "model.barrier_limits"}};
  for (const auto& [file, axiom] : broken) {
    const std::string path =
        std::string(PPFXT_SOURCE_DIR) + "/tests/app/data/models/" + file + ".toml";
    const ExeResult r = run_ppfxt({"model", "check", path, "--json"}, PPFXT_SOURCE_DIR);
    ASSERT_EQ(r.exit_code, 1) << file << ": " << r.err << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const auto& c : j.at("claims")) {
      const bool broken_one = c.at("id") == axiom;
      EXPECT_EQ(c.at("verdict") == "fails", broken_one) << file << ": " << c.dump();
      if (broken_one) {
        EXPECT_FALSE(c.at("witness").is_null()) << file;
      }
    }
  }
}

TEST(ModelCheck, AFunnelCrossingNextToTsFailsAtTheCrossing) {
  // K_u - K_l < 0 only for w = (Ts - t)/Ts in about [2.9e-7, 3.1e-7] (late_crossing.toml), beyond
  // t = Ts (1 - 1e-6), where boxes in t alone would stop: the witness must lie there.
  const nlohmann::json j = check_json("late_crossing.toml", 1);
  const nlohmann::json& c = claim(j, "model.funnel_open");
  ASSERT_EQ(c.at("verdict"), "fails") << c.dump();
  const double w = c.at("witness").at("w = (Ts - t)/Ts").get<double>();
  EXPECT_GT(w, 2.85e-7) << c.dump();
  EXPECT_LT(w, 3.15e-7) << c.dump();
  EXPECT_LT(ball_mid(c.at("witness").at("K_u - K_l")), 0) << c.dump();
  EXPECT_NEAR(ball_mid(c.at("witness").at("t")), 1.2 * (1 - w), 1e-12) << c.dump();
}

TEST(ModelCheck, ParameterRangesAreCheckedOverTheWholeRange) {
  // Each range breaks an axiom away from its midpoint (which alone passes): k = [-5000, 4000]
  // in z1 - k e1 (eta1 < 0 at k = 4000), c1 = [-1, 3] and m = n = [-1, 2] in (29).
  struct Case {
    const char* file;
    std::set<std::string> failing;
  };
  const Case cases[] = {
      {"k_range.toml", {"model.eta1_positive"}},
      {"c1_range.toml", {"model.barrier_limits", "model.eta1_positive"}},
      {"mn_range.toml", {"model.barrier_limits", "model.eta1_positive"}},
  };
  for (const Case& k : cases) {
    const nlohmann::json j = check_json(k.file, 1);
    for (const auto& c : j.at("claims")) {
      const std::string id = c.at("id");
      if (!k.failing.count(id)) {
        EXPECT_TRUE(c.at("verdict") == "certified" || c.at("verdict") == "holds")
            << k.file << ": " << c.dump();
        continue;
      }
      ASSERT_EQ(c.at("verdict"), "fails") << k.file << ": " << c.dump();
      // The witness names the parameter values where the axiom fails, inside the range and
      // where the axiom is broken.
      const nlohmann::json& v = c.at("witness").at("values");
      const std::string file = k.file;
      if (file == "k_range.toml") {
        EXPECT_GT(ball_mid(v.at("k")), 0) << c.dump();
        EXPECT_LE(ball_mid(v.at("k")), 4000) << c.dump();
        EXPECT_LT(ball_mid(c.at("witness").at("eta1")), 0) << c.dump();
      } else if (file == "c1_range.toml") {
        EXPECT_LE(ball_mid(v.at("c1")), 0) << c.dump();
        EXPECT_GE(ball_mid(v.at("c1")), -1) << c.dump();
      } else {
        EXPECT_TRUE(ball_mid(v.at("m")) <= 0 || ball_mid(v.at("n")) <= 0) << c.dump();
        EXPECT_GE(ball_mid(v.at("m")), -1) << c.dump();
      }
    }
  }
}

TEST(ModelCheck, RangesThatKeepEveryAxiomPass) {
  // e1(0), c1, m over ranges (every axiom over the box); eta1 = ... - k, k in [-5000, 0], is
  // > 0 but not term by term: certified by the branch and bound.
  for (const char* file : {"ranges_ok.toml", "k_nonpositive.toml"}) {
    const nlohmann::json j = check_json(file, 0);
    EXPECT_EQ(claim(j, "model.initial_inside").at("verdict"), "certified") << file;
    EXPECT_EQ(claim(j, "model.funnel_open").at("verdict"), "certified") << file;
    EXPECT_EQ(claim(j, "model.settles").at("verdict"), "holds") << file;
    EXPECT_EQ(claim(j, "model.barrier_limits").at("verdict"), "holds") << file;
    EXPECT_EQ(claim(j, "model.eta1_positive").at("verdict"), "certified") << file;
  }
}

TEST(ModelCheck, OutWritesTheReportAndAMalformedFileExitsTwoWritingNothing) {
  test::TempDir dir;
  const std::string good = std::string(PPFXT_SOURCE_DIR) + "/models/exp_ubf29.toml";
  const ExeResult r = run_ppfxt({"model", "check", good, "--out", "rep"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("every axiom holds"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir.path / "rep" / "verification.json"));
  EXPECT_TRUE(std::filesystem::exists(dir.path / "rep" / "verification.md"));

  std::ofstream(dir.path / "bad.toml") << "name = \"x\"\nparameters = [\"Ts\"]\ncolour = 1\n";
  const ExeResult b = run_ppfxt({"model", "check", "bad.toml", "--out", "rep2"}, dir.path);
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_NE(b.err.find("bad.toml:3: colour: unknown key"), std::string::npos) << b.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "rep2"));
}

}  // namespace
}  // namespace ppfxt::app
