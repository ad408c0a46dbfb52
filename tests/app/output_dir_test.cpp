// Tests of app/output_dir.cpp and the removal of app/interrupt.cpp, in process: a committed
// staging folder replaces the old output as a whole; without commit (an error) nothing is left,
// not even the folders created on the way; the location checks throw UsageError naming --out.
#include "app/output_dir.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "app/cli.hpp"
#include "app/interrupt.hpp"
#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

namespace fs = std::filesystem;
using namespace exe_test;  // tests/app/run_exe.hpp

TEST(StagedOutput, CommitReplacesTheOldFolderAsAWhole) {
  TempDir dir;
  const fs::path out = dir.path / "sim";
  fs::create_directories(out);
  std::ofstream(out / "old_run.csv") << "old\n";
  std::ofstream(out / "summary.json") << "old\n";
  {
    StagedOutput staged("out", out, simulate_output_owned);
    EXPECT_EQ(staged.staging().parent_path(), fs::weakly_canonical(dir.path));
    std::ofstream(staged.staging() / "summary.json") << "new\n";
    EXPECT_EQ(slurp(out / "summary.json"), "old\n");  // untouched until the commit
    EXPECT_EQ(staged.final_path(staged.staging() / "summary.json"),
              fs::weakly_canonical(out) / "summary.json");
    staged.commit();
  }
  EXPECT_EQ(slurp(out / "summary.json"), "new\n");
  EXPECT_FALSE(fs::exists(out / "old_run.csv"));  // no old file beside the new ones
  EXPECT_EQ(dir.entries(), 1u);                   // no staging folder left
}

TEST(StagedOutput, WithoutCommitNothingIsLeft) {
  TempDir dir;
  const fs::path out = dir.path / "a" / "b" / "rep";
  {
    StagedOutput staged("out", out, verify_output_owned);
    fs::create_directories(staged.staging() / "figures");
    std::ofstream(staged.staging() / "figures" / "x.png") << "png";
    EXPECT_TRUE(fs::exists(dir.path / "a" / "b"));
  }
  EXPECT_EQ(dir.entries(), 0u);  // "a" and "a/b" were created for it and are removed again
}

