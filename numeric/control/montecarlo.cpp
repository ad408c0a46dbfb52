#include "numeric/control/montecarlo.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <fmt/core.h>

#include <boost/math/special_functions/erf.hpp>

#include "numeric/control/lane_simulation.hpp"
#include "numeric/control/montecarlo_range.hpp"
#include "numeric/engine/workers.hpp"

namespace ppfxt::numeric {

namespace {

/// The standard normal quantile, -inf at u <= 0 and +inf at u >= 1 (erfc_inv throws there).
double phi_inv(double u) {
  if (!(u > 0)) return -std::numeric_limits<double>::infinity();
  if (!(u < 1)) return std::numeric_limits<double>::infinity();
  return -std::sqrt(2.0) * boost::math::erfc_inv(2 * u);
}

/// Draws one quantity from its own stream, or keeps `nominal`.
double drawn(const std::optional<ParamRange>& r, double nominal, std::uint64_t seed,
             const char* key, std::uint64_t index) {
  if (!r) return nominal;
  SampleStream s(seed, std::string("montecarlo.") + key, index);
  return draw_value(*r, s);
}

/// The (run, law) pairs the shard owns, in campaign order.
struct Job {
  std::uint64_t index;
  std::size_t law;
};

/// A model law's axioms (ModelLaw::check_axioms) at run `index`'s drawn e1(0) = e0;
/// DrawnRunError naming the run, its e1(0), the model and the axiom where one fails, or where
/// the model cannot be checked.
void check_model_axioms_at(const RunSpec& law, const ModelLaw& m, double e0, std::uint64_t seed,
                           std::uint64_t index) {
  if (!m.check_axioms) {
    throw DrawnRunError(fmt::format(
        "montecarlo run {}: run {}: its model's axioms cannot be checked at the drawn e1(0): "
        "leave montecarlo.x1 out",
        index, law.name));
  }
  try {
    m.check_axioms(e0);
  } catch (const std::invalid_argument& e) {
    throw DrawnRunError(fmt::format(
        "montecarlo run {} (seed {}) draws e1(0) = x1(0) - x1d(0) = {:.17g}, where the model {} of "
        "run {} breaks an axiom: {} (narrow montecarlo.x1 to where the model's funnel holds)",
        index, seed, e0, m.kernel->name, law.name, e.what()));
  }
}

/// check_model_axioms_at for one drawn run of `law`, where its e1(0) is not the scenario's own
/// (the binding checked that one).
void check_model_axioms_of_draw(const RunSpec& law, const RunSpec& drawn, std::uint64_t seed,
                                std::uint64_t index) {
  const ModelLaw* m = drawn.funnel.model.get();
  if (m && drawn.funnel.params.e0 != law.funnel.params.e0) {
    check_model_axioms_at(law, *m, drawn.funnel.params.e0, seed, index);
  }
}

/// check_model_axioms_at for every owned run of the campaign, each distinct e1(0) once (in
/// parallel), before any run is simulated; the DrawnRunError of the lowest failing run index.
void check_model_axioms_of_draws(const Scenario& sc, const std::vector<const RunSpec*>& laws,
                                 const std::vector<Job>& jobs, const MonteCarloOptions& o) {
  for (const RunSpec* law : laws) {
    const ModelLaw* model = law->funnel.model.get();
    if (!model) continue;
    std::map<double, std::uint64_t> first_run;  // e1(0) -> the first run drawing it
    for (const Job& j : jobs) {
      if (laws[j.law] != law) continue;
      first_run.emplace(run_spec_for(sc, *law, draw_run(sc, o.seed, j.index)).funnel.params.e0,
                        j.index);
    }
    first_run.erase(law->funnel.params.e0);  // checked by the binding
    const std::vector<std::pair<double, std::uint64_t>> values(first_run.begin(), first_run.end());
    std::vector<std::optional<DrawnRunError>> failure(values.size());
    run_tasks(worker_count(o.threads, values.size()), values.size(), [&](std::uint64_t k) {
      try {
        check_model_axioms_at(*law, *model, values[k].first, o.seed, values[k].second);
      } catch (const DrawnRunError& e) {
        failure[k] = e;
      }
    });
    const DrawnRunError* first = nullptr;  // of the lowest run index
    std::uint64_t first_index = 0;
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (failure[k] && (!first || values[k].second < first_index)) {
        first = &*failure[k];
        first_index = values[k].second;
      }
    }
    if (first) throw *first;
  }
}

/// The law of `law` at the drawn start of run `index` (its x1(0), x2(0); the scenario's own start
/// is checked by check_law_start): DrawnRunError naming the run, the draw and the range to
/// narrow where the law fails at t = 0.
void check_start_of_draw(const Scenario& sc, const RunSpec& law, const MonteCarloDraw& d,
                         std::uint64_t seed) {
  if (law.kind == LawKind::cfb) return;  // its start is never refused
  const RunSpec spec = run_spec_for(sc, law, d);
  const std::optional<std::string> why = law_start_failure(spec, d.x1_0, d.x2_0);
  if (!why) return;
  // The drawn coordinate to blame: the one whose nominal value lets the law start.
  const auto starts_from = [&](double x1, double x2) {
    MonteCarloDraw n = d;
    n.x1_0 = x1;
    n.x2_0 = x2;
    return !law_start_failure(run_spec_for(sc, law, n), x1, x2);
  };
  const char* key = "x1 and montecarlo.x2";
  if (starts_from(d.x1_0, sc.x2_0)) {
    key = "x2";
  } else if (starts_from(sc.x1_0, d.x2_0)) {
    key = "x1";
  }
  throw DrawnRunError(fmt::format(
      "montecarlo run {} (seed {}) draws x1(0) = {:.17g}, x2(0) = {:.17g}, where the law of run "
      "{} fails at t = 0 ({}): narrow montecarlo.{}",
      d.index, seed, d.x1_0, d.x2_0, law.name, *why, key));
}

}  // namespace

