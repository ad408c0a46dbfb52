// Lemma 5, (16) (Young-type): for psi1, psi2 in R and gamma1, gamma2 > 0,
//   |psi1|^g1 |psi2|^g2 <= g1/(g1+g2) |psi1|^(g1+g2) + g2/(g1+g2) |psi2|^(g1+g2).
// Equality iff |psi1| = |psi2|. Preconditions: g1, g2 > 0 (not checked).
#pragma once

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

}  // namespace ppfxt::lemmas
