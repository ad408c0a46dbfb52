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

  /// n1(t), n2(t); both 0 when !active().
  void at(double t, double& n1, double& n2) const noexcept {
    n1 = n2 = 0;
    if (!active()) return;
    const double k = std::floor(t / period);
    const auto index = static_cast<std::uint64_t>(k < 0 ? 0 : k);
    SampleStream s(seed, stream_key("montecarlo.noise") ^ mix64(run), index);
    n1 = sd_x1 * standard_normal(s.uniform01());
    n2 = sd_x2 * standard_normal(s.uniform01());
  }

  /// The standard normal quantile at u in (0, 1): -sqrt(2) erfc^-1(2u).
  static double standard_normal(double u) noexcept {
    using namespace boost::math::policies;
    using quiet = policy<domain_error<ignore_error>, overflow_error<ignore_error>,
                         evaluation_error<ignore_error>>;
    return -std::sqrt(2.0) * boost::math::erfc_inv(2 * u, quiet());
  }
};

}  // namespace ppfxt::numeric
