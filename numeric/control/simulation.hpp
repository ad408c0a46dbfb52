// Closed-loop simulation of the elevation channel (1) under one control law, integrated with
// Boost.Odeint: the classical fixed-step RK4 (default) or the adaptive Dormand-Prince 5(4)
// (controlled, error per step below abs_tol + rel_tol |x|).
//
// Step and why (scenarios/*.toml, [simulation]): RK4 with h = 1e-4 s. The differentiator (33)-(34)
// has a discontinuous sgn term, so no method is high-order across its switching; the step is
// chosen by the step-size study (tests/numeric/control/simulation_test.cpp, StepStudy.*): the
// reported metrics (max |e1| after Ts, overshoot, integral of u1^2, peak |u1|, entry time) change
// by less than the tolerances stated there when h is halved from 1e-4 to 5e-5 s.
//
// A right-hand-side evaluation at which the law reports "outside the funnel" or a non-finite
// value invalidates the step; the step is retried with halved steps up to max_halvings times
// (so a numerical stage overshoot is not mistaken for the closed loop leaving the funnel). If it
// still fails, the run stops and FunnelExit records the time, the state and the cause.
// Independently of the law, every accepted step point is checked against the scenario's funnel
// K_l(t) < e1 < K_u(t) (lemmas/performance_function.hpp), so the laws without a funnel are
// measured against the same funnel.
// Throws std::invalid_argument on bad options (step <= 0, horizon <= 0, ...).
#pragma once

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "lemmas/performance_function.hpp"
#include "numeric/control/cfb_controller.hpp"
#include "numeric/control/controller.hpp"
#include "numeric/control/measurement_noise.hpp"
#include "numeric/control/plant.hpp"

namespace ppfxt::numeric {

enum class Integrator { rk4, dopri5 };

struct SimOptions {
  Integrator integrator = Integrator::rk4;
  double step = 1e-4;          ///< RK4 step; Dormand-Prince maximum step [s], > 0
  double horizon = 20;         ///< final time [s], > 0
  unsigned output_every = 10;  ///< keep every k-th accepted step in the samples, >= 1
  double abs_tol = 1e-8;       ///< Dormand-Prince absolute tolerance, > 0
  double rel_tol = 1e-8;       ///< Dormand-Prince relative tolerance, > 0
  unsigned max_halvings = 12;  ///< retries of a step whose stage leaves the funnel
  /// If set, the time of every accepted step point is stored here (relaxed), so that another
  /// thread can show the progress of a long run. Not read from scenario files.
  std::atomic<double>* time_reached = nullptr;
  /// Measurement noise on the states the law sees (Monte Carlo campaigns; off by default).
  MeasurementNoise noise{};

  /// The fixed steps of Integrator::rk4 over the horizon.
  std::uint64_t rk4_steps() const noexcept {
    return static_cast<std::uint64_t>(std::llround(horizon / step));
  }
  /// The rows the rk4 integrator stores when no step fails (t = 0 and every output_every-th).
  std::uint64_t rk4_stored_rows() const noexcept { return rk4_steps() / output_every + 1; }
};
void validate(const SimOptions& o);

/// The funnel every run is measured against (the scenario's PF, also for the no-PF laws).
struct FunnelSpec {
  lemmas::PfVariant pf = lemmas::PfVariant::exp;
  lemmas::PfParams<double> params{};
  /// A model file's funnel in place of pf (numeric/control/model_law.hpp; e1(0) = params.e0);
  /// params.Ts, einf_l = -K_l(Ts), einf_u = K_u(Ts) then hold the model's values.
  std::shared_ptr<const ModelLaw> model;
};

/// K_l(t), K_u(t) of a FunnelSpec: the PF (21)-(28), or the model's funnel.
class FunnelBounds {
 public:
  explicit FunnelBounds(const FunnelSpec& f);
  /// False, with K_l = K_u = 0 (no e1 is inside), when the model's funnel has no finite value
  /// at t (its code is not PPFXT_OK).
  bool at(double t, double& Kl, double& Ku) const noexcept;

