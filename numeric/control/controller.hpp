// The elevation-channel controller of Section III.B: the law (32)-(37) of lemmas/control_law.hpp
// (the formulas, their equation numbers and the reading of the undefined z2 are stated there)
// instantiated with double, fed by the generated eta kernels:
// clang-format off
//   e1 = x1 - x1d(t)                                    reference (42)
//   z1, eta1, eta2, K_l, K_u = kernel(t, e1)            (21)-(31), ppfxt::generated
//   u1, d/dt (x1f, x2f, zeta1, zeta2, Omega_hat)
//      = lemmas::proposed_law(z1, eta1, eta2, dx1d/dt, x1, x2, state)          (32)-(37)
//   without PF (Controller::funnel == false):  z1 = e1,  eta1 = 1,  eta2 = 0
// clang-format on
// K_l, K_u, z1, eta1 and eta2 come from the generated kernels (derived from lemmas/ by
// symbolic/derivation.cpp), never from a re-typed formula. funnel == false is the "without PF"
// comparison law of Sim II (no transformation at all).
//
// With params.model_law set (a model file's funnel and barrier, numeric/control/model_law.hpp),
// the kernel is the model's, compiled at run time and called through a function pointer; its
// codes map to StepStatus as the built-in kernels' do, and pf, ubf, pf_params (but e0) and
// ubf_params are not read.
//
// Hot path: evaluate() is noexcept, allocates nothing, and returns StepStatus::outside_funnel when
// K_l(t) < e1 < K_u(t) fails (kernel code kOutsideFunnel) and StepStatus::non_finite when an
// output would be inf or NaN (a kernel result beyond the range of double, kNotRepresentable; a
// NaN/Inf state or time, kInvalidParameter; or an inf/NaN in the law itself); in both cases the
// outputs are zero, never NaN. The constructor validates every parameter against the paper's
// constraint and throws std::invalid_argument naming it.
#pragma once

#include <memory>
#include <vector>

#include <ppfxt/generated/eta_kernels.hpp>

#include "lemmas/barrier_function.hpp"
#include "lemmas/control_law.hpp"
#include "lemmas/performance_function.hpp"
#include "lemmas/rational.hpp"
#include "numeric/control/model_law.hpp"
#include "numeric/control/plant.hpp"
#include "numeric/control/reference.hpp"

namespace ppfxt::numeric {

/// How the undefined z2 of (36) is read (lemmas/control_law.hpp).
using Z2Reading = lemmas::Z2Reading;

enum class StepStatus { ok = 0, outside_funnel = 1, non_finite = 2 };

/// The step status of a non-zero code of an eta kernel (built-in and model kernels alike):
/// kOutsideFunnel and kFunnelCrossed give outside_funnel, every other code non_finite.
StepStatus status_of_kernel_code(int rc) noexcept;

/// Every parameter of (21)-(37) plus the controller's model of the plant: the gains of (33)-(37)
/// are the fields of lemmas::ControlGains (unit and range per field there).
struct ProposedLawParams : lemmas::ControlGains<double> {
  lemmas::PfVariant pf = lemmas::PfVariant::exp;       ///< which of (21)-(28)
  lemmas::UbfVariant ubf = lemmas::UbfVariant::ubf29;  ///< (29), (30) or the classical ppc
  bool funnel = true;                                  ///< false: the law "without PF" (z1 = e1)
  lemmas::PfParams<double> pf_params{};                ///< (21)-(28); e0 = e1(0) [rad]
  lemmas::UbfParams<double> ubf_params{};  ///< (29)-(30): c1, c2 > 0, m, n odd ratios (as doubles)
  lemmas::Ratio p{3, 5};                   ///< 1/2 < p < 1, odd ratio (35)
  lemmas::Ratio q{5, 3};                   ///< q > 1, odd ratio (35)
  Z2Reading z2 = Z2Reading::z1;            ///< reading of z2 in (36)
  Reference reference{};                   ///< x1d of (42)
  PlantParams model{};                     ///< J_alpha, L_a, m_e, g the law uses (36)
  double zeta1_0 = 0, zeta2_0 = 0;         ///< zeta1(0), zeta2(0) (35)
  double omega_hat_0 = 0;                  ///< Omega_hat(0) (37)
  /// A model file's funnel and barrier in place of (pf, ubf); null: the built-in pair.
  std::shared_ptr<const ModelLaw> model_law;
};

/// The controller's own state: x1f, x2f (33), zeta1, zeta2 (35), Omega_hat (37).
using ProposedState = lemmas::LawState<double>;

/// What one evaluation of the law produces (all finite when the status is ok).
struct ProposedEval {
  double u1 = 0;        ///< u1_bar of (36) [N]
  ProposedState dot{};  ///< time derivative of the controller state
  double e1 = 0, z1 = 0, eta1 = 0, eta2 = 0, Kl = 0, Ku = 0;
  double alpha1 = 0, w1 = 0, w2 = 0, sigma_f = 0;
};

class ProposedController {
 public:
  /// Throws std::invalid_argument naming the parameter and its constraint.
  explicit ProposedController(const ProposedLawParams& params);

  const ProposedLawParams& params() const noexcept { return p_; }
  /// The constants of (35)-(37) the step uses.
  const lemmas::LawConstants<double>& law_constants() const noexcept { return law_; }
  /// params().pf_params and ubf_params in the generated kernels' C layout.
  const ppfxt_pf_params& kernel_pf() const noexcept { return kernel_pf_; }
  const ppfxt_ubf_params& kernel_ubf() const noexcept { return kernel_ubf_; }

  /// The law (32)-(37) at time t for the plant state (x1, x2).
  StepStatus evaluate(double t, double x1, double x2, const ProposedState& s,
                      ProposedEval& out) const noexcept {
    return step_(*this, t, x1, x2, s, out);
  }

  /// zeta1(0), zeta2(0), Omega_hat(0) from the parameters; the differentiator starts on its
  /// input, x1f(0) = alpha1(0), x2f(0) = 0. Throws std::domain_error if e1(0) is outside the
  /// funnel at t = 0.
  ProposedState initial_state(double x1_0, double x2_0) const;

 private:
  using StepFn = StepStatus (*)(const ProposedController&, double, double, double,
                                const ProposedState&, ProposedEval&) noexcept;
  template <generated::EtaKernel K>
  static StepStatus step_impl(const ProposedController& c, double t, double x1, double x2,
                              const ProposedState& s, ProposedEval& out) noexcept;
  /// The step with the model law's runtime kernel (params.model_law).
  static StepStatus step_model(const ProposedController& c, double t, double x1, double x2,
                               const ProposedState& s, ProposedEval& out) noexcept;
  /// The step specialised for the generated kernel of (ubf, pf) (or the law without PF).
  static StepFn select_step(lemmas::UbfVariant u, lemmas::PfVariant v, bool funnel);

  ProposedLawParams p_;
  StepFn step_ = nullptr;
  lemmas::LawConstants<double> law_;  ///< the constants of (35)-(37), formed once
  ppfxt_pf_params kernel_pf_{};       ///< p_.pf_params in the kernels' C layout
  ppfxt_ubf_params kernel_ubf_{};     ///< p_.ubf_params in the kernels' C layout
  std::vector<double> model_params_;  ///< the model law's params[] with this run's e1(0)
};

}  // namespace ppfxt::numeric
