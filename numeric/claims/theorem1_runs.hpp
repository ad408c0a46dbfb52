// The proof of Theorem 1, steps 3-4, along the simulated runs of the proposed law (the claims
// "theorem1.bound40.along_runs" and "theorem1.residual41", registered with the closed-loop claims
// in numeric/claims/closed_loop.cpp, which owns the Section IV runs):
//   check_40_along_runs  (40), dV/dt <= -mu1 V^((1+p)/2) - mu2 V^((1+q)/2) + mu3, at every
//       recorded step after t1 of every run, with mu1, mu2 of the corrected (39)
//       (theorem1::rates_40) and the mu3 (39) needs for the run's law case;
//   check_41  the residual set (41) with those (mu1, mu2, mu3) against the simulated |w_i|,
//       |zeta_i|, and the time the states enter it (measured only on runs that start outside
//       it) against T1.
// Throws std::invalid_argument unless there is one plant and one mu3 per run and >= 1 run.
#pragma once

#include <vector>

#include "numeric/claims/closed_loop.hpp"
#include "numeric/claims/theorem1_proof.hpp"
#include "numeric/control/plant.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric::theorem1 {

/// (40) along runs: min mu3 with dV/dt <= -mu1 V^h - mu2 V^h' + mu3 at every recorded step after
/// t1 (|x1f - alpha1| below kEpsFLevel for good), against the mu3 `mu3_39` of each run's case.
ClaimResult check_40_along_runs(const std::vector<RunEvidence>& runs,
                                const std::vector<PlantParams>& plants,
                                const std::vector<double>& mu3_39, double tau);

/// (41) residual set with (mu1, mu2, mu3) of each run's case against the simulated |w_i|,
/// |zeta_i|: fails if V is above the residual set (4) after T1 or a state exceeds (41) after T1;
/// undecided unless some run's states start above the bound (41) and enter it for good within
/// a completed run (a measured entry time); then loose if (41) exceeds the maximum over the last
/// `tail` of the run or T1 exceeds the latest measured entry time by more than kLooseFactor,
/// holds otherwise.
ClaimResult check_41(const std::vector<RunEvidence>& runs, const std::vector<PlantParams>& plants,
                     const std::vector<double>& mu3_39, double tau, double tail);

}  // namespace ppfxt::numeric::theorem1
