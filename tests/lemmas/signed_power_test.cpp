// Tests of lemmas/signed_power.hpp: the paper's x^(r2/r1) (r1 odd) at values known exactly
// (perfect powers), the double pair with one shared logarithm against the single powers, the
// edge cases the controller's status check relies on (0, inf, NaN), |x|^(r+1), the formal
// GiNaC power, and the refusal of an even denominator.
#include "lemmas/signed_power.hpp"

#include <gtest/gtest.h>

#include <ginac/ginac.h>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace ppfxt::lemmas {
namespace {

/// pow(|x|, r) of a perfect power is within 1 ulp of the exact value in glibc (r itself is a
/// rounded ratio, which moves the result by |r ln|x|| ulps at most: <= 12 ulps here); 16 ulps.
inline constexpr double kPerfectPowerUlps = 16;
/// The shared-logarithm pair against the single pow: exp(r log|x|) carries a relative error of
/// about (1 + |r ln|x||) ulps; with |x| in [1e-6, 1e6] and r <= 11/3, |r ln|x|| < 51: 64 ulps.
inline constexpr double kPairUlps = 64;

double ulps(double got, double want) {
  return std::fabs(got - want) / (std::numeric_limits<double>::epsilon() * std::fabs(want));
}

TEST(SignedPower, PerfectPowersInDoubleAndMp50) {
  struct Case {
    double x;
    Ratio r;
    double want;
  };
  const Case cases[] = {
      {-27, {2, 3}, 9},     // even numerator: |x|^r
      {-27, {5, 3}, -243},  // odd numerator: sign(x)|x|^r
      {-32, {3, 5}, -8},
      {-32, {2, 5}, 4},
      {32, {11, 5}, 2048},
      {-0.125, {1, 3}, -0.5},
      {-1.0 / 128, {3, 7}, -0.125},
      {-32, {16, 5}, 65536},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::to_string(c.x) + "^" + c.r.str());
    const auto d = make_signed_power<double>(c.r, "r");
    EXPECT_LE(ulps(d(c.x), c.want), kPerfectPowerUlps) << d(c.x);
    const auto m = make_signed_power<mp50>(c.r, "r");
    EXPECT_LT(abs(m(mp50(c.x)) - mp50(c.want)), mp50("1e-45") * abs(mp50(c.want)));
  }
}

TEST(SignedPower, PairWithOneLogarithmMatchesTheSinglePowers) {
  const SignedPower<double> p = make_signed_power<double>({3, 5}, "p");
  const SignedPower<double> q = make_signed_power<double>({5, 3}, "q");
  const SignedPower<double> r = make_signed_power<double>({11, 5}, "1+2p");
  const SignedPower<double> e = make_signed_power<double>({16, 5}, "2+2p");  // even numerator
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> lg(-6, 6);
  for (int i = 0; i < 1000; ++i) {
    const double x = (i % 2 ? -1 : 1) * std::pow(10.0, lg(rng));
    double xa, xb;
    signed_power_pair(x, p, q, xa, xb);
    EXPECT_LE(ulps(xa, p(x)), kPairUlps) << x;
    EXPECT_LE(ulps(xb, q(x)), kPairUlps) << x;
    EXPECT_EQ(std::signbit(xa), x < 0);
    signed_power_pair(x, r, e, xa, xb);
    EXPECT_LE(ulps(xa, r(x)), kPairUlps) << x;
    EXPECT_LE(ulps(xb, e(x)), kPairUlps) << x;
    EXPECT_GT(xb, 0);  // |x|^(16/5)
    // |x|^(2+2p) from x^(1+2p), as (36) forms it.
    EXPECT_LE(ulps(abs_pow_plus_one(x, r(x), r), e(x)), kPairUlps) << x;
  }
}

TEST(SignedPower, ZeroInfinityAndNaNPassThrough) {
  const SignedPower<double> q = make_signed_power<double>({5, 3}, "q");
  const SignedPower<double> p = make_signed_power<double>({3, 5}, "p");
  double a, b;
  signed_power_pair(0.0, p, q, a, b);
  EXPECT_EQ(a, 0.0);
  EXPECT_EQ(b, 0.0);
  signed_power_pair(-HUGE_VAL, p, q, a, b);
  EXPECT_EQ(a, -HUGE_VAL);
  EXPECT_EQ(b, -HUGE_VAL);
  signed_power_pair(std::nan(""), p, q, a, b);
  EXPECT_TRUE(std::isnan(a));
  EXPECT_TRUE(std::isnan(b));
}

TEST(SignedPower, GinacGetsTheFormalPower) {
  const GiNaC::realsymbol x("x"), r("r");
  const SignedPower<GiNaC::ex> s{r, true};
  EXPECT_TRUE((s(x) - GiNaC::pow(x, r)).is_zero());
  GiNaC::ex a, b;
  signed_power_pair(GiNaC::ex(x), s, SignedPower<GiNaC::ex>{2 * r, true}, a, b);
  EXPECT_TRUE((b - GiNaC::pow(x, 2 * r)).is_zero());
  EXPECT_TRUE((abs_pow_plus_one(GiNaC::ex(x), a, s) - GiNaC::pow(x, r + 1)).is_zero());
}

TEST(SignedPower, EvenDenominatorIsRefusedByName) {
  try {
    (void)make_signed_power<double>({3, 4}, "p");
    FAIL() << "3/4 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "p = 3/4 needs an odd denominator (x^r must be real for x < 0)");
  }
  const auto ok = make_signed_power<double>({4, 3}, "r");
  EXPECT_FALSE(ok.odd_numerator);
  EXPECT_EQ(ok.exponent, 4.0 / 3.0);
}

}  // namespace
}  // namespace ppfxt::lemmas
