// The correctly rounded decimal of a real known only as an Arb ball: the d-significant-digit
// decimal nearest to the exact value (ties to even), printed only when every point of the ball
// rounds to the same decimal. Rounding to nearest is a monotone function of the real, so it is
// constant on the ball [lo, hi] exactly when it takes the same value at lo and at hi; both
// endpoints are exact binary numbers m 2^e, rounded here in exact integer arithmetic (fmpz; for a
// decimal exponent beyond 2^16, through an Arb ball of m 2^e / 10^k, which decides or not). A
// ball that contains 0 decides nothing (not even the sign) unless it is exactly 0 ("0").
//
// The text is C's %.{d}g with the trailing zeros of the fraction dropped (%g without '#'):
// fixed notation for decimal exponents -4 <= E < d, else d.ddde+XX; it is also a JSON number.
// Throws std::invalid_argument for digits < 1 and for a non-finite ball.
#pragma once

#include <optional>
#include <string>

#include "numeric/proof/ball.hpp"

namespace ppfxt::numeric {

/// The decimal d.ddd x 10^exponent10 with `digits` significant digits, as an exact value.
struct Decimal {
  bool negative = false;
  std::string digits;   ///< exactly the requested count, first digit nonzero ("0" for zero)
  long exponent10 = 0;  ///< of the first digit
};

/// The correctly rounded d-digit decimal of every point of `x`, or nothing when the points of
/// x do not all round to the same decimal (or x contains 0 without being exactly 0).
std::optional<Decimal> decided_decimal(const Ball& x, long digits);

/// %g-style text of a decimal (trailing zeros of the fraction dropped): "-0.62956036203540178",
/// "1.5716824633909691e-11", "0".
std::string decimal_text(const Decimal& d);

/// A decimal upper bound of max |x| over the ball with 2 significant digits ("1.3e-9800"),
/// rounded up; for a ball containing 0 that decides no digit.
std::string magnitude_bound_text(const Ball& x);

}  // namespace ppfxt::numeric