double draw_value(const ParamRange& r, SampleStream& s) {
  switch (r.dist) {
    case Distribution::uniform:
      if (!std::isfinite(r.hi - r.lo)) {  // a range wider than double: the same point, weighted
        const double u = s.uniform01();
        return std::clamp(r.lo * (1 - u) + r.hi * u, r.lo, r.hi);
      }
      return s.uniform(r.lo, r.hi);
    case Distribution::log_uniform:
      return std::clamp(std::exp(s.uniform(std::log(r.lo), std::log(r.hi))), r.lo, r.hi);
    case Distribution::normal: {
      // numeric/control/montecarlo_range.hpp: mirrored above the mean, so Phi is in its tail.
      const NormalInterval n = normal_interval(r);
      const double z = phi_inv(n.a + (n.b - n.a) * s.uniform01());
      const double x = r.mean + r.sd * (n.mirrored ? -z : z);
      return std::clamp(x, r.lo, r.hi);  // the inverse CDF may round a hair past an end
    }
  }
  throw std::logic_error("draw_value: unknown distribution");
}

MonteCarloDraw draw_run(const Scenario& sc, std::uint64_t seed, std::uint64_t index) {
  if (!sc.montecarlo) throw std::invalid_argument(sc.source + ": no [montecarlo] section");
  const MonteCarloSpec& m = *sc.montecarlo;
  MonteCarloDraw d;
  d.index = index;
  d.plant = sc.plant;
  d.masses = sc.masses;
  d.plant.J_alpha = drawn(m.J_alpha, sc.plant.J_alpha, seed, "J_alpha", index);
  d.plant.L_a = drawn(m.L_a, sc.plant.L_a, seed, "L_a", index);
  d.masses.m_body = drawn(m.m_body, sc.masses.m_body, seed, "m_body", index);
  d.masses.m_counterweight =
      drawn(m.m_counterweight, sc.masses.m_counterweight, seed, "m_counterweight", index);
  if (m.L_a || m.m_body || m.m_counterweight) {
    d.plant.m_e = derive_effective_mass(d.masses, d.plant.L_a);
  }
  d.plant.d_amp = drawn(m.d_amp, sc.plant.d_amp, seed, "d_amp", index);
  d.plant.d_freq = drawn(m.d_freq, sc.plant.d_freq, seed, "d_freq", index);
  d.plant.d_phase = drawn(m.d_phase, sc.plant.d_phase, seed, "d_phase", index);
  d.x1_0 = drawn(m.x1, sc.x1_0, seed, "x1", index);
  d.x2_0 = drawn(m.x2, sc.x2_0, seed, "x2", index);
  d.noise.sd_x1 = m.noise_x1;
  d.noise.sd_x2 = m.noise_x2;
  d.noise.period = m.noise_period > 0 ? m.noise_period : sc.sim.step;
  d.noise.seed = seed;
  d.noise.run = index;
  return d;
}

