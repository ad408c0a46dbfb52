// Checkers of the settling-time claims of Section II.B (Lemma 1 (4)-(5), Remark 1 (8), Remark 2
// (9), Lemma 2 (10), Lemma 3 (11)-(13), Lemma 4 (14)-(15)); register_settling_claims
// (numeric/claims/all_claims.hpp) wires them into the registry with their default sample counts.
//
// Every checker takes the quantity under test as a parameter (a bound functor, a log-ratio
// model, a Formula / IaFormula defaulting to the lemmas/ template), so
// tests/numeric/claims/settling_test.cpp can hand each one a deliberately wrong formula and see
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
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/proof/form_agreement.hpp"
#include "numeric/engine/recheck.hpp"
#include "numeric/proof/remark1_margin.hpp"
#include "numeric/engine/sampler.hpp"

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

/// The Remark 1 sample: edges of 0 < p < 1 < q (q up to 1e6), tau, mu1/mu2 over 1e-12..1e12,
/// with a stratum placed where T2/T1 -> 1 (see numeric/proof/remark1_margin.hpp). `tight` is set when
/// the sample comes from that stratum.
Params sample_remark1(SampleStream& rng, bool* tight = nullptr);

/// Near-miss threshold of the Remark 1 margin 1 - T1/T2 in double: (5) and (8) in double are
/// good to a few 1e-14 relative over the sampled domain (measured against Arb in
/// ClaimsSettling.Remark1DoubleMarginErrorIsFarBelowTheNearMissThreshold), so a double margin
/// above 1e-9 has five decades of head-room and every smaller one is rechecked.
inline constexpr double kRemark1NearMissRel = 1e-9;
/// The Remark 1 recheck ladder, in Arb balls (rigorous, and Gamma in Arb is cheap): 192 bits
/// (57 digits) first, 704 bits (211 digits) where that ball still contains 0.
inline constexpr long kRemark1RecheckBits = 192;
inline constexpr long kRemark1RecheckBitsHigh = 704;

/// What the Remark 1 check gathers: the tally of the margin 1 - T1/(k T2) of the printed (5)
/// and (8) on every sample (near misses rechecked in Arb at 57, then 211 digits), and the points
/// even 211 digits could not decide.
struct Remark1Acc {
  MarginTally tally{Strictness::strict, kRemark1NearMissRel};
  std::uint64_t tight_samples = 0;  ///< samples drawn in the stratum where T2/T1 -> 1
  std::uint64_t unresolved = 0;     ///< near misses 211 digits could not decide (none expected)
  void merge(const Remark1Acc& o);
};
/// T1 < k T2 on n samples (strict), T1 of (5) and T2 of (8) as printed (lemmas/lemma1.hpp,
/// lemmas/remark1.hpp), k the exact decimal `t2_factor` ("1" is Remark 1; tests pass
/// "0.999999999" and "0.5" to see a false statement caught).
Remark1Acc check_t1_lt_t2(const RunContext& ctx, std::string_view id, std::uint64_t n,
                          const std::string& t2_factor = "1");

/// What the decomposition check gathers (numeric/proof/remark1_margin.hpp): each of the three parts of
/// ln(T2/T1) against 0 (term1 >= 0, term2 > 0, tau part >= 0; near misses at 50 digits) and the
/// identity term1 + term2 + tau part = ln T2 - ln T1 at 50 digits on every
/// kRemark1IdentityStride-th sample.
struct Remark1DecompositionAcc {
  MarginTally term1{Strictness::non_strict}, term2{Strictness::strict},
      tau_part{Strictness::non_strict};
  FormAgreement identity;
  void merge(const Remark1DecompositionAcc& o);
};
inline constexpr std::uint64_t kRemark1IdentityStride = 16;
/// The decomposition under test: the stable form of numeric/proof/remark1_margin.hpp by default.
struct Remark1Decomposition {
  std::function<Remark1LogRatio<double>(const Params&)> value;
  std::function<Remark1LogRatio<mp50>(const ParamsMp&)> value_mp;
};
Remark1Decomposition remark1_decomposition();
Remark1DecompositionAcc check_remark1_decomposition(const RunContext& ctx, std::string_view id,
                                                    std::uint64_t n, const Remark1Decomposition& d);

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
/// remark1.t1_lt_t2 (T1 < k T2 on the printed formulas) and remark1.log_ratio_decomposition.
ClaimResult check_remark1(const RunContext& ctx, const std::string& t2_factor = "1");
ClaimResult check_remark1_decomposition(const RunContext& ctx,
                                        const Remark1Decomposition& d = remark1_decomposition());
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
