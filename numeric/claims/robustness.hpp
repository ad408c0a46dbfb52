// theorem1.robust: Theorem 1 on perturbed plants. The theorem states that, for a plant of the
// class it assumes (bounded lumped disturbance, the funnel's conditions (21)-(24) at the start),
// e1 stays in the funnel (K_l, K_u) for all t: no plant of the class leaves it. A robustness
// campaign (numeric/control/montecarlo.hpp) over the Sim II ranges of scenarios/sim2.toml
// [montecarlo] (plant +-10 %, the disturbance's amplitude, frequency and phase, the start, the
// measurement noise: all of them inside the class, the mismatch being part of the lumped
// disturbance the adaptive law compensates) samples that class. A sampled claim cannot show
// "every plant"; what a campaign shows is:
//   fails  when some run leaves the funnel (or stops before the horizon): that run is a
//          counterexample to the claim as the suite states it, reproducible with
//          `ppfxt simulate scenarios/sim2.toml --montecarlo-run I --seed S`;
//   holds  when every run keeps it -- "no counterexample in the seeded runs", the meaning
//          `holds` has for every sampled claim -- with the 95% Clopper-Pearson interval of the
//          share that keeps the funnel as the measure of what that is worth: k = n runs give the
//          lower end (0.025)^(1/n), i.e. with 95% confidence at most 1 - (0.025)^(1/n) of the
//          sampled plants leave the funnel. The verdict is never `certified`.
// The campaign size is fixed (kRobustRuns), not --samples: one run simulates the 20 s horizon
// with the scenario's step (~0.5 s of CPU), so `--samples 2000` would take minutes; the full
// campaign is `ppfxt montecarlo`.
// Throws std::invalid_argument when the scenario has no [montecarlo] section or no run `law`.
#pragma once

#include <cstdint>
#include <string>

#include "numeric/control/lane_simulation.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

/// Runs of the campaign in `verify`: 16 runs of the proposed law cost about 4-5 s on 2 cores
/// (the budget of a claim) and, all inside, bound the share of plants that leave the funnel below
/// 1 - 0.025^(1/16) = 20.6 % at 95 % confidence.
inline constexpr std::uint64_t kRobustRuns = 16;

/// The step the claim's campaign takes: the scalar step (simulate_metrics), never the lane step,
/// whose instruction set (AVX-512, AVX2 or none) `automatic` picks from the host and whose
/// libmvec functions round differently for each, so that the same seed gave another report on
/// another processor (tests/numeric/claims/robustness_test.cpp forces each one by
/// PPFXT_LANE_ISA). The scalar step is the same code on every x86-64 processor, but it calls
/// glibc's libm (exp, log, sin, cos, pow), which picks an FMA variant of those where the processor
/// has FMA; their last bits differ, and the campaign's quantiles with them (int u1^2 from the 8th
/// significant digit on, measured with GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F). So
/// the claim reports what its verdict rests on (runs in the funnel, their count, the interval,
/// the first run out and its draw) and leaves the quantiles to `ppfxt montecarlo`.
inline constexpr LaneIsa kRobustLanes = LaneIsa::off;

struct RobustOptions {
  std::string law = "proposed";  ///< the [[run]] of the scenario whose law is checked
  std::uint64_t runs = kRobustRuns;
  std::uint64_t seed = 0;
  unsigned threads = 0;  ///< 0 = the hardware concurrency
};

/// theorem1.robust on the campaign of `sc` (its [montecarlo] ranges) for the law `o.law`.
ClaimResult check_robust_funnel(const Scenario& sc, const RobustOptions& o);

/// Registers theorem1.robust (Sim II, scenarios/sim2.toml).
void register_robustness_claims(Registry& r);

}  // namespace ppfxt::numeric