RunSpec run_spec_for(const Scenario& sc, const RunSpec& law, const MonteCarloDraw& d) {
  RunSpec r = law;
  const double e0 = d.x1_0 - sc.reference.value(0.0);
  r.funnel.params.e0 = e0;
  r.proposed.pf_params.e0 = e0;
  return r;
}

std::vector<const RunSpec*> campaign_laws(const Scenario& sc) {
  std::vector<const RunSpec*> out;
  for (const auto& r : sc.runs) {
    const auto& names = sc.montecarlo ? sc.montecarlo->runs : std::vector<std::string>{};
    if (names.empty() || std::find(names.begin(), names.end(), r.name) != names.end()) {
      out.push_back(&r);
    }
  }
  return out;
}

void Envelope::add(const RunResult& r) {
  for (const auto& s : r.samples) add(s.t, s.e1);
}

void Envelope::add(double t, double e1) {
  const auto k = static_cast<std::size_t>(std::llround(t / dt));
  if (k >= e1_min.size()) {
    e1_min.resize(k + 1, std::numeric_limits<double>::infinity());
    e1_max.resize(k + 1, -std::numeric_limits<double>::infinity());
  }
  e1_min[k] = std::min(e1_min[k], e1);
  e1_max[k] = std::max(e1_max[k], e1);
}

void Envelope::merge(const Envelope& o) {
  if (o.e1_min.size() > e1_min.size()) {
    e1_min.resize(o.e1_min.size(), std::numeric_limits<double>::infinity());
    e1_max.resize(o.e1_max.size(), -std::numeric_limits<double>::infinity());
  }
  for (std::size_t k = 0; k < o.e1_min.size(); ++k) {
    e1_min[k] = std::min(e1_min[k], o.e1_min[k]);
    e1_max[k] = std::max(e1_max[k], o.e1_max[k]);
  }
}

Scenario montecarlo_scenario(const Scenario& sc, std::uint64_t seed, std::uint64_t index) {
  const MonteCarloDraw d = draw_run(sc, seed, index);
  Scenario out = sc;
  out.name = sc.name + "_montecarlo_" + std::to_string(index);
  out.description =
      fmt::format("run {} (seed {}) of the Monte Carlo campaign of {}", index, seed, sc.name);
  out.plant = d.plant;
  out.masses = d.masses;
  out.x1_0 = d.x1_0;
  out.x2_0 = d.x2_0;
  out.sim.noise = d.noise;
  out.runs.clear();
  for (const RunSpec* l : campaign_laws(sc)) {
    out.runs.push_back(run_spec_for(sc, *l, d));
    check_model_axioms_of_draw(*l, out.runs.back(), seed, index);
    check_start_of_draw(sc, *l, d, seed);
  }
  out.figures.clear();
  for (const auto& f : sc.figures) {
    const bool all_present = std::all_of(f.runs.begin(), f.runs.end(), [&](const std::string& n) {
      return std::any_of(out.runs.begin(), out.runs.end(),
                         [&](const RunSpec& r) { return r.name == n; });
    });
    if (all_present) out.figures.push_back(f);
  }
  return out;
}

RunResult resimulate(const Scenario& sc, const RunSpec& law, std::uint64_t seed,
                     std::uint64_t index, LaneIsa lanes) {
  const MonteCarloDraw d = draw_run(sc, seed, index);
  const RunSpec spec = run_spec_for(sc, law, d);
  check_model_axioms_of_draw(law, spec, seed, index);
  SimOptions o = sc.sim;
  o.noise = d.noise;
  return simulate_in_lane(make_law(spec), d.plant, spec.funnel, d.x1_0, d.x2_0, o, lanes);
}

