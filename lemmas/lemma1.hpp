// Lemma 1: practical fixed-time stability of dV/dt <= -mu1 V^p - mu2 V^q + mu3 (3).
//   Residual set (4):  V <= min{ R6, R7 },
//     R6 = (mu3 / ((1 - tau) mu1))^(1/p)   (the level below which split (6) stops helping)
//     R7 = (mu3 / ((1 - tau) mu2))^(1/q)   (the same for split (7))
//   Settling bound (5): T1 = max{ T7, T6 } with l = (1 - p)/(q - p),
//     T7 = Gamma(l) Gamma(1-l) / (mu1 (q-p)) (mu1/(tau mu2))^l      (first entry: split (7))
//     T6 = Gamma(l) Gamma(1-l) / (tau mu1 (q-p)) (tau mu1/mu2)^l    (second entry: split (6))
//   Remark 2, (9): the same T1 with Gamma(l) Gamma(1-l) = pi / sin(l pi).
// The second Gamma argument is printed as (q-1)/(q-p), which equals 1 - l.
// Preconditions: validate(SettlingParams) holds; functions do not re-check (hot in sampling).
#pragma once

#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::lemmas {

/// l = (1 - p)/(q - p), Remark 2; 0 < l < 1 for 0 < p < 1 < q.
template <class T>
T reflection_l(const T& p, const T& q) {
  return (T(1) - p) / (q - p);
}

/// Integral from 0 to infinity of dV / (a V^p + b V^q), a, b > 0, 0 < p < 1 < q, written with
/// the Gamma product of (5): Gamma(l) Gamma((q-1)/(q-p)) / (a (q-p)) (a/b)^l. This is
/// Proposition 1 of the paper's reference [fixed], the building block of both entries of (5).
template <class T>
T full_integral_gamma(const T& a, const T& b, const T& p, const T& q) {
  const T l = reflection_l(p, q);
  return gamma_fn(l) * gamma_fn((q - T(1)) / (q - p)) / (a * (q - p)) * pow(a / b, l);
}

/// The same integral in the reflection form of Remark 2 (9): pi / (a (q-p) sin(l pi)) (a/b)^l.
template <class T>
T full_integral_reflection(const T& a, const T& b, const T& p, const T& q) {
  const T l = reflection_l(p, q);
  return pi<T>() / (a * (q - p) * sin(l * pi<T>())) * pow(a / b, l);
}

/// First entry of (5): the split (7), coefficients mu1 and tau mu2.
template <class T>
T settling_time_lemma1_split7(const SettlingParams<T>& s) {
  return full_integral_gamma(s.mu1, s.tau * s.mu2, s.p, s.q);
}

/// Second entry of (5): the split (6), coefficients tau mu1 and mu2.
template <class T>
T settling_time_lemma1_split6(const SettlingParams<T>& s) {
  return full_integral_gamma(s.tau * s.mu1, s.mu2, s.p, s.q);
}

/// T1 of (5).
template <class T>
T settling_time_lemma1(const SettlingParams<T>& s) {
  return max_of(settling_time_lemma1_split7(s), settling_time_lemma1_split6(s));
}

/// T1 in the reflection form (9) of Remark 2.
template <class T>
T settling_time_lemma1_reflection(const SettlingParams<T>& s) {
  return max_of(full_integral_reflection(s.mu1, s.tau * s.mu2, s.p, s.q),
                full_integral_reflection(s.tau * s.mu1, s.mu2, s.p, s.q));
}

/// R6 = (mu3/((1-tau) mu1))^(1/p), first entry of the residual set (4).
template <class T>
T residual_level_split6(const SettlingParams<T>& s) {
  return pow(s.mu3 / ((T(1) - s.tau) * s.mu1), T(1) / s.p);
}

/// R7 = (mu3/((1-tau) mu2))^(1/q), second entry of the residual set (4).
template <class T>
T residual_level_split7(const SettlingParams<T>& s) {
  return pow(s.mu3 / ((T(1) - s.tau) * s.mu2), T(1) / s.q);
}

/// The residual bound on V of (4): min{R6, R7}.
template <class T>
T residual_bound_lemma1(const SettlingParams<T>& s) {
  return min_of(residual_level_split6(s), residual_level_split7(s));
}

/// Right-hand side of the comparison ODE dV/dt = -mu1 V^p - mu2 V^q + mu3 (equality in (3)).
template <class T>
T comparison_rhs(const SettlingParams<T>& s, const T& V) {
  return -s.mu1 * pow(V, s.p) - s.mu2 * pow(V, s.q) + s.mu3;
}

}  // namespace ppfxt::lemmas
