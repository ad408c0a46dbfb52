// Claims checked on the closed-loop runs of Section IV (scenarios/sim1.toml, sim2.toml):
//   theorem1.funnel          Theorem 1: e1 stays in (K_l, K_u), lies in [-e_inf, ebar_inf] from
//                            Ts on, and every signal stays bounded (proposed law, UBF (29)/(30)).
//   fig2.control_effort   Remark 3 / Fig. 2: a suitable m, n reduces the control effort
//                            (int u1^2 dt and peak |u1|) against the classical barrier.
//   theorem1.settling_bound  (38)-(40) with Lemma 1: the fixed-time bound T1 (5) for the Sim I
//                            gains against the simulated time V(t) of (38) takes to reach its
//                            residual level.
//   fig3.small_overshoot     Fig. 3: the proposed law's e1 overshoots 0 less than the law
//                            without PF and the CFB law (numeric/control/overshoot.hpp).
// The checkers are functions of run results, so the tests feed them runs that must fail.
// mu1, mu2 of (40) from the coefficients of (39), with x = (w1, w2, zeta1, zeta2,
// (Omega_hat - dbar1)/sqrt(lambda1)) and V = |x|^2/2:
//   sum c_j |x_j|^(1+p) >= c_min (2V)^((1+p)/2)                 (Lemma 6, (1+p)/2 <= 1)
//   sum c_j |x_j|^(1+q) >= c_min 5^((1-q)/2) (2V)^((1+q)/2)     (power means, (1+q)/2 > 1)
// so mu1 = 2^((1+p)/2) min c_j(p), mu2 = 5^((1-q)/2) 2^((1+q)/2) min c_j(q), with the (39)
// coefficients c(p) = {k11/(1+p) - 1/2, k21/(1+p), k11 p/(1+p), k21 p/(1+p),
// (lambda2/2) lambda1^((1+p)/2)} and c(q) = {k12/(1+q) - 1/2, k22/(1+q), k12 q/(1+q), k22 q/(1+q),
// q/(1+q) lambda1^((1+q)/2)} (the Omega terms as printed in (39)). Throws std::domain_error when a
// coefficient is <= 0 (the gains violate (39)).
#pragma once

#include <string>
#include <vector>

#include "lemmas/settling_params.hpp"
#include "numeric/control/lyapunov_trace.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/simulation.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

/// One run as seen by the checkers.
struct RunEvidence {
  std::string scenario;
  const RunSpec* spec = nullptr;
  const RunResult* result = nullptr;
  /// V, dV/dt and (40) along the run as run_scenario traced it (its scenario's plant), or null:
  /// the Theorem 1 checkers then trace the run themselves on the plant they are given.
  const LyapunovTrace* lyapunov = nullptr;
};

/// theorem1.funnel on the given runs: fails with the first offending run as witness.
ClaimResult check_funnel_runs(const std::vector<RunEvidence>& runs);

/// fig2.control_effort: holds iff some designed run has both a smaller int u1^2 and a smaller
/// peak |u1| than the classical run.
ClaimResult check_control_effort(const std::vector<RunEvidence>& designed,
                                 const RunEvidence& classical);

/// fig3.small_overshoot: holds iff the proposed run's far-side peak of e1
/// (numeric/control/overshoot.hpp) is smaller than that of every comparison run; fails
/// otherwise, with the run that overshoots at least as much as the witness.
ClaimResult check_small_overshoot(const RunEvidence& proposed,
                                  const std::vector<RunEvidence>& comparisons);

/// mu1, mu2 of (40) (exponents (1+p)/2, (1+q)/2 in Lemma 1's p, q; mu3 = 0, tau as given).
lemmas::SettlingParams<double> lyapunov_rates(const ProposedLawParams& law, double tau);

/// V of (38) at one sample (dbar1 = the disturbance bound [rad/s^2]).
double lyapunov_V(const Sample& s, double lambda1, double dbar1);

/// The time after which V(t) stays below its residual level, the maximum of V over the last
/// `tail` fraction of the run.
double simulated_settling_time(const RunResult& r, double lambda1, double dbar1, double tail);

/// theorem1.settling_bound: fails if the simulated time exceeds T1; loose if T1 exceeds it by
/// more than kLooseFactor (tight = the simulated time). With `mu3` (one per run): mu1, mu2 of the
/// corrected (39) (theorem1::rates_40) and the simulated time is when V enters the residual set
/// (4) for good; without: the printed (39), mu3 = 0 and the residual level of the last `tail`.
ClaimResult check_settling_bound(const std::vector<RunEvidence>& runs, double dbar1, double tau,
                                 double tail, const std::vector<double>& mu3 = {});

/// A bound is reported `loose` when it exceeds the simulated value more than this factor.
inline constexpr double kLooseFactor = 2.0;

}  // namespace ppfxt::numeric
