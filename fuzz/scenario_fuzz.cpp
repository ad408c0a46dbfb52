// libFuzzer target: numeric/control/scenario.hpp parse_scenario on arbitrary TOML text. Accepted: a
// Scenario, or std::invalid_argument (the documented error). Anything else is a finding.
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "numeric/control/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)ppfxt::numeric::parse_scenario(text, "fuzz.toml");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
