// Lemma 8, (19)-(20): for v in R and delta_v > 0,
//   (19) 0 <= |v| - v^2 sqrt((v^2 + dv^2)/(v^4 + v^2 dv^2 + dv^4)) < 0.2576 dv,
//   (20) 0 <= |v| - (2/pi) v atan(v/dv) < (2/pi) dv.
// Cancellation-free forms of the same quantities (used for sampling; the as-printed forms are
// kept for the identity checks):
//   (19) gap = |v| x / (1 + sqrt(1 - x)),  x = dv^4 / D,  1 - x = v^2 (v^2 + dv^2) / D,
//        D = v^4 + v^2 dv^2 + dv^4;
//   (20) gap = (2/pi) |v| atan(dv/|v|)  (v != 0; 0 at v = 0).
// Preconditions: dv > 0 (not checked).
#pragma once

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

/// The constant printed in (19), 0.2576, as the exact ratio 2576/10000 (so that a 50-digit
/// recheck compares against 0.2576 itself, not against its nearest double).
inline constexpr int kLemma8PrintedConstantNum = 2576;
inline constexpr int kLemma8PrintedConstantDen = 10000;

template <class T>
T lemma8_sqrt_gap_as_printed(const T& v, const T& dv) {
  const T v2 = v * v, d2 = dv * dv;
  return abs(v) - v2 * sqrt((v2 + d2) / (v2 * v2 + v2 * d2 + d2 * d2));
}

template <class T>
T lemma8_sqrt_gap(const T& v, const T& dv) {
  const T v2 = v * v, d2 = dv * dv;
  const T D = v2 * v2 + v2 * d2 + d2 * d2;
  const T x = d2 * d2 / D;
  // 1 - x written out (v^2 (v^2 + dv^2) / D): computing 1 - x by subtraction cancels for
  // |v| << dv and cost up to 70 ulp at v = 1e-3 dv.
  return abs(v) * x / (T(1) + sqrt(v2 * (v2 + d2) / D));
}

/// Right side of (19): 0.2576 dv.
template <class T>
T lemma8_sqrt_bound(const T& dv) {
  return T(kLemma8PrintedConstantNum) / T(kLemma8PrintedConstantDen) * dv;
}

template <class T>
T lemma8_atan_gap_as_printed(const T& v, const T& dv) {
  return abs(v) - T(2) / pi<T>() * v * atan(v / dv);
}

template <class T>
T lemma8_atan_gap(const T& v, const T& dv) {
  if (v == T(0)) return T(0);
  return T(2) / pi<T>() * abs(v) * atan(dv / abs(v));
}

/// Right side of (20): (2/pi) dv.
template <class T>
T lemma8_atan_bound(const T& dv) {
  return T(2) / pi<T>() * dv;
}

}  // namespace ppfxt::lemmas
