// numeric/control/overshoot: the approach's excursion past 0 up to e1's first turning point and
// the steady oscillation, on trajectories with known values (a monotone approach, an
// underdamped second-order response with its analytic peak exp(-zeta pi/sqrt(1-zeta^2)) |e0|, a
// start above 0, an approach that turns before 0 and crosses it only in the later oscillation),
// and the refusals.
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
  const auto o = measure_overshoot(sampled([](double t) { return -0.2 * std::exp(-t); }, 1e-3, 5),
                                   0.01, 0.01, 1.0);
  EXPECT_FALSE(o.crossed);
  EXPECT_FALSE(o.turned);
  EXPECT_NEAR(o.t_turn, 5.0, 1e-9);  // the approach lasts to the end
  EXPECT_NEAR(o.oscillation, 0.2 * std::exp(-4.0), 1e-12);
  EXPECT_NEAR(o.t_oscillation, 4.0, 1e-9);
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
  const auto o = measure_overshoot(sampled(e, 1e-4, 10), 0.01, 0.02, 2.0);
  const double peak = std::abs(e0) * std::exp(-zeta * M_PI / r);
  ASSERT_TRUE(o.crossed);
  // 1e-4 s samples: the peak is flat there (de/dt = 0), so within 1e-7 of it.
  EXPECT_NEAR(o.peak, peak, 1e-7);
  EXPECT_TRUE(o.turned);
  EXPECT_NEAR(o.t_turn, M_PI / wd, 1e-4);
  EXPECT_NEAR(o.e1_turn, peak, 1e-7);
  EXPECT_NEAR(o.t_cross, (M_PI - std::atan2(r, zeta)) / wd, 1e-4);  // first zero of e
  EXPECT_NEAR(o.percent, 100 * peak / 0.25, 1e-4);
  EXPECT_EQ(o.far_final, 0.02);  // e1(0) < 0: the far side is the upper bound ebar_inf
  EXPECT_NEAR(o.past_final, peak - 0.02, 1e-7);
  // Later excursions (the second far-side peak) are not the approach's overshoot.
  EXPECT_LT(o.t_turn, 2 * M_PI / wd);
}

TEST(Overshoot, StartAboveZeroUsesTheLowerFinalValue) {
  const auto o = measure_overshoot(
      sampled([](double t) { return t < 1 ? 0.3 * (1 - t) : -0.004 * std::sin(M_PI * (t - 1)); },
              1e-3, 3),
      0.003, 0.05, 1.0);
  EXPECT_TRUE(o.crossed);
  EXPECT_NEAR(o.peak, 0.004, 1e-9);
  EXPECT_EQ(o.far_final, 0.003);
  EXPECT_NEAR(o.past_final, 0.001, 1e-9);
}

TEST(Overshoot, ApproachThatTurnsBeforeZeroHasNoneWhateverTheOscillationDoes) {
  // The shape of Sim II's run without PF: e1 rises from -0.24 to a turning point at -0.02 (t = 1),
  // falls back, and only inside the later oscillation (amplitude 4 mrad) does it cross 0. The
  // first zero crossing is not the approach's overshoot.
  const auto e = [](double t) {
    if (t < 1) return -0.24 + 0.22 * std::sin(M_PI / 2 * t);    // turning point at t = 1
    if (t < 2) return -0.02 - 0.01 * std::sin(M_PI * (t - 1));  // back down to -0.03, up again
    return -0.02 * std::exp(-(t - 2)) + 0.004 * std::sin(2 * (t - 2));
  };
  const auto samples = sampled(e, 2e-3, 20);
  const auto o = measure_overshoot(samples, 0.01, 0.01, 10.0);
  EXPECT_TRUE(o.turned);
  EXPECT_NEAR(o.t_turn, 1.0, 2e-3);
  EXPECT_NEAR(o.e1_turn, -0.02, 1e-6);
  EXPECT_FALSE(o.crossed);
  EXPECT_EQ(o.peak, 0.0);
  EXPECT_EQ(o.percent, 0.0);
  EXPECT_EQ(o.past_final, 0.0);
  // e1 does cross 0 later, with a far-side peak near 4 mrad: that is the oscillation.
  double first_cross = -1;
  for (const auto& x : samples) {
    if (x.e1 >= 0) {
      first_cross = x.t;
      break;
    }
  }
  ASSERT_GT(first_cross, o.t_turn);
  EXPECT_EQ(o.window_from, 10.0);
  EXPECT_EQ(o.window_to, 20.0);
  EXPECT_NEAR(o.oscillation, 0.004, 1e-5);
}

TEST(Overshoot, RiseBelowTheToleranceIsNoTurn) {
  // A wiggle of kTurnTolerance / 2 on the approach does not end it; the crossing after it counts.
  const auto e = [](double t) {
    // Crosses 0 at t = 10/11 and is 0.01 past 0 at t = 1; on (0.3, 0.302) held at e1(0.3) less
    // half the tolerance, a rise of s e1 = -e1 by kTurnTolerance / 2 above its running minimum.
    if (t > 0.3 && t < 0.302) return -0.1 + 0.11 * 0.3 - kTurnTolerance / 2;
    return t <= 1 ? -0.1 + 0.11 * t : 0.01 - 0.05 * (t - 1);
  };
  const auto o = measure_overshoot(sampled(e, 1e-3, 2), 0.02, 0.02, 0.5);
  EXPECT_TRUE(o.crossed);
  EXPECT_NEAR(o.t_turn, 1.0, 1e-9);
  EXPECT_NEAR(o.peak, 0.01, 1e-12);
}

TEST(Overshoot, RefusesWhatItCannotMeasure) {
  EXPECT_THROW(measure_overshoot({}, 0.01, 0.01, 1), std::invalid_argument);
  EXPECT_THROW(measure_overshoot(sampled([](double) { return 0.0; }, 1e-3, 1), 0.01, 0.01, 0.5),
               std::invalid_argument);
  EXPECT_THROW(measure_overshoot(sampled([](double t) { return -1 + t; }, 1e-3, 1), 0.01, 0.0, 0.5),
               std::invalid_argument);
  EXPECT_THROW(measure_overshoot(sampled([](double t) { return t > 0.5 ? NAN : -1.0; }, 1e-3, 1),
                                 0.01, 0.01, 0.5),
               std::invalid_argument);
  // The window must lie inside the run.
  EXPECT_THROW(
      measure_overshoot(sampled([](double t) { return -1 + t; }, 1e-3, 1), 0.01, 0.01, 2.0),
      std::invalid_argument);
  EXPECT_THROW(
      measure_overshoot(sampled([](double t) { return -1 + t; }, 1e-3, 1), 0.01, 0.01, 0.0),
      std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