 private:
  const FunnelSpec& f_;
  std::vector<double> model_params_;
};

using Law = std::variant<ProposedController, CfbController>;

/// One stored time point (the CSV row).
struct Sample {
  double t, x1, x2, x1d, e1, Kl, Ku, z1, u1, omega_hat, zeta1, zeta2, x1f, x2f, alpha1, w1, w2,
      eta1, eta2;
};
/// Column names of Sample, in order.
const std::vector<std::string>& sample_columns();

struct FunnelExit {
  double t = 0, x1 = 0, x2 = 0, e1 = 0, Kl = 0, Ku = 0;
  std::string cause;  ///< "outside_funnel" (step point), "stage_outside_funnel", "non_finite"
};

struct RunMetrics {
  bool completed = true;                  ///< reached the horizon
  std::optional<FunnelExit> funnel_exit;  ///< first time e1 left (K_l, K_u) (any law)
  std::optional<FunnelExit> law_failure;  ///< the run stopped: the law could not be evaluated
  /// Some accepted step point has t >= Ts: else the three statistics below are over no point
  /// (the horizon, or the run, ended before Ts) and have no value (0 here, absent in reports).
  bool after_Ts = false;
  double max_abs_e1_after_Ts = 0;          ///< max |e1| over t >= Ts [rad]
  double min_e1_after_Ts = 0;              ///< min e1 over t >= Ts [rad]
  double max_e1_after_Ts = 0;              ///< max e1 over t >= Ts [rad]
  double max_e1 = 0;                       ///< max e1 over the run [rad]
  double overshoot = 0;                    ///< max(0, max e1 - ebar_inf) [rad]
  double integral_u1_sq = 0;               ///< int_0^T u1^2 dt [N^2 s]
  double peak_abs_u1 = 0;                  ///< max |u1| at the step points [N]
  std::optional<double> t_enter_residual;  ///< time e1 enters [-e_inf, ebar_inf] for good [s]
  double max_abs_x2 = 0, max_abs_z1 = 0, max_abs_omega_hat = 0, max_abs_zeta1 = 0,
         max_abs_zeta2 = 0, max_abs_x2f = 0;  ///< boundedness of the signals
  double t_end = 0;
  std::uint64_t steps = 0, rhs_calls = 0, halvings = 0;

  /// The run stopped before its horizon where the law (or the integrator's error control) had
  /// no finite value: law_failure with cause "non_finite". Not a result of the closed loop (as
  /// leaving the funnel is): the metrics cover [0, t_end] only.
  bool stopped_non_finite() const noexcept {
    return law_failure && law_failure->cause == "non_finite";
  }
};

struct RunResult {
  std::vector<Sample> samples;
  RunMetrics metrics;
};

/// Whether a run of the law stops where e1 leaves the funnel (the proposed law with PF; the law
/// without PF and cfb are only measured against it).
bool law_has_funnel(const Law& law);

/// The reference (42) the law tracks.
const Reference& law_reference(const Law& law);

/// The closed-loop state at t = 0 in the order every integrator of a Law uses: x1, x2, the law's
/// controller states (proposed: x1f, x2f, zeta1, zeta2, Omega_hat; cfb: x1c, x2c, xi1, 0, 0),
/// int u1^2 = 0. Throws std::domain_error where the law's initial_state does.
std::array<double, 8> initial_closed_loop_state(const Law& law, double x1_0, double x2_0);

/// Simulates the closed loop from (x1_0, x2_0) at t = 0.
RunResult simulate(const Law& law, const PlantParams& plant, const FunnelSpec& funnel, double x1_0,
                   double x2_0, const SimOptions& options);

/// Receives the rows simulate() stores (every output_every-th accepted step point), in time order.
using SampleSink = std::function<void(const Sample&)>;

/// simulate() without storing the samples: the same computation, so the metrics are bit for bit
/// those of simulate(); `sink` receives each row simulate() would have stored, in time order
/// (Monte Carlo campaigns keep only what their metrics and envelopes need).
RunMetrics simulate_metrics(const Law& law, const PlantParams& plant, const FunnelSpec& funnel,
                            double x1_0, double x2_0, const SimOptions& options,
                            const SampleSink& sink);

}  // namespace ppfxt::numeric
