// Lemma 8, (19)-(20): for v in R and delta_v > 0,
//   (19) 0 <= |v| - v^2 sqrt((v^2 + dv^2)/(v^4 + v^2 dv^2 + dv^4)) < 0.2576 dv,
//   (20) 0 <= |v| - (2/pi) v atan(v/dv) < (2/pi) dv.
// Cancellation-free forms of the same quantities (used for sampling; the as-printed forms are
// kept for the identity checks):
//   (19) gap = |v| x / (1 + sqrt(1 - x)),  x = dv^4 / D,  1 - x = v^2 (v^2 + dv^2) / D,
//        D = v^4 + v^2 dv^2 + dv^4;
//   (20) gap = (2/pi) |v| atan(dv/|v|)  (v != 0; 0 at v = 0).
// Preconditions: dv > 0 (not checked).
//
// How the supremum of (20) is approached. With t = dv/|v|, h(v) = (2/pi)|v| atan(t) (the
// cancellation-free gap above) and the distance to the bound
//   (2/pi) dv - h(v) = (2/pi) |v| (t - atan t)                       (lemma8_atan_margin)
// is positive for every v (t - atan t > 0 for t > 0), so the bound is never attained; with the
// alternating series t - atan t = t^3/3 - t^5/5 + ... it behaves as
//   (2/pi) dv - h(v) = (2/(3 pi)) dv^3 / v^2 (1 - (3/5) t^2 + ...)  (lemma8_atan_margin_asymptote)
// and h is increasing in |v|: dh/d|v| = (2/pi)(atan t - t/(1 + t^2)) > 0, because
// d/dt (atan t - t/(1+t^2)) = 2 t^2/(1+t^2)^2 > 0 and the bracket is 0 at t = 0. The stable form
// of the bracket is t^3/(1+t^2) - (t - atan t) (lemma8_atan_gap_slope).
#pragma once

#include <limits>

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

/// Right side of (19) with the constant num/den: (num/den) dv.
template <class T>
T lemma8_sqrt_bound_with(const T& dv, int num, int den) {
  return T(num) / T(den) * dv;
}

/// Right side of (19): 0.2576 dv.
template <class T>
T lemma8_sqrt_bound(const T& dv) {
  return lemma8_sqrt_bound_with(dv, kLemma8PrintedConstantNum, kLemma8PrintedConstantDen);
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

/// t - atan(t) for t >= 0 without cancellation: the alternating series t^3/3 - t^5/5 + ... for
/// t below kLemma8SeriesBelow (each term below the previous, the sum to the type's epsilon),
/// the direct difference above it (where it loses less than two digits).
inline constexpr double kLemma8SeriesBelow = 0.125;

template <class T>
T t_minus_atan(const T& t) {
  if (t >= T(kLemma8SeriesBelow)) return t - atan(t);
  const T t2 = t * t;
  T power = t * t2, sum(0);
  for (int k = 3;; k += 2) {
    const T term = power / T(k);
    sum += (k % 4 == 3) ? term : -term;
    if (!(term > std::numeric_limits<T>::epsilon() * sum)) break;
    power *= t2;
  }
  return sum;
}

/// (2/pi) dv - h(v), the distance of the (20) gap to its bound, cancellation-free for every v.
template <class T>
T lemma8_atan_margin(const T& v, const T& dv) {
  if (v == T(0)) return lemma8_atan_bound(dv);
  const T av = abs(v);
  return T(2) / pi<T>() * av * t_minus_atan(dv / av);
}

/// Leading term of lemma8_atan_margin as |v| -> inf: (2/(3 pi)) dv^3 / v^2.
template <class T>
T lemma8_atan_margin_asymptote(const T& v, const T& dv) {
  return T(2) / (T(3) * pi<T>()) * dv * dv * dv / (v * v);
}

/// dh/d|v| of h(v) = (2/pi)|v| atan(dv/|v|), v != 0: (2/pi)(t^3/(1+t^2) - (t - atan t)).
template <class T>
T lemma8_atan_gap_slope(const T& v, const T& dv) {
  const T t = dv / abs(v);
  return T(2) / pi<T>() * (t * t * t / (T(1) + t * t) - t_minus_atan(t));
}

}  // namespace ppfxt::lemmas
