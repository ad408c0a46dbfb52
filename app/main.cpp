// ppfxt: the command line. Exit codes (DESIGN.md section 4): 0 done, 1 --strict and a claim
// fails, 2 bad input, 3 internal error.
#include <cstdio>
#include <exception>
#include <vector>

#include <fmt/core.h>

#include "app/cli.hpp"

int main(int argc, char** argv) {
  using namespace ppfxt::app;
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
  } catch (const std::exception& e) {
    fmt::print(stderr, "ppfxt: internal error while setting up: {}\n", e.what());
    return kInternalError;
  }
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    root.exit(e);  // prints CLI11's message naming the option
    return kBadInput;
  }
  try {
    for (auto& c : commands) {
      if (c.app && c.app->parsed()) return c.run();
    }
    return kBadInput;
  } catch (const UsageError& e) {
    fmt::print(stderr, "ppfxt: {}\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "ppfxt: {}\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "ppfxt: internal error: {}\n", e.what());
    return kInternalError;
  }
}
