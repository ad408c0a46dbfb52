#include "numeric/claim_files/expr_double.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace ppfxt::claim_files {

namespace {

/// Largest integer exponent evaluated by std::pow with an int (exact sign of a negative base).
constexpr int kMaxIntExponent = 1 << 20;

double node_value(const DoubleTree& t, int id, std::span<const double> x) noexcept {
  const DoubleNode& n = t.nodes[static_cast<std::size_t>(id)];
  auto kid = [&](int i) {
    return node_value(t, t.kids[static_cast<std::size_t>(n.first_kid + i)], x);
  };
  using proof::ExprOp;
  switch (n.op) {
    case ExprOp::constant:
      return n.value;
    case ExprOp::var:
      return x[static_cast<std::size_t>(n.var)];
    case ExprOp::add: {
      double s = 0;
      for (int i = 0; i < n.kid_count; ++i) s += kid(i);
      return s;
    }
    case ExprOp::mul: {
      double p = 1;
      for (int i = 0; i < n.kid_count; ++i) p *= kid(i);
      return p;
    }
    case ExprOp::pow:
      if (n.integer_power) return std::pow(kid(0), n.int_exponent);
      return std::pow(kid(0), kid(1));
    case ExprOp::exp:
      return std::exp(kid(0));
    case ExprOp::expm1:
      return std::expm1(kid(0));
    case ExprOp::log:
      return std::log(kid(0));
    case ExprOp::tanh:
      return std::tanh(kid(0));
    case ExprOp::cosh:
      return std::cosh(kid(0));
    case ExprOp::sinh:
      return std::sinh(kid(0));
    case ExprOp::abs:
      return std::fabs(kid(0));
    case ExprOp::sin:
      return std::sin(kid(0));
    case ExprOp::cos:
      return std::cos(kid(0));
    case ExprOp::tan:
      return std::tan(kid(0));
    case ExprOp::atan:
      return std::atan(kid(0));
    case ExprOp::min:
      return std::fmin(kid(0), kid(1));
    case ExprOp::max:
      return std::fmax(kid(0), kid(1));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

DoubleTree compile_double(const proof::ExprTree& e) {
  DoubleTree t;
  const std::size_t n = e.nodes.size();
  if (e.root < 0 || static_cast<std::size_t>(e.root) >= n) {
    throw std::invalid_argument("compile_double: root out of range");
  }
  t.root = e.root;
  for (const proof::ExprNode& en : e.nodes) {
    DoubleNode d;
    d.op = en.op;
    d.var = en.var;
    d.first_kid = static_cast<int>(t.kids.size());
    d.kid_count = static_cast<int>(en.kids.size());
    for (int k : en.kids) {
      if (k < 0 || static_cast<std::size_t>(k) >= n) {
        throw std::invalid_argument("compile_double: operand out of range");
      }
      t.kids.push_back(k);
    }
    if (en.op == proof::ExprOp::var && en.var < 0) {
      throw std::invalid_argument("compile_double: variable index out of range");
    }
    if (en.op == proof::ExprOp::constant) {
      d.value = std::strtod(en.num.c_str(), nullptr) / std::strtod(en.den.c_str(), nullptr);
    }
    t.nodes.push_back(d);
  }
  for (std::size_t i = 0; i < n; ++i) {
    DoubleNode& d = t.nodes[i];
    const std::size_t need =
        d.op == proof::ExprOp::constant || d.op == proof::ExprOp::var                            ? 0
        : d.op == proof::ExprOp::pow || d.op == proof::ExprOp::min || d.op == proof::ExprOp::max ? 2
        : d.op == proof::ExprOp::add || d.op == proof::ExprOp::mul                               ? 0
                                                                   : 1;
    if (static_cast<std::size_t>(d.kid_count) < need) {
      throw std::invalid_argument("compile_double: missing operand");
    }
    if (d.op == proof::ExprOp::pow) {
      const proof::ExprNode& x =
          e.nodes[static_cast<std::size_t>(t.kids[static_cast<std::size_t>(d.first_kid + 1)])];
      if (x.op == proof::ExprOp::constant && x.den == "1" && x.num.size() < 9) {
        const long k = std::stol(x.num);
        if (std::labs(k) <= kMaxIntExponent) {
          d.integer_power = true;
          d.int_exponent = static_cast<int>(k);
        }
      }
    }
  }
  return t;
}

double eval_double(const DoubleTree& t, std::span<const double> x) noexcept {
  return node_value(t, t.root, x);
}

}  // namespace ppfxt::claim_files
