// GiNaC derivation of the barrier-transformed error z1 and its partial derivatives
// eta1 = dz1/de1, eta2 = dz1/dt (equation (31)) for every UBF (29), (30), ppc and PF (21)-(28).
//
// One source of truth: the performance functions and barrier functions are the templates of
// lemmas/performance_function.hpp and lemmas/barrier_function.hpp instantiated with GiNaC::ex.
// The code generator evaluates them in two layers that compose to (31):
//   PF layer   K_l, K_u and their time derivatives, written in an overflow-free exp(-x) form
//              (pf_stable) that GiNaC proves equal to the template (pf_stable_matches_template);
//   UBF layer  z1(e1, s_l, s_u) of the template on the positive distances s_l = e1 - K_l,
//              s_u = K_u - e1, with eta1 = dz1/de1 + dz1/ds_l - dz1/ds_u and
//              eta2 = -dz1/ds_l dK_l/dt + dz1/ds_u dK_u/dt (chain rule).
// The full composition (full_eta) is the reference the accuracy tests evaluate at 60 digits.
// Throws std::invalid_argument on an unknown variant.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "lemmas/barrier_function.hpp"
#include "lemmas/parameter_list.hpp"
#include "lemmas/performance_function.hpp"

namespace ppfxt::symbolic {

/// expm1(x) = exp(x) - 1 as a GiNaC function (derivative exp(x)), printed as C99 expm1.
DECLARE_FUNCTION_1P(expm1_fn)

#define PPFXT_SYMBOL(name, ...) GiNaC::realsymbol name{#name};

/// The symbols of the derivation. Names are the C identifiers the printer maps to parameters;
/// one per parameter of lemmas/parameter_list.hpp (lemmas::pf_members<Symbols>() lists them).
/// Declared, hence created, in a fixed order: t, tau, e1, the PF and UBF parameters in list
/// order, then the intermediates.
struct Symbols {
  GiNaC::realsymbol t{"t"}, tau{"tau"}, e1{"e1"};
  PPFXT_PF_PARAMETERS(PPFXT_SYMBOL)
  PPFXT_UBF_PARAMETERS(PPFXT_SYMBOL)
  GiNaC::realsymbol sl{"sl"}, su{"su"}, Kl{"Kl"}, Ku{"Ku"}, dKl{"dKl"}, dKu{"dKu"};
  lemmas::PfParams<GiNaC::ex> pf_params() const;
  lemmas::UbfParams<GiNaC::ex> ubf_params() const;
};

#undef PPFXT_SYMBOL

/// The process-wide symbols (created once, in a fixed order).
const Symbols& syms();

/// K(t) on [0, Ts) straight from lemmas::pf_pre<GiNaC::ex> (symbol t).
GiNaC::ex pf_template(lemmas::PfVariant v, lemmas::PfSide side, bool as_printed);

/// K(t) in the overflow-free form used by the generated code, in the symbols t and
/// tau = Ts - t (both > 0 on the branch t < Ts): every exponential has a non-positive argument,
/// sech/csch/coth are written with exp(-x) and expm1, x = a t / tau.
GiNaC::ex pf_stable(lemmas::PfVariant v, lemmas::PfSide side, bool as_printed);

/// dK/dt of pf_stable: pf_time_derivative of it.
GiNaC::ex pf_stable_dt(lemmas::PfVariant v, lemmas::PfSide side, bool as_printed);

/// dK/dt on the branch t < Ts of a funnel side K written in t and tau = Ts - t (the built-in
/// pf_stable and a model file's K_l, K_u alike, so both print the same operations). When t and
/// tau enter K only through one ratio x = c t / tau (c free of t and tau; each occurrence a
/// rational multiple of x), the chain rule dK/dt = dK/dx * c Ts / tau^2: one term, no
/// cancellation between the partial derivatives in t and tau; where K has expm1(w), dK/dx is
/// reduced with exp(w) = expm1(w) + 1 (csch, coth: no exp(w) to compute, no cancelling terms).
/// Otherwise dK/dt = partial_t K - partial_tau K. `Ts` is the settling time's symbol.
GiNaC::ex pf_time_derivative(const GiNaC::ex& K, const GiNaC::symbol& t, const GiNaC::symbol& tau,
                             const GiNaC::ex& Ts);

/// Residual pf_stable - pf_template (derivative: pf_stable_dt - d/dt pf_template) after
/// substituting tau = Ts - t, a = x (Ts - t)/t and writing every exponential as a monomial in
/// exp(x), exp(b); normal() of it is zero exactly when GiNaC proves the two forms equal.
GiNaC::ex pf_stable_residual(lemmas::PfVariant v, lemmas::PfSide side, bool as_printed,
                             bool derivative = false);

/// The same reduction for any two expressions in t, tau and the parameters of the PF `v`/`side`.
GiNaC::ex pf_identity_residual(const GiNaC::ex& lhs, const GiNaC::ex& rhs, lemmas::PfVariant v,
                               lemmas::PfSide side, bool as_printed);

/// z1, eta1, eta2 of the UBF layer in e1, sl, su, dKl, dKu, c1, c2, m, n.
struct UbfLayer {
  GiNaC::ex z1, eta1, eta2;
};
UbfLayer ubf_layer(lemmas::UbfVariant v);

/// The coefficients l, u of eta2 = l dK_l/dt + u dK_u/dt (eta2 of (31) is linear in them:
/// l = -dz1/ds_l, u = dz1/ds_u), for the kernels' slow path; in the symbols dKl, dKu of syms().
/// Throws std::logic_error if eta2 is not of that form.
struct DkCoefficients {
  GiNaC::ex l, u;
};
DkCoefficients dk_coefficients(const GiNaC::ex& eta2);

/// z1, eta1 = dz1/de1, eta2 = dz1/dt of the full composition (template PF inside template UBF),
/// in t, e1 and the parameters, on t < Ts.
struct FullEta {
  GiNaC::ex z1, eta1, eta2, Kl, Ku, dKl, dKu;
};
FullEta full_eta(lemmas::UbfVariant u, lemmas::PfVariant v, bool as_printed);

/// Replaces every exp(sum_i c_i atoms_i + r) with integer c_i by prod bases_i^c_i exp(r), and
/// cosh, sinh, expm1 by their exponential forms first.
GiNaC::ex exp_to_monomials(const GiNaC::ex& e, const std::vector<GiNaC::ex>& atoms,
                           const std::vector<GiNaC::ex>& bases);

/// Exact rational equal to the double x (x finite).
GiNaC::numeric exact(double x);

/// Every PF variant and every UBF variant, in the fixed order of the generated code.
const std::vector<lemmas::PfVariant>& all_pf_variants();
const std::vector<lemmas::UbfVariant>& all_ubf_variants();

}  // namespace ppfxt::symbolic
