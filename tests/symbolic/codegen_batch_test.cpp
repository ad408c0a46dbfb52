// The batch kernels eta_<UBF>_<PF>_n_isa of the generated headers (the SIMD layer above
// PPFXT_ISA_SCALAR in ppfxt_eta.h), with every instruction set the processor supports, the
// scalar one forced explicitly:
//   - code[i] identical to the scalar kernel's code at every point, on edge points (Ts at and
//     outside the box of the double evaluation, t = 0, t one ulp either side of Ts, t subnormal
//     and huge, e1 on the funnel's edges and one or two ulps either side, NaN and Inf inputs,
//     invalid parameters), with a count not a multiple of the lane width (the tail);
//   - outputs untouched where code[i] != 0, the return value the number of code 0 points;
//   - values against GiNaC at 60 digits, the method and bound of codegen_test.cpp: |y - ref| <=
//     kMaxRelError |ref|, or <= kTermUlps eps M with M the magnitude of the terms that cancel
//     (sums of absolute values of the terms, plus the rounding of s = e1 - K through dy/ds).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "numeric/engine/sampler.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "symbolic/derivation.hpp"
#include "tests/symbolic/kernel_cases.hpp"

namespace ppfxt::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using namespace kernel_test;  // PfCase, kPfCases, kExponents, case_name, double_map
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;

/// The accuracy bound of the scalar kernels (codegen_test.cpp), held by the batch too.
constexpr double kMaxRelError = 1e-12;
constexpr double kTermUlps = 256;
/// Below this magnitude values are compared absolutely (flush-to-zero range).
constexpr double kTiny = 1e-290;
/// Decimal digits of the GiNaC reference.
constexpr int kDigits = 60;
/// Points per kernel of the accuracy test (each evaluated at 60 digits).
constexpr int kAccuracyPoints = 400;
/// Random points per parameter set of the code test, added to the edge points.
constexpr int kRandomPoints = 203;
/// An output slot no kernel writes: the test that outputs stay untouched.
constexpr double kSentinel = -1234.5;

using Batch = std::size_t (*)(int, const ppfxt_pf_params&, const ppfxt_ubf_params&, std::size_t,
                              const double*, const double*, double*, double*, double*,
                              int*) noexcept;
using Scalar = int (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, double, double,
                       generated::EtaOut&) noexcept;
using Lanes = void (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, const double*,
                       const double*, const double*, double*, double*, double*,
                       long long*) noexcept;
/// A lane function that also marks the lanes whose code is PPFXT_OUTSIDE_FUNNEL (_v4o, _v8o);
/// returns the marks as bits (clean: bit k, outside: bit w + k).
using LanesOut = int (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, const double*,
                         const double*, const double*, double*, double*, double*, long long*,
                         long long*) noexcept;
struct Kernel {
  const char* name;
  Batch batch;
  Scalar scalar;
  UbfVariant u;
  PfCase pf;
  Lanes lanes4, lanes8;  // the vector lane functions (nullptr without the vector path)
  LanesOut lanes4o, lanes8o;
};
// clang-format off
#ifdef PPFXT_ETA_SIMD_X86
#define PPFXT_LANES(U, P) &generated::eta_##U##_##P##_v4, &generated::eta_##U##_##P##_v8, \
                          &generated::eta_##U##_##P##_v4o, &generated::eta_##U##_##P##_v8o
#else
#define PPFXT_LANES(U, P) nullptr, nullptr, nullptr, nullptr
#endif
#define PPFXT_KERNEL(U, P, V, AP)                                                         \
  Kernel{#U "_" #P, &generated::eta_##U##_##P##_n_isa, &generated::eta_##U##_##P,          \
         UbfVariant::U, PfCase{PfVariant::V, AP}, PPFXT_LANES(U, P)}
#define PPFXT_KERNELS_OF(U)                                                               \
  PPFXT_KERNEL(U, exp, exp, false), PPFXT_KERNEL(U, sech, sech, false),                   \
  PPFXT_KERNEL(U, csch, csch, false), PPFXT_KERNEL(U, coth, coth, false),                 \
  PPFXT_KERNEL(U, coth_as_printed, coth, true)
