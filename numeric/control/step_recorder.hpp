// What a closed-loop run keeps at each accepted step point (RunMetrics and the stored rows of
// numeric/control/simulation.hpp), in one place for the scalar simulation and the campaigns' lane
// step (numeric/control/lane_simulation.hpp):
//   - the row: the law's outputs at the point, completed with t, x1, x2, x1d(t) of (42),
//     e1 = x1 - x1d and the scenario's funnel K_l(t), K_u(t) (FunnelBounds);
//   - the metrics: the first exit from K_l < e1 < K_u, the law's failure, max |e1| and the
//     extremes of e1 after Ts, the overshoot over ebar_inf, peak |u1|, int u1^2 (the cost state),
//     the entry time into [-e_inf, ebar_inf] for good, the boundedness of the signals;
//   - every output_every-th row, sent to the sink or stored.
// add() returns false where the run stops: the law failed at the point, or the law has a funnel
// and e1 is outside it. No checks (the simulation validates its options), throws only what
// storing a row may throw (std::bad_alloc).
#pragma once

#include <cstdint>
#include <vector>

#include "numeric/control/reference.hpp"
#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric {

class StepRecorder {
 public:
  /// `sink`, if set, receives the rows, else they go to `samples` (which may be null: none kept).
  StepRecorder(const FunnelSpec& funnel, const Reference& reference, const SimOptions& options,
               bool law_has_funnel, const SampleSink* sink, std::vector<Sample>* samples);

  /// The accepted point (t, x1, x2) with x1d(t) of (42), the cost state int u1^2 and the law's
  /// row and status.
  bool add(double t, double x1d, double x1, double x2, double cost, Sample& row, StepStatus status);

  /// The run stopped where the law could not be evaluated inside a step (a stage), at time t
  /// and plant state (x1, x2) of that stage.
  void fail_stage(double t, double x1, double x2, StepStatus status);

  /// The metrics with the final time t (completed: reached the horizon without a failure).
  RunMetrics finish(double t);

  RunMetrics& metrics() noexcept { return m_; }

 private:
  const FunnelSpec& funnel_;
  const Reference& reference_;
  const SimOptions& o_;
  FunnelBounds bounds_;
  bool law_has_funnel_;
  const SampleSink* sink_;
  std::vector<Sample>* samples_;
  RunMetrics m_;
  std::uint64_t steps_ = 0;
  /// Accepted points until the next stored row (steps_ % output_every without a division).
  std::uint64_t until_stored_ = 0;
  bool failed_ = false;
  bool after_Ts_ = false;
};

}  // namespace ppfxt::numeric
