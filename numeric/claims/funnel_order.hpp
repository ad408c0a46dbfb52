// Claims on the funnels of (23)-(28) (source "(23)-(28)"): whether K_l(t) < K_u(t) on [0, Ts),
// the condition the paper never states (lemmas/funnel_order.hpp derives a sufficient one):
//   pf.funnel_order.<sech|csch|coth>.certified  K_l < K_u on [0, Ts) for every parameter of a
//       stated box inside funnel_order_condition (Arb branch and bound on t in [0, (1-eps) Ts]
//       times the box, the tail t > (1-eps) Ts closed by the monotone shapes): certified,
//       undecided or fails.
//   pf.funnel_order.paper_condition  "a_l, b_l, a_u, b_u > 0 need to be designed" (the only
//       condition printed) makes (23)-(28) a funnel: fails, with one crossing per PF, each
//       confirmed by Arb balls at the crossing time, and the finding stating the condition.
//   pf.funnel_monotone  every bound moves monotonically to its final value (the "same
//       properties as (21), (22)" the paper claims): dg/dt < 0 certified by Arb on a box.
// Throws std::invalid_argument on an inverted or non-positive box.
#pragma once

#include <utility>
#include <vector>

#include "lemmas/performance_function.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/proof/certificate.hpp"

namespace ppfxt::numeric {

/// A box of the shape parameters and of e1(0); the other funnel parameters are fixed.
struct FunnelBox {
  lemmas::PfParams<double> base;  ///< Ts, Delta, Delta_bar, e_inf, ebar_inf (e0, a, b unused)
  std::pair<double, double> e0, a_l, b_l, a_u, b_u;
};

/// K_l < K_u on [0, Ts) for every point of the box (corrected (23)-(28)).
ClaimResult certify_funnel_order(lemmas::PfVariant v, const FunnelBox& box,
                                 const CertifyBudget& budget);

/// One crossing funnel: the crossing time found in double and confirmed by Arb balls.
struct FunnelCrossing {
  lemmas::PfVariant pf = lemmas::PfVariant::sech;
  lemmas::PfParams<double> params{};
};

/// pf.funnel_order.paper_condition on the given candidates: fails when a candidate (with every
/// parameter > 0) certainly crosses; holds when none does.
ClaimResult check_paper_funnel_condition(const std::vector<FunnelCrossing>& candidates);

/// dg/dt < 0 (K moves monotonically to K_inf, dK/dt = A dg/dt) on t in [0, (1-eps) Ts] x a x b;
/// any finite ranges (a < 0 makes the shape rise: the search refutes it). Throws
/// std::invalid_argument on Ts <= 0 or an inverted range.
ClaimResult certify_funnel_monotone(lemmas::PfVariant v, double Ts, std::pair<double, double> a,
                                    std::pair<double, double> b, const CertifyBudget& budget);

void register_funnel_order_claims(Registry& r);

}  // namespace ppfxt::numeric
