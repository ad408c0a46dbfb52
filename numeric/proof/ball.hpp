// ppfxt::Ball: an RAII C++ wrapper around Arb's real ball arb_t (midpoint-radius interval,
// Arb 2.23), the rigorous scalar type of docs/design.md section 3. Every operation returns a ball
// that is guaranteed to contain the exact result for every real number in the operands' balls, so
// the lemmas/ templates instantiated with Ball give certified enclosures of the paper's formulas.
//
// Use with lemmas/: the elementary functions (sqrt, pow, exp, log, sin, cos, atan, sinh, cosh,
// tanh, abs) are hidden friends found by argument-dependent lookup; ScalarOps<Ball> (below)
// supplies pi, Gamma (arb_gamma) and max/min (arb_max/arb_min, enclosures of the max/min of the
// two balls' points).
//
// Precision: the working precision (bits of the midpoint arithmetic) is a thread-local setting,
// kDefaultPrecisionBits unless a BallPrecision scope sets another. It affects only how tight the
// enclosures are, never their correctness.
//
// Conversions: from any integer type and from double are exact (no rounding: Arb stores the
// value as the midpoint with radius 0) and implicit, so Ball + 1 and 0.5 * Ball work.
//
// Comparisons (<, <=, >, >=, ==, !=) are "certainly" predicates as Arb's arb_lt & co.: a < b is
// true only if every point of a is less than every point of b; a == b only for two exact equal
// balls; a != b only if the balls are disjoint. So !(a < b) does not mean a >= b.
//
// sqrt encloses sqrt(max(x, 0)) (arb_sqrtpos): in the lemmas/ formulas every sqrt argument is
// nonnegative in exact arithmetic, but its ball can dip below 0 (v*v of a ball around 0 is
// [-v^2/2, v^2] in midpoint-radius form), and plain arb_sqrt would then return an unbounded
// ball. Do not rely on sqrt to detect a negative argument.
//
// Throws: nothing except std::invalid_argument from from_string on text Arb cannot parse, and
// std::invalid_argument from BallPrecision on bits < 2.
#pragma once

#include <arb.h>

#include <concepts>
#include <iosfwd>
#include <string>

#include "lemmas/scalar.hpp"

namespace ppfxt {

/// Default working precision in bits: 256 bits (about 77 decimal digits) leave a wide margin
/// over the 50-digit recheck type, so Ball enclosures of a well-conditioned formula are tighter
/// than any mp50 comparison needs.
inline constexpr long kDefaultBallPrecisionBits = 256;

/// The current thread's working precision in bits.
long ball_precision();

/// RAII scope setting the thread's working precision; restores the previous one on exit.
class BallPrecision {
 public:
  explicit BallPrecision(long bits);
  ~BallPrecision();
  BallPrecision(const BallPrecision&) = delete;
  BallPrecision& operator=(const BallPrecision&) = delete;

 private:
  long saved_;
};

class Ball {
 public:
  Ball() { arb_init(x_); }  ///< exact zero
  template <std::integral I>
  Ball(I v) {  // NOLINT(google-explicit-constructor): exact, implicit on purpose
    arb_init(x_);
    if constexpr (std::is_signed_v<I>) {
      arb_set_si(x_, static_cast<slong>(v));
    } else {
      arb_set_ui(x_, static_cast<ulong>(v));
    }
  }
  Ball(double v) {  // NOLINT(google-explicit-constructor): exact, implicit on purpose
    arb_init(x_);
    arb_set_d(x_, v);
  }
  Ball(const Ball& o) {
    arb_init(x_);
    arb_set(x_, o.x_);
  }
  Ball(Ball&& o) noexcept {
    arb_init(x_);
    arb_swap(x_, o.x_);
  }
  Ball& operator=(const Ball& o) {
    if (this != &o) arb_set(x_, o.x_);
    return *this;
  }
  Ball& operator=(Ball&& o) noexcept {
    arb_swap(x_, o.x_);
    return *this;
  }
  ~Ball() { arb_clear(x_); }

