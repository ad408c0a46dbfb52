#include "numeric/proof/expr_ball.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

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
      // 0^y = 0 for y > 0 (arb_pow gives no bound at an exact zero base).
      const Ball base = kid(0), y = kid(1);
      if (base.is_exact() && base.contains_zero() && y.certainly_positive()) return Ball(0);
      return pow(base, y);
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
    case ExprOp::abs:
      return abs(kid(0));
    case ExprOp::sin:
      return sin(kid(0));
    case ExprOp::cos:
      return cos(kid(0));
    case ExprOp::tan: {
      const Ball x = kid(0);
      return sin(x) / cos(x);
    }
    case ExprOp::atan:
      return atan(kid(0));
    case ExprOp::min:
      return min(kid(0), kid(1));
    case ExprOp::max:
      return max(kid(0), kid(1));
  }
  throw std::invalid_argument("eval_ball: unknown node");
}
}  // namespace

Ball eval_ball(const ExprTree& e, const std::vector<Ball>& vars) {
  return eval_node(e, e.root, vars);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// ExtBall::of keeps a ball whose radius is at most this fraction of its midpoint as one point
/// (full precision); a wider ball is a range, split into its two ends (rounded outward to
/// doubles, which costs less than its radius), so that f of a range is f at its ends.
constexpr double kPointRadius = 1e-15;

/// One end of a set: a ball, or -inf (inf < 0) or +inf (inf > 0).
struct End {
  Ball v;
  int inf = 0;
};
End minus_inf() { return {Ball(0), -1}; }
End plus_inf() { return {Ball(0), 1}; }
End finite(const Ball& b) {
  if (!b.is_finite()) return {Ball(0), 0};  // marked by the caller as no bound
  return {b, 0};
}
End lower_end(const ExtBall& x) { return x.below ? minus_inf() : End{x.lo, 0}; }
End upper_end(const ExtBall& x) { return x.above ? plus_inf() : End{x.hi, 0}; }

/// The set between the ends lo and hi (a non-finite end ball is no bound on that side).
ExtBall between(const End& lo, const End& hi) {
  ExtBall r;
  if (lo.inf > 0 || hi.inf < 0) return ExtBall::whole();
  r.below = lo.inf < 0 || !lo.v.is_finite();
  r.above = hi.inf > 0 || !hi.v.is_finite();
  if (!r.below) r.lo = lo.v;
  if (!r.above) r.hi = hi.v;
  r.positive = !r.below && r.lo.certainly_positive();
  r.negative = !r.above && r.hi.certainly_negative();
  return r;
}

/// The smaller (larger) of two lower (upper) ends.
End end_min(const End& a, const End& b) {
  if (a.inf < 0 || b.inf < 0) return minus_inf();
  if (a.inf > 0) return b;
  if (b.inf > 0) return a;
  return {min(a.v, b.v), 0};
}
End end_max(const End& a, const End& b) {
  if (a.inf > 0 || b.inf > 0) return plus_inf();
  if (a.inf < 0) return b;
  if (b.inf < 0) return a;
  return {max(a.v, b.v), 0};
}

/// The product of two ends as the candidates for the lower and the upper end of a product of
/// sets: 0 * inf = 0 (an exact 0), a finite end of unknown sign times inf is -inf or +inf.
std::pair<End, End> end_product(const End& x, const End& y) {
  if (x.inf == 0 && y.inf == 0) {
    const End p{x.v * y.v, 0};
    return {p, p};
  }
  if (x.inf != 0 && y.inf != 0) {
    const End e = x.inf * y.inf > 0 ? plus_inf() : minus_inf();
    return {e, e};
  }
  const End& f = x.inf == 0 ? x : y;
  const int s = x.inf == 0 ? y.inf : x.inf;
  if (f.v.is_exact() && f.v.contains_zero()) return {End{Ball(0), 0}, End{Ball(0), 0}};
  if (f.v.certainly_positive())
    return s > 0 ? std::pair{plus_inf(), plus_inf()} : std::pair{minus_inf(), minus_inf()};
  if (f.v.certainly_negative())
    return s > 0 ? std::pair{minus_inf(), minus_inf()} : std::pair{plus_inf(), plus_inf()};
  return {minus_inf(), plus_inf()};
}

}  // namespace

