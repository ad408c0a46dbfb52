// Tests of numeric/proof/ball.hpp: known values enclosed, outward-rounded bounds,
// certainly-predicates, the precision scope, and lemmas/ templates instantiated with Ball.
#include "numeric/proof/ball.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "lemmas/performance_function.hpp"
#include "lemmas/remark1.hpp"

namespace ppfxt {
namespace {

/// pi to 60 digits (OEIS A000796), the reference every pi enclosure must contain.
const char* const kPi60 = "3.14159265358979323846264338327950288419716939937510582097494";

TEST(Ball, ConversionsAreExact) {
  const Ball a(0.1), b(3), c(-7L), d(12u);
  EXPECT_TRUE(a.is_exact());
  EXPECT_EQ(a.midpoint(), 0.1);
  EXPECT_EQ(a.lower(), 0.1);
  EXPECT_EQ(a.upper(), 0.1);
  EXPECT_EQ(b.midpoint(), 3.0);
  EXPECT_EQ(c.midpoint(), -7.0);
  EXPECT_EQ(d.midpoint(), 12.0);
  EXPECT_EQ(a.radius(), 0.0);
}

TEST(Ball, PiIsEnclosedAndBoundsAreOutward) {
  const Ball p = Ball::pi();
  EXPECT_TRUE(Ball::from_string(std::string("[") + kPi60 + " +/- 1e-59]").contains(p));
  // M_PI is below pi: the lower bound must not exceed it; the upper bound is above it.
  EXPECT_LE(p.lower(), M_PI);
  EXPECT_GT(p.upper(), M_PI);
  EXPECT_FALSE(p.contains(M_PI));  // M_PI is not pi, and a 256-bit ball knows it
  EXPECT_LT(p.radius(), 1e-70);
}

TEST(Ball, GammaHalfSquaredIsPi) {
  const Ball g = lemmas::gamma_fn(Ball(0.5));
  const Ball diff = g * g - Ball::pi();
  EXPECT_TRUE(diff.contains_zero());
  EXPECT_LT(diff.radius(), 1e-70);
}

TEST(Ball, ArithmeticWithIntAndDouble) {
  const Ball x = Ball(1) / 3;
  EXPECT_FALSE(x.is_exact());
  EXPECT_TRUE(((x * 3) - 1).contains_zero());
  EXPECT_TRUE((2 + x - 2.0 - x).contains_zero());
  EXPECT_TRUE((-x + x).contains_zero());
  EXPECT_TRUE((pow(Ball(2), 10) - 1024).contains_zero());
  EXPECT_TRUE((pow(Ball(2), -2) - 0.25).contains_zero());
  EXPECT_TRUE((pow(Ball(8), Ball(1) / 3) - 2).contains_zero());
  EXPECT_TRUE((sqrt(Ball(2)) * sqrt(Ball(2)) - 2).contains_zero());
  EXPECT_TRUE((exp(log(Ball(5))) - 5).contains_zero());
  EXPECT_TRUE((sin(Ball::pi() / 6) - 0.5).contains_zero());
  EXPECT_TRUE((cos(Ball::pi() / 3) - 0.5).contains_zero());
  EXPECT_TRUE((atan(Ball(1)) * 4 - Ball::pi()).contains_zero());
  EXPECT_TRUE(
      (cosh(Ball(0.7)) * cosh(Ball(0.7)) - sinh(Ball(0.7)) * sinh(Ball(0.7)) - 1).contains_zero());
  EXPECT_TRUE((tanh(Ball(0.7)) - sinh(Ball(0.7)) / cosh(Ball(0.7))).contains_zero());
  EXPECT_EQ(abs(Ball(-2.5)).midpoint(), 2.5);
}

TEST(Ball, SqrtOfABallDippingBelowZeroStaysFinite) {
  const Ball v = Ball::interval(0, 1e-3);
  const Ball s = sqrt(v * v);  // v*v is [-5e-7, 1e-6] as a ball; sqrt encloses [0, 1e-3]
  EXPECT_TRUE(s.is_finite());
  EXPECT_LE(s.lower(), 0.0);
  EXPECT_GE(s.upper(), 1e-3);
  EXPECT_LT(s.upper(), 2e-3);
}

TEST(Ball, T1FromTheTableIsEnclosed) {
  // tests/lemmas/data/lemmas_table.json (mpmath, 55 digits): the ball of T1 at the table's first
  // parameter set, widened by the table's rounding (1e-54 relative), contains the table value.
  std::ifstream in(std::string(PPFXT_SOURCE_DIR) + "/tests/lemmas/data/lemmas_table.json");
  ASSERT_TRUE(in);
  const auto table = nlohmann::json::parse(in);
  for (const auto& row : table.at("lemma1")) {
    const auto& p = row.at("params");
    auto d = [&](const char* k) { return Ball(std::stod(p.at(k).get<std::string>())); };
    const lemmas::SettlingParams<Ball> s{d("p"), d("q"), d("mu1"), d("mu2"), d("mu3"), d("tau")};
    const Ball t1 = lemmas::settling_time_lemma1(s);
    const Ball want = Ball::from_string(row.at("T1").get<std::string>());
    const Ball widened = t1 + Ball::from_string("[0 +/- 1e-54]") * abs(want);
    EXPECT_TRUE(widened.contains(want)) << t1 << " vs " << want;
    EXPECT_LT(t1.radius(), 1e-60 * want.midpoint());
  }
}

TEST(Ball, CertainlyPredicates) {
  const Ball around_zero = Ball::interval(-1e-3, 2e-3);
  EXPECT_TRUE(around_zero.contains_zero());
  EXPECT_FALSE(around_zero.certainly_positive());
  EXPECT_FALSE(around_zero.certainly_negative());
  EXPECT_FALSE(around_zero < Ball(0));
  EXPECT_FALSE(around_zero > Ball(0));
  EXPECT_TRUE(Ball::interval(1, 2).certainly_positive());
  EXPECT_TRUE(Ball::interval(-2, -1).certainly_negative());
  EXPECT_TRUE(Ball::interval(1, 2) < Ball::interval(2.5, 3));
  EXPECT_LE(Ball::interval(1, 2).lower(), 1.0);
  EXPECT_GE(Ball::interval(1, 2).upper(), 2.0);
  const Ball m = lemmas::max_of(Ball::interval(0, 1), Ball::interval(0.5, 3));
  EXPECT_LE(m.lower(), 0.5);
  EXPECT_GE(m.upper(), 3.0);
}

TEST(Ball, PrecisionScopeRestores) {
  EXPECT_EQ(ball_precision(), kDefaultBallPrecisionBits);
  {
    BallPrecision scope(53);
    EXPECT_EQ(ball_precision(), 53);
    EXPECT_GT(Ball::pi().radius(), 1e-17);  // 53 bits: radius near 2^-52
  }
  EXPECT_EQ(ball_precision(), kDefaultBallPrecisionBits);
  EXPECT_THROW(BallPrecision(1), std::invalid_argument);
}

TEST(Ball, PrintsArbForm) {
  std::ostringstream os;
  os << Ball(0.5);
  EXPECT_EQ(os.str(), "0.50000000000000000000");
  EXPECT_NE(Ball::pi().str(10).find("3.141592654"), std::string::npos);
  EXPECT_THROW(Ball::from_string("abc"), std::invalid_argument);
}

TEST(Ball, LemmaTemplatesInstantiate) {
  // Lemma 3 with a = 2 is arctan: I_2(x) = atan(x) up to the constant I_2(0) = atan(0) - ... .
  const Ball x(0.3);
  const Ball d = (lemmas::lemma3_Ia(2, x) - lemmas::lemma3_Ia(2, Ball(0))) - atan(x);
  EXPECT_TRUE(d.contains_zero());
  EXPECT_TRUE((lemmas::lemma3_full_integral<Ball>(3) - 2 * Ball::pi() / (3 * sqrt(Ball(3))))
                  .contains_zero());
  const lemmas::SettlingParams<Ball> s{Ball(0.6), Ball(5) / 3, Ball(2),
                                       Ball(3),   Ball(0.1),   Ball(0.5)};
  const Ball t1 = lemmas::settling_time_lemma1(s);
  const Ball t1r = lemmas::settling_time_lemma1_reflection(s);
  EXPECT_TRUE((t1 - t1r).contains_zero());
  EXPECT_LT(t1.radius(), 1e-60);
  EXPECT_TRUE((lemmas::settling_time_classical(s) - t1).certainly_positive());
  EXPECT_TRUE(lemmas::lemma8_sqrt_gap(Ball(1.2), Ball(1)).certainly_positive());
  EXPECT_TRUE(lemmas::lemma7_gap(Ball(0.7), Ball(1), Ball(2)).certainly_positive());
  lemmas::PfParams<Ball> pf{Ball(-0.2), Ball(0.05), Ball(0.05), Ball(0.03), Ball(0.03),
                            Ball(1.2),  Ball(1),    Ball(0.5),  Ball(1),    Ball(0.5)};
  const Ball k0 = lemmas::pf(lemmas::PfVariant::sech, lemmas::PfSide::lower, Ball(0), pf);
  EXPECT_TRUE((k0 - (Ball(-0.2) - Ball(0.05))).contains_zero());
}

}  // namespace
}  // namespace ppfxt
