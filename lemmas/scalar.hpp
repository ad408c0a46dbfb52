// The number types every formula in lemmas/ is instantiated with, and the few operations that
// cannot be reached by argument-dependent lookup alone.
//
// Formulas in lemmas/ are function templates over a scalar type T and call elementary functions
// unqualified (sqrt, pow, exp, log, sin, cos, atan, sinh, cosh, tanh, abs): the using-declarations
// below make std:: visible for double, and argument-dependent lookup finds the overloads of
// boost::multiprecision (mp50), of ppfxt::Ball (numeric/proof/ball.hpp) and of GiNaC::ex
// (symbolic/). What ADL cannot give (pi, Gamma, max/min of a type without a total order) goes
// through ScalarOps<T>, which numeric/proof/ball.hpp specialises for Ball.
#pragma once

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>

namespace ppfxt {

/// The >= 50-digit type used for every high-precision recheck (50 decimal digits, no expression
/// templates, header-only).
using mp50 = boost::multiprecision::cpp_bin_float_50;

/// Operations the formulas need that argument-dependent lookup cannot supply uniformly.
/// Specialise for a new scalar type (numeric/proof/ball.hpp does so for ppfxt::Ball).
template <class T>
struct ScalarOps {
  static T pi() { return boost::math::constants::pi<T>(); }
  static T tgamma(const T& x) { return boost::math::tgamma(x); }
  static T max(const T& a, const T& b) { return a < b ? b : a; }
  static T min(const T& a, const T& b) { return b < a ? b : a; }
};

template <>
struct ScalarOps<double> {
  static double pi() { return boost::math::constants::pi<double>(); }
  static double tgamma(double x) { return std::tgamma(x); }
  static double max(double a, double b) { return std::max(a, b); }
  static double min(double a, double b) { return std::min(a, b); }
};

namespace lemmas {
using std::abs;
using std::atan;
using std::cos;
using std::cosh;
using std::exp;
using std::log;
using std::pow;
using std::sin;
using std::sinh;
using std::sqrt;
using std::tanh;

template <class T>
T pi() {
  return ScalarOps<T>::pi();
}
template <class T>
T gamma_fn(const T& x) {
  return ScalarOps<T>::tgamma(x);
}
template <class T>
T max_of(const T& a, const T& b) {
  return ScalarOps<T>::max(a, b);
}
template <class T>
T min_of(const T& a, const T& b) {
  return ScalarOps<T>::min(a, b);
}
}  // namespace lemmas
}  // namespace ppfxt
