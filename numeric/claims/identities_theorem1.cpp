#include "numeric/claims/identities_theorem1.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "lemmas/control_law.hpp"
#include "numeric/claims/identities.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using ppfxt::numeric::ClaimResult;
using ppfxt::numeric::Verdict;

namespace {
const char* const kTestFile = "tests/numeric/claims/identities_theorem1_test.cpp:";

ex residual(const ex& e) { return GiNaC::normal(e.expand()); }

}  // namespace

const Theorem1Symbols& theorem1_symbols() {
  static const Theorem1Symbols s;
  return s;
}

Theorem1Vdot theorem1_vdot(const ex& z2) {
  const auto& s = theorem1_symbols();
  lemmas::ControlGains<ex> gains;
  gains.k11 = s.k11, gains.k12 = s.k12, gains.k21 = s.k21, gains.k22 = s.k22;
  gains.delta1 = s.delta1, gains.epsilon1 = s.epsilon1, gains.delta2 = s.delta2;
  gains.epsilon2 = s.epsilon2, gains.lambda1 = s.lambda1, gains.lambda2 = s.lambda2;
  gains.lambda3 = s.lambda3;
  const lemmas::LawExponents<ex> pw{{s.p, true}, {s.q, true}, {1 + 2 * s.p, true}};
  // The plant (1) and the controller's model are the same: the law cancels the gravity term.
  const lemmas::ControlModel<ex> model{s.J_alpha, s.L_a, s.m_e, s.g};
  const auto law = lemmas::law_constants(gains, pw, model);
  const lemmas::ErrorState<ex> st{s.w1, s.w2, s.zeta1, s.zeta2, s.omega_hat};
  lemmas::ClosedLoopInputs<ex> in;
  in.eta1 = s.eta1, in.eta2 = s.eta2, in.z2 = z2, in.x1 = s.x1, in.x1d_rate = s.x1d_dot;
  in.eps_f = s.eps_f, in.dx1f = s.x1f_dot, in.d1 = s.d1;
  const auto r = lemmas::closed_loop_rates(law, model, st, in);
  // The three parts of lemmas::lyapunov_rate, kept apart for the claims.
  Theorem1Vdot v;
  v.w_part = (s.w1 * r.w1 + s.w2 * r.w2).expand();
  v.zeta_part = (s.zeta1 * r.zeta1 + s.zeta2 * r.zeta2).expand();
  v.omega_part = ((s.omega_hat - s.dbar1) * r.omega_hat / s.lambda1).expand();
  return v;
}

Theorem1Vdot theorem1_vdot() {
  const auto& s = theorem1_symbols();
  return theorem1_vdot(s.w1 + s.zeta1);
}

ex theorem1_remainder() {
  const auto& s = theorem1_symbols();
  // clang-format off
  //   w1 dw1 + zeta1 dzeta1: -k11 w1^(2+2p) S1 + k11 w1 zeta1^p - k11 zeta1^(1+p)
  //                          -k12 w1^(1+q) + k12 w1 zeta1^q - k12 zeta1^(1+q)
  //   w2 dw2 + zeta2 dzeta2: the same with k21, k22 and no smoothing, + d1 w2 - Omega_hat w2^2 S2
  //   (Omega_hat - dbar1)(w2^2 S2 - lambda2 Omega_hat - lambda3 Omega_hat^q)
  // clang-format on
  const ex a1 = GiNaC::pow(s.w1, 2 + 2 * s.p);
  const ex d1sq = s.delta1 * s.delta1, e1sq = s.epsilon1 * s.epsilon1;
  const ex S1 = GiNaC::sqrt((a1 + d1sq + e1sq) / ((a1 + e1sq) * (a1 + d1sq)));
  const ex a2 = s.w2 * s.w2;
  const ex d2sq = s.delta2 * s.delta2, e2sq = s.epsilon2 * s.epsilon2;
  const ex S2 = GiNaC::sqrt((a2 + d2sq + e2sq) / ((a2 + e2sq) * (a2 + d2sq)));
  const auto pw = [](const ex& x, const ex& r) { return GiNaC::pow(x, r); };
  const ex pair1 = -s.k11 * a1 * S1 + s.k11 * s.w1 * pw(s.zeta1, s.p) -
                   s.k11 * pw(s.zeta1, 1 + s.p) - s.k12 * pw(s.w1, 1 + s.q) +
                   s.k12 * s.w1 * pw(s.zeta1, s.q) - s.k12 * pw(s.zeta1, 1 + s.q);
  const ex pair2 = -s.k21 * pw(s.w2, 1 + s.p) + s.k21 * s.w2 * pw(s.zeta2, s.p) -
                   s.k21 * pw(s.zeta2, 1 + s.p) - s.k22 * pw(s.w2, 1 + s.q) +
                   s.k22 * s.w2 * pw(s.zeta2, s.q) - s.k22 * pw(s.zeta2, 1 + s.q);
  const ex adaptive = s.d1 * s.w2 - s.omega_hat * a2 * S2 +
                      (s.omega_hat - s.dbar1) *
                          (a2 * S2 - s.lambda2 * s.omega_hat - s.lambda3 * pw(s.omega_hat, s.q));
  return (pair1 + pair2 + adaptive).expand();
}

