// Checkers of the settling-time claims of Section II.B (Lemma 1 (4)-(5), Remark 1 (8), Remark 2
// (9), Lemma 2 (10), Lemma 3 (11)-(13), Lemma 4 (14)-(15)); register_settling_claims
// (numeric/claims.hpp) wires them into the registry with their default sample counts.
//
// Every checker takes the quantity under test as a parameter (a bound functor, a log-ratio
// model, a Formula / IaFormula defaulting to the lemmas/ template), so
// tests/numeric/claims_settling_test.cpp can hand each one a deliberately wrong formula and see
// it caught (failing verdict, witness showing the error).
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

/// A formula under test evaluated in double and at 50 digits (a residual level, a closed form, a
/// tight bound). The registered claims pass the lemmas/ templates; tests inject wrong ones.
struct Formula {
  std::function<double(const Params&)> value;
  std::function<mp50(const ParamsMp&)> value_mp;
};
/// I_a(x) of (13) in double and at 50 digits (a >= 2 integer).
struct IaFormula {
  std::function<double(int, double)> value;
  std::function<mp50(int, const mp50&)> value_mp;
};

/// The lemmas/ formulas the registered claims use: V_res of (4), T1 of (9) (the reflection
/// form), (10), I_a of (13), the tight Lemma 4 bound (I_ef with tau mu1 / tau mu2).
Formula residual_level_lemma1();
Formula reflection_form_remark2();
Formula bound_lemma2();
IaFormula ia_lemma3();
Formula tight_bound_lemma4();

// The checkers of the remaining claims. Each draws the claim's own sample stream (same id, same
// sample counts from ctx as the registered claim), so with the default formula it returns
// exactly the registered claim's result.

/// lemma1.residual_set: the drift dV/dt of the comparison ODE is < 0 at level(s) (1 + f) for
/// the offsets f >= 0 (strict, rechecked at 50 digits), and T_exact is finite. A level at or
/// below the comparison equilibrium fails with the most violated point as witness.
ClaimResult check_residual_set(const RunContext& ctx,
                               const Formula& level = residual_level_lemma1());
/// remark2.reflection: (9) == (5) to kReflectionMp50Tol at 50 digits; witness the worst point.
ClaimResult check_reflection(const RunContext& ctx,
                             const Formula& reflection = reflection_form_remark2());
/// lemma2.relation: bound < T1 of (5) (strict, rechecked at 50 digits) and bound == (11)-(12)
/// with a = 2. A bound reaching T1 fails with the most violated point (margin_mp50 < 0).
ClaimResult check_lemma2_relation(const RunContext& ctx, const Formula& lemma2 = bound_lemma2());
/// lemma3.ia_closed_form: I_a(x) - I_a(0) == the 50-digit quadrature of 1/(1+s^a) over [0, x].
ClaimResult check_ia_closed_form(const RunContext& ctx, const IaFormula& ia = ia_lemma3());
/// lemma3.full_integral: I_a(inf) - I_a(0) == pi/(a sin(pi/a)) at 50 digits, a = 2..64.
ClaimResult check_full_integral(const RunContext& ctx, const IaFormula& ia = ia_lemma3());
/// lemma4.printed_vs_tight: printed (14) >= tight (fails otherwise, witness margin_mp50 < 0),
/// loose when strictly above somewhere, holds when equal everywhere.
ClaimResult check_printed_vs_tight(const RunContext& ctx,
                                   const Formula& tight = tight_bound_lemma4());
/// lemma4.with_lemma2_3: under p+q=2 / (a-1)p+q=a, tight == Lemma 2/3 and printed (14) ==
/// Lemma 2/3: holds if printed equals them, misprint if only tight does, fails if tight does
/// not either (witness: the worst tight deviation).
ClaimResult check_with_lemma23(const RunContext& ctx, const Formula& tight = tight_bound_lemma4());

/// The claim result of a tally: holds if no violation, fails with the worst (50-digit
/// rechecked) point as witness otherwise.
ClaimResult result_from_tally(const MarginTally& t, std::string evidence);

}  // namespace ppfxt::numeric::settling
