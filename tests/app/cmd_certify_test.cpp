// Tests of app/cmd_certify.cpp, in process: --json gives one object with the certified claims
// (numeric::to_json records), --only filters, a glob that matches nothing is bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli.hpp"

namespace ppfxt::app {
namespace {

int run_certify(std::vector<std::string> args) {
  CLI::App root{"ppfxt"};
  root.require_subcommand(1);
  Command c = add_certify_command(root);
  args.insert(args.begin(), "certify");
  std::vector<const char*> argv{"ppfxt"};
  for (const auto& a : args) argv.push_back(a.c_str());
  root.parse(static_cast<int>(argv.size()), argv.data());
  return c.run();
}

TEST(CmdCertify, JsonHasTheCertifiedLemma8Claims) {
  testing::internal::CaptureStdout();
  const int rc = run_certify({"--only", "lemma8.*", "--json"});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, kDone);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["tool"], "ppfxt");
  ASSERT_EQ(j["claims"].size(), 2u);
  for (const auto& c : j["claims"]) {
    EXPECT_EQ(c["verdict"], "certified") << c.dump();
    EXPECT_EQ(c["id"].get<std::string>().rfind("lemma8.", 0), 0u);
  }
  EXPECT_LT(j["claims"][0]["tight"]["sup_upper"].get<double>(), 0.2576);
}

TEST(CmdCertify, JsonHasTheCertificateFields) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_certify({"--only", "lemma8.sqrt*", "--json"}), kDone);
  const auto j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  ASSERT_EQ(j["claims"].size(), 1u);
  const auto& c = j["claims"][0];
  for (const char* key : {"id", "verdict", "domain", "boxes", "max_depth", "precision_bits",
                          "seconds", "enclosure", "witness", "left"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  EXPECT_EQ(c["domain"]["v"], nlohmann::json::array({nullptr, nullptr}));
  EXPECT_EQ(c["domain"]["open"], true);
  EXPECT_EQ(c["precision_bits"], 128);
  EXPECT_TRUE(c["left"].is_null());
  EXPECT_LT(c["enclosure"][1].get<double>(), 0.2576);
  EXPECT_GT(c["enclosure"][0].get<double>(), 0.2575);
}

TEST(CmdCertify, ATooSmallBudgetIsUndecidedNeverCertified) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_certify({"--only", "lemma8.sqrt*", "--max-boxes", "3", "--json"}), kDone);
  const auto j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  const auto& c = j["claims"][0];
  EXPECT_EQ(c["verdict"], "undecided") << c.dump();
  ASSERT_TRUE(c["left"].is_array());
  EXPECT_NE(c["left"][0]["reason"].get<std::string>().find("box budget"), std::string::npos);
  EXPECT_GE(c["left"][0]["boxes"].get<int>(), 1);
  // --strict-undecided turns it into exit 1; --strict alone does not.
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_certify({"--only", "lemma8.sqrt*", "--max-boxes", "3", "--strict"}), kDone);
  const std::string table = testing::internal::GetCapturedStdout();
  EXPECT_NE(table.find("undecided"), std::string::npos);
  EXPECT_NE(table.find("left:"), std::string::npos);
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_certify({"--only", "lemma8.sqrt*", "--max-boxes", "3", "--strict-undecided"}),
            kStrictFailure);
  testing::internal::GetCapturedStdout();
}

TEST(CmdCertify, TablePrintsOneRowPerClaim) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_certify({"--only", "lemma8.atan*"}), kDone);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("lemma8.atan_bound.certified"), std::string::npos);
  EXPECT_NE(out.find("certified"), std::string::npos);
  EXPECT_EQ(out.find("lemma8.sqrt_bound"), std::string::npos);
}

TEST(CmdCertify, UnmatchedGlobIsBadInput) {
  EXPECT_THROW(run_certify({"--only", "no.such.claim"}), UsageError);
}

}  // namespace
}  // namespace ppfxt::app
