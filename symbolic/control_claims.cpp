// The control law's symbolic claim, (36)-(39): dV/dt of (38) along (32)-(37) with the
// undefined z2 of (36) as a symbol, and which readings of z2 make the eta1 cross terms vanish.
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "symbolic/claims.hpp"

#include "symbolic/canonical_text.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using ppfxt::numeric::ClaimResult;
using ppfxt::numeric::Finding;
using ppfxt::numeric::Verdict;

const ControlSymbols& control_symbols() {
  static const ControlSymbols c;
  return c;
}

ex control_vdot() {
  const auto& c = control_symbols();
  using GiNaC::pow;
  using GiNaC::sqrt;
  const GiNaC::realsymbol k11("k11"), k12("k12"), k21("k21"), k22("k22"), p("p"), q("q"),
      delta1("delta1"), eps1("epsilon1"), delta2("delta2"), eps2("epsilon2"), Om("Omega_d"),
      dbar("dbar_1"), l1("lambda1"), l2("lambda2"), l3("lambda3"), epsf("eps_f"), d1("d1"),
      x1f_dot("x1f_dot"), JA("J_alpha"), LA("L_a"), g("g"), me("m_e"), x1("x1");
  const ex w1p = pow(c.w1, 2 + 2 * p);
  const ex N1 =
      (w1p + delta1 * delta1 + eps1 * eps1) / ((w1p + eps1 * eps1) * (w1p + delta1 * delta1));
  const ex N2 = (c.w2 * c.w2 + delta2 * delta2 + eps2 * eps2) /
                ((c.w2 * c.w2 + eps2 * eps2) * (c.w2 * c.w2 + delta2 * delta2));
  // (36): alpha1 - x1d_dot
  const ex alpha1_minus_x1d_dot =
      -(c.eta2 + k12 * pow(c.w1, q) + k11 * pow(c.w1, 1 + 2 * p) * sqrt(N1)) / c.eta1;
  // (32) with x_{1,f} = alpha1 + eps_f: e1' = x2 - x1d' = w2 + x_{1,f} + zeta2 - x1d'
  const ex e1_dot = c.w2 + c.zeta2 + epsf + alpha1_minus_x1d_dot;
  const ex z1_dot = c.eta1 * e1_dot + c.eta2;  // (31)
  const ex zeta1_dot =
      -k11 * pow(c.zeta1, p) - k12 * pow(c.zeta1, q) + c.eta1 * epsf + c.eta1 * c.zeta2;   // (35)
  const ex zeta2_dot = -k21 * pow(c.zeta2, p) - k22 * pow(c.zeta2, q) - c.eta1 * c.zeta1;  // (35)
  const ex u1 = JA / LA *
                (-k21 * pow(c.w2, p) - k22 * pow(c.w2, q) + g / JA * me * LA * GiNaC::cos(x1) +
                 x1f_dot - c.eta1 * c.z2 - Om * c.w2 * sqrt(N2));               // (36)
  const ex x2_dot = LA / JA * u1 - g / JA * me * LA * GiNaC::cos(x1) + d1;      // (1)
  const ex w1_dot = z1_dot - zeta1_dot;                                         // (32)
  const ex w2_dot = x2_dot - x1f_dot - zeta2_dot;                               // (32)
  const ex Om_dot = l1 * (c.w2 * c.w2 * sqrt(N2) - l2 * Om - l3 * pow(Om, q));  // (37)
  // (38): V = (Omega - dbar)^2 / (2 lambda1) + sum (w_i^2 + zeta_i^2)/2
  return ((Om - dbar) * Om_dot / l1 + c.w1 * w1_dot + c.w2 * w2_dot + c.zeta1 * zeta1_dot +
          c.zeta2 * zeta2_dot)
      .subs(epsf == 0)  // t > t1: the fixed-time differentiator (33) is exact, x_{1,f} = alpha1
      .expand();
}

ex control_cross_terms(const ex& reading) {
  const auto& c = control_symbols();
  return control_vdot().subs(c.z2 == reading).expand().coeff(c.eta1, 1);
}

ClaimResult check_z2_reading(const ex& vdot) {
  const auto& c = control_symbols();
  const std::pair<std::string, ex> readings[] = {{"z2 := z1 = w1 + zeta1", c.w1 + c.zeta1},
                                                 {"z2 := w1", c.w1},
                                                 {"z2 := zeta1", c.zeta1},
                                                 {"z2 := w2", c.w2},
                                                 {"z2 := 0", 0}};
  ClaimResult r;
  nlohmann::json res = nlohmann::json::object();
  std::vector<std::string> cancelling;
  for (const auto& [name, e] : readings) {
    const ex cross = vdot.subs(c.z2 == e).expand().coeff(c.eta1, 1);
    res[name] = canonical_text(cross);
    if (cross.is_zero()) cancelling.push_back(name);
  }
  r.witness = res;
  if (cancelling.empty()) {
    r.verdict = Verdict::fails;
    r.evidence = "no reading of z2 among the " + std::to_string(std::size(readings)) +
                 " tried cancels the eta1 cross terms of dV/dt: " + res.dump();
    return r;
  }
  std::string names;
  for (const auto& n : cancelling) names += (names.empty() ? "" : ", ") + n;
  r.verdict = Verdict::misprint;
  r.evidence =
      "as printed z2 is undefined; the eta1 terms of dV/dt (t > t1, x_{1,f} = alpha1) cancel "
      "only for " +
      names + " (of " + std::to_string(std::size(readings)) + " readings tried)";
  r.findings.push_back(Finding{
      "(36)",
      "u1 uses z2, which the paper never defines; of the readings tried, the cross terms of dV/dt "
      "cancel as (39) needs only for " +
          names,
      "GiNaC, coefficient of eta1 in dV/dt along (32)-(37) for t > t1: " + res.dump()});
  return r;
}

}  // namespace ppfxt::symbolic