// clang-format on
const Kernel kKernels[] = {PPFXT_KERNELS_OF(ubf29), PPFXT_KERNELS_OF(ubf30), PPFXT_KERNELS_OF(ppc)};
#undef PPFXT_KERNELS_OF
#undef PPFXT_KERNEL
#undef PPFXT_LANES
static_assert(std::size(kKernels) == 15, "3 UBFs x 5 PFs");

/// The instruction sets this processor runs (the scalar one always).
std::vector<int> isas() {
  std::vector<int> v{PPFXT_ISA_SCALAR};
#ifdef PPFXT_ETA_SIMD_X86
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) v.push_back(PPFXT_ISA_AVX2);
  if (__builtin_cpu_supports("avx512f")) v.push_back(PPFXT_ISA_AVX512);
#endif
  return v;
}

struct ParamSet {
  ppfxt_pf_params pf;
  ppfxt_ubf_params ubf;
};

// Section IV, two sets far from it (codegen_test.cpp), and edge sets: Ts at both ends of the box
// [2^-16, 2^16], Ts and e_inf outside it (the scalar kernel's long double region), large m, n.
const ParamSet kSets[] = {
    {{-7 * M_PI / 90, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5}, {1, 1, 1.0 / 7, 1.0 / 3}},
    {{0.5, 0.2, 0.1, 0.01, 0.02, 2.0, 1.0, 1.5, 0.5, 1.5}, {0.2, 0.2, 1, 1}},
    {{-1.0, 0.5, 0.3, 0.05, 0.04, 0.5, 0.3, 2.0, 3.0, 0.1}, {2.0, 0.5, 5.0 / 3, 3.0 / 5}},
    {{-0.2, 0.05, 0.05, 0.03, 0.03, 0x1p-16, 1.0, 0.5, 1.0, 0.5}, {1, 1, 1, 1}},
    {{-0.2, 0.05, 0.05, 0.03, 0.03, 0x1p16, 1.0, 0.5, 1.0, 0.5}, {1, 1, 7.0 / 3, 1}},
    {{-0.2, 0.05, 0.05, 0.03, 0.03, 1e-300, 1.0, 0.5, 1.0, 0.5}, {1, 1, 1, 1}},
    {{-0.2, 0.05, 0.05, 0.03, 0.03, 1e300, 1.0, 0.5, 1.0, 0.5}, {1, 1, 1, 1}},
    {{-0.2, 0.05, 0.05, 1e-200, 1e-200, 1.2, 1.0, 0.5, 1.0, 0.5}, {1, 1, 1, 1}},
    {{-0.2, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5}, {1e3, 1e-3, 1e3, 1e3}},
    {{-0.2, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5}, {1, 1, 0x1p16, 0x1p16}},
};

// Parameter sets with an invalid field (every point then has code 2).
std::vector<ParamSet> invalid_sets() {
  std::vector<ParamSet> v;
  ParamSet p = kSets[0];
  p.pf.Ts = NAN;
  v.push_back(p);
  p = kSets[0];
  p.pf.delta_l = -1;
  v.push_back(p);
  p = kSets[0];
  p.pf.b_l = INFINITY;  // read by every PF but exp
  v.push_back(p);
  p = kSets[0];
  p.ubf.m = 0;  // read by ubf29, ubf30
  v.push_back(p);
  return v;
}

