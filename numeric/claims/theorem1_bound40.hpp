// The proof of Theorem 1, step 3, from (39) to (40) ("theorem1.bound40.from_39", registered with
// the (39) claims in numeric/claims/theorem1_proof.cpp): the corrected (39) with Lemma 6 gives
// dV/dt <= -mu1 V^((1+p)/2) - mu2 V^((1+q)/2) + mu3. Checked as B1 + B3_p >= mu1 V^h and
// B2 + B3_q >= mu2 V^h' (the |Omega_hat - dbar1|^(1+p), ^(1+q) terms of the third bracket going
// to the first and second) at gain sets and states drawn as for (39) (theorem1::draw_law_case,
// draw_state; also balanced gains and equal chi_j, where the power-mean step is tight), each
// margin rechecked in mp50 where double cannot decide its sign. mu2 takes, for h' = (1+q)/2 > 1,
// the constant 5^(1-h') (lemmas::power_mean_constant) of sum chi^h' >= 5^(1-h') (sum chi)^h',
// which is (17) with h = 2/(1+q) <= 1 applied to chi_k^h' (symbolic claim
// theorem1.bound40.lemma6_substitution); with the constant 1 (the left side of (17) used with
// h' > 1) the check fails. The evidence also counts the sampled gain sets for which the printed
// (39) gives mu1 or mu2 <= 0, and those of them where that is not the gain condition of
// theorem1.gain_condition.
#pragma once

#include <cstdint>

#include "numeric/claims/theorem1_proof.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric::theorem1 {

/// (40) from the corrected (39): B1 + B3_p >= mu1 V^h and B2 + B3_q >= mu2 V^h' at sampled
/// states and gains; `power_mean_constant` is the constant for h' > 1 (pass 1 to see the left side
/// of (17) used with h' > 1 fail).
ClaimResult check_40_from_39(const RunContext& ctx, std::uint64_t samples,
                             double (*power_mean_constant)(double) = nullptr);

}  // namespace ppfxt::numeric::theorem1
