// Bad input to a study: the option at fault (`parameter`, as the command line names it without
// the dashes: "p", "only", "require lemma2") and the reason; what() starts with the parameter
// ("p must satisfy 0 < p < 1 per (3); got 1"), so app/ prints it as "--" + what() and exits 2.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace ppfxt::studies {

struct InputError : std::invalid_argument {
  InputError(std::string parameter_name, const std::string& message)
      : std::invalid_argument(message), parameter(std::move(parameter_name)) {}
  std::string parameter;
};

}  // namespace ppfxt::studies
