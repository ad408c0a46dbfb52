// numeric/engine/statistics.hpp: DeviationStats and RatioStats merge in any order to the same
// accumulator (ties to the lower sample index, an exact sum of logarithms), NaN stays the
// largest deviation, and state()/load_state() keep them exactly.
#include "numeric/engine/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric {
namespace {

nlohmann::json at(std::uint64_t i) { return {{"index", i}}; }

/// The deviations of samples 0..n-1, with ties (a value drawn from eight) so the index decides.
double deviation(std::uint64_t i) {
  SampleStream rng(3, "test.deviation", i);
  return static_cast<double>(rng.integer(0, 7));
}

/// Fills `parts` accumulators the way `parts` shards do (sample i in part i % parts) and merges
/// them in reverse order.
template <class Acc, class Add>
Acc sharded(std::uint64_t n, std::uint64_t parts, const Add& add) {
  std::vector<Acc> acc(parts);
  for (std::uint64_t i = 0; i < n; ++i) add(acc[i % parts], i);
  Acc out;
  for (std::uint64_t k = parts; k-- > 0;) out.merge(acc[k]);
  return out;
}

TEST(DeviationStats, ShardsMergedInAnyOrderGiveTheSingleRun) {
  constexpr std::uint64_t n = 1000;
  const auto add = [](DeviationStats& d, std::uint64_t i) {
    d.add(
        deviation(i), [&] { return at(i); }, i);
  };
  DeviationStats single;
  for (std::uint64_t i = 0; i < n; ++i) add(single, i);
  for (std::uint64_t parts : {2u, 3u, 7u}) {
    const DeviationStats merged = sharded<DeviationStats>(n, parts, add);
    EXPECT_EQ(merged.max_dev, single.max_dev) << parts;
    EXPECT_EQ(merged.where, single.where) << parts;  // the lowest index of the largest value
    EXPECT_EQ(merged.samples, n);
  }
  EXPECT_EQ(single.max_dev, 7);
  for (std::uint64_t i = 0; i < single.where_index; ++i) EXPECT_LT(deviation(i), 7) << i;
}

TEST(DeviationStats, NaNStaysTheLargestDeviation) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DeviationStats d;
  d.add(
      1, [] { return at(0); }, 0);
  d.add(
      nan, [] { return at(1); }, 1);
  d.add(
      5, [] { return at(2); }, 2);  // larger than 1, but not than NaN
  EXPECT_TRUE(std::isnan(d.max_dev));
  EXPECT_EQ(d.where, at(1));
  DeviationStats other;
  other.add(
      9, [] { return at(3); }, 3);
  other.merge(d);
  EXPECT_TRUE(std::isnan(other.max_dev));
  EXPECT_EQ(other.where, at(1));
  // Zero deviations name no point, as before any sample.
  DeviationStats zero;
  zero.add(
      0, [] { return at(0); }, 0);
  EXPECT_EQ(zero.where, nlohmann::json::object());
}

TEST(DeviationStats, StateRoundTripsExactly) {
  DeviationStats d;
  d.add(
      std::numeric_limits<double>::quiet_NaN(), [] { return at(4); }, 4);
  d.add(
      0.1, [] { return at(5); }, 5);
  DeviationStats back;
  back.load_state(d.state());
  EXPECT_TRUE(std::isnan(back.max_dev));
  EXPECT_EQ(back.state(), d.state());
  EXPECT_EQ(back.samples, 2u);
}

TEST(RatioStats, ShardsMergedInAnyOrderGiveTheSingleRun) {
  constexpr std::uint64_t n = 30'000;
  const auto ratio = [](std::uint64_t i) {
    SampleStream rng(5, "test.ratio", i);
    // Ratios over 30 decades (their logarithms' double sum depends on the order), with ties.
    return rng.chance(0.1) ? 1e-15 : rng.log_uniform(1e-15, 1e15);
  };
  const auto add = [&](RatioStats& r, std::uint64_t i) {
    r.add(
        ratio(i), ratio(i) > 1, [&] { return at(i); }, i);
  };
  RatioStats single;
  for (std::uint64_t i = 0; i < n; ++i) add(single, i);
  // The double sum of the logarithms in the shards' order differs from the single run's.
  double by_index = 0, by_shard = 0;
  for (std::uint64_t i = 0; i < n; ++i) by_index += std::log(ratio(i));
  for (std::uint64_t k = 0; k < 3; ++k)
    for (std::uint64_t i = k; i < n; i += 3) by_shard += std::log(ratio(i));
  ASSERT_NE(by_index, by_shard);
  for (std::uint64_t parts : {2u, 3u}) {
    const RatioStats merged = sharded<RatioStats>(n, parts, add);
    EXPECT_EQ(merged.json(), single.json()) << parts;
    EXPECT_EQ(merged.geometric_mean(), single.geometric_mean()) << parts;
  }
  EXPECT_EQ(single.min_ratio, 1e-15);
  EXPECT_EQ(single.at_min, at(single.min_index));
  for (std::uint64_t i = 0; i < single.min_index; ++i) EXPECT_GT(ratio(i), 1e-15) << i;
  RatioStats back;
  back.load_state(single.state());
  EXPECT_EQ(back.json(), single.json());
  EXPECT_EQ(back.state(), single.state());
}

}  // namespace
}  // namespace ppfxt::numeric
