// Lemma 4, (14)-(15): for rational p = p2/p1 in (0,1), q = q2/q1 > 1, T <= max{T5, T6},
//   T5 = c_T/(tau mu1 (q-p)) (tau mu1/mu2)^l - I_ef( (mu3/((1-tau) mu1))^(1/(p2 q1)) ) + I_ef(0)
//   T6 = c_T/(mu1 (q-p)) (mu1/(tau mu2))^l   - I_ef( (mu3/((1-tau) mu2))^(1/(p1 q2)) ) + I_ef(0)
//   c_T = pi / sin(l pi), I_ef(x) = int p1 q1 x^(p1 q1 - 1) / (mu1 x^(p2 q1) + mu2 x^(p1 q2)) dx.
// With V = x^(p1 q1), I_ef(x) - I_ef(0) = int_0^V dV / (mu1 V^p + mu2 V^q), and the two arguments
// are R6^(1/(p1 q1)) and R7^(1/(p1 q1)) of (4).
//
// As printed, I_ef carries mu1 and mu2 in both T5 and T6, although the first term of T5 is the
// integral for the split (6) (coefficients tau mu1, mu2) and that of T6 for the split (7)
// (coefficients mu1, tau mu2). Two versions are provided:
//   settling_time_lemma4        exactly as printed;
//   settling_time_lemma4_tight  what the proof of Lemma 1 gives when each branch is integrated
//                               only down to its residual level: int_{R6}^inf dV/(tau mu1 V^p +
//                               mu2 V^q) and int_{R7}^inf dV/(mu1 V^p + tau mu2 V^q).
// Preconditions: validate(s); p and q given as ratios of naturals equal to s.p and s.q. Throws
// std::domain_error if a quadrature fails to converge.
#pragma once

#include "lemmas/lemma1.hpp"
#include "lemmas/power_integral.hpp"
#include "lemmas/rational.hpp"
#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::lemmas {

/// I_ef(x) - I_ef(0) of (15) with coefficients c1 (printed mu1) and c2 (printed mu2).
template <class T>
T lemma4_Ief_definite(const T& x, Ratio p, Ratio q, const T& c1, const T& c2) {
  const T X = pow(x, T(p.den) * T(q.den));
  return power_integral_head(c1, c2, p.value<T>(), q.value<T>(), X);
}

/// T5 of (14) as printed.
template <class T>
T settling_time_lemma4_T5(const SettlingParams<T>& s, Ratio p, Ratio q) {
  const T x5 = pow(s.mu3 / ((T(1) - s.tau) * s.mu1), T(1) / (T(p.num) * T(q.den)));
  return full_integral_reflection(s.tau * s.mu1, s.mu2, s.p, s.q) -
         lemma4_Ief_definite(x5, p, q, s.mu1, s.mu2);
}

/// T6 of (14) as printed.
template <class T>
T settling_time_lemma4_T6(const SettlingParams<T>& s, Ratio p, Ratio q) {
  const T x6 = pow(s.mu3 / ((T(1) - s.tau) * s.mu2), T(1) / (T(p.den) * T(q.num)));
  return full_integral_reflection(s.mu1, s.tau * s.mu2, s.p, s.q) -
         lemma4_Ief_definite(x6, p, q, s.mu1, s.mu2);
}

/// max{T5, T6}, Lemma 4 as printed.
template <class T>
T settling_time_lemma4(const SettlingParams<T>& s, Ratio p, Ratio q) {
  return max_of(settling_time_lemma4_T5(s, p, q), settling_time_lemma4_T6(s, p, q));
}

/// Split (6) integrated from infinity down to R6 only: int_{R6}^inf dV/(tau mu1 V^p + mu2 V^q).
template <class T>
T settling_time_lemma4_tight_split6(const SettlingParams<T>& s) {
  if (!(s.mu3 > T(0))) return full_integral_reflection(s.tau * s.mu1, s.mu2, s.p, s.q);
  return power_integral_tail(s.tau * s.mu1, s.mu2, s.p, s.q, residual_level_split6(s));
}

/// Split (7) integrated from infinity down to R7 only: int_{R7}^inf dV/(mu1 V^p + tau mu2 V^q).
template <class T>
T settling_time_lemma4_tight_split7(const SettlingParams<T>& s) {
  if (!(s.mu3 > T(0))) return full_integral_reflection(s.mu1, s.tau * s.mu2, s.p, s.q);
  return power_integral_tail(s.mu1, s.tau * s.mu2, s.p, s.q, residual_level_split7(s));
}

/// The bound the proof of Lemma 1 gives when each branch stops at its residual level (valid for
/// any real 0 < p < 1 < q; equals Lemma 2 for p + q = 2 and Lemma 3 for (a-1)p + q = a).
template <class T>
T settling_time_lemma4_tight(const SettlingParams<T>& s) {
  return max_of(settling_time_lemma4_tight_split6(s), settling_time_lemma4_tight_split7(s));
}

}  // namespace ppfxt::lemmas
