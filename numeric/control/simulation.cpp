#include "numeric/control/simulation.hpp"

#include "numeric/control/step_recorder.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include <boost/numeric/odeint/integrate/integrate_const.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

namespace ppfxt::numeric {

namespace {

namespace odeint = boost::numeric::odeint;

/// x1, x2, five controller states, int u1^2.
using State = std::array<double, 8>;
constexpr std::size_t kCost = 7;

/// initial_closed_loop_state for each law.
State closed_loop_start(const ProposedController& law, double x1_0, double x2_0) {
  const ProposedState s = law.initial_state(x1_0, x2_0);
  return {x1_0, x2_0, s.x1f, s.x2f, s.zeta1, s.zeta2, s.omega_hat, 0};
}
State closed_loop_start(const CfbController& law, double x1_0, double x2_0) {
  const CfbState s = law.initial_state(x1_0, x2_0);
  return {x1_0, x2_0, s.x1c, s.x2c, s.xi1, 0, 0, 0};
}

/// law_has_funnel for each law: only the proposed law with PF stops where e1 leaves the funnel.
bool has_funnel(const ProposedController& law) { return law.params().funnel; }
bool has_funnel(const CfbController&) { return false; }

/// Law-specific packing of the controller state into State[2..6] and one evaluation.
struct ProposedAdapter {
  const ProposedController& law;
  /// Per run (the adapter belongs to one Runner): eval is const, the held draw is not.
  mutable HeldNoise noise;
  void init(State& x) const { x = closed_loop_start(law, x[0], x[1]); }
  StepStatus eval(double t, const State& x, State& dx, Sample* row) const noexcept {
    const ProposedState s{x[2], x[3], x[4], x[5], x[6]};
    ProposedEval ev;
    double n1, n2;
    noise.at(t, n1, n2);
    const StepStatus st = law.evaluate(t, x[0] + n1, x[1] + n2, s, ev);
    dx[2] = ev.dot.x1f, dx[3] = ev.dot.x2f, dx[4] = ev.dot.zeta1, dx[5] = ev.dot.zeta2,
    dx[6] = ev.dot.omega_hat;
    dx[kCost] = ev.u1 * ev.u1;
    dx[0] = 0, dx[1] = 0;
    if (row) {
      row->z1 = ev.z1, row->u1 = ev.u1, row->omega_hat = x[6], row->zeta1 = x[4], row->zeta2 = x[5],
      row->x1f = x[2], row->x2f = x[3], row->alpha1 = ev.alpha1, row->w1 = ev.w1, row->w2 = ev.w2,
      row->eta1 = ev.eta1, row->eta2 = ev.eta2;
    }
    return st;
  }
  double u1_of(const State& dx) const noexcept { return std::sqrt(dx[kCost]); }
};

struct CfbAdapter {
  const CfbController& law;
  /// Per run (the adapter belongs to one Runner): eval is const, the held draw is not.
  mutable HeldNoise noise;
  void init(State& x) const { x = closed_loop_start(law, x[0], x[1]); }
  StepStatus eval(double t, const State& x, State& dx, Sample* row) const noexcept {
    const CfbState s{x[2], x[3], x[4]};
    CfbEval ev;
    double n1, n2;
    noise.at(t, n1, n2);
    const StepStatus st = law.evaluate(t, x[0] + n1, x[1] + n2, s, ev);
    dx[2] = ev.dot.x1c, dx[3] = ev.dot.x2c, dx[4] = ev.dot.xi1, dx[5] = 0, dx[6] = 0;
    dx[kCost] = ev.u1 * ev.u1;
    dx[0] = 0, dx[1] = 0;
    if (row) {
      row->z1 = ev.e1, row->u1 = ev.u1, row->omega_hat = 0, row->zeta1 = x[4], row->zeta2 = 0,
      row->x1f = x[2], row->x2f = x[3], row->alpha1 = ev.alpha1, row->w1 = ev.v1, row->w2 = ev.e2,
      row->eta1 = 1, row->eta2 = 0;
    }
    return st;
  }
};

template <class Adapter>
class Runner {
 public:
  /// `sink`, if set, receives the rows instead of RunResult::samples.
  Runner(const Adapter& a, const PlantParams& plant, const FunnelSpec& funnel, const SimOptions& o,
         const SampleSink* sink = nullptr)
      : a_(a),
        plant_(plant),
        o_(o),
        sink_(sink),
        rec_(funnel, a.law.params().reference, o, law_has_funnel(), sink, &samples_) {}

  /// The closed-loop right-hand side; records the first failing evaluation.
  void rhs(const State& x, State& dx, double t) {
    ++rec_.metrics().rhs_calls;
    Sample row{};
    const StepStatus st = a_.eval(t, x, dx, &row);
    if (st != StepStatus::ok) {
      if (!stage_failed_) {
        stage_failed_ = true;
        stage_status_ = st;
        stage_t_ = t;
        stage_x_ = x;
      }
      dx.fill(0);
      return;
    }
    plant_rhs(plant_, t, x[0], x[1], row.u1, dx[0], dx[1]);
  }

