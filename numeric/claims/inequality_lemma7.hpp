// The claim of Lemma 7 ((18), lemma7.bound), Section II.C: the sampled campaign of ctx.claim and
// the 50-digit analysis of the tight constant behind its `tight` field. The options are test
// hooks. Throws std::invalid_argument for options outside their documented range.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "lemmas/lemma7.hpp"
#include "numeric/claims/inequality_campaign.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric::inequalities {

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

/// Adds lemma7.bound.
void register_lemma7_claims(Registry& reg);

}  // namespace ppfxt::numeric::inequalities
