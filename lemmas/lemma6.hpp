// Lemma 6, (17): for chi_1..chi_s in R and 0 < h <= 1,
//   (sum |chi_k|)^h <= sum |chi_k|^h <= s^(1-h) (sum |chi_k|)^h.
// Preconditions: 0 < h <= 1 (not checked), s >= 1 entries.
//
// lemma6_upper_relative_gap is the right inequality normalised by its right side,
//   1 - sum |chi_k|^h / (s^(1-h) S^h) = 1 - (1/s) sum (s |chi_k| / S)^h,   S = sum |chi_k|,
// which is exactly 0 in any precision when all |chi_k| are equal (then s |chi_k| / S = 1 as long
// as S is exact, e.g. s <= 64 equal doubles in a type with >= 59 mantissa bits) and at s = 1.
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

/// 1 - middle/right of (17): >= 0 is the right inequality. 0 when every chi_k is 0.
template <class T>
T lemma6_upper_relative_gap(std::span<const T> chi, const T& h) {
  T sum(0);
  for (const T& c : chi) sum += abs(c);
  if (sum == T(0)) return T(0);
  const T s(chi.size());
  T mean(0);
  for (const T& c : chi) mean += pow(s * abs(c) / sum, h);
  return T(1) - mean / s;
}

}  // namespace ppfxt::lemmas
