// Where every claim of the registry comes from. Each function adds the claims of one part of the
// paper; build_registry() (numeric/claims/all_claims.cpp) calls them in the paper's order.
// The identity claims proven with GiNaC come last (register_symbolic_claims,
// numeric/claims/identities.hpp).
#pragma once

#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

/// Lemma 1, Remarks 1-2, Lemmas 2-4: settling_lemma1.hpp, settling_lemma2_3.hpp,
/// settling_lemma4.hpp (numeric/claims/), in that order.
void register_settling_claims(Registry& r);
/// Lemmas 5-8: inequality_lemma5_6.hpp, inequality_lemma7.hpp, inequality_lemma8.hpp
/// (numeric/claims/), in that order.
void register_inequality_claims(Registry& r);
/// Theorem 1, Remark 3 / Fig. 2 and the settling bounds on the Section IV runs
/// (numeric/claims/closed_loop.cpp).
void register_closed_loop_claims(Registry& r);
/// Interval (Arb) certificates, verdict `certified` (numeric/claims/certified.cpp).
void register_certified_claims(Registry& r);

/// Every claim: in the paper's order settling (Lemma 1 - Lemma 4), inequalities (Lemmas 5-8),
/// the interval certificates, the closed loop, then the symbolic identities
/// (numeric/claims/all_claims.cpp). Throws
/// std::invalid_argument if two claims share an id (Registry::add).
Registry build_registry();

}  // namespace ppfxt::numeric
