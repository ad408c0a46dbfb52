// The axioms a model file's funnel and barrier must satisfy (`ppfxt model check`,
// symbolic/model.hpp), each checked as a claim with a verdict and evidence, over the values of
// [values] (a range is one ball, so a verdict "certified" holds for every value in it):
//   model.initial_inside  K_l(0) < e1(0) < K_u(0)                      Arb balls at t = 0
//   model.funnel_open     K_l(t) < K_u(t) on [0, Ts)  and the settled K_l < K_u   Arb branch
//                         and bound in t on [0, Ts (1 - kTailFraction)]; the tail t -> Ts is
//                         the claim model.settles
//   model.settles         d^j K/dt^j (t -> Ts-) -> d^j K_settled/dt^j for j = 0..k (the largest
//                         k <= kMaxOrder reported): sampled at t = Ts (1 - 10^-i), i = 2..kDecades,
//                         the deviation below a tolerance or decaying by 10^-3 over the last four
//                         decades (the limit itself is not proven: verdict holds)
//   model.barrier_limits  z1 -> -inf as s_l -> 0+ and +inf as s_u -> 0+: sampled in Arb at
//                         s = width 2^-k down to k = 4000 (holds)
//   model.eta1_positive   eta1 > 0 inside the funnel: "certified" when the caller shows every
//                         term of eta1 positive symbolically; else sampled over (t, e1) in the
//                         funnel at the midpoint values, a point with eta1 <= 0 (certainly, in
//                         balls) being the witness of "fails"
// A failed axiom carries its witness. Preconditions: the trees come from one model; vars index
// params 0..P-1, then t, s_l, s_u, e1 (ModelVar). Throws std::invalid_argument on a tree error.
#pragma once

#include <string>
#include <vector>

#include "numeric/engine/claim.hpp"
#include "numeric/proof/expr_ball.hpp"

namespace ppfxt::numeric {

/// Largest derivative order model.settles tries (reported: the order reached).
inline constexpr int kMaxSettleOrder = 3;
/// The part of [0, Ts) next to Ts left to model.settles by model.funnel_open: there
/// exp(1 - Ts/(Ts - t))-like terms have no finite ball enclosure over an interval reaching Ts.
inline constexpr double kTailFraction = 1e-6;

/// The GiNaC-free model the checks read (symbolic/model_trees.hpp builds it).
struct AxiomModel {
  std::vector<std::string> parameters;
  std::vector<Ball> values;  ///< one ball per parameter (a range is its hull)
  std::size_t settling = 0, initial = 0;
  proof::ExprTree lower, upper, lower_settled, upper_settled, barrier, eta1;
  /// d^j K/dt^j for j = 1..kMaxSettleOrder (index j - 1), of lower and upper on t < Ts.
  std::vector<proof::ExprTree> dlower, dupper, dlower_settled, dupper_settled;
  bool eta1_terms_positive = false;  ///< every term of eta1 shown positive symbolically
  std::string eta1_symbolic;         ///< the evidence of that (the terms)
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
