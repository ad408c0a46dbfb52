#include "app/output_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "app/cli.hpp"

namespace ppfxt::app {

namespace fs = std::filesystem;

namespace {

/// The longest last component of DIR: the staging folder beside it is named
/// ".DIR.ppfxt-staging-PID" (24 bytes more, pid_max 2^22), and a name is at most NAME_MAX = 255
/// bytes on Linux file systems.
constexpr std::size_t kMaxOutComponent = 200;
/// The longest DIR as an absolute path: the files below it (figures/, a report's temporaries,
/// about 150 bytes) must stay within PATH_MAX = 4096, the longest path InterruptCleanup holds.
constexpr std::size_t kMaxOutPath = 3000;
/// The most folders created on the way to DIR: each is registered for removal on a signal
/// (InterruptCleanup::kSlots = 32 in all, with the staging folder and a command's temporaries).
constexpr std::size_t kMaxCreatedFolders = 16;
/// How much of an over-long --out a message shows.
constexpr std::size_t kShownPathBytes = 80;

/// `p` for a message: at most kShownPathBytes bytes of it.
std::string shown_path(const fs::path& p) {
  const std::string s = p.string();
  if (s.size() <= kShownPathBytes) return s;
  return fmt::format("{}... ({} bytes)", s.substr(0, kShownPathBytes), s.size());
}

/// A hidden temporary an earlier, interrupted ppfxt left (figure or report temporaries): owned,
/// so that the next run's replacement removes it.
bool leftover_temporary(const std::string& name) {
  return !name.empty() && name[0] == '.' &&
         (name.find(".ppfxt-") != std::string::npos || name.find(".tmp-") != std::string::npos);
}

bool has_extension(const fs::path& p, const char* ext) { return p.extension() == ext; }

/// True when `inner` is `outer` or lies inside it (both absolute and normalised).
bool is_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

/// The first entry below `dir` (relative path) that `owned` does not accept; empty if none.
fs::path first_foreign(const fs::path& dir, const fs::path& rel_dir,
                       const StagedOutput::Owned& owned) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const fs::path rel = rel_dir / e.path().filename();
    const bool is_dir = e.symlink_status().type() == fs::file_type::directory;
    if (!owned(rel, is_dir)) return rel;
    if (is_dir) {
      if (auto f = first_foreign(e.path(), rel, owned); !f.empty()) return f;
    }
  }
  return {};
}

/// Removes the staging folders of `target` that a process no longer alive left (killed with
/// SIGKILL, power loss: no handler ran), so that they do not pile up.
void remove_stale_staging(const fs::path& target) {
  const std::string prefix = fmt::format(".{}.ppfxt-", target.filename().string());
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    for (const char* kind : {"staging-", "old-"}) {
      const std::string head = prefix + kind;
      if (name.rfind(head, 0) != 0) continue;
      const std::string digits = name.substr(head.size());
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
      const long pid = std::stol(digits);
      if (pid != static_cast<long>(::getpid()) && ::kill(static_cast<pid_t>(pid), 0) != 0 &&
          errno == ESRCH) {
        remove_tree_signal_safe(e.path().c_str());
      }
    }
  }
}

}  // namespace

bool verify_output_owned(const fs::path& relative, bool is_dir) {
  const std::string name = relative.filename().string();
  if (leftover_temporary(name)) return true;
  const fs::path parent = relative.parent_path();
  if (parent.empty()) {
    if (is_dir) return name == "figures";
    return name == "verification.json" || name == "verification.md";
  }
  return parent == "figures" && !is_dir && has_extension(relative, ".png");
}

bool simulate_output_owned(const fs::path& relative, bool is_dir) {
  const std::string name = relative.filename().string();
  if (is_dir || !relative.parent_path().empty()) return false;
  return leftover_temporary(name) || name == "summary.json" || has_extension(relative, ".csv") ||
         has_extension(relative, ".png");
}

bool report_output_owned(const fs::path& relative, bool is_dir) {
  const std::string name = relative.filename().string();
  if (is_dir || !relative.parent_path().empty()) return false;
  return leftover_temporary(name) || name == "verification.json" || name == "verification.md";
}

