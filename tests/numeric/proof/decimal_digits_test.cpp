// Tests of numeric/proof/decimal_digits: the correctly rounded decimal of a ball (ties to even,
// a carry into the next power of ten), no decimal where the ball straddles a rounding boundary
// or contains 0 without being 0, the %g text, and the magnitude bound rounded up.
#include "numeric/proof/decimal_digits.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "numeric/proof/ball.hpp"

namespace ppfxt::numeric {
namespace {

std::string text(const Ball& x, long digits) {
  const std::optional<Decimal> d = decided_decimal(x, digits);
  return d ? decimal_text(*d) : "(undecided)";
}

TEST(DecimalDigits, AnExactBinaryRoundsToNearestWithTiesToEven) {
  EXPECT_EQ(text(Ball(0.125), 17), "0.125");
  EXPECT_EQ(text(Ball(0.125), 2), "0.12");  // tie: to the even 2
  EXPECT_EQ(text(Ball(0.375), 2), "0.38");  // tie: to the even 8
  EXPECT_EQ(text(Ball(-0.375), 2), "-0.38");
  EXPECT_EQ(text(Ball(9.96), 2), "10");  // carries into the next power of ten
  EXPECT_EQ(text(Ball(0), 17), "0");
}

TEST(DecimalDigits, TheTextIsPercentGWithoutTrailingZeros) {
  EXPECT_EQ(text(Ball(1e20), 17), "1e+20");
  EXPECT_EQ(text(Ball(123456), 3), "1.23e+05");
  EXPECT_EQ(text(Ball(123456), 6), "123456");
  EXPECT_EQ(text(Ball::ratio(15, 1000000), 17), "1.5e-05");
  EXPECT_EQ(text(Ball::ratio(1, 10000), 17), "0.0001");
  EXPECT_EQ(text(Ball::ratio(-1, 3), 17), "-0.33333333333333333");
  // The double 0.1 is not 1/10: its exact value shows from digit 18 on.
  EXPECT_EQ(text(Ball(0.1), 20), "0.10000000000000000555");
}

TEST(DecimalDigits, ABallAcrossARoundingBoundaryOrAroundZeroDecidesNothing) {
  const Ball across = Ball::interval(0.1249999, 0.1250001);
  EXPECT_EQ(text(across, 2), "(undecided)");
  EXPECT_EQ(text(across, 1), "0.1");
  EXPECT_EQ(text(Ball::interval(-1e-30, 1e-30), 1), "(undecided)");
  EXPECT_THROW(decided_decimal(Ball(1), 0), std::invalid_argument);
}

TEST(DecimalDigits, TheMagnitudeBoundIsRoundedUp) {
  const Ball x = Ball::interval(-1e-5, 2e-5);
  const std::string b = magnitude_bound_text(x);
  EXPECT_GE(std::strtod(b.c_str(), nullptr), 2e-5) << b;
  EXPECT_LE(std::strtod(b.c_str(), nullptr), 2.1e-5) << b;
}

}  // namespace
}  // namespace ppfxt::numeric
