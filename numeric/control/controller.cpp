#include "numeric/control/controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ppfxt::numeric {

namespace {

void need(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void need_positive(double v, const char* name, const char* eq) {
  need(v > 0 && std::isfinite(v), std::string(name) + " must be > 0 per " + eq);
}

/// S(a; d, e) = sqrt((a + d^2 + e^2) / ((a + e^2)(a + d^2))), a >= 0, the smoothing factor of
/// (36)-(37).
inline double smoothing(double a, double dsq, double esq) noexcept {
  return std::sqrt((a + dsq + esq) / ((a + esq) * (a + dsq)));
}

}  // namespace

ProposedController::ProposedController(const ProposedLawParams& params) : p_(params) {
  const double p = p_.p.value<double>(), q = p_.q.value<double>();
  need(p_.p.is_odd_ratio() && p > 0.5 && p < 1,
       "p = " + p_.p.str() + " must be an odd ratio with 1/2 < p < 1 per (35)");
  need(p_.q.is_odd_ratio() && q > 1,
       "q = " + p_.q.str() + " must be an odd ratio with q > 1 per (35)");
  need_positive(p_.k11, "k11", "(35)");
  need_positive(p_.k12, "k12", "(35)");
  need_positive(p_.k21, "k21", "(35)");
  need_positive(p_.k22, "k22", "(35)");
  need_positive(p_.delta1, "delta1", "(36)");
  need_positive(p_.epsilon1, "epsilon1", "(36)");
  need_positive(p_.delta2, "delta2", "(36)");
  need_positive(p_.epsilon2, "epsilon2", "(36)");
  need_positive(p_.lambda1, "lambda1", "(37)");
  need_positive(p_.lambda2, "lambda2", "(37)");
  need_positive(p_.lambda3, "lambda3", "(37)");
  need_positive(p_.k1f, "k1f", "(33)");
  need_positive(p_.k2f, "k2f", "(33)");
  need_positive(p_.mu_f, "mu_f", "(34)");
  need(std::isfinite(p_.zeta1_0) && std::isfinite(p_.zeta2_0) && std::isfinite(p_.omega_hat_0),
       "zeta1_0, zeta2_0, omega_hat_0 must be finite");
  validate(p_.model);
  if (p_.funnel) {
    const auto& f = p_.pf_params;
    lemmas::validate_pf(lemmas::PfParams<double>{f.e0, f.delta_l, f.delta_u, f.einf_l, f.einf_u,
                                                 f.Ts, f.a_l, f.b_l, f.a_u, f.b_u},
                        p_.pf);
    if (p_.ubf != lemmas::UbfVariant::ppc) {
      need_positive(p_.ubf_params.c1, "c1", "(29)");
      need_positive(p_.ubf_params.c2, "c2", "(29)");
      need_positive(p_.ubf_params.m, "m", "(29)");
      need_positive(p_.ubf_params.n, "n", "(29)");
    }
    // The generated kernel's own domain (finite fields among them), at a valid (t, e1).
    if (const char* f = generated::eta_invalid_parameter(p_.ubf, p_.pf, p_.pf_params, p_.ubf_params,
                                                         0.0, 0.0)) {
      throw std::invalid_argument(std::string(f) +
                                  " must be finite and > 0 (finite for e0) per (21)-(29)");
    }
  }
  step_ = select_step(p_.ubf, p_.pf, p_.funnel);
  pow_p_ = make_signed_power(p_.p, "p");
  pow_q_ = make_signed_power(p_.q, "q");
  pow_1p2p_ = make_signed_power(lemmas::Ratio::make(p_.p.den + 2 * p_.p.num, p_.p.den), "1+2p");
  d1sq_ = p_.delta1 * p_.delta1;
  e1sq_ = p_.epsilon1 * p_.epsilon1;
  d2sq_ = p_.delta2 * p_.delta2;
  e2sq_ = p_.epsilon2 * p_.epsilon2;
  const auto& m = p_.model;
  input_gain_ = m.J_alpha / m.L_a;
  gravity_coeff_ = m.g / m.J_alpha * m.m_e * m.L_a;
}

/// The law with the eta kernel K fixed at compile time (inlined into the step); K = nullptr is
/// the law without PF (z1 = e1, eta1 = 1, eta2 = 0).
template <generated::EtaKernel K>
StepStatus ProposedController::step_impl(const ProposedController& c, double t, double x1,
                                         double x2, const ProposedState& s,
                                         ProposedEval& out) noexcept {
  const ProposedLawParams& p_ = c.p_;
  const double e1 = x1 - p_.reference.value(t);
  double z1 = e1, eta1 = 1, eta2 = 0, Kl = -HUGE_VAL, Ku = HUGE_VAL;
  if constexpr (K != nullptr) {
    generated::EtaOut k;
    const int rc = K(p_.pf_params, p_.ubf_params, t, e1, k);
    if (rc != generated::kOk) {
      // kOutsideFunnel: e1 left the funnel. kInvalidParameter (the parameters are checked by
      // the constructor, so: a NaN/Inf e1 or t) and kNotRepresentable (z1, eta1 or eta2 beyond
      // the range of double): no finite law at this state.
      out = ProposedEval{};
      out.e1 = e1;
      return rc == generated::kOutsideFunnel ? StepStatus::outside_funnel : StepStatus::non_finite;
    }
    z1 = k.z1, eta1 = k.eta1, eta2 = k.eta2, Kl = k.Kl, Ku = k.Ku;
  }
  // Order of evaluation (timing only; the order changes no value, so
  // the results are bit-identical): the libm calls that do not depend on the kernel (Omega_hat^q,
  // the zeta1 and zeta2 powers) sit between the dependent ones of the chain
  // eta -> w1 powers -> alpha1 (sqrt, division) -> sigma, so that the processor overlaps them with
  // that chain's latency instead of running them after it (README, Benchmark: 142-190 ns per
  // step against 173-175 ns before; the hand-written step, old order, 170-214 ns in those runs).
  const double omega_q = c.pow_q_(s.omega_hat);  // (37), independent of the kernel
  // (32)
  const double w1 = z1 - s.zeta1;
  const double w2 = x2 - s.x1f - s.zeta2;
  // (36), virtual law: w1^(1+2p) and |w1|^(2+2p) = |w1| |w1^(1+2p)|
  double w1_q, w1_1p2p;
  signed_power_pair(w1, c.pow_q_, c.pow_1p2p_, w1_q, w1_1p2p);
  // (35), independent of w1
  double z1p, z1q, z2p, z2q;
  signed_power_pair(s.zeta1, c.pow_p_, c.pow_q_, z1p, z1q);
  const double a1 = std::fabs(w1) * std::fabs(w1_1p2p);
  const double alpha1 =
      p_.reference.rate(t) -
      (eta2 + p_.k12 * w1_q + p_.k11 * w1_1p2p * smoothing(a1, c.d1sq_, c.e1sq_)) / eta1;
  signed_power_pair(s.zeta2, c.pow_p_, c.pow_q_, z2p, z2q);
  // (33)-(34)
  const double sigma = s.x1f - alpha1;
  const DifferentiatorRates diff =
      differentiator_rhs(DifferentiatorParams{p_.k1f, p_.k2f, p_.mu_f}, s.x1f, s.x2f, alpha1);
  const double dx1f = diff.dx1f, dx2f = diff.dx2f;
  double w2p, w2q;
  signed_power_pair(w2, c.pow_p_, c.pow_q_, w2p, w2q);
  const double dzeta1 = -p_.k11 * z1p - p_.k12 * z1q + eta1 * (s.x1f - alpha1) + eta1 * s.zeta2;
  const double dzeta2 = -p_.k21 * z2p - p_.k22 * z2q - eta1 * s.zeta1;
  // (36), control; z2 per the chosen reading
  const double S2 = smoothing(w2 * w2, c.d2sq_, c.e2sq_);
  const double z2 = p_.z2 == Z2Reading::z1 ? z1 : w1;
  const double u1 =
      c.input_gain_ * (-p_.k21 * w2p - p_.k22 * w2q + c.gravity_coeff_ * std::cos(x1) + dx1f -
                       eta1 * z2 - s.omega_hat * w2 * S2);
  // (37)
  const double domega =
      p_.lambda1 * (w2 * w2 * S2 - p_.lambda2 * s.omega_hat - p_.lambda3 * omega_q);

  out.u1 = u1;
  out.dot = ProposedState{dx1f, dx2f, dzeta1, dzeta2, domega};
  out.e1 = e1, out.z1 = z1, out.eta1 = eta1, out.eta2 = eta2, out.Kl = Kl, out.Ku = Ku;
  out.alpha1 = alpha1, out.w1 = w1, out.w2 = w2, out.sigma_f = sigma;
  // One sum is non-finite iff some term is (or their sum overflows, which is as unusable).
  if (!std::isfinite(u1 + dx1f + dx2f + dzeta1 + dzeta2 + domega + alpha1)) {
    out = ProposedEval{};
    out.e1 = e1;
    return StepStatus::non_finite;
  }
  return StepStatus::ok;
}

ProposedController::StepFn ProposedController::select_step(lemmas::UbfVariant u,
                                                           lemmas::PfVariant v, bool funnel) {
  using U = lemmas::UbfVariant;
  using V = lemmas::PfVariant;
  namespace g = generated;
  if (!funnel) return &step_impl<nullptr>;
#define PPFXT_STEP(ubf, pf) \
  if (u == U::ubf && v == V::pf) return &step_impl<&g::eta_##ubf##_##pf>;
  PPFXT_STEP(ubf29, exp)
  PPFXT_STEP(ubf29, sech)
  PPFXT_STEP(ubf29, csch)
  PPFXT_STEP(ubf29, coth)
  PPFXT_STEP(ubf30, exp)
  PPFXT_STEP(ubf30, sech)
  PPFXT_STEP(ubf30, csch)
  PPFXT_STEP(ubf30, coth)
  PPFXT_STEP(ppc, exp)
  PPFXT_STEP(ppc, sech)
  PPFXT_STEP(ppc, csch)
  PPFXT_STEP(ppc, coth)
#undef PPFXT_STEP
  throw std::invalid_argument("no generated eta kernel for this (ubf, pf) pair");
}

ProposedState ProposedController::initial_state(double x1_0, double x2_0) const {
  ProposedState s{0, 0, p_.zeta1_0, p_.zeta2_0, p_.omega_hat_0};
  ProposedEval ev;
  // alpha1 does not depend on x1f; one evaluation with x1f = 0 gives alpha1(0).
  const StepStatus st = evaluate(0.0, x1_0, x2_0, s, ev);
  if (st == StepStatus::outside_funnel) {
    throw std::domain_error("e1(0) is outside the funnel K_l(0) < e1(0) < K_u(0) of (21)-(28)");
  }
  if (st != StepStatus::ok) throw std::domain_error("the law is not finite at t = 0");
  s.x1f = ev.alpha1;
  s.x2f = 0;
  return s;
}

}  // namespace ppfxt::numeric
