// Forward-mode dual numbers over Arb balls, and the mean-value enclosure built on them: the
// slope enclosure g'(X) of a lemmas/ template evaluated on DualBall gives
// g(X) in g(m) + g'(X)(X - m), whose overestimate near a maximum is second order in the box width
// (the plain ball evaluation's is first order). Used by the Remark 1 certificate
// (numeric/claims/certified.cpp). No throws beyond Arb's allocation failures.
#pragma once

#include "lemmas/scalar.hpp"
#include "numeric/proof/ball.hpp"

namespace ppfxt::numeric::detail {

/// Forward-mode derivative over balls: value and derivative enclosures, enough of the scalar
/// interface for the lemmas/ gap templates and the PFs (+ - * /, abs, sqrt, exp, log, pow, cosh,
/// sinh, construction from numbers). Used for the mean-value form g(X) in g(m) + g'(X)(X - m),
/// whose overestimate near a maximum is second order in the box width (the plain ball
/// evaluation's is first order): the Lemma 8 supremum is narrowed to 1e-11 with a few hundred
/// boxes, and Remark 1 on q <= 20 (where T1/T2 comes within 0.003 of 1) is decided in ~1e5 boxes
/// instead of not at all in 1e6; and for dK/dt, eta1, eta2 of `ppfxt eta` (eta_ball).
struct DualBall {
  Ball v, d;
  DualBall() = default;
  DualBall(int x) : v(x), d(0) {}     // NOLINT(google-explicit-constructor)
  DualBall(double x) : v(x), d(0) {}  // NOLINT(google-explicit-constructor)
  explicit DualBall(const Ball& constant) : v(constant), d(0) {}
  DualBall(Ball value, Ball deriv) : v(std::move(value)), d(std::move(deriv)) {}
  friend DualBall operator+(const DualBall& a, const DualBall& b) { return {a.v + b.v, a.d + b.d}; }
  friend DualBall operator-(const DualBall& a, const DualBall& b) { return {a.v - b.v, a.d - b.d}; }
  friend DualBall operator-(const DualBall& a) { return {-a.v, -a.d}; }
  friend DualBall operator*(const DualBall& a, const DualBall& b) {
    return {a.v * b.v, a.d * b.v + a.v * b.d};
  }
  friend DualBall operator/(const DualBall& a, const DualBall& b) {
    const Ball q = a.v / b.v;
    return {q, (a.d - q * b.d) / b.v};
  }
  friend DualBall abs(const DualBall& a) {
    if (a.v.certainly_nonnegative()) return a;
    if (a.v.certainly_negative()) return -a;
    return {abs(a.v), a.d * Ball::interval(-1, 1)};  // |x|' in [-1, 1]
  }
  friend DualBall sqrt(const DualBall& a) {
    const Ball s = sqrt(a.v);
    return {s, a.d / (2 * s)};
  }
  friend DualBall exp(const DualBall& a) {
    const Ball e = exp(a.v);
    return {e, e * a.d};
  }
  friend DualBall log(const DualBall& a) { return {log(a.v), a.d / a.v}; }
  friend DualBall cosh(const DualBall& a) { return {cosh(a.v), sinh(a.v) * a.d}; }
  friend DualBall sinh(const DualBall& a) { return {sinh(a.v), cosh(a.v) * a.d}; }
  friend DualBall pow(const DualBall& a, const DualBall& b) {
    const Ball v = pow(a.v, b.v);
    return {v, v * (b.d * log(a.v) + b.v * a.d / a.v)};
  }
};

/// Gamma with derivative Gamma(x) psi(x) x' (arb_digamma).
inline DualBall dual_gamma(const DualBall& a) {
  const Ball g = ScalarOps<Ball>::tgamma(a.v);
  Ball psi;
  arb_digamma(psi.get(), a.v.get(), ball_precision());
  return {g, g * psi * a.d};
}
/// max of two functions: where the order is not certain, the slope of max(f, g) between two
/// points lies in the hull of the two slopes (Lebourg's mean value theorem for the Clarke
/// gradient), so the hull of the derivative enclosures is a valid slope enclosure.
inline DualBall dual_max(const DualBall& a, const DualBall& b) {
  if (a.v > b.v) return a;
  if (b.v > a.v) return b;
  return {ScalarOps<Ball>::max(a.v, b.v), Ball::hull(a.d, b.d)};
}
inline DualBall dual_min(const DualBall& a, const DualBall& b) {
  if (a.v < b.v) return a;
  if (b.v < a.v) return b;
  return {ScalarOps<Ball>::min(a.v, b.v), Ball::hull(a.d, b.d)};
}

}  // namespace ppfxt::numeric::detail

namespace ppfxt {
template <>
struct ScalarOps<numeric::detail::DualBall> {
  using D = numeric::detail::DualBall;
  static D pi() { return {Ball::pi(), Ball(0)}; }
  static D tgamma(const D& x) { return numeric::detail::dual_gamma(x); }
  static D max(const D& a, const D& b) { return numeric::detail::dual_max(a, b); }
  static D min(const D& a, const D& b) { return numeric::detail::dual_min(a, b); }
};
}  // namespace ppfxt

namespace ppfxt::numeric {

/// The tighter of the plain ball evaluation and the mean-value form of f on the ball x.
template <class F>
Ball mean_value_enclosure(const F& f, const Ball& x) {
  const Ball plain = f(x);
  if (x.is_exact()) return plain;
  const Ball mid(x.midpoint());
  const Ball slope = f(detail::DualBall(x, Ball(1))).d;
  const Ball mvf = f(detail::DualBall(mid, Ball(0))).v + slope * (x - mid);
  return mvf.is_finite() && mvf.upper() < plain.upper() ? mvf : plain;
}

}  // namespace ppfxt::numeric
