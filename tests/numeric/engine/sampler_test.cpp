// numeric/engine/sampler.hpp: counter-based streams are pure functions of (seed, key, index), stay
// in their domains and reach the domain edges.
#include "numeric/engine/sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ppfxt::numeric {
namespace {

// SplitMix64 finaliser on known inputs (Steele, Lea, Flood 2014 reference implementation run from
// state 0: the first outputs of the generator are mix64 of k * golden gamma, k = 0, 1, ...).
TEST(Sampler, Mix64KnownValues) {
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(Sampler, StreamKeyIsFnv1a) {
  // FNV-1a 64 of "" and "a" (published test vectors).
  EXPECT_EQ(stream_key(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(stream_key("a"), 0xaf63dc4c8601ec8cULL);
}

TEST(Sampler, SameSeedKeyIndexGivesSameDraws) {
  SampleStream a(7, "claim.x", 12345), b(7, "claim.x", 12345);
  for (int j = 0; j < 16; ++j) EXPECT_EQ(a.bits(), b.bits());
}

TEST(Sampler, DifferentSeedKeyOrIndexDiffer) {
  const std::uint64_t base = SampleStream(7, "claim.x", 1).bits();
  EXPECT_NE(SampleStream(8, "claim.x", 1).bits(), base);
  EXPECT_NE(SampleStream(7, "claim.y", 1).bits(), base);
  EXPECT_NE(SampleStream(7, "claim.x", 2).bits(), base);
}

TEST(Sampler, Uniform01IsInsideTheOpenInterval) {
  double lo = 1, hi = 0, sum = 0;
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) {
    const double u = SampleStream(1, "u", static_cast<std::uint64_t>(i)).uniform01();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u), hi = std::max(hi, u), sum += u;
  }
  // The mean of 1e5 uniforms has standard deviation 0.29/sqrt(1e5) = 9e-4: 6 sigma.
  EXPECT_NEAR(sum / kDraws, 0.5, 6 * 9.2e-4);
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
}

TEST(Sampler, LogUniformCoversEveryDecade) {
  std::vector<int> per_decade(24, 0);
  for (int i = 0; i < 24000; ++i) {
    const double x = SampleStream(3, "lu", static_cast<std::uint64_t>(i)).log_uniform(1e-12, 1e12);
    ASSERT_GE(x, 1e-12 * (1 - 1e-15));
    ASSERT_LE(x, 1e12 * (1 + 1e-15));
    const int d = std::clamp(static_cast<int>(std::floor(std::log10(x))) + 12, 0, 23);
    ++per_decade[static_cast<std::size_t>(d)];
  }
  for (int n : per_decade) EXPECT_GT(n, 700) << "a decade is under-sampled";
  EXPECT_THROW(SampleStream(1, "x", 0).log_uniform(0, 1), std::invalid_argument);
}

TEST(Sampler, EdgeBiasedReachesBothEndsAndStaysInside) {
  double closest_lo = 1, closest_hi = 1;
  for (int i = 0; i < 20000; ++i) {
    const double x = SampleStream(5, "edge", static_cast<std::uint64_t>(i)).edge_biased(0.0, 1.0);
    ASSERT_GT(x, 0.0);
    ASSERT_LT(x, 1.0);
    closest_lo = std::min(closest_lo, x);
    closest_hi = std::min(closest_hi, 1.0 - x);
  }
  EXPECT_LT(closest_lo, 1e-13);
  EXPECT_LT(closest_hi, 1e-13);
  EXPECT_THROW(SampleStream(1, "x", 0).edge_biased(1.0, 1.0), std::invalid_argument);
}

TEST(Sampler, IntegerStaysInRangeAndHitsBothEnds) {
  bool lo = false, hi = false;
  for (int i = 0; i < 2000; ++i) {
    const auto k = SampleStream(9, "int", static_cast<std::uint64_t>(i)).integer(2, 16);
    ASSERT_GE(k, 2);
    ASSERT_LE(k, 16);
    lo |= k == 2, hi |= k == 16;
  }
  EXPECT_TRUE(lo && hi);
  EXPECT_THROW(SampleStream(1, "x", 0).integer(3, 2), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
