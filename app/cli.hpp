// Shared pieces of the ppfxt command line (docs/design.md section 8): exit codes, the exact-number
// parser, and JSON output with 17 significant digits.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <boost/multiprecision/cpp_int.hpp>
#include <nlohmann/json.hpp>

#include "lemmas/rational.hpp"
#include "lemmas/scalar.hpp"
#include "numeric/engine/claim.hpp"
#include "studies/number.hpp"

namespace ppfxt::app {

/// kIncomplete: the output is written, but a run stopped before its horizon where its law had no
/// finite value (`simulate`; the table and summary.json say which run, where and why).
enum ExitCode : int {
  kDone = 0,
  kStrictFailure = 1,
  kBadInput = 2,
  kInternalError = 3,
  kIncomplete = 4
};

/// Bad input: the message names the parameter and the paper's constraint. Exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A number given on the command line (studies/number.hpp says which forms are exact).
using studies::Number;

/// Parses `text` for the parameter `name`; throws UsageError ("--p: '0.6x' is not a number").
Number parse_number(const std::string& name, const std::string& text);

/// Parses the integer flag `name` strictly: decimal digits with an optional non-negative decimal
/// exponent ("20000", "1e7"), nothing else (no sign, no fraction, no hex), within [min, max].
/// Throws UsageError naming the flag, the text and the range, e.g. "--samples: '-1' is not an
/// integer in 1..10000000000 (samples per sampled claim)"; `what` says what the flag counts.
std::uint64_t parse_count(const std::string& name, const std::string& text, std::uint64_t min,
                          std::uint64_t max, const std::string& what);

/// A subcommand: registered on the CLI11 app, run after parsing if it was selected.
/// `--shard K/N` (docs/design.md section 10): 0 <= K < N, N >= 1; throws UsageError otherwise.
numeric::Shard parse_shard(const std::string& text);

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Prints one JSON object on stdout with 17 significant digits for every double.
void print_json(const nlohmann::json& j);
/// Serialises with 17 significant digits (used for files too).
std::string dump_json(const nlohmann::json& j, int indent = 2);

/// True when stderr is a terminal (progress is drawn only then).
bool stderr_is_terminal();

// One factory per subcommand (app/cmd_<name>.cpp).
Command add_verify_command(CLI::App& root);
Command add_settle_command(CLI::App& root);
Command add_simulate_command(CLI::App& root);
Command add_eta_command(CLI::App& root);
Command add_codegen_command(CLI::App& root);
Command add_certify_command(CLI::App& root);
Command add_montecarlo_command(CLI::App& root);
Command add_merge_command(CLI::App& root);
Command add_model_command(CLI::App& root);
Command add_check_command(CLI::App& root);

}  // namespace ppfxt::app
