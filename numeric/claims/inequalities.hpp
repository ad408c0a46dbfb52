// The checkers of Lemmas 5-8 (Section II.C, equations (16)-(20)), registered as claims by
// register_inequality_claims (numeric/claims/all_claims.hpp), and the 50-digit analyses behind their `tight`
// fields. Every formula comes from lemmas/lemma5.hpp .. lemma8.hpp.
//
// A sampled part is a Campaign: one MarginTally per side of the inequality, a pure function of
// (seed, claim id, sample index), so campaigns of shards merge to the single-run campaign. The
// options structs exist so that the tests can run each checker on a deliberately wrong statement
// (swapped weights, h > 1, a scaled bound, a smaller constant) and see it caught.
//
// Claims (ids): lemma5.young (16), lemma6.power_sum_lower and lemma6.power_sum_upper (17),
// lemma7.bound (18), lemma8.sqrt_bound (19), lemma8.atan_bound (20).
// Throws std::invalid_argument for options outside their documented range.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "lemmas/scalar.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/proof/form_agreement.hpp"
#include "numeric/engine/recheck.hpp"

namespace ppfxt::numeric::inequalities {

/// One side of an inequality with its tally, plus the count of points whose double evaluation
/// said "violated" (before the recheck: false alarms = double_violations - tally.violations()).
struct Side {
  std::string name;  ///< "lower" (0 <= ...) or "upper" (... < bound)
  Strictness strictness = Strictness::non_strict;
  MarginTally tally;
  std::uint64_t double_violations = 0;
  /// Near misses whose sign even 200 digits could not resolve (taken as equality, 0).
  std::uint64_t unresolved = 0;
};

struct Campaign {
  std::vector<Side> sides;
  /// The cancellation-free forms a campaign samples, checked against the printed ones at 50
  /// digits on every kFormCheckStride-th sample (Lemmas 7 and 8; empty for the others).
  FormAgreement forms;
  /// Merges another campaign of the same claim (threads, shards); sides match by position.
  void merge(const Campaign& o);
};

/// Every this many samples of Lemma 7 and 8 the stable form is compared with the printed one at
/// 50 digits (the cost of two 50-digit evaluations against one double evaluation).
inline constexpr std::uint64_t kFormCheckStride = 8;

// ---- Lemma 5 (16) ------------------------------------------------------------------------------
struct YoungOptions {
  /// Test hook: put the weight g2/g on |psi1|^g and g1/g on |psi2|^g (a wrong inequality).
  bool swap_weights = false;
};
inline constexpr std::uint64_t kYoungDefaultSamples = 200000;
Campaign run_lemma5_young(const RunContext& ctx, const YoungOptions& opt = {});
ClaimResult check_lemma5_young(const RunContext& ctx, const YoungOptions& opt = {});

// ---- Lemma 6 (17) ------------------------------------------------------------------------------
struct PowerSumOptions {
  /// h is drawn in (0, h_max]; the lemma needs h_max <= 1. Test hook: h_max > 1. Range (0, 4].
  double h_max = 1.0;
};
inline constexpr std::uint64_t kPowerSumDefaultSamples = 10000;
inline constexpr int kPowerSumMaxEntries = 64;  ///< s from 1 to 64 (the brief's range)
Campaign run_lemma6_power_sum(const RunContext& ctx, bool upper, const PowerSumOptions& opt = {});
ClaimResult check_lemma6_lower(const RunContext& ctx, const PowerSumOptions& opt = {});
ClaimResult check_lemma6_upper(const RunContext& ctx, const PowerSumOptions& opt = {});

// ---- Lemma 7 (18) ------------------------------------------------------------------------------
/// A cancellation-free form at 50 digits, as the stable-vs-printed check evaluates it.
using StableForm3 = std::function<mp50(const mp50&, const mp50&, const mp50&)>;
using StableForm2 = std::function<mp50(const mp50&, const mp50&)>;

struct Lemma7Options {
  /// Test hook: the printed bound multiplied by this factor. Range (0, inf).
  double bound_factor = 1.0;
  /// Test hook: the form compared with the printed (18) (lemmas::lemma7_gap; a wrong one must
  /// fail the claim).
  StableForm3 stable_form = [](const mp50& w, const mp50& d, const mp50& e) {
    return lemmas::lemma7_gap(w, d, e);
  };
};
inline constexpr std::uint64_t kLemma7DefaultSamples = 200000;
Campaign run_lemma7(const RunContext& ctx, const Lemma7Options& opt = {});
ClaimResult check_lemma7(const RunContext& ctx, const Lemma7Options& opt = {});

/// C(rho) = sup_w gap(w; delta = 1, eps = rho) / (eps delta / sqrt(eps^2 + delta^2)), at 50
/// digits, with its maximiser w (for delta = 1). rho > 0.
struct Lemma7Tight {
  mp50 rho, C, argmax;
};
Lemma7Tight lemma7_tight_constant(const mp50& rho);
/// lim C(rho) as rho -> 0 (and, by the symmetry eps <-> delta, as rho -> inf): phi^(-5/2),
/// phi = (1 + sqrt 5)/2, attained at w = eps phi^(-1/2) in the limit (derivation in the .cpp).
/// Measured (not derived): phi^(-5/2) - C(rho) = (phi^(-7/2)/2) rho^2 + o(rho^2).
mp50 lemma7_tight_limit();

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

}  // namespace ppfxt::numeric::inequalities
