// Checkers of the settling-time claims of Section II.B (Lemma 1 (4)-(5), Remark 1 (8), Remark 2
// (9), Lemma 2 (10), Lemma 3 (11)-(13), Lemma 4 (14)-(15)); register_settling_claims
// (numeric/claims.hpp) wires them into the registry with their default sample counts.
//
// The checkers take the quantity under test as a parameter (a bound functor, a log-ratio
// model), so tests/numeric/claims_settling_test.cpp can hand them deliberately wrong bounds and
// see them caught with a 50-digit-rechecked witness.
//
// Sampling: sample i of claim `id` is drawn from SampleStream(ctx.seed, id, i) and evaluated only
// if ctx.shard.owns(i); the owned indices are cut into contiguous blocks, one per thread, and the
// per-thread tallies are merged in block order, so the result does not depend on the thread
// count and shards merge (MarginTally::merge) to the single-run tally.
// Throws std::invalid_argument on bad parameters handed to a checker; quadrature failures
// (std::domain_error) propagate.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"
#include "numeric/claim.hpp"
#include "numeric/recheck.hpp"
#include "numeric/sampler.hpp"

namespace ppfxt::numeric::settling {

using Params = lemmas::SettlingParams<double>;
using ParamsMp = lemmas::SettlingParams<mp50>;

/// Near-miss threshold of claims compared with T_exact: T_exact in double is accurate to
/// kSettlingTruthRelTol = 1e-10 (measured: a few 1e-15 typical, see settling_truth_test), the
/// bounds to ~1e-13; 1e-8 leaves two decades of head-room above the truth's tolerance.
inline constexpr double kTruthNearMissRel = 1e-8;

/// Runs fn(i, stream, acc) for every owned sample index i < n on the context's threads and
/// returns the merged accumulator. make() creates one empty accumulator per thread (built in
/// place: no copies); Acc has merge(const Acc&).
template <class Make, class Fn>
auto run_samples(const RunContext& ctx, std::string_view id, std::uint64_t n, Make&& make,
                 Fn&& fn) {
  using Acc = decltype(make());
  unsigned threads = ctx.threads ? ctx.threads : std::thread::hardware_concurrency();
  threads = std::max(1u, threads);
  if (n < 1024) threads = 1;
  std::vector<std::unique_ptr<Acc>> accs;
  for (unsigned t = 0; t < threads; ++t) accs.push_back(std::unique_ptr<Acc>(new Acc(make())));
  std::atomic<std::uint64_t> done{0};
  std::atomic<unsigned> finished{0};
  std::vector<std::exception_ptr> errors(threads);
  const std::uint64_t block = (n + threads - 1) / threads;
  auto work = [&](unsigned t) {
    try {
      const std::uint64_t lo = std::min<std::uint64_t>(n, block * t);
      const std::uint64_t hi = std::min<std::uint64_t>(n, lo + block);
      std::uint64_t local = 0;
      for (std::uint64_t i = lo; i < hi; ++i) {
        if (ctx.shard.owns(i)) {
          SampleStream rng(ctx.seed, id, i);
          fn(i, rng, *accs[t]);
        }
        if (++local == 4096) {
          done += local;
          local = 0;
        }
      }
      done += local;
    } catch (...) {
      errors[t] = std::current_exception();
    }
    ++finished;
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  if (threads == 1 || !ctx.progress) {
    work(0);
  } else {
    std::thread first(work, 0u);
    while (finished.load() < threads) {
      ctx.report(id, done.load(), n);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    first.join();
  }
  for (auto& th : pool) th.join();
  ctx.report(id, n, n);
  for (auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  for (unsigned t = 1; t < threads; ++t) accs[0]->merge(*accs[t]);
  return std::move(*accs[0]);
}

/// A settling bound under test: its value in double and at 50 digits, and the magnitude of the
/// terms it is computed from (the scale of its rounding error, e.g. Tbar pi/2 for (10)).
struct Bound {
  std::function<double(const Params&)> value;
  std::function<mp50(const ParamsMp&)> value_mp;
  std::function<double(const Params&)> scale;
};

/// Draws the parameters of one sample.
using ParamSampler = std::function<Params(SampleStream&)>;
/// Converts a double sample to the 50-digit parameters (exact for rational exponents).
using ParamLift = std::function<ParamsMp(const Params&)>;

/// bound(s) >= T_exact(s) (from V0 = infinity) on n samples: margin bound - T_exact, scale
/// max(bound scale, T_exact); near misses (kTruthNearMissRel) rechecked with the bound at 50
/// digits and T_exact at 50 digits (or the double T_exact when its 1e-10 already decides).
MarginTally check_bound_vs_truth(const RunContext& ctx, std::string_view id, std::uint64_t n,
                                 const ParamSampler& sample, const Bound& bound,
                                 const ParamLift& lift);

/// A model of ln(T2/T1) for Remark 1: the double margin with the magnitude of the terms it is
/// the difference of (MarginTally's scale), and its 50-digit recheck.
struct RatioModel {
  std::function<std::pair<double, double>(const Params&)> margin_and_scale;
  std::function<mp50(const ParamsMp&)> log_ratio_mp;
};
/// The true model: the stable form of numeric/remark1_margin.hpp. Its margin is a sum of three
/// non-negative parts; the only difference inside is term1 = ln(1 + m(r-1)) - m ln r, so the
/// scale is total + |ln(1 + m(r-1))| + |m ln r| (relative margin >= ~4e-3 by the analysis: no
/// near misses unless the formula is wrong). Rechecked in the same form at 50 digits; the
/// printed (5), (8) at 50 digits are compared at the smallest-ratio point and on a subsample of
/// the tight stratum by check_t1_lt_t2, and on 3000 samples by the tests.
RatioModel remark1_model();
/// The Remark 1 sample: edges of 0 < p < 1 < q (q up to 1e6), tau, mu1/mu2 over 1e-12..1e12,
/// with a stratum placed where T2/T1 -> 1 (see numeric/remark1_margin.hpp). `tight` is set when
/// the sample comes from that stratum.
Params sample_remark1(SampleStream& rng, bool* tight = nullptr);

/// What the Remark 1 check gathers besides the margin tally.
struct Remark1Acc {
  MarginTally tally{Strictness::strict};
  double min_log_ratio = std::numeric_limits<double>::infinity();  ///< smallest ln(T2/T1)
  nlohmann::json at_min = nlohmann::json::object();
  std::uint64_t printed_checks = 0, printed_violations = 0;
  double printed_max_rel_dev = 0;         ///< |stable - printed| / printed at 50 digits
  double printed_max_normalized_dev = 0;  ///< the same over its allowance (<= 1 required)
  nlohmann::json printed_witness = nullptr;
  void merge(const Remark1Acc& o);
};
/// T1 < T2 on n samples (strict). Every `printed_stride`-th sample of the tight stratum is also
/// evaluated from the printed (5), (8) at 50 digits (0: never).
Remark1Acc check_t1_lt_t2(const RunContext& ctx, std::string_view id, std::uint64_t n,
                          const RatioModel& model, std::uint64_t printed_stride = 64);

/// The claim result of a tally: holds if no violation, fails with the worst (50-digit
/// rechecked) point as witness otherwise.
ClaimResult result_from_tally(const MarginTally& t, std::string evidence);

}  // namespace ppfxt::numeric::settling