/// t, e1 of the code test for one parameter set and PF: edge points, then random ones.
void code_points(const ParamSet& ps, const PfCase& pc, std::uint64_t seed, std::vector<double>& t,
                 std::vector<double>& e1) {
  const double Ts = ps.pf.Ts;
  const double ts[] = {0.0,
                       -0.0,
                       DBL_TRUE_MIN,
                       1e-300,
                       Ts * 1e-9,
                       Ts / 2,
                       Ts * (1 - 1e-9),
                       std::nextafter(std::nextafter(Ts, 0.0), 0.0),
                       std::nextafter(Ts, 0.0),
                       Ts,
                       std::nextafter(Ts, INFINITY),
                       2 * Ts,
                       1e300,
                       DBL_MAX,
                       INFINITY,
                       -INFINITY,
                       NAN,
                       -1.0};
  for (double tt : ts) {
    generated::PfOut o{};
    const double tk = std::isfinite(tt) && tt >= 0 ? tt : 0.0;
    generated::pf_eval(pc.v, ps.pf, tk, o, pc.as_printed);
    std::vector<double> es = {0.0, NAN, INFINITY, -INFINITY, (o.Kl + o.Ku) / 2, o.Kl - 1, o.Ku + 1};
    for (double k : {o.Kl, o.Ku}) {
      double lo = k, hi = k;
      es.push_back(k);
      for (int j = 0; j < 3; ++j) {
        lo = std::nextafter(lo, -INFINITY);
        hi = std::nextafter(hi, INFINITY);
        es.push_back(lo);
        es.push_back(hi);
      }
      es.push_back(k + std::fabs(k) * 1e-9);
      es.push_back(k - std::fabs(k) * 1e-9);
    }
    for (double e : es) {
      t.push_back(tt);
      e1.push_back(e);
    }
  }
  for (int i = 0; i < kRandomPoints; ++i) {
    ppfxt::numeric::SampleStream rs(20261215, "symbolic.codegen.batch.codes", seed * 1000 + i);
    const double tt = rs.uniform(0, 1.2 * Ts);
    generated::PfOut o{};
    generated::pf_eval(pc.v, ps.pf, tt, o, pc.as_printed);
    t.push_back(tt);
    e1.push_back(o.Kl + (o.Ku - o.Kl) * rs.uniform(-0.1, 1.1));
  }
}

// Runs one kernel at the points with one instruction set and checks codes, untouched outputs and
// the return value against the scalar kernel. Returns the number of points with each code.
std::array<std::size_t, 4> check_codes(const Kernel& k, int isa, const ParamSet& ps,
                                       const std::vector<double>& t,
                                       const std::vector<double>& e1) {
  const std::size_t n = t.size();
  std::vector<double> z1(n, kSentinel), eta1(n, kSentinel), eta2(n, kSentinel);
  std::vector<int> code(n, -1);
  const std::size_t ok = k.batch(isa, ps.pf, ps.ubf, n, t.data(), e1.data(), z1.data(), eta1.data(),
                                 eta2.data(), code.data());
  std::size_t zeros = 0, mismatches = 0;
  std::array<std::size_t, 4> counts{};
  for (std::size_t i = 0; i < n; ++i) {
    generated::EtaOut o{};
    const int rc = k.scalar(ps.pf, ps.ubf, t[i], e1[i], o);
    if (code[i] >= 0 && code[i] < 4) ++counts[static_cast<std::size_t>(code[i])];
    if (code[i] != rc && mismatches++ < 5) {
      ADD_FAILURE() << k.name << " isa " << isa << " point " << i << " t=" << t[i]
                    << " e1=" << e1[i] << " Ts=" << ps.pf.Ts << ": batch code " << code[i]
                    << ", scalar " << rc;
    }
    if (code[i] == PPFXT_OK) {
      ++zeros;
      EXPECT_TRUE(std::isfinite(z1[i]) && std::isfinite(eta1[i]) && std::isfinite(eta2[i]))
          << k.name << " isa " << isa << " point " << i;
    } else {
      EXPECT_TRUE(z1[i] == kSentinel && eta1[i] == kSentinel && eta2[i] == kSentinel)
          << k.name << " isa " << isa << " wrote an output at point " << i << " with code "
          << code[i];
    }
    if (isa == PPFXT_ISA_SCALAR && rc == PPFXT_OK) {
      // The forced scalar path is the scalar kernel itself.
      EXPECT_EQ(z1[i], o.z1);
      EXPECT_EQ(eta1[i], o.eta1);
      EXPECT_EQ(eta2[i], o.eta2);
    }
  }
  EXPECT_EQ(mismatches, 0u) << k.name << " isa " << isa;
  EXPECT_EQ(ok, zeros) << k.name << " isa " << isa;
  return counts;
}

