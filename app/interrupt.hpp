// Cleanup when a signal ends ppfxt (Ctrl-C = SIGINT, SIGTERM, SIGHUP): the temporary paths the
// command registered are removed, a running gnuplot is stopped (numeric/report/gnuplot.hpp), and
// the process then dies of the same signal (exit status 128 + signal for the shell).
//
// The handler is async-signal-safe: the registry is a fixed table of fixed-size path buffers
// published with lock-free atomics (no allocation), and removal uses only system calls (unlinkat,
// openat, getdents64, close). It runs the cleanup in the main thread: a signal delivered to
// another thread is forwarded there with pthread_kill, so the cleanup never races the main
// thread, the only one that writes files. A second signal during the cleanup is ignored until the
// cleanup is done.
//
// Registering and releasing are for the main thread only.
#pragma once

#include <signal.h>

#include <cstddef>
#include <filesystem>

namespace ppfxt::app {

/// Installs the handlers for SIGINT, SIGTERM and SIGHUP; call once from main().
void install_interrupt_cleanup();

/// What the handler removes at a registered path.
enum class CleanupKind {
  tree,       ///< a directory with everything inside it
  empty_dir,  ///< a directory, only if it is empty (rmdir)
  file,       ///< one file (unlink)
};

/// Registers `path` for removal if a signal ends the process, until release() or destruction.
/// Throws std::runtime_error if the path is longer than kMaxPathBytes or all kSlots are taken.
class InterruptCleanup {
 public:
  /// Registered paths at a time: a command registers its staging folder, the folders it had to
  /// create above it and one temporary file.
  static constexpr std::size_t kSlots = 32;
  /// Longest registered path in bytes (PATH_MAX of Linux).
  static constexpr std::size_t kMaxPathBytes = 4096;

  InterruptCleanup(const std::filesystem::path& path, CleanupKind kind);
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;
  ~InterruptCleanup() { release(); }

  /// The path is no longer removed on a signal.
  void release() noexcept;

 private:
  std::size_t slot_;
  bool active_ = true;
};

/// Removes the tree at `path` with the same system calls the signal handler uses (for tests and
/// the normal path). Returns true when nothing is left at `path`.
bool remove_tree_signal_safe(const char* path) noexcept;

/// SIGINT, SIGTERM and SIGHUP blocked in the calling thread while alive (a rename sequence that
/// must not be cut in two); a signal that arrives meanwhile is handled at destruction.
class BlockInterrupts {
 public:
  BlockInterrupts();
  BlockInterrupts(const BlockInterrupts&) = delete;
  BlockInterrupts& operator=(const BlockInterrupts&) = delete;
  ~BlockInterrupts();

 private:
  sigset_t old_{};
};

}  // namespace ppfxt::app
