#include "numeric/proof/ball.hpp"

#include <arb_hypgeom.h>

#include <cmath>
#include <memory>
#include <ostream>
#include <stdexcept>

namespace ppfxt {

namespace {
thread_local long t_precision = kDefaultBallPrecisionBits;

/// The smallest precision Arb accepts for meaningful arithmetic.
constexpr long kMinPrecisionBits = 2;

struct ArfHolder {
  arf_t v;
  ArfHolder() { arf_init(v); }
  ~ArfHolder() { arf_clear(v); }
  ArfHolder(const ArfHolder&) = delete;
  ArfHolder& operator=(const ArfHolder&) = delete;
};
}  // namespace

long ball_precision() { return t_precision; }

BallPrecision::BallPrecision(long bits) : saved_(t_precision) {
  if (bits < kMinPrecisionBits) {
    throw std::invalid_argument("BallPrecision: bits must be >= 2; got " + std::to_string(bits));
  }
  t_precision = bits;
}
BallPrecision::~BallPrecision() { t_precision = saved_; }

Ball Ball::interval(double lo, double hi) {
  ArfHolder a, b;
  arf_set_d(a.v, lo);
  arf_set_d(b.v, hi);
  Ball r;
  arb_set_interval_arf(r.x_, a.v, b.v, t_precision);
  return r;
}

Ball Ball::from_string(const std::string& text) {
  Ball r;
  if (arb_set_str(r.x_, text.c_str(), t_precision) != 0) {
    throw std::invalid_argument("Ball::from_string: '" + text + "' is not a number");
  }
  return r;
}

Ball Ball::ratio(long num, long den) {
  Ball r(num);
  arb_div_si(r.x_, r.x_, den, t_precision);
  return r;
}

Ball Ball::pi() {
  Ball r;
  arb_const_pi(r.x_, t_precision);
  return r;
}

Ball Ball::hull(const Ball& a, const Ball& b) {
  Ball r;
  arb_union(r.x_, a.x_, b.x_, t_precision);
  return r;
}

double Ball::lower() const {
  ArfHolder a;
  arb_get_lbound_arf(a.v, x_, t_precision);
  return arf_get_d(a.v, ARF_RND_FLOOR);
}

double Ball::upper() const {
  ArfHolder a;
  arb_get_ubound_arf(a.v, x_, t_precision);
  return arf_get_d(a.v, ARF_RND_CEIL);
}

double Ball::midpoint() const { return arf_get_d(arb_midref(x_), ARF_RND_NEAR); }

double Ball::radius() const { return mag_get_d(arb_radref(x_)); }

bool Ball::contains(double v) const {
  ArfHolder a;
  arf_set_d(a.v, v);
  return arb_contains_arf(x_, a.v) != 0;
}

std::string Ball::str(long digits) const {
  std::unique_ptr<char, void (*)(char*)> s(arb_get_str(x_, digits, 0),
                                           [](char* p) { flint_free(p); });
  return std::string(s.get());
}

std::string Ball::midpoint_str(long digits) const {
  std::unique_ptr<char, void (*)(char*)> s(arb_get_str(x_, digits, ARB_STR_NO_RADIUS),
                                           [](char* p) { flint_free(p); });
  return std::string(s.get());
}

Ball& Ball::operator+=(const Ball& o) {
  arb_add(x_, x_, o.x_, t_precision);
  return *this;
}
Ball& Ball::operator-=(const Ball& o) {
  arb_sub(x_, x_, o.x_, t_precision);
  return *this;
}
Ball& Ball::operator*=(const Ball& o) {
  arb_mul(x_, x_, o.x_, t_precision);
  return *this;
}
Ball& Ball::operator/=(const Ball& o) {
  arb_div(x_, x_, o.x_, t_precision);
  return *this;
}

Ball operator-(const Ball& a) {
  Ball r;
  arb_neg(r.x_, a.x_);
  return r;
}
Ball operator+(const Ball& a, const Ball& b) {
  Ball r;
  arb_add(r.x_, a.x_, b.x_, t_precision);
  return r;
}
Ball operator-(const Ball& a, const Ball& b) {
  Ball r;
  arb_sub(r.x_, a.x_, b.x_, t_precision);
  return r;
}
Ball operator*(const Ball& a, const Ball& b) {
  Ball r;
  arb_mul(r.x_, a.x_, b.x_, t_precision);
  return r;
}
Ball operator/(const Ball& a, const Ball& b) {
  Ball r;
  arb_div(r.x_, a.x_, b.x_, t_precision);
  return r;
}

#define PPFXT_BALL_UNARY(name, arbfn) \
  Ball name(const Ball& a) {          \
    Ball r;                           \
    arbfn(r.x_, a.x_, t_precision);   \
    return r;                         \
  }
PPFXT_BALL_UNARY(sqrt, arb_sqrtpos)  // see ball.hpp: sqrt of the nonnegative part
PPFXT_BALL_UNARY(exp, arb_exp)
PPFXT_BALL_UNARY(expm1, arb_expm1)
PPFXT_BALL_UNARY(log, arb_log)
PPFXT_BALL_UNARY(sin, arb_sin)
PPFXT_BALL_UNARY(cos, arb_cos)
PPFXT_BALL_UNARY(atan, arb_atan)
PPFXT_BALL_UNARY(sinh, arb_sinh)
PPFXT_BALL_UNARY(cosh, arb_cosh)
PPFXT_BALL_UNARY(tanh, arb_tanh)
PPFXT_BALL_UNARY(tgamma, arb_gamma)
#undef PPFXT_BALL_UNARY

Ball abs(const Ball& a) {
  Ball r;
  arb_abs(r.x_, a.x_);
  return r;
}

Ball pow(const Ball& base, const Ball& exponent) {
  Ball r;
  arb_pow(r.x_, base.x_, exponent.x_, t_precision);
  return r;
}

Ball pow(const Ball& base, int exponent) {
  Ball r;
  if (exponent >= 0) {
    arb_pow_ui(r.x_, base.x_, static_cast<ulong>(exponent), t_precision);
  } else {
    arb_pow_ui(r.x_, base.x_, static_cast<ulong>(-static_cast<long>(exponent)), t_precision);
    arb_inv(r.x_, r.x_, t_precision);
  }
  return r;
}

Ball max(const Ball& a, const Ball& b) {
  Ball r;
  arb_max(r.x_, a.x_, b.x_, t_precision);
  return r;
}
Ball min(const Ball& a, const Ball& b) {
  Ball r;
  arb_min(r.x_, a.x_, b.x_, t_precision);
  return r;
}

std::ostream& operator<<(std::ostream& os, const Ball& b) { return os << b.str(); }

Ball ScalarOps<Ball>::pi() { return Ball::pi(); }
Ball ScalarOps<Ball>::tgamma(const Ball& x) { return ppfxt::tgamma(x); }
Ball ScalarOps<Ball>::max(const Ball& a, const Ball& b) { return ppfxt::max(a, b); }
Ball ScalarOps<Ball>::min(const Ball& a, const Ball& b) { return ppfxt::min(a, b); }

}  // namespace ppfxt
