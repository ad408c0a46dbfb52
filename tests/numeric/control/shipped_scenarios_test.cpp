// numeric/control/shipped_scenarios.*: PPFXT_SCENARIO_DIR first and never passed over when set;
// without it, a folder that holds the shipped scenarios.
#include "numeric/control/shipped_scenarios.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

namespace ppfxt::numeric {
namespace {

/// Sets (or unsets) PPFXT_SCENARIO_DIR for one test and restores it after.
class ScenarioDirVariable {
 public:
  explicit ScenarioDirVariable(const std::optional<std::string>& value) {
    if (const char* old = std::getenv(kName)) old_ = old;
    if (value)
      setenv(kName, value->c_str(), 1);
    else
      unsetenv(kName);
  }
  ~ScenarioDirVariable() {
    if (old_)
      setenv(kName, old_->c_str(), 1);
    else
      unsetenv(kName);
  }

 private:
  static constexpr const char* kName = "PPFXT_SCENARIO_DIR";
  std::optional<std::string> old_;
};

TEST(ShippedScenarios, WithoutTheVariableAFolderHoldingSim1IsFound) {
  ScenarioDirVariable none(std::nullopt);
  EXPECT_TRUE(std::filesystem::is_regular_file(shipped_scenario_dir() / "sim1.toml"));
}

TEST(ShippedScenarios, TheVariableIsTakenAndNeverPassedOver) {
  const auto dir = std::filesystem::temp_directory_path() / "ppfxt_shipped_scenarios_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    ScenarioDirVariable empty(dir.string());
    try {
      (void)shipped_scenario_dir();
      ADD_FAILURE() << "a folder without sim1.toml was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
    }
  }
  std::ofstream(dir / "sim1.toml") << "# marker\n";
  {
    ScenarioDirVariable set(dir.string());
    EXPECT_EQ(shipped_scenario_dir(), dir);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ppfxt::numeric
