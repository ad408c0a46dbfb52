// The claims of Lemma 4 ((14)-(15)), Section II.B, and their checkers; register_lemma4_claims
// adds them to the registry (ids lemma4.printed_valid, lemma4.tight_valid,
// lemma4.printed_vs_tight, lemma4.with_lemma2_3). Every checker samples ctx.claim's stream
// (numeric/claims/settling_checks.hpp).
#pragma once

#include "numeric/claims/settling_checks.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric::settling {

/// The tight Lemma 4 bound (I_ef with tau mu1 / tau mu2), the registered claims' default.
Formula tight_bound_lemma4();

/// lemma4.printed_vs_tight: printed (14) >= tight (fails otherwise, witness margin_mp50 < 0),
/// loose when strictly above somewhere, holds when equal everywhere.
ClaimResult check_printed_vs_tight(const RunContext& ctx,
                                   const Formula& tight = tight_bound_lemma4());
/// lemma4.with_lemma2_3: under p+q=2 / (a-1)p+q=a, tight == Lemma 2/3 and printed (14) ==
/// Lemma 2/3: holds if printed equals them, misprint if only tight does, fails if tight does
/// not either (witness: the worst tight deviation).
ClaimResult check_with_lemma23(const RunContext& ctx, const Formula& tight = tight_bound_lemma4());

/// Adds lemma4.printed_valid, lemma4.tight_valid, lemma4.printed_vs_tight and
/// lemma4.with_lemma2_3, in that order.
void register_lemma4_claims(Registry& r);

}  // namespace ppfxt::numeric::settling
