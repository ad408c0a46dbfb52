// Additive white measurement noise on the states the law sees, x1 + n1(t), x2 + n2(t), for the
// robustness campaigns (numeric/control/montecarlo.hpp; [montecarlo] noise_x1, noise_x2,
// noise_period). The noise is a sampled measurement: n(t) is held constant on the intervals
// [k period, (k+1) period), and n(k) ~ normal(0, sd^2) is a pure function of (seed, run, k)
// through the counter-based SampleStream, so a run is reproducible in any thread or shard and
// every Runge-Kutta stage inside one hold interval sees the same measurement.
// Preconditions: sd_x1, sd_x2 >= 0 and finite; period > 0 when active(). at() is noexcept and
// allocation-free (the controller step's hot path).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <boost/math/special_functions/erf.hpp>

#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric {

struct MeasurementNoise {
  double sd_x1 = 0;        ///< standard deviation of n1 [rad], >= 0
  double sd_x2 = 0;        ///< standard deviation of n2 [rad/s], >= 0
  double period = 0;       ///< hold interval [s], > 0 when active()
  std::uint64_t seed = 0;  ///< campaign seed
  std::uint64_t run = 0;   ///< campaign run index

  bool active() const noexcept { return sd_x1 > 0 || sd_x2 > 0; }
  bool operator==(const MeasurementNoise&) const = default;

  /// n1(t), n2(t); both 0 when !active().
  void at(double t, double& n1, double& n2) const noexcept {
    n1 = n2 = 0;
    if (!active()) return;
    draw(interval(t), n1, n2);
  }

  /// The hold interval k of time t (t < 0 is interval 0). active() only.
  std::uint64_t interval(double t) const noexcept {
    const double k = std::floor(t / period);
    return static_cast<std::uint64_t>(k < 0 ? 0 : k);
  }
  /// The first time of hold interval k >= 1: the least double t with interval(t) >= k (t / period
  /// rounds, so the nearest double to k period may be either side of it). active() only.
  double interval_start(std::uint64_t k) const noexcept {
    double t = static_cast<double>(k) * period;
    while (interval(t) < k) t = std::nextafter(t, INFINITY);
    for (double before = std::nextafter(t, -INFINITY); interval(before) >= k;
         before = std::nextafter(t, -INFINITY)) {
      t = before;
    }
    return t;
  }
  /// n1, n2 on hold interval `index`. active() only.
  void draw(std::uint64_t index, double& n1, double& n2) const noexcept {
    SampleStream s(seed, stream_key("montecarlo.noise") ^ mix64(run), index);
    n1 = sd_x1 * standard_normal(s.uniform01());
    n2 = sd_x2 * standard_normal(s.uniform01());
  }

  /// The standard normal quantile at u in (0, 1): -sqrt(2) erfc^-1(2u).
  static double standard_normal(double u) noexcept {
    using namespace boost::math::policies;
    // promote_double<false>: in double (Boost's default promotes to long double, the x87 code
    // that made the draws a tenth of a campaign's time); erfc^-1 in double is within a few ulps.
    using quiet = policy<domain_error<ignore_error>, overflow_error<ignore_error>,
                         evaluation_error<ignore_error>, promote_double<false>>;
    return -std::sqrt(2.0) * boost::math::erfc_inv(2 * u, quiet());
  }
};

/// MeasurementNoise::at with the last hold interval's draw kept: the Runge-Kutta stages of one
/// run evaluate the measurement 4 times per step, i.e. 4 period/step times per interval (40 for
/// Sim II's 1e-4 s step and 1 ms period), and each draw costs two inverse error functions. The
/// values are those of MeasurementNoise::at bit for bit, in any order of t (a retried step goes
/// back in time). One per run: not to be shared between threads.
class HeldNoise {
 public:
  HeldNoise(const MeasurementNoise& noise) noexcept : noise_(noise) {}
  void at(double t, double& n1, double& n2) noexcept {
    n1 = n2 = 0;
    if (!noise_.active()) return;
    const std::uint64_t k = noise_.interval(t);
    if (!held_ || k != index_) {
      noise_.draw(k, n1_, n2_);
      index_ = k;
      held_ = true;
    }
    n1 = n1_;
    n2 = n2_;
  }

 private:
  const MeasurementNoise& noise_;
  bool held_ = false;
  std::uint64_t index_ = 0;
  double n1_ = 0, n2_ = 0;
};

/// MeasurementNoise::draw of every hold interval up to t = horizon, drawn once: a campaign's
/// laws simulate the same runs, so they share one table per run instead of drawing per law (the
/// values are bit for bit those of MeasurementNoise::at). Allocates 2 doubles per interval
/// (320 KB for Sim II's 20 s at 1 kHz); none when the noise is not active.
class NoiseTable {
 public:
  NoiseTable(const MeasurementNoise& noise, double horizon) : noise_(noise) {
    if (!noise.active()) return;
    const std::uint64_t last = noise.interval(horizon) + 1;  // the last stage may pass horizon
    draws_.resize(2 * (last + 1));
    for (std::uint64_t k = 0; k <= last; ++k) noise.draw(k, draws_[2 * k], draws_[2 * k + 1]);
  }
  const MeasurementNoise& noise() const noexcept { return noise_; }

  /// n1, n2 on hold interval k; false (nothing written) past the table. noise() active only.
  bool at_interval(std::uint64_t k, double& n1, double& n2) const noexcept {
    if (2 * k + 1 >= draws_.size()) return false;
    n1 = draws_[2 * k], n2 = draws_[2 * k + 1];
    return true;
  }

 private:
  MeasurementNoise noise_;
  std::vector<double> draws_;
};

}  // namespace ppfxt::numeric