TEST(BatchKernels, BestIsaIsTheWidestThisProcessorRuns) {
  const std::vector<int> v = isas();
  EXPECT_EQ(ppfxt_eta_best_isa(), v.back());
#ifdef PPFXT_ETA_SIMD_X86
  std::printf("instruction sets tested: %zu (best %d)\n", v.size(), ppfxt_eta_best_isa());
#else
  std::printf("vector path not compiled (PPFXT_ETA_SIMD undefined): scalar only\n");
#endif
}

TEST(BatchKernels, CodesIdenticalToScalarKernelAtEdgePointsEveryIsa) {
  std::size_t sets = 0;
  for (const Kernel& k : kKernels) {
    for (std::size_t s = 0; s < std::size(kSets); ++s) {
      std::vector<double> t, e1;
      code_points(kSets[s], k.pf, s, t, e1);
      // A count that is not a multiple of 8 (nor of 4): the tail goes through the scalar loop.
      if (t.size() % 4 == 0) t.pop_back(), e1.pop_back();
      std::array<std::size_t, 4> scalar{};
      for (int isa : isas()) {
        const std::array<std::size_t, 4> counts = check_codes(k, isa, kSets[s], t, e1);
        if (isa == PPFXT_ISA_SCALAR) scalar = counts;
        EXPECT_EQ(counts, scalar);
      }
      // Every set reaches code 0 except those of huge m, n (kSets[8], [9]), where s^-m is beyond
      // DBL_MAX: code 3 (confirmed by the scalar kernel's long double evaluation).
      const std::size_t expected_code = kSets[s].ubf.m > 100 && k.u != UbfVariant::ppc ? 3 : 0;
      EXPECT_GT(scalar[expected_code], 0u)
          << k.name << " set " << s << ": no point with code " << expected_code;
      EXPECT_GT(scalar[PPFXT_OUTSIDE_FUNNEL], 0u) << k.name << " set " << s;
      EXPECT_GT(scalar[PPFXT_INVALID_PARAMETER], 0u) << k.name << " set " << s;
      ++sets;
    }
    for (const ParamSet& bad : invalid_sets()) {
      const bool reads = !(k.pf.v == PfVariant::exp && std::isinf(bad.pf.b_l)) &&
                         !(k.u == UbfVariant::ppc && bad.ubf.m == 0);
      std::vector<double> t, e1;
      code_points(kSets[0], k.pf, 99, t, e1);
      for (int isa : isas()) {
        std::vector<double> z1(t.size(), kSentinel), eta1(z1), eta2(z1);
        std::vector<int> code(t.size(), -1);
        const std::size_t ok = k.batch(isa, bad.pf, bad.ubf, t.size(), t.data(), e1.data(),
                                       z1.data(), eta1.data(), eta2.data(), code.data());
        if (reads) {
          EXPECT_EQ(ok, 0u);
          EXPECT_TRUE(std::all_of(code.begin(), code.end(), [](int c) {
            return c == PPFXT_INVALID_PARAMETER;
          })) << k.name;
          EXPECT_TRUE(std::all_of(z1.begin(), z1.end(), [](double x) { return x == kSentinel; }));
        }
        check_codes(k, isa, bad, t, e1);
      }
    }
  }
  EXPECT_EQ(sets, std::size(kKernels) * std::size(kSets));
}

