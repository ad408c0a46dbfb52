// Every claim names the GoogleTest that checks its checker ("file:Suite.Name", numeric/engine/
// claim.hpp); this test opens each named file and finds the TEST / TEST_F / TEST_P of that name,
// so renaming or deleting a checker's test without updating its claim fails here.
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

using namespace exe_test;  // tests/app/run_exe.hpp

/// Empty if `named` ("path/relative/to/source:Suite.Name") is a test defined in that file,
/// otherwise what is wrong with it.
std::string missing_test(const std::string& named) {
  const auto colon = named.find(':');
  if (colon == std::string::npos) return "no ':' between file and test name";
  const std::string file = named.substr(0, colon), test = named.substr(colon + 1);
  const auto dot = test.find('.');
  if (dot == std::string::npos) return "no '.' between suite and test name";
  const auto path = std::filesystem::path(PPFXT_SOURCE_DIR) / file;
  if (!std::filesystem::is_regular_file(path)) return "no file " + file;
  const std::regex def("TEST(_F|_P)?\\(\\s*" + test.substr(0, dot) + "\\s*,\\s*" +
                       test.substr(dot + 1) + "\\s*\\)");
  if (!std::regex_search(slurp(path), def)) return "no test " + test + " in " + file;
  return {};
}

TEST(ClaimTests, TheLookupRejectsAMissingFileSuiteOrName) {
  EXPECT_EQ(missing_test(
                "tests/app/claim_tests_exist_test.cpp:ClaimTests.EveryClaimNamesATestThatExists"),
            "");
  EXPECT_NE(missing_test("tests/app/claim_tests_exist_test.cpp:ClaimTests.NoSuchTest"), "");
  EXPECT_NE(missing_test(
                "tests/app/claim_tests_exist_test.cpp:NoSuchSuite.EveryClaimNamesATestThatExists"),
            "");
  EXPECT_NE(
      missing_test("tests/app/no_such_file_test.cpp:ClaimTests.EveryClaimNamesATestThatExists"),
      "");
  EXPECT_NE(missing_test("ClaimTests.EveryClaimNamesATestThatExists"), "");
}

TEST(ClaimTests, EveryClaimNamesATestThatExists) {
  TempDir dir;
  const auto res = run_ppfxt({"verify", "--list", "--json"}, dir.path);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto claims = nlohmann::json::parse(res.out);
  ASSERT_FALSE(claims.empty());
  for (const auto& c : claims) {
    const std::string id = c.at("id"), named = c.at("test");
    EXPECT_EQ(missing_test(named), "") << "claim " << id << " names " << named;
  }
}

}  // namespace
}  // namespace ppfxt::app
