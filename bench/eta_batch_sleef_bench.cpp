// The batch kernels with SLEEF's 1-ulp functions (PPFXT_ETA_SIMD = 2) instead of the default
// libmvec: the C header ppfxt_eta.h alone in this translation unit (its functions are static, so
// they do not meet the build of eta_batch_bench.cpp), the same 256 points, ns per point at the
// widest instruction set of this processor and forced to AVX2: the measurement behind the choice
// of the default (bench/README.md). Values are checked against the scalar kernel first.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "numeric/engine/sampler.hpp"
#undef PPFXT_ETA_SIMD
#define PPFXT_ETA_SIMD 2
#include "ppfxt_eta.h"

namespace {

constexpr std::size_t kPoints = 256;
constexpr double kAgreeRel = 1e-9;  // as bench/eta_batch_points.hpp
const ppfxt_pf_params kPf{-0.24434609527920614, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5};
const ppfxt_ubf_params kUbf{1.0, 1.0, 1.0 / 7, 1.0 / 3};

using PfFn = void (*)(const ppfxt_pf_params*, double, double*, double*, double*, double*);
using BatchFn = size_t (*)(int, const ppfxt_pf_params*, const ppfxt_ubf_params*, size_t,
                           const double*, const double*, double*, double*, double*, int*);
using ScalarFn = int (*)(const ppfxt_pf_params*, const ppfxt_ubf_params*, double, double,
                         ppfxt_eta*);
struct Pair {
  const char* name;
  PfFn pf;
  BatchFn batch;
  ScalarFn scalar;
};
#define PPFXT_PAIR(U, P) \
  Pair { #U "_" #P, &ppfxt_pf_##P, &ppfxt_eta_##U##_##P##_n_isa, &ppfxt_eta_##U##_##P }
#define PPFXT_PAIRS_OF(U) \
  PPFXT_PAIR(U, exp), PPFXT_PAIR(U, sech), PPFXT_PAIR(U, csch), PPFXT_PAIR(U, coth)
const Pair kPairs[] = {PPFXT_PAIRS_OF(ubf29), PPFXT_PAIRS_OF(ubf30), PPFXT_PAIRS_OF(ppc)};
#undef PPFXT_PAIRS_OF
#undef PPFXT_PAIR

bool close(double a, double b) { return std::fabs(a - b) <= kAgreeRel * (1 + std::fabs(b)); }

void run(benchmark::State& state, const Pair& p, int isa) {
  std::array<double, kPoints> t{}, e1{}, z1{}, eta1{}, eta2{};
  std::array<int, kPoints> code{};
  for (std::size_t i = 0; i < kPoints; ++i) {
    ppfxt::numeric::SampleStream rs(20261212, "bench.eta", i);
    t[i] = 1.1 * kPf.Ts * rs.uniform01();
    double Kl, dKl, Ku, dKu;
    p.pf(&kPf, t[i], &Kl, &dKl, &Ku, &dKu);
    e1[i] = Kl + (Ku - Kl) * (0.01 + 0.98 * rs.uniform01());
  }
  if (p.batch(isa, &kPf, &kUbf, kPoints, t.data(), e1.data(), z1.data(), eta1.data(), eta2.data(),
              code.data()) != kPoints) {
    state.SkipWithError("a benchmark point left the funnel");
    return;
  }
  for (std::size_t i = 0; i < kPoints; ++i) {
    ppfxt_eta o;
    if (p.scalar(&kPf, &kUbf, t[i], e1[i], &o) != PPFXT_OK || !close(z1[i], o.z1) ||
        !close(eta1[i], o.eta1) || !close(eta2[i], o.eta2)) {
      state.SkipWithError("batch and scalar kernels disagree");
      return;
    }
  }
  for (auto _ : state) {
    const size_t ok = p.batch(isa, &kPf, &kUbf, kPoints, t.data(), e1.data(), z1.data(),
                              eta1.data(), eta2.data(), code.data());
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(kPoints) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

const bool registered = [] {
  const int best = ppfxt_eta_best_isa();
  for (const Pair& p : kPairs) {
    const std::string n(p.name);
    benchmark::RegisterBenchmark(("eta_batch_sleef/" + n).c_str(),
                                 [&p, best](benchmark::State& s) { run(s, p, best); });
    if (best == PPFXT_ISA_AVX512) {
      benchmark::RegisterBenchmark(("eta_batch_sleef_avx2/" + n).c_str(),
                                   [&p](benchmark::State& s) { run(s, p, PPFXT_ISA_AVX2); });
    }
  }
  return true;
}();

}  // namespace