// The vector lanes take interior points (else the batch would silently be the scalar loop) and
// refuse the edge ones: t = 0, e1 on the lower edge, NaN t, e1 next to the upper edge.
TEST(BatchKernels, VectorLanesTakeInteriorPointsAndLeaveEdgePointsToTheScalarKernel) {
  const std::vector<int> sets = isas();
  if (sets.size() == 1) GTEST_SKIP() << "no vector instruction set here (or PPFXT_ETA_SIMD off)";
  const ParamSet& ps = kSets[0];
  for (const Kernel& k : kKernels) {
    double t[8], e1[8], z1[8], eta1[8], eta2[8];
    long long clean[8];
    for (int i = 0; i < 8; ++i) {
      t[i] = ps.pf.Ts * (i + 0.5) / 8;
      generated::PfOut o{};
      generated::pf_eval(k.pf.v, ps.pf, t[i], o, k.pf.as_printed);
      e1[i] = o.Kl + (o.Ku - o.Kl) * (0.1 + 0.1 * i);
    }
    const double e0[8] = {ps.pf.e0, ps.pf.e0, ps.pf.e0, ps.pf.e0,
                          ps.pf.e0, ps.pf.e0, ps.pf.e0, ps.pf.e0};
    for (int w : {4, 8}) {
      if (w == 8 && sets.back() != PPFXT_ISA_AVX512) continue;
      (w == 4 ? k.lanes4 : k.lanes8)(ps.pf, ps.ubf, e0, t, e1, z1, eta1, eta2, clean);
      for (int i = 0; i < w; ++i) EXPECT_NE(clean[i], 0) << k.name << " lane " << i << " of " << w;
    }
    // Lane i with its own e0 (a campaign's runs, numeric/control/lane_step.hpp) is the scalar
    // kernel with that e0, within the batch bound; the same t and e1 with the pf's own e0 is not.
    double own_e0[8], te0[8];
    for (int i = 0; i < 8; ++i) {
      own_e0[i] = ps.pf.e0 * (1 + 0.01 * (i + 1));
      te0[i] = ps.pf.Ts / 4;
    }
    double e1_mid[8];
    for (int i = 0; i < 8; ++i) {
      ppfxt_pf_params pf = ps.pf;
      pf.e0 = own_e0[i];
      generated::PfOut o{};
      generated::pf_eval(k.pf.v, pf, te0[i], o, k.pf.as_printed);
      e1_mid[i] = (o.Kl + o.Ku) / 2;
    }
    k.lanes4(ps.pf, ps.ubf, own_e0, te0, e1_mid, z1, eta1, eta2, clean);
    for (int i = 0; i < 4; ++i) {
      ppfxt_pf_params pf = ps.pf;
      pf.e0 = own_e0[i];
      generated::EtaOut s{};
      ASSERT_EQ(k.scalar(pf, ps.ubf, te0[i], e1_mid[i], s), PPFXT_OK) << k.name << " lane " << i;
      ASSERT_NE(clean[i], 0) << k.name << " own-e0 lane " << i;
      EXPECT_LE(std::fabs(eta1[i] - s.eta1), kMaxRelError * std::fabs(s.eta1)) << k.name << i;
      EXPECT_LE(std::fabs(eta2[i] - s.eta2), kMaxRelError * std::fabs(s.eta2) + kTiny) << k.name;
      generated::EtaOut nominal{};
      if (k.scalar(ps.pf, ps.ubf, te0[i], e1_mid[i], nominal) == PPFXT_OK) {
        EXPECT_GT(std::fabs(nominal.eta1 - s.eta1), kMaxRelError * std::fabs(s.eta1)) << k.name;
      }
    }
    double te[4] = {0.0, ps.pf.Ts / 2, NAN, ps.pf.Ts / 3}, ee[4];
    generated::PfOut o{};
    generated::pf_eval(k.pf.v, ps.pf, te[1], o, k.pf.as_printed);
    ee[0] = ps.pf.e0;
    ee[1] = o.Kl;
    ee[2] = ps.pf.e0;
    generated::pf_eval(k.pf.v, ps.pf, te[3], o, k.pf.as_printed);
    ee[3] = std::nextafter(o.Ku, -INFINITY);
    k.lanes4(ps.pf, ps.ubf, e0, te, ee, z1, eta1, eta2, clean);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(clean[i], 0) << k.name << " edge lane " << i;
  }
}

