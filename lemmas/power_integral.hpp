// Definite integrals of 1 / (c1 V^p + c2 V^q), c1, c2 > 0, 0 < p < 1 < q, the quantity every
// settling bound of Lemmas 1-4 is made of:
//   head(X) = int_0^X dV / (c1 V^p + c2 V^q)     (I_ef(x) - I_ef(0) of (15) with X = x^(p1 q1))
//   tail(R) = int_R^inf dV / (c1 V^p + c2 V^q)   (the branch (6)/(7) integrated down to R)
// Both are mapped onto smooth integrals over [0, 1] (no endpoint singularity):
//   head(X) = X^(1-p)/(1-p) int_0^1 du / (c1 + c2 X^(q-p) u^((q-p)/(1-p)))
//   tail(R) = R^(1-q)/(q-1) int_0^1 du / (c2 + c1 R^(p-q) u^((q-p)/(q-1)))
// and evaluated with Boost.Math tanh-sinh quadrature in the scalar type T (double or mp50).
// Preconditions: c1, c2 > 0, 0 < p < 1 < q, X >= 0, R >= 0. Throws std::domain_error if the
// quadrature does not reach its tolerance.
//
// Log-space form for the whole parameter domain (power_integral_log_*; T = mp50): with
// w = e^s = (c2/c1) V^(q-p) and l = (1-p)/(q-p), m = 1 - l = (q-1)/(q-p),
// clang-format off
//   int_a^b dV / (c1 V^p + c2 V^q) = C (J(l, S(b)) - J(l, S(a))),
//   C = (c1/c2)^l / (c1 (q-p)),   S(V) = ln(c2/c1) + (q-p) ln V,
//   J(l, S) = int_{-inf}^S e^{l s} / (1 + e^s) ds   (an incomplete Beta function),
//   J(l, +inf) = pi / sin(pi l),   int_S^inf e^{l s}/(1 + e^s) ds = J(m, -S).
// J is evaluated without cancellation (every subtraction below loses at most a factor 3):
//   S <= 0:  J = e^{lS}/l (1 - r),  r = l e^S int_0^1 u^l / (1 + e^S u) du  (0 <= r <= 1/2),
//   S > 0:   J = (1 - r(0))/l - expm1(-m S)/m - int_{e^-S}^1 u^m / (1 + u) du.
// clang-format on
// Every argument and result is a logarithm (ln V, ln c1, ...), so V, R6 = (.)^(1/p) and the
// bounds themselves may lie far outside the double range; l and m are passed separately, each
// from exactly computed complements 1 - p, q - 1, q - p, so neither loses digits as p -> 1 or
// q -> 1.
#pragma once

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/special_functions/expm1.hpp>
#include <limits>
#include <stdexcept>

#include "lemmas/lemma1.hpp"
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

/// int_0^1 du / (A + B u^k), A > 0, B >= 0, k > 0. The integrand falls from 1/A to 1/(A + B)
/// around u* = (A/B)^(1/k) within a relative width ~1/k: for B >> A that is a thin layer near 0,
/// for large k (p -> 1 in head, q -> 1 in tail: k = 2901 for p = 0.99, q = 30) a near-step at
/// u* inside (0, 1). The interval is split at u* whenever 0 < u* < 1, so the transition sits at
/// an endpoint, where tanh-sinh clusters its nodes double-exponentially.
template <class T>
T inverse_binomial_integral(const T& A, const T& B, const T& k) {
  // integrate() is not const in Boost 1.74 (abscissas grow lazily): one integrator per thread.
  thread_local boost::math::quadrature::tanh_sinh<T> integrator;
  const T tol = power_integral_tolerance<T>();
  // Each piece [lo, hi] is mapped onto [0, 1]: Boost's error estimate on a short interval is
  // not scaled by its length (on [0, 1e-4] it came out 1e4 times the true error and failed the
  // convergence test below), on [0, 1] it is.
  auto integrate = [&](const T& lo, const T& hi) {
    const T width = hi - lo;
    auto f = [&](const T& t) { return width / (A + B * pow(lo + width * t, k)); };
    T err(0), l1(0);
    const T v = integrator.integrate(f, T(0), T(1), tol, &err, &l1);
    if (!(err <= tol * T(16) * l1)) {
      throw std::domain_error("power_integral: tanh-sinh quadrature did not converge");
    }
    return v;
  };
  const T layer = pow(A / B, T(1) / k);
  if (layer > T(0) && layer < T(1)) return integrate(T(0), layer) + integrate(layer, T(1));
  return integrate(T(0), T(1));
}

/// head(X) = int_0^X dV / (c1 V^p + c2 V^q).
template <class T>
T power_integral_head(const T& c1, const T& c2, const T& p, const T& q, const T& X) {
  if (!(X > T(0))) return T(0);
  return pow(X, T(1) - p) / (T(1) - p) *
         inverse_binomial_integral(c1, c2 * pow(X, q - p), (q - p) / (T(1) - p));
}

