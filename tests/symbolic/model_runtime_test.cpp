// The model kernel compiled at run time (symbolic/model_runtime.hpp, the source of
// generate_model_runtime_source): models/exp_ubf29.toml loaded through the cache returns the
// built-in kernel's code and z1, eta1, eta2, K_l, K_u within 1 ulp at drawn points of Sim I's
// parameters (ppfxt_runtime_funnel gives the kernel's own K); a second load reuses the entry (no
// compiler run, the .so untouched); a corrupted .so or a changed kernel.c is detected and
// rebuilt; a missing or failing compiler is a RuntimeCompileError saying so. The csch and coth
// model files give the built-in PFs (25)-(28) to a few roundings.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <utility>

#include "lemmas/performance_function.hpp"
#include "numeric/engine/sampler.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "symbolic/model.hpp"
#include "symbolic/model_codegen.hpp"
#include "symbolic/model_runtime.hpp"
#include "tests/symbolic/kernel_cases.hpp"
#include "tests/temp_dir.hpp"

namespace ppfxt::symbolic {
namespace {

namespace fs = std::filesystem;

/// The agreement the issue asks of a model kernel with the built-in one.
constexpr std::int64_t kMaxUlps = 1;
/// Points drawn over (t, e1).
constexpr int kPoints = 2000;

using EtaFn = int (*)(const double*, double, double, double*);
using FunnelFn = int (*)(const double*, double, double*);

std::string source_of(const char* model) {
  return generate_model_runtime_source(
      read_model_file(std::string(PPFXT_SOURCE_DIR) + "/models/" + model + ".toml"));
}

using kernel_test::ulps;

fs::path only_object(const fs::path& cache) {
  fs::path found;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(cache)) {
    if (e.path().extension() == ".so") found = e.path(), ++n;
  }
  EXPECT_EQ(n, 1);
  return found;
}

long long mtime_ns(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

TEST(ModelRuntime, CompiledKernelMatchesTheBuiltInWithinOneUlp) {
  test::TempDir cache;
  const auto lib = load_runtime_library(source_of("exp_ubf29"), {"", cache.path.string()});
  const auto eta = reinterpret_cast<EtaFn>(lib->symbol("ppfxt_runtime_eta"));
  const auto funnel = reinterpret_cast<FunnelFn>(lib->symbol("ppfxt_runtime_funnel"));
  // Sim I: e0 = -7 pi/90, Delta = 0.05, e_inf = 0.03, Ts = 1.2, c1 = c2 = 1, m = n = 1/7.
  const ppfxt_pf_params pf{-7 * M_PI / 90, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 1, 1, 1};
  const ppfxt_ubf_params ubf{1, 1, 1.0 / 7, 1.0 / 7};
  const double params[] = {pf.e0, pf.delta_l, pf.delta_u, pf.einf_l, pf.einf_u,
                           pf.Ts, ubf.c1,     ubf.c2,     ubf.m,     ubf.n};
  numeric::SampleStream s(20261215, "model_runtime", 0);
  int inside = 0;
  for (int i = 0; i < kPoints; ++i) {
    const double t = s.uniform(0.0, 2 * pf.Ts);
    const double e1 = s.uniform(-0.4, 0.2);
    generated::EtaOut b{};
    const int rb = generated::eta_ubf29_exp(pf, ubf, t, e1, b);
    double r[5] = {};
    const int rr = eta(params, t, e1, r);
    ASSERT_EQ(rr, rb) << "t = " << t << ", e1 = " << e1;
    double K[2];
    ASSERT_EQ(funnel(params, t, K), 0);
    if (rb != generated::kOk) continue;
    ++inside;
    EXPECT_LE(ulps(r[0], b.z1), kMaxUlps) << t << " " << e1;
    EXPECT_LE(ulps(r[1], b.eta1), kMaxUlps) << t << " " << e1;
    EXPECT_LE(ulps(r[2], b.eta2), kMaxUlps) << t << " " << e1;
    EXPECT_LE(ulps(r[3], b.Kl), kMaxUlps) << t;
    EXPECT_LE(ulps(r[4], b.Ku), kMaxUlps) << t;
    EXPECT_EQ(K[0], r[3]);  // the funnel alone is the kernel's own K
    EXPECT_EQ(K[1], r[4]);
  }
  EXPECT_GT(inside, kPoints / 10);  // the draws reach the inside of the funnel
}

/// How far the funnel of models/csch_ubf29.toml and coth_ubf29.toml may be from the built-in PF
/// (25)-(28), in units of eps (|A| + e_inf), A = e0 -+ Delta +- e_inf: both evaluate A g(t) + K_inf
/// with g in [0, 1] by a handful of correctly rounded operations in different forms (the model
/// with exp(-x) only, lemmas/performance_function.hpp with sinh and 2/(e^(2x) - 1)).
constexpr double kFunnelEps = 16;

TEST(ModelRuntime, CschAndCothModelsGiveTheBuiltInFunnel) {
  test::TempDir cache;
  const lemmas::PfParams<double> p{-7 * M_PI / 90, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 0.5, 1, 0.5};
  const double params[] = {p.e0,  p.delta_l, p.delta_u, p.einf_l, p.einf_u, p.Ts, p.a_l,
                           p.b_l, p.a_u,     p.b_u,     1,        1,        1,    1};
  const double eps = std::numeric_limits<double>::epsilon();
  const double scale_l = std::fabs(p.e0 - p.delta_l + p.einf_l) + p.einf_l;
  const double scale_u = std::fabs(p.e0 + p.delta_u - p.einf_u) + p.einf_u;
  for (const auto& [model, v] : {std::pair{"csch_ubf29", lemmas::PfVariant::csch},
                                 std::pair{"coth_ubf29", lemmas::PfVariant::coth}}) {
    const auto lib = load_runtime_library(source_of(model), {"", cache.path.string()});
    const auto funnel = reinterpret_cast<FunnelFn>(lib->symbol("ppfxt_runtime_funnel"));
    constexpr int kSteps = 1000;
    for (int i = 0; i <= kSteps; ++i) {
      const double t = 1.5 * p.Ts * i / kSteps;
      double K[2];
      ASSERT_EQ(funnel(params, t, K), 0) << model << " t = " << t;
      EXPECT_LE(std::fabs(K[0] - lemmas::pf(v, lemmas::PfSide::lower, t, p)),
                kFunnelEps * eps * scale_l)
          << model << " t = " << t;
      EXPECT_LE(std::fabs(K[1] - lemmas::pf(v, lemmas::PfSide::upper, t, p)),
                kFunnelEps * eps * scale_u)
          << model << " t = " << t;
    }
  }
}

TEST(ModelRuntime, SecondLoadReusesTheCacheEntry) {
  test::TempDir cache;
  const RuntimeOptions o{"", cache.path.string()};
  const std::string src = source_of("exp_ubf29");
  fs::path so;
  long long before = 0;
  {
    const auto first = load_runtime_library(src, o);
    EXPECT_TRUE(first->compiled());
    so = only_object(cache.path);
    before = mtime_ns(so);
  }
  const auto second = load_runtime_library(src, o);
  EXPECT_FALSE(second->compiled());
  EXPECT_EQ(second->path(), so.string());
  EXPECT_EQ(mtime_ns(so), before);
  // Another model is another entry.
  const auto other = load_runtime_library(source_of("exp_ppc"), o);
  EXPECT_TRUE(other->compiled());
}

TEST(ModelRuntime, CorruptedObjectIsRebuilt) {
  test::TempDir cache;
  const RuntimeOptions o{"", cache.path.string()};
  const std::string src = source_of("exp_ubf29");
  (void)load_runtime_library(src, o);
  const fs::path so = only_object(cache.path);
  {
    // One byte changed in the middle of the object: it may still load, but not be trusted.
    std::fstream f(so, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(so) / 2));
    f.put('\x5a');
  }
  {
    const auto again = load_runtime_library(src, o);
    EXPECT_TRUE(again->compiled());
    const auto eta = reinterpret_cast<EtaFn>(again->symbol("ppfxt_runtime_eta"));
    const double params[] = {-0.2443, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 1, 1, 1};
    double r[5];
    EXPECT_EQ(eta(params, 0.0, -0.2443, r), 0);
  }  // unloaded before its file is changed in place (a mapped file must not be truncated)
  // A truncated object, and a kernel.c that is not the source, are rebuilt too.
  fs::resize_file(only_object(cache.path), 100);
  EXPECT_TRUE(load_runtime_library(src, o)->compiled());
  std::ofstream(only_object(cache.path).parent_path() / "kernel.c") << "/* not the source */";
  EXPECT_TRUE(load_runtime_library(src, o)->compiled());
  EXPECT_FALSE(load_runtime_library(src, o)->compiled());
}

TEST(ModelRuntime, MissingOrFailingCompilerIsAnError) {
  test::TempDir cache;
  const std::string src = source_of("exp_ubf29");
  try {
    (void)load_runtime_library(src, {"ppfxt-no-such-compiler", cache.path.string()});
    FAIL() << "a missing compiler was accepted";
  } catch (const RuntimeCompileError& e) {
    EXPECT_NE(std::string(e.what()).find("no C compiler"), std::string::npos) << e.what();
  }
  try {
    (void)load_runtime_library(src, {"false", cache.path.string()});
    FAIL() << "a failing compiler was accepted";
  } catch (const RuntimeCompileError& e) {
    EXPECT_NE(std::string(e.what()).find("failed"), std::string::npos) << e.what();
  }
  EXPECT_EQ(cache.entries(), 0u);  // nothing half-written is left
}

/// The absolute path of `cc` on PATH, as the cache resolves it.
std::string system_cc() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path p = fs::path(dirs.substr(start, end - start)) / "cc";
    if (end > start && ::access(p.c_str(), X_OK) == 0) return fs::canonical(p).string();
    start = end + 1;
  }
  return "";
}

