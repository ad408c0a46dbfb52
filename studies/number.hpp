// A number as the user wrote it, with its exact rational when it has one: what the studies take
// as input (the settling bounds decide their preconditions on `rational`). app/cli.hpp
// parse_number makes one from a command-line value.
#pragma once

#include <optional>
#include <string>

#include <boost/multiprecision/cpp_int.hpp>

#include "lemmas/rational.hpp"
#include "lemmas/scalar.hpp"

namespace ppfxt::studies {

/// Fractions and decimals are exact: "3/5", "0.6" and "6e-1" all give the rational 3/5 (`exact`),
/// and `value` is its nearest double. The irrational forms sqrt(K), pi and e (K a non-negative
/// fraction or decimal), optionally multiplied by a rational in front ("3*pi", "1/2*sqrt(3)")
/// and/or multiplied or divided by one behind ("sqrt(2)/2", "pi/4", "e*2"), are accepted too:
/// `value` is the nearest double of the product (evaluated at 50 digits), `irrational` is set and
/// `exact` is empty. sqrt of a perfect square rational ("sqrt(9/4)") is the exact rational it
/// names.
struct Number {
  std::string text;
  double value = 0;
  /// The exact rational when it has a numerator and denominator that fit in 63 bits (sign kept
  /// in `negative`); empty when the text has more digits than that, when the number is zero or
  /// when it is irrational.
  std::optional<lemmas::Ratio> exact;
  bool negative = false;
  bool irrational = false;  ///< written with sqrt(K) (K not a square), pi or e
  /// The exact rational, sign included, whatever its size (empty when irrational): ranges are
  /// decided on it, and complements such as 1 - p and q - 1 are taken from it.
  std::optional<boost::multiprecision::cpp_rational> rational;
  mp50 value50 = 0;  ///< the value at 50 digits (the exact rational or the irrational form)
};

}  // namespace ppfxt::studies
