// Claims checked on the closed-loop runs of Section IV (scenarios/sim1.toml, sim2.toml):
//   theorem1.funnel          Theorem 1: e1 stays in (K_l, K_u), lies in [-e_inf, ebar_inf] from
//                            Ts on, and every signal stays bounded (proposed law, UBF (29)/(30)).
//   fig2.control_effort   Remark 3 / Fig. 2: a suitable m, n reduces the control effort
//                            (int u1^2 dt and peak |u1|) against the classical barrier.
//   theorem1.settling_bound  (38)-(40) with Lemma 1: the fixed-time bound T1 (5) for the Sim I
//                            gains against the simulated time V(t) of (38) takes to enter its
//                            residual set (4), on the Sim I runs and on runs of the Sim I laws
//                            that start far outside it (far_start_scenario).
//   fig3.small_overshoot     Fig. 3: the proposed law's e1 overshoots 0 on its approach less
//                            than the law without PF and the CFB law do on theirs
//                            (numeric/control/overshoot.hpp).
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

#include <cstdint>
#include <optional>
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

/// fig3.small_overshoot: holds iff the proposed run's approach overshoot (how far e1 goes past
/// 0 before its first turning point, numeric/control/overshoot.hpp) is smaller than that of
/// every comparison run; fails otherwise, with the first run that overshoots at least as much as
/// the witness. Each run's steady oscillation (max |e1| over the last `window` seconds) is
/// reported beside it and does not enter the verdict.
ClaimResult check_small_overshoot(const RunEvidence& proposed,
                                  const std::vector<RunEvidence>& comparisons, double window);

/// mu1, mu2 of (40) (exponents (1+p)/2, (1+q)/2 in Lemma 1's p, q; mu3 = 0, tau as given).
lemmas::SettlingParams<double> lyapunov_rates(const ProposedLawParams& law, double tau);

/// V of (38) at one sample (dbar1 = the disturbance bound [rad/s^2]).
double lyapunov_V(const Sample& s, double lambda1, double dbar1);

/// V of (38) along a run against a residual level R (the set (4) of Lemma 1, V <= R).
struct SettlingEntry {
  double V0 = 0;              ///< V at the first sample
  double V_max = 0;           ///< max V over the samples
  bool left = false;          ///< some sample has V > R (V0 > R: the run starts outside)
  double t_last_outside = 0;  ///< the last sample with V > R [s] (left only)
  bool inside_at_end = true;  ///< V <= R at the last sample
  /// The first sample from which V <= R to the end of the run [s]: set only when the run has a
  /// sample with V > R, is inside at its last sample and reached the horizon (completed), i.e.
  /// when an entry into the residual set was measured.
  std::optional<double> t_enter;
  double t_end = 0;  ///< the last sample [s]
};

/// V of (38) with lambda1, dbar1 along the recorded samples of `r` against `level`.
/// Throws std::invalid_argument when r has no samples.
SettlingEntry settling_entry(const RunResult& r, double lambda1, double dbar1, double level);

/// theorem1.settling_bound: T1 of (5) with mu1, mu2 of the corrected (39) (theorem1::rates_40)
/// and mu3 (one per run) against the time V of (38) enters the residual set (4) for good.
///   fails      some run has V above the residual level at a sample after T1 (witness: the run);
///   undecided  no run enters the set from outside within its horizon (runs that start inside
///              it measure no entry time; those still outside at the horizon, T1 beyond it, or
///              stopped early, none either);
///   loose      every measured entry time is below T1 and T1 exceeds the latest by more than
///              kLooseFactor (tight = that entry time and T1); holds otherwise.
/// Throws std::invalid_argument unless there is one mu3 per run and >= 1 run.
ClaimResult check_settling_bound(const std::vector<RunEvidence>& runs, double dbar1, double tau,
                                 const std::vector<double>& mu3);

/// The far-start draws: Omega_hat(0) uniform in [kFarOmegaLo, kFarOmegaHi] [rad/s^2] (an
/// estimate of the disturbance bound 0.3 that is 2 to 10 times too large: V's Omega term alone
/// is 1.4 to 47 against the residual level 0.737 of the Sim I gains), and zeta1(0), zeta2(0) of
/// either sign with |zeta_i(0)| uniform in [kFarZetaLo, kFarZetaHi] (above the (41) bound 1.21 of
/// the Sim I gains, so that the states too start outside their residual set).
inline constexpr double kFarOmegaLo = 2, kFarOmegaHi = 10;
inline constexpr double kFarZetaLo = 2, kFarZetaHi = 4;
/// Far-start runs in verify: two per Sim I law of the designed UBF (about 1 s of CPU each).
inline constexpr std::uint64_t kFarStartRuns = 8;

/// The far-start runs of theorem1.settling_bound and theorem1.residual41: `sim1` with its runs of
/// the designed UBFs (29)/(30) only (not the classical ppc barrier), run i (i < runs) a copy of
/// the (i mod their count)-th with Omega_hat(0), zeta1(0), zeta2(0) drawn from
/// SampleStream(seed, "theorem1.far_start.<omega_hat_0|zeta1_0|zeta2_0>", i) as above and named
/// "<its name>_far<i>". x1(0), x2(0) stay the scenario's, so e1(0) is the start the funnel (21)
/// is built for. Throws std::invalid_argument when sim1 has no such run or runs = 0.
Scenario far_start_scenario(const Scenario& sim1, std::uint64_t seed, std::uint64_t runs);

/// A bound is reported `loose` when it exceeds the simulated value more than this factor.
inline constexpr double kLooseFactor = 2.0;

}  // namespace ppfxt::numeric
