#include "numeric/control/step_recorder.hpp"

#include <algorithm>
#include <cmath>

namespace ppfxt::numeric {

StepRecorder::StepRecorder(const FunnelSpec& funnel, const Reference& reference,
                           const SimOptions& options, bool law_has_funnel, const SampleSink* sink,
                           std::vector<Sample>* samples)
    : funnel_(funnel),
      reference_(reference),
      o_(options),
      bounds_(funnel),
      law_has_funnel_(law_has_funnel),
      sink_(sink),
      samples_(samples) {}

bool StepRecorder::add(double t, double x1d, double x1, double x2, double cost, Sample& row,
                       StepStatus status) {
  auto& m = m_;
  row.t = t, row.x1 = x1, row.x2 = x2;
  row.x1d = x1d;
  row.e1 = x1 - row.x1d;
  bounds_.at(t, row.Kl, row.Ku);
  m.steps = steps_;
  const bool inside = row.Kl < row.e1 && row.e1 < row.Ku;
  if (!inside && !m.funnel_exit) {
    m.funnel_exit = FunnelExit{t, x1, x2, row.e1, row.Kl, row.Ku, "outside_funnel"};
  }
  if (status != StepStatus::ok) {
    m.law_failure =
        FunnelExit{t,
                   x1,
                   x2,
                   row.e1,
                   row.Kl,
                   row.Ku,
                   status == StepStatus::outside_funnel ? "outside_funnel" : "non_finite"};
    failed_ = true;
    return false;
  }
  const double ae = std::fabs(row.e1);
  if (t >= funnel_.params.Ts) {
    m.max_abs_e1_after_Ts = std::max(m.max_abs_e1_after_Ts, ae);
    m.min_e1_after_Ts = after_Ts_ ? std::min(m.min_e1_after_Ts, row.e1) : row.e1;
    m.max_e1_after_Ts = after_Ts_ ? std::max(m.max_e1_after_Ts, row.e1) : row.e1;
    after_Ts_ = true;
    m.after_Ts = true;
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
  m.max_abs_x2 = std::max(m.max_abs_x2, std::fabs(x2));
  m.max_abs_z1 = std::max(m.max_abs_z1, std::fabs(row.z1));
  m.max_abs_omega_hat = std::max(m.max_abs_omega_hat, std::fabs(row.omega_hat));
  m.max_abs_zeta1 = std::max(m.max_abs_zeta1, std::fabs(row.zeta1));
  m.max_abs_zeta2 = std::max(m.max_abs_zeta2, std::fabs(row.zeta2));
  m.max_abs_x2f = std::max(m.max_abs_x2f, std::fabs(row.x2f));
  m.integral_u1_sq = cost;
  m.t_end = t;
  if (o_.time_reached) o_.time_reached->store(t, std::memory_order_relaxed);
  if (until_stored_ == 0) {
    if (sink_) {
      (*sink_)(row);
    } else if (samples_) {
      samples_->push_back(row);
    }
    until_stored_ = o_.output_every;
  }
  --until_stored_;
  ++steps_;
  return inside || !law_has_funnel_;
}

void StepRecorder::fail_stage(double t, double x1, double x2, StepStatus status) {
  FunnelExit f;
  f.t = t, f.x1 = x1, f.x2 = x2;
  f.e1 = x1 - reference_.value(t);
  bounds_.at(t, f.Kl, f.Ku);
  f.cause = status == StepStatus::outside_funnel ? "stage_outside_funnel" : "non_finite";
  m_.law_failure = f;
  if (status == StepStatus::outside_funnel && !m_.funnel_exit) m_.funnel_exit = f;
  failed_ = true;
}

RunMetrics StepRecorder::finish(double t) {
  m_.steps = steps_;
  m_.completed = !failed_ && t >= o_.horizon * (1 - 1e-12);
  return m_;
}

}  // namespace ppfxt::numeric
