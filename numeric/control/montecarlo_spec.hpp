// The [montecarlo] section of a scenario file: which quantities of a Section IV run are drawn at
// random for a robustness campaign (`ppfxt montecarlo`), and from which distribution. The law
// keeps the scenario's nominal plant as its model (36); only the simulated plant (1), the
// disturbance d1(t) = d_amp sin(d_freq t + d_phase), the initial state and the measurements the
// law sees are perturbed. The funnel (21) is rebuilt from each run's own e1(0) = x1(0) - x1d(0),
// as the designer would at t = 0, so every drawn initial state starts inside its funnel.
//
//   [montecarlo]
//   runs = ["sim2_proposed", "sim2_cfb"]     # which [[run]]s (laws) to simulate; default all
//   J_alpha = { dist = "uniform", lo = 0.78, hi = 0.94 }         # [kg m^2], > 0 (1)
//   d_amp = { dist = "normal", mean = 0.3, sd = 0.05, lo = 0.1, hi = 0.5 }  # truncated normal
//   d_freq = { dist = "log_uniform", lo = 0.5, hi = 8 }         # [rad/s], log_uniform needs lo > 0
//   noise_x1 = 1e-4                                             # sd of the x1 measurement [rad]
//
// Every range is checked against the parameter's own constraint (the same as in [plant] and
// [initial]), lo < hi, sd > 0; the parse error names FILE:LINE: montecarlo.key as elsewhere.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ppfxt::numeric {

enum class Distribution { uniform, log_uniform, normal };

/// One drawn quantity: uniform or log-uniform on [lo, hi], or normal(mean, sd) truncated to
/// [lo, hi] (drawn exactly by the inverse CDF on [Phi(lo), Phi(hi)]).
struct ParamRange {
  Distribution dist = Distribution::uniform;
  double lo = 0, hi = 0;    ///< support, lo < hi (log_uniform: lo > 0)
  double mean = 0, sd = 0;  ///< normal only, sd > 0
};

/// What a campaign draws; a quantity without a range keeps the scenario's value.
struct MonteCarloSpec {
  std::vector<std::string> runs;              ///< names of the [[run]]s simulated; empty = all
  std::optional<ParamRange> J_alpha;          ///< [kg m^2], > 0 (1)
  std::optional<ParamRange> L_a;              ///< [m], > 0 (1)
  std::optional<ParamRange> m_body;           ///< [kg], > 0 (m_e derived, plant.hpp)
  std::optional<ParamRange> m_counterweight;  ///< [kg], >= 0
  std::optional<ParamRange> d_amp;            ///< [rad/s^2], >= 0 (Section IV: 0.3)
  std::optional<ParamRange> d_freq;           ///< [rad/s], >= 0 (Section IV: 2)
  std::optional<ParamRange> d_phase;          ///< [rad] (Section IV: 0)
  std::optional<ParamRange> x1;               ///< x1(0) [rad], |x1(0)| <= 1.6
  std::optional<ParamRange> x2;               ///< x2(0) [rad/s]
  double noise_x1 = 0;  ///< sd of the additive white measurement noise on x1 [rad], >= 0
  double noise_x2 = 0;  ///< sd of the noise on x2 [rad/s], >= 0
  /// The noise is held over intervals of this length (a sampled measurement) [s]; 0 = the
  /// simulation step. > 0 when given.
  double noise_period = 0;
};

}  // namespace ppfxt::numeric