ExtBall ext_add(const ExtBall& a, const ExtBall& b) {
  ExtBall r;
  r.below = a.below || b.below;
  r.above = a.above || b.above;
  if (!r.below) r.lo = a.lo + b.lo;
  if (!r.above) r.hi = a.hi + b.hi;
  if ((!r.below && !r.lo.is_finite()) || (!r.above && !r.hi.is_finite())) {
    return ExtBall::whole();
  }
  r.positive = (a.positive && b.lower() >= 0) || (b.positive && a.lower() >= 0) ||
               (!r.below && r.lo.certainly_positive());
  r.negative = (a.negative && b.upper() <= 0) || (b.negative && a.upper() <= 0) ||
               (!r.above && r.hi.certainly_negative());
  return r;
}

ExtBall ext_mul(const ExtBall& a, const ExtBall& b) {
  const End ea[] = {lower_end(a), upper_end(a)}, eb[] = {lower_end(b), upper_end(b)};
  End lo = plus_inf(), hi = minus_inf();
  for (const End& x : ea) {
    for (const End& y : eb) {
      const auto [l, h] = end_product(x, y);
      lo = end_min(lo, l);
      hi = end_max(hi, h);
    }
  }
  ExtBall r = between(lo, hi);
  r.positive = r.positive || (a.positive && b.positive) || (a.negative && b.negative);
  r.negative = r.negative || (a.positive && b.negative) || (a.negative && b.positive);
  return r;
}

ExtBall ext_neg(const ExtBall& a) {
  ExtBall r;
  r.below = a.above;
  r.above = a.below;
  if (!r.below) r.lo = -a.hi;
  if (!r.above) r.hi = -a.lo;
  r.positive = a.negative;
  r.negative = a.positive;
  return r;
}

