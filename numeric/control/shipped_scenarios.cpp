// The run-time location of the shipped scenarios (numeric/control/shipped_scenarios.hpp).
#include "numeric/control/shipped_scenarios.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace ppfxt::numeric {
namespace {

/// The file whose presence marks a scenario folder.
constexpr const char* kMarker = "sim1.toml";

bool holds_scenarios(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / kMarker, ec);
}

/// <prefix>/share/ppfxt/scenarios for the executable <prefix>/bin/NAME (Linux /proc/self/exe).
std::filesystem::path installed_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().parent_path() / "share" / "ppfxt" / "scenarios";
}

}  // namespace

std::filesystem::path shipped_scenario_dir() {
  if (const char* env = std::getenv("PPFXT_SCENARIO_DIR")) {
    if (holds_scenarios(env)) return env;
    throw std::runtime_error(std::string("PPFXT_SCENARIO_DIR='") + env + "' holds no " + kMarker +
                             " (the shipped scenarios of Section IV)");
  }
  std::vector<std::filesystem::path> looked;
  for (const std::filesystem::path& dir :
       {installed_dir(), std::filesystem::path(PPFXT_SCENARIO_DIR)}) {
    if (dir.empty()) continue;
    if (holds_scenarios(dir)) return dir;
    looked.push_back(dir);
  }
  std::string where;
  for (const auto& d : looked) {
    if (!where.empty()) where += ", ";
    where += d.string();
  }
  throw std::runtime_error(std::string("the shipped scenarios (") + kMarker +
                           ") are in none of: " + where + "; set PPFXT_SCENARIO_DIR");
}

}  // namespace ppfxt::numeric
