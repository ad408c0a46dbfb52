#include "numeric/control/lane_simulation.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <variant>

#include "numeric/control/lane_step.hpp"
#include "numeric/control/step_recorder.hpp"

namespace ppfxt::numeric {

LaneIsa parse_lane_isa(std::string_view text, const std::string& what) {
  if (text == "auto") return LaneIsa::automatic;
  if (text == "avx512") return LaneIsa::avx512;
  if (text == "avx2") return LaneIsa::avx2;
  if (text == "off") return LaneIsa::off;
  throw std::invalid_argument(what + " must be auto, avx512, avx2 or off, not '" +
                              std::string(text) + "'");
}

std::string_view lane_isa_name(LaneIsa isa) {
  switch (isa) {
    case LaneIsa::automatic:
      return "auto";
    case LaneIsa::avx512:
      return "avx512";
    case LaneIsa::avx2:
      return "avx2";
    case LaneIsa::off:
      return "off";
  }
  return "off";
}

namespace {

/// Whether the processor has the instruction set (off: every processor).
bool isa_available(LaneIsa isa) {
  if (isa == LaneIsa::off) return true;
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (isa == LaneIsa::avx512) return __builtin_cpu_supports("avx512f");
  if (isa == LaneIsa::avx2) {
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }
#endif
  return false;
}

}  // namespace

LaneIsa automatic_lane_isa_cap() {
  const char* env = std::getenv(kLaneIsaCapVariable);
  if (!env || !*env) return LaneIsa::automatic;
  const LaneIsa cap = parse_lane_isa(env, kLaneIsaCapVariable);
  if (cap == LaneIsa::automatic) return cap;
  if (!isa_available(cap)) {
    throw std::invalid_argument(std::string(kLaneIsaCapVariable) + "=" + env +
                                ": this processor has no such vector instructions");
  }
  return cap;
}

LaneIsa resolve_lane_isa(LaneIsa requested) {
  if (requested == LaneIsa::off) return LaneIsa::off;
  if (requested == LaneIsa::automatic) {
    const LaneIsa cap = automatic_lane_isa_cap();
    if (cap == LaneIsa::off) return LaneIsa::off;
    if (cap != LaneIsa::avx2 && isa_available(LaneIsa::avx512)) return LaneIsa::avx512;
    if (isa_available(LaneIsa::avx2)) return LaneIsa::avx2;
    return LaneIsa::off;
  }
  if (!isa_available(requested)) {
    throw std::invalid_argument("--lanes " + std::string(lane_isa_name(requested)) +
                                ": this processor has no such vector instructions");
  }
  return requested;
}

int lane_width(LaneIsa resolved) noexcept {
  if (resolved == LaneIsa::avx512) return lanes::lanes_of_avx512();
  if (resolved == LaneIsa::avx2) return lanes::lanes_of_avx2();
  return 1;
}

bool lane_step_applies(const Law& law, const PlantParams& plant, const SimOptions& options) {
  if (options.integrator != Integrator::rk4 || plant.saturate) return false;
  const auto* p = std::get_if<ProposedController>(&law);
  return !p || !p->params().funnel || !p->params().model_law;
}

namespace {

/// simulate_metrics of one run, its rows to its sink if it has one.
RunMetrics scalar_run(const LaneRun& r) {
  return simulate_metrics(*r.law, *r.plant, *r.funnel, r.x1_0, r.x2_0, *r.options,
                          r.sink ? *r.sink : SampleSink([](const Sample&) {}));
}

/// The rows a group holds until its runs are accepted, one buffer per lane, kept from one group
/// to the next in a thread (a campaign's 1.5 MB per run would otherwise be fresh pages each
/// time). A thread runs one group at a time.
std::vector<std::vector<Sample>>& held_rows() {
  static thread_local std::vector<std::vector<Sample>> rows;
  return rows;
}

/// The driver's side of the lane step: the hooks of lane_step.hpp over the group's runs.
class Group {
 public:
  Group(const std::vector<LaneRun>& runs) : runs_(runs) {
    const int n = static_cast<int>(runs.size());
    recorders_.reserve(runs.size());
    std::vector<std::vector<Sample>>& held = held_rows();
    if (held.size() < runs.size()) held.resize(runs.size());
    for (int k = 0; k < n; ++k) {
      const LaneRun& r = runs[k];
      std::vector<Sample>* rows = nullptr;
      if (r.sink) {
        rows = &held[k];
        rows->clear();
        rows->reserve(r.options->rk4_stored_rows());
      }
      samples_.push_back(rows);
      recorders_.emplace_back(*r.funnel, reference(), *r.options, law_has_funnel(*r.law), nullptr,
                              rows);
    }
    active_.assign(runs.size(), 1);
    diverted_.assign(runs.size(), 0);
    steps_.assign(runs.size(), 0);
    t_stop_.assign(runs.size(), 0);
  }

  const Reference& reference() const { return law_reference(*runs_[0].law); }

