// Remark 1, (8): the classical fixed-time settling bound
//   T2 = 1 / (tau mu1 (1 - p)) + 1 / (tau mu2 (q - 1)),
// which the paper claims exceeds T1 of (5) for all 0 < p < 1 < q, 0 < tau < 1, mu1, mu2 > 0.
// Preconditions: validate(SettlingParams) holds.
#pragma once

#include "lemmas/settling_params.hpp"

namespace ppfxt::lemmas {

/// T2 of (8).
template <class T>
T settling_time_classical(const SettlingParams<T>& s) {
  return T(1) / (s.tau * s.mu1 * (T(1) - s.p)) + T(1) / (s.tau * s.mu2 * (s.q - T(1)));
}

}  // namespace ppfxt::lemmas