  /// The smallest ball containing [lo, hi] (lo <= hi, both finite), at the current precision.
  static Ball interval(double lo, double hi);
  /// A ball containing the decimal number in `text` (e.g. "0.2576", "1e-3", "[3.14 +/- 0.01]");
  /// throws std::invalid_argument if Arb cannot parse it.
  static Ball from_string(const std::string& text);
  /// The exact ratio num/den enclosed at the current precision (den != 0).
  static Ball ratio(long num, long den);
  /// pi enclosed at the current precision.
  static Ball pi();
  /// A ball containing both a and b.
  static Ball hull(const Ball& a, const Ball& b);

  // Queries.
  double lower() const;     ///< a double <= every point of the ball (rounded outward)
  double upper() const;     ///< a double >= every point of the ball (rounded outward)
  double midpoint() const;  ///< the midpoint rounded to nearest
  double radius() const;    ///< a double >= the radius
  bool certainly_positive() const { return arb_is_positive(x_) != 0; }
  bool certainly_negative() const { return arb_is_negative(x_) != 0; }
  bool certainly_nonnegative() const { return arb_is_nonnegative(x_) != 0; }
  bool contains_zero() const { return arb_contains_zero(x_) != 0; }
  bool is_finite() const { return arb_is_finite(x_) != 0; }
  bool is_exact() const { return arb_is_exact(x_) != 0; }
  /// True if the exact real v lies in the ball.
  bool contains(double v) const;
  /// True if every point of `inner` lies in this ball.
  bool contains(const Ball& inner) const { return arb_contains(x_, inner.x_) != 0; }
  /// Arb's decimal form "[mid +/- rad]" with `digits` significant digits of the midpoint.
  std::string str(long digits = 20) const;
  /// The midpoint in decimal with `digits` significant digits, no radius (for reporting, or to
  /// hand a value to another number type).
  std::string midpoint_str(long digits = 20) const;

  arb_srcptr get() const { return x_; }
  arb_ptr get() { return x_; }

  Ball& operator+=(const Ball& o);
  Ball& operator-=(const Ball& o);
  Ball& operator*=(const Ball& o);
  Ball& operator/=(const Ball& o);

  friend Ball operator-(const Ball& a);
  friend Ball operator+(const Ball& a, const Ball& b);
  friend Ball operator-(const Ball& a, const Ball& b);
  friend Ball operator*(const Ball& a, const Ball& b);
  friend Ball operator/(const Ball& a, const Ball& b);

  friend bool operator<(const Ball& a, const Ball& b) { return arb_lt(a.x_, b.x_) != 0; }
  friend bool operator<=(const Ball& a, const Ball& b) { return arb_le(a.x_, b.x_) != 0; }
  friend bool operator>(const Ball& a, const Ball& b) { return arb_gt(a.x_, b.x_) != 0; }
  friend bool operator>=(const Ball& a, const Ball& b) { return arb_ge(a.x_, b.x_) != 0; }
  friend bool operator==(const Ball& a, const Ball& b) { return arb_eq(a.x_, b.x_) != 0; }
  friend bool operator!=(const Ball& a, const Ball& b) { return arb_ne(a.x_, b.x_) != 0; }

  friend Ball sqrt(const Ball& a);
  friend Ball pow(const Ball& base, const Ball& exponent);
  friend Ball pow(const Ball& base, int exponent);
  friend Ball exp(const Ball& a);
  friend Ball expm1(const Ball& a);
  friend Ball log(const Ball& a);
  friend Ball sin(const Ball& a);
  friend Ball cos(const Ball& a);
  friend Ball atan(const Ball& a);
  friend Ball sinh(const Ball& a);
  friend Ball cosh(const Ball& a);
  friend Ball tanh(const Ball& a);
  friend Ball abs(const Ball& a);
  friend Ball tgamma(const Ball& a);
  friend Ball max(const Ball& a, const Ball& b);
  friend Ball min(const Ball& a, const Ball& b);

  friend std::ostream& operator<<(std::ostream& os, const Ball& b);

 private:
  arb_t x_;
};

/// pi, Gamma and max/min for the lemmas/ templates (defined in ball.cpp through the hidden
/// friends above).
template <>
struct ScalarOps<Ball> {
  static Ball pi();
  static Ball tgamma(const Ball& x);
  static Ball max(const Ball& a, const Ball& b);
  static Ball min(const Ball& a, const Ball& b);
};

}  // namespace ppfxt
