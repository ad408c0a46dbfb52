// Exact positive rationals for the exponents the paper writes as ratios of naturals:
//   Lemma 4 (14)-(15): p = p2/p1, q = q2/q1 with p1, p2, q1, q2 in N+;
//   (29), (35): m = m2/m1, n = n2/n1, p, q with odd numerators and denominators.
// Throws std::invalid_argument on a zero or negative denominator or numerator.
#pragma once

#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace ppfxt::lemmas {

struct Ratio {
  std::int64_t num = 0;  ///< numerator, > 0
  std::int64_t den = 1;  ///< denominator, > 0

  /// Reduced form; throws std::invalid_argument unless num > 0 and den > 0.
  static Ratio make(std::int64_t num, std::int64_t den) {
    if (den <= 0 || num <= 0) {
      throw std::invalid_argument("a ratio of naturals needs num > 0 and den > 0; got " +
                                  std::to_string(num) + "/" + std::to_string(den));
    }
    const std::int64_t g = std::gcd(num, den);
    return {num / g, den / g};
  }
  bool is_odd_ratio() const { return (num % 2 != 0) && (den % 2 != 0); }
  template <class T>
  T value() const {
    return T(num) / T(den);
  }
  std::string str() const { return std::to_string(num) + "/" + std::to_string(den); }
  friend bool operator==(const Ratio&, const Ratio&) = default;
};

}  // namespace ppfxt::lemmas
