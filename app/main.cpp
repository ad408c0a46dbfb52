// ppfxt: the command line. Exit codes (docs/design.md section 8): 0 done, 1 --strict and a claim
// fails, 2 bad input, 3 internal error, 4 a run stopped where its law had no finite value
// (`simulate`, output written). Every message on stderr goes through printable()
// (app/exit_status.hpp): messages quote the user's files and arguments.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/exit_status.hpp"
#include "app/interrupt.hpp"

namespace {

/// A standard stream the caller closed (`ppfxt ... >&-`) is opened read-only on /dev/null: writes
/// to it then fail (EBADF) and are reported, and no file ppfxt opens can take its number and
/// receive the output meant for the stream.
void reserve_closed_std_streams() {
  for (int fd : {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO}) {
    if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
      const int null_fd = ::open("/dev/null", O_RDONLY);
      if (null_fd >= 0 && null_fd != fd) {
        ::dup2(null_fd, fd);
        ::close(null_fd);
      }
    }
  }
}

/// Flushes stdout; exit code 2 with a message if anything written to it was lost (full disk,
/// closed stream), so a lost result is never exit code 0.
int finish_stdout(int code) {
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int err = errno;
    std::fprintf(stderr, "ppfxt: cannot write the output to standard output: %s\n",
                 err ? std::strerror(err) : "write error");
    return code == ppfxt::app::kDone ? ppfxt::app::kBadInput : code;
  }
  return code;
}

/// The flags of the root command (before the subcommand).
bool is_root_flag(const std::string& arg) {
  return arg == "-h" || arg == "--help" || arg == "--version";
}

/// The first word that is not an option: the subcommand (the root has flags only).
const char* first_word(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return nullptr;
}

/// An option before the subcommand that the root does not know (CLI11 would only say that a
/// subcommand is required).
const char* unknown_root_option(int argc, char** argv) {
  for (int i = 1; i < argc && argv[i][0] == '-'; ++i) {
    if (!is_root_flag(argv[i])) return argv[i];
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ppfxt::app;
  reserve_closed_std_streams();
  install_interrupt_cleanup();
  CLI::App root{
      "ppfxt: verification suite for 'Prescribed Performance Adaptive Fixed-Time "
      "Attitude Tracking Control of a 3-DOF Helicopter with Small Overshoot'"};
  root.require_subcommand(1);
  root.set_version_flag("--version", PPFXT_VERSION);
  std::vector<Command> commands;
  try {
    commands.push_back(add_verify_command(root));
    commands.push_back(add_settle_command(root));
    commands.push_back(add_simulate_command(root));
    commands.push_back(add_eta_command(root));
    commands.push_back(add_codegen_command(root));
    commands.push_back(add_certify_command(root));
    commands.push_back(add_montecarlo_command(root));
    commands.push_back(add_merge_command(root));
    commands.push_back(add_model_command(root));
    commands.push_back(add_check_command(root));
  } catch (const std::exception& e) {
    fmt::print(stderr, "ppfxt: internal error while setting up: {}\n", printable(e.what()));
    return kInternalError;
  }
  if (const char* option = unknown_root_option(argc, argv)) {
    fmt::print(stderr, "ppfxt: unknown option '{}' before the subcommand (ppfxt --help)\n",
               printable(option));
    return kBadInput;
  }
  if (const char* word = first_word(argc, argv)) {
    std::string names;
    bool known = false;
    for (const auto& c : commands) {
      known = known || c.app->get_name() == word;
      names += (names.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!known) {
      fmt::print(stderr, "ppfxt: '{}' is not a subcommand (choose one of {}; ppfxt --help)\n",
                 printable(word), names);
      return kBadInput;
    }
  }
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return finish_stdout(root.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return finish_stdout(root.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return finish_stdout(root.exit(e));
  } catch (const CLI::ParseError& e) {
    std::ostringstream out, err;  // CLI11's message naming the option, which quotes argv
    root.exit(e, out, err);
    fmt::print(stdout, "{}", printable(out.str()));
    fmt::print(stderr, "{}", printable(err.str()));
    return kBadInput;
  }
  try {
    for (auto& c : commands) {
      if (c.app && c.app->parsed()) return finish_stdout(c.run());
    }
    return kBadInput;
  } catch (const std::exception& e) {
    if (exit_code_of(e) == kBadInput) {
      fmt::print(stderr, "ppfxt: {}\n", printable(e.what()));
      return kBadInput;
    }
    // fmt::print throws when a write to stdout fails (the buffer filled on a full disk).
    if (std::ferror(stdout)) return finish_stdout(kDone);
    fmt::print(stderr, "ppfxt: internal error: {}\n", printable(e.what()));
    return kInternalError;
  }
}
