// Tests of numeric/control/measurement_noise: HeldNoise and NoiseTable give MeasurementNoise::at's
// values bit for bit, and interval_start is the first time of each hold interval exactly (where
// k period, the obvious answer, is not).
#include "numeric/control/measurement_noise.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

namespace ppfxt::numeric {
namespace {

TEST(MeasurementNoiseTest, HeldNoiseIsTheDrawOfEachTimeBitForBitInAnyOrder) {
  const MeasurementNoise noise{1e-4, 1e-3, 1e-3, 5, 7};
  HeldNoise held(noise);
  // Runge-Kutta stage times of 1e-4 steps, a retried (halved) step that goes back in time, a
  // jump over many periods and back, and t < 0.
  const double times[] = {0.0,    0.00005, 0.00005, 0.0001, 0.00095, 0.001, 0.00105,
                          0.0007, 0.0011,  0.0011,  5.0,    0.0012,  -1e-9, 0.0012};
  for (double t : times) {
    double a1, a2, b1, b2;
    noise.at(t, a1, a2);
    held.at(t, b1, b2);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a1), std::bit_cast<std::uint64_t>(b1)) << t;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a2), std::bit_cast<std::uint64_t>(b2)) << t;
  }
  const MeasurementNoise off{0, 0, 1e-3, 5, 7};
  HeldNoise none(off);
  double n1 = 1, n2 = 1;
  none.at(0.5, n1, n2);
  EXPECT_EQ(n1, 0.0);
  EXPECT_EQ(n2, 0.0);
}

TEST(MeasurementNoiseTest, IntervalStartIsTheFirstTimeOfEachInterval) {
  // Sim II's 1 ms and two periods that are not a decimal step; k up to a 100 s run.
  for (double period : {1e-3, 7e-4, 1.0 / 3.0}) {
    const MeasurementNoise noise{1e-4, 1e-3, period, 5, 7};
    int naive_wrong = 0;
    for (std::uint64_t k = 1; k <= 100000; ++k) {
      const double s = noise.interval_start(k);
      ASSERT_EQ(noise.interval(s), k) << period << " " << k;
      ASSERT_EQ(noise.interval(std::nextafter(s, -INFINITY)), k - 1) << period << " " << k;
      const double guess = static_cast<double>(k) * period;
      if (noise.interval(guess) != k || noise.interval(std::nextafter(guess, -INFINITY)) == k) {
        ++naive_wrong;
      }
    }
    // k period is not the start for some k: the test above would catch an interval_start that
    // returned it.
    EXPECT_GT(naive_wrong, 0) << period;
  }
}

TEST(MeasurementNoiseTest, NoiseTableIsTheDrawOfEveryIntervalBitForBit) {
  const MeasurementNoise noise{1e-4, 1e-3, 1e-3, 5, 7};
  const NoiseTable table(noise, 0.5);
  EXPECT_EQ(table.noise(), noise);
  const std::uint64_t last = noise.interval(0.5) + 1;
  for (std::uint64_t k = 0; k <= last; ++k) {
    double a1, a2, b1 = 0, b2 = 0;
    noise.draw(k, a1, a2);
    ASSERT_TRUE(table.at_interval(k, b1, b2)) << k;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a1), std::bit_cast<std::uint64_t>(b1)) << k;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a2), std::bit_cast<std::uint64_t>(b2)) << k;
  }
  double n1 = 7, n2 = 7;
  EXPECT_FALSE(table.at_interval(last + 1, n1, n2));  // past the table: nothing written
  EXPECT_EQ(n1, 7.0);
  // Another run's table is another table.
  MeasurementNoise other = noise;
  other.run = 8;
  const NoiseTable t8(other, 0.5);
  double c1 = 0, c2 = 0, d1 = 0, d2 = 0;
  ASSERT_TRUE(table.at_interval(3, c1, c2));
  ASSERT_TRUE(t8.at_interval(3, d1, d2));
  EXPECT_NE(c1, d1);
  // No noise: no table.
  const NoiseTable none(MeasurementNoise{0, 0, 1e-3, 5, 7}, 0.5);
  EXPECT_FALSE(none.at_interval(0, n1, n2));
}

}  // namespace
}  // namespace ppfxt::numeric
