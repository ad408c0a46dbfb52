// The bridge from a model file's GiNaC expressions (symbolic/model.hpp) to the GiNaC-free Arb
// expression trees (numeric/proof/expr_ball.hpp) that the axiom claims of
// numeric/claims/model_axioms.hpp evaluate, for `ppfxt model check` and the scenario runs with
// law.model (studies/model_scenario.hpp).
//   - expr_tree: GiNaC's tree node for node (rational constants, symbols numbered by `index`,
//     sums, products, powers, exp, expm1, log, tanh, cosh, sinh; and the claim files' abs, sin,
//     cos, tan, atan, min, max).
//   - axiom_model: the trees of K_l, K_u (before and after Ts), z1, eta1 = dz1/de1 (31) and
//     d^j K/dt^j, j = 1..numeric::kMaxSettleOrder; the variables are the parameters in file
//     order, then t, s_l, s_u, e1 (numeric::ModelVar); each parameter's value a ball (a range
//     its hull, and its exact ends); the funnel trees again at t = Ts (1 - w), w in (0, 1].
//   - eta1_terms_positive: whether every term of the expanded eta1 is a positive number times
//     factors positive for every admissible value (s_l, s_u, a parameter whose value is > 0, a
//     power of one, exp, cosh): the symbolic evidence of the axiom eta1 > 0.
// Throws std::logic_error on a node a model file cannot produce (model.hpp's parser admits only
// rational constants and the functions above), std::out_of_range on a symbol not in `index`.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>

#include "numeric/claims/model_axioms.hpp"
#include "numeric/proof/expr_ball.hpp"
#include "symbolic/model.hpp"

namespace ppfxt::symbolic {

/// `e` as an expression tree, symbol s read as the variable index.at(s's name).
proof::ExprTree expr_tree(const GiNaC::ex& e, const std::map<std::string, int>& index);

/// Whether every term of eta1 (expanded) is positive for every admissible value of m (above).
bool eta1_terms_positive(const GiNaC::ex& eta1, const Model& m);

/// The trees and values of m the axiom claims read.
numeric::AxiomModel axiom_model(const Model& m);

}  // namespace ppfxt::symbolic
