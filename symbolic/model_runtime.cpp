#include "symbolic/model_runtime.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace ppfxt::symbolic {

namespace fs = std::filesystem;

namespace {

/// The longest compiler output quoted in an error message.
constexpr std::size_t kMaxQuotedOutput = 2000;

std::string hex16(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

/// Whether `st` (an lstat) is owned by this process's user and writable by no one else: what a
/// cache folder, an entry and its files must be for ppfxt to trust them (as ssh's StrictModes
/// and ccache do). "" when it is, else the reason.
std::string untrusted_reason(const struct stat& st) {
  if (st.st_uid != ::geteuid()) {
    return "is owned by uid " + std::to_string(st.st_uid) + ", not by this user (uid " +
           std::to_string(::geteuid()) + ")";
  }
  if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return std::string("is writable by group or others (mode ") + mode + ")";
  }
  return "";
}

/// Refuses `p` unless it is (lstat, no link followed) of `type` (S_IFDIR, S_IFREG) and trusted.
void require_trusted(const fs::path& p, mode_t type, const char* what) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) {
    throw RuntimeCompileError(std::string("model kernel: the ") + what + " " + p.string() +
                              " cannot be read: " + std::strerror(errno));
  }
  if ((st.st_mode & S_IFMT) != type) {
    throw RuntimeCompileError(std::string("model kernel: the ") + what + " " + p.string() +
                              " is not a " + (type == S_IFDIR ? "folder" : "regular file") +
                              " (a symbolic link is not followed); refused");
  }
  if (const std::string why = untrusted_reason(st); !why.empty()) {
    throw RuntimeCompileError(std::string("model kernel: the ") + what + " " + p.string() + " " +
                              why + ": a shared object from there could run anyone's code; " +
                              "refused (chmod go-w it, or give PPFXT_CACHE_DIR a folder of your "
                              "own, or pass --no-cache)");
  }
}

/// A folder above the cache: owned by this user or root, and writable by others only with the
/// sticky bit (/tmp), so that no one else can move the cache folder and put another in its place.
void require_safe_ancestor(const fs::path& p, const fs::path& cache) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return;  // reported when the cache itself is checked
  const bool owner_ok = st.st_uid == ::geteuid() || st.st_uid == 0;
  const bool write_ok = (st.st_mode & (S_IWGRP | S_IWOTH)) == 0 || (st.st_mode & S_ISVTX) != 0;
  if (!owner_ok || !write_ok) {
    throw RuntimeCompileError(
        "model kernel: the cache folder " + cache.string() + " lies in " + p.string() + ", which " +
        (owner_ok ? "others can write (no sticky bit)" : "another user owns") +
        ": they could replace the cache; refused (give PPFXT_CACHE_DIR a folder of your own, or "
        "pass --no-cache)");
  }
}

/// Creates `dir` and its missing parents with mode 0700 (whatever the umask), checking each one
/// it creates and `dir` itself with require_trusted, and the folders above with
/// require_safe_ancestor.
void make_private_dir(const fs::path& dir) {
  std::vector<fs::path> missing;
  fs::path p = dir;
  struct stat st {};
  while (!p.empty() && ::lstat(p.c_str(), &st) != 0 && errno == ENOENT) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0700) != 0 && errno != EEXIST) {
      throw RuntimeCompileError("model kernel: the cache folder " + dir.string() +
                                " cannot be created: " + it->string() + ": " +
                                std::strerror(errno));
    }
    if (::lstat(it->c_str(), &st) == 0 && st.st_uid == ::geteuid() &&
        (st.st_mode & S_IFMT) == S_IFDIR) {
      ::chmod(it->c_str(), 0700);  // the umask may have taken the owner's bits
    }
    require_trusted(*it, S_IFDIR, "cache folder");
  }
  const fs::path real = fs::weakly_canonical(dir);
  require_trusted(real, S_IFDIR, "cache folder");
  // The folders above it, as named (a link to it may sit there) and as it really is.
  for (const fs::path& start : {dir, real}) {
    for (fs::path a = start.parent_path(); !a.empty(); a = a.parent_path()) {
      require_safe_ancestor(a, dir);
      if (a == a.parent_path()) break;
    }
  }
}

bool read_file(const fs::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

void write_file(const fs::path& p, const std::string& text) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw RuntimeCompileError("model kernel: cannot write " + p.string() + ": " +
                              std::strerror(errno));
  }
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      throw RuntimeCompileError("model kernel: cannot write " + p.string() + ": " +
                                std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    throw RuntimeCompileError("model kernel: cannot write " + p.string() + ": " +
                              std::strerror(errno));
  }
}