// Points outside the funnel are settled in the vector lanes (the batch's fallback to the scalar
// kernel is for doubtful lanes only): a lane marked outside has that code from the scalar kernel,
// and a point beyond an edge by 1% of the funnel's width or more is marked, at every parameter
// set inside the box, before and after Ts.
TEST(BatchKernels, VectorLanesSettleOutsidePointsWithTheScalarKernelsCode) {
  const std::vector<int> sets = isas();
  if (sets.size() == 1) GTEST_SKIP() << "no vector instruction set here (or PPFXT_ETA_SIMD off)";
  for (const Kernel& k : kKernels) {
    for (std::size_t s = 0; s < 5; ++s) {  // kSets[0..4]: the parameters inside the box
      const ParamSet& ps = kSets[s];
      ppfxt::numeric::SampleStream rs(20261225, "batch.outside", s);
      std::size_t marked = 0;
      for (int block = 0; block < 16; ++block) {
        double t[8], e1[8], z1[8], eta1[8], eta2[8];
        long long clean[8], out[8];
        bool beyond[8];
        for (int i = 0; i < 8; ++i) {
          t[i] = 1.1 * ps.pf.Ts * rs.uniform01();
          generated::PfOut o{};
          generated::pf_eval(k.pf.v, ps.pf, t[i], o, k.pf.as_printed);
          const double width = o.Ku - o.Kl, u = rs.uniform01();
          beyond[i] = i % 2 == 1;  // odd lanes outside by 1% to 50% of the width, even inside
          e1[i] = beyond[i] ? (i % 4 == 1 ? o.Ku + width * (0.01 + 0.49 * u)
                                          : o.Kl - width * (0.01 + 0.49 * u))
                            : o.Kl + width * (0.01 + 0.98 * u);
        }
        for (int w : {4, 8}) {
          if (w == 8 && sets.back() != PPFXT_ISA_AVX512) continue;
          const int bits = (w == 4 ? k.lanes4o : k.lanes8o)(ps.pf, ps.ubf, nullptr, t, e1, z1, eta1,
                                                            eta2, clean, out);
          for (int i = 0; i < w; ++i) {
            EXPECT_EQ((bits >> i) & 1, clean[i] != 0) << k.name << " lane " << i;
            EXPECT_EQ((bits >> (w + i)) & 1, out[i] != 0) << k.name << " lane " << i;
            generated::EtaOut o{};
            const int rc = k.scalar(ps.pf, ps.ubf, t[i], e1[i], o);
            if (out[i]) {
              ++marked;
              EXPECT_EQ(rc, PPFXT_OUTSIDE_FUNNEL) << k.name << " set " << s << " lane " << i;
              EXPECT_EQ(clean[i], 0) << k.name << " set " << s << " lane " << i;
            }
            if (beyond[i]) {
              EXPECT_NE(out[i], 0) << k.name << " set " << s << " t " << t[i] << " e1 " << e1[i];
            }
          }
        }
      }
      EXPECT_GT(marked, 0u) << k.name << " set " << s;
    }
  }
}

TEST(BatchKernels, EmptyBatchWritesNothing) {
  const ParamSet& ps = kSets[0];
  int code = -1;
  double z = kSentinel;
  for (const Kernel& k : kKernels) {
    for (int isa : isas()) {
      EXPECT_EQ(k.batch(isa, ps.pf, ps.ubf, 0, nullptr, nullptr, &z, &z, &z, &code), 0u);
      EXPECT_EQ(code, -1);
      EXPECT_EQ(z, kSentinel);
    }
  }
}

// --- Values against GiNaC at 60 digits (the method of codegen_test.cpp) ---

numeric eval(const ex& e, const GiNaC::exmap& m) {
  const ex r = e.subs(m).evalf();
  if (!GiNaC::is_a<numeric>(r)) ADD_FAILURE() << "not numeric: " << r;
  return GiNaC::ex_to<numeric>(r);
}

// Double evaluation of an expression tree for term magnitudes (two digits suffice); abs_sums
// turns every sum reached through sums and products into the sum of its terms' absolute values.
double eval_double(const ex& e, const std::map<std::string, double>& v, bool abs_sums) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return v.at(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
  if (GiNaC::is_a<numeric>(e)) {
    const double x = GiNaC::ex_to<numeric>(e).to_double();
    return abs_sums ? std::fabs(x) : x;
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    double s = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) s += eval_double(e.op(i), v, abs_sums);
    return s;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double p = 1;
    for (std::size_t i = 0; i < e.nops(); ++i) p *= eval_double(e.op(i), v, abs_sums);
    return p;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const bool int_pos =
        GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_pos_integer();
    const double b = eval_double(e.op(0), v, abs_sums && int_pos);
    const double r = std::pow(b, eval_double(e.op(1), v, false));
    return abs_sums ? std::fabs(r) : r;
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const double x = eval_double(e.op(0), v, false);
    double r = 0;
    if (f == "exp")
      r = std::exp(x);
    else if (f == "log")
      r = std::log(x);
    else if (f == "expm1_fn")
      r = std::expm1(x);
    else
      ADD_FAILURE() << "eval_double: " << f;
    return abs_sums ? std::fabs(r) : r;
  }
  ADD_FAILURE() << "eval_double: " << e;
  return 0;
}

