#include "numeric/control/simulation.hpp"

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

/// Law-specific packing of the controller state into State[2..6] and one evaluation.
struct ProposedAdapter {
  const ProposedController& law;
  /// Per run (the adapter belongs to one Runner): eval is const, the held draw is not.
  mutable HeldNoise noise;
  void init(State& x) const {
    const ProposedState s = law.initial_state(x[0], x[1]);
    x[2] = s.x1f, x[3] = s.x2f, x[4] = s.zeta1, x[5] = s.zeta2, x[6] = s.omega_hat;
  }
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
  void init(State& x) const {
    const CfbState s = law.initial_state(x[0], x[1]);
    x[2] = s.x1c, x[3] = s.x2c, x[4] = s.xi1, x[5] = 0, x[6] = 0;
  }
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
      : a_(a), plant_(plant), funnel_(funnel), bounds_(funnel), o_(o), sink_(sink) {}

  /// The closed-loop right-hand side; records the first failing evaluation.
  void rhs(const State& x, State& dx, double t) {
    ++res_.metrics.rhs_calls;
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
    const auto n = static_cast<std::uint64_t>(std::llround(o_.horizon / o_.step));  // RK4 steps
    if (o_.integrator == Integrator::rk4 && !sink_) {
      res_.samples.reserve(n / o_.output_every + 2);
    }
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
        fail_stage(t);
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
          if (stage_failed_) ++res_.metrics.halvings;
          dt = stage_failed_ || !std::isfinite(err) ? dt / 2
                                                    : dt * std::max(0.2, 0.9 * std::pow(err, -0.2));
          if (dt < dt_min) {
            if (!stage_failed_) {  // the error control alone cannot go on: report the state
              stage_status_ = StepStatus::non_finite;
              stage_t_ = t;
              stage_x_ = x;
            }
            fail_stage(t);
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
  bool law_has_funnel() const;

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
      ++res_.metrics.rhs_calls;
      stepper.do_step(sys, x, *dxdt, t, h);
    } else {
      stepper.do_step(sys, x, t, h);
    }
    if (!stage_failed_) return true;
    x = x_old;
    if (depth >= o_.max_halvings) {
      fail_stage(t);
      return false;
    }
    ++res_.metrics.halvings;
    return advance_rk4(stepper, x, t, h / 2, depth + 1, dxdt) &&
           advance_rk4(stepper, x, t + h / 2, h / 2, depth + 1, nullptr);
  }

  RunResult& fail_stage(double /*t*/) {
    FunnelExit f;
    f.t = stage_t_, f.x1 = stage_x_[0], f.x2 = stage_x_[1];
    f.e1 = stage_x_[0] - reference().value(stage_t_);
    bounds_.at(stage_t_, f.Kl, f.Ku);
    f.cause = stage_status_ == StepStatus::outside_funnel ? "stage_outside_funnel" : "non_finite";
    res_.metrics.law_failure = f;
    if (stage_status_ == StepStatus::outside_funnel && !res_.metrics.funnel_exit) {
      res_.metrics.funnel_exit = f;
    }
    failed_ = true;
    return res_;
  }

  const Reference& reference() const { return a_.law.params().reference; }

  /// Metrics and the stored sample at an accepted step point; false (stop) if the law cannot be
  /// evaluated there, or if it is a funnel law and e1 is outside the funnel.
  bool record(double t, const State& x) {
    auto& m = res_.metrics;
    Sample row{};
    State dx{};
    const StepStatus st = a_.eval(t, x, dx, &row);
    if (st == StepStatus::ok) {  // the full right-hand side at (t, x), as rhs() forms it
      plant_rhs(plant_, t, x[0], x[1], row.u1, dx[0], dx[1]);
      dxdt_at_record_ = dx;
    }
    row.t = t, row.x1 = x[0], row.x2 = x[1];
    row.x1d = reference().value(t);
    row.e1 = x[0] - row.x1d;
    bounds_.at(t, row.Kl, row.Ku);
    m.steps = steps_;
    const bool inside = row.Kl < row.e1 && row.e1 < row.Ku;
    if (!inside && !m.funnel_exit) {
      m.funnel_exit = FunnelExit{t, x[0], x[1], row.e1, row.Kl, row.Ku, "outside_funnel"};
    }
    if (st != StepStatus::ok) {
      m.law_failure =
          FunnelExit{t,
                     x[0],
                     x[1],
                     row.e1,
                     row.Kl,
                     row.Ku,
                     st == StepStatus::outside_funnel ? "outside_funnel" : "non_finite"};
      failed_ = true;
      return false;
    }
    const double ae = std::fabs(row.e1);
    if (t >= funnel_.params.Ts) {
      m.max_abs_e1_after_Ts = std::max(m.max_abs_e1_after_Ts, ae);
      m.min_e1_after_Ts = after_Ts_ ? std::min(m.min_e1_after_Ts, row.e1) : row.e1;
      m.max_e1_after_Ts = after_Ts_ ? std::max(m.max_e1_after_Ts, row.e1) : row.e1;
      after_Ts_ = true;
    }
    m.max_e1 = steps_ == 0 ? row.e1 : std::max(m.max_e1, row.e1);
    m.overshoot = std::max(0.0, m.max_e1 - funnel_.params.einf_u);
    m.peak_abs_u1 = std::max(m.peak_abs_u1, std::fabs(row.u1));
    const bool in_residual = -funnel_.params.einf_l <= row.e1 && row.e1 <= funnel_.params.einf_u;
    if (!in_residual) {
      m.t_enter_residual.reset();
    } else if (!m.t_enter_residual) {
      m.t_enter_residual = t;
    }
    m.max_abs_x2 = std::max(m.max_abs_x2, std::fabs(x[1]));
    m.max_abs_z1 = std::max(m.max_abs_z1, std::fabs(row.z1));
    m.max_abs_omega_hat = std::max(m.max_abs_omega_hat, std::fabs(row.omega_hat));
    m.max_abs_zeta1 = std::max(m.max_abs_zeta1, std::fabs(row.zeta1));
    m.max_abs_zeta2 = std::max(m.max_abs_zeta2, std::fabs(row.zeta2));
    m.max_abs_x2f = std::max(m.max_abs_x2f, std::fabs(row.x2f));
    m.integral_u1_sq = x[kCost];
    m.t_end = t;
    if (o_.time_reached) o_.time_reached->store(t, std::memory_order_relaxed);
    if (steps_ % o_.output_every == 0) {
      if (sink_) {
        (*sink_)(row);
      } else {
        res_.samples.push_back(row);
      }
    }
    ++steps_;
    return inside || !law_has_funnel();
  }

  RunResult finish(double t) {
    auto& m = res_.metrics;
    m.steps = steps_;
    m.completed = !failed_ && t >= o_.horizon * (1 - 1e-12);
    return std::move(res_);
  }

  Adapter a_;
  const PlantParams& plant_;
  const FunnelSpec& funnel_;
  FunnelBounds bounds_;
  const SimOptions& o_;
  const SampleSink* sink_;
  RunResult res_;
  State dxdt_at_record_{};  ///< the right-hand side at the last accepted step point
  std::uint64_t steps_ = 0;
  bool failed_ = false;
  bool after_Ts_ = false;
  bool stage_failed_ = false;
  StepStatus stage_status_ = StepStatus::ok;
  double stage_t_ = 0;
  State stage_x_{};
};

template <>
bool Runner<ProposedAdapter>::law_has_funnel() const {
  return a_.law.params().funnel;
}
template <>
bool Runner<CfbAdapter>::law_has_funnel() const {
  return false;
}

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
