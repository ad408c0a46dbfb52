// ns per point of the eta kernels of (31) in bulk, for the 12 UBF x PF pairs: the batch kernel
// eta_<pair>_n (SIMD with the vector math PPFXT_ETA_SIMD selects, libmvec by default; at the
// widest instruction set of this processor, and forced to AVX2; eta_batch_sleef_bench.cpp has
// the same with SLEEF), the scalar kernel eta_<pair> in a loop, its hot path alone without the
// checks (naive::eta_<pair>_formula: what the guarantees cost), and the SymPy peer
// (bench/sympy_peer.py: SymPy cse + C99 printer of the same formulas, generated at build time)
// in the same loop. 256 seeded points inside the funnel, t in [0, 1.1 Ts) (Section IV
// parameters, m = 1/7, n = 1/3; as eta_bench.cpp), the outputs stored to arrays. Counter
// ns_per_point = CPU time / points. Before timing, every benchmark checks its values against the
// scalar kernel (1e-9 relative) and skips with an error if one differs.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "bench/eta_batch_points.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "ppfxt/generated/naive_eta_kernels.hpp"
#ifdef PPFXT_HAVE_SYMPY_PEER
#include "ppfxt/generated/sympy_peer.hpp"
#endif

namespace {

using namespace ppfxt;
using bench_eta::BatchFn;
using bench_eta::kBenchPoints;
using bench_eta::Outputs;
using bench_eta::ScalarFn;

struct Pair {
  const char* name;
  lemmas::UbfVariant u;
  lemmas::PfVariant v;
  BatchFn batch;
  ScalarFn scalar;
  ScalarFn formula;
  ScalarFn peer;
};

#ifdef PPFXT_HAVE_SYMPY_PEER
#define PPFXT_PEER(U, P) &sympy_peer::eta_##U##_##P
#else
#define PPFXT_PEER(U, P) nullptr
#endif
// clang-format off
#define PPFXT_PAIR(U, P)                                                                   \
  Pair{#U "_" #P, lemmas::UbfVariant::U, lemmas::PfVariant::P,                             \
       &generated::eta_##U##_##P##_n_isa, &generated::eta_##U##_##P,                        \
       &naive::eta_##U##_##P##_formula, PPFXT_PEER(U, P)}
// clang-format on
#define PPFXT_PAIRS_OF(U) \
  PPFXT_PAIR(U, exp), PPFXT_PAIR(U, sech), PPFXT_PAIR(U, csch), PPFXT_PAIR(U, coth)
const Pair kPairs[] = {PPFXT_PAIRS_OF(ubf29), PPFXT_PAIRS_OF(ubf30), PPFXT_PAIRS_OF(ppc)};
#undef PPFXT_PAIRS_OF
#undef PPFXT_PAIR
#undef PPFXT_PEER

void per_point(benchmark::State& state) {
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(kBenchPoints) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void run_batch(benchmark::State& state, const Pair& p, int isa) {
  const bench_eta::Points pts = bench_eta::points(p.v);
  Outputs o;
  if (!bench_eta::batch_agrees(p.batch, isa, p.scalar, pts, o)) {
    state.SkipWithError("batch and scalar kernels disagree");
    return;
  }
  for (auto _ : state) {
    const std::size_t ok =
        p.batch(isa, bench_eta::kPf, bench_eta::kUbf, kBenchPoints, pts.t.data(), pts.e1.data(),
                o.z1.data(), o.eta1.data(), o.eta2.data(), o.code.data());
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
  per_point(state);
}

void run_loop(benchmark::State& state, const Pair& p, ScalarFn k) {
  const bench_eta::Points pts = bench_eta::points(p.v);
  Outputs o;
  if (!bench_eta::loop_agrees(k, p.scalar, pts)) {
    state.SkipWithError("this kernel and the scalar kernel disagree");
    return;
  }
  for (auto _ : state) {
    bench_eta::loop(k, pts, o);
    benchmark::ClobberMemory();
  }
  per_point(state);
}

const bool registered = [] {
  const int best = ppfxt_eta_best_isa();
  for (const Pair& p : kPairs) {
    const std::string n(p.name);
    benchmark::RegisterBenchmark(("eta_batch/" + n).c_str(),
                                 [&p, best](benchmark::State& s) { run_batch(s, p, best); });
    if (best == PPFXT_ISA_AVX512) {
      benchmark::RegisterBenchmark(("eta_batch_avx2/" + n).c_str(),
                                   [&p](benchmark::State& s) { run_batch(s, p, PPFXT_ISA_AVX2); });
    }
    benchmark::RegisterBenchmark(("eta_scalar/" + n).c_str(),
                                 [&p](benchmark::State& s) { run_loop(s, p, p.scalar); });
    benchmark::RegisterBenchmark(("eta_formula/" + n).c_str(),
                                 [&p](benchmark::State& s) { run_loop(s, p, p.formula); });
    if (p.peer) {
      benchmark::RegisterBenchmark(("eta_sympy/" + n).c_str(),
                                   [&p](benchmark::State& s) { run_loop(s, p, p.peer); });
    }
  }
  return true;
}();

}  // namespace
