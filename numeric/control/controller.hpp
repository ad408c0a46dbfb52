// The elevation-channel controller of Section III.B, (31)-(37):
//   e1 = x1 - x1d,  z1 = UBF(e1; K_l(t), K_u(t)) (29)/(30)/ppc,  dz1/dt = eta1 de1/dt + eta2 (31)
//   (32) w1 = z1 - zeta1,  w2 = x2 - x1f - zeta2
//   (33) dx1f/dt = -k1f phi1(sigma_f) + x2f,  dx2f/dt = -k2f phi2(sigma_f),  sigma_f = x1f - alpha1
//   (34) phi1 = sig(s)^(1/2) + mu_f sig(s)^(3/2),  phi2 = sgn(s)/2 + 2 mu_f s + (3/2) mu_f^2
//   sig(s)^2 (35) dzeta1/dt = -k11 zeta1^p - k12 zeta1^q + eta1 (x1f - alpha1) + eta1 zeta2
//        dzeta2/dt = -k21 zeta2^p - k22 zeta2^q - eta1 zeta1
//   (36) alpha1 = dx1d/dt - (eta2 + k12 w1^q + k11 w1^(1+2p) S(w1^(2+2p); delta1, eps1)) / eta1
//        u1 = (J/L_a) (-k21 w2^p - k22 w2^q + (g/J) m_e L_a cos x1 + dx1f/dt - eta1 z2
//                      - Omega_hat w2 S(w2^2; delta2, eps2))
//   (37) dOmega_hat/dt = lambda1 (w2^2 S(w2^2; delta2, eps2) - lambda2 Omega_hat - lambda3
//   Omega_hat^q)
// with S(a; d, e) = sqrt((a + d^2 + e^2) / ((a + e^2)(a + d^2))). Powers of odd rationals follow
// numeric/control/signed_power.hpp (p, q, 1 + 2p: sign(x)|x|^r; 2 + 2p: |x|^r).
//
// The symbol z2 in (36) is not defined by the paper. Z2Reading::z1 (the default) reads it as z1:
// then the cross terms eta1 w1 w2 of w1 dw1/dt and -eta1 (z1 - zeta1) w2 of w2 dw2/dt cancel in
// dV/dt of (38) (claim `control.z2_reading` of symbolic/claims.cpp: GiNaC shows the eta1 terms of
// dV/dt along (32)-(37) are eta1 w2 (z1 - z2), zero only for z2 := z1). Z2Reading::w1 is the
// other plausible reading, which leaves eta1 zeta1 w2.
//
// K_l, K_u, z1, eta1 and eta2 come from the generated kernels (ppfxt::generated), never
// from a re-typed formula. Controller::funnel == false is the "without PF" comparison law of
// Sim II: z1 = e1, eta1 = 1, eta2 = 0 (no transformation at all).
//
// Hot path: evaluate() is noexcept, allocates nothing, and returns StepStatus::outside_funnel when
// K_l(t) < e1 < K_u(t) fails (kernel code kOutsideFunnel) and StepStatus::non_finite when an
// output would be inf or NaN (a kernel result beyond the range of double, kNotRepresentable; a
// NaN/Inf state or time, kInvalidParameter; or an inf/NaN in the law itself); in both cases the
// outputs are zero, never NaN. The constructor validates every parameter against
// the paper's constraint and throws std::invalid_argument naming it.
#pragma once

#include <ppfxt/generated/eta_kernels.hpp>

#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"
#include "lemmas/rational.hpp"
#include "numeric/control/differentiator.hpp"
#include "numeric/control/plant.hpp"
#include "numeric/control/reference.hpp"
#include "numeric/control/signed_power.hpp"

namespace ppfxt::numeric {

/// How the undefined z2 of (36) is read.
enum class Z2Reading { z1, w1 };

enum class StepStatus { ok = 0, outside_funnel = 1, non_finite = 2 };

/// Every parameter of (29)-(37) plus the controller's model of the plant.
struct ProposedLawParams {
  lemmas::PfVariant pf = lemmas::PfVariant::exp;       ///< which of (21)-(28)
  lemmas::UbfVariant ubf = lemmas::UbfVariant::ubf29;  ///< (29), (30) or the classical ppc
  bool funnel = true;                                  ///< false: the law "without PF" (z1 = e1)
  ppfxt_pf_params pf_params{};                         ///< (21)-(28); e0 = e1(0) [rad]
  ppfxt_ubf_params ubf_params{};  ///< (29)-(30): c1, c2 > 0, m, n odd ratios (as doubles)
  lemmas::Ratio p{3, 5};          ///< 1/2 < p < 1, odd ratio (35)
  lemmas::Ratio q{5, 3};          ///< q > 1, odd ratio (35)
  double k11 = 0, k12 = 0, k21 = 0, k22 = 0;     ///< > 0 (35), (36) [1/s]
  double delta1 = 0, epsilon1 = 0;               ///< > 0, smoothing of alpha1 (36)
  double delta2 = 0, epsilon2 = 0;               ///< > 0, smoothing of u1 and (37)
  double lambda1 = 0, lambda2 = 0, lambda3 = 0;  ///< > 0, adaptive law (37)
  double k1f = 0, k2f = 0, mu_f = 0;             ///< > 0, differentiator (33)-(34)
  Z2Reading z2 = Z2Reading::z1;                  ///< reading of z2 in (36)
  Reference reference{};                         ///< x1d of (42)
  PlantParams model{};                           ///< J_alpha, L_a, m_e, g the law uses (36)
  double zeta1_0 = 0, zeta2_0 = 0;               ///< zeta1(0), zeta2(0) (35)
  double omega_hat_0 = 0;                        ///< Omega_hat(0) (37)
};

/// The controller's own state.
struct ProposedState {
  double x1f = 0, x2f = 0;      ///< differentiator (33)
  double zeta1 = 0, zeta2 = 0;  ///< compensation signals (35)
  double omega_hat = 0;         ///< adaptive estimate (37)
};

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
  /// The step specialised for the generated kernel of (ubf, pf) (or the law without PF).
  static StepFn select_step(lemmas::UbfVariant u, lemmas::PfVariant v, bool funnel);

  ProposedLawParams p_;
  StepFn step_ = nullptr;
  SignedPower pow_p_, pow_q_, pow_1p2p_;
  double d1sq_ = 0, e1sq_ = 0, d2sq_ = 0, e2sq_ = 0;
  // Step constants of (36), formed once with the step's own operation order (bit-identical):
  double input_gain_ = 0;     ///< J_alpha / L_a
  double gravity_coeff_ = 0;  ///< (g / J_alpha) m_e L_a, times cos x1 in u1
};

}  // namespace ppfxt::numeric