TEST(StagedOutput, LocationChecksNameTheFlag) {
  TempDir dir;
  std::ofstream(dir.path / "file") << "x";
  fs::create_directories(dir.path / "mine");
  std::ofstream(dir.path / "mine" / "thesis.tex") << "x";
  for (const auto& [target, why] : std::vector<std::pair<fs::path, std::string>>{
           {dir.path / "file", "is a file"},
           {dir.path / "file" / "sub", "is a file"},
           {dir.path / "mine", "thesis.tex"},
           {"/proc/ppfxt_output_dir_test", "cannot be written"},
           {fs::current_path(), "current folder"},
           {"/", "root folder"}}) {
    SCOPED_TRACE(target.string());
    try {
      StagedOutput staged("out", target, simulate_output_owned);
      ADD_FAILURE() << "accepted";
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--out: ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(slurp(dir.path / "mine" / "thesis.tex"), "x");
  EXPECT_EQ(dir.entries(), 2u);
}

TEST(StagedOutput, StagingFoldersOfDeadProcessesAreRemoved) {
  TempDir dir;
  // pid_max of Linux is at most 2^22: no process has this pid.
  const fs::path stale = dir.path / ".sim.ppfxt-staging-99999999";
  fs::create_directories(stale);
  std::ofstream(stale / "proposed.csv") << "half";
  const fs::path other = dir.path / ".other.ppfxt-staging-99999999";  // another folder's
  fs::create_directories(other);
  {
    StagedOutput staged("out", dir.path / "sim", simulate_output_owned);
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_TRUE(fs::exists(other));
  }
}

TEST(StagedOutput, OwnedRules) {
  EXPECT_TRUE(verify_output_owned("verification.json", false));
  EXPECT_TRUE(verify_output_owned("figures", true));
  EXPECT_TRUE(verify_output_owned("figures/settling_tradeoff.png", false));
  EXPECT_TRUE(verify_output_owned("figures/.settling_tradeoff.png.ppfxt-12-0.dat", false));
  EXPECT_FALSE(verify_output_owned("figures/notes.txt", false));
  EXPECT_FALSE(verify_output_owned("src", true));
  EXPECT_TRUE(simulate_output_owned("proposed.csv", false));
  EXPECT_TRUE(simulate_output_owned("summary.json", false));
  EXPECT_FALSE(simulate_output_owned("verification.json", false));
  EXPECT_FALSE(simulate_output_owned("figures", true));
  EXPECT_TRUE(report_output_owned("verification.md", false));
  EXPECT_FALSE(report_output_owned("figures", true));
  EXPECT_FALSE(report_output_owned("notes.txt", false));
  EXPECT_TRUE(codegen_output_owned("ppfxt_eta.h", false));
  EXPECT_TRUE(codegen_output_owned("eta_kernels.hpp", false));
  EXPECT_TRUE(codegen_output_owned("ppfxt_eta_mex.c", false));
  EXPECT_TRUE(codegen_output_owned("ppfxt_eta_model_myexp.hpp", false));
  EXPECT_TRUE(codegen_output_owned("ppfxt_eta_model_myexp_mex.c", false));
  EXPECT_FALSE(codegen_output_owned("main.c", false));
  EXPECT_FALSE(codegen_output_owned("ppfxt_eta_model_x", true));
  EXPECT_FALSE(codegen_output_owned("src/ppfxt_eta.h", false));
}

TEST(StagedOutput, ASymbolicLinkAsDirIsRefusedAndItsTargetUntouched) {
  // `--out link` with link -> a folder elsewhere (/etc, say) must not write there.
  TempDir dir;
  const fs::path victim = dir.path / "victim";
  fs::create_directories(victim);
  fs::create_directory_symlink(victim, dir.path / "link");
  for (const auto& owned : {simulate_output_owned, verify_output_owned, report_output_owned,
                            codegen_output_owned, montecarlo_output_owned}) {
    try {
      StagedOutput staged("out", dir.path / "link", owned);
      std::ofstream(staged.staging() / "summary.json") << "x";
      staged.commit();
      ADD_FAILURE() << "accepted";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--out: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("is a symbolic link"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(fs::is_symlink(dir.path / "link"));
  EXPECT_TRUE(fs::is_empty(victim));
  EXPECT_EQ(dir.entries(), 2u);  // no staging folder beside it
  // A link above DIR is the user's own path: followed.
  {
    StagedOutput staged("out", dir.path / "link" / "sub", simulate_output_owned);
    std::ofstream(staged.staging() / "summary.json") << "x";
    staged.commit();
  }
  EXPECT_TRUE(fs::exists(victim / "sub" / "summary.json"));
}

TEST(StagedOutput, AnOverlongDirIsRefusedBeforeAnythingIsCreated) {
  // The staging path and the files below DIR must fit NAME_MAX, PATH_MAX and InterruptCleanup.
  TempDir dir;
  std::string deep;
  for (int i = 0; i < 40; ++i) deep += std::string(99, 'd') + "/";
  std::string many;  // 33 short folders: more than InterruptCleanup's 32 slots
  for (int i = 0; i < 33; ++i) many += "a/";
  for (const fs::path& target :
       {dir.path / std::string(4000, 'o'), dir.path / std::string(201, 'o'),
        dir.path / deep / "out", dir.path / many / "out"}) {
    try {
      StagedOutput staged("out", target, simulate_output_owned);
      ADD_FAILURE() << "accepted";
    } catch (const UsageError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("--out: ", 0), 0u) << what;
      EXPECT_TRUE(what.find("bytes") != std::string::npos ||
                  what.find("folders created on the way") != std::string::npos)
          << what;
      EXPECT_LT(what.size(), 400u) << what;  // the path is shortened in the message
    }
  }
  EXPECT_EQ(dir.entries(), 0u);
  // The longest name accepted works.
  {
    StagedOutput staged("out", dir.path / std::string(200, 'o'), simulate_output_owned);
    staged.commit();
  }
  EXPECT_TRUE(fs::is_directory(dir.path / std::string(200, 'o')));
}

TEST(Interrupt, SignalSafeRemovalRemovesATree) {
  TempDir dir;
  const fs::path root = dir.path / "tree";
  for (int i = 0; i < 200; ++i) {  // more entries than one getdents64 buffer holds
    std::string sub = "d";         // appended: GCC 12's -Wrestrict misfires on "literal" + string
    sub += std::to_string(i % 7);
    std::string name = "file_with_a_long_name_";
    name += std::to_string(i);
    name += ".csv";
    fs::create_directories(root / sub);
    std::ofstream(root / sub / name) << i;
  }
  fs::create_symlink("/etc", root / "link");  // removed as a link, never followed
  EXPECT_TRUE(remove_tree_signal_safe(root.c_str()));
  EXPECT_FALSE(fs::exists(root));
  EXPECT_TRUE(fs::exists("/etc/passwd"));
  EXPECT_TRUE(remove_tree_signal_safe(root.c_str()));  // nothing there: nothing to do
}

}  // namespace
}  // namespace ppfxt::app
