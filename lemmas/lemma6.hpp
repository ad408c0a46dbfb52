// Lemma 6, (17): for chi_1..chi_s in R and 0 < h <= 1,
//   (sum |chi_k|)^h <= sum |chi_k|^h <= s^(1-h) (sum |chi_k|)^h.
// Preconditions: 0 < h <= 1 (not checked), s >= 1 entries.
#pragma once

#include <cstddef>
#include <span>

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

/// (sum |chi_k|)^h, the left side of (17).
template <class T>
T lemma6_left(std::span<const T> chi, const T& h) {
  T sum(0);
  for (const T& c : chi) sum += abs(c);
  return pow(sum, h);
}

/// sum |chi_k|^h, the middle of (17).
template <class T>
T lemma6_middle(std::span<const T> chi, const T& h) {
  T sum(0);
  for (const T& c : chi) sum += pow(abs(c), h);
  return sum;
}

/// s^(1-h) (sum |chi_k|)^h, the right side of (17).
template <class T>
T lemma6_right(std::span<const T> chi, const T& h) {
  return pow(T(chi.size()), T(1) - h) * lemma6_left(chi, h);
}

}  // namespace ppfxt::lemmas
