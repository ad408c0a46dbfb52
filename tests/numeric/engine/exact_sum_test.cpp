// numeric/engine/exact_sum.hpp: the sum is exact, rounded once (ties to even), does not depend
// on the order or grouping of its terms, and survives state()/load_state().
#include "numeric/engine/exact_sum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric {
namespace {

double sum_of(const std::vector<double>& xs) {
  ExactSum s;
  for (double x : xs) s.add(x);
  return s.value();
}

/// Terms spanning 60 decades, both signs: their double sum depends on the order.
std::vector<double> wide_terms(std::size_t n) {
  std::vector<double> xs;
  for (std::size_t i = 0; i < n; ++i) {
    SampleStream rng(1, "test.exact_sum", i);
    xs.push_back((rng.chance(0.5) ? -1 : 1) * rng.log_uniform(1e-30, 1e30));
  }
  return xs;
}

TEST(ExactSum, KeepsWhatADoubleSumLoses) {
  const double big = std::ldexp(1.0, 60);
  EXPECT_EQ(sum_of({big, 1.0, -big}), 1.0);  // the double sum is 0
  EXPECT_EQ(sum_of({1e300, 1e-300, -1e300}), 1e-300);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sum_of({tiny, tiny, tiny}), 3 * tiny);
  EXPECT_EQ(sum_of({1.5, -1.5}), 0.0);
  EXPECT_EQ(sum_of({}), 0.0);
  EXPECT_EQ(sum_of({-2.5, 1.0}), -1.5);
  const double max = std::numeric_limits<double>::max();
  EXPECT_EQ(sum_of({max, max, -max}), max);  // the double sum overflows to inf
}

TEST(ExactSum, RoundsOnceToNearestTiesToEven) {
  const double p53 = std::ldexp(1.0, 53);                // doubles above it are even integers
  EXPECT_EQ(sum_of({p53, 1.0}), p53);                    // tie: down to even
  EXPECT_EQ(sum_of({p53, 2.0, 1.0}), p53 + 4);           // tie: up to even
  EXPECT_EQ(sum_of({p53, 1.0, 1e-300}), p53 + 2);        // above the tie: up
  EXPECT_EQ(sum_of({p53, 1.0, -1e-300}), p53);           // below the tie: down
  EXPECT_EQ(sum_of({1.0, 1.0, p53}), p53 + 2);           // a double sum in this order: p53 + 2
  EXPECT_EQ(sum_of({p53, 1.0, 1.0}), p53 + 2);           // in this order: p53
  EXPECT_EQ(sum_of({-p53, -1.0, -1e-300}), -(p53 + 2));  // the same for negative sums
}

TEST(ExactSum, TheOrderAndGroupingOfTheTermsDoNotMatter) {
  std::vector<double> xs = wide_terms(20'000);
  double naive = 0, naive_reversed = 0;
  for (double x : xs) naive += x;
  for (auto it = xs.rbegin(); it != xs.rend(); ++it) naive_reversed += *it;
  ASSERT_NE(naive, naive_reversed);  // the test can see an order change
  const double whole = sum_of(xs);
  std::vector<double> reversed(xs.rbegin(), xs.rend());
  EXPECT_EQ(sum_of(reversed), whole);
  // Three interleaved parts (as shards own i % 3), merged in another order.
  ExactSum part[3];
  for (std::size_t i = 0; i < xs.size(); ++i) part[i % 3].add(xs[i]);
  ExactSum merged;
  merged.merge(part[2]);
  merged.merge(part[0]);
  merged.merge(part[1]);
  EXPECT_EQ(merged.value(), whole);
  // Rounded once: the exact sum minus the result (summed exactly too) is at most half an ulp.
  ExactSum residual = merged;
  residual.add(-whole);
  const double ulp = std::nextafter(std::abs(whole), HUGE_VAL) - std::abs(whole);
  EXPECT_LE(std::abs(residual.value()), ulp / 2);
  EXPECT_NE(residual.value(), 0.0);  // the terms do not sum to a double: rounding was needed
}

TEST(ExactSum, StateRoundTripsExactly) {
  for (const std::vector<double>& xs :
       {wide_terms(1000), std::vector<double>{-3.0, 1e-320}, std::vector<double>{}}) {
    ExactSum s;
    for (double x : xs) s.add(x);
    ExactSum back;
    back.load_state(s.state());
    EXPECT_EQ(back.value(), s.value());
    EXPECT_EQ(back.state(), s.state());
    back.add(1.0);
    s.add(1.0);
    EXPECT_EQ(back.value(), s.value());
  }
}

TEST(ExactSum, NonFiniteTermsAreCounted) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sum_of({1.0, inf}), inf);
  EXPECT_EQ(sum_of({1.0, -inf}), -inf);
  EXPECT_TRUE(std::isnan(sum_of({inf, -inf})));
  EXPECT_TRUE(std::isnan(sum_of({1.0, std::nan("")})));
  ExactSum s;
  s.add(-inf);
  ExactSum back;
  back.load_state(s.state());
  EXPECT_EQ(back.value(), -inf);
}

TEST(ExactSum, AStateNoSumCanHaveIsRefused) {
  ExactSum s;
  s.add(1.0);
  auto j = s.state();
  j["limbs"][0] = std::int64_t{1} << 32;
  ExactSum back;
  EXPECT_THROW(back.load_state(j), std::invalid_argument);
  j = s.state();
  j["offset"] = 1000;
  EXPECT_THROW(back.load_state(j), std::invalid_argument);
  j = s.state();
  j["offset"] = -1;
  EXPECT_THROW(back.load_state(j), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
