// Lemma 7 (18) and Lemma 8 (19), (20): the numeric claims sample and certify cancellation-free
// forms of the printed expressions (lemmas/lemma7.hpp, lemmas/lemma8.hpp); these claims prove,
// with GiNaC, that each form equals the printed one for every real argument:
//   positive argument  the difference vanishes by radical_residual (symbolic/radicals.hpp); for
//                      (20) after the one stated axiom atan(y) = pi/2 - atan(1/y), y > 0;
//   negative argument  both forms are even: f(-s) - f(s) normalises to 0 (with atan odd);
//   zero               both forms are 0 there.
// Each check takes the two forms as parameters (the lemmas/ templates when registered), so the
// tests can hand it a wrong stable form and see it fail.
#include <string>
#include <vector>

#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "numeric/claims/identities.hpp"
#include "symbolic/ginac_scalar.hpp"
#include "symbolic/radicals.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using ppfxt::numeric::ClaimResult;

namespace {

const char* const kTestFile = "tests/numeric/claims/identities_test.cpp:";

/// atan(-x) = -atan(x): GiNaC pulls the sign out of numeric arguments only.
struct OddAtan : GiNaC::map_function {
  ex operator()(const ex& e) override {
    const ex m = e.map(*this);
    if (GiNaC::is_the_function<GiNaC::atan_SERIAL>(m)) {
      const ex arg = m.op(0);
      if (GiNaC::is_a<GiNaC::mul>(arg)) {
        const ex c = arg.op(arg.nops() - 1);  // GiNaC keeps the numeric coefficient last
        if (GiNaC::is_a<GiNaC::numeric>(c) && GiNaC::ex_to<GiNaC::numeric>(c).is_negative()) {
          return -GiNaC::atan(-arg);
        }
      }
    }
    return m;
  }
};

/// A residual that GiNaC cannot even form (a form undefined at the point) is a failure, named.
NamedResidual residual_or_undefined(const std::string& name, const std::function<ex()>& r) {
  try {
    return {name, r()};
  } catch (const std::exception& e) {
    return {name, GiNaC::symbol(std::string("undefined: ") + e.what())};
  }
}

/// The residuals of "stable = printed" for a form in one real argument x (other arguments
/// positive symbols bound in the callables): x > 0 (after `axiom` on the printed side), evenness
/// of both forms (with atan odd), and x = 0.
std::vector<NamedResidual> one_argument_residuals(const std::function<ex(const ex&)>& stable,
                                                  const std::function<ex(const ex&)>& printed,
                                                  const std::function<ex(const ex&)>& axiom) {
  const GiNaC::possymbol s("s");
  OddAtan odd;
  return {residual_or_undefined("x > 0: stable - printed",
                                [&] { return radical_residual(stable(s) - axiom(printed(s))); }),
          residual_or_undefined("stable even",
                                [&] { return GiNaC::normal(odd(stable(-s) - stable(s))); }),
          residual_or_undefined("printed even",
                                [&] { return GiNaC::normal(odd(printed(-s) - printed(s))); }),
          residual_or_undefined("x = 0: stable", [&] { return GiNaC::normal(stable(ex(0))); }),
          residual_or_undefined("x = 0: printed", [&] { return GiNaC::normal(printed(ex(0))); })};
}

ex no_axiom(const ex& e) { return e; }

}  // namespace

ClaimResult check_lemma7_stable_form(const GapFn3& stable, const GapFn3& printed) {
  const GiNaC::possymbol delta("delta"), eps("eps");
  return from_residuals(
      one_argument_residuals([&](const ex& w) { return stable(w, delta, eps); },
                             [&](const ex& w) { return printed(w, delta, eps); }, no_axiom),
      "lemma7_gap against the printed (18), w real, delta, eps > 0");
}

ClaimResult check_lemma8_sqrt_stable_form(const GapFn2& stable, const GapFn2& printed) {
  const GiNaC::possymbol dv("dv");
  return from_residuals(
      one_argument_residuals([&](const ex& v) { return stable(v, dv); },
                             [&](const ex& v) { return printed(v, dv); }, no_axiom),
      "lemma8_sqrt_gap against the printed (19), v real, dv > 0");
}

ClaimResult check_lemma8_atan_stable_form(const GapFn2& stable, const GapFn2& printed) {
  const GiNaC::possymbol dv("dv");
  // The stated axiom, used for a positive argument only: atan(y) = pi/2 - atan(1/y), y > 0.
  const auto reflect = [](const ex& e) {
    return e.subs(GiNaC::atan(GiNaC::wild(0)) == GiNaC::Pi / 2 - GiNaC::atan(1 / GiNaC::wild(0)));
  };
  ClaimResult r = from_residuals(
      one_argument_residuals([&](const ex& v) { return stable(v, dv); },
                             [&](const ex& v) { return printed(v, dv); }, reflect),
      "lemma8_atan_gap against the printed (20), v real, dv > 0, with atan(y) = pi/2 - atan(1/y) "
      "for y > 0 as the one axiom");
  return r;
}

void register_stable_form_claims(ppfxt::numeric::Registry& reg) {
  using ppfxt::numeric::ClaimSpec;
  using ppfxt::numeric::RunContext;
  reg.add(ClaimSpec{
      "lemma7.stable_form", "Lemma 7, (18)",
      "the cancellation-free |w| x/(1 + sqrt(1-x)), x = eps^2 delta^2/((w^2+eps^2)(w^2+delta^2)), "
      "that lemma7.bound samples and certifies equals the printed middle term of (18)",
      std::string(kTestFile) + "SymbolicClaims.StableFormsEqualPrinted", [](const RunContext&) {
        return check_lemma7_stable_form(
            [](const ex& w, const ex& d, const ex& e) { return lemmas::lemma7_gap(w, d, e); },
            [](const ex& w, const ex& d, const ex& e) {
              return lemmas::lemma7_gap_as_printed(w, d, e);
            });
      }});
  reg.add(ClaimSpec{
      "lemma8.sqrt_stable_form", "Lemma 8, (19)",
      "the cancellation-free |v| x/(1 + sqrt(1-x)), x = dv^4/(v^4+v^2 dv^2+dv^4), that "
      "lemma8.sqrt_bound samples and certifies equals the printed middle term of (19)",
      std::string(kTestFile) + "SymbolicClaims.StableFormsEqualPrinted", [](const RunContext&) {
        return check_lemma8_sqrt_stable_form(
            [](const ex& v, const ex& d) { return lemmas::lemma8_sqrt_gap(v, d); },
            [](const ex& v, const ex& d) { return lemmas::lemma8_sqrt_gap_as_printed(v, d); });
      }});
  reg.add(ClaimSpec{
      "lemma8.atan_stable_form", "Lemma 8, (20)",
      "the cancellation-free (2/pi)|v| atan(dv/|v|) that lemma8.atan_bound samples and certifies "
      "equals the printed middle term |v| - (2/pi) v atan(v/dv) of (20)",
      std::string(kTestFile) + "SymbolicClaims.StableFormsEqualPrinted", [](const RunContext&) {
        return check_lemma8_atan_stable_form(
            [](const ex& v, const ex& d) { return lemmas::lemma8_atan_gap(v, d); },
            [](const ex& v, const ex& d) { return lemmas::lemma8_atan_gap_as_printed(v, d); });
      }});
}

}  // namespace ppfxt::symbolic
