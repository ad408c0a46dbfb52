// The proof of Theorem 1, step 1: dV/dt of (38) along the plant (1) and the law (32)-(37), built
// with GiNaC from the templates of lemmas/control_law.hpp (closed_loop_rates), with the
// differentiator error eps_f = x_{1,f} - alpha1 of (33) and the rate dx_{1,f}/dt that (36) uses
// kept as symbols, and z2 of (36) replaced by a reading (z1 = w1 + zeta1 by default). The
// cancellations the proof relies on before (39), each a claim (ids "theorem1.vdot.*"):
//   zeta_cross  (35)  the eta1 zeta1 zeta2 terms of zeta1 dzeta1/dt + zeta2 dzeta2/dt cancel; the
//                     only eta1 term left there is eta1 zeta1 eps_f
//   w_cross     (36)  the eta1 w1 w2 terms of w1 dw1/dt + w2 dw2/dt cancel (z2 = z1), for any eps_f
//   eps_f       (33)  eps_f enters dV/dt only as eta1 zeta1 eps_f (0 for t > t1), and dV/dt does
//   not
//                     depend on dx_{1,f}/dt, x1, dx1d/dt, eta2 or the model constants
//   remainder   (39)  for t > t1, dV/dt equals the sum (39) bounds term by term
//   (theorem1_remainder)
//   q_equality  (39)  where zeta_i = w_i, the corrected B2 is exactly minus the |x|^(1+q) terms
//                     of that sum (the equality case of Young's inequality, Lemma 5, whose mu3
//                     is 0) and the printed B2 leaves |zeta1|^(1+q)/2: the margins of
//                     theorem1.bound39.q_bracket are known in closed form there (0 identically
//                     for the corrected form, which no finite precision can decide;
//                     numeric/claims/theorem1_proof.cpp takes such samples from this claim)
//   lemma6_substitution  (40)  the power-mean step for the exponent h' = (1+q)/2 > 1 follows
//                     from Lemma 6 (17), stated for 0 < h <= 1: (17) with h = 2/(1+q) applied to
//                     y_k = chi_k^h' gives sum chi_k^h' >= s^(1-h') (sum chi_k)^h', the constant
//                     lemmas::power_mean_constant (s = 5 terms of V); each step's algebra is a
//                     GiNaC residual
// Each check takes the dV/dt (or constant) under test, so
// tests/numeric/claims/identities_theorem1_test.cpp can hand it a wrong one (the z2 := w1 reading,
// a wrong coefficient) and see it fail.
#pragma once

#include <functional>

#include <ginac/ginac.h>

#include "lemmas/theorem1_bound.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::symbolic {

/// The symbols of the symbolic dV/dt of Theorem 1 (one set per process).
struct Theorem1Symbols {
  GiNaC::realsymbol w1{"w1"}, w2{"w2"}, zeta1{"zeta1"}, zeta2{"zeta2"}, omega_hat{"Omega_hat"},
      eta1{"eta1"}, eta2{"eta2"}, eps_f{"eps_f"}, x1f_dot{"x1f_dot"}, x1d_dot{"x1d_dot"}, x1{"x1"},
      d1{"d1"}, dbar1{"dbar1"};
  GiNaC::realsymbol k11{"k11"}, k12{"k12"}, k21{"k21"}, k22{"k22"}, p{"p"}, q{"q"},
      delta1{"delta1"}, epsilon1{"epsilon1"}, delta2{"delta2"}, epsilon2{"epsilon2"},
      lambda1{"lambda1"}, lambda2{"lambda2"}, lambda3{"lambda3"}, J_alpha{"J_alpha"}, L_a{"L_a"},
      m_e{"m_e"}, g{"g"};
};
const Theorem1Symbols& theorem1_symbols();

/// dV/dt of (38) in its three parts: w1 dw1/dt + w2 dw2/dt, zeta1 dzeta1/dt + zeta2 dzeta2/dt and
/// (Omega_hat - dbar1) dOmega_hat/dt / lambda1 (expanded; eps_f kept).
struct Theorem1Vdot {
  GiNaC::ex w_part, zeta_part, omega_part;
  GiNaC::ex total() const { return (w_part + zeta_part + omega_part).expand(); }
};
/// The parts from lemmas::closed_loop_rates with z2 := `z2` (an expression in theorem1_symbols()).
Theorem1Vdot theorem1_vdot(const GiNaC::ex& z2);
/// The default reading z2 := z1 = w1 + zeta1.
Theorem1Vdot theorem1_vdot();

/// What is left of dV/dt for t > t1 (eps_f = 0), written from (1), (35)-(37) term by term: the
/// sum whose brackets (39) bounds (lemmas/theorem1_bound.hpp).
GiNaC::ex theorem1_remainder();

ppfxt::numeric::ClaimResult check_theorem1_zeta_cross(const Theorem1Vdot& v = theorem1_vdot());
ppfxt::numeric::ClaimResult check_theorem1_w_cross(const Theorem1Vdot& v = theorem1_vdot());
ppfxt::numeric::ClaimResult check_theorem1_eps_f(const Theorem1Vdot& v = theorem1_vdot());
ppfxt::numeric::ClaimResult check_theorem1_remainder(const Theorem1Vdot& v = theorem1_vdot());
/// The q_equality claim: at zeta_i = w_i the q terms of dV/dt plus B2 are 0 (corrected) and
/// -|zeta1|^(1+q)/2 (printed). `b2_offset` is added to both B2 (tests pass a wrong term and see
/// the check fail).
ppfxt::numeric::ClaimResult check_theorem1_q_equality(const GiNaC::ex& b2_offset = 0);

/// The constant K(h') of sum chi_k^h' >= K (sum chi_k)^h' (h' > 1) under test.
using PowerMeanConstantFn = std::function<GiNaC::ex(const GiNaC::ex& h_prime)>;
/// lemmas::power_mean_constant, the constant (40) is checked with.
PowerMeanConstantFn ppfxt_power_mean_constant();
/// The lemma6_substitution claim: certified when each residual of the substitution is 0 and the
/// constant equals the one it gives; a nonzero residual is `fails` only with a point where it is
/// nonzero (q = 5/3, chi = 2, 40 digits), else `undecided`.
ppfxt::numeric::ClaimResult check_theorem1_lemma6_substitution(
    const PowerMeanConstantFn& constant = ppfxt_power_mean_constant());

void register_theorem1_claims(ppfxt::numeric::Registry& registry);

}  // namespace ppfxt::symbolic
