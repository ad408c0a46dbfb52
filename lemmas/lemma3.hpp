// Lemma 3, (11)-(13): for (a - 1) p + q = a with integer a >= 2, T <= max{T3, T4},
//   T3 = Tbar3 ( pi/(a sin(pi/a)) - I_a( (mu2/(tau mu1))^(1/a) (mu3/((1-tau) mu1))^((1-p)/p) ) +
//   I_a(0) ) T4 = Tbar4 ( pi/(a sin(pi/a)) - I_a( (tau mu2/mu1)^(1/a) (mu3/((1-tau) mu2))^((1-p)/q)
//   ) + I_a(0) ) Tbar3 = (tau mu1/mu2)^(1/a) / ((1-p) tau mu1),  Tbar4 = (mu1/(tau mu2))^(1/a) /
//   ((1-p) mu1), I_a(x) (13) = (k_T/a) ln(x+1) + (2/a) sum_k sin(phi_k) atan((x - cos phi_k)/sin
//   phi_k)
//                 - (1/a) sum_k cos(phi_k) ln(x^2 - 2 x cos phi_k + 1),
//   phi_k = (2k-1) pi / a, k = 1..floor(a/2), k_T = a mod 2.
// Preconditions: a >= 2 (throws std::invalid_argument otherwise), x >= 0 for I_a; for T3/T4
// validate(s) and q == a - (a-1) p (guaranteed by the caller; q enters only T4's exponent).
#pragma once

#include <stdexcept>
#include <string>

#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::lemmas {

inline void validate_lemma3_a(int a) {
  if (a < 2) {
    throw std::invalid_argument("a must be an integer >= 2 per Lemma 3 (11); got " +
                                std::to_string(a));
  }
}

/// I_a(x) of (13), an antiderivative of 1/(1 + x^a).
template <class T>
T lemma3_Ia(int a, const T& x) {
  validate_lemma3_a(a);
  const T A(a);
  T sum_atan(0), sum_log(0);
  for (int k = 1; k <= a / 2; ++k) {
    const T phi = pi<T>() * T(2 * k - 1) / A;
    const T s = sin(phi), c = cos(phi);
    sum_atan += s * atan((x - c) / s);
    sum_log += c * log(x * x - T(2) * x * c + T(1));
  }
  const T kT(a % 2);
  return kT / A * log(x + T(1)) + T(2) / A * sum_atan - sum_log / A;
}

/// The full integral of 1/(1 + s^a) over [0, inf): pi / (a sin(pi/a)) (11).
template <class T>
T lemma3_full_integral(int a) {
  validate_lemma3_a(a);
  const T A(a);
  return pi<T>() / (A * sin(pi<T>() / A));
}

/// The argument of I_a in T3 (11).
template <class T>
T lemma3_x3(int a, const SettlingParams<T>& s) {
  return pow(s.mu2 / (s.tau * s.mu1), T(1) / T(a)) *
         pow(s.mu3 / ((T(1) - s.tau) * s.mu1), (T(1) - s.p) / s.p);
}

/// The argument of I_a in T4 (12).
template <class T>
T lemma3_x4(int a, const SettlingParams<T>& s) {
  return pow(s.tau * s.mu2 / s.mu1, T(1) / T(a)) *
         pow(s.mu3 / ((T(1) - s.tau) * s.mu2), (T(1) - s.p) / s.q);
}

/// T3 of (11) (split (6) integrated down to R6).
template <class T>
T settling_time_lemma3_T3(int a, const SettlingParams<T>& s) {
  const T tbar3 = pow(s.tau * s.mu1 / s.mu2, T(1) / T(a)) / ((T(1) - s.p) * s.tau * s.mu1);
  return tbar3 * (lemma3_full_integral<T>(a) - lemma3_Ia(a, lemma3_x3(a, s)) + lemma3_Ia(a, T(0)));
}

/// T4 of (12) (split (7) integrated down to R7).
template <class T>
T settling_time_lemma3_T4(int a, const SettlingParams<T>& s) {
  const T tbar4 = pow(s.mu1 / (s.tau * s.mu2), T(1) / T(a)) / ((T(1) - s.p) * s.mu1);
  return tbar4 * (lemma3_full_integral<T>(a) - lemma3_Ia(a, lemma3_x4(a, s)) + lemma3_Ia(a, T(0)));
}

/// max{T3, T4}, the bound of Lemma 3.
template <class T>
T settling_time_lemma3(int a, const SettlingParams<T>& s) {
  return max_of(settling_time_lemma3_T3(a, s), settling_time_lemma3_T4(a, s));
}

}  // namespace ppfxt::lemmas
