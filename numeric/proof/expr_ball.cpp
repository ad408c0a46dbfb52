#include "numeric/proof/expr_ball.hpp"

#include <stdexcept>

namespace ppfxt::proof {

namespace {
Ball eval_node(const ExprTree& e, int id, const std::vector<Ball>& vars) {
  if (id < 0 || static_cast<std::size_t>(id) >= e.nodes.size()) {
    throw std::invalid_argument("eval_ball: node index out of range");
  }
  const ExprNode& n = e.nodes[static_cast<std::size_t>(id)];
  auto kid = [&](std::size_t i) {
    if (i >= n.kids.size()) throw std::invalid_argument("eval_ball: missing operand");
    return eval_node(e, n.kids[i], vars);
  };
  switch (n.op) {
    case ExprOp::constant:
      return Ball::from_string(n.num) / Ball::from_string(n.den);
    case ExprOp::var:
      if (n.var < 0 || static_cast<std::size_t>(n.var) >= vars.size()) {
        throw std::invalid_argument("eval_ball: variable index out of range");
      }
      return vars[static_cast<std::size_t>(n.var)];
    case ExprOp::add: {
      Ball s(0);
      for (std::size_t i = 0; i < n.kids.size(); ++i) s += kid(i);
      return s;
    }
    case ExprOp::mul: {
      Ball p(1);
      for (std::size_t i = 0; i < n.kids.size(); ++i) p *= kid(i);
      return p;
    }
    case ExprOp::pow: {
      const ExprNode& x = e.nodes.at(static_cast<std::size_t>(n.kids.at(1)));
      if (x.op == ExprOp::constant && x.den == "1" && x.num.size() < 9) {
        return pow(kid(0), std::stoi(x.num));
      }
      return pow(kid(0), kid(1));
    }
    case ExprOp::exp:
      return exp(kid(0));
    case ExprOp::expm1:
      return expm1(kid(0));
    case ExprOp::log:
      return log(kid(0));
    case ExprOp::tanh:
      return tanh(kid(0));
    case ExprOp::cosh:
      return cosh(kid(0));
    case ExprOp::sinh:
      return sinh(kid(0));
  }
  throw std::invalid_argument("eval_ball: unknown node");
}
}  // namespace

Ball eval_ball(const ExprTree& e, const std::vector<Ball>& vars) {
  return eval_node(e, e.root, vars);
}

}  // namespace ppfxt::proof
