// The control law's symbolic claim, (36)-(39): dV/dt of (38) along (1) and (32)-(37), built from
// the templates of lemmas/control_law.hpp instantiated with GiNaC::ex, with the undefined z2 of
// (36) as a symbol, and which readings of z2 make the eta1 cross terms vanish.
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "numeric/claims/identities.hpp"

#include "lemmas/control_law.hpp"
#include "numeric/claims/theorem1_statement.hpp"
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
  const GiNaC::realsymbol k11("k11"), k12("k12"), k21("k21"), k22("k22"), p("p"), q("q"),
      delta1("delta1"), eps1("epsilon1"), delta2("delta2"), eps2("epsilon2"), Om("Omega_d"),
      dbar("dbar_1"), l1("lambda1"), l2("lambda2"), l3("lambda3"), epsf("eps_f"), d1("d1"),
      x1f_dot("x1f_dot"), x1d_dot("x1d_dot"), JA("J_alpha"), LA("L_a"), g("g"), me("m_e"), x1("x1");
  // The gains of (35)-(37) (the differentiator's k1f, k2f, mu_f do not enter: (36) uses its
  // output x1f_dot, kept as a symbol).
  lemmas::ControlGains<ex> gains;
  gains.k11 = k11, gains.k12 = k12, gains.k21 = k21, gains.k22 = k22;
  gains.delta1 = delta1, gains.epsilon1 = eps1, gains.delta2 = delta2, gains.epsilon2 = eps2;
  gains.lambda1 = l1, gains.lambda2 = l2, gains.lambda3 = l3;
  const lemmas::LawExponents<ex> pw{{p, true}, {q, true}, {1 + 2 * p, true}};
  // The same (1) for the plant and the controller's model: the law cancels its gravity term.
  const lemmas::ControlModel<ex> model{JA, LA, me, g};
  const auto law = lemmas::law_constants(gains, pw, model);
  const lemmas::ErrorState<ex> s{c.w1, c.w2, c.zeta1, c.zeta2, Om};
  lemmas::ClosedLoopInputs<ex> in;
  in.eta1 = c.eta1, in.eta2 = c.eta2, in.z2 = c.z2, in.x1 = x1, in.x1d_rate = x1d_dot;
  in.eps_f = epsf, in.dx1f = x1f_dot, in.d1 = d1;
  // (38) along (1), (32)-(37), with the differentiator error eps_f = x_{1,f} - alpha1 kept.
  const ex vdot =
      lemmas::lyapunov_rate(s, lemmas::closed_loop_rates(law, model, s, in), ex(dbar), ex(l1));
  return vdot
      .subs(epsf == 0)  // t > t1: the fixed-time differentiator (33) is exact, x_{1,f} = alpha1
      .expand();
}

ex control_cross_terms(const ex& reading) {
  const auto& c = control_symbols();
  return control_vdot().subs(c.z2 == reading).expand().coeff(c.eta1, 1);
}

namespace {
/// "line 375 (36)" for each use.
std::string uses_text(const std::vector<numeric::TextHit>& hits) {
  std::string out;
  for (const auto& h : hits) {
    out += (out.empty() ? "line " : ", line ") + std::to_string(h.line) +
           (h.equation ? " (" + std::to_string(h.equation) + ")" : " (running text)");
  }
  return out;
}
}  // namespace

ClaimResult check_z2_reading(const ex& vdot, const std::vector<numeric::PaperChunk>& text) {
  const auto& c = control_symbols();
  const std::pair<std::string, ex> readings[] = {{"z2 := z1 = w1 + zeta1", c.w1 + c.zeta1},
                                                 {"z2 := w1", c.w1},
                                                 {"z2 := zeta1", c.zeta1},
                                                 {"z2 := w2", c.w2},
                                                 {"z2 := 0", 0}};
  ClaimResult r;
  nlohmann::json res = nlohmann::json::object();
  std::vector<std::string> cancelling;
  std::string per_reading;
  for (const auto& [name, e] : readings) {
    const ex cross = vdot.subs(c.z2 == e).expand().coeff(c.eta1, 1);
    res[name] = canonical_text(cross);
    per_reading += (per_reading.empty() ? "" : "; ") + name + ": " + canonical_text(cross);
    if (cross.is_zero()) cancelling.push_back(name);
  }
  const std::string coefficients =
      "GiNaC, coefficient of eta1 in dV/dt along (32)-(37) for t > t1, per reading: " + per_reading;
  // What the paper's text says of z2: its uses (normalised "{z_2}" -> "z_2") and whether one
  // of them defines it.
  const std::vector<numeric::TextHit> uses = numeric::find_symbol(text, "z_2");
  std::vector<numeric::TextHit> definitions;
  for (const auto& h : uses) {
    if (numeric::defines_symbol(h)) definitions.push_back(h);
  }
  const std::string scanned = numeric::scanned_lines(text);
  r.worst = {{"eta1_coefficient_per_reading", res},
             {"z2_uses", uses_text(uses)},
             {"z2_definitions", uses_text(definitions)}};
  std::string names;
  for (const auto& n : cancelling) names += (names.empty() ? "" : ", ") + n;
  const std::string tried = std::to_string(std::size(readings)) + " readings tried";
  if (uses.empty() || !definitions.empty()) {
    // No use of z2 to read, or a definition in the text: which reading the paper means is then
    // not decided by ppfxt (it does not parse the definition's right side).
    r.verdict = Verdict::undecided;
    r.evidence =
        (uses.empty()
             ? "z2 (z_2) was not found in the scanned text (lines " + scanned + ")"
             : "the scanned text defines z2 at " + uses_text(definitions) + " ('z_2" +
                   definitions.front().after + "...'), which ppfxt does not parse into a reading") +
        "; the eta1 cross terms cancel for " + (names.empty() ? "none" : names) + " (of the " +
        tried + "); " + coefficients;
    return r;
  }
  if (cancelling.empty()) {
    // The readings tried are not every reading: that none of them cancels decides nothing
    // about the statement ("with the right reading").
    r.verdict = Verdict::undecided;
    r.evidence = "none of the " + tried +
                 " cancels the eta1 cross terms of dV/dt (another reading may); " + coefficients;
    return r;
  }
  // z2 is used and no use defines it: the statement rests on a symbol the paper leaves
  // unstated, and the reading that makes (39) work is the finding.
  const std::string undefined =
      "z2 occurs at " + uses_text(uses) + " and is defined nowhere in the scanned text (lines " +
      scanned + "; no use is followed by '=', '<', '>', 'is', 'denote(s)', '\\in', ...)";
  r.verdict = Verdict::unstated;
  r.evidence = undefined + "; the eta1 terms of dV/dt (t > t1, x_{1,f} = alpha1) cancel only for " +
               names + " (of " + tried + ")";
  r.findings.push_back(Finding{
      "(36)",
      "u1 uses z2, which is defined nowhere in the scanned text (unstated); ppfxt reads it as the "
      "reading that makes the cross terms of dV/dt cancel as (39) needs, of the " +
          tried + " only " + names,
      undefined + "; " + coefficients});
  return r;
}

}  // namespace ppfxt::symbolic
