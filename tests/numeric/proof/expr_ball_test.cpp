// numeric/proof/expr_ball: every node kind against known values (30 digits from mpmath, see the
// comment of each), the interval semantics over a non-degenerate ball, the "no bound" results
// (a pole, log or a fractional power of a ball reaching 0 or below), and the malformed trees
// it refuses; the extended balls (eval_extended) at an open end, at a pole, and on half-lines.
#include "numeric/proof/expr_ball.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace ppfxt::proof {
namespace {

/// The half-width given to a 30-digit known value: above its rounding (5e-31) and far below
/// every enclosure's distance to a wrong value.
const char* const kKnownRadius = "1e-29";

/// A tree built node by node; each call returns the node's index.
struct Builder {
  ExprTree t;
  int push(ExprNode n) {
    t.nodes.push_back(std::move(n));
    return t.root = static_cast<int>(t.nodes.size()) - 1;
  }
  int constant(const std::string& num, const std::string& den = "1") {
    ExprNode n;
    n.num = num, n.den = den;
    return push(n);
  }
  int var(int i) {
    ExprNode n;
    n.op = ExprOp::var, n.var = i;
    return push(n);
  }
  int op(ExprOp o, std::vector<int> kids) {
    ExprNode n;
    n.op = o, n.kids = std::move(kids);
    return push(n);
  }
};

Ball known(const std::string& digits) {
  return Ball::from_string("[" + digits + " +/- " + kKnownRadius + "]");
}

/// f applied to the constant num/den, enclosed.
Ball unary(ExprOp f, const std::string& num, const std::string& den = "1") {
  Builder b;
  b.op(f, {b.constant(num, den)});
  return eval_ball(b.t, {});
}

TEST(ExprBall, ElementaryFunctionsEncloseTheirKnownValues) {
  // mpmath, mp.dps = 30: exp(1), expm1(-1/1000), log(2), tanh(1/2), cosh(1), sinh(1).
  EXPECT_TRUE(known("2.71828182845904523536028747135").contains(unary(ExprOp::exp, "1")));
  EXPECT_TRUE(
      known("-0.000999500166625008331944642832344").contains(unary(ExprOp::expm1, "-1", "1000")));
  EXPECT_FALSE(
      known("-0.000999500166625008331944642832344").contains(unary(ExprOp::exp, "-1", "1000")));
  EXPECT_TRUE(known("0.693147180559945309417232121458").contains(unary(ExprOp::log, "2")));
  EXPECT_TRUE(known("0.462117157260009758502318483644").contains(unary(ExprOp::tanh, "1", "2")));
  EXPECT_TRUE(known("1.54308063481524377847790562076").contains(unary(ExprOp::cosh, "1")));
  EXPECT_TRUE(known("1.1752011936438014568823818506").contains(unary(ExprOp::sinh, "1")));
}

TEST(ExprBall, ArithmeticAndPowersOfVariables) {
  // (x + 2) * y - exact at x = 1.5, y = -2: -7.
  Builder b;
  const int x = b.var(0), y = b.var(1);
  b.op(ExprOp::mul, {b.op(ExprOp::add, {x, b.constant("2")}), y});
  const Ball v = eval_ball(b.t, {Ball(1.5), Ball(-2.0)});
  EXPECT_TRUE(v.contains(-7.0));
  EXPECT_LT(v.radius(), 1e-25);
  // x^3 at 0.5 = 1/8, x^-2 at 0.25 = 16 (integer exponents, exact in Arb).
  Builder c;
  c.op(ExprOp::pow, {c.var(0), c.constant("3")});
  EXPECT_TRUE(eval_ball(c.t, {Ball(0.5)}).contains(0.125));
  Builder d;
  d.op(ExprOp::pow, {d.var(0), d.constant("-2")});
  EXPECT_TRUE(eval_ball(d.t, {Ball(0.25)}).contains(16.0));
  // Rational exponents: 2^(1/2) = sqrt 2, 7^(1/3) (mpmath, 30 digits).
  Builder e;
  e.op(ExprOp::pow, {e.var(0), e.constant("1", "2")});
  EXPECT_TRUE(known("1.41421356237309504880168872421").contains(eval_ball(e.t, {Ball(2.0)})));
  Builder f;
  f.op(ExprOp::pow, {f.var(0), f.constant("1", "3")});
  EXPECT_TRUE(known("1.91293118277238910119911683955").contains(eval_ball(f.t, {Ball(7.0)})));
  // The constant 1/7 as a ratio: 7 * (1/7) contains 1, 1/7 is not a double.
  Builder g;
  g.op(ExprOp::mul, {g.constant("7"), g.constant("1", "7")});
  EXPECT_TRUE(eval_ball(g.t, {}).contains(1.0));
}

TEST(ExprBall, EnclosesTheRangeOverABall) {
  // x * x - 3 x over x in [1, 2]: the true range is [-9/4, -2]; the ball must contain it.
  Builder b;
  const int x = b.var(0);
  b.op(ExprOp::add, {b.op(ExprOp::mul, {x, x}), b.op(ExprOp::mul, {b.constant("-3"), x})});
  const Ball v = eval_ball(b.t, {Ball::interval(1.0, 2.0)});
  EXPECT_LE(v.lower(), -2.25);
  EXPECT_GE(v.upper(), -2.0);
  EXPECT_TRUE(v.contains(-2.25) && v.contains(-2.0) && v.contains(-2.1));
}

TEST(ExprBall, PolesAndDomainEdgesGiveNoBound) {
  // log of a ball reaching 0, x^(1/2) of a negative ball, x^-1 at a ball containing 0.
  Builder a;
  a.op(ExprOp::log, {a.var(0)});
  EXPECT_FALSE(eval_ball(a.t, {Ball::interval(-1.0, 1.0)}).is_finite());
  Builder b;
  b.op(ExprOp::pow, {b.var(0), b.constant("1", "2")});
  EXPECT_FALSE(eval_ball(b.t, {Ball(-4.0)}).is_finite());
  Builder c;
  c.op(ExprOp::pow, {c.var(0), c.constant("-1")});
  EXPECT_FALSE(eval_ball(c.t, {Ball::interval(-0.5, 0.5)}).is_finite());
}

TEST(ExprBall, ExtendedBallsBoundTheApproachToAnOpenEnd) {
  // exp(1 - 1/w) * w over w in (0, 1/10]: the balls give no bound (1/w has a pole in the ball),
  // the extended balls an enclosure with upper end e^-9/10 = 1.23409804086679549...e-5 (mpmath),
  // every value > 0.
  Builder b;
  const int w = b.var(0);
  b.op(ExprOp::mul,
       {b.op(ExprOp::exp,
             {b.op(ExprOp::add, {b.constant("1"),
                                 b.op(ExprOp::mul, {b.constant("-1"),
                                                    b.op(ExprOp::pow, {w, b.constant("-1")})})})}),
        w});
  EXPECT_FALSE(eval_ball(b.t, {Ball::interval(0.0, 0.1)}).is_finite());
  const ExtBall v = eval_extended(b.t, {ExtBall::positive_var(0.0, 0.1)});
  ASSERT_TRUE(v.bounded());
  EXPECT_TRUE(v.positive);
  EXPECT_LE(v.lower(), 0.0);
  EXPECT_GE(v.upper(), 1.23409804086679549e-5);
  EXPECT_LT(v.upper(), 1.2341e-5);  // tight: not just "bounded"
  // The same tree at a point agrees with eval_ball.
  const ExtBall p = eval_extended(b.t, {ExtBall::of(Ball(0.05))});
  EXPECT_TRUE(p.ball().contains(eval_ball(b.t, {Ball(0.05)})));
  // 1/w itself over (0, 1/10]: the half-line [10, +inf).
  Builder c;
  c.op(ExprOp::pow, {c.var(0), c.constant("-1")});
  const ExtBall r = eval_extended(c.t, {ExtBall::positive_var(0.0, 0.1)});
  EXPECT_TRUE(r.above);
  EXPECT_FALSE(r.below);
  EXPECT_LE(r.lower(), 10.0);
  EXPECT_GE(r.lower(), 9.999);
  // A real power of an open end: w^(-8/7) over (0, 1/2] is [2^(8/7), +inf), > 0.
  Builder d;
  d.op(ExprOp::pow, {d.var(0), d.constant("-8", "7")});
  const ExtBall q = eval_extended(d.t, {ExtBall::positive_var(0.0, 0.5)});
  EXPECT_TRUE(q.above && q.positive);
  EXPECT_LE(q.lower(), 2.20817902734762467);  // 2^(8/7) = 2.2081790273476246752... (mpmath)
  EXPECT_GE(q.lower(), 2.208179);
}

TEST(ExprBall, ExtendedBallsKeepPolesWithoutBound) {
  // 1/x where 0 may be a value (x in [0, 1], not declared positive), and 1/(w - 1/2) with its
  // pole inside (0, 1]: no bound; log of [0, 1] likewise; tanh(1/w) over (0, 1] is in [-1, 1].
  Builder a;
  a.op(ExprOp::pow, {a.var(0), a.constant("-1")});
  EXPECT_FALSE(eval_extended(a.t, {ExtBall::of(Ball::interval(0.0, 1.0))}).bounded());
  EXPECT_FALSE(eval_extended(a.t, {ExtBall::of(Ball::interval(0.0, 1.0))}).ball().is_finite());
  Builder b;
  b.op(ExprOp::pow, {b.op(ExprOp::add, {b.var(0), b.constant("-1", "2")}), b.constant("-1")});
  const ExtBall p = eval_extended(b.t, {ExtBall::positive_var(0.0, 1.0)});
  EXPECT_TRUE(p.below && p.above);
  Builder c;
  c.op(ExprOp::log, {c.var(0)});
  EXPECT_TRUE(eval_extended(c.t, {ExtBall::of(Ball::interval(0.0, 1.0))}).below);
  Builder d;
  d.op(ExprOp::tanh, {d.op(ExprOp::pow, {d.var(0), d.constant("-1")})});
  const ExtBall t = eval_extended(d.t, {ExtBall::positive_var(0.0, 1.0)});
  ASSERT_TRUE(t.bounded());
  EXPECT_GE(t.lower(), 0.76);  // tanh(1) = 0.7615941559557648...
  EXPECT_LE(t.upper(), 1.0);
  EXPECT_THROW(ExtBall::positive_var(-1.0, 1.0), std::invalid_argument);
}

TEST(ExprBall, ExtendedProductsOfHalfLines) {
  // [0, 1] * [1, +inf) = [0, +inf); [-2, -1] * [1, +inf) = (-inf, -1]; [-1, 1] * [1, +inf): all.
  auto range = [](double lo, double hi) {  // [lo, hi] with exact ends
    ExtBall r;
    r.lo = Ball(lo);
    r.hi = Ball(hi);
    return r;
  };
  ExtBall h = range(1, 1);  // [1, +inf)
  h.above = h.positive = true;
  const ExtBall a = ext_mul(range(0, 1), h);
  EXPECT_TRUE(a.above && !a.below);
  EXPECT_EQ(a.lower(), 0.0);
  const ExtBall b = ext_mul(range(-2, -1), h);
  EXPECT_TRUE(b.below && !b.above && b.negative);
  EXPECT_EQ(b.upper(), -1.0);
  const ExtBall c = ext_mul(range(-1, 1), h);
  EXPECT_TRUE(c.below && c.above);
  // A range's ends stay exact where one ball would not: [1e150, 1e200] * [2, 3] is
  // [2e150, 3e200] with its lower end > 0, where one mid-radius ball of it reaches below 0.
  const ExtBall big = ext_mul(range(1e150, 1e200), range(2, 3));
  EXPECT_GE(big.lower(), 1.99e150);
  EXPECT_LE(big.lower(), 2e150);
  EXPECT_LT(Ball::interval(1e150, 1e200).lower(), 1e150);
  // [1, +inf) - 5 = [-4, +inf), not positive; -[1, +inf) = (-inf, -1].
  const ExtBall d = ext_add(h, ExtBall::of(Ball(-5)));
  EXPECT_TRUE(d.above && !d.positive);
  EXPECT_EQ(d.lower(), -4.0);
  const ExtBall e = ext_neg(h);
  EXPECT_TRUE(e.below && e.negative);
  EXPECT_EQ(e.upper(), -1.0);
}

TEST(ExprBall, MalformedTreesAreRefused) {
  ExprTree empty;  // root = -1
  EXPECT_THROW(eval_ball(empty, {}), std::invalid_argument);
  Builder b;
  b.var(3);
  EXPECT_THROW(eval_ball(b.t, {Ball(1.0)}), std::invalid_argument);  // no variable 3
  Builder c;
  c.op(ExprOp::exp, {});
  EXPECT_THROW(eval_ball(c.t, {}), std::invalid_argument);  // exp without its operand
  Builder d;
  d.op(ExprOp::add, {7});
  EXPECT_THROW(eval_ball(d.t, {}), std::invalid_argument);  // a kid that is not a node
}

TEST(ExprBall, ClaimFileFunctionsEncloseTheirKnownValues) {
  // mpmath, mp.dps = 30: sin(1), cos(1), tan(1), atan(1/2).
  EXPECT_TRUE(known("0.84147098480789650665250232163").contains(unary(ExprOp::sin, "1")));
  EXPECT_TRUE(known("0.540302305868139717400936607443").contains(unary(ExprOp::cos, "1")));
  EXPECT_TRUE(known("1.55740772465490223050697480746").contains(unary(ExprOp::tan, "1")));
  EXPECT_TRUE(known("0.463647609000806116214256231461").contains(unary(ExprOp::atan, "1", "2")));
  EXPECT_TRUE(known("0.428571428571428571428571428571").contains(unary(ExprOp::abs, "-3", "7")));
  Builder b;
  b.op(ExprOp::min, {b.var(0), b.constant("1", "2")});
  EXPECT_TRUE(eval_ball(b.t, {Ball(0.75)}) == Ball(0.5));
  EXPECT_TRUE(eval_ball(b.t, {Ball(0.25)}) == Ball(0.25));
  Builder m;
  m.op(ExprOp::max, {m.var(0), m.constant("1", "2")});
  EXPECT_TRUE(eval_ball(m.t, {Ball(0.75)}) == Ball(0.75));
}

TEST(ExprBall, ClaimFileFunctionsOnHalfLines) {
  const ExtBall line = ExtBall::whole();
  Builder a;
  a.op(ExprOp::abs, {a.var(0)});
  const ExtBall abs_line = eval_extended(a.t, {line});
  EXPECT_EQ(abs_line.lower(), 0.0);
  EXPECT_TRUE(abs_line.above);
  Builder t;
  t.op(ExprOp::atan, {t.var(0)});
  const ExtBall atan_line = eval_extended(t.t, {line});
  EXPECT_TRUE(atan_line.bounded());
  EXPECT_LT(atan_line.upper(), 1.5708);
  EXPECT_GT(atan_line.lower(), -1.5708);
  Builder s;
  s.op(ExprOp::sin, {s.var(0)});
  const ExtBall sin_line = eval_extended(s.t, {line});
  EXPECT_EQ(sin_line.lower(), -1.0);
  EXPECT_EQ(sin_line.upper(), 1.0);
  Builder m;
  m.op(ExprOp::min, {m.var(0), m.constant("1")});
  EXPECT_EQ(eval_extended(m.t, {line}).upper(), 1.0);
  EXPECT_TRUE(eval_extended(m.t, {line}).below);
}

TEST(ExprBall, ZeroToAPositivePowerIsZero) {
  // 0^(1/2) = 0 exactly: arb_pow alone gives no bound at an exact zero base.
  Builder b;
  b.op(ExprOp::pow, {b.var(0), b.constant("1", "2")});
  EXPECT_TRUE(eval_ball(b.t, {Ball(0)}) == Ball(0));
  EXPECT_FALSE(eval_ball(b.t, {Ball(-1)}).is_finite());
}

}  // namespace
}  // namespace ppfxt::proof
