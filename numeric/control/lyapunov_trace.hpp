// V of (38), its derivative along the closed loop and the right side of (40), at the recorded
// samples of a run of the proposed law (with or without PF: wherever V of (38) is defined):
//   V     = (Omega_hat - dbar1)^2 / (2 lambda1) + (w1^2 + zeta1^2 + w2^2 + zeta2^2) / 2   (38)
//   dV/dt = lemmas::lyapunov_rate along lemmas::closed_loop_rates: the plant (1) under the law
//           (32)-(37) at the sample's state, with the differentiator error eps_f = x1f - alpha1,
//           dx1f/dt of (33)-(34), dx1d/dt of (42) and d1(t) of Section IV as they are there
//   rhs40 = -mu1 V^((1+p)/2) - mu2 V^((1+q)/2) + mu3                                      (40)
// mu1, mu2 as the proof derives them from the corrected (39) with Lemma 6
// (lemmas::bound39_coefficients, lemmas::bound40_rates, h' = (1+q)/2 > 1 with the power-mean
// constant); mu3 the smallest that makes (40) hold at every recorded sample after t1, the time
// from which the differentiator error |x1f - alpha1| stays below kEpsFLevel (the proof sets
// eps_f = 0 for t > t1). dbar1 of (38) is the disturbance amplitude d_amp of the plant.
// The claims theorem1.bound40.along_runs and theorem1.residual41 (numeric/claims/
// theorem1_proof.cpp) and `ppfxt simulate` (the CSV columns V, dVdt, rhs40) use this one trace.
// Units: V sums squares of quantities of different units (w1, zeta1 those of the transformed
// error z1 of (31), w2, zeta2 rad/s, (Omega_hat - dbar1)/sqrt(lambda1) with Omega_hat in rad/s^2):
// the paper gives it none, written [V]; dV/dt and rhs40 are in [V]/s.
// Preconditions: the samples are those of the law `law` on `plant`; nothing is thrown.
#pragma once

#include <cstdint>
#include <vector>

#include "lemmas/control_law.hpp"
#include "lemmas/rational.hpp"
#include "lemmas/settling_params.hpp"
#include "numeric/control/controller.hpp"
#include "numeric/control/plant.hpp"
#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric {

/// t1: the differentiator error |x1f - alpha1| stays below this from t1 on [rad/s]: 1e-6 is
/// above the level the Sim I / II runs reach after 0.1 s (< 4e-7, scenarios/sim1.toml) and far
/// below every other term of dV/dt.
inline constexpr double kEpsFLevel = 1e-6;

/// V of (38) and dV/dt along the closed loop at one sample.
struct LyapunovPoint {
  double V = 0;      ///< (38)
  double vdot = 0;   ///< dV/dt along (1), (32)-(37)
  double eps_f = 0;  ///< x1f - alpha1 at the sample [rad/s]
};

/// V and dV/dt at one recorded sample of a run of `law` on `plant` (dbar1 = plant.d_amp).
LyapunovPoint lyapunov_at(const ProposedLawParams& law, const PlantParams& plant, const Sample& s);

/// mu1, mu2 of (40) from the corrected (39) with Lemma 6 (exponents (1+p)/2, (1+q)/2); mu3 and
/// tau as given (they do not enter mu1, mu2).
lemmas::SettlingParams<double> bound40_rates_of(const lemmas::ControlGains<double>& gains,
                                                const lemmas::Ratio& p, const lemmas::Ratio& q,
                                                double mu3, double tau);

/// V, dV/dt at every sample of a run, t1, and the smallest mu3 of (40) along the run after t1.
struct LyapunovTrace {
  std::vector<LyapunovPoint> at;         ///< one per sample of the run, in order
  lemmas::SettlingParams<double> s40{};  ///< mu1, mu2 of bound40_rates_of; mu3 = mu3_run
  double t1 = 0;            ///< last sample time with |x1f - alpha1| > kEpsFLevel (0: none)
  double mu3_run = 0;       ///< max over the samples after t1 of dV/dt + mu1 V^h + mu2 V^h'
  double t_of_mu3_run = 0;  ///< the sample time where mu3_run is attained
  double max_abs_eps_f_after_t1 = 0;
  std::uint64_t steps_after_t1 = 0;  ///< samples with t > t1 (0: mu3_run is -inf)
  /// rhs40 of sample i: -mu1 V^h - mu2 V^h' + mu3_run.
  double rhs40(std::size_t i) const;
};

/// The trace of one run of the proposed law (tau as bound40_rates_of).
LyapunovTrace lyapunov_trace(const ProposedLawParams& law, const PlantParams& plant,
                             const RunResult& run, double tau);

}  // namespace ppfxt::numeric
