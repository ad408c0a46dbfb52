// The claims of Lemma 2 ((10)) and Lemma 3 ((11)-(13)), Section II.B, and their checkers;
// register_lemma2_3_claims adds them to the registry (ids lemma2.valid_bound, lemma2.relation,
// lemma3.ia_closed_form, lemma3.full_integral, lemma3.valid_bound). Every checker samples
// ctx.claim's stream (numeric/claims/settling_checks.hpp).
#pragma once

#include "numeric/claims/settling_checks.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric::settling {

/// Scale of (10): Tbar pi/2 (the arctan terms cancel against pi/2).
double lemma2_scale(const Params& s);
/// Scale of (11)-(12): max(Tbar3, Tbar4) pi/(a sin(pi/a)) (I_a differences cancel against it).
double lemma3_scale(int a, const Params& s);

/// The lemmas/ formulas the registered claims use: (10), I_a of (13).
Formula bound_lemma2();
IaFormula ia_lemma3();

/// lemma2.relation: bound < T1 of (5) (strict, rechecked at 50 digits) and bound == (11)-(12)
/// with a = 2. A bound reaching T1 fails with the most violated point (margin_mp50 < 0).
ClaimResult check_lemma2_relation(const RunContext& ctx, const Formula& lemma2 = bound_lemma2());
/// lemma3.ia_closed_form: I_a(x) - I_a(0) == the 50-digit quadrature of 1/(1+s^a) over [0, x].
ClaimResult check_ia_closed_form(const RunContext& ctx, const IaFormula& ia = ia_lemma3());
/// lemma3.full_integral: I_a(inf) - I_a(0) == pi/(a sin(pi/a)) at 50 digits, a = 2..64.
ClaimResult check_full_integral(const RunContext& ctx, const IaFormula& ia = ia_lemma3());

/// Adds lemma2.valid_bound, lemma2.relation, lemma3.ia_closed_form, lemma3.full_integral and
/// lemma3.valid_bound, in that order.
void register_lemma2_3_claims(Registry& r);

}  // namespace ppfxt::numeric::settling