bool codegen_output_owned(const fs::path& relative, bool is_dir) {
  const std::string name = relative.filename().string();
  if (is_dir || !relative.parent_path().empty()) return false;
  if (leftover_temporary(name) || name == "ppfxt_eta.h" || name == "eta_kernels.hpp" ||
      name == "ppfxt_eta_mex.c") {
    return true;
  }
  const std::string model = "ppfxt_eta_model_";
  return name.rfind(model, 0) == 0 &&
         (has_extension(relative, ".h") || has_extension(relative, ".hpp") ||
          has_extension(relative, ".c"));
}

bool montecarlo_output_owned(const fs::path& relative, bool is_dir) {
  const std::string name = relative.filename().string();
  if (is_dir || !relative.parent_path().empty()) return false;
  return leftover_temporary(name) || name == "montecarlo.json" || has_extension(relative, ".csv") ||
         has_extension(relative, ".png");
}

StagedOutput::StagedOutput(const std::string& flag, const fs::path& target, Owned owned)
    : flag_(flag) {
  const auto refuse = [&](const std::string& why) {
    throw UsageError(fmt::format("--{}: '{}' {}", flag, shown_path(target), why));
  };
  if (target.empty()) refuse("is not a folder name");
  std::error_code ec;
  fs::path abs = fs::absolute(target, ec);
  if (ec) refuse("cannot be resolved: " + ec.message());
  abs = abs.lexically_normal();
  if (!abs.has_filename()) abs = abs.parent_path();  // "rep/" names the folder rep
  for (const auto& part : abs) {
    if (part.string().size() > kMaxOutComponent) {
      refuse(
          fmt::format("has a name of {} bytes (at most {}: ppfxt writes a staging folder "
                      "beside it)",
                      part.string().size(), kMaxOutComponent));
    }
  }
  if (abs.string().size() > kMaxOutPath) {
    refuse(
        fmt::format("is {} bytes long as an absolute path (at most {}: the files below it must "
                    "stay within PATH_MAX)",
                    abs.string().size(), kMaxOutPath));
  }
  // DIR itself a symbolic link: replacing it would write where the link points (/etc, say), past
  // every check made on the name given. Links above DIR are the user's own path and are followed.
  if (fs::is_symlink(fs::symlink_status(abs, ec))) {
    const fs::path to = fs::read_symlink(abs, ec);
    refuse(
        fmt::format("is a symbolic link (to '{}'): ppfxt replaces --{} as a whole and does "
                    "not follow a link there; give the folder itself",
                    shown_path(to), flag));
  }
  if (const fs::path resolved = fs::weakly_canonical(abs, ec); !ec) abs = resolved;
  if (!abs.has_filename() || abs == abs.root_path()) refuse("is the root folder");
  target_ = abs;
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  if (!ec && is_within(cwd, target_)) {
    refuse(
        "is the current folder or one of its parents (ppfxt replaces the output folder as a "
        "whole; give a folder below it)");
  }
  // The deepest part of the path that exists must be a folder.
  std::vector<fs::path> missing;  // innermost first, target_ itself included if missing
  fs::path existing = target_;
  while (!fs::exists(fs::symlink_status(existing, ec))) {
    missing.push_back(existing);
    existing = existing.parent_path();
  }
  if (missing.size() > kMaxCreatedFolders + 1) {  // DIR itself is made by the rename
    refuse(
        fmt::format("would need {} folders created on the way to it (at most {}): create its "
                    "parent folder first",
                    missing.size() - 1, kMaxCreatedFolders));
  }
  if (!fs::is_directory(fs::status(existing, ec))) {
    if (existing == target_) refuse("is a file, not a folder");
    refuse(fmt::format("cannot be created: '{}' is a file, not a folder", existing.string()));
  }
  if (missing.empty()) {
    struct stat self {
    }, parent{};
    if (::stat(target_.c_str(), &self) == 0 &&
        ::stat(target_.parent_path().c_str(), &parent) == 0 && self.st_dev != parent.st_dev) {
      refuse("is a mount point (a rename cannot replace it; give a folder inside it)");
    }
    fs::path foreign;
    try {
      foreign = first_foreign(target_, {}, owned);
    } catch (const fs::filesystem_error& e) {
      refuse(fmt::format("cannot be read: {}", e.code().message()));
    }
    if (!foreign.empty()) {
      refuse(fmt::format(
          "holds '{}', which this command does not write: replacing the folder would delete it "
          "(give a new or empty folder, or one this command wrote before)",
          foreign.string()));
    }
  }
  try {
    // Parents first; DIR itself appears only by the rename in commit().
    for (std::size_t i = missing.size(); i-- > 1;) {
      cleanups_.push_back(std::make_unique<InterruptCleanup>(missing[i], CleanupKind::empty_dir));
      if (::mkdir(missing[i].c_str(), 0777) != 0) {
        refuse(
            fmt::format("cannot be created: '{}': {}", missing[i].string(), std::strerror(errno)));
      }
      created_.push_back(missing[i]);
    }
    staging_ =
        target_.parent_path() / fmt::format(".{}.ppfxt-staging-{}", target_.filename().string(),
                                            static_cast<long>(::getpid()));
    fs::remove_all(staging_, ec);  // a staging folder of an earlier process with the same pid
    remove_stale_staging(target_);
    cleanups_.push_back(std::make_unique<InterruptCleanup>(staging_, CleanupKind::tree));
    if (::mkdir(staging_.c_str(), 0777) != 0) {
      refuse(fmt::format("cannot be written: creating '{}' beside it: {}", staging_.string(),
                         std::strerror(errno)));
    }
    if (missing.empty()) {
      // Whether commit() will be able to replace DIR (an immutable folder cannot be renamed):
      // swapped and swapped back, with no signal in between (the handler would remove the
      // staging name, then holding the old content).
      const BlockInterrupts block;
      if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) ==
          0) {
        if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) !=
            0) {
          throw std::logic_error(
              fmt::format("cannot swap {} back: {}", target_.string(), std::strerror(errno)));
        }
      } else if (errno != EINVAL && errno != ENOSYS) {
        refuse(fmt::format("cannot be replaced: {}", std::strerror(errno)));
      }
    }
  } catch (...) {
    if (!staging_.empty()) remove_tree_signal_safe(staging_.c_str());
    staging_.clear();
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) ::rmdir(it->c_str());
    created_.clear();
    throw;
  }
}

