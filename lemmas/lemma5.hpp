// Lemma 5, (16) (Young-type): for psi1, psi2 in R and gamma1, gamma2 > 0,
//   |psi1|^g1 |psi2|^g2 <= g1/(g1+g2) |psi1|^(g1+g2) + g2/(g1+g2) |psi2|^(g1+g2).
// Equality iff |psi1| = |psi2|. Preconditions: g1, g2 > 0 (not checked).
//
// Besides the printed sides (lemma5_lhs, lemma5_rhs) this header gives the same quantities in
// log space, for exponents where the powers over- or underflow (g up to 1e3 and |psi| over
// hundreds of decades):
//   ln lhs = g1 ln|psi1| + g2 ln|psi2|,
//   ln rhs = log-sum-exp(ln(g1/g) + g ln|psi1|, ln(g2/g) + g ln|psi2|),   g = g1 + g2,
// and the relative gap 1 - lhs/rhs in a cancellation-free form that is exactly 0 at
// |psi1| = |psi2| (the equality case) in any precision: with D = g (ln|psi2| - ln|psi1|) <= 0,
// dividing both sides by |psi1|^g gives lhs = e^(w2 D), rhs = 1 + u2 (e^D - 1), so
//   1 - lhs/rhs = (u2 expm1(D) - expm1(w2 D)) / (1 + u2 expm1(D)),   w2 = g2/g,
// and symmetrically (divide by |psi2|^g) when D > 0. u1, u2 are the weights of the right side
// (printed: u1 = g1/g, u2 = g2/g; u1 + u2 = 1 is a precondition).
#pragma once

#include <boost/math/special_functions/expm1.hpp>

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

template <class T>
T lemma5_lhs(const T& psi1, const T& psi2, const T& g1, const T& g2) {
  return pow(abs(psi1), g1) * pow(abs(psi2), g2);
}

template <class T>
T lemma5_rhs(const T& psi1, const T& psi2, const T& g1, const T& g2) {
  const T g = g1 + g2;
  return g1 / g * pow(abs(psi1), g) + g2 / g * pow(abs(psi2), g);
}

/// ln of the left side of (16) from la = ln|psi1|, lb = ln|psi2| (-inf for psi = 0 gives -inf).
template <class T>
T lemma5_log_lhs(const T& la, const T& lb, const T& g1, const T& g2) {
  return g1 * la + g2 * lb;
}

/// ln of the right side of (16) from la = ln|psi1|, lb = ln|psi2| (log-sum-exp, no overflow).
/// Precondition: not both la and lb are -inf.
template <class T>
T lemma5_log_rhs(const T& la, const T& lb, const T& g1, const T& g2) {
  const T g = g1 + g2;
  const T ta = log(g1 / g) + g * la;
  const T tb = log(g2 / g) + g * lb;
  const T hi = max_of(ta, tb), lo = min_of(ta, tb);
  return hi + log(T(1) + exp(lo - hi));
}

/// 1 - lhs/rhs of (16) with right-side weights u1 (of |psi1|^g) and u2 (of |psi2|^g),
/// u1 + u2 = 1. Cancellation-free, exactly 0 at |psi1| = |psi2|, 1 when exactly one psi is 0,
/// 0 when both are. Negative where the inequality with these weights fails.
template <class T>
T lemma5_relative_gap_weighted(const T& psi1, const T& psi2, const T& g1, const T& g2, const T& u1,
                               const T& u2) {
  const T a = abs(psi1), b = abs(psi2);
  if (a == T(0) && b == T(0)) return T(0);
  if (a == T(0) || b == T(0)) return T(1);
  const T g = g1 + g2;
  const T D = g * (log(b) - log(a));
  if (D <= T(0)) {
    const T em = boost::math::expm1(D);
    return (u2 * em - boost::math::expm1(g2 / g * D)) / (T(1) + u2 * em);
  }
  const T em = boost::math::expm1(-D);
  return (u1 * em - boost::math::expm1(-(g1 / g) * D)) / (T(1) + u1 * em);
}

/// 1 - lhs/rhs of (16) as printed (weights g1/g, g2/g): >= 0 is the lemma.
template <class T>
T lemma5_relative_gap(const T& psi1, const T& psi2, const T& g1, const T& g2) {
  const T g = g1 + g2;
  return lemma5_relative_gap_weighted(psi1, psi2, g1, g2, g1 / g, g2 / g);
}

}  // namespace ppfxt::lemmas
