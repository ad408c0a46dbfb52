// The axioms a model file's funnel and barrier must satisfy (`ppfxt model check`,
// symbolic/model.hpp), each checked as a claim with a verdict and evidence over the whole box of
// [values]: a parameter given as a range [lo, hi] is a dimension of the branch and bound (the
// fraction f of its range, value lo + (hi - lo) f from the exact ends), so "certified" holds for
// every value in it, and a failure names the parameter values of its witness:
//   model.initial_inside  K_l(0) < e1(0) < K_u(0)             Arb branch and bound over the box
//   model.funnel_open     K_l(t) < K_u(t) for all t >= 0       Arb branch and bound: t < Ts in
//                         w = (Ts - t)/Ts in (0, 1], the box reaching w -> 0+ (t -> Ts-) in
//                         extended balls (proof::eval_extended: exp(1 - 1/w) over (0, a] is
//                         [0, e^(1 - 1/a)]); t >= Ts the settled funnel
//   model.settles         d^j K/dt^j (t -> Ts-) -> d^j K_settled/dt^j for j = 0..k (the largest
//                         k <= kMaxOrder reported): sampled at t = Ts (1 - 10^-i), i = 2..kDecades,
//                         the deviation below a tolerance or decaying by 10^-3 over the last four
//                         decades (the limit itself is not proven: verdict holds), in balls over
//                         the whole box; else at its corners and centre, a failing one the witness
//   model.barrier_limits  z1 -> -inf as s_l -> 0+ and +inf as s_u -> 0+: sampled in Arb at
//                         s = width 2^-k down to k = 4000 (holds), over the box as for settles
//   model.eta1_positive   eta1 > 0 inside the funnel: "certified" when the caller shows every
//                         term of eta1 positive symbolically, or by Arb branch and bound over
//                         (box, w, f) with e1 = K_l + (K_u - K_l) f, f in (0, 1) (and the settled
//                         funnel); a point with eta1 <= 0 (certainly, in balls) is the witness of
//                         "fails"; when the search stops undecided, sampled on a grid at the
//                         centre and corners of the box (holds)
// A failed axiom carries its witness. Preconditions: the trees come from one model; vars index
// params 0..P-1, then t (w in the *_w trees), s_l, s_u, e1 (ModelVar). Throws
// std::invalid_argument on a tree error.
#pragma once

#include <string>
#include <vector>

#include "numeric/engine/claim.hpp"
#include "numeric/proof/expr_ball.hpp"

namespace ppfxt::numeric {

/// Largest derivative order model.settles tries (reported: the order reached).
inline constexpr int kMaxSettleOrder = 3;

/// The GiNaC-free model the checks read (numeric/claims/model_trees.hpp builds it).
struct AxiomModel {
  std::vector<std::string> parameters;
  std::vector<Ball> values;  ///< one ball per parameter (a range is its hull)
  std::size_t settling = 0, initial = 0;
  proof::ExprTree lower, upper, lower_settled, upper_settled, barrier, eta1;
  /// d^j K/dt^j for j = 1..kMaxSettleOrder (index j - 1), of lower and upper on t < Ts.
  std::vector<proof::ExprTree> dlower, dupper, dlower_settled, dupper_settled;
  bool eta1_terms_positive = false;  ///< every term of eta1 shown positive symbolically
  std::string eta1_symbolic;         ///< the evidence of that (the terms)
  /// K_l, K_u and d^j K/dt^j (index j - 1) at t = Ts (1 - w): these trees read, in the slot of
  /// t, w = (Ts - t)/Ts in (0, 1] (w -> 0+ is t -> Ts-), so that one box in w reaches Ts.
  proof::ExprTree lower_w, upper_w;
  std::vector<proof::ExprTree> dlower_w, dupper_w;
  /// A parameter given as a range [lo, hi] in the file: its exact ends (balls of the rationals).
  /// It is searched as a box dimension while values[i] still contains both ends (a caller that
  /// sets values[i] to a point checks that point).
  std::vector<char> ranged;
  std::vector<Ball> range_lo, range_hi;
};

/// Index of t, s_l, s_u, e1 after the parameters.
struct ModelVar {
  std::size_t params;
  std::size_t t() const { return params; }
  std::size_t s_l() const { return params + 1; }
  std::size_t s_u() const { return params + 2; }
  std::size_t e1() const { return params + 3; }
};

/// The specs of the five claims in report order (id, source "model file", statement, test).
std::vector<ClaimSpec> model_axiom_specs(const AxiomModel& m);

}  // namespace ppfxt::numeric
