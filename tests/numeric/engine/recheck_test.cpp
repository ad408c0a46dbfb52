// numeric/engine/recheck.hpp: a near miss is decided by its 50-digit margin, never by the double
// one; worst cases and witnesses merge across tallies.
#include "numeric/engine/recheck.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

namespace ppfxt::numeric {
namespace {

auto point(int k) {
  return [k] { return nlohmann::json{{"k", k}}; };
}

TEST(MarginTally, ComfortableMarginsAreNotRechecked) {
  MarginTally t;
  int rechecks = 0;
  t.add(
      1.0, 1.0, [&] { return ++rechecks, mp50(1); }, point(0));
  t.add(
      0.5, 1.0, [&] { return ++rechecks, mp50(0.5); }, point(1));
  EXPECT_EQ(rechecks, 0);
  EXPECT_EQ(t.samples(), 2u);
  EXPECT_EQ(t.violations(), 0u);
  EXPECT_DOUBLE_EQ(t.worst_relative_margin(), 0.5);
  EXPECT_EQ(t.worst()["point"]["k"], 1);
  EXPECT_TRUE(t.witness().is_null());
}

TEST(MarginTally, FalseAlarmInDoubleIsSettledByTheRecheck) {
  // The double margin says "violated", the 50-digit one says "holds by 1e-30": not a witness.
  MarginTally t;
  t.add(
      -1e-17, 1.0, [] { return mp50("1e-30"); }, point(7));
  EXPECT_EQ(t.rechecks(), 1u);
  EXPECT_EQ(t.violations(), 0u);
  EXPECT_TRUE(t.witness().is_null());
  EXPECT_NEAR(t.worst()["margin_mp50"].get<double>(), 1e-30, 1e-45);
}

TEST(MarginTally, ConfirmedViolationBecomesTheWitness) {
  MarginTally t;
  t.add(
      -1e-3, 1.0, [] { return mp50("-1e-3"); }, point(3));
  EXPECT_EQ(t.violations(), 1u);
  ASSERT_FALSE(t.witness().is_null());
  EXPECT_EQ(t.witness()["point"]["k"], 3);
  EXPECT_LT(t.witness()["margin_mp50"].get<double>(), 0);
}

TEST(MarginTally, StrictClaimRejectsAnExactZero) {
  MarginTally non_strict(Strictness::non_strict), strict(Strictness::strict);
  non_strict.add(
      0.0, 1.0, [] { return mp50(0); }, point(0));
  strict.add(
      0.0, 1.0, [] { return mp50(0); }, point(0));
  EXPECT_EQ(non_strict.violations(), 0u);
  EXPECT_EQ(strict.violations(), 1u);
}

TEST(MarginTally, NanMarginIsRechecked) {
  MarginTally t;
  int rechecks = 0;
  t.add(
      std::nan(""), 1.0, [&] { return ++rechecks, mp50(1); }, point(0));
  EXPECT_EQ(rechecks, 1);
  EXPECT_EQ(t.violations(), 0u);
}

TEST(MarginTally, MergeKeepsTheSmallestMarginAndAddsCounts) {
  MarginTally a, b;
  a.add(
      0.5, 1.0, [] { return mp50(0.5); }, point(1), 1);
  b.add(
      0.25, 1.0, [] { return mp50(0.25); }, point(2), 2);
  b.add(
      -1.0, 1.0, [] { return mp50(-1); }, point(3), 3);
  a.merge(b);
  EXPECT_EQ(a.samples(), 3u);
  EXPECT_EQ(a.violations(), 1u);
  EXPECT_EQ(a.worst()["point"]["k"], 3);
  EXPECT_EQ(a.witness()["point"]["k"], 3);
}

// A margin of the same tiny size at every precision: what a formula whose terms cancel to below
// the 200-digit resolution looks like to the ladder.
template <class T>
T tiny_margin(T, double rel) {
  return T(rel);
}

TEST(RecheckLadder, DecidesAt200DigitsWhat50CannotAndLeavesTheRestUnresolved) {
  const auto at = [](double rel) {
    return recheck_ladder([rel](auto x) { return tiny_margin(x, rel); }, 1.0, 1e-25);
  };
  EXPECT_TRUE(at(1e-10).resolved);   // 50 digits decide
  const Rechecked mid = at(1e-100);  // only 200 digits decide
  EXPECT_TRUE(mid.resolved);
  EXPECT_GT(mid.margin, 0);
  EXPECT_FALSE(at(1e-170).resolved);  // below kMp200ResolutionRel
  EXPECT_FALSE(at(-1e-170).resolved);
}

// A margin that is 0 at 50 digits but not at 200: the terms agree to 50 digits only.
template <class T>
T zero_at_50_digits(T) {
  if constexpr (std::is_same_v<T, mp50>) {
    return T(0);
  } else {
    return T(1e-120);
  }
}

TEST(RecheckLadder, AZeroAt50DigitsGoesOnTo200DigitsAndIsNeverAnEquality) {
  const Rechecked up =
      recheck_ladder([](auto x) { return zero_at_50_digits(x); }, 1.0, kNearMissRel);
  ASSERT_TRUE(up.resolved);  // decided by the 200-digit rung, not taken as 0 at 50
  EXPECT_GT(up.margin, 0);
  // A 0 at every rung is unresolved: agreement to 200 digits proves no equality either.
  const Rechecked zero = recheck_ladder([](auto x) { return decltype(x)(0); }, 1.0, 1e-25);
  EXPECT_FALSE(zero.resolved);
  MarginTally strict(Strictness::strict);
  strict.add(
      0.0, 1.0, [] { return recheck_ladder([](auto x) { return decltype(x)(0); }, 1.0, 1e-25); },
      point(9));
  EXPECT_EQ(strict.violations(), 0u);
  EXPECT_EQ(strict.unresolved(), 1u);
}

TEST(MarginTally, AnUnresolvedNearMissIsNeitherAViolationNorAWitness) {
  MarginTally strict(Strictness::strict), non_strict(Strictness::non_strict);
  for (MarginTally* t : {&strict, &non_strict}) {
    t->add(
        1e-300, 1.0, [] { return Rechecked::unresolved(); }, point(7), 7);
    EXPECT_EQ(t->violations(), 0u);
    EXPECT_EQ(t->unresolved(), 1u);
    EXPECT_TRUE(t->witness().is_null());
    EXPECT_EQ(t->worst()["point"]["k"], 7);
    EXPECT_TRUE(t->worst().value("sign_unresolved_at_200_digits", false));
  }
  MarginTally other(Strictness::strict);
  other.add(
      -1.0, 1.0, [] { return mp50(-1); }, point(8), 8);
  strict.merge(other);
  EXPECT_EQ(strict.unresolved(), 1u);
  EXPECT_EQ(strict.violations(), 1u);
  EXPECT_EQ(strict.witness()["point"]["k"], 8);  // the confirmed one, not the unresolved one
  MarginTally reloaded(Strictness::strict);      // a shard's stored state keeps the count
  reloaded.load_state(strict.state());
  EXPECT_EQ(reloaded.unresolved(), 1u);
}

}  // namespace
}  // namespace ppfxt::numeric
