// Interrupting ppfxt (app/interrupt.hpp, app/output_dir.hpp): `ppfxt simulate` (a short Sim II)
// and `ppfxt verify --only` are sent SIGTERM or SIGINT at evenly spread moments of a run -- from
// the start through the simulation or the claims, the figures and the final rename -- into a
// folder that holds an earlier output, and into none. After each, the output folder is either
// the earlier output whole or the new one whole, and no other entry (no staging folder, no
// hidden temporary) is left in the working directory.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;
using namespace exe_test;  // tests/app/run_exe.hpp
using Snapshot = std::map<std::string, std::string>;

/// Moments at which the signal is sent: k / kMoments of the uninterrupted run's wall time,
/// k = 0 .. kMoments (the last one at or after its end).
constexpr int kMoments = 8;

Snapshot snapshot(const fs::path& dir) {
  Snapshot files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    files[fs::relative(e.path(), dir).string()] =
        e.is_directory() ? std::string("<dir>") : slurp(e.path());
  }
  return files;
}

std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

/// Starts `ppfxt args...` in `cwd` with stdout and stderr on /dev/null; returns its pid.
pid_t spawn_ppfxt(const std::vector<std::string>& args, const fs::path& cwd) {
  std::vector<std::string> all{PPFXT_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(127);
    std::FILE* null_out = std::freopen("/dev/null", "w", stdout);
    std::FILE* null_err = std::freopen("/dev/null", "w", stderr);
    (void)null_out;
    (void)null_err;
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Runs the command once uninterrupted; returns its wall time in seconds.
double timed_run(const std::vector<std::string>& args, const fs::path& cwd) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto res = run_ppfxt(args, cwd);
  EXPECT_EQ(res.exit_code, 0) << res.err;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The two acceptable states of the output folder after an interruption.
struct Outcomes {
  Snapshot old;                                 ///< empty: there was no earlier output
  std::function<bool(const fs::path&)> is_new;  ///< a complete new output
};

void interrupt_at_moments(const std::vector<std::string>& args, const fs::path& cwd,
                          const std::string& out, double run_seconds, const Outcomes& ok,
                          bool keep_old) {
  const std::set<std::string> entries_before = names(cwd);
  for (int k = 0; k <= kMoments; ++k) {
    for (int sig : {SIGTERM, SIGINT}) {
      SCOPED_TRACE("signal " + std::to_string(sig) + " at " + std::to_string(k) + "/" +
                   std::to_string(kMoments) + " of " + std::to_string(run_seconds) + " s");
      if (!keep_old) fs::remove_all(cwd / out);
      const Snapshot before = snapshot(cwd / out);
      const pid_t pid = spawn_ppfxt(args, cwd);
      ASSERT_GT(pid, 0);
      std::this_thread::sleep_for(std::chrono::duration<double>(run_seconds * k / kMoments));
      ::kill(pid, sig);
      int status = 0;
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
      // Either the signal ended it, or it had already finished successfully.
      if (WIFSIGNALED(status)) {
        EXPECT_EQ(WTERMSIG(status), sig);
      } else {
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
      }
      const Snapshot after = snapshot(cwd / out);
      const bool is_old = after == before;
      const bool is_new = fs::exists(cwd / out) && ok.is_new(cwd / out);
      EXPECT_TRUE(is_old || is_new) << after.size() << " entries in " << out;
      std::set<std::string> entries = names(cwd);
      entries.erase(out);
      std::set<std::string> expected = entries_before;
      expected.erase(out);
      EXPECT_EQ(entries, expected) << "a temporary was left beside " << out;
    }
  }
}

std::string short_scenario_text() {
  std::string text = slurp(fs::path(PPFXT_SOURCE_DIR) / "scenarios" / "sim2.toml");
  const auto pos = text.find("horizon = 20.0");
  text.replace(pos, 14, "horizon = 1.5");
  return text;
}

TEST(Interrupt, SimulateLeavesTheOldOutputOrTheNewOneAndNoTemporary) {
  TempDir dir;
  std::ofstream(dir.path / "short.toml") << short_scenario_text();
  const std::vector<std::string> args{"simulate", "short.toml", "--out", "sim", "--threads", "1"};
  const double seconds = timed_run(args, dir.path);
  const Snapshot reference = snapshot(dir.path / "sim");
  ASSERT_TRUE(reference.count("summary.json"));
  ASSERT_TRUE(reference.count("proposed.csv"));
  Outcomes ok;
  ok.is_new = [&](const fs::path& out) {
    const Snapshot s = snapshot(out);
    if (s.size() != reference.size()) return false;
    for (const auto& [name, content] : reference) {
      if (!s.count(name)) return false;
      // The simulation is deterministic: the CSVs are byte for byte the reference's.
      if (fs::path(name).extension() == ".csv" && s.at(name) != content) return false;
    }
    return !nlohmann::json::parse(s.at("summary.json"))["runs"].empty();
  };
  // An earlier output with a marker, so that "old whole" and "new whole" differ.
  std::ofstream(dir.path / "sim" / "summary.json") << R"({"runs": [], "earlier": true})"
                                                   << "\n";
  interrupt_at_moments(args, dir.path, "sim", seconds, ok, true);
  interrupt_at_moments(args, dir.path, "sim", seconds, ok, false);
}

TEST(Interrupt, VerifyLeavesTheOldReportOrTheNewOneAndNoTemporary) {
  TempDir dir;
  const std::vector<std::string> args{"verify", "--only", "lemma1*", "--samples",
                                      "100",    "--out",  "rep"};
  const double seconds = timed_run(args, dir.path);
  const Snapshot reference = snapshot(dir.path / "rep");
  ASSERT_TRUE(reference.count("verification.json"));
  Outcomes ok;
  ok.is_new = [&](const fs::path& out) {
    const Snapshot s = snapshot(out);
    if (s.size() != reference.size()) return false;
    for (const auto& [name, content] : reference) {
      if (!s.count(name)) return false;
    }
    return !nlohmann::json::parse(s.at("verification.json"))["claims"].empty();
  };
  std::ofstream(dir.path / "rep" / "verification.md") << "an earlier report\n";
  interrupt_at_moments(args, dir.path, "rep", seconds, ok, true);
}

}  // namespace
}  // namespace ppfxt::app