/// The compiler as an absolute path: a name is looked up on PATH.
std::string find_compiler(const RuntimeOptions& o) {
  std::string cc = o.compiler;
  if (cc.empty()) cc = env("PPFXT_CC");
  if (cc.empty()) cc = "cc";
  const std::string why =
      "a scenario with law.model compiles its kernel at run time with the system C compiler "
      "(set PPFXT_CC to one)";
  if (cc.find('/') != std::string::npos) {
    if (::access(cc.c_str(), X_OK) == 0) return fs::canonical(cc).string();
    throw RuntimeCompileError("no C compiler: '" + cc + "' is not an executable file; " + why);
  }
  std::stringstream path(env("PATH"));
  std::string dir;
  while (std::getline(path, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / cc;
    if (::access(p.c_str(), X_OK) == 0) return fs::canonical(p).string();
  }
  throw RuntimeCompileError("no C compiler: '" + cc + "' is not on PATH; " + why);
}

/// The compiler's identity in the cache key: its resolved path, size and modification time.
std::string compiler_identity(const std::string& cc) {
  struct stat st {};
  if (::stat(cc.c_str(), &st) != 0) throw RuntimeCompileError("no C compiler: cannot stat " + cc);
  return cc + "\n" + std::to_string(st.st_size) + "\n" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

/// Runs argv (no shell) with stdout and stderr into `log`; the exit status, -1 if not run.
int run(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The kernel-<sum>.so of an entry whose bytes hash to its name, or empty.
fs::path valid_object(const fs::path& entry, const std::string& source) {
  struct stat st {};
  if (::lstat(entry.c_str(), &st) != 0) return {};  // no entry: a miss
  require_trusted(entry, S_IFDIR, "cache entry");
  if (::lstat((entry / "kernel.c").c_str(), &st) != 0) return {};
  require_trusted(entry / "kernel.c", S_IFREG, "cache entry's source");
  std::string cached;
  if (!read_file(entry / "kernel.c", cached) || cached != source) return {};
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(entry, ec)) {
    const std::string name = f.path().filename().string();
    if (name.rfind("kernel-", 0) != 0 || f.path().extension() != ".so") continue;
    require_trusted(f.path(), S_IFREG, "cached shared object");
    std::string bytes;
    if (!read_file(f.path(), bytes)) return {};
    if (name == "kernel-" + hex16(fnv1a64(bytes)) + ".so") return f.path();
    return {};
  }
  return {};
}

void* open_object(const fs::path& so) {
  void* h = ::dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h == nullptr) {
    const char* e = ::dlerror();
    throw RuntimeCompileError("model kernel: cannot load " + so.string() + ": " +
                              (e ? e : "dlopen failed"));
  }
  return h;
}

/// Compiles `source` into a new private folder under `cache`; returns the folder.
fs::path build(const fs::path& cache, const std::string& key, const std::string& source,
               const std::string& cc) {
  static std::atomic<unsigned> counter{0};
  const fs::path tmp = cache / (".tmp-" + key + "-" + std::to_string(::getpid()) + "-" +
                                std::to_string(counter.fetch_add(1)));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (::mkdir(tmp.c_str(), 0700) != 0) {
    throw RuntimeCompileError("model kernel: cannot create " + tmp.string() + ": " +
                              std::strerror(errno));
  }
  ::chmod(tmp.c_str(), 0700);  // whatever the umask
  write_file(tmp / "kernel.c", source);
  std::vector<std::string> argv{cc};
  for (const char* f : kRuntimeFlags) argv.emplace_back(f);
  argv.insert(argv.end(), {"-o", (tmp / "kernel.so").string(), (tmp / "kernel.c").string(), "-lm"});
  const int rc = run(argv, tmp / "compile.log");
  if (rc != 0) {
    std::string log;
    read_file(tmp / "compile.log", log);
    if (log.size() > kMaxQuotedOutput) log = log.substr(0, kMaxQuotedOutput) + "...";
    fs::remove_all(tmp, ec);
    throw RuntimeCompileError("model kernel: the C compiler " + cc + " failed (" +
                              (rc < 0 ? std::string("did not run") : "exit " + std::to_string(rc)) +
                              "):\n" + log);
  }
  std::string bytes;
  if (!read_file(tmp / "kernel.so", bytes)) {
    throw RuntimeCompileError("model kernel: " + cc + " wrote no " + (tmp / "kernel.so").string());
  }
  ::chmod((tmp / "kernel.so").c_str(), 0700);  // the compiler's mode follows the umask
  fs::rename(tmp / "kernel.so", tmp / ("kernel-" + hex16(fnv1a64(bytes)) + ".so"));
  fs::remove(tmp / "compile.log", ec);
  return tmp;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;  // the FNV-1a 64-bit prime
  for (unsigned char c : bytes) {
    h ^= c;
    h *= kPrime;
  }
  return h;
}

RuntimeLibrary::~RuntimeLibrary() {
  if (handle_ != nullptr) ::dlclose(handle_);
}

void* RuntimeLibrary::symbol(const char* name) const {
  void* p = ::dlsym(handle_, name);
  if (p == nullptr) {
    throw RuntimeCompileError("model kernel: " + path_ + " has no symbol " + name);
  }
  return p;
}

std::string runtime_cache_dir(const RuntimeOptions& o) {
  fs::path dir = o.cache_dir;
  if (dir.empty() && !env("PPFXT_CACHE_DIR").empty()) dir = env("PPFXT_CACHE_DIR");
  if (dir.empty() && !env("XDG_CACHE_HOME").empty())
    dir = fs::path(env("XDG_CACHE_HOME")) / "ppfxt";
  if (dir.empty() && !env("HOME").empty()) dir = fs::path(env("HOME")) / ".cache" / "ppfxt";
  if (dir.empty()) {
    throw RuntimeCompileError(
        "model kernel: no cache folder (set PPFXT_CACHE_DIR, XDG_CACHE_HOME or HOME)");
  }
  std::error_code ec;
  dir = fs::absolute(dir, ec).lexically_normal();
  if (ec) {
    throw RuntimeCompileError("model kernel: the cache folder " + dir.string() +
                              " cannot be resolved: " + ec.message());
  }
  if (!dir.has_filename()) dir = dir.parent_path();
  make_private_dir(dir);
  return dir.string();
}

std::string runtime_cache_key(const std::string& source, const std::string& compiler) {
  std::string flags;
  for (const char* f : kRuntimeFlags) flags += std::string(f) + " ";
  return hex16(fnv1a64(std::string("ppfxt ") + PPFXT_VERSION + '\0' + source + '\0' +
                       compiler_identity(compiler) + '\0' + flags));
}

std::shared_ptr<const RuntimeLibrary> load_runtime_library(const std::string& source,
                                                           const RuntimeOptions& o) {
  const std::string cc = find_compiler(o);
  const std::string key = runtime_cache_key(source, cc);
  if (!o.cache) {
    // A private folder (mkdtemp: 0700, a fresh name), removed once the object is loaded (it
    // stays mapped).
    std::string tmp_dir = env("TMPDIR");
    if (tmp_dir.empty()) tmp_dir = "/tmp";
    std::string templ = (fs::path(tmp_dir) / "ppfxt-kernel-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) {
      throw RuntimeCompileError("model kernel: --no-cache: cannot create a private folder in " +
                                tmp_dir + ": " + std::strerror(errno));
    }
    const fs::path priv = templ;
    std::error_code ec;
    try {
      const fs::path dir = build(priv, key, source, cc);
      const fs::path so = valid_object(dir, source);
      if (so.empty())
        throw RuntimeCompileError("model kernel: the new build " + dir.string() + " is invalid");
      void* h = open_object(so);
      fs::remove_all(priv, ec);
      return std::make_shared<const RuntimeLibrary>(h, so.string(), true);
    } catch (...) {
      fs::remove_all(priv, ec);
      throw;
    }
  }
  const fs::path cache = runtime_cache_dir(o);
  const fs::path entry = cache / key;
  if (const fs::path so = valid_object(entry, source); !so.empty()) {
    // A valid entry that dlopen refuses (e.g. built for another machine) is rebuilt below.
    if (void* h = ::dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      return std::make_shared<const RuntimeLibrary>(h, so.string(), false);
    }
  }
  const fs::path tmp = build(cache, key, source, cc);
  std::error_code ec;
  if (fs::exists(entry, ec)) {
    // A stale or corrupted entry: moved aside in one step, then removed.
    static std::atomic<unsigned> stale{0};
    const fs::path aside = cache / (".stale-" + key + "-" + std::to_string(::getpid()) + "-" +
                                    std::to_string(stale.fetch_add(1)));
    fs::rename(entry, aside, ec);
    fs::remove_all(aside, ec);
  }
  fs::rename(tmp, entry, ec);
  const fs::path dir = ec ? tmp : entry;  // another process placed its entry first: use ours
  const fs::path so = valid_object(dir, source);
  if (so.empty())
    throw RuntimeCompileError("model kernel: the new entry " + dir.string() + " is invalid");
  void* h = open_object(so);
  if (dir == tmp) fs::remove_all(tmp, ec);  // the loaded object stays mapped
  return std::make_shared<const RuntimeLibrary>(h, (entry / so.filename()).string(), true);
}

}  // namespace ppfxt::symbolic