struct Stats {
  std::vector<double> ulps;
  double max_rel = 0, max_term_ulps = 0;
  long checked = 0, failures = 0;
  void add(double y, const numeric& ref, double mag, const std::string& what) {
    ++checked;
    const double r = ref.to_double();
    const double err = GiNaC::abs(exact(y) - ref).to_double();
    const double ulp =
        std::max(std::nextafter(std::fabs(r), INFINITY) - std::fabs(r), DBL_TRUE_MIN);
    ulps.push_back(err / ulp);
    const double rel = std::fabs(r) > 0 ? err / std::fabs(r) : (err == 0 ? 0 : INFINITY);
    const double term_ulps = mag > 0 ? err / (DBL_EPSILON * mag) : INFINITY;
    const bool tiny = std::fabs(r) < kTiny && err < kTiny;
    if (rel <= kMaxRelError || tiny) {
      max_rel = std::max(max_rel, rel);
    } else if (term_ulps <= kTermUlps) {
      max_term_ulps = std::max(max_term_ulps, term_ulps);
    } else if (failures++ < 5) {
      ADD_FAILURE() << what << ": got " << y << " ref " << r << " rel " << rel << " term ulps "
                    << term_ulps;
    }
  }
  double quantile(double q) {
    if (ulps.empty()) return 0;
    std::vector<double> v = ulps;
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
  }
};

