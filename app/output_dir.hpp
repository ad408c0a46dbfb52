// The output folder of a command (--out DIR of verify, simulate, montecarlo, merge, model check
// and codegen: every file ppfxt writes goes through it), replaced as a whole: the
// new content is written into a hidden staging folder beside DIR (.DIR.ppfxt-staging-PID) and
// put in place by one rename. If DIR already exists the two are swapped atomically
// (renameat2 RENAME_EXCHANGE) and the old content, now under the staging name, is removed. At any
// moment -- an error, Ctrl-C, SIGTERM -- DIR is either the old folder whole or the new one whole,
// and the staging folder is removed (on a signal by app/interrupt.hpp).
//
// The constructor checks the location before any work and throws UsageError ("--out: ...", exit
// code 2) with the reason when
//   - DIR is a file, or a file is in the way on the path to it;
//   - DIR or a folder to create on the way cannot be created (read-only file system, /proc,
//     no permission), or the staging folder cannot be created beside it;
//   - DIR exists and holds an entry the command does not write (`owned` says which it writes):
//     replacing the folder would delete it; or DIR cannot be renamed (an immutable folder: the
//     check swaps it with the empty staging folder and back, signals blocked);
//   - DIR is the current directory or one of its parents, or a mount point (a rename cannot
//     replace it);
//   - DIR is a symbolic link (replacing it would write where it points; links above DIR are
//     followed), or a name in its path is longer than 200 bytes, or the whole longer than 3000
//     (the staging folder and the files below DIR must fit NAME_MAX and PATH_MAX), or more than
//     16 folders would have to be created on the way to it.
// Folders created on the way to DIR are removed again if the command does not commit. Staging
// folders of DIR left by processes that no longer exist (SIGKILL: no handler ran) are removed.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/interrupt.hpp"

namespace ppfxt::app {

class StagedOutput {
 public:
  /// Whether an entry of an existing DIR (its path relative to DIR, and whether it is a folder)
  /// is one the command writes. A folder is owned only if everything in it is.
  using Owned = std::function<bool(const std::filesystem::path& relative, bool is_dir)>;

  /// `flag` names the option in messages ("out"); see the header comment for the checks.
  StagedOutput(const std::string& flag, const std::filesystem::path& target, Owned owned);
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  /// Without commit(): removes the staging folder and the folders created on the way.
  ~StagedOutput();

  /// The folder to write the new content into.
  const std::filesystem::path& staging() const { return staging_; }
  /// DIR, absolute and normalised.
  const std::filesystem::path& target() const { return target_; }
  /// The path `p` inside staging() as it will be once committed (for messages and JSON).
  std::filesystem::path final_path(const std::filesystem::path& p) const;

  /// Runs `write` (writing into staging()). A std::runtime_error (std::system_error included)
  /// that the location caused -- its message names ENOSPC, EDQUOT, EIO, EROFS or EFBIG, or the
  /// file system has no block left -- becomes UsageError "--out: cannot write into 'DIR': ..."
  /// (exit code 2: the location, not ppfxt, is at fault); others pass unchanged.
  void write(const std::function<void()>& write) const;

  /// Puts the staging folder in place of DIR (see the header comment). Throws
  /// std::runtime_error if the rename fails (DIR then stays as it was).
  void commit();

 private:
  bool location_at_fault(const std::string& message) const;

  std::string flag_;
  std::filesystem::path target_, staging_;
  std::vector<std::filesystem::path> created_;  ///< folders made on the way, outermost first
  std::vector<std::unique_ptr<InterruptCleanup>> cleanups_;
  bool committed_ = false;
};

/// The Owned rule of `ppfxt verify`: verification.json, verification.md, figures/ with PNGs.
bool verify_output_owned(const std::filesystem::path& relative, bool is_dir);
/// The Owned rule of `ppfxt simulate`: <run>.csv, summary.json, <figure>.png.
bool simulate_output_owned(const std::filesystem::path& relative, bool is_dir);
/// What `ppfxt model check --out` writes: verification.json, verification.md.
bool report_output_owned(const std::filesystem::path& relative, bool is_dir);
/// What `ppfxt codegen` writes: ppfxt_eta.h, eta_kernels.hpp, ppfxt_eta_mex.c and a model's
/// ppfxt_eta_model_<name>.h, .hpp, _mex.c.
bool codegen_output_owned(const std::filesystem::path& relative, bool is_dir);
/// What `ppfxt montecarlo` writes: montecarlo.json, runs.csv, worst-run CSVs, *.png.
bool montecarlo_output_owned(const std::filesystem::path& relative, bool is_dir);

}  // namespace ppfxt::app
