#include "numeric/control/cfb_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ppfxt::numeric {

CfbController::CfbController(const CfbParams& params) : p_(params) {
  auto need = [](double v, const char* name) {
    if (!(v > 0 && std::isfinite(v))) {
      throw std::invalid_argument(std::string("cfb.") + name + " must be > 0");
    }
  };
  need(p_.k1, "k1");
  need(p_.k2, "k2");
  need(p_.omega_c, "omega_c");
  need(p_.zeta_c, "zeta_c");
  validate(p_.model);
  const auto& m = p_.model;
  c_ = CfbConstants<double>{
      p_.k1, p_.k2, p_.omega_c, p_.zeta_c, m.J_alpha / m.L_a, m.g / m.J_alpha * m.m_e * m.L_a};
}

StepStatus CfbController::evaluate(double t, double x1, double x2, const CfbState& s,
                                   CfbEval& out) const noexcept {
  const double e1 = x1 - p_.reference.value(t);
  const CfbTerms<double> o = cfb_law(c_, e1, p_.reference.rate(t), x1, x2, s.x1c, s.x2c, s.xi1);
  const double u1 = o.u1;
  out.u1 = u1;
  out.dot = CfbState{o.dx1c, o.dx2c, o.dxi1};
  out.e1 = e1, out.alpha1 = o.alpha1, out.v1 = o.v1, out.e2 = o.e2;
  if (!(std::isfinite(u1) && std::isfinite(out.dot.x1c) && std::isfinite(out.dot.x2c) &&
        std::isfinite(out.dot.xi1))) {
    out = CfbEval{};
    out.e1 = e1;
    return StepStatus::non_finite;
  }
  return StepStatus::ok;
}

CfbState CfbController::initial_state(double x1_0, double /*x2_0*/) const {
  const double e1 = x1_0 - p_.reference.value(0.0);
  return CfbState{-p_.k1 * e1 + p_.reference.rate(0.0), 0, 0};
}

}  // namespace ppfxt::numeric
