// Interval (Arb ball) certificates of the paper's inequalities (docs/design.md section 6). Each
// certificate is a best-first branch-and-bound (numeric/proof/branch_and_bound.hpp) on the
// claim's domain: the claim is written as sup g < threshold, g is evaluated on boxes with
// ppfxt::Ball through the lemmas/ templates (no formula re-typed); the verdict and evidence are
// built by numeric/proof/certificate.hpp. Unbounded domains are closed by an analytic
// tail bound, stated with each certificate and itself evaluated in Ball. Every constant and every
// endpoint of a domain enters as a Ball made from its exact decimal or rational (0.2576 is
// 2576/10000 from lemmas/lemma8.hpp, 0.95 is the decimal 0.95), so the search certifies below and
// refutes above the exact value.
//
// Verdicts: `certified` (every box below the threshold and every tail closed), `fails` (a point
// ball inside the stated domain lies entirely on the wrong side: the witness), or `undecided`
// (the box or time budget ran out, boxes reached the minimal width, or a tail argument did not
// apply); `left` then says what is left. Never `holds`.
//
// A certificate about a cancellation-free form (Lemmas 7, 8) also checks that form against the
// printed one at 50 digits on a grid (numeric/proof/form_agreement.hpp): a disagreement is `fails`.
//
// Claims (register_certified_claims, numeric/claims/all_claims.hpp):
//   lemma8.sqrt_bound.certified  (19) for all real v, dv > 0: dv = 1 (the gap is homogeneous of
//                                degree 1 in (v, dv)), v in [0, V], evenness for v < 0, tail
//                                gap(v) <= 1/v^3 for v >= V.
//   lemma8.atan_bound.certified  (20) for all real v, dv > 0: dv = 1, v in [0, V] (near 0:
//                                gap <= v since atan <= pi/2), tail from atan(y) <= y - y^3/3 +
//                                y^5/5; a bound below 2/pi is refuted at a point of the tail.
//   lemma7.bound.certified       (18) for all real w, delta, eps > 0: delta = 1 (homogeneous),
//                                rho = eps/delta in (0, 1] by the symmetry eps <-> delta; 2-D
//                                search on rho in [rho_split, 1], w = eps t; for rho < rho_split
//                                the ratio is at most sqrt(1 + rho_split^2) g(t),
//                                g(t) = t / ((1 + t^2)(1 + t/sqrt(1 + t^2))) (1-D search); tails
//                                in t from x <= 1/t^2.
//   remark1.t1_lt_t2.certified   (8) vs (5) on a compact box, mu2 = 1 and mu1 = mu1/mu2 (T1 and
//                                T2 are homogeneous of degree -1 in (mu1, mu2)); T1/T2 depends on
//                                (p, q) only through l = (1-p)/(q-p) and increases with tau, so
//                                the search runs on (l, mu1/mu2) at the largest tau, with the
//                                mean-value form (ball dual numbers, digamma for Gamma').
// Throws std::invalid_argument on an empty or inverted domain or a constant Arb cannot parse.
#pragma once

#include <string>

#include "lemmas/lemma8.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/proof/certificate.hpp"

namespace ppfxt::numeric {

/// (19) with the constant num/den (0.2576 = 2576/10000 as printed, from lemmas/lemma8.hpp).
/// `v_max` is V.
ClaimResult certify_lemma8_sqrt_bound(long num = lemmas::kLemma8PrintedConstantNum,
                                      long den = lemmas::kLemma8PrintedConstantDen,
                                      double v_max = 4, const CertifyBudget& budget = {});
/// (20): 0 <= gap(v) < factor (2/pi) dv; `factor` is an exact decimal ("1" as printed).
ClaimResult certify_lemma8_atan_bound(const std::string& factor = "1", double v_max = 10,
                                      const CertifyBudget& budget = {});
/// (18) for all w, delta, eps > 0, with the bound eps delta / sqrt(eps^2 + delta^2) scaled by
/// the exact decimal `factor` ("1" as printed). `rho_split` (0 < rho_split <= 1) is where the
/// 2-D search hands over to the rho -> 0 bound.
ClaimResult certify_lemma7_bound(const std::string& factor = "1", double rho_split = 1e-3,
                                 const CertifyBudget& budget = {});

/// The compact box of the Remark 1 certificate; endpoints are exact decimals.
struct Remark1Box {
  std::string p_lo = "0.05", p_hi = "0.95";
  std::string q_lo = "1.05", q_hi = "20";
  std::string tau_lo = "0.05", tau_hi = "0.95";
  std::string log10_mu_ratio_lo = "-3", log10_mu_ratio_hi = "3";  ///< log10(mu1/mu2)
};
/// T1 < T2 on `box`; `t2_factor` (an exact decimal) scales T2 ("1" as printed; below 1 to test
/// that a false claim is caught).
ClaimResult certify_remark1(const Remark1Box& box = {}, const std::string& t2_factor = "1",
                            const CertifyBudget& budget = {});

}  // namespace ppfxt::numeric