ClaimResult check_theorem1_zeta_cross(const Theorem1Vdot& v) {
  const auto& s = theorem1_symbols();
  return from_residuals(
      {{"eta1 terms of zeta1 dzeta1 + zeta2 dzeta2 at eps_f = 0",
        residual(v.zeta_part.subs(s.eps_f == 0).coeff(s.eta1, 1))},
       {"eta1 terms of zeta1 dzeta1 + zeta2 dzeta2 - eta1 zeta1 eps_f",
        residual(v.zeta_part.coeff(s.eta1, 1) - s.zeta1 * s.eps_f)}},
      "(35): eta1 zeta1 zeta2 of zeta1 dzeta1/dt cancels -eta1 zeta1 zeta2 of zeta2 dzeta2/dt");
}

ClaimResult check_theorem1_w_cross(const Theorem1Vdot& v) {
  const auto& s = theorem1_symbols();
  return from_residuals(
      {{"eta1 terms of w1 dw1 + w2 dw2 (eps_f kept)", residual(v.w_part.coeff(s.eta1, 1))},
       {"eta1 terms of w1 dw1 + w2 dw2 of order 2 (eps_f kept)",
        residual(v.w_part.coeff(s.eta1, 2))}},
      "(36) with z2 = z1: eta1 w1 w2 of w1 dw1/dt cancels -eta1 z1 w2 + eta1 zeta1 w2 of "
      "w2 dw2/dt, for any differentiator error");
}

ClaimResult check_theorem1_eps_f(const Theorem1Vdot& v) {
  const auto& s = theorem1_symbols();
  const ex vdot = v.total();
  std::vector<NamedResidual> res{
      {"dV/dt - dV/dt|eps_f=0 - eta1 zeta1 eps_f",
       residual(vdot - vdot.subs(s.eps_f == 0) - s.eta1 * s.zeta1 * s.eps_f)}};
  const std::pair<const char*, const GiNaC::realsymbol*> absent[] = {
      {"d(dV/dt)/d(x1f_dot)", &s.x1f_dot}, {"d(dV/dt)/d(x1)", &s.x1},
      {"d(dV/dt)/d(x1d_dot)", &s.x1d_dot}, {"d(dV/dt)/d(eta2)", &s.eta2},
      {"d(dV/dt)/d(J_alpha)", &s.J_alpha}, {"d(dV/dt)/d(L_a)", &s.L_a},
      {"d(dV/dt)/d(m_e)", &s.m_e},         {"d(dV/dt)/d(g)", &s.g}};
  for (const auto& [name, sym] : absent) res.push_back({name, residual(vdot.diff(*sym))});
  return from_residuals(res,
                        "(33): the differentiator error enters dV/dt only as eta1 zeta1 eps_f "
                        "(0 for t > t1); x1f_dot, x1, dx1d/dt, eta2 and the model cancel");
}

ClaimResult check_theorem1_remainder(const Theorem1Vdot& v) {
  const auto& s = theorem1_symbols();
  return from_residuals({{"dV/dt|eps_f=0 - remainder",
                          residual(v.total().subs(s.eps_f == 0) - theorem1_remainder())}},
                        "(39): for t > t1 dV/dt of (38) is exactly the sum of the (35)-(37) "
                        "terms that the brackets of (39) bound (no eta1, eta2, x1f_dot, gravity)");
}

