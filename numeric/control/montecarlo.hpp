// Monte Carlo robustness campaigns over a scenario's [montecarlo] section
// (numeric/control/montecarlo_spec.hpp): run i draws a perturbed plant, disturbance, initial
// state and measurement noise as a pure function of (seed, i), and simulates every selected law
// on it. Results per law: the fraction of runs that stay in the funnel with its 95%
// Clopper-Pearson interval, quantiles of int u1^2, peak |u1|, max |e1| after Ts and the entry
// time into the residual band, the worst run, and the envelope of e1 against the nominal funnel.
// Shards (`--shard K/N`: run i belongs to shard i mod N) keep their records, so merging the
// shards' records gives exactly the single-run campaign. The runs of one law are stepped together
// by the lane step (MonteCarloOptions::lanes, numeric/control/lane_simulation.hpp); a run's record
// depends on its own (seed, index) and on the step only, never on the runs it shares lanes with.
// With the lane step a block of runs takes every law in turn: the block's measurement noise is
// drawn once for all of them (NoiseTable) and the reference once for the campaign
// (ReferenceTable), the values they would compute, bit for bit.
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
  /// The lane step (numeric/control/lane_simulation.hpp) for runs of one law; off: every run by
  /// the scalar simulate_metrics.
  LaneIsa lanes = LaneIsa::automatic;
  /// If set, told after each (run, law) simulation: update("montecarlo", done, total).
  Progress* progress = nullptr;
};

struct MonteCarloResult {
  std::vector<MonteCarloRecord> records;  ///< sorted by (index, law order)
  std::vector<std::string> laws;          ///< law names, in the scenario's order
  std::vector<Envelope> envelopes;        ///< one per law
};

/// A drawn run whose e1(0) is where a model law's axiom fails (or cannot be checked): bad input,
/// named by run index, seed, e1(0), model and axiom with its evidence.
struct DrawnRunError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Runs the campaign's owned runs (every law each). A model law's axioms
/// (ModelLaw::check_axioms) are checked at every distinct drawn e1(0) first, and every law's
/// start at every drawn x1(0), x2(0) (law_start_failure), before any run: DrawnRunError for the
/// lowest run index where one fails.
MonteCarloResult run_montecarlo(const Scenario& sc, const MonteCarloOptions& o);

/// The scenario of run `index` of the campaign: the drawn plant, initial state and noise, the
/// campaign's laws with their funnels rebuilt, and the figures whose runs are all among them
/// (`ppfxt simulate SCENARIO --montecarlo-run I`); DrawnRunError as run_montecarlo.
Scenario montecarlo_scenario(const Scenario& sc, std::uint64_t seed, std::uint64_t index);

/// Re-simulates run `index` of law `law` with its samples (for the CSV of the worst run), by the
/// step the campaign took with `lanes` (off: simulate(); else the lane step where it applies,
/// so the metrics are the campaign record's bit for bit).
RunResult resimulate(const Scenario& sc, const RunSpec& law, std::uint64_t seed,
                     std::uint64_t index, LaneIsa lanes = LaneIsa::off);

/// The union of shards' results (the records of run i from the shard that owns it).
MonteCarloResult merge(const std::vector<MonteCarloResult>& parts);

}  // namespace ppfxt::numeric
