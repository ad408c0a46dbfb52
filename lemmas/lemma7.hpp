// Lemma 7, (18): for w in R and delta, eps > 0,
//   0 <= |w| - w^2 sqrt( (w^2 + delta^2 + eps^2) / ((w^2 + eps^2)(w^2 + delta^2)) )
//     < eps delta / sqrt(eps^2 + delta^2).
// lemma7_gap_as_printed evaluates the middle expression as printed; lemma7_gap evaluates the same
// quantity without cancellation for large |w|, from
//   w^2 (w^2 + delta^2 + eps^2) / ((w^2 + eps^2)(w^2 + delta^2)) = 1 - x,
//   x = eps^2 delta^2 / ((w^2 + eps^2)(w^2 + delta^2)),   gap = |w| x / (1 + sqrt(1 - x)),
//   with 1 - x = w^2 (w^2 + delta^2 + eps^2) / ((w^2 + eps^2)(w^2 + delta^2)) (no subtraction).
// Preconditions: delta, eps > 0 (not checked).
#pragma once

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

template <class T>
T lemma7_gap_as_printed(const T& w, const T& delta, const T& eps) {
  const T w2 = w * w;
  return abs(w) -
         w2 * sqrt((w2 + delta * delta + eps * eps) / ((w2 + eps * eps) * (w2 + delta * delta)));
}

template <class T>
T lemma7_gap(const T& w, const T& delta, const T& eps) {
  const T w2 = w * w, e2 = eps * eps, d2 = delta * delta;
  const T D = (w2 + e2) * (w2 + d2);
  const T x = e2 * d2 / D;
  // 1 - x written out (w^2 (w^2 + delta^2 + eps^2) / D): the subtraction 1 - x cancels for
  // |w| << min(delta, eps).
  return abs(w) * x / (T(1) + sqrt(w2 * (w2 + d2 + e2) / D));
}

/// The printed upper bound of (18): eps delta / sqrt(eps^2 + delta^2).
template <class T>
T lemma7_bound(const T& delta, const T& eps) {
  return eps * delta / sqrt(eps * eps + delta * delta);
}

}  // namespace ppfxt::lemmas
