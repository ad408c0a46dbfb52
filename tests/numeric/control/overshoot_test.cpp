// numeric/control/overshoot: the far-side peak of the first excursion past 0 on trajectories
// with known values (a monotone approach, an underdamped second-order response with its
// analytic peak exp(-zeta pi/sqrt(1-zeta^2)) |e0|, a start above 0), and the refusals.
#include "numeric/control/overshoot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

namespace ppfxt::numeric {
namespace {

std::vector<Sample> sampled(const std::function<double(double)>& e1, double dt, double end) {
  std::vector<Sample> out;
  for (int i = 0; i * dt <= end; ++i) {
    Sample s{};
    s.t = i * dt;
    s.e1 = e1(s.t);
    out.push_back(s);
  }
  return out;
}

TEST(Overshoot, MonotoneApproachHasNone) {
  const auto o =
      measure_overshoot(sampled([](double t) { return -0.2 * std::exp(-t); }, 1e-3, 5), 0.01, 0.01);
  EXPECT_FALSE(o.crossed);
  EXPECT_EQ(o.peak, 0);
  EXPECT_EQ(o.past_final, 0);
}

TEST(Overshoot, UnderdampedSecondOrderPeak) {
  // e(t) = e0 e^(-zeta w t) (cos(wd t) + zeta/sqrt(1-zeta^2) sin(wd t)), wd = w sqrt(1-zeta^2):
  // the first far-side peak at t = pi/wd is |e0| exp(-zeta pi / sqrt(1 - zeta^2)).
  const double zeta = 0.3, w = 4, e0 = -0.25, r = std::sqrt(1 - zeta * zeta), wd = w * r;
  const auto e = [&](double t) {
    return e0 * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta / r * std::sin(wd * t));
  };
  const auto o = measure_overshoot(sampled(e, 1e-4, 10), 0.01, 0.02);
  const double peak = std::abs(e0) * std::exp(-zeta * M_PI / r);
  ASSERT_TRUE(o.crossed);
  // 1e-4 s samples: the peak is flat there (de/dt = 0), so within 1e-7 of it.
  EXPECT_NEAR(o.peak, peak, 1e-7);
  EXPECT_NEAR(o.t_peak, M_PI / wd, 1e-4);
  EXPECT_NEAR(o.percent, 100 * peak / 0.25, 1e-4);
  EXPECT_EQ(o.far_final, 0.02);  // e1(0) < 0: the far side is the upper bound ebar_inf
  EXPECT_NEAR(o.past_final, peak - 0.02, 1e-7);
  // Later excursions (the second far-side peak) are not the approach's overshoot.
  EXPECT_LT(o.t_peak, 2 * M_PI / wd);
}

TEST(Overshoot, StartAboveZeroUsesTheLowerFinalValue) {
  const auto o = measure_overshoot(
      sampled([](double t) { return t < 1 ? 0.3 * (1 - t) : -0.004 * std::sin(M_PI * (t - 1)); },
              1e-3, 3),
      0.003, 0.05);
  EXPECT_TRUE(o.crossed);
  EXPECT_NEAR(o.peak, 0.004, 1e-9);
  EXPECT_EQ(o.far_final, 0.003);
  EXPECT_NEAR(o.past_final, 0.001, 1e-9);
}

TEST(Overshoot, RefusesWhatItCannotMeasure) {
  EXPECT_THROW(measure_overshoot({}, 0.01, 0.01), std::invalid_argument);
  EXPECT_THROW(measure_overshoot(sampled([](double) { return 0.0; }, 1e-3, 1), 0.01, 0.01),
               std::invalid_argument);
  EXPECT_THROW(measure_overshoot(sampled([](double t) { return -1 + t; }, 1e-3, 1), 0.01, 0.0),
               std::invalid_argument);
  EXPECT_THROW(measure_overshoot(sampled([](double t) { return t > 0.5 ? NAN : -1.0; }, 1e-3, 1),
                                 0.01, 0.01),
               std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
