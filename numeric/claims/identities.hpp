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
//   Lemma 7, 8  the cancellation-free forms the numeric claims sample and certify equal the
//               printed (18), (19), (20) (numeric/claims/identities_stable_form.cpp)
// Verdicts come from the computation: certified when every residual is zero on its own (never a
// sum of residuals, which two wrong halves could cancel); fails/misprint only with a witness, a
// point of the claim's domain where Arb balls of the difference exclude 0; a nonzero GiNaC
// residual without one is undecided (normal() does not decide identities with symbolic
// exponents or radicals). Each check takes the formula under test as a parameter, defaulting to
// the lemmas/ template or the derivation, so tests/numeric/claims/identities_test.cpp can hand it a
// deliberately wrong one and see it fail. Header-only registry interface
// (numeric/engine/claim.hpp); the checks are in numeric/claims/identities.cpp and
// numeric/claims/identities_control.cpp (link GiNaC, not ppfxt_numeric).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"
#include "lemmas/settling_params.hpp"
#include "numeric/claims/theorem1_statement.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/proof/ball.hpp"
#include "symbolic/derivation.hpp"

namespace ppfxt::symbolic {

/// Highest derivative order whose limit at Ts^- is proven to vanish (the stated order).
inline constexpr int kContinuityOrder = 4;

/// Registers every symbolic claim (ids "sym.*", "pf.*", "ubf.*", "lemma3.*", "control.*",
/// "lemma7.*", "lemma8.*").
void register_symbolic_claims(ppfxt::numeric::Registry& registry);

/// A named residual; a claim is certified when every one of its residuals is zero.
struct NamedResidual {
  std::string name;
  GiNaC::ex residual;
  /// The identity's two sides' difference in the claim's own symbols (before any substitution
  /// of exp(b) by a monomial symbol), evaluated at `points` for a witness; none: `residual`.
  std::optional<GiNaC::ex> difference = std::nullopt;
  /// Points of the claim's domain: each maps every symbol of the difference to an exact
  /// constant. Empty: independent_points(difference), valid when its symbols are independent
  /// and every positive value is in the domain.
  std::vector<GiNaC::exmap> points = {};
};

/// kWitnessPoints points, each giving every symbol of `e` (and of `also`) a distinct positive
/// rational, in name order (the same points in every run).
std::vector<GiNaC::exmap> independent_points(const GiNaC::ex& e,
                                             const std::vector<GiNaC::ex>& also = {});
inline constexpr int kWitnessPoints = 4;

/// An Arb enclosure of a constant expression (rationals, Pi, +, *, powers, exp, log, sin, cos,
/// atan, sinh, cosh, tanh, abs); nullopt when a node has none at these values (a symbol left,
/// another function, a non-integer power of a base not certainly positive, log of a ball not
/// certainly positive, a floating-point number).
std::optional<ppfxt::Ball> enclose(const GiNaC::ex& e);

/// A nonzero residual's counterexample: the first point of `r` whose ball of the difference is
/// finite and excludes 0, as {"point": {symbol: value}, "value": "[mid +/- rad]"}; null when no
/// point gives one (GiNaC's normal() is incomplete for symbolic exponents and radicals, so a
/// nonzero residual alone proves nothing).
nlohmann::json residual_witness(const NamedResidual& r);

/// certified if each residual is zero on its own; `fails` when a nonzero one has a witness
/// (residual_witness; witness {"residuals", "points"}); else `undecided` (nonzero residuals,
/// none shown nonzero at a point).
ppfxt::numeric::ClaimResult from_residuals(const std::vector<NamedResidual>& residuals,
                                           const std::string& what);

/// (34): phi2 = phi1 phi1' for both signs of sigma_f, with phi2's coefficients as printed:
/// phi2 = c_sgn sgn(s) + c_lin mu_f s + c_sq mu_f^2 sig(s)^2 (1/2, 2, 3/2).
struct Phi2Coefficients {
  GiNaC::numeric c_sgn{1, 2}, c_lin{2}, c_sq{3, 2};
};
ppfxt::numeric::ClaimResult check_phi2(const Phi2Coefficients& c = {});

/// (23)-(28): c_1 = sech b, c_2 = csch b, c_3 = coth b - 1 for the constants `c(v, b)`.
using PfConstantFn = std::function<GiNaC::ex(lemmas::PfVariant, const GiNaC::ex& b)>;
PfConstantFn printed_pf_constants();
ppfxt::numeric::ClaimResult check_pf_constants(const PfConstantFn& c = printed_pf_constants());

/// The PF forms under test: the template K(t) (lemmas::pf_pre) and the overflow-free form of
/// the generated code with its t-derivative (symbolic/derivation.hpp by default).
struct PfForms {
  std::function<GiNaC::ex(lemmas::PfVariant, lemmas::PfSide, bool)> tmpl, stable, stable_dt;
};
PfForms derivation_pf_forms();
/// (21)-(28): K(0) = e1(0) -/+ Delta, K -> K_inf at Ts with derivatives up to kContinuityOrder
/// continuous; the coth upper side is also checked as printed ((28): misprint).
ppfxt::numeric::ClaimResult check_pf_boundary(lemmas::PfVariant v, lemmas::PfSide side,
                                              const PfForms& f = derivation_pf_forms());
/// The exp(-x) form of the generated code equals the template: 16 identities (K and dK/dt).
ppfxt::numeric::ClaimResult check_pf_generated_form(const PfForms& f = derivation_pf_forms());

/// (31): the generated two-layer eta1, eta2 equal the direct derivatives of z1(t, e1).
using UbfLayerFn = std::function<UbfLayer(lemmas::UbfVariant)>;
ppfxt::numeric::ClaimResult check_eta_chain_rule(const UbfLayerFn& layer = ubf_layer);

/// (30) = e1 + (29)/2: for the printed fractions, for the templates `z1` (lemmas::ubf_z1 by
/// default) and for template (29) against printed (29).
using UbfZ1Fn = std::function<GiNaC::ex(lemmas::UbfVariant, const GiNaC::ex& e1,
                                        const GiNaC::ex& sl, const GiNaC::ex& su)>;
UbfZ1Fn template_ubf_z1();
ppfxt::numeric::ClaimResult check_ubf30_of_ubf29(const UbfZ1Fn& z1 = template_ubf_z1());

/// (13): d/dx I_a(x) = 1/(1 + x^a) for a = 2..a_max, I_a from `ia` (lemmas::lemma3_Ia).
using IaFn = std::function<GiNaC::ex(int a, const GiNaC::ex& x)>;
IaFn template_lemma3_ia();
ppfxt::numeric::ClaimResult check_lemma3_derivative(const IaFn& ia = template_lemma3_ia(),
                                                    int a_max = 16);

/// Lemma 3 with a = 2 equals Lemma 2, split by split: T3 - split (6), T4 - split (7).
using SettlingSplitFn = std::function<GiNaC::ex(const lemmas::SettlingParams<GiNaC::ex>&)>;
struct Lemma3A2Forms {
  SettlingSplitFn t3, t4;
};
Lemma3A2Forms template_lemma3_a2();
ppfxt::numeric::ClaimResult check_lemma3_a2_is_lemma2(
    const Lemma3A2Forms& f = template_lemma3_a2());

/// (31): eta1 > 0 inside the funnel for the UBF layer z1(e1, sl, su): certified when every term
/// is positive; fails at a point (s_l, s_u, c1, c2, m, n > 0) where the ball of eta1 is
/// certainly <= 0; else undecided.
ppfxt::numeric::ClaimResult check_eta1_positive(const GiNaC::ex& z1);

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

/// (36): which readings of z2 make the eta1 cross terms of `vdot` vanish, and whether `text`
/// (default: the paper's excerpt) defines z2: unstated when z2 is used there and no use defines
/// it, naming every cancelling reading; undecided when none of the readings tried cancels
/// (another reading may), when the text defines z2 (ppfxt does not parse the definition) or
/// when z2 does not occur in it.
ppfxt::numeric::ClaimResult check_z2_reading(
    const GiNaC::ex& vdot = control_vdot(),
    const std::vector<ppfxt::numeric::PaperChunk>& text = ppfxt::numeric::theorem1_excerpt());

/// Lemma 7 (18) and Lemma 8 (19), (20): the cancellation-free forms of lemmas/lemma7.hpp and
/// lemmas/lemma8.hpp equal the printed expressions (numeric/claims/identities_stable_form.cpp).
using GapFn2 = std::function<GiNaC::ex(const GiNaC::ex& v, const GiNaC::ex& dv)>;
using GapFn3 =
    std::function<GiNaC::ex(const GiNaC::ex& w, const GiNaC::ex& delta, const GiNaC::ex& eps)>;
ppfxt::numeric::ClaimResult check_lemma7_stable_form(const GapFn3& stable, const GapFn3& printed);
ppfxt::numeric::ClaimResult check_lemma8_sqrt_stable_form(const GapFn2& stable,
                                                          const GapFn2& printed);
ppfxt::numeric::ClaimResult check_lemma8_atan_stable_form(const GapFn2& stable,
                                                          const GapFn2& printed);
void register_stable_form_claims(ppfxt::numeric::Registry& registry);

/// Remark 1 on its whole domain (numeric/claims/identities_remark1.cpp): T1 < T2 proven in three
/// machine-checked steps, with T2 from `t2` (lemmas::settling_time_classical).
SettlingSplitFn template_remark1_t2();
ppfxt::numeric::ClaimResult check_remark1_proof(const SettlingSplitFn& t2 = template_remark1_t2());
void register_remark1_claims(ppfxt::numeric::Registry& registry);

/// Residual of "derivatives of K up to `order` vanish as t -> Ts-": for each order k the
/// k-th derivative written as Y P(X, Y) / Q(X, Y), Y = exp(-X) -> 0, X -> inf; returns the
/// first order whose numerator does not vanish at Y = 0 or whose denominator does, or -1.
int pf_continuity_failure(lemmas::PfVariant v, lemmas::PfSide side, bool as_printed, int order,
                          std::string* evidence);
/// The same for a given stable-form expression `k_stable` of the PF v/side (in t and tau).
int pf_continuity_failure_of(const GiNaC::ex& k_stable, lemmas::PfVariant v, lemmas::PfSide side,
                             bool as_printed, int order, std::string* evidence);

/// I_a'(x) - 1/(1 + x^a), after normal() when GiNaC wrote every cos((2k-1)pi/a) in radicals
/// (`exact_attempted` tells which); zero when proven.
GiNaC::ex lemma3_derivative_residual(int a, bool* exact_attempted = nullptr);
/// The same for the I_a under test.
GiNaC::ex lemma3_derivative_residual_of(const IaFn& ia, int a, bool* exact_attempted = nullptr);

/// eta1 of a UBF layer expression z1(e1, sl, su) expanded into terms; returns the terms that
/// GiNaC cannot show positive for sl, su, c1, c2, m, n > 0 (empty when eta1 > 0 is proven).
std::vector<GiNaC::ex> eta1_nonpositive_terms(const GiNaC::ex& z1);

}  // namespace ppfxt::symbolic