/// tail(R) = int_R^inf dV / (c1 V^p + c2 V^q). Below the crossover level V* = (c1/c2)^(1/(q-p))
/// (where c1 V^p = c2 V^q) it is evaluated as full - head(R), with the closed form (9) for the
/// full integral: the substitution above would need R^(p-q), which overflows for tiny R (and R
/// itself may underflow to 0, e.g. R6 = (mu3/((1-tau) mu1))^(1/p) for p -> 0).
template <class T>
T power_integral_tail(const T& c1, const T& c2, const T& p, const T& q, const T& R) {
  const T crossover = pow(c1 / c2, T(1) / (q - p));
  if (R < crossover) {
    return full_integral_reflection(c1, c2, p, q) - power_integral_head(c1, c2, p, q, R);
  }
  return pow(R, T(1) - q) / (q - T(1)) *
         inverse_binomial_integral(c2, c1 * pow(R, p - q), (q - p) / (q - T(1)));
}

/// The exponents of the log-space form, each from exactly computed differences.
template <class T>
struct PowerExponents {
  T p;          ///< 0 < p < 1
  T q_minus_p;  ///< q - p > 0
  T l;          ///< (1 - p)/(q - p), 0 < l < 1
  T m;          ///< (q - 1)/(q - p) = 1 - l
};

/// The exponents from p and the complements 1 - p and q - 1 (computed exactly by the caller).
template <class T>
PowerExponents<T> power_exponents(const T& p, const T& one_minus_p, const T& q_minus_1) {
  const T q_minus_p = one_minus_p + q_minus_1;
  return {p, q_minus_p, one_minus_p / q_minus_p, q_minus_1 / q_minus_p};
}

/// Below this S, r of the S <= 0 branch (r <= e^S) is under epsilon^2 of mp50 and dropped.
inline constexpr double kPowerLogDropS = -240;

/// ln J(l, S) (see the file comment); m = 1 - l.
template <class T>
T power_integral_log_J(const T& l, const T& m, const T& S) {
  thread_local boost::math::quadrature::tanh_sinh<T> integrator;
  const T tol = power_integral_tolerance<T>();
  auto quad = [&](auto f, const T& lo, const T& hi) {
    T err(0), l1(0);
    const T v = integrator.integrate(f, lo, hi, tol, &err, &l1);
    if (!(err <= tol * T(16) * l1)) {
      throw std::domain_error("power_integral_log_J: tanh-sinh quadrature did not converge");
    }
    return v;
  };
  // r(S) = l e^S int_0^1 u^l / (1 + e^S u) du, S <= 0.
  auto r_of = [&](const T& S0) {
    if (S0 < T(kPowerLogDropS)) return T(0);
    const T eS = exp(S0);
    return l * eS * quad([&](const T& u) { return pow(u, l) / (T(1) + eS * u); }, T(0), T(1));
  };
  if (!(S > T(0))) return l * S - log(l) + log(T(1) - r_of(S));
  const T head0 = (T(1) - r_of(T(0))) / l;
  const T rise = -boost::math::expm1(T(-m * S)) / m;
  // int_{e^-S}^1 u^m / (1 + u) du on [0, 1] (u = lo + w t, w = 1 - e^-S = -expm1(-S) without
  // cancellation): Boost's error estimate on a short interval is not scaled by its length (on
  // [1 - 1e-15, 1] it failed the convergence test above), on [0, 1] it is.
  const T lo = -S < T(kPowerLogDropS) ? T(0) : T(exp(-S));
  const T w = -S < T(kPowerLogDropS) ? T(1) : T(-boost::math::expm1(T(-S)));
  const T fall =
      w * quad([&](const T& t) { return pow(T(lo + w * t), m) / (T(1) + lo + w * t); }, T(0), T(1));
  return log(head0 + rise - fall);
}

/// ln C, C = (c1/c2)^l / (c1 (q-p)).
template <class T>
T power_integral_log_C(const T& log_c1, const T& log_c2, const PowerExponents<T>& e) {
  return e.l * (log_c1 - log_c2) - log_c1 - log(e.q_minus_p);
}

/// S(V) = ln(c2/c1) + (q-p) ln V.
template <class T>
T power_integral_log_S(const T& log_c1, const T& log_c2, const PowerExponents<T>& e,
                       const T& log_V) {
  return log_c2 - log_c1 + e.q_minus_p * log_V;
}

/// ln int_0^inf dV/(c1 V^p + c2 V^q) = ln C + ln(pi / sin(pi min(l, m))) (the Gamma product
/// of (5), Remark 2 (9)).
template <class T>
T power_integral_log_full(const T& log_c1, const T& log_c2, const PowerExponents<T>& e) {
  const T small = e.l < e.m ? e.l : e.m;
  return power_integral_log_C(log_c1, log_c2, e) + log(pi<T>()) - log(sin(pi<T>() * small));
}

/// ln head(X) = ln int_0^X dV/(c1 V^p + c2 V^q), from ln X.
template <class T>
T power_integral_log_head(const T& log_c1, const T& log_c2, const PowerExponents<T>& e,
                          const T& log_X) {
  return power_integral_log_C(log_c1, log_c2, e) +
         power_integral_log_J(e.l, e.m, power_integral_log_S(log_c1, log_c2, e, log_X));
}

/// ln tail(R) = ln int_R^inf dV/(c1 V^p + c2 V^q), from ln R.
template <class T>
T power_integral_log_tail(const T& log_c1, const T& log_c2, const PowerExponents<T>& e,
                          const T& log_R) {
  return power_integral_log_C(log_c1, log_c2, e) +
         power_integral_log_J(e.m, e.l, T(-power_integral_log_S(log_c1, log_c2, e, log_R)));
}

}  // namespace ppfxt::lemmas
