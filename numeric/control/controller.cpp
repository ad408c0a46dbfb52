#include "numeric/control/controller.hpp"

#include "lemmas/parameter_list.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ppfxt::numeric {

namespace {

void need_positive(double v, const char* name, const char* eq) {
  if (!(v > 0 && std::isfinite(v))) {
    throw std::invalid_argument(std::string(name) + " must be > 0 per " + eq);
  }
}

/// The funnel and barrier parameters in the layout of the generated kernels' C API, copied
/// through the one parameter list (lemmas/parameter_list.hpp).
ppfxt_pf_params to_kernel_pf(const lemmas::PfParams<double>& f) {
  return lemmas::pf_convert<ppfxt_pf_params>(f);
}

ppfxt_ubf_params to_kernel_ubf(const lemmas::UbfParams<double>& u) {
  return lemmas::ubf_convert<ppfxt_ubf_params>(u);
}

}  // namespace

ProposedController::ProposedController(const ProposedLawParams& params) : p_(params) {
  const lemmas::ControlGains<double>& gains = p_;
  lemmas::validate_control_law(p_.p, p_.q, gains);
  if (!(std::isfinite(p_.zeta1_0) && std::isfinite(p_.zeta2_0) && std::isfinite(p_.omega_hat_0))) {
    throw std::invalid_argument("zeta1_0, zeta2_0, omega_hat_0 must be finite");
  }
  validate(p_.model);
  kernel_pf_ = to_kernel_pf(p_.pf_params);
  kernel_ubf_ = to_kernel_ubf(p_.ubf_params);
  if (p_.funnel && p_.model_law) {
    const ModelLaw& m = *p_.model_law;
    if (!m.kernel || !m.kernel->eta || !m.kernel->invalid || m.initial >= m.params.size()) {
      throw std::logic_error("ProposedController: a model law without its kernel");
    }
    model_params_ = m.with_e0(p_.pf_params.e0);
    if (const char* f = m.kernel->invalid(model_params_.data(), 0.0, p_.pf_params.e0)) {
      throw std::invalid_argument(std::string(f) + " of the model " + m.kernel->name +
                                  " must be finite (Ts > 0) per " + m.kernel->file);
    }
  } else if (p_.funnel) {
    lemmas::validate_pf(p_.pf_params, p_.pf);
    if (p_.ubf != lemmas::UbfVariant::ppc) {
      need_positive(p_.ubf_params.c1, "c1", "(29)");
      need_positive(p_.ubf_params.c2, "c2", "(29)");
      need_positive(p_.ubf_params.m, "m", "(29)");
      need_positive(p_.ubf_params.n, "n", "(29)");
    }
    // The generated kernel's own domain (finite fields among them), at a valid (t, e1).
    if (const char* f =
            generated::eta_invalid_parameter(p_.ubf, p_.pf, kernel_pf_, kernel_ubf_, 0.0, 0.0)) {
      throw std::invalid_argument(std::string(f) +
                                  " must be finite and > 0 (finite for e0) per (21)-(29)");
    }
  }
  step_ = p_.funnel && p_.model_law ? &step_model : select_step(p_.ubf, p_.pf, p_.funnel);
  const auto& m = p_.model;
  law_ = lemmas::law_constants(gains, lemmas::law_exponents<double>(p_.p, p_.q),
                               lemmas::ControlModel<double>{m.J_alpha, m.L_a, m.m_e, m.g});
}

/// The step status of a kernel's non-zero code (built-in and model kernels alike).
/// kOutsideFunnel: e1 left the funnel; kFunnelCrossed: there is no funnel at t for e1 to be in
/// (the scenario reader refuses crossing parameters, so only a funnel ordered within rounding
/// can meet it). kInvalidParameter (the parameters are checked by the constructor, so: a NaN/Inf
/// e1 or t) and kNotRepresentable (z1, eta1 or eta2 beyond the range of double): no finite law
/// at this state.
StepStatus status_of_kernel_code(int rc) noexcept {
  return rc == generated::kOutsideFunnel || rc == generated::kFunnelCrossed
             ? StepStatus::outside_funnel
             : StepStatus::non_finite;
}

namespace {

/// The law (32)-(37) at (t, x1, x2, s) from the funnel terms f of the step's kernel (K_l, K_u its
/// funnel at t) into `out`: both kernel paths of the step end here.
StepStatus law_from_funnel_terms(const lemmas::LawConstants<double>& law, Z2Reading z2,
                                 const lemmas::FunnelTerms<double>& f, double x1d_rate, double e1,
                                 double Kl, double Ku, double x1, double x2, const ProposedState& s,
                                 ProposedEval& out) noexcept {
  lemmas::LawOutput<double> o;
  lemmas::proposed_law(law, z2, f, x1d_rate, x1, x2, s, o);
  out.u1 = o.u1;
  out.dot = o.dot;
  out.e1 = e1, out.z1 = f.z1, out.eta1 = f.eta1, out.eta2 = f.eta2, out.Kl = Kl, out.Ku = Ku;
  out.alpha1 = o.alpha1, out.w1 = o.w1, out.w2 = o.w2, out.sigma_f = o.sigma_f;
  // One sum is non-finite iff some term is (or their sum overflows, which is as unusable).
  const ProposedState& d = o.dot;
  if (!std::isfinite(o.u1 + d.x1f + d.x2f + d.zeta1 + d.zeta2 + d.omega_hat + o.alpha1)) {
    out = ProposedEval{};
    out.e1 = e1;
    return StepStatus::non_finite;
  }
  return StepStatus::ok;
}
}  // namespace

/// The law with the eta kernel K fixed at compile time (inlined into the step); K = nullptr is
/// the law without PF (z1 = e1, eta1 = 1, eta2 = 0).
template <generated::EtaKernel K>
StepStatus ProposedController::step_impl(const ProposedController& c, double t, double x1,
                                         double x2, const ProposedState& s,
                                         ProposedEval& out) noexcept {
  const double e1 = x1 - c.p_.reference.value(t);
  lemmas::FunnelTerms<double> f{e1, 1, 0};
  double Kl = -HUGE_VAL, Ku = HUGE_VAL;
  if constexpr (K != nullptr) {
    generated::EtaOut k;
    const int rc = K(c.kernel_pf_, c.kernel_ubf_, t, e1, k);
    if (rc != generated::kOk) {
      out = ProposedEval{};
      out.e1 = e1;
      return status_of_kernel_code(rc);
    }
    f = {k.z1, k.eta1, k.eta2};
    Kl = k.Kl, Ku = k.Ku;
  }
  return law_from_funnel_terms(c.law_, c.p_.z2, f, c.p_.reference.rate(t), e1, Kl, Ku, x1, x2, s,
                               out);
}

/// step_impl with the model's kernel called through its pointer (the same codes).
StepStatus ProposedController::step_model(const ProposedController& c, double t, double x1,
                                          double x2, const ProposedState& s,
                                          ProposedEval& out) noexcept {
  const double e1 = x1 - c.p_.reference.value(t);
  double k[ModelKernel::kEtaOutputs];
  const int rc = c.p_.model_law->kernel->eta(c.model_params_.data(), t, e1, k);
  if (rc != generated::kOk) {
    out = ProposedEval{};
    out.e1 = e1;
    return status_of_kernel_code(rc);
  }
  return law_from_funnel_terms(c.law_, c.p_.z2, lemmas::FunnelTerms<double>{k[0], k[1], k[2]},
                               c.p_.reference.rate(t), e1, k[3], k[4], x1, x2, s, out);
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