MonteCarloResult run_montecarlo(const Scenario& sc, const MonteCarloOptions& o) {
  if (!sc.montecarlo) throw std::invalid_argument(sc.source + ": no [montecarlo] section");
  if (o.runs < 1) throw std::invalid_argument("montecarlo: --runs must be >= 1");
  const auto laws = campaign_laws(sc);
  MonteCarloResult res;
  for (const RunSpec* l : laws) res.laws.push_back(l->name);
  std::vector<Job> jobs;
  for (std::uint64_t i = 0; i < o.runs; ++i) {
    if (!o.shard.owns(i)) continue;
    for (std::size_t l = 0; l < laws.size(); ++l) jobs.push_back({i, l});
  }
  check_model_axioms_of_draws(sc, laws, jobs, o);
  if (sc.montecarlo->x1 || sc.montecarlo->x2) {  // else every run starts as the scenario does
    for (const Job& j : jobs)
      check_start_of_draw(sc, *laws[j.law], draw_run(sc, o.seed, j.index), o.seed);
  }
  // Tasks: up to lane_width runs of one law, stepped together (lane_simulation.hpp); a run's
  // result does not depend on the runs it is grouped with, so neither do the records. Block-major
  // (the laws of one block of runs one after the other), so the block's noise tables, drawn once
  // for all its laws, are alive for a few blocks at a time only.
  const LaneIsa isa = resolve_lane_isa(o.lanes);
  const auto width = static_cast<std::size_t>(lane_width(isa));
  const std::size_t owned = jobs.size() / laws.size();
  const std::size_t blocks = (owned + width - 1) / width;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t b = 0; b < blocks; ++b) {
    for (std::size_t l = 0; l < laws.size(); ++l) {
      groups.emplace_back();
      for (std::size_t p = b * width; p < std::min(owned, (b + 1) * width); ++p) {
        groups.back().push_back(p * laws.size() + l);
      }
    }
  }
  struct BlockNoise {
    std::mutex lock;
    std::vector<NoiseTable> tables;
    std::size_t laws_left = 0;
  };
  std::vector<std::unique_ptr<BlockNoise>> block_noise(blocks);
  for (auto& b : block_noise) {
    b = std::make_unique<BlockNoise>();
    b->laws_left = laws.size();
  }
  // Each law's reference (42) at the stage times, one table per distinct reference.
  std::vector<std::unique_ptr<ReferenceTable>> reference_tables;
  std::vector<const ReferenceTable*> law_table(laws.size(), nullptr);
  if (isa != LaneIsa::off && !jobs.empty()) {
    const MonteCarloDraw d0 = draw_run(sc, o.seed, jobs[0].index);
    for (std::size_t l = 0; l < laws.size(); ++l) {
      const Reference& r = law_reference(make_law(run_spec_for(sc, *laws[l], d0)));
      for (const auto& t : reference_tables) {
        if (t->reference() == r) law_table[l] = t.get();
      }
      if (!law_table[l]) {
        reference_tables.push_back(
            std::make_unique<ReferenceTable>(r, sc.sim.step, sc.sim.rk4_steps()));
        law_table[l] = reference_tables.back().get();
      }
    }
  }
  const double dt_out = sc.sim.step * sc.sim.output_every;
  std::vector<MonteCarloRecord> records(jobs.size());
  // min and max are exact and commutative, so the envelopes do not depend on the order in which
  // the workers add their runs; one lock per law.
  res.envelopes.assign(laws.size(), Envelope{dt_out, {}, {}});
  std::vector<std::mutex> envelope_lock(laws.size());
  std::atomic<std::uint64_t> done{0};
  run_tasks(worker_count(o.threads, groups.size()), groups.size(), [&](std::uint64_t gi) {
    const std::vector<std::size_t>& group = groups[gi];
    const std::size_t law_index = jobs[group[0]].law;
    const RunSpec& law = *laws[law_index];
    const std::size_t n = group.size();
    std::vector<MonteCarloDraw> draws;
    std::vector<RunSpec> specs;
    std::vector<Law> made;
    std::vector<SimOptions> options;
    std::vector<Envelope> own(n, Envelope{dt_out, {}, {}});
    std::vector<SampleSink> sinks;
    draws.reserve(n), specs.reserve(n), made.reserve(n), options.reserve(n), sinks.reserve(n);
    std::vector<LaneRun> runs(n);
    for (std::size_t k = 0; k < n; ++k) {
      draws.push_back(draw_run(sc, o.seed, jobs[group[k]].index));
      specs.push_back(run_spec_for(sc, law, draws[k]));
      made.push_back(make_law(specs[k]));
      options.push_back(sc.sim);
      options[k].noise = draws[k].noise;
      // Only e1 of the stored rows is kept (in the run's own envelope, merged below).
      Envelope* e = &own[k];
      sinks.emplace_back([e](const Sample& s) { e->add(s.t, s.e1); });
    }
    BlockNoise& noise = *block_noise[gi / laws.size()];
    {
      std::lock_guard lock(noise.lock);
      if (noise.tables.empty() && isa != LaneIsa::off) {
        for (std::size_t k = 0; k < n; ++k) {
          noise.tables.emplace_back(draws[k].noise, sc.sim.horizon);
        }
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      runs[k] = LaneRun{&made[k],      &draws[k].plant, &specs[k].funnel, draws[k].x1_0,
                        draws[k].x2_0, &options[k],     &sinks[k]};
      if (isa != LaneIsa::off) {
        runs[k].noise_table = &noise.tables[k];
        runs[k].reference_table = law_table[law_index];
      }
    }
    const std::vector<LaneRunResult> results = simulate_metrics_lanes(runs, o.lanes);
    {
      std::lock_guard lock(noise.lock);
      if (--noise.laws_left == 0) std::vector<NoiseTable>().swap(noise.tables);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const RunMetrics& m = results[k].metrics;
      MonteCarloRecord& rec = records[group[k]];
      rec.index = jobs[group[k]].index;
      rec.law = law.name;
      rec.in_funnel = m.completed && !m.funnel_exit && !m.law_failure;
      rec.stopped_non_finite = m.stopped_non_finite();
      if (m.funnel_exit) {
        rec.exit_time = m.funnel_exit->t;
      } else if (m.law_failure) {
        rec.exit_time = m.law_failure->t;
      }
      rec.integral_u1_sq = m.integral_u1_sq;
      rec.peak_abs_u1 = m.peak_abs_u1;
      if (m.after_Ts) rec.max_abs_e1_after_Ts = m.max_abs_e1_after_Ts;
      rec.t_enter_residual = m.t_enter_residual;
      rec.draw = draws[k];
      {
        std::lock_guard lock(envelope_lock[law_index]);
        res.envelopes[law_index].merge(own[k]);
      }
      const std::uint64_t finished = ++done;
      if (o.progress) o.progress->update("montecarlo", finished, jobs.size());
    }
  });
  res.records = std::move(records);
  return res;
}