  lanes::LaneHooks hooks() {
    lanes::LaneHooks h;
    h.ctx = this;
    h.measure = [](void* c, double t, double* n1, double* n2) {
      return static_cast<const Group*>(c)->measure(t, n1, n2);
    };
    h.reference = [](void* c, double t, double* x1d, double* rate) {
      static_cast<Group*>(c)->reference_at(t, x1d, rate);
    };
    h.scalar_eta = [](void* c, int k, double t, double e1, double* out) {
      const auto& g = *static_cast<Group*>(c);
      // A lane that has stopped goes on being stepped with the others; its values (no longer
      // inside its funnel) are not looked at, so they need no scalar kernel either.
      if (!g.active_[k]) return StepStatus::non_finite;
      const auto& law = std::get<ProposedController>(*g.runs_[k].law);
      const auto kernel = generated::eta_kernel(law.params().ubf, law.params().pf, false);
      generated::EtaOut o;
      const int rc = kernel ? kernel(law.kernel_pf(), law.kernel_ubf(), t, e1, o)
                            : generated::kInvalidParameter;
      if (rc != generated::kOk) return status_of_kernel_code(rc);
      out[0] = o.z1, out[1] = o.eta1, out[2] = o.eta2;
      return StepStatus::ok;
    };
    h.record = [](void* c, double t, const lanes::LaneRow* rows) {
      return static_cast<Group*>(c)->record(t, rows);
    };
    return h;
  }

  /// The noise of every lane at t (MeasurementNoise::at, from the run's table where it has one)
  /// and the end of the hold interval, the first time any lane's draw changes after t.
  double measure(double t, double* n1, double* n2) const {
    double until = INFINITY;
    for (std::size_t k = 0; k < runs_.size(); ++k) {
      const MeasurementNoise& m = runs_[k].options->noise;
      n1[k] = n2[k] = 0;
      if (!m.active()) continue;
      const std::uint64_t interval = m.interval(t);
      const NoiseTable* table = runs_[k].noise_table;
      if (!table || !table->at_interval(interval, n1[k], n2[k])) m.draw(interval, n1[k], n2[k]);
      // Lanes of one period share the interval's end: computed once for them.
      if (k == 0 || m.period != runs_[k - 1].options->noise.period ||
          !runs_[k - 1].options->noise.active()) {
        until = std::min(until, m.interval_start(interval + 1));
      }
    }
    return until;
  }

  /// x1d(t) and its rate, kept for the last two times (the RK4 stages at t + h/2 share one, the
  /// last stage of a step is the next step point's time within rounding).
  void reference_at(double t, double* x1d, double* rate) {
    for (const RefAt& r : ref_cache_) {
      if (r.valid && r.t == t) {
        *x1d = r.x1d, *rate = r.rate;
        return;
      }
    }
    const Reference& ref = reference();
    RefAt& slot = ref_cache_[ref_next_];
    ref_next_ ^= 1;
    slot = RefAt{true, t, ref.value(t), ref.rate(t)};
    *x1d = slot.x1d, *rate = slot.rate;
  }

  /// The accepted point t of every lane still running; false when none is.
  bool record(double t, const lanes::LaneRow* rows) {
    bool any = false;
    for (std::size_t k = 0; k < runs_.size(); ++k) {
      if (!active_[k]) continue;
      const lanes::LaneRow& r = rows[k];
      if (r.stage_status != StepStatus::ok) {  // the scalar step halves here: it takes the run
        active_[k] = 0;
        diverted_[k] = 1;
        continue;
      }
      if (t > 0) ++steps_[k];
      Sample row{};
      row.z1 = r.z1, row.u1 = r.u1, row.omega_hat = r.omega_hat, row.zeta1 = r.zeta1;
      row.zeta2 = r.zeta2, row.x1f = r.x1f, row.x2f = r.x2f, row.alpha1 = r.alpha1;
      row.w1 = r.w1, row.w2 = r.w2, row.eta1 = r.eta1, row.eta2 = r.eta2;
      if (!recorders_[k].add(t, r.x1d, r.x1, r.x2, r.cost, row, r.status)) {
        active_[k] = 0;
        t_stop_[k] = t;
        continue;
      }
      t_stop_[k] = t;
      any = true;
    }
    return any;
  }

  /// Each run's result: the lane's, or simulate_metrics' where the lane was diverted.
  std::vector<LaneRunResult> results() {
    std::vector<LaneRunResult> out(runs_.size());
    for (std::size_t k = 0; k < runs_.size(); ++k) {
      const LaneRun& r = runs_[k];
      if (diverted_[k]) {
        out[k].metrics = scalar_run(r);
        out[k].in_lanes = false;
        continue;
      }
      RunMetrics& m = recorders_[k].metrics();
      m.rhs_calls = 4 * steps_[k];  // the scalar RK4's count: 4 evaluations per step
      out[k].metrics = recorders_[k].finish(t_stop_[k]);
      if (r.sink) {
        for (const Sample& s : *samples_[k]) (*r.sink)(s);
      }
    }
    return out;
  }

