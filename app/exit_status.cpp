#include "app/exit_status.hpp"

namespace ppfxt::app {

ExitCode exit_code_of(const std::exception& e) noexcept {
  return dynamic_cast<const UsageError*>(&e) ? kBadInput : kInternalError;
}

}  // namespace ppfxt::app
