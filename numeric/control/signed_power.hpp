// Real powers of odd-denominator rationals, the paper's convention for the exponents of
// (29), (35), (36) and (37): for r = r2/r1 with r1 odd, x^r is the real r1-th root raised to r2,
//   x^r = sign(x)^r2 |x|^r,
// so an odd numerator (p = 3/5, q = 5/3, 1 + 2p = 11/5) gives sign(x)|x|^r (the "sig" form) and an
// even numerator (2 + 2p = 16/5) gives |x|^r. The differentiator's sig(x)^a (34) is always the
// odd form, whatever a is.
// Hot path: noexcept, no allocation; std::pow is only ever called on |x| >= 0 (DESIGN.md section
// 2). Preconditions (checked by make_signed_power): r > 0 and r1 odd; throws std::invalid_argument.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "lemmas/rational.hpp"

namespace ppfxt::numeric {

/// x -> x^r for an exact positive rational r with odd denominator.
struct SignedPower {
  double exponent = 1;        ///< r as a double (nearest to the exact ratio)
  bool odd_numerator = true;  ///< true: sign(x)|x|^r; false: |x|^r

  double operator()(double x) const noexcept {
    const double y = std::pow(std::fabs(x), exponent);
    return (odd_numerator && x < 0) ? -y : y;
  }
};

/// x^a and x^b of the same base with one logarithm: |x|^r = exp(r ln|x|) (two exp and one log
/// instead of two pow; relative error a few ulps times |r ln|x||, far below the step's own).
inline void signed_power_pair(double x, const SignedPower& a, const SignedPower& b, double& xa,
                              double& xb) noexcept {
  const double ax = std::fabs(x);
  if (!(ax > 0) || !std::isfinite(ax)) {  // 0 (and inf/NaN, passed on for the status check)
    xa = a(x);
    xb = b(x);
    return;
  }
  const double l = std::log(ax);
  const double ya = std::exp(a.exponent * l), yb = std::exp(b.exponent * l);
  xa = (a.odd_numerator && x < 0) ? -ya : ya;
  xb = (b.odd_numerator && x < 0) ? -yb : yb;
}

/// Builds x^r for r = num/den; throws std::invalid_argument naming `name` unless den is odd.
inline SignedPower make_signed_power(const lemmas::Ratio& r, const std::string& name) {
  if (r.den % 2 == 0) {
    throw std::invalid_argument(name + " = " + r.str() +
                                " needs an odd denominator (x^r must be real for x < 0)");
  }
  return SignedPower{r.value<double>(), r.num % 2 != 0};
}

/// sig(x)^a = sign(x)|x|^a, a > 0 (34).
inline double sig_pow(double x, double a) noexcept {
  const double y = std::pow(std::fabs(x), a);
  return x < 0 ? -y : y;
}

}  // namespace ppfxt::numeric