namespace {

/// 1/x of a set shown positive (negative), or away from 0; an end that may be 0 gives inf.
ExtBall reciprocal(const ExtBall& x) {
  ExtBall r;
  if (x.positive || (!x.below && x.lo.certainly_positive())) {
    if (!(x.upper() > 0)) return ExtBall::whole();
    const End lo = x.above ? End{Ball(0), 0} : finite(1 / x.hi);
    const End hi = !x.below && x.lo.certainly_positive() ? finite(1 / x.lo) : plus_inf();
    r = between(lo, hi);
    r.positive = true;
  } else if (x.negative || (!x.above && x.hi.certainly_negative())) {
    if (!(x.lower() < 0)) return ExtBall::whole();
    const End lo = !x.above && x.hi.certainly_negative() ? finite(1 / x.hi) : minus_inf();
    const End hi = x.below ? End{Ball(0), 0} : finite(1 / x.lo);
    r = between(lo, hi);
    r.negative = true;
  } else {
    return ExtBall::whole();
  }
  return r;
}

/// f at an end of the argument; f_inf is f's limit at an infinite end.
template <class F>
End at_end(const F& f, const End& e, const End& f_minus, const End& f_plus) {
  if (e.inf < 0) return f_minus;
  if (e.inf > 0) return f_plus;
  return finite(f(e.v));
}

ExtBall int_power(const ExtBall& x, int n) {
  if (n == 0) return ExtBall::of(Ball(1));
  if (n < 0) return reciprocal(int_power(x, -n));
  const bool even = n % 2 == 0;
  auto p = [n](const Ball& v) { return pow(v, n); };
  const End lo = lower_end(x), hi = upper_end(x);
  const End at_minus = even ? plus_inf() : minus_inf();
  ExtBall r;
  if (!even || x.lower() >= 0) {  // increasing on the set
    r = between(at_end(p, lo, at_minus, plus_inf()), at_end(p, hi, at_minus, plus_inf()));
  } else if (x.upper() <= 0) {  // even n, decreasing
    r = between(at_end(p, hi, at_minus, plus_inf()), at_end(p, lo, at_minus, plus_inf()));
  } else {
    r = between(End{Ball(0), 0},
                end_max(at_end(p, lo, at_minus, plus_inf()), at_end(p, hi, at_minus, plus_inf())));
  }
  r.positive = r.positive || x.positive || (even && x.negative);
  r.negative = r.negative || (!even && x.negative);
  return r;
}

/// An increasing f with limits f_minus at -inf and f_plus at +inf; `keeps_sign`: sign f = sign x.
template <class F>
ExtBall increasing(const ExtBall& x, const F& f, const End& f_minus, const End& f_plus,
                   bool keeps_sign) {
  ExtBall r =
      between(at_end(f, lower_end(x), f_minus, f_plus), at_end(f, upper_end(x), f_minus, f_plus));
  if (keeps_sign) {
    r.positive = r.positive || x.positive;
    r.negative = r.negative || x.negative;
  }
  return r;
}

ExtBall log_of(const ExtBall& x) {
  if (!x.positive && !(x.lower() > 0)) return ExtBall::whole();
  if (!(x.upper() > 0)) return ExtBall::whole();
  const End lo = !x.below && x.lo.certainly_positive() ? finite(log(x.lo)) : minus_inf();
  const End hi = x.above                     ? plus_inf()
                 : x.hi.certainly_positive() ? finite(log(x.hi))
                                             : finite(log(Ball(x.hi.upper())));
  return between(lo, hi);
}

ExtBall cosh_of(const ExtBall& x) {
  auto f = [](const Ball& v) { return cosh(v); };
  const End lo = lower_end(x), hi = upper_end(x);
  ExtBall r;
  if (x.lower() >= 0) {
    r = between(at_end(f, lo, plus_inf(), plus_inf()), at_end(f, hi, plus_inf(), plus_inf()));
  } else if (x.upper() <= 0) {
    r = between(at_end(f, hi, plus_inf(), plus_inf()), at_end(f, lo, plus_inf(), plus_inf()));
  } else {
    r = between(End{Ball(1), 0}, end_max(at_end(f, lo, plus_inf(), plus_inf()),
                                         at_end(f, hi, plus_inf(), plus_inf())));
  }
  r.positive = true;
  return r;
}

ExtBall exp_of(const ExtBall& x) {
  ExtBall r = increasing(
      x, [](const Ball& v) { return exp(v); }, End{Ball(0), 0}, plus_inf(), false);
  r.positive = true;
  return r;
}

/// |x|: x itself where it is >= 0, -x where it is <= 0, else [0, max(-lower, upper)].
ExtBall abs_of(const ExtBall& x) {
  if (x.lower() >= 0) return x;
  if (x.upper() <= 0) return ext_neg(x);
  return between(End{Ball(0), 0}, end_max(at_end([](const Ball& v) { return -v; }, lower_end(x),
                                                 plus_inf(), minus_inf()),
                                          upper_end(x)));
}

/// sin or cos: its ball on a bounded set, else [-1, 1].
template <class F>
ExtBall periodic_of(const ExtBall& x, const F& f) {
  if (x.bounded()) return ExtBall::of(f(x.ball()));
  return between(End{Ball(-1), 0}, End{Ball(1), 0});
}

/// min (is_min) or max of two sets: the min (max) of their lower ends and of their upper ends.
ExtBall min_max_of(const ExtBall& a, const ExtBall& b, bool is_min) {
  const End lo = is_min ? end_min(lower_end(a), lower_end(b)) : end_max(lower_end(a), lower_end(b));
  const End hi = is_min ? end_min(upper_end(a), upper_end(b)) : end_max(upper_end(a), upper_end(b));
  ExtBall r = between(lo, hi);
  r.positive = r.positive || (a.positive && b.positive) || (!is_min && (a.positive || b.positive));
  r.negative = r.negative || (a.negative && b.negative) || (is_min && (a.negative || b.negative));
  return r;
}

ExtBall ext_node(const ExprTree& e, int id, const std::vector<ExtBall>& vars) {
  if (id < 0 || static_cast<std::size_t>(id) >= e.nodes.size()) {
    throw std::invalid_argument("eval_extended: node index out of range");
  }
  const ExprNode& n = e.nodes[static_cast<std::size_t>(id)];
  auto kid = [&](std::size_t i) {
    if (i >= n.kids.size()) throw std::invalid_argument("eval_extended: missing operand");
    return ext_node(e, n.kids[i], vars);
  };
  switch (n.op) {
    case ExprOp::constant:
      return ExtBall::of(Ball::from_string(n.num) / Ball::from_string(n.den));
    case ExprOp::var:
      if (n.var < 0 || static_cast<std::size_t>(n.var) >= vars.size()) {
        throw std::invalid_argument("eval_extended: variable index out of range");
      }
      return vars[static_cast<std::size_t>(n.var)];
    case ExprOp::add: {
      ExtBall s = ExtBall::of(Ball(0));
      for (std::size_t i = 0; i < n.kids.size(); ++i) s = ext_add(s, kid(i));
      return s;
    }
    case ExprOp::mul: {
      ExtBall p = ExtBall::of(Ball(1));
      for (std::size_t i = 0; i < n.kids.size(); ++i) p = ext_mul(p, kid(i));
      return p;
    }
    case ExprOp::pow: {
      const ExprNode& x = e.nodes.at(static_cast<std::size_t>(n.kids.at(1)));
      if (x.op == ExprOp::constant && x.den == "1" && x.num.size() < 9) {
        return int_power(kid(0), std::stoi(x.num));
      }
      // base^y = exp(y log base) for base > 0 (a ball certainly positive, or a set shown > 0).
      const ExtBall base = kid(0), y = kid(1);
      if (!base.positive && !(base.lower() > 0)) return ExtBall::whole();
      return exp_of(ext_mul(y, log_of(base)));
    }
    case ExprOp::exp:
      return exp_of(kid(0));
    case ExprOp::expm1:
      return increasing(
          kid(0), [](const Ball& v) { return expm1(v); }, End{Ball(-1), 0}, plus_inf(), true);
    case ExprOp::log:
      return log_of(kid(0));
    case ExprOp::tanh:
      return increasing(
          kid(0), [](const Ball& v) { return tanh(v); }, End{Ball(-1), 0}, End{Ball(1), 0}, true);
    case ExprOp::cosh:
      return cosh_of(kid(0));
    case ExprOp::sinh:
      return increasing(
          kid(0), [](const Ball& v) { return sinh(v); }, minus_inf(), plus_inf(), true);
    case ExprOp::abs:
      return abs_of(kid(0));
    case ExprOp::sin:
      return periodic_of(kid(0), [](const Ball& v) { return sin(v); });
    case ExprOp::cos:
      return periodic_of(kid(0), [](const Ball& v) { return cos(v); });
    case ExprOp::tan: {
      const ExtBall x = kid(0);
      if (!x.bounded()) return ExtBall::whole();
      const Ball b = x.ball();
      return ExtBall::of(sin(b) / cos(b));
    }
    case ExprOp::atan: {
      const Ball half_pi = Ball::pi() / 2;
      return increasing(
          kid(0), [](const Ball& v) { return atan(v); }, End{-half_pi, 0}, End{half_pi, 0}, true);
    }
    case ExprOp::min:
      return min_max_of(kid(0), kid(1), true);
    case ExprOp::max:
      return min_max_of(kid(0), kid(1), false);
  }
  throw std::invalid_argument("eval_extended: unknown node");
}

}  // namespace

