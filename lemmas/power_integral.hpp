// Definite integrals of 1 / (c1 V^p + c2 V^q), c1, c2 > 0, 0 < p < 1 < q, the quantity every
// settling bound of Lemmas 1-4 is made of:
//   head(X) = int_0^X dV / (c1 V^p + c2 V^q)     (I_ef(x) - I_ef(0) of (15) with X = x^(p1 q1))
//   tail(R) = int_R^inf dV / (c1 V^p + c2 V^q)   (the branch (6)/(7) integrated down to R)
// Both are mapped onto smooth integrals over [0, 1] (no endpoint singularity):
//   head(X) = X^(1-p)/(1-p) int_0^1 du / (c1 + c2 X^(q-p) u^((q-p)/(1-p)))
//   tail(R) = R^(1-q)/(q-1) int_0^1 du / (c2 + c1 R^(p-q) u^((q-p)/(q-1)))
// and evaluated with Boost.Math tanh-sinh quadrature in the scalar type T (double or mp50).
// Preconditions: c1, c2 > 0, 0 < p < 1 < q, X >= 0, R > 0. Throws std::domain_error if the
// quadrature does not reach its tolerance.
#pragma once

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <limits>
#include <stdexcept>

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

/// Termination tolerance handed to tanh-sinh: sqrt(epsilon of T). The estimate it compares is the
/// difference between successive levels; tanh-sinh converges doubly exponentially, so the error
/// left is of the order of the square of that estimate, i.e. a few epsilons (the tests measure it
/// against closed forms: Lemma 2's arctan and the Gamma integral of (5)).
template <class T>
T power_integral_tolerance() {
  return sqrt(std::numeric_limits<T>::epsilon());
}

/// int_0^1 du / (A + B u^k), A > 0, B >= 0, k > 0. Where B >> A the integrand falls off inside a
/// layer of width (A/B)^(1/k) near u = 0; the interval is split there once the layer is thinner
/// than kLayerSplitWidth (a wider layer is resolved by tanh-sinh unaided).
template <class T>
T inverse_binomial_integral(const T& A, const T& B, const T& k) {
  // integrate() is not const in Boost 1.74 (abscissas grow lazily): one integrator per thread.
  thread_local boost::math::quadrature::tanh_sinh<T> integrator;
  auto f = [&](const T& u) { return T(1) / (A + B * pow(u, k)); };
  const T tol = power_integral_tolerance<T>();
  auto integrate = [&](const T& lo, const T& hi) {
    T err(0), l1(0);
    const T v = integrator.integrate(f, lo, hi, tol, &err, &l1);
    // Boost 1.74 reports a finite-interval error in the units of [-1, 1] (l1 is scaled, err is
    // not): scale it by the half-width before comparing.
    err *= (hi - lo) / T(2);
    if (!(err <= tol * T(16) * l1)) {
      throw std::domain_error("power_integral: tanh-sinh quadrature did not converge");
    }
    return v;
  };
  constexpr double kLayerSplitWidth = 0.25;
  const T layer = pow(A / B, T(1) / k);
  if (layer < T(kLayerSplitWidth)) return integrate(T(0), layer) + integrate(layer, T(1));
  return integrate(T(0), T(1));
}

/// head(X) = int_0^X dV / (c1 V^p + c2 V^q).
template <class T>
T power_integral_head(const T& c1, const T& c2, const T& p, const T& q, const T& X) {
  if (!(X > T(0))) return T(0);
  return pow(X, T(1) - p) / (T(1) - p) *
         inverse_binomial_integral(c1, c2 * pow(X, q - p), (q - p) / (T(1) - p));
}

/// tail(R) = int_R^inf dV / (c1 V^p + c2 V^q).
template <class T>
T power_integral_tail(const T& c1, const T& c2, const T& p, const T& q, const T& R) {
  return pow(R, T(1) - q) / (q - T(1)) *
         inverse_binomial_integral(c2, c1 * pow(R, p - q), (q - p) / (q - T(1)));
}

}  // namespace ppfxt::lemmas