StagedOutput::~StagedOutput() {
  if (!committed_) {
    if (!staging_.empty()) remove_tree_signal_safe(staging_.c_str());
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) ::rmdir(it->c_str());
  }
}

fs::path StagedOutput::final_path(const fs::path& p) const {
  return target_ / p.lexically_relative(staging_);
}

bool StagedOutput::location_at_fault(const std::string& message) const {
  for (int err : {ENOSPC, EDQUOT, EIO, EROFS, EFBIG}) {
    if (message.find(std::strerror(err)) != std::string::npos) return true;
  }
  struct statvfs fs {};
  return ::statvfs(staging_.c_str(), &fs) == 0 && fs.f_bavail == 0;
}

void StagedOutput::write(const std::function<void()>& write) const {
  try {
    write();
  } catch (const UsageError&) {
    throw;
  } catch (const std::runtime_error& e) {  // std::system_error is one too
    if (!location_at_fault(e.what())) throw;
    throw UsageError(
        fmt::format("--{}: cannot write into '{}': {}", flag_, target_.string(), e.what()));
  }
}

void StagedOutput::commit() {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target_, ec))) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      // The old content is under the staging name now (still registered for cleanup).
      remove_tree_signal_safe(staging_.c_str());
    } else if (errno == EINVAL || errno == ENOSYS) {
      // A file system without RENAME_EXCHANGE: two renames that no signal may cut in two.
      const BlockInterrupts block;
      const fs::path old =
          target_.parent_path() / fmt::format(".{}.ppfxt-old-{}", target_.filename().string(),
                                              static_cast<long>(::getpid()));
      if (::rename(target_.c_str(), old.c_str()) != 0) {
        throw std::runtime_error(
            fmt::format("cannot replace {}: {}", target_.string(), std::strerror(errno)));
      }
      if (::rename(staging_.c_str(), target_.c_str()) != 0) {
        const int err = errno;
        ::rename(old.c_str(), target_.c_str());
        throw std::runtime_error(
            fmt::format("cannot replace {}: {}", target_.string(), std::strerror(err)));
      }
      remove_tree_signal_safe(old.c_str());
    } else {
      throw std::runtime_error(
          fmt::format("cannot replace {}: {}", target_.string(), std::strerror(errno)));
    }
  } else if (::rename(staging_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error(
        fmt::format("cannot create {}: {}", target_.string(), std::strerror(errno)));
  }
  committed_ = true;
  for (auto& c : cleanups_) c->release();
}

}  // namespace ppfxt::app
