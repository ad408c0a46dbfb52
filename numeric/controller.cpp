#include "numeric/controller.hpp"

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

inline bool finite_all(const ProposedEval& o) noexcept {
  return std::isfinite(o.u1) && std::isfinite(o.dot.x1f) && std::isfinite(o.dot.x2f) &&
         std::isfinite(o.dot.zeta1) && std::isfinite(o.dot.zeta2) &&
         std::isfinite(o.dot.omega_hat) && std::isfinite(o.alpha1);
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
    eta_ = generated::eta_kernel(p_.ubf, p_.pf);
    need(eta_ != nullptr, "no generated eta kernel for this (ubf, pf) pair");
  }
  pow_p_ = make_signed_power(p_.p, "p");
  pow_q_ = make_signed_power(p_.q, "q");
  pow_1p2p_ = make_signed_power(lemmas::Ratio::make(p_.p.den + 2 * p_.p.num, p_.p.den), "1+2p");
  d1sq_ = p_.delta1 * p_.delta1;
  e1sq_ = p_.epsilon1 * p_.epsilon1;
  d2sq_ = p_.delta2 * p_.delta2;
  e2sq_ = p_.epsilon2 * p_.epsilon2;
}

StepStatus ProposedController::evaluate(double t, double x1, double x2, const ProposedState& s,
                                        ProposedEval& out) const noexcept {
  out = ProposedEval{};
  const double e1 = x1 - p_.reference.value(t);
  double z1 = e1, eta1 = 1, eta2 = 0, Kl = -HUGE_VAL, Ku = HUGE_VAL;
  if (eta_ != nullptr) {
    generated::EtaOut k;
    if (eta_(p_.pf_params, p_.ubf_params, t, e1, k) != 0) {
      out.e1 = e1;
      return StepStatus::outside_funnel;
    }
    z1 = k.z1, eta1 = k.eta1, eta2 = k.eta2, Kl = k.Kl, Ku = k.Ku;
  }
  // (32)
  const double w1 = z1 - s.zeta1;
  const double w2 = x2 - s.x1f - s.zeta2;
  // (36), virtual law: w1^(1+2p) and |w1|^(2+2p) = |w1| |w1^(1+2p)|
  const double w1_1p2p = pow_1p2p_(w1);
  const double a1 = std::fabs(w1) * std::fabs(w1_1p2p);
  const double alpha1 =
      p_.reference.rate(t) -
      (eta2 + p_.k12 * pow_q_(w1) + p_.k11 * w1_1p2p * smoothing(a1, d1sq_, e1sq_)) / eta1;
  // (33)-(34)
  const double sigma = s.x1f - alpha1;
  const DifferentiatorRates diff =
      differentiator_rhs(DifferentiatorParams{p_.k1f, p_.k2f, p_.mu_f}, s.x1f, s.x2f, alpha1);
  const double dx1f = diff.dx1f, dx2f = diff.dx2f;
  // (35)
  const double dzeta1 = -p_.k11 * pow_p_(s.zeta1) - p_.k12 * pow_q_(s.zeta1) +
                        eta1 * (s.x1f - alpha1) + eta1 * s.zeta2;
  const double dzeta2 = -p_.k21 * pow_p_(s.zeta2) - p_.k22 * pow_q_(s.zeta2) - eta1 * s.zeta1;
  // (36), control; z2 per the chosen reading
  const double S2 = smoothing(w2 * w2, d2sq_, e2sq_);
  const double z2 = p_.z2 == Z2Reading::z1 ? z1 : w1;
  const auto& m = p_.model;
  const double u1 =
      m.J_alpha / m.L_a *
      (-p_.k21 * pow_p_(w2) - p_.k22 * pow_q_(w2) + m.g / m.J_alpha * m.m_e * m.L_a * std::cos(x1) +
       dx1f - eta1 * z2 - s.omega_hat * w2 * S2);
  // (37)
  const double domega =
      p_.lambda1 * (w2 * w2 * S2 - p_.lambda2 * s.omega_hat - p_.lambda3 * pow_q_(s.omega_hat));

  out.u1 = u1;
  out.dot = ProposedState{dx1f, dx2f, dzeta1, dzeta2, domega};
  out.e1 = e1, out.z1 = z1, out.eta1 = eta1, out.eta2 = eta2, out.Kl = Kl, out.Ku = Ku;
  out.alpha1 = alpha1, out.w1 = w1, out.w2 = w2, out.sigma_f = sigma;
  if (!finite_all(out)) {
    out = ProposedEval{};
    out.e1 = e1;
    return StepStatus::non_finite;
  }
  return StepStatus::ok;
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
