// symbolic/codegen.hpp, the generated files: byte-identical regeneration (in-process and across
// processes of ppfxt-codegen), the C header compiled as C99 (-pedantic) and as C++, and the
// kernels built with -O3 -ffast-math agreeing with the -O2 build.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ppfxt_eta.h"
#include "symbolic/codegen.hpp"
#include "symbolic/codegen_baselines.hpp"

namespace ppfxt::symbolic {
namespace {

/// -O3 -ffast-math may reassociate, contract and use reciprocals: the two builds must agree to
/// kFastMathRel relative, or to within kSensitivityFactor times the change the -O2 output shows
/// when e1 or t moves by one ulp (where the output is that sensitive, reordered rounding moves it
/// by as much: exp(-x) for large x, log(s_l/s_u) near 0, e1 - K near an edge).
constexpr double kFastMathRel = 1e-13;
constexpr double kSensitivityFactor = 16;

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(PPFXT_BINARY_DIR) / "test-scratch" / "symbolic";
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string run(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = pclose(p);
  return out;
}

TEST(CodegenOutput, RegeneratingGivesIdenticalBytes) {
  const std::string c1 = generate_eta_header(Lang::c), c2 = generate_eta_header(Lang::c);
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(generate_eta_header(Lang::cpp), generate_eta_header(Lang::cpp));
  EXPECT_EQ(generate_naive_header(), generate_naive_header());
  // Across processes (GiNaC's hash order may change with addresses): two runs of ppfxt-codegen
  // and the file the build wrote are identical to this process's output. (The naive baseline
  // header is GiNaC's own printing, in GiNaC's run-dependent order: only checked in-process.)
  for (int k = 0; k < 2; ++k) {
    const std::string base = "run" + std::to_string(k);
    const std::string cmd = std::string(PPFXT_CODEGEN_EXE) + " " + scratch(base + ".hpp").string() +
                            " " + scratch(base + ".h").string() + " " +
                            scratch(base + "_naive.hpp").string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_EQ(slurp(scratch(base + ".h").string()), c1);
    EXPECT_EQ(slurp(scratch(base + ".hpp").string()), generate_eta_header(Lang::cpp));
  }
  EXPECT_EQ(slurp(PPFXT_GENERATED_C_HEADER), c1);
}

TEST(CodegenOutput, CHeaderCompilesAsPedanticC99AndAsCxx) {
  std::ofstream(scratch("use_eta.c"))
      << "#include \"ppfxt_eta.h\"\n"
         "int use(const ppfxt_pf_params *p, const ppfxt_ubf_params *u, "
         "ppfxt_eta *o) {\n"
         "  return ppfxt_eta_ubf29_coth(p, u, 0.5, 0.0, o) + "
         "ppfxt_eta_ppc_exp(p, u, 0.5, 0.0, o);\n}\n";
  const std::string inc = std::filesystem::path(PPFXT_GENERATED_C_HEADER).parent_path().string();
  const std::string c =
      std::string(PPFXT_C_COMPILER) + " -std=c99 -Wall -Wextra -Werror -pedantic -I" + inc +
      " -c " + scratch("use_eta.c").string() + " -o " + scratch("use_eta_c.o").string() + " 2>&1";
  int status = -1;
  const std::string c_out = run(c, &status);
  EXPECT_EQ(status, 0) << c << "\n" << c_out;
  const std::string cxx = std::string(PPFXT_CXX_COMPILER) +
                          " -x c++ -std=c++17 -Wall -Wextra -Werror -pedantic -I" + inc + " -c " +
                          scratch("use_eta.c").string() + " -o " +
                          scratch("use_eta_cxx.o").string() + " 2>&1";
  const std::string cxx_out = run(cxx, &status);
  EXPECT_EQ(status, 0) << cxx << "\n" << cxx_out;
  // The checker fails on a header that is not C99: a C++-only construct.
  std::ofstream(scratch("bad.c")) << "#include \"ppfxt_eta.h\"\nnamespace x {}\n";
  run(std::string(PPFXT_C_COMPILER) + " -std=c99 -Wall -Werror -pedantic -I" + inc + " -c " +
          scratch("bad.c").string() + " -o " + scratch("bad.o").string() + " 2>&1",
      &status);
  EXPECT_NE(status, 0);
}

// The C header's batch kernels compiled as a user compiles them, `cc -O2 prog.c -lm` plus
// `flags` (tests/symbolic/probe/batch_default.c): whether the vector path was compiled, the
// instruction set ppfxt_eta_best_isa() chose, and per pair the code mismatches against the scalar
// kernel, the points with bit-identical results and the largest difference of the values.
struct ProbeRow {
  std::string pair;
  long points = 0, mismatches = 0, identical = 0;
  double worst = 0;
};
struct ProbeRun {
  int vector = -1, isa = -1;
  std::vector<ProbeRow> rows;
};
ProbeRun run_batch_probe(const std::string& name, const std::string& flags) {
  const std::string inc = std::filesystem::path(PPFXT_GENERATED_C_HEADER).parent_path().string();
  const std::string exe = scratch(name).string();
  const std::string cc = std::string(PPFXT_C_COMPILER) + " -O2 " + flags + " -I" + inc + " " +
                         PPFXT_SOURCE_DIR + "/tests/symbolic/probe/batch_default.c -o " + exe +
                         " -lm 2>&1";
  int status = -1;
  const std::string cc_out = run(cc, &status);
  EXPECT_EQ(status, 0) << cc << "\n" << cc_out;
  ProbeRun r;
  const std::string out = run(exe, &status);
  EXPECT_EQ(status, 0) << exe;
  std::istringstream in(out);
  std::string word;
  in >> word >> r.vector >> word >> r.isa;
  ProbeRow row;
  while (in >> row.pair >> row.points >> row.mismatches >> row.identical >> row.worst)
    r.rows.push_back(row);
  EXPECT_EQ(r.rows.size(), 15u) << out;
  return r;
}

/// The vector path where this header finds it by itself: x86-64 and glibc 2.35 (libmvec with
/// expm1, sinh, cosh, tanh), with GCC; with Clang only for a translation unit that targets AVX2,
/// FMA and AVX-512F (the probe is compiled without -m flags).
bool header_finds_vector_math() {
#if defined(__x86_64__) && defined(__GLIBC__) && \
    (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))
  return std::string(PPFXT_C_COMPILER).find("clang") == std::string::npos;
#else
  return false;
#endif
}

/// Batch and scalar values differ by at most twice the kernels' bound: relative 1e-12 (the
/// header's comment), taken relative to max(|value|, 1) because at the probe's Section IV
/// parameters the terms that cancel (log s_l and log s_u in ppc's z1 near the funnel's middle)
/// are of order 1.
constexpr double kBatchAgainstScalar = 2e-12;

TEST(CodegenOutput, UserCompiledHeaderTakesTheVectorPathByDefault) {
  const ProbeRun r = run_batch_probe("batch_default", "");
  EXPECT_EQ(r.vector, header_finds_vector_math() ? 1 : 0);
  if (r.vector == 1) {
    __builtin_cpu_init();
    const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    EXPECT_EQ(r.isa, __builtin_cpu_supports("avx512f") ? PPFXT_ISA_AVX512
                     : avx2                            ? PPFXT_ISA_AVX2
                                                       : PPFXT_ISA_SCALAR);
  }
  long vector_values = 0;
  for (const ProbeRow& row : r.rows) {
    EXPECT_EQ(row.mismatches, 0) << row.pair;
    EXPECT_LE(row.worst, kBatchAgainstScalar) << row.pair;
    vector_values += row.points - row.identical;
  }
  // Where the vector path runs, some values are the vector functions' (not the scalar bits).
  if (r.isa > PPFXT_ISA_SCALAR) {
    EXPECT_GT(vector_values, 0);
  }
}

TEST(CodegenOutput, OptOutDefineGivesTheScalarLoop) {
  const ProbeRun r = run_batch_probe("batch_scalar", "-DPPFXT_ETA_SIMD=0");
  EXPECT_EQ(r.vector, 0);
  EXPECT_EQ(r.isa, PPFXT_ISA_SCALAR);
  for (const ProbeRow& row : r.rows) {
    EXPECT_EQ(row.mismatches, 0) << row.pair;
    EXPECT_EQ(row.identical, row.points) << row.pair << ": not the scalar kernel's bits";
  }
}

TEST(CodegenOutput, FastMathBuildAgreesWithO2Build) {
  int s1 = -1, s2 = -1;
  const std::string o2 = run(PPFXT_PROBE_O2, &s1), fm = run(PPFXT_PROBE_FASTMATH, &s2);
  ASSERT_EQ(s1, 0);
  ASSERT_EQ(s2, 0);
  std::istringstream a(o2), b(fm);
  std::string la, lb;
  long lines = 0, interior = 0, rc_differs = 0, by_sensitivity = 0;
  double worst = 0, worst_sens = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    ++lines;
    char ua[16], pa[16], ub[16], pb[16];
    int ia, ra, xa, ib, rb, xb;
    double va[3], vb[3], sa[3], sb[3];
    ASSERT_EQ(std::sscanf(la.c_str(), "%15s %15s %d %d %d %la %la %la %la %la %la", ua, pa, &ia,
                          &ra, &xa, &va[0], &va[1], &va[2], &sa[0], &sa[1], &sa[2]),
              11);
    ASSERT_EQ(std::sscanf(lb.c_str(), "%15s %15s %d %d %d %la %la %la %la %la %la", ub, pb, &ib,
                          &rb, &xb, &vb[0], &vb[1], &vb[2], &sb[0], &sb[1], &sb[2]),
              11);
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(std::isfinite(va[k]) && std::isfinite(vb[k])) << la << " | " << lb;
    }
    if (ra != rb) {
      ++rc_differs;
      EXPECT_FALSE(xa) << "funnel test differs at an interior point: " << la;
      continue;
    }
    if (ra != 0) continue;
    interior += xa;
    for (int k = 0; k < 3; ++k) {
      const double diff = std::fabs(va[k] - vb[k]);
      const double rel = diff / std::max(std::fabs(va[k]), 1e-300);
      if (rel <= kFastMathRel) {
        worst = std::max(worst, rel);
        continue;
      }
      ++by_sensitivity;
      worst_sens = std::max(worst_sens, diff / sa[k]);
      EXPECT_LE(diff, kSensitivityFactor * sa[k]) << la << " | " << lb;
    }
  }
  EXPECT_EQ(lines, 3 * 4 * 2000);
  EXPECT_GT(interior, lines / 2);
  std::printf(
      "fast-math vs -O2: %ld lines (%ld interior), worst rel %.3g; %ld outputs beyond %.0e "
      "relative, worst %.3g x the one-ulp sensitivity; return codes differ %ld times\n",
      lines, interior, worst, by_sensitivity, kFastMathRel, worst_sens, rc_differs);
}

}  // namespace
}  // namespace ppfxt::symbolic