ExtBall ExtBall::of(const Ball& b) {
  if (!b.is_finite()) return whole();
  ExtBall r;
  if (b.radius() <= kPointRadius * std::fabs(b.midpoint())) {
    r.lo = r.hi = b;  // a point: its ball at full precision
  } else {
    r.lo = Ball(b.lower());  // a range: its ends (rounded outward to doubles)
    r.hi = Ball(b.upper());
  }
  r.positive = b.certainly_positive();
  r.negative = b.certainly_negative();
  return r;
}

ExtBall ExtBall::whole() {
  ExtBall r;
  r.below = r.above = true;
  return r;
}

ExtBall ExtBall::positive_var(double lo, double hi) {
  if (!(0 <= lo && lo <= hi)) {
    throw std::invalid_argument("ExtBall::positive_var: not 0 <= lo <= hi");
  }
  ExtBall r;
  r.lo = Ball(lo);
  r.hi = Ball(hi);
  r.positive = true;
  return r;
}

double ExtBall::lower() const { return below ? -kInf : lo.lower(); }
double ExtBall::upper() const { return above ? kInf : hi.upper(); }

Ball ExtBall::ball() const {
  if (bounded()) return Ball::hull(lo, hi);
  return Ball(0) / Ball(0);  // not finite: no bound
}

ExtBall eval_extended(const ExprTree& e, const std::vector<ExtBall>& vars) {
  return ext_node(e, e.root, vars);
}

bool reads_var(const ExprTree& e, int var) {
  for (const ExprNode& n : e.nodes) {
    if (n.op == ExprOp::var && n.var == var) return true;
  }
  return false;
}

}  // namespace ppfxt::proof
