// Remark 1 on its whole domain, 0 < p < 1 < q, 0 < tau < 1, mu1, mu2 > 0: T1 < T2, proven with
// GiNaC in the three steps of numeric/proof/remark1_margin.hpp, each a machine-checked identity:
//   A  for each entry E of (5), T2/E = (1 + l(rho-1)) rho^(-l) sin(pi l)/(pi l (1-l)) tau^(-k),
//      k = l for the split (6) entry and 1 - l for the split (7) entry (l = (1-p)/(q-p),
//      rho = mu1/mu2), from the lemmas/ templates of (5) and (8) with the one stated axiom
//      Gamma(l) Gamma(1-l) = pi/sin(pi l) (Remark 2); so ln(T2/T1) = term1 + term2 +
//      min(l, 1-l) ln(1/tau) with term1 = ln(1 + l(rho-1)) - l ln rho and
//      term2 = ln(sin(pi l)/(pi l)) - ln(1-l) (symmetric in l <-> 1-l);
//   B  term1 >= 0: it is 0 at rho = 1 and d term1/d rho = l(1-l)(rho-1)/(rho(1 + l(rho-1))),
//      whose sign is that of rho - 1 (the denominator is positive);
//   C  term2 > 0 for m = min(l, 1-l) in (0, 1/2]: with sin x >= x - x^3/6 (x >= 0, stated),
//      sin(pi m) - pi m (1-m) >= pi m^2 (1 - pi^2 m/6) > 0 since pi^2/12 < 1 (pi < 22/7);
//   and min(l, 1-l) ln(1/tau) >= 0. Hence T2/T1 > 1 everywhere; the infimum 1 is approached
//   only as m -> 0, tau -> 1 and rho -> 1 together, never attained.
// The check takes T2 as a parameter (lemmas::settling_time_classical), so a test can hand it a
// wrong (8) and see the proof fail.
#include <string>
#include <vector>

#include "lemmas/lemma1.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/claims/identities.hpp"
#include "symbolic/ginac_scalar.hpp"
#include "symbolic/radicals.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using ppfxt::numeric::ClaimResult;
using ppfxt::numeric::Verdict;

namespace {

/// Normalises the argument of every Gamma, so that the reflection axiom can be matched.
struct NormalGammaArgs : GiNaC::map_function {
  ex operator()(const ex& e) override {
    if (GiNaC::is_the_function<GiNaC::tgamma_SERIAL>(e))
      return GiNaC::tgamma(GiNaC::normal(e.op(0)));
    return e.map(*this);
  }
};

}  // namespace

SettlingSplitFn template_remark1_t2() {
  return [](const lemmas::SettlingParams<ex>& s) { return lemmas::settling_time_classical(s); };
}

