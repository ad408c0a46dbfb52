// Arb enclosure of an expression tree: the GiNaC-free form of a model file's expression
// (symbolic/model.hpp; symbolic/model_trees.hpp converts GiNaC's tree into it). Nodes: exact
// rational constants, variables by index, sums, products, powers (integer exponents by repeated
// multiplication, others by arb_pow: base > 0 required, else the ball is not finite), exp,
// expm1, log, tanh, cosh, sinh (sqrt arrives as the power 1/2). eval_ball encloses the value for
// every point of the variables' balls (ppfxt::Ball semantics); a non-finite ball means "no bound"
// (a pole or log/pow of a ball reaching 0 or below). Throws std::invalid_argument on a malformed
// tree.
#pragma once

#include <string>
#include <vector>

#include "numeric/proof/ball.hpp"

namespace ppfxt::proof {

enum class ExprOp { constant, var, add, mul, pow, exp, expm1, log, tanh, cosh, sinh };

struct ExprNode {
  ExprOp op = ExprOp::constant;
  std::string num = "0", den = "1";  ///< constant: num/den in decimal
  int var = -1;                      ///< var: index into the variables
  std::vector<int> kids;             ///< indices into ExprTree::nodes (pow: base, exponent)
};

struct ExprTree {
  std::vector<ExprNode> nodes;
  int root = -1;
};

/// An enclosure of the tree's value over the balls `vars`.
Ball eval_ball(const ExprTree& e, const std::vector<Ball>& vars);

}  // namespace ppfxt::proof
