// Double evaluation of an expression tree (numeric/proof/expr_ball.hpp), the sampling pass of a
// claim file's claims (numeric/claim_files/claim_check.hpp): the same operations as eval_ball in
// IEEE double, constants rounded to nearest once by compile_double. A point outside an operation's
// domain gives NaN or an infinity, which the caller rechecks in Arb balls: a double value is never
// evidence on its own. eval_double is noexcept and allocates nothing.
// Throws std::invalid_argument (compile_double) on a malformed tree.
#pragma once

#include <span>
#include <vector>

#include "numeric/proof/expr_ball.hpp"

namespace ppfxt::claim_files {

struct DoubleNode {
  proof::ExprOp op = proof::ExprOp::constant;
  double value = 0;      ///< constant: num/den rounded to nearest
  int int_exponent = 0;  ///< pow with a small integer constant exponent
  bool integer_power = false;
  int var = -1;
  int first_kid = 0, kid_count = 0;  ///< into DoubleTree::kids
};

struct DoubleTree {
  std::vector<DoubleNode> nodes;
  std::vector<int> kids;
  int root = -1;
};

/// The tree in double form. Throws std::invalid_argument on a malformed tree.
DoubleTree compile_double(const proof::ExprTree& e);

/// The tree's value at the point `x` (one coordinate per variable).
double eval_double(const DoubleTree& t, std::span<const double> x) noexcept;

}  // namespace ppfxt::claim_files
