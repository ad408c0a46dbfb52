#include "app/interrupt.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "numeric/report/gnuplot.hpp"

namespace ppfxt::app {

namespace {

/// The signals that end ppfxt with cleanup.
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

/// Deepest directory nesting the handler descends into (the outputs are at most two levels
/// deep: <out>/figures/<name>.png); deeper entries are left rather than risking the stack.
constexpr int kMaxDepth = 8;

/// Bytes of directory entries read per getdents64 call (on the signal handler's stack, once per
/// level).
constexpr std::size_t kDirentBuffer = 2048;

enum SlotState : int { kFree = 0, kFilling = 1, kActive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  CleanupKind kind = CleanupKind::file;
  char path[InterruptCleanup::kMaxPathBytes] = {};
};
static_assert(std::atomic<int>::is_always_lock_free, "read from a signal handler");

Slot g_slots[InterruptCleanup::kSlots];
pthread_t g_main_thread;
volatile sig_atomic_t g_cleaning = 0;

bool is_dot_or_dotdot(const char* name) {
  return name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
}

/// Removes `name` in directory `dirfd` and everything below it; system calls only.
void remove_at(int dirfd, const char* name, int depth) noexcept {
  if (::unlinkat(dirfd, name, 0) == 0 || errno == ENOENT) return;
  if (depth >= kMaxDepth) return;
  const int fd = ::openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buf[kDirentBuffer];
  // Entries are removed while the directory is read: read it again from the start until a pass
  // finds nothing but "." and "..".
  for (bool removed_any = true; removed_any;) {
    removed_any = false;
    if (::lseek(fd, 0, SEEK_SET) != 0) break;
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + off);
        off += d->d_reclen;
        if (is_dot_or_dotdot(d->d_name)) continue;
        remove_at(fd, d->d_name, depth + 1);
        removed_any = true;
      }
    }
  }
  ::close(fd);
  ::unlinkat(dirfd, name, AT_REMOVEDIR);
}

void remove_slot(const Slot& s) noexcept {
  switch (s.kind) {
    case CleanupKind::file:
      ::unlink(s.path);
      break;
    case CleanupKind::empty_dir:
      ::rmdir(s.path);
      break;
    case CleanupKind::tree:
      remove_tree_signal_safe(s.path);
      break;
  }
}

extern "C" void on_terminating_signal(int sig) {
  const int saved_errno = errno;
  if (!::pthread_equal(::pthread_self(), g_main_thread)) {
    // Pending on the main thread until it can take it (also while it blocks interrupts).
    ::pthread_kill(g_main_thread, sig);
    errno = saved_errno;
    return;
  }
  if (g_cleaning) return;
  g_cleaning = 1;
  numeric::stop_running_gnuplot();
  // Two passes: a folder created above a staging folder is empty (and removable) only once the
  // staging folder is gone, whatever their slot order.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = InterruptCleanup::kSlots; i-- > 0;) {
      if (g_slots[i].state.load(std::memory_order_acquire) == kActive) remove_slot(g_slots[i]);
    }
  }
  // Die of the same signal: default action, then re-raised; it is delivered when the handler
  // returns (the signal is blocked while its handler runs).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);
  errno = saved_errno;
}

}  // namespace

bool remove_tree_signal_safe(const char* path) noexcept {
  remove_at(AT_FDCWD, path, 0);
  return ::access(path, F_OK) != 0 && errno == ENOENT;
}

void install_interrupt_cleanup() {
  g_main_thread = ::pthread_self();
  struct sigaction sa {};
  sa.sa_handler = on_terminating_signal;
  ::sigemptyset(&sa.sa_mask);
  for (int s : kSignals) ::sigaddset(&sa.sa_mask, s);  // one cleanup at a time
  sa.sa_flags = SA_RESTART;
  for (int s : kSignals) {
    struct sigaction old {};
    ::sigaction(s, nullptr, &old);
    // A signal the caller ignores (nohup, a shell's background job) stays ignored.
    if (old.sa_handler == SIG_IGN) continue;
    ::sigaction(s, &sa, nullptr);
  }
}

InterruptCleanup::InterruptCleanup(const std::filesystem::path& path, CleanupKind kind) {
  const std::string text = path.string();
  if (text.size() + 1 > kMaxPathBytes) {
    throw std::runtime_error("path too long to clean up on interruption: " + text);
  }
  for (std::size_t i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kFilling)) {
      g_slots[i].kind = kind;
      std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
      g_slots[i].state.store(kActive, std::memory_order_release);
      slot_ = i;
      return;
    }
  }
  throw std::runtime_error("more than " + std::to_string(kSlots) +
                           " temporary paths registered at once: " + text);
}

void InterruptCleanup::release() noexcept {
  if (!active_) return;
  active_ = false;
  g_slots[slot_].state.store(kFree, std::memory_order_release);
}

BlockInterrupts::BlockInterrupts() {
  sigset_t block;
  ::sigemptyset(&block);
  for (int s : kSignals) ::sigaddset(&block, s);
  ::pthread_sigmask(SIG_BLOCK, &block, &old_);
}

BlockInterrupts::~BlockInterrupts() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

}  // namespace ppfxt::app