  RunResult run(double x1_0, double x2_0) {
    State x{};
    x[0] = x1_0, x[1] = x2_0;
    a_.init(x);
    double t = 0;
    const std::uint64_t n = o_.rk4_steps();
    if (o_.integrator == Integrator::rk4 && !sink_) samples_.reserve(o_.rk4_stored_rows() + 1);
    if (!record(t, x)) return finish(t);
    if (o_.integrator == Integrator::rk4) {
      odeint::runge_kutta4<State> stepper;
      for (std::uint64_t i = 0; i < n; ++i) {
        const double t_next = static_cast<double>(i + 1) * o_.step;
        // record(t, x) evaluated the right-hand side at (t, x): the step's first stage.
        if (!advance_rk4(stepper, x, t, t_next - t, 0, &dxdt_at_record_)) return finish(t);
        t = t_next;
        if (!record(t, x)) return finish(t);
      }
    } else {
      // Dormand-Prince 5(4) with its embedded error estimate and the standard controller:
      // err = max_i |xerr_i| / (abs_tol + rel_tol |x_i|), accept if err <= 1,
      // dt <- dt * clamp(0.9 err^(-1/5), 1/5, 5), never above `step`. The differentiator states
      // (slots 2, 3 of the proposed law) are advanced by the same steps but left out of err:
      // dx2f/dt is discontinuous (sgn in (34)), so its local error does not shrink with dt and
      // would stall the controller; x1f, x2f enter u1 and the plant only continuously.
      odeint::runge_kutta_dopri5<State> stepper;
      auto sys = [this](const State& xx, State& dd, double tt) { rhs(xx, dd, tt); };
      const double dt_min = o_.step * std::ldexp(1.0, -static_cast<int>(o_.max_halvings));
      double dt = o_.step;
      State dxdt{}, x_new{}, dxdt_new{}, xerr{};
      stage_failed_ = false;
      sys(x, dxdt, t);
      if (stage_failed_) {
        fail_stage();
        return finish(t);
      }
      while (t < o_.horizon * (1 - 1e-15)) {
        dt = std::min({dt, o_.step, o_.horizon - t});
        stage_failed_ = false;
        stepper.do_step(sys, x, dxdt, t, x_new, dxdt_new, dt, xerr);
        double err = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
          if (i == 2 || i == 3) continue;  // x1f, x2f: dx2f/dt jumps with sgn (34)
          err = std::max(
              err, std::fabs(xerr[i]) /
                       (o_.abs_tol + o_.rel_tol * std::max(std::fabs(x[i]), std::fabs(x_new[i]))));
        }
        if (stage_failed_ || !(err <= 1)) {
          if (stage_failed_) ++rec_.metrics().halvings;
          dt = stage_failed_ || !std::isfinite(err) ? dt / 2
                                                    : dt * std::max(0.2, 0.9 * std::pow(err, -0.2));
          if (dt < dt_min) {
            if (!stage_failed_) {  // the error control alone cannot go on: report the state
              stage_status_ = StepStatus::non_finite;
              stage_t_ = t;
              stage_x_ = x;
            }
            fail_stage();
            return finish(t);
          }
          continue;
        }
        x = x_new;
        dxdt = dxdt_new;
        t += dt;
        if (!record(t, x)) return finish(t);
        dt *= err > 0 ? std::min(5.0, 0.9 * std::pow(err, -0.2)) : 5.0;
      }
    }
    return finish(t);
  }

 private:
  bool law_has_funnel() const { return has_funnel(a_.law); }

  /// One RK4 step of size h from (t, x), retried as two halves while a stage fails. `dxdt`, if
  /// set, is the right-hand side at (t, x) already evaluated (and ok): the first stage, counted
  /// in rhs_calls as if evaluated here (the same function of the same arguments).
  template <class Stepper>
  bool advance_rk4(Stepper& stepper, State& x, double t, double h, unsigned depth,
                   const State* dxdt) {
    const State x_old = x;
    stage_failed_ = false;
    auto sys = [this](const State& xx, State& dd, double tt) { rhs(xx, dd, tt); };
    if (dxdt) {
      ++rec_.metrics().rhs_calls;
      stepper.do_step(sys, x, *dxdt, t, h);
    } else {
      stepper.do_step(sys, x, t, h);
    }
    if (!stage_failed_) return true;
    x = x_old;
    if (depth >= o_.max_halvings) {
      fail_stage();
      return false;
    }
    ++rec_.metrics().halvings;
    return advance_rk4(stepper, x, t, h / 2, depth + 1, dxdt) &&
           advance_rk4(stepper, x, t + h / 2, h / 2, depth + 1, nullptr);
  }

  void fail_stage() { rec_.fail_stage(stage_t_, stage_x_[0], stage_x_[1], stage_status_); }

