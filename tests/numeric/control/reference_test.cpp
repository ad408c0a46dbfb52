// Tests of numeric/control/reference: (42) at known points, and ReferenceTable holding Reference's
// own values at the RK4 stage times (t_i = i h, then t_i + (t_(i+1) - t_i)/2) bit for bit.
#include "numeric/control/reference.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

namespace ppfxt::numeric {
namespace {

const Reference kPaper{M_PI / 18, 0.3 * M_PI, -M_PI / 2};

TEST(Reference, PaperValuesAtKnownTimes) {
  // x1d(0) = A sin(-pi/2) = -A; x1d(T/2) = A with T = 2 pi / omega = 20/3 s; rate(0) = 0.
  EXPECT_NEAR(kPaper.value(0), -M_PI / 18, 1e-16);
  EXPECT_NEAR(kPaper.value(10.0 / 3.0), M_PI / 18, 1e-15);
  EXPECT_NEAR(kPaper.rate(0), 0, 1e-16);
  EXPECT_NEAR(kPaper.rate(5.0 / 3.0), M_PI / 18 * 0.3 * M_PI, 1e-15);
}

TEST(Reference, TableHoldsTheReferenceAtEveryStageTimeBitForBit) {
  const double h = 1e-4;
  const std::uint64_t steps = 20000;
  const ReferenceTable table(kPaper, h, steps);
  ASSERT_EQ(table.size(), 2 * steps + 1);
  EXPECT_EQ(table.reference(), kPaper);
  EXPECT_EQ(table.step(), h);
  const auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  double t = 0;
  for (std::uint64_t i = 0; i <= steps; ++i) {
    const ReferenceTable::Point& p = table.points()[2 * i];
    ASSERT_TRUE(same(p.t, t)) << i;
    ASSERT_TRUE(same(p.x1d, kPaper.value(t)) && same(p.rate, kPaper.rate(t))) << i;
    if (i == steps) break;
    const double t_next = static_cast<double>(i + 1) * h;
    const double mid = t + 0.5 * (t_next - t);
    const ReferenceTable::Point& m = table.points()[2 * i + 1];
    ASSERT_TRUE(same(m.t, mid)) << i;
    ASSERT_TRUE(same(m.x1d, kPaper.value(mid)) && same(m.rate, kPaper.rate(mid))) << i;
    t = t_next;
  }
  // Another reference is another table.
  Reference other = kPaper;
  other.phase = 0;
  EXPECT_FALSE(ReferenceTable(other, h, 2).reference() == kPaper);
  EXPECT_NE(ReferenceTable(other, h, 2).points()[0].x1d, table.points()[0].x1d);
}

}  // namespace
}  // namespace ppfxt::numeric
