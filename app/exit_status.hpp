// The exit code of an exception that ends a subcommand (DESIGN.md section 4): bad user input
// alone is exit 2, and only UsageError (app/cli.hpp) means bad user input: a subcommand turns
// what the user typed into a UsageError naming the flag and the paper's constraint. Every other
// exception, std::invalid_argument and std::logic_error from a broken invariant or a violated
// precondition inside ppfxt included, is an internal error, exit 3.
#pragma once

#include <exception>

#include "app/cli.hpp"

namespace ppfxt::app {

/// kBadInput for a UsageError, kInternalError for every other exception.
ExitCode exit_code_of(const std::exception& e) noexcept;

}  // namespace ppfxt::app