ClaimResult check_theorem1_q_equality(const ex& b2_offset) {
  const auto& s = theorem1_symbols();
  // The |x|^(1+q) terms of the remainder: the rest vanishes with k11 = k21 = 0 and d1 =
  // Omega_hat = dbar1 = 0. The symbols stand for |w_i| = |zeta_i| >= 0 with equal signs (the
  // signed powers of the law make w zeta^q = |w| |zeta|^q then).
  const ex q_terms = theorem1_remainder().subs(
      GiNaC::lst{s.k11 == 0, s.k21 == 0, s.d1 == 0, s.omega_hat == 0, s.dbar1 == 0});
  lemmas::ControlGains<ex> g;
  g.k11 = s.k11, g.k12 = s.k12, g.k21 = s.k21, g.k22 = s.k22, g.lambda2 = s.lambda2;
  g.lambda3 = s.lambda3;
  const ex x[] = {s.zeta1, s.zeta2, s.w1, s.w2};
  const auto b2 = [&](lemmas::Bound39Form form) {
    const auto c = lemmas::bound39_coefficients<ex>(g, ex(s.p), ex(s.q), form);
    ex b = b2_offset;
    for (std::size_t j = 0; j < 4; ++j) b += c.cq[j] * GiNaC::pow(x[j], 1 + s.q);
    return b;
  };
  const GiNaC::lst on_equality{s.zeta1 == s.w1, s.zeta2 == s.w2};
  // The margin mu3 - (q terms + B2) with mu3 = 0: 0 (corrected) and |zeta1|^(1+q)/2 (printed).
  return from_residuals(
      {{"(q terms of dV/dt + corrected B2) at zeta_i = w_i",
        residual((q_terms + b2(lemmas::Bound39Form::corrected)).subs(on_equality))},
       {"(q terms of dV/dt + printed B2) + |zeta1|^(1+q)/2 at zeta_i = w_i",
        residual((q_terms + b2(lemmas::Bound39Form::printed) + GiNaC::pow(s.zeta1, 1 + s.q) / 2)
                     .subs(on_equality))}},
      "(39), Lemma 5: where zeta_i = w_i, the corrected B2 is exactly minus the |x|^(1+q) terms "
      "of dV/dt for t > t1 (Young's inequality holds with equality) and the printed one leaves "
      "|zeta1|^(1+q)/2, so the margins of theorem1.bound39.q_bracket are 0 and |zeta1|^(1+q)/2 "
      "there identically");
}

PowerMeanConstantFn ppfxt_power_mean_constant() {
  return [](const ex& h_prime) { return lemmas::power_mean_constant<ex>(h_prime); };
}

ClaimResult check_theorem1_lemma6_substitution(const PowerMeanConstantFn& constant) {
  const auto& sym = theorem1_symbols();
  const GiNaC::possymbol chi("chi");
  const ex q = sym.q, hp = (1 + q) / 2, h = 2 / (1 + q);
  const ex s = ex(static_cast<long>(lemmas::kLyapunovTerms));
  // (17): sum |y_k|^h <= s^(1-h) (sum |y_k|)^h with y_k = chi_k^h' reads
  // sum chi_k <= s^(1-h) (sum chi_k^h')^h; both sides >= 0, raised to h' > 0:
  // (sum chi_k)^h' <= s^((1-h) h') (sum chi_k^h')^(h h'), i.e. with h h' = 1
  // sum chi_k^h' >= s^(-(1-h) h') (sum chi_k)^h'.
  const ex k = constant(hp);
  const bool k_is_power_of_s = GiNaC::is_a<GiNaC::power>(k) && k.op(0).is_equal(s);
  const ex k_residual = k_is_power_of_s ? residual(k.op(1) + (1 - h) * hp)
                                        : GiNaC::normal(k - GiNaC::pow(s, -(1 - h) * hp));
  // Points of the step's domain (q > 1, chi > 0) for a witness of a nonzero residual.
  const std::vector<GiNaC::exmap> points{{{sym.q, GiNaC::numeric(5, 3)}, {chi, 2}},
                                         {{sym.q, 3}, {chi, GiNaC::numeric(1, 2)}}};
  const auto named = [&](std::string name, const ex& e) {
    return NamedResidual{std::move(name), e, std::nullopt, points};
  };
  const std::vector<NamedResidual> res{
      named("(1 - h)(1 + q) - (q - 1): h = 2/(1+q) <= 1 for q >= 1",
            residual((1 - h) * (1 + q) - (q - 1))),
      named("(chi^h')^h - chi: |y_k|^h = chi_k",
            GiNaC::normal(GiNaC::pow(GiNaC::pow(chi, hp), h) - chi)),
      named("h h' - 1: raising to h' undoes the power h", residual(h * hp - 1)),
      named(k_is_power_of_s ? "exponent of the constant + (1 - h) h'" : "constant - s^(-(1-h) h')",
            k_residual)};
  const std::string what =
      "(40) from Lemma 6 for h' = (1+q)/2 > 1: (17) with h = 2/(1+q) applied to y_k = "
      "chi_k^((1+q)/2) gives sum chi_k^h' >= 5^(1-h') (sum chi_k)^h' (lemmas::power_mean_constant)";
  ClaimResult r = from_residuals(res, what);
  if (r.verdict == Verdict::certified) {
    r.evidence +=
        "; the step uses the right side of (17) (claim lemma6.power_sum_upper) and that "
        "x^h' is increasing on x >= 0";
  }
  return r;
}

