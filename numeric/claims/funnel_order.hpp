// Claims on the funnels of (23)-(28) (source "(23)-(28)"): whether K_l(t) < K_u(t) on [0, Ts),
// the condition the paper never states (lemmas/funnel_order.hpp derives a sufficient one):
//   pf.funnel_order.<sech|csch|coth>.certified  K_l < K_u on [0, Ts) for every parameter of a
//       stated box inside funnel_order_condition (Arb branch and bound on t in [0, (1-eps) Ts]
//       times the box, the tail t > (1-eps) Ts closed by the monotone shapes): certified,
//       undecided or fails. The statement is formatted from the box the search uses
//       (certified_shape_box), so the two cannot differ.
//   pf.funnel_order.paper_condition  "a_l, b_l, a_u, b_u > 0 need to be designed" (the only
//       condition printed) makes (23)-(28) a funnel: unstated (the paper states no condition that
//       does), with one crossing per PF as the evidence, each confirmed by Arb balls at the
//       printed crossing time, and the finding stating the condition.
//   pf.funnel_monotone  every bound moves monotonically to its final value (the "same
//       properties as (21), (22)" the paper claims): dg/dt < 0 certified by Arb on a box.
// Every value of a box is an exact decimal (Decimal): its balls enclose the number the text
// denotes (Ball::from_string), never the double nearest to it, and its ranges are searched on
// doubles rounded outward from the decimal ends.
// Throws std::invalid_argument on an inverted or non-positive box or a text that is no number.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "lemmas/performance_function.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/proof/ball.hpp"
#include "numeric/proof/certificate.hpp"

namespace ppfxt::numeric {

/// An exact decimal number as text ("1.2", "0.05", "-0.2644"): the number the text denotes.
struct Decimal {
  std::string text;
};
/// The closed range [lo, hi] of two exact decimals.
struct DecimalRange {
  Decimal lo, hi;
};

/// The decimal a double stands for: its shortest round-trip form when that has at most 15
/// significant digits (every decimal of <= 15 digits, as a scenario file writes Ts = 1.2, is
/// recovered exactly from its double); else the double's own value, exactly (all its digits).
Decimal decimal_of(double v);

/// The fixed funnel parameters of a box: Ts, Delta, Delta_bar, e_inf, ebar_inf.
struct FunnelFixed {
  Decimal Ts, delta_l, delta_u, einf_l, einf_u;
};
/// The fixed parameters of a funnel given in doubles (decimal_of each).
FunnelFixed funnel_fixed(const lemmas::PfParams<double>& p);

/// The shape ranges of a box.
struct FunnelShapeBox {
  DecimalRange a_l, b_l, a_u, b_u;
};

/// A box of the shape parameters and of e1(0); the other funnel parameters are fixed.
struct FunnelBox {
  FunnelFixed base;
  DecimalRange e0;
  FunnelShapeBox shape;
};

/// The box's parameters as balls: the fixed ones enclose their decimals, each range its hull.
lemmas::PfParams<Ball> funnel_box_balls(const FunnelBox& box);

/// "a_l in [lo, hi], b_l in [..], a_u in [..], b_u in [..]", the decimals as given.
std::string shape_box_text(const FunnelShapeBox& b);
/// The whole box in words, the decimals as given.
std::string funnel_box_text(const FunnelBox& b);

/// The shape ranges of pf.funnel_order.<v>.certified: its statement and its search both read
/// them (csch with b_l, b_u swapped, the order its shape needs).
FunnelShapeBox certified_shape_box(lemmas::PfVariant v);
/// The half width of the e1(0) range of pf.funnel_order.<v>.certified around Sim II's e1(0).
Decimal certified_e0_half_width();
/// The box of pf.funnel_order.<v>.certified for a funnel's fixed parameters and e1(0): the shape
/// ranges above, e1(0) in the smallest 4-decimal range containing e0 -+ the half width.
FunnelBox certified_box(lemmas::PfVariant v, const lemmas::PfParams<double>& funnel);

/// K_l < K_u on [0, Ts) for every point of the box (corrected (23)-(28)).
ClaimResult certify_funnel_order(lemmas::PfVariant v, const FunnelBox& box,
                                 const CertifyBudget& budget);

/// One crossing funnel: the crossing time found in double and confirmed by Arb balls.
struct FunnelCrossing {
  lemmas::PfVariant pf = lemmas::PfVariant::sech;
  lemmas::PfParams<double> params{};
};

/// pf.funnel_order.paper_condition on the given candidates: unstated when a candidate (with every
/// parameter > 0) certainly crosses (the paper's "need to be designed" states no condition that
/// orders the funnel), undecided when a crossing found in double is not confirmed, holds when
/// none crosses. The balls take Ts, Delta, e_inf, a, b from decimal_of their doubles.
ClaimResult check_paper_funnel_condition(const std::vector<FunnelCrossing>& candidates);

/// dg/dt < 0 (K moves monotonically to K_inf, dK/dt = A dg/dt) on t in [0, 3 Ts/4] x a x b;
/// any finite ranges (a < 0 makes the shape rise: the search refutes it). Throws
/// std::invalid_argument on Ts <= 0 or an inverted range.
ClaimResult certify_funnel_monotone(lemmas::PfVariant v, const Decimal& Ts, const DecimalRange& a,
                                    const DecimalRange& b, const CertifyBudget& budget);

void register_funnel_order_claims(Registry& r);

}  // namespace ppfxt::numeric
