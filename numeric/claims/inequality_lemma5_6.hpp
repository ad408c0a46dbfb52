// The claims of Lemma 5 ((16), lemma5.young) and Lemma 6 ((17), lemma6.power_sum_lower and
// lemma6.power_sum_upper), Section II.C: each run_* is the sampled campaign of ctx.claim, each
// check_* the claim. The options are test hooks (a wrong statement that must be caught).
// Throws std::invalid_argument for options outside their documented range.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "numeric/claims/inequality_campaign.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric::inequalities {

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

/// Adds lemma5.young, lemma6.power_sum_lower and lemma6.power_sum_upper, in that order.
void register_lemma5_6_claims(Registry& reg);

}  // namespace ppfxt::numeric::inequalities
