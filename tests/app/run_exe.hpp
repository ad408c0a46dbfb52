// Test helper: runs the real ppfxt executable (PPFXT_EXE, set by tests/CMakeLists.txt) in a
// fresh working directory and captures its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include "tests/temp_dir.hpp"

namespace ppfxt::app::exe_test {

struct ExeResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

using ppfxt::test::TempDir;

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The argument as one shell word.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

/// Runs `ppfxt args...` with working directory `cwd`; stdout and stderr go to files outside
/// `cwd`, so a test can check that the command itself wrote nothing there.
inline ExeResult run_ppfxt(const std::vector<std::string>& args, const std::filesystem::path& cwd) {
  const auto base =
      std::filesystem::temp_directory_path() / ("ppfxt_app_test_io_" + std::to_string(::getpid()));
  const auto out = base.string() + ".out", err = base.string() + ".err";
  // Appended piece by piece: GCC 12's -Wrestrict misfires on `"literal" + std::string&&`.
  std::string cmd = "cd ";
  cmd += shell_quote(cwd.string());
  cmd += " && ";
  cmd += shell_quote(PPFXT_EXE);
  for (const auto& a : args) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  cmd += " >";
  cmd += shell_quote(out);
  cmd += " 2>";
  cmd += shell_quote(err);
  cmd += " </dev/null";
  const int status = std::system(cmd.c_str());
  ExeResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace ppfxt::app::exe_test
