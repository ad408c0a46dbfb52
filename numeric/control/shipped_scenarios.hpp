// Where the shipped scenarios (scenarios/sim1.toml, sim2.toml: the Section IV runs that the
// closed-loop claims of `verify` simulate) are found at run time.
//
// In order: the folder named by the environment variable PPFXT_SCENARIO_DIR; the installed copy
// beside the running executable (<prefix>/bin/ppfxt -> <prefix>/share/ppfxt/scenarios, as
// `cmake --install` lays it out); the source tree the build was configured from. The first that
// holds sim1.toml is taken. Throws std::runtime_error naming every place looked at when none does
// (or when PPFXT_SCENARIO_DIR is set but does not hold it: a set variable is never passed over).
#pragma once

#include <filesystem>

namespace ppfxt::numeric {

std::filesystem::path shipped_scenario_dir();

}  // namespace ppfxt::numeric
