// The exit code of an exception that ends a subcommand (docs/design.md section 8): bad user input
// alone is exit 2, and only UsageError (app/cli.hpp) means bad user input: a subcommand turns
// what the user typed into a UsageError naming the flag and the paper's constraint. Every other
// exception, std::invalid_argument and std::logic_error from a broken invariant or a violated
// precondition inside ppfxt included, is an internal error, exit 3.
// And the one way a message reaches the terminal: printable() escapes what in it could control
// the terminal, since messages quote the user's files and arguments (a scenario string holding
// ESC or BEL, a file name with a newline).
#pragma once

#include <exception>
#include <string>
#include <string_view>

#include "app/cli.hpp"

namespace ppfxt::app {

/// kBadInput for a UsageError, kInternalError for every other exception.
ExitCode exit_code_of(const std::exception& e) noexcept;

/// `text` with every byte that is not printable escaped: the C0 controls but for '\n' (as \t,
/// \r, \e, \a, ... or \xNN), DEL, the C1 controls U+0080..U+009F (\u0080 .. \u009f: a UTF-8
/// terminal reads U+009B as CSI), U+2028..U+202E and U+2066..U+2069 (line separators and the
/// bidirectional overrides that reorder what is shown) and every byte that is not part of valid
/// UTF-8 (\xNN); a backslash is kept as it is. Valid UTF-8 text (non-ASCII names) passes unchanged.
std::string printable(std::string_view text);

}  // namespace ppfxt::app
