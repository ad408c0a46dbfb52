// Real powers with odd-denominator rational exponents, the paper's convention for the exponents of
// (29), (35), (36) and (37): for r = r2/r1 with r1 odd, x^r is the real r1-th root raised to r2,
// clang-format off
//   x^r = sign(x)^r2 |x|^r,
// clang-format on
// so an odd numerator (p = 3/5, q = 5/3, 1 + 2p = 11/5) gives sign(x)|x|^r (the "sig" form) and an
// even numerator (2 + 2p = 16/5) gives |x|^r.
//
// One hook for every scalar type, SignedPowerOps<T> (specialise it for a new type):
//   - numeric types (double, mp50; is_numeric_scalar_v): pow(|x|, r) with the sign applied, so pow
//     is only ever called on |x| >= 0;
//   - every other type (GiNaC::ex): the formal power pow(x, r), the object the paper's proof
//     differentiates (d/dx x^r = r x^(r-1), x x^r = x^(r+1)); the parity of r2 is not used.
// The double specialisation computes a pair x^a, x^b of one base with one shared logarithm (hot
// path: noexcept, no allocation, no pow on a negative base).
// Preconditions: r > 0 with an odd denominator (make_signed_power checks it and throws
// std::invalid_argument naming the exponent); nothing is checked on the hot path.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "lemmas/rational.hpp"
#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

/// Types with real values and a total order (double, mp50): sign(x)|x|^r can be evaluated. Other
/// scalar types (GiNaC::ex) get the formal power. A numeric type of several values (the lanes of
/// numeric/control/lane_step_isa.cpp) specialises it to true and SignedPowerOps for itself.
template <class T>
inline constexpr bool is_numeric_scalar_v =
    std::is_floating_point_v<T> || boost::multiprecision::is_number<T>::value;

/// sgn(x): 1, -1 or 0 (numeric types; a lane type of several values overloads it, found by
/// argument-dependent lookup).
template <class T>
T sign_of(const T& x) noexcept(std::is_floating_point_v<T>) {
  return x > 0 ? T(1) : (x < 0 ? T(-1) : T(0));
}

/// x -> x^r for a positive rational r with odd denominator, in the convention above.
template <class T>
struct SignedPower {
  T exponent = T(1);          ///< r (for double: the nearest double to the exact ratio)
  bool odd_numerator = true;  ///< numeric types: true gives sign(x)|x|^r, false |x|^r
  /// r = num/den exactly, when known (make_signed_power); 0/0 otherwise. A hook may use it (the
  /// lane type's shared root of two powers); the double and formal hooks do not.
  std::int64_t num = 0, den = 0;

  T operator()(const T& x) const noexcept(std::is_floating_point_v<T>);
};

/// The hook: x^r, the pair x^a, x^b of one base, and |x|^(r+1) from x^r.
template <class T>
struct SignedPowerOps {
  static T pow1(const T& x, const SignedPower<T>& r) {
    if constexpr (is_numeric_scalar_v<T>) {
      const T y = pow(abs(x), r.exponent);
      return (r.odd_numerator && x < 0) ? T(-y) : y;
    } else {
      return pow(x, r.exponent);
    }
  }
  static void pow2(const T& x, const SignedPower<T>& a, const SignedPower<T>& b, T& xa, T& xb) {
    xa = pow1(x, a);
    xb = pow1(x, b);
  }
  /// |x|^(r+1) (an even power when r's numerator is odd) from x_r = x^r.
  static T abs_pow_plus_one(const T& x, const T& x_r, const SignedPower<T>& r) {
    if constexpr (is_numeric_scalar_v<T>) {
      return abs(x) * abs(x_r);
    } else {
      return pow(x, r.exponent + T(1));
    }
  }
};

/// double: the hot path of the controller step.
template <>
struct SignedPowerOps<double> {
  static double pow1(double x, const SignedPower<double>& r) noexcept {
    const double y = std::pow(std::fabs(x), r.exponent);
    return (r.odd_numerator && x < 0) ? -y : y;
  }
  /// x^a and x^b with one logarithm: |x|^r = exp(r ln|x|) (two exp and one log instead of two
  /// pow; relative error a few ulps times |r ln|x||, far below the controller step's own).
  static void pow2(double x, const SignedPower<double>& a, const SignedPower<double>& b, double& xa,
                   double& xb) noexcept {
    const double ax = std::fabs(x);
    if (!(ax > 0) || !std::isfinite(ax)) {  // 0 (and inf/NaN, passed on for the status check)
      xa = pow1(x, a);
      xb = pow1(x, b);
      return;
    }
    const double l = std::log(ax);
    const double ya = std::exp(a.exponent * l), yb = std::exp(b.exponent * l);
    xa = (a.odd_numerator && x < 0) ? -ya : ya;
    xb = (b.odd_numerator && x < 0) ? -yb : yb;
  }
  static double abs_pow_plus_one(double x, double x_r, const SignedPower<double>&) noexcept {
    return std::fabs(x) * std::fabs(x_r);
  }
};

template <class T>
T SignedPower<T>::operator()(const T& x) const noexcept(std::is_floating_point_v<T>) {
  return SignedPowerOps<T>::pow1(x, *this);
}

/// x^a and x^b of the same base (for double with one shared logarithm).
template <class T>
void signed_power_pair(const T& x, const SignedPower<T>& a, const SignedPower<T>& b, T& xa,
                       T& xb) noexcept(std::is_floating_point_v<T>) {
  SignedPowerOps<T>::pow2(x, a, b, xa, xb);
}

/// |x|^(r+1) from x_r = x^r: |x| |x^r| for numeric types, the formal x^(r+1) otherwise.
template <class T>
T abs_pow_plus_one(const T& x, const T& x_r,
                   const SignedPower<T>& r) noexcept(std::is_floating_point_v<T>) {
  return SignedPowerOps<T>::abs_pow_plus_one(x, x_r, r);
}

/// x^r for r = num/den (exponent num/den computed in T); throws std::invalid_argument naming
/// `name` unless den is odd (x^r must be real for x < 0).
template <class T>
SignedPower<T> make_signed_power(const Ratio& r, const std::string& name) {
  if (r.den % 2 == 0) {
    throw std::invalid_argument(name + " = " + r.str() +
                                " needs an odd denominator (x^r must be real for x < 0)");
  }
  return SignedPower<T>{r.value<T>(), r.num % 2 != 0, r.num, r.den};
}

}  // namespace ppfxt::lemmas
