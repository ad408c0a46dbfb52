// A model's kernel compiled at run time: the C source of symbolic/model_codegen.hpp
// (generate_model_runtime_source) compiled by the system C compiler into a shared object, kept
// in a cache keyed by the source, the compiler and the flags, and loaded with dlopen.
//   compiler   $PPFXT_CC if set (a name looked up on PATH, or a path), else `cc` on PATH
//   flags      kRuntimeFlags: -std=c99 -O2 -fPIC -shared -ffp-contract=off, then -lm
//   cache      $PPFXT_CACHE_DIR, else $XDG_CACHE_HOME/ppfxt, else $HOME/.cache/ppfxt
//   entry      <cache>/<key>/kernel.c (the source) and <cache>/<key>/kernel-<sum>.so, where key is
//              the FNV-1a 64 hash of the ppfxt version, the source, the compiler's resolved
//              path, size and modification time, and the flags; sum is the FNV-1a 64 hash of the
//              .so's bytes.
// The cache is trusted only as far as no one else can write it (as ssh's StrictModes and
// ccache): the folders ppfxt creates on the way to it are made 0700, and the cache folder, each
// entry folder, kernel.c and the .so must be owned by this user and writable by neither group
// nor others (lstat: a symbolic link is refused), and every folder above the cache must be owned
// by this user or root and writable by others only with the sticky bit (/tmp); otherwise
// RuntimeCompileError names the folder or file and why (exit 2), and nothing is loaded. Files
// ppfxt writes there are 0600 (the .so 0700) whatever the umask.
// An entry is used when its kernel.c equals the source byte for byte (so a hash collision is a
// miss, not a wrong kernel) and its .so's bytes hash to the sum in its name; otherwise it is
// rebuilt. A build happens in a private folder <cache>/.tmp-<key>-<pid>-<n> that is renamed into
// place in one step, so two processes never see a half-written entry (the loser of a race uses
// its own build and discards it). With RuntimeOptions::cache false (--no-cache) the build is in a
// private mkdtemp folder ($TMPDIR or /tmp) removed once the object is loaded.
// Throws RuntimeCompileError (exit 2 in the app): no compiler found, no cache folder or an
// untrusted one, the compiler failed (its output quoted), or the shared object lacks a symbol.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ppfxt::symbolic {

struct RuntimeCompileError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// No -ffast-math: the kernels test NaN and Inf. -ffp-contract=off: no fused multiply-add, as in
/// the built-in kernels (compiled in ISO C++ mode), so the same expressions round the same way.
inline constexpr const char* kRuntimeFlags[] = {"-std=c99", "-O2", "-fPIC", "-shared",
                                                "-ffp-contract=off"};

struct RuntimeOptions {
  std::string compiler;   ///< empty: $PPFXT_CC, else cc
  std::string cache_dir;  ///< empty: $PPFXT_CACHE_DIR, $XDG_CACHE_HOME/ppfxt, $HOME/.cache/ppfxt
  /// false (--no-cache): compile into a private folder, removed once the object is loaded;
  /// the cache is neither read nor written.
  bool cache = true;
};

/// FNV-1a, 64 bits.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL);

/// A loaded shared object; dlclose when the last owner goes.
class RuntimeLibrary {
 public:
  RuntimeLibrary(void* handle, std::string path, bool compiled)
      : handle_(handle), path_(std::move(path)), compiled_(compiled) {}
  ~RuntimeLibrary();
  RuntimeLibrary(const RuntimeLibrary&) = delete;
  RuntimeLibrary& operator=(const RuntimeLibrary&) = delete;
  /// The address of `name`; throws RuntimeCompileError if the object has none.
  void* symbol(const char* name) const;
  /// The .so in the cache.
  const std::string& path() const { return path_; }
  /// True when this load ran the compiler (false: the cache entry was reused).
  bool compiled() const { return compiled_; }

 private:
  void* handle_;
  std::string path_;
  bool compiled_;
};

/// The cache folder of `o`, created if missing (see the header comment for its checks). Throws
/// RuntimeCompileError naming the folder when it cannot be created or is not trusted.
std::string runtime_cache_dir(const RuntimeOptions& o);

/// The entry name of `source` compiled by `compiler` (an absolute path): 16 hex digits.
std::string runtime_cache_key(const std::string& source, const std::string& compiler);

/// Compiles (or reuses) and loads `source`. Throws RuntimeCompileError.
std::shared_ptr<const RuntimeLibrary> load_runtime_library(const std::string& source,
                                                           const RuntimeOptions& o = {});

}  // namespace ppfxt::symbolic