std::string hex16(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

/// An entry name of `source` without the ppfxt version in its key: FNV-1a 64 of the source, the
/// compiler's path, size and modification time, and the flags.
std::string key_without_version(const std::string& source, const std::string& cc) {
  struct stat st {};
  ::stat(cc.c_str(), &st);
  const std::string identity = cc + "\n" + std::to_string(st.st_size) + "\n" +
                               std::to_string(st.st_mtim.tv_sec) + "." +
                               std::to_string(st.st_mtim.tv_nsec);
  std::string flags;
  for (const char* f : kRuntimeFlags) flags += std::string(f) + " ";
  return hex16(fnv1a64(source + '\0' + identity + '\0' + flags));
}

/// Plants, as an attacker who could write the cache would, the entry `key` of `source`: its
/// kernel.c and a kernel-<sum>.so (sum: FNV-1a of its bytes) whose constructor creates `marker`.
/// Returns the .so.
fs::path plant(const fs::path& cache, const std::string& key, const std::string& source,
               const fs::path& marker) {
  const fs::path entry = cache / key;
  fs::create_directories(entry);
  std::ofstream(entry / "kernel.c") << source;
  const fs::path c = cache / "planted.c";
  std::ofstream(c) << "#include <stdio.h>\n__attribute__((constructor)) static void f(void) {\n"
                   << "  FILE* m = fopen(\"" << marker.string() << "\", \"w\");\n"
                   << "  if (m) fclose(m);\n}\n";
  const fs::path so = cache / "planted.so";
  const std::string cmd = "cc -shared -fPIC -o '" + so.string() + "' '" + c.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(so, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path target = entry / ("kernel-" + hex16(fnv1a64(bytes)) + ".so");
  fs::rename(so, target);
  fs::remove(c);
  return target;
}

TEST(ModelRuntime, APlantedObjectIsNotLoaded) {
  // An object planted in the cache must not be loaded (its constructor would run inside ppfxt).
  const std::string cc = system_cc();
  if (cc.empty()) GTEST_SKIP() << "no cc on PATH";
  test::TempDir cache, out;
  const fs::path marker = out.path / "planted_code_ran";
  const RuntimeOptions o{"", cache.path.string()};
  const std::string src = source_of("exp_ubf29");
  // Under the key without the version: not the entry the cache looks up, so not loaded.
  plant(cache.path, key_without_version(src, cc), src, marker);
  {
    const auto lib = load_runtime_library(src, o);
    EXPECT_TRUE(lib->compiled());
    EXPECT_FALSE(fs::exists(marker));
    EXPECT_EQ(fs::path(lib->path()).parent_path().filename(), runtime_cache_key(src, cc));
  }
  // Under today's name but writable by others, or a link: refused, naming the file.
  const std::string key = runtime_cache_key(src, cc);
  fs::remove_all(cache.path / key);
  const fs::path so = plant(cache.path, key, src, marker);
  fs::permissions(so, fs::perms::all);
  try {
    (void)load_runtime_library(src, o);
    ADD_FAILURE() << "a world-writable object was trusted";
  } catch (const RuntimeCompileError& e) {
    EXPECT_NE(std::string(e.what()).find(so.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("writable by group or others (mode 0777)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(marker));
  fs::permissions(so, fs::perms::owner_all);
  fs::permissions(cache.path / key / "kernel.c", fs::perms::all);
  EXPECT_THROW((void)load_runtime_library(src, o), RuntimeCompileError);
  fs::permissions(cache.path / key / "kernel.c", fs::perms::owner_read | fs::perms::owner_write);
  const fs::path real = cache.path / "elsewhere.so";
  fs::rename(so, real);
  fs::create_symlink(real, so);
  try {
    (void)load_runtime_library(src, o);
    ADD_FAILURE() << "a link was followed";
  } catch (const RuntimeCompileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(marker));
  // Planted by another user (as root: chown): refused.
  fs::remove(so);
  fs::rename(real, so);
  if (::geteuid() == 0 && ::chown(so.c_str(), 65534, 65534) == 0) {
    try {
      (void)load_runtime_library(src, o);
      ADD_FAILURE() << "another user's object was trusted";
    } catch (const RuntimeCompileError& e) {
      EXPECT_NE(std::string(e.what()).find("owned by uid 65534"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(marker));
  }
}

TEST(ModelRuntime, ACacheFolderOthersCanWriteOrOwnIsRefused) {
  test::TempDir base;
  const std::string src = source_of("exp_ubf29");
  const fs::path cache = base.path / "cache";
  fs::create_directories(cache);
  for (const auto mode : {fs::perms::all, fs::perms::owner_all | fs::perms::group_all,
                          fs::perms::owner_all | fs::perms::others_write}) {
    fs::permissions(cache, mode);
    try {
      (void)load_runtime_library(src, {"", cache.string()});
      ADD_FAILURE() << "accepted";
    } catch (const RuntimeCompileError& e) {
      EXPECT_NE(std::string(e.what()).find("the cache folder " + cache.string()), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("writable by group or others"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(fs::is_empty(cache));
  // Inside a folder others can write (no sticky bit): refused too.
  fs::permissions(cache, fs::perms::owner_all);
  fs::permissions(base.path, fs::perms::all);
  try {
    (void)load_runtime_library(src, {"", cache.string()});
    ADD_FAILURE() << "accepted";
  } catch (const RuntimeCompileError& e) {
    EXPECT_NE(std::string(e.what()).find("others can write"), std::string::npos) << e.what();
  }
  fs::permissions(base.path, fs::perms::owner_all);
  if (::geteuid() == 0 && ::chown(cache.c_str(), 65534, 65534) == 0) {
    try {
      (void)load_runtime_library(src, {"", cache.string()});
      ADD_FAILURE() << "accepted";
    } catch (const RuntimeCompileError& e) {
      EXPECT_NE(std::string(e.what()).find("owned by uid 65534"), std::string::npos) << e.what();
    }
  }
}

TEST(ModelRuntime, FoldersItCreatesArePrivateWhateverTheUmask) {
  test::TempDir base;
  const mode_t old = ::umask(0);  // would leave 0777 folders and 0666 files
  const fs::path cache = base.path / "a" / "b";
  const auto lib = load_runtime_library(source_of("exp_ubf29"), {"", cache.string()});
  ::umask(old);
  const auto mode = [](const fs::path& p) {
    struct stat st {};
    ::lstat(p.c_str(), &st);
    return st.st_mode & 07777;
  };
  EXPECT_EQ(mode(base.path / "a"), 0700u);
  EXPECT_EQ(mode(cache), 0700u);
  const fs::path so = lib->path();
  EXPECT_EQ(mode(so.parent_path()), 0700u);
  EXPECT_EQ(mode(so.parent_path() / "kernel.c"), 0600u);
  EXPECT_EQ(mode(so), 0700u);
}

TEST(ModelRuntime, NoCacheLeavesNothingInTheCache) {
  test::TempDir cache, tmp;
  ::setenv("TMPDIR", tmp.path.c_str(), 1);
  RuntimeOptions o{"", cache.path.string()};
  o.cache = false;
  {
    const auto lib = load_runtime_library(source_of("exp_ubf29"), o);
    EXPECT_TRUE(lib->compiled());
    const auto eta = reinterpret_cast<EtaFn>(lib->symbol("ppfxt_runtime_eta"));
    const double params[] = {-0.2443, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 1, 1, 1};
    double r[5];
    EXPECT_EQ(eta(params, 0.0, -0.2443, r), 0);
    EXPECT_EQ(tmp.entries(), 0u);  // the private folder is gone; the object stays mapped
  }
  ::unsetenv("TMPDIR");
  EXPECT_EQ(cache.entries(), 0u);
  // Not even an unsafe cache folder is looked at.
  fs::permissions(cache.path, fs::perms::all);
  EXPECT_NO_THROW((void)load_runtime_library(source_of("exp_ubf29"), o));
}

}  // namespace
}  // namespace ppfxt::symbolic