MonteCarloResult merge(const std::vector<MonteCarloResult>& parts) {
  if (parts.empty()) throw std::invalid_argument("merge: no parts");
  MonteCarloResult out;
  out.laws = parts.front().laws;
  out.envelopes.assign(
      out.laws.size(),
      Envelope{parts.front().envelopes.empty() ? 0.0 : parts.front().envelopes.front().dt, {}, {}});
  std::map<std::pair<std::uint64_t, std::size_t>, MonteCarloRecord> by_key;
  for (const auto& p : parts) {
    if (p.laws != out.laws) throw std::invalid_argument("merge: the parts simulate different laws");
    for (const auto& rec : p.records) {
      const auto l = static_cast<std::size_t>(std::find(out.laws.begin(), out.laws.end(), rec.law) -
                                              out.laws.begin());
      if (!by_key.emplace(std::make_pair(rec.index, l), rec).second) {
        throw std::invalid_argument(fmt::format(
            "merge: run {} of {} is in two parts (overlapping shards)", rec.index, rec.law));
      }
    }
    for (std::size_t l = 0; l < out.laws.size(); ++l) out.envelopes[l].merge(p.envelopes[l]);
  }
  for (auto& [k, rec] : by_key) out.records.push_back(std::move(rec));
  return out;
}

}  // namespace ppfxt::numeric