  /// The law at an accepted step point and the recorder's metrics and row there; false (stop) if
  /// the law cannot be evaluated there, or if it is a funnel law and e1 is outside the funnel.
  bool record(double t, const State& x) {
    Sample row{};
    State dx{};
    const StepStatus st = a_.eval(t, x, dx, &row);
    if (st == StepStatus::ok) {  // the full right-hand side at (t, x), as rhs() forms it
      plant_rhs(plant_, t, x[0], x[1], row.u1, dx[0], dx[1]);
      dxdt_at_record_ = dx;
    }
    return rec_.add(t, a_.law.params().reference.value(t), x[0], x[1], x[kCost], row, st);
  }

  RunResult finish(double t) {
    RunResult r;
    r.metrics = rec_.finish(t);
    r.samples = std::move(samples_);
    return r;
  }

  Adapter a_;
  const PlantParams& plant_;
  const SimOptions& o_;
  const SampleSink* sink_;
  std::vector<Sample> samples_;
  StepRecorder rec_;
  State dxdt_at_record_{};  ///< the right-hand side at the last accepted step point
  bool stage_failed_ = false;
  StepStatus stage_status_ = StepStatus::ok;
  double stage_t_ = 0;
  State stage_x_{};
};

}  // namespace

FunnelBounds::FunnelBounds(const FunnelSpec& f) : f_(f) {
  if (f.model) model_params_ = f.model->with_e0(f.params.e0);
}

bool FunnelBounds::at(double t, double& Kl, double& Ku) const noexcept {
  if (!f_.model) {
    Kl = lemmas::pf(f_.pf, lemmas::PfSide::lower, t, f_.params);
    Ku = lemmas::pf(f_.pf, lemmas::PfSide::upper, t, f_.params);
    return true;
  }
  double K[2];
  if (f_.model->kernel->funnel(model_params_.data(), t, K) != 0) {
    Kl = Ku = 0;
    return false;
  }
  Kl = K[0], Ku = K[1];
  return true;
}

bool law_has_funnel(const Law& law) {
  return std::visit([](const auto& l) { return has_funnel(l); }, law);
}

const Reference& law_reference(const Law& law) {
  return std::visit([](const auto& l) -> const Reference& { return l.params().reference; }, law);
}

std::array<double, 8> initial_closed_loop_state(const Law& law, double x1_0, double x2_0) {
  return std::visit([&](const auto& l) { return closed_loop_start(l, x1_0, x2_0); }, law);
}

void validate(const SimOptions& o) {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
  };
  need(o.step > 0 && std::isfinite(o.step), "simulation.step must be > 0");
  need(o.horizon > 0 && std::isfinite(o.horizon), "simulation.horizon must be > 0");
  need(o.step <= o.horizon, "simulation.step must be <= simulation.horizon");
  need(o.output_every >= 1, "simulation.output_every must be >= 1");
  need(o.abs_tol > 0 && o.rel_tol > 0, "simulation.abs_tol and rel_tol must be > 0");
  need(o.max_halvings <= 40, "simulation.max_halvings must be <= 40");
  const auto& n = o.noise;
  need(n.sd_x1 >= 0 && std::isfinite(n.sd_x1) && n.sd_x2 >= 0 && std::isfinite(n.sd_x2),
       "montecarlo.noise_x1 and noise_x2 must be >= 0 and finite");
  need(!n.active() || (n.period > 0 && std::isfinite(n.period)),
       "montecarlo.noise_period must be > 0 when there is measurement noise");
}

const std::vector<std::string>& sample_columns() {
  static const std::vector<std::string> cols{
      "t",     "x1",    "x2",  "x1d", "e1",     "K_l", "K_u", "z1",   "u1",  "Omega_hat",
      "zeta1", "zeta2", "x1f", "x2f", "alpha1", "w1",  "w2",  "eta1", "eta2"};
  return cols;
}

namespace {

RunResult run_law(const Law& law, const PlantParams& plant, const FunnelSpec& funnel, double x1_0,
                  double x2_0, const SimOptions& options, const SampleSink* sink) {
  validate(options);
  validate(plant);
  return std::visit(
      [&](const auto& l) -> RunResult {
        using L = std::decay_t<decltype(l)>;
        if constexpr (std::is_same_v<L, ProposedController>) {
          Runner<ProposedAdapter> r(ProposedAdapter{l, options.noise}, plant, funnel, options,
                                    sink);
          return r.run(x1_0, x2_0);
        } else {
          Runner<CfbAdapter> r(CfbAdapter{l, options.noise}, plant, funnel, options, sink);
          return r.run(x1_0, x2_0);
        }
      },
      law);
}

}  // namespace

RunResult simulate(const Law& law, const PlantParams& plant, const FunnelSpec& funnel, double x1_0,
                   double x2_0, const SimOptions& options) {
  return run_law(law, plant, funnel, x1_0, x2_0, options, nullptr);
}

RunMetrics simulate_metrics(const Law& law, const PlantParams& plant, const FunnelSpec& funnel,
                            double x1_0, double x2_0, const SimOptions& options,
                            const SampleSink& sink) {
  return run_law(law, plant, funnel, x1_0, x2_0, options, &sink).metrics;
}

}  // namespace ppfxt::numeric
