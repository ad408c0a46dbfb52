// The symbolic identity claims of the paper, proven (or refuted) with GiNaC:
//   (34)        phi2 = phi1 phi1' (both signs of sigma_f)
//   (23)-(28)   c_1 = sech b, c_2 = csch b, c_3 = coth b - 1
//   (21)-(28)   every PF starts at e1(0) - Delta / e1(0) + Delta_bar, reaches -e_inf / ebar_inf at
//               Ts, and its derivatives up to order kContinuityOrder tend to 0 as t -> Ts-
//               (so K is C^k at Ts); as printed, (28) does not start at e1(0) + Delta_bar
//   (30)        UBF (30) = e1 + (29)/2
//   (13)        d/dx I_a(x) = 1/(1 + x^a), a = 2..16
//   Lemma 3     with a = 2 equals Lemma 2
//   (31)        eta1 > 0 inside the funnel for (29), (30), ppc (a sum of positive terms)
//   (36)        the undefined z2: the reading z2 := z1 makes the cross terms of dV/dt cancel
//   generated   the exp(-x) PF form of the generated code equals the template
// Verdicts come from the computation: certified when the residual is zero, fails/misprint with
// the residual expression otherwise. Header-only registry interface (numeric/claim.hpp); the
// checks are in symbolic/claims.cpp (links GiNaC, not ppfxt_numeric).
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "lemmas/performance_function.hpp"
#include "numeric/claim.hpp"

namespace ppfxt::symbolic {

/// Highest derivative order whose limit at Ts^- is proven to vanish (the stated order).
inline constexpr int kContinuityOrder = 4;

/// Registers every symbolic claim (ids "sym.*", "pf.*", "ubf.*", "lemma3.*", "control.*").
void register_symbolic_claims(ppfxt::numeric::Registry& registry);

/// The cross terms of dV/dt (38) along (32)-(37) that (39) needs to vanish, with z2 replaced by
/// `reading` (an expression in the symbols returned by control_symbols()).
GiNaC::ex control_cross_terms(const GiNaC::ex& reading);

struct ControlSymbols {
  GiNaC::realsymbol w1{"w1"}, w2{"w2"}, zeta1{"zeta1"}, zeta2{"zeta2"}, eta1{"eta1"}, eta2{"eta2"},
      z2{"z2"};
};
const ControlSymbols& control_symbols();

/// dV/dt of (38) along (32)-(37), z2 kept as a symbol; eps_f = x_{1,f} - alpha_1.
GiNaC::ex control_vdot();

/// Residual of "derivatives of K up to `order` vanish as t -> Ts-": for each order k the
/// k-th derivative written as Y P(X, Y) / Q(X, Y), Y = exp(-X) -> 0, X -> inf; returns the
/// first order whose numerator does not vanish at Y = 0 or whose denominator does, or -1.
int pf_continuity_failure(lemmas::PfVariant v, lemmas::PfSide side, bool as_printed, int order,
                          std::string* evidence);

/// I_a'(x) - 1/(1 + x^a), after normal() when GiNaC wrote every cos((2k-1)pi/a) in radicals
/// (`exact_attempted` tells which); zero when proven.
GiNaC::ex lemma3_derivative_residual(int a, bool* exact_attempted = nullptr);

/// eta1 of a UBF layer expression z1(e1, sl, su) expanded into terms; returns the terms that
/// GiNaC cannot show positive for sl, su, c1, c2, m, n > 0 (empty when eta1 > 0 is proven).
std::vector<GiNaC::ex> eta1_nonpositive_terms(const GiNaC::ex& z1);

}  // namespace ppfxt::symbolic