void register_theorem1_claims(ppfxt::numeric::Registry& reg) {
  using ppfxt::numeric::ClaimSpec;
  using ppfxt::numeric::RunContext;
  const auto test = [](const char* name) { return std::string(kTestFile) + name; };
  reg.add(ClaimSpec{"theorem1.vdot.zeta_cross", "(38)",
                    "dV/dt of (38): the eta1 zeta1 zeta2 cross terms of the compensators (35) "
                    "cancel; eta1 zeta1 (x1f - alpha1) is what is left of eta1 there",
                    test("Theorem1Claims.ZetaCrossFailsWithWrongCompensator"),
                    [](const RunContext&) { return check_theorem1_zeta_cross(); }});
  reg.add(ClaimSpec{"theorem1.vdot.w_cross", "(38)",
                    "dV/dt of (38): the eta1 w1 w2 cross terms cancel with z2 = z1 in (36)",
                    test("Theorem1Claims.WCrossFailsForZ2ReadAsW1"),
                    [](const RunContext&) { return check_theorem1_w_cross(); }});
  reg.add(ClaimSpec{"theorem1.vdot.eps_f", "(38)",
                    "dV/dt of (38): the differentiator error x1f - alpha1 enters only through "
                    "(35) and vanishes for t > t1",
                    test("Theorem1Claims.EpsFFailsWithExtraDifferentiatorTerm"),
                    [](const RunContext&) { return check_theorem1_eps_f(); }});
  reg.add(ClaimSpec{"theorem1.vdot.remainder", "(39)",
                    "for t > t1, dV/dt of (38) is the sum of the (35)-(37) terms that (39) bounds",
                    test("Theorem1Claims.RemainderFailsWithWrongCoefficient"),
                    [](const RunContext&) { return check_theorem1_remainder(); }});
  reg.add(ClaimSpec{"theorem1.bound39.q_equality", "(39)",
                    "where zeta_i = w_i, the corrected B2 equals minus the |x|^(1+q) terms of "
                    "dV/dt (Young's equality case): the q bracket's margin is 0 there",
                    test("Theorem1Claims.QEqualityFailsForAWrongB2Coefficient"),
                    [](const RunContext&) { return check_theorem1_q_equality(); }});
  reg.add(ClaimSpec{"theorem1.bound40.lemma6_substitution", "(40)",
                    "\"With the aid of Lemma 6\" (17), stated for 0 < h <= 1, (39) gives the "
                    "V^((1+q)/2) term of (40), (1+q)/2 > 1: sum chi_k^((1+q)/2) >= s^(1-(1+q)/2) "
                    "(sum chi_k)^((1+q)/2) for the s = 5 terms chi_k of V",
                    test("Theorem1Claims.Lemma6SubstitutionGivesTheConstantOf40"),
                    [](const RunContext&) { return check_theorem1_lemma6_substitution(); }});
}

}  // namespace ppfxt::symbolic
