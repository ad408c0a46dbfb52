// `ppfxt model check` (app/cmd_model.cpp, numeric/claims/model_axioms.hpp), the real
// executable: every model file of models/ passes every axiom (exit 0); each deliberately broken
// model of tests/app/data/models/ (a crossing funnel, a barrier with eta1 < 0 mid-funnel, an
// e1(0) outside the funnel) exits 1 with exactly the axiom it breaks failing, with a witness;
// --out writes the report; a malformed file exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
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
  const std::map<std::string, std::string> broken = {{"crossing", "model.funnel_open"},
                                                     {"eta1_negative", "model.eta1_positive"},
                                                     {"start_outside", "model.initial_inside"}};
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