ClaimResult check_remark1_proof(const SettlingSplitFn& t2_formula) {
  // 0 < l < 1, u = q - p > 0, 0 < tau < 1 as positive symbols: l = 1/(1 + lam),
  // tau = 1/(1 + om); p = 1 - l u and q = 1 + (1 - l) u give (1-p)/(q-p) = l.
  const GiNaC::possymbol lam("lam"), u("u"), om("om"), mu1("mu1"), mu2("mu2");
  const ex l = 1 / (1 + lam), tau = 1 / (1 + om);
  const lemmas::SettlingParams<ex> s{1 - l * u, 1 + (1 - l) * u, mu1, mu2, ex(0), tau};
  const ex l_n = GiNaC::normal(l), one_minus_l = GiNaC::normal(1 - l);
  const auto reflect = [&](const ex& e) {
    NormalGammaArgs normal_args;
    return normal_args(e).subs(GiNaC::tgamma(one_minus_l) ==
                               GiNaC::Pi / (GiNaC::sin(GiNaC::Pi * l_n) * GiNaC::tgamma(l_n)));
  };
  const ex t2 = t2_formula(s);
  const ex rho = mu1 / mu2;
  const ex common = (1 + l * (rho - 1)) * GiNaC::pow(rho, -l) * GiNaC::sin(GiNaC::Pi * l_n) /
                    (GiNaC::Pi * l * (1 - l));
  const ex rhs6 = common * GiNaC::pow(tau, -l);
  const ex rhs7 = common * GiNaC::pow(tau, -(1 - l));
  const ex e6 = reflect(lemmas::settling_time_lemma1_split6(s));
  const ex e7 = reflect(lemmas::settling_time_lemma1_split7(s));
  std::vector<NamedResidual> res{
      {"A: T2/E6 / (term form, tau^-l) - 1", radical_residual(t2 / e6 / rhs6 - 1)},
      {"A: T2/E7 / (term form, tau^-(1-l)) - 1", radical_residual(t2 / e7 / rhs7 - 1)}};
  // B: term1 >= 0.
  const GiNaC::possymbol r("rho"), lb("l");
  const ex term1 = GiNaC::log(1 + lb * (r - 1)) - lb * GiNaC::log(r);
  res.push_back({"B: term1 at rho = 1", GiNaC::normal(term1.subs(r == 1))});
  res.push_back(
      {"B: d term1/d rho - l(1-l)(rho-1)/(rho(1 + l(rho-1)))",
       GiNaC::normal(term1.diff(r) - lb * (1 - lb) * (r - 1) / (r * (1 + lb * (r - 1))))});
  // C: term2 > 0 for m in (0, 1/2].
  const GiNaC::possymbol m("m");
  const ex pi = GiNaC::Pi;
  res.push_back({"C: (pi m - (pi m)^3/6) - pi m (1-m) - pi m^2 (1 - pi^2 m/6)",
                 GiNaC::normal((pi * m - GiNaC::pow(pi * m, 3) / 6) - pi * m * (1 - m) -
                               pi * m * m * (1 - pi * pi * m / 6))});
  ClaimResult out = from_residuals(res, "Remark 1 on 0 < p < 1 < q, 0 < tau < 1, mu1, mu2 > 0");
  // pi < 22/7 gives pi^2 m/6 < (22/7)^2/12 < 1 for m <= 1/2.
  const GiNaC::numeric archimedes(22, 7);
  const bool bracket_positive = archimedes * archimedes / 12 < 1;
  if (!bracket_positive) out.verdict = Verdict::fails;
  if (out.verdict == Verdict::certified) {
    out.evidence =
        "proven for every 0 < p < 1 < q, 0 < tau < 1, mu1, mu2 > 0 (axioms: Gamma(l)Gamma(1-l) = "
        "pi/sin(pi l), sin x >= x - x^3/6 for x >= 0, pi < 22/7): A ln(T2/T1) = [ln(1+l(rho-1)) - "
        "l ln rho] + [ln(sin(pi l)/(pi l)) - ln(1-l)] + min(l,1-l) ln(1/tau) (GiNaC, both entries "
        "of (5)); B term1 >= 0 (0 at rho = 1, derivative l(1-l)(rho-1)/(rho(1+l(rho-1)))); C "
        "term2 >= ln(1 + m(1 - pi^2 m/6)/(1-m)) > 0 for m = min(l,1-l) <= 1/2; so T2/T1 > 1. "
        "inf T2/T1 = 1, approached as min(l,1-l) -> 0, tau -> 1, mu1/mu2 -> 1, not attained";
    out.tight = {{"infimum_T2_over_T1", 1}, {"attained", false}};
  }
  return out;
}

void register_remark1_claims(ppfxt::numeric::Registry& reg) {
  reg.add(ppfxt::numeric::ClaimSpec{
      "remark1.t1_lt_t2.proof", "Remark 1, (5), (8)",
      "T1 < T2 for every 0 < p < 1 < q, 0 < tau < 1, mu1, mu2 > 0 (a proof of the whole domain)",
      "tests/numeric/claims/identities_test.cpp:SymbolicClaims.Remark1Proof",
      [](const ppfxt::numeric::RunContext&) { return check_remark1_proof(); }});
}

}  // namespace ppfxt::symbolic
