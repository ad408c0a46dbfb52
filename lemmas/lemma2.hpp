// Lemma 2, (10): for p + q = 2,
//   T <= Tbar * max{ pi/2 - atan( sqrt(mu2/(tau mu1)) (mu3/((1-tau) mu1))^((1-p)/p) ),
//                    pi/2 - atan( sqrt(tau mu2/mu1) (mu3/((1-tau) mu2))^((1-p)/(2-p)) ) },
//   Tbar = 1 / ((1 - p) sqrt(tau mu1 mu2)).
// Preconditions: validate(s) and s.q == 2 - s.p (the caller guarantees the relation; q is not
// read, the printed formula is written in p alone).
#pragma once

#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::lemmas {

/// Tbar of (10).
template <class T>
T lemma2_tbar(const SettlingParams<T>& s) {
  return T(1) / ((T(1) - s.p) * sqrt(s.tau * s.mu1 * s.mu2));
}

/// First entry of the max in (10) times Tbar (split (6), integrated down to R6).
template <class T>
T settling_time_lemma2_split6(const SettlingParams<T>& s) {
  const T arg =
      sqrt(s.mu2 / (s.tau * s.mu1)) * pow(s.mu3 / ((T(1) - s.tau) * s.mu1), (T(1) - s.p) / s.p);
  return lemma2_tbar(s) * (pi<T>() / T(2) - atan(arg));
}

/// Second entry of the max in (10) times Tbar (split (7), integrated down to R7).
template <class T>
T settling_time_lemma2_split7(const SettlingParams<T>& s) {
  const T arg = sqrt(s.tau * s.mu2 / s.mu1) *
                pow(s.mu3 / ((T(1) - s.tau) * s.mu2), (T(1) - s.p) / (T(2) - s.p));
  return lemma2_tbar(s) * (pi<T>() / T(2) - atan(arg));
}

/// The bound of (10).
template <class T>
T settling_time_lemma2(const SettlingParams<T>& s) {
  return max_of(settling_time_lemma2_split6(s), settling_time_lemma2_split7(s));
}

}  // namespace ppfxt::lemmas