 private:
  struct RefAt {
    bool valid = false;
    double t = 0, x1d = 0, rate = 0;
  };
  const std::vector<LaneRun>& runs_;
  RefAt ref_cache_[2];
  int ref_next_ = 0;
  std::vector<StepRecorder> recorders_;
  std::vector<std::vector<Sample>*> samples_;  ///< the held rows of the runs with a sink
  std::vector<char> active_, diverted_;
  std::vector<std::uint64_t> steps_;
  std::vector<double> t_stop_;
};

/// The group's law and options in the lane step's terms; std::logic_error where the runs do not
/// share them.
lanes::LaneProblem lane_problem(const std::vector<LaneRun>& runs) {
  lanes::LaneProblem p;
  const Law& law0 = *runs[0].law;
  const SimOptions& o0 = *runs[0].options;
  const auto* prop0 = std::get_if<ProposedController>(&law0);
  if (prop0) {
    const ProposedLawParams& pp = prop0->params();
    p.law = pp.funnel ? lanes::LaneLaw::proposed : lanes::LaneLaw::no_pf;
    p.z2 = pp.z2;
    p.constants = prop0->law_constants();
  } else {
    p.law = lanes::LaneLaw::cfb;
    p.cfb = std::get<CfbController>(law0).constants();
  }
  p.lanes = static_cast<int>(runs.size());
  p.step = o0.step;
  p.steps = o0.rk4_steps();
  if (const ReferenceTable* table = runs[0].reference_table) {
    if (!(table->reference() == law_reference(law0) && table->step() == o0.step)) {
      throw std::logic_error("simulate_metrics_lanes: the reference table is not the law's");
    }
    p.reference_points = table->points();
    p.reference_point_count = table->size();
  }
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const LaneRun& r = runs[k];
    const SimOptions& o = *r.options;
    const auto* prop = std::get_if<ProposedController>(r.law);
    const bool same = r.law->index() == law0.index() && o.step == o0.step &&
                      o.horizon == o0.horizon && o.output_every == o0.output_every &&
                      (!prop || (prop->params().funnel == prop0->params().funnel &&
                                 prop->params().ubf == prop0->params().ubf &&
                                 prop->params().pf == prop0->params().pf));
    if (!same) throw std::logic_error("simulate_metrics_lanes: the runs do not share one law");
    if (r.noise_table && !(r.noise_table->noise() == o.noise)) {
      throw std::logic_error("simulate_metrics_lanes: a run's noise table is another run's");
    }
    if (r.reference_table != runs[0].reference_table) {
      throw std::logic_error("simulate_metrics_lanes: the runs of a group have two references");
    }
    p.plant[k] = *r.plant;
    const std::array<double, 8> x = initial_closed_loop_state(*r.law, r.x1_0, r.x2_0);
    for (int i = 0; i < lanes::kStateSize; ++i) p.x0[k][i] = x[i];
  }
  return p;
}

std::vector<LaneRunResult> each_by_scalar_step(const std::vector<LaneRun>& runs) {
  std::vector<LaneRunResult> out(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    out[k].metrics = scalar_run(runs[k]);
    out[k].in_lanes = false;
  }
  return out;
}

}  // namespace

std::vector<LaneRunResult> simulate_metrics_lanes(const std::vector<LaneRun>& runs, LaneIsa isa) {
  if (runs.empty()) return {};
  const LaneIsa resolved = resolve_lane_isa(isa);
  if (static_cast<int>(runs.size()) > lane_width(resolved)) {
    throw std::logic_error("simulate_metrics_lanes: more runs than lanes");
  }
  bool lanes_apply = true;
  for (const LaneRun& r : runs) {
    validate(*r.options);
    validate(*r.plant);
    lanes_apply = lanes_apply && lane_step_applies(*r.law, *r.plant, *r.options);
  }
  if (!lanes_apply) return each_by_scalar_step(runs);
  const lanes::LaneProblem p = lane_problem(runs);
  Group g(runs);
  const lanes::LaneHooks h = g.hooks();
  if (resolved == LaneIsa::avx512) {
    lanes::run_lanes_avx512(p, h);
  } else if (resolved == LaneIsa::avx2) {
    lanes::run_lanes_avx2(p, h);
  } else {
    lanes::run_lanes_one(p, h);
  }
  return g.results();
}

RunResult simulate_in_lane(const Law& law, const PlantParams& plant, const FunnelSpec& funnel,
                           double x1_0, double x2_0, const SimOptions& options, LaneIsa isa) {
  if (!lane_step_applies(law, plant, options)) {
    return simulate(law, plant, funnel, x1_0, x2_0, options);
  }
  RunResult r;
  const SampleSink keep = [&r](const Sample& s) { r.samples.push_back(s); };
  const std::vector<LaneRun> one{LaneRun{&law, &plant, &funnel, x1_0, x2_0, &options, &keep}};
  r.metrics = simulate_metrics_lanes(one, isa).front().metrics;
  return r;
}

}  // namespace ppfxt::numeric
