// Monte Carlo robustness campaigns over a scenario's [montecarlo] section
// (numeric/control/montecarlo_spec.hpp): run i draws a perturbed plant, disturbance, initial
// state and measurement noise as a pure function of (seed, i), and simulates every selected law
// on it. Results per law: the fraction of runs that stay in the funnel with its 95%
// Clopper-Pearson interval, quantiles of int u1^2, peak |u1|, max |e1| after Ts and the entry
// time into the residual band, the worst run, and the envelope of e1 against the nominal funnel.
// Shards (`--shard K/N`: run i belongs to shard i mod N) keep their records, so merging the
// shards' records gives exactly the single-run campaign. The runs of one law are stepped together
// by the lane step (MonteCarloOptions::lanes, numeric/control/lane_simulation.hpp); a run's record
// depends on its own (seed, index) only, never on the runs it shares lanes with nor on the lane
// width (8, 4 or 1: the same bits). A block of runs takes every law in turn: the block's
// measurement noise is drawn once for all of them (NoiseTable) and the reference once for the
// campaign (ReferenceTable), the values they would compute, bit for bit.
// Throws std::invalid_argument (naming montecarlo.<key>) when the scenario has no [montecarlo]
// section or an option is out of range; what the laws and the simulation throw propagates.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "numeric/control/lane_simulation.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/simulation.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric {

/// A value from `r` with the draws of `s` (uniform, log-uniform, or the truncated normal by the
/// inverse CDF on [Phi(lo), Phi(hi)]).
double draw_value(const ParamRange& r, SampleStream& s);

/// What run `index` of a campaign simulates.
struct MonteCarloDraw {
  std::uint64_t index = 0;
  PlantParams plant;  ///< the simulated plant (the laws keep the nominal model)
  MassData masses;
  double x1_0 = 0, x2_0 = 0;
  MeasurementNoise noise;
};

/// Draw `index` under `seed`: each quantity from its own stream
/// SampleStream(seed, "montecarlo.<key>", index), so adding a range never shifts the others.
MonteCarloDraw draw_run(const Scenario& sc, std::uint64_t seed, std::uint64_t index);

/// The [[run]] `law` of the scenario set up for the draw: the funnel (21) rebuilt from the drawn
/// e1(0), the measurement noise in the simulation options.
RunSpec run_spec_for(const Scenario& sc, const RunSpec& law, const MonteCarloDraw& d);

/// The laws a campaign simulates: montecarlo.runs, or every [[run]].
std::vector<const RunSpec*> campaign_laws(const Scenario& sc);

/// One (run, law) result.
struct MonteCarloRecord {
  std::uint64_t index = 0;
  std::string law;
  bool in_funnel = false;  ///< reached the horizon and e1 never left (K_l, K_u)
  /// The run stopped where its law had no finite value (RunMetrics::stopped_non_finite): not in
  /// the funnel, but not shown to leave it either.
  bool stopped_non_finite = false;
  std::optional<double> exit_time;
  double integral_u1_sq = 0, peak_abs_u1 = 0;
  std::optional<double> max_abs_e1_after_Ts;  ///< none when the run ended before Ts
  std::optional<double> t_enter_residual;
  MonteCarloDraw draw;
};

/// The envelope of e1 of one law over the campaign, on the output grid t_k = k dt_out.
struct Envelope {
  double dt = 0;
  std::vector<double> e1_min, e1_max;
  void add(const RunResult& r);
  /// One sample (t, e1) of a run, on the grid point nearest t.
  void add(double t, double e1);
  void merge(const Envelope& o);
};

struct MonteCarloOptions {
  std::uint64_t runs = 0;  ///< campaign size N, >= 1
  std::uint64_t seed = 20261212;
  Shard shard{};
  unsigned threads = 0;  ///< 0 = the hardware concurrency
  /// The lane step's width (numeric/control/lane_simulation.hpp) for runs of one law: the speed
  /// only, the records are the same for every value.
  LaneIsa lanes = LaneIsa::automatic;
  /// If set, told after each (run, law) simulation: update("montecarlo", done, total).
  Progress* progress = nullptr;
};

struct MonteCarloResult {
  std::vector<MonteCarloRecord> records;  ///< sorted by (index, law order)
  std::vector<std::string> laws;          ///< law names, in the scenario's order
  std::vector<Envelope> envelopes;        ///< one per law
};

/// A drawn run where a law cannot run: its start fails at t = 0 (law_start_failure), or its e1(0)
/// is where a model law's axiom fails (studies/drawn_axioms.hpp): bad input, named by run index,
/// seed and the draw.
struct DrawnRunError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Runs the campaign's owned runs (every law each). Every law's start is checked at every drawn
/// x1(0), x2(0) (law_start_failure) before any run: DrawnRunError for the lowest run index where
/// one fails. A model law's axioms at the drawn e1(0) are the caller's to check before
/// (studies/drawn_axioms.hpp: the axioms live above this floor).
MonteCarloResult run_montecarlo(const Scenario& sc, const MonteCarloOptions& o);

/// The scenario of run `index` of the campaign: the drawn plant, initial state and noise, the
/// campaign's laws with their funnels rebuilt, and the figures whose runs are all among them
/// (`ppfxt simulate SCENARIO --montecarlo-run I`); DrawnRunError as run_montecarlo (model axioms
/// likewise the caller's).
Scenario montecarlo_scenario(const Scenario& sc, std::uint64_t seed, std::uint64_t index);

/// Re-simulates run `index` of law `law` with its samples (for the CSV of the worst run), by the
/// step the campaign took (the lane step in one lane of `lanes` where it applies, simulate()
/// otherwise), so the metrics are the campaign record's bit for bit.
RunResult resimulate(const Scenario& sc, const RunSpec& law, std::uint64_t seed,
                     std::uint64_t index, LaneIsa lanes = LaneIsa::off);

/// The union of shards' results (the records of run i from the shard that owns it).
MonteCarloResult merge(const std::vector<MonteCarloResult>& parts);

}  // namespace ppfxt::numeric
