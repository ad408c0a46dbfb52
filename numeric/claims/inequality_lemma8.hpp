// The claims of Lemma 8 ((19) lemma8.sqrt_bound, (20) lemma8.atan_bound), Section II.C: the
// sampled campaigns of ctx.claim and the 50-digit analyses of their constants (the supremum
// 0.2575979... of (19), how the supremum of (20) is approached). The options are test hooks.
// Throws std::invalid_argument for options outside their documented range.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "lemmas/lemma8.hpp"
#include "numeric/claims/inequality_campaign.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric::inequalities {

// ---- Lemma 8 (19) ------------------------------------------------------------------------------
struct Lemma8SqrtOptions {
  /// The constant of (19) as num/den (printed: 2576/10000). Test hook: 2575/10000.
  int constant_num = lemmas::kLemma8PrintedConstantNum;
  int constant_den = lemmas::kLemma8PrintedConstantDen;
  /// Test hook: the form compared with the printed (19) (lemmas::lemma8_sqrt_gap).
  StableForm2 stable_form = [](const mp50& v, const mp50& dv) {
    return lemmas::lemma8_sqrt_gap(v, dv);
  };
};
inline constexpr std::uint64_t kLemma8SqrtDefaultSamples = 200000;
Campaign run_lemma8_sqrt(const RunContext& ctx, const Lemma8SqrtOptions& opt = {});
ClaimResult check_lemma8_sqrt(const RunContext& ctx, const Lemma8SqrtOptions& opt = {});

/// sup over v of the (19) gap for delta_v = 1, and its maximiser v > 0, at 50 digits.
struct Lemma8Sup {
  mp50 sup, argmax;
};
Lemma8Sup lemma8_sqrt_sup();

/// The verdict rule of (19), written down: with S = sup and c = num/den the printed constant,
///   fails  if a sampled counterexample was confirmed or S >= c;
///   holds  if c - S < 1/den (c is S rounded up at the printed digits);
///   loose  otherwise (c exceeds S by at least one unit of its last printed digit).
Verdict lemma8_sqrt_verdict(const mp50& sup, int num, int den, bool counterexample);

// ---- Lemma 8 (20) ------------------------------------------------------------------------------
struct Lemma8AtanOptions {
  /// Test hook: the printed bound (2/pi) dv multiplied by this factor. Range (0, inf).
  double bound_factor = 1.0;
};
inline constexpr std::uint64_t kLemma8AtanDefaultSamples = 200000;
Campaign run_lemma8_atan(const RunContext& ctx, const Lemma8AtanOptions& opt = {});
ClaimResult check_lemma8_atan(const RunContext& ctx, const Lemma8AtanOptions& opt = {});
/// How sup h = (2/pi) delta_v is approached (monotonicity, asymptotic gap, precision needed for
/// the printed form), as the JSON that goes into the claim's `tight` field.
nlohmann::json lemma8_atan_approach();

/// Adds lemma8.sqrt_bound and lemma8.atan_bound, in that order.
void register_lemma8_claims(Registry& reg);

}  // namespace ppfxt::numeric::inequalities
