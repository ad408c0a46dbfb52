// Several closed-loop runs of one law simulated together, one run per SIMD lane (lanes = runs), or
// one run alone: the campaigns' step (numeric/control/montecarlo.hpp). The step is that of
// numeric/control/lane_step.hpp: the same RK4 step points and formulas as simulate_metrics, with
// SLEEF's deterministic elementary functions in place of libm's for the law and the plant, so a
// run's metrics are those of simulate_metrics within rounding (the bounds are stated and tested
// in tests/numeric/control/lane_simulation_test.cpp) and, bit for bit, the same at every width
// (avx512: 8 lanes, avx2: 4, off: 1). The step's own arithmetic is the same on every x86-64
// processor; the eta kernel, the campaign's draws and the runs that leave the lanes use libm,
// which gives the same bits wherever glibc picks the same variants of its functions (its FMA
// variants on every processor with FMA, so on every one with AVX2). A lane's result depends on
// its own run only, never on which runs share its group or on its position in it.
//
// A run leaves the lanes and is simulated by simulate_metrics (bit for bit the scalar result)
// where the lane step cannot follow the scalar one: where a Runge-Kutta stage of the run cannot be
// evaluated (the scalar step retries such a step with halved steps), and for every run the lane
// step does not cover (lane_step_applies: the Dormand-Prince integrator, actuator saturation, a
// model file's law). Which runs leave is the same at every width. The rows a lane would send to
// its sink are held until its run is accepted, so a sink sees the rows of one simulation only. A
// campaign may hand each run its noise drawn in advance and the law's reference tabulated at the
// stage times (LaneRun's tables); the lane step then reads them instead of computing them, and
// the results do not change by a bit.
//
// Preconditions: the runs of one call share the law's kind and parameters but e1(0) (each run's
// funnel), the plant, the initial state and the noise, and the simulation options but the noise
// (a campaign's runs of one law, montecarlo.cpp); std::logic_error otherwise. What the laws and
// the simulation throw for bad input propagates (std::invalid_argument, std::domain_error).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "numeric/control/reference.hpp"
#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric {

/// The lane step's instruction set: automatic (the widest the processor has), avx512 (8 lanes),
/// avx2 (4 lanes, AVX2 and FMA) or off (1 lane, no vector instructions). Every one gives the same
/// results bit for bit; only the speed differs.
enum class LaneIsa { automatic, avx512, avx2, off };

/// "auto", "avx512", "avx2", "off"; throws std::invalid_argument naming `what` otherwise.
LaneIsa parse_lane_isa(std::string_view text, const std::string& what);
std::string_view lane_isa_name(LaneIsa isa);

/// The environment variable that caps what `automatic` resolves to, as on a processor without
/// the wider instruction sets: avx512, avx2, off (or auto, or unset: no cap). Explicit requests
/// are not affected.
inline constexpr const char* kLaneIsaCapVariable = "PPFXT_LANE_ISA";

/// The cap of kLaneIsaCapVariable (automatic when unset); throws std::invalid_argument naming the
/// variable when its value is not a LaneIsa name or names an instruction set this processor
/// lacks.
LaneIsa automatic_lane_isa_cap();

/// The instruction set `requested` resolves to on this processor: automatic gives the widest
/// available (off when neither is) up to automatic_lane_isa_cap(); avx512 and avx2 throw
/// std::invalid_argument when the processor lacks them.
LaneIsa resolve_lane_isa(LaneIsa requested);

/// Runs per call for a resolved instruction set: 8 (avx512), 4 (avx2) or 1 (off).
int lane_width(LaneIsa resolved) noexcept;

/// Whether the lane step covers a run of `law` on `plant` with `options` (RK4, no saturation, a
/// built-in funnel and barrier or none, or cfb).
bool lane_step_applies(const Law& law, const PlantParams& plant, const SimOptions& options);

/// One run of a group: what simulate_metrics takes (each pointer valid during the call).
struct LaneRun {
  const Law* law = nullptr;
  const PlantParams* plant = nullptr;
  const FunnelSpec* funnel = nullptr;
  double x1_0 = 0, x2_0 = 0;
  const SimOptions* options = nullptr;
  const SampleSink* sink = nullptr;  ///< may be null
  /// Optional, the campaign's: the run's noise drawn once for every law (its noise() must be
  /// options->noise), and the law's reference at the step's stage times (its reference() and
  /// step() must be the law's and options->step; the same for every run of a group).
  /// std::logic_error where they are not. Values as computed without them, bit for bit.
  const NoiseTable* noise_table = nullptr;
  const ReferenceTable* reference_table = nullptr;
};

struct LaneRunResult {
  RunMetrics metrics;
  bool in_lanes = true;  ///< false: simulated by simulate_metrics
};

/// The runs (at most lane_width(resolve_lane_isa(isa)) of them; every run by simulate_metrics
/// when the lane step does not apply to the group's law).
std::vector<LaneRunResult> simulate_metrics_lanes(const std::vector<LaneRun>& runs, LaneIsa isa);

/// simulate() of one run by the lane step (one lane), every stored row included: the run of a
/// campaign bit for bit. simulate() itself where the lane step does not apply.
RunResult simulate_in_lane(const Law& law, const PlantParams& plant, const FunnelSpec& funnel,
                           double x1_0, double x2_0, const SimOptions& options, LaneIsa isa);

}  // namespace ppfxt::numeric
