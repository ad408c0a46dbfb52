// libFuzzer target: the ppfxt command line. The input is split at '\n' into arguments; the root
// app is set up as app/main.cpp does and parses them; `eta` (cheap) also runs, the other
// subcommands only parse (they start long computations). Accepted outcomes: a parse error, a
// UsageError or std::invalid_argument (exit 2 in main), help/version, or a finished eta.
// Anything else (std::logic_error = internal error, a sanitizer report) is a finding.
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli.hpp"

namespace {
/// Most arguments a run takes (longer inputs are cut: CLI11 cost grows with the count).
constexpr std::size_t kMaxArgs = 64;
}  // namespace

// eta's numbers are not needed: stdout goes to /dev/null (libFuzzer reports on stderr).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (!std::freopen("/dev/null", "w", stdout)) return 1;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ppfxt::app;
  std::vector<std::string> args{"ppfxt"};
  std::string cur;
  for (std::size_t i = 0; i < size && args.size() < kMaxArgs; ++i) {
    if (data[i] == '\n') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += static_cast<char>(data[i]);
    }
  }
  if (args.size() < kMaxArgs) args.push_back(cur);
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());

  CLI::App root{"ppfxt"};
  root.require_subcommand(1);
  root.set_version_flag("--version", "fuzz");
  std::vector<Command> commands{add_verify_command(root),   add_settle_command(root),
                                add_simulate_command(root), add_eta_command(root),
                                add_codegen_command(root),  add_certify_command(root)};
  try {
    root.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Error&) {
    return 0;
  }
  try {
    for (auto& c : commands) {
      if (c.app && c.app->parsed() && c.app->get_name() == "eta") c.run();
    }
  } catch (const UsageError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
