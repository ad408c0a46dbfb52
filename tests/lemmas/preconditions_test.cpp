// The preconditions of Lemmas 2-4 on exact rationals (lemmas/preconditions.hpp): known cases
// where each holds and fails, the boundaries (a = 2, p + q = 2 up to 1e-300, p -> 1) included.
#include "lemmas/preconditions.hpp"

#include <gtest/gtest.h>

namespace ppfxt::lemmas {
namespace {

Rational r(long long num, long long den = 1) { return Rational(Integer(num), Integer(den)); }

/// 10^k as an exact integer.
Integer pow10(unsigned k) { return boost::multiprecision::pow(Integer(10), k); }

TEST(Lemma2Precondition, HoldsExactlyOnPPlusQEqualsTwo) {
  EXPECT_TRUE(lemma2_holds(r(3, 5), r(7, 5)));
  EXPECT_TRUE(lemma2_holds(r(1, 2), r(3, 2)));
  // p -> 1 and p -> 0 on the line p + q = 2.
  const Rational tiny(Integer(1), pow10(300));
  EXPECT_TRUE(lemma2_holds(1 - tiny, 1 + tiny));
  EXPECT_TRUE(lemma2_holds(tiny, 2 - tiny));
  // Just off the line: p + q = 2 + 1e-300, and 0.6 + 1.4000000000000001.
  EXPECT_FALSE(lemma2_holds(1 - tiny, 1 + 2 * tiny));
  EXPECT_FALSE(lemma2_holds(r(3, 5), r(14000000000000001, 10000000000000000)));
  EXPECT_FALSE(lemma2_holds(r(3, 5), r(5, 3)));
}

TEST(Lemma3Precondition, AIsTheIntegerOfEquation11) {
  // p + q = 2: a = 2 (the boundary a >= 2, where Lemma 3 is Lemma 2).
  Lemma3Order o = lemma3_order(r(3, 5), r(7, 5));
  EXPECT_TRUE(o.holds());
  EXPECT_EQ(o.integer(), 2);
  // (a - 1) p + q = a: p = 1/2, q = 4 gives a = 7; p = 1/2, q = 2 gives a = 3.
  o = lemma3_order(r(1, 2), r(4));
  EXPECT_TRUE(o.holds());
  EXPECT_EQ(o.integer(), 7);
  EXPECT_EQ((o.integer() - 1) * r(1, 2) + r(4), Rational(o.integer()));
  EXPECT_EQ(lemma3_order(r(1, 2), r(2)).integer(), 3);
  // p -> 1: p = 1 - 1e-300, q = 2 gives a = 1 + 10^300.
  const Rational tiny(Integer(1), pow10(300));
  o = lemma3_order(1 - tiny, r(2));
  EXPECT_TRUE(o.holds());
  EXPECT_EQ(o.integer(), pow10(300) + 1);
}

TEST(Lemma3Precondition, FailsOffTheIntegers) {
  // p = 3/5, q = 5/3: a = 8/3.
  Lemma3Order o = lemma3_order(r(3, 5), r(5, 3));
  EXPECT_FALSE(o.holds());
  EXPECT_EQ(o.failure, Lemma3Failure::kNotInteger);
  EXPECT_EQ(o.a, r(8, 3));
  // Just past a = 2: q = 7/5 + 1e-300 gives a = 2 + 2.5e-300.
  const Rational tiny(Integer(1), pow10(300));
  o = lemma3_order(r(3, 5), r(7, 5) + tiny);
  EXPECT_EQ(o.failure, Lemma3Failure::kNotInteger);
  // a = 1 is an integer below 2 (q = 1, outside (3), where a = (q-p)/(1-p) = 1 always).
  o = lemma3_order(r(3, 5), r(1));
  EXPECT_EQ(o.failure, Lemma3Failure::kBelowTwo);
  EXPECT_EQ(o.a, 1);
  // p = 1 has no a.
  EXPECT_THROW(lemma3_order(r(1), r(2)), std::invalid_argument);
}

TEST(Lemma4Precondition, NaturalsInLowestTerms) {
  const Lemma4Exponents e = lemma4_exponents(r(6, 10), r(14, 10));
  EXPECT_EQ(e.p1, 5);
  EXPECT_EQ(e.p2, 3);
  EXPECT_EQ(e.q1, 5);
  EXPECT_EQ(e.q2, 7);
  // p = 1 - 1e-300 = (10^300 - 1)/10^300 (already in lowest terms), q = 3.
  const Rational tiny(Integer(1), pow10(300));
  const Lemma4Exponents f = lemma4_exponents(1 - tiny, r(3));
  EXPECT_EQ(f.p1, pow10(300));
  EXPECT_EQ(f.p2, pow10(300) - 1);
  EXPECT_EQ(f.q1, 1);
  EXPECT_EQ(f.q2, 3);
  // Naturals need p, q > 0.
  EXPECT_THROW(lemma4_exponents(r(0), r(2)), std::invalid_argument);
  EXPECT_THROW(lemma4_exponents(r(-1, 2), r(2)), std::invalid_argument);
  EXPECT_THROW(lemma4_exponents(r(1, 2), r(0)), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::lemmas
