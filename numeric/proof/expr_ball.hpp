// Arb enclosure of an expression tree: the GiNaC-free form of a model file's expression
// (symbolic/model.hpp; numeric/claims/model_trees.hpp converts GiNaC's tree into it). Nodes: exact
// rational constants, variables by index, sums, products, powers (integer exponents by repeated
// multiplication, others by arb_pow: base > 0 required, else the ball is not finite), exp,
// expm1, log, tanh, cosh, sinh (sqrt arrives as the power 1/2), and for claim files
// (numeric/claim_files/) abs, sin, cos, tan (sin/cos: no bound where the cosine's ball reaches
// 0), atan, and min, max of two operands. eval_ball encloses the value for
// every point of the variables' balls (ppfxt::Ball semantics); a non-finite ball means "no bound"
// (a pole or log/pow of a ball reaching 0 or below). Throws std::invalid_argument on a malformed
// tree.
//
// eval_extended encloses the same tree in extended balls (ExtBall): a ball, or a half-line or the
// whole line, with a flag for "every value is > 0" (or < 0). It is inclusion-isotone interval
// arithmetic over the extended reals, with 0 * inf = 0 at the ends (the product of sets of reals),
// exp(-inf) = 0, expm1(-inf) = -1, tanh(+-inf) = +-1, and 1/x of a set of positive reals x whose
// lower end is 0 (not attained) the half-line [1/hi, +inf). It gives a finite bound where the
// balls give none: a variable that compactifies an open end, e.g. w in (0, a] with w -> 0 the
// limit t -> Ts, enters as ExtBall::positive_var(0, a); then exp(-1/w) is enclosed by
// [0, exp(-1/a)] over all of (0, a]. The positivity flag is what makes 1/x rigorous there: only a
// set shown to exclude 0 (a variable declared open at 0, exp, cosh, sums and products of such) is
// inverted, so a pole inside the domain still gives no bound.
#pragma once

#include <string>
#include <vector>

#include "numeric/proof/ball.hpp"

namespace ppfxt::proof {

enum class ExprOp {
  constant,
  var,
  add,
  mul,
  pow,
  exp,
  expm1,
  log,
  tanh,
  cosh,
  sinh,
  abs,
  sin,
  cos,
  tan,
  atan,
  min,
  max
};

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

/// A set of reals enclosed by [lo, hi]: every value is >= lo's lower end (or lo = -inf when
/// `below`) and <= hi's upper end (hi = +inf when `above`). The ends are balls of their own, so
/// that a wide interval keeps both ends to full precision (a single mid-radius ball of
/// [1e150, 1e200] reaches below 0); at a point lo = hi = the point's ball. `positive`
/// (`negative`): every value is > 0 (< 0).
struct ExtBall {
  Ball lo, hi;
  bool below = false, above = false;
  bool positive = false, negative = false;
  /// The ball b (the whole line if b is not finite), signed where b certainly is.
  static ExtBall of(const Ball& b);
  /// The whole line.
  static ExtBall whole();
  /// A variable in [lo, hi], 0 <= lo <= hi, whose values are all > 0: at lo = 0 the end is its
  /// limit, not a point of its domain (w in (0, a]). Throws std::invalid_argument if not
  /// 0 <= lo <= hi.
  static ExtBall positive_var(double lo, double hi);
  double lower() const;  ///< -inf when below, else a double <= every value
  double upper() const;  ///< +inf when above, else a double >= every value
  bool bounded() const { return !below && !above; }
  /// A ball of a bounded set (the hull of its ends); a non-finite ball otherwise.
  Ball ball() const;
};

/// An enclosure of the tree's value over the extended balls `vars` (the semantics above).
/// Throws std::invalid_argument on a malformed tree, as eval_ball.
ExtBall eval_extended(const ExprTree& e, const std::vector<ExtBall>& vars);

/// a + b, a * b and -a in extended balls (the operations of eval_extended).
ExtBall ext_add(const ExtBall& a, const ExtBall& b);
ExtBall ext_mul(const ExtBall& a, const ExtBall& b);
ExtBall ext_neg(const ExtBall& a);

/// Whether the tree reads the variable `var`.
bool reads_var(const ExprTree& e, int var);

}  // namespace ppfxt::proof
