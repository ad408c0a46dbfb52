// The preconditions of Lemmas 2-4 (Section II.B), decided on exact rationals:
// clang-format off
//   Lemma 2 (10):       p + q = 2;
//   Lemma 3 (11)-(13):  (a - 1) p + q = a for an integer a >= 2, i.e. a = (q - p)/(1 - p) (11);
//   Lemma 4 (14)-(15):  p = p2/p1, q = q2/q1 with naturals p1, p2, q1, q2 (14): every positive
//                       rational, in lowest terms p1, p2, q1, q2 are the exponents of (15).
// clang-format on
// A number without an exact rational form (sqrt(2), pi) satisfies none of them: the caller
// passes the rationals it has and decides that case itself. Each function reports whether its
// precondition holds and, when it does not, which part fails, so a caller can say why.
// Preconditions of the functions: those of Lemma 1 (3), 0 < p < 1 < q (Lemma 3's a needs p != 1;
// it throws std::invalid_argument for p = 1, and lemma4_exponents for p <= 0 or q <= 0).
#pragma once

#include <optional>
#include <stdexcept>

#include <boost/multiprecision/cpp_int.hpp>

namespace ppfxt::lemmas {

using Rational = boost::multiprecision::cpp_rational;
using Integer = boost::multiprecision::cpp_int;

/// Lemma 2 (10) applies: p + q = 2 exactly.
inline bool lemma2_holds(const Rational& p, const Rational& q) { return p + q == 2; }

/// Why Lemma 3's relation (11) fails (kHolds when it holds).
enum class Lemma3Failure {
  kHolds,
  kNotInteger,  ///< a = (q - p)/(1 - p) is not an integer
  kBelowTwo,    ///< a is an integer below 2
};

/// Lemma 3's a = (q - p)/(1 - p) of (11) and whether it is an integer >= 2.
struct Lemma3Order {
  Rational a;  ///< (q - p)/(1 - p), whatever it is
  Lemma3Failure failure = Lemma3Failure::kHolds;
  bool holds() const { return failure == Lemma3Failure::kHolds; }
  /// The integer a; precondition holds().
  Integer integer() const { return numerator(a); }
};

/// (a - 1) p + q = a  <=>  a = (q - p)/(1 - p) for p != 1. Throws std::invalid_argument for p = 1.
inline Lemma3Order lemma3_order(const Rational& p, const Rational& q) {
  if (p == 1) throw std::invalid_argument("Lemma 3 (11): a = (q - p)/(1 - p) needs p != 1");
  Lemma3Order o;
  o.a = (q - p) / (1 - p);
  if (denominator(o.a) != 1) {
    o.failure = Lemma3Failure::kNotInteger;
  } else if (o.a < 2) {
    o.failure = Lemma3Failure::kBelowTwo;
  }
  return o;
}

/// The naturals of (14): p = p2/p1, q = q2/q1 in lowest terms.
struct Lemma4Exponents {
  Integer p1, p2, q1, q2;
};

/// Lemma 4 (14) holds for every positive rational p, q: its naturals in lowest terms. Throws
/// std::invalid_argument unless p > 0 and q > 0.
inline Lemma4Exponents lemma4_exponents(const Rational& p, const Rational& q) {
  if (!(p > 0) || !(q > 0)) {
    throw std::invalid_argument("Lemma 4 (14): p = p2/p1, q = q2/q1 needs p > 0 and q > 0");
  }
  return {denominator(p), numerator(p), denominator(q), numerator(q)};
}

}  // namespace ppfxt::lemmas