TEST(BatchKernels, ValuesWithinTheScalarBoundAgainstGinac60Digits) {
  GiNaC::Digits = kDigits;
  const auto& s = syms();
  const std::vector<int> sets = isas();
  std::printf("%-22s %-4s %10s %10s %10s %10s %8s\n", "kernel", "isa", "median_ulp", "p99_ulp",
              "max_ulp", "max_rel", "max_tu");
  for (const Kernel& k : kKernels) {
    const UbfLayer layer = ubf_layer(k.u);
    const ex outs[3] = {layer.z1, layer.eta1, layer.eta2};
    const ex wrt[4] = {s.sl, s.su, s.dKl, s.dKu};
    ex d[3][4];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) d[i][j] = outs[i].diff(GiNaC::ex_to<GiNaC::symbol>(wrt[j]));
    const ex pf_ref[4] = {pf_stable(k.pf.v, PfSide::lower, k.pf.as_printed),
                          pf_stable(k.pf.v, PfSide::upper, k.pf.as_printed),
                          pf_stable_dt(k.pf.v, PfSide::lower, k.pf.as_printed),
                          pf_stable_dt(k.pf.v, PfSide::upper, k.pf.as_printed)};
    // The points, all with one parameter set per batch call (the three in-box sets of kSets).
    for (int set = 0; set < 3; ++set) {
      ParamSet ps = kSets[set];
      std::vector<double> t, e1;
      for (int i = 0; i < kAccuracyPoints / 3; ++i) {
        ppfxt::numeric::SampleStream rs(20261215, "symbolic.codegen.batch.accuracy",
                                        static_cast<std::uint64_t>(set * 100000 + i));
        const double Ts = ps.pf.Ts;
        double tt = rs.uniform(0, Ts);
        if (i % 10 == 5) tt = Ts * (1 - std::pow(10.0, -rs.uniform(1, 15)));  // t -> Ts
        if (i % 10 == 6) tt = Ts * std::pow(10.0, -rs.uniform(1, 15));        // t -> 0
        if (i % 10 == 7) tt = Ts * (1 + std::pow(10.0, rs.uniform(-15, 3)));  // t > Ts
        generated::PfOut o{};
        generated::pf_eval(k.pf.v, ps.pf, tt, o, k.pf.as_printed);
        if (!(o.Kl < o.Ku)) continue;  // empty funnel (the as-printed (28) only)
        const double pick = rs.uniform01(), gap = std::pow(10.0, rs.uniform(-13, -9));
        t.push_back(tt);
        e1.push_back(pick < 0.6   ? rs.uniform(o.Kl, o.Ku)
                     : pick < 0.8 ? o.Kl + std::fabs(o.Kl) * gap
                                  : o.Ku - std::fabs(o.Ku) * gap);
      }
      const std::size_t n = t.size();
      for (int isa : sets) {
        std::vector<double> z1(n), eta1(n), eta2(n);
        std::vector<int> code(n);
        k.batch(isa, ps.pf, ps.ubf, n, t.data(), e1.data(), z1.data(), eta1.data(), eta2.data(),
                code.data());
        Stats st[3];
        for (std::size_t i = 0; i < n; ++i) {
          if (code[i] != PPFXT_OK) continue;
          GiNaC::exmap m = kernel_test::param_map(ps.pf, ps.ubf, [](double x) { return exact(x); });
          std::map<std::string, double> dm = double_map(ps.pf, ps.ubf);
          m[s.t] = exact(t[i]);
          m[s.tau] = exact(ps.pf.Ts) - exact(t[i]);
          dm["t"] = t[i];
          dm["tau"] = ps.pf.Ts - t[i];
          numeric K[4];
          double mK[4];
          const bool before = t[i] < ps.pf.Ts;
          for (int j = 0; j < 4; ++j) {
            K[j] = before ? eval(pf_ref[j], m) : numeric(0);
            mK[j] = before ? eval_double(pf_ref[j], dm, true) : 0.0;
          }
          if (!before) {
            K[0] = -exact(ps.pf.einf_l);
            K[1] = exact(ps.pf.einf_u);
            mK[0] = ps.pf.einf_l;
            mK[1] = ps.pf.einf_u;
          }
          const numeric sl = exact(e1[i]) - K[0], su = K[1] - exact(e1[i]);
          GiNaC::exmap mu = m;
          mu[s.e1] = exact(e1[i]);
          mu[s.sl] = sl;
          mu[s.su] = su;
          mu[s.dKl] = K[2];
          mu[s.dKu] = K[3];
          std::map<std::string, double> du = dm;
          du["e1"] = e1[i];
          du["sl"] = sl.to_double();
          du["su"] = su.to_double();
          du["dKl"] = K[2].to_double();
          du["dKu"] = K[3].to_double();
          const double got[3] = {z1[i], eta1[i], eta2[i]};
          const double in_mag[4] = {std::fabs(e1[i]) + mK[0], std::fabs(e1[i]) + mK[1], mK[2],
                                    mK[3]};
          for (int o = 0; o < 3; ++o) {
            double mag = eval_double(outs[o], du, true);
            for (int j = 0; j < 4; ++j) {
              if (in_mag[j] == 0 || d[o][j].is_zero()) continue;
              mag += std::fabs(eval_double(d[o][j], du, false)) * in_mag[j];
            }
            st[o].add(got[o], eval(outs[o], mu), mag,
                      std::string(k.name) + " isa " + std::to_string(isa) + " output " +
                          std::to_string(o) + " t=" + std::to_string(t[i]));
          }
        }
        for (Stats& x : st) {
          if (set == 0)
            std::printf("%-22s %-4d %10.3g %10.3g %10.4g %10.3g %8.3g\n", k.name, isa,
                        x.quantile(0.5), x.quantile(0.99), x.quantile(1.0), x.max_rel,
                        x.max_term_ulps);
          EXPECT_EQ(x.failures, 0) << k.name << " isa " << isa;
          EXPECT_GE(x.checked, static_cast<long>(n / 2)) << k.name << " isa " << isa;
        }
      }
    }
  }
}

}  // namespace
}  // namespace ppfxt::symbolic
