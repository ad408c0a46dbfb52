// numeric/claims/identities.hpp: every symbolic claim gets the verdict its computation gives, and
// each checker fails on a case where it must: every check is handed a deliberately wrong identity
// (a changed coefficient, a wrong constant, a wrong chain rule, ...) and must not certify it.
#include "numeric/claims/identities.hpp"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>

#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/ginac_scalar.hpp"

namespace ppfxt::symbolic {
namespace {

using GiNaC::ex;
using lemmas::PfSide, lemmas::PfVariant, lemmas::UbfVariant;
using ppfxt::numeric::ClaimResult, ppfxt::numeric::Verdict;

const ppfxt::numeric::Registry& registry() {
  static const ppfxt::numeric::Registry reg = [] {
    ppfxt::numeric::Registry r;
    register_symbolic_claims(r);
    return r;
  }();
  return reg;
}

/// The record of one claim, run once per test process (ctest runs each test in a process of its
/// own: running only the claims a test asks for keeps each process short).
const ppfxt::numeric::ClaimRecord& result(const std::string& id) {
  static std::map<std::string, ppfxt::numeric::ClaimRecord> cache;
  const auto it = cache.find(id);
  if (it != cache.end()) return it->second;
  for (const auto& spec : registry().specs()) {
    if (spec.id == id) {
      return cache.emplace(id, ppfxt::numeric::Registry::run_one(spec, {})).first->second;
    }
  }
  throw std::invalid_argument("no symbolic claim " + id);
}

Verdict verdict(const std::string& id) { return result(id).verdict(); }

TEST(SymbolicClaims, EveryClaimNamesAnExistingTestAndPrintsItsEvidence) {
  for (const auto& spec : registry().specs()) {
    const auto& id = spec.id;
    const auto& rec = result(id);
    // A test beside this one (ClaimTests.EveryClaimNamesATestThatExists checks it exists).
    EXPECT_EQ(rec.spec->test.rfind("tests/numeric/claims/identities", 0), 0u) << id;
    std::printf("%-32s %-10s %s\n", id.c_str(),
                std::string(ppfxt::numeric::verdict_name(rec.verdict())).c_str(),
                rec.result.evidence.substr(0, 160).c_str());
  }
}

TEST(SymbolicClaims, Phi2IsPhi1TimesDerivative) {
  EXPECT_EQ(verdict("sym.phi2_eq_phi1_dphi1"), Verdict::certified);
  // A changed coefficient of mu_f^2 sig^2 in (34) fails.
  Phi2Coefficients wrong_sq;
  wrong_sq.c_sq = 1;
  EXPECT_EQ(check_phi2(wrong_sq).verdict, Verdict::fails);
  // sgn coefficient 1 instead of 1/2: the two halves are -1/2 and +1/2, which a summed residual
  // would cancel; each half must be zero on its own.
  Phi2Coefficients wrong_sgn;
  wrong_sgn.c_sgn = 1;
  const ClaimResult r = check_phi2(wrong_sgn);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_EQ(r.witness["residuals"].size(), 2u);
}

TEST(SymbolicClaims, PfConstants) {
  EXPECT_EQ(verdict("pf.constants"), Verdict::certified);
  // A wrong c_3 (2/(e^2b + 1) for 2/(e^2b - 1)) fails.
  const auto printed = printed_pf_constants();
  const PfConstantFn wrong = [&](PfVariant v, const ex& b) {
    return v == PfVariant::coth ? 2 / (GiNaC::exp(2 * b) + 1) : printed(v, b);
  };
  EXPECT_EQ(check_pf_constants(wrong).verdict, Verdict::fails);
}

TEST(SymbolicClaims, PfBoundaryAndContinuity) {
  for (PfVariant v : all_pf_variants()) {
    for (const char* side : {"lower", "upper"}) {
      const std::string id =
          std::string("pf.") + std::string(lemmas::pf_name(v)) + "." + side + ".boundary";
      const bool misprint = v == PfVariant::coth && std::string(side) == "upper";
      EXPECT_EQ(verdict(id), misprint ? Verdict::misprint : Verdict::certified) << id;
    }
  }
  const auto& rec = result("pf.coth.upper.boundary");
  ASSERT_EQ(rec.result.findings.size(), 1u);
  EXPECT_EQ(rec.result.findings[0].source, "(28)");
  // The correct form is continuous up to the stated order (no failing order: -1) ...
  std::string ev;
  EXPECT_EQ(pf_continuity_failure(PfVariant::sech, PfSide::lower, false, 2, &ev), -1) << ev;
  // ... and the checker fails where it must: a form off by (Ts - t) reaches K_inf at Ts, but
  // only polynomially, not with the exponential flatness that makes every derivative vanish:
  // the checker reports the first order it cannot show (here order 0).
  const auto& s = syms();
  const ex kinked = pf_stable(PfVariant::sech, PfSide::lower, false) + s.tau;
  EXPECT_EQ(pf_continuity_failure_of(kinked, PfVariant::sech, PfSide::lower, false, 2, &ev), 0)
      << ev;
  PfForms f = derivation_pf_forms();
  f.stable = [](PfVariant v, PfSide side, bool as_printed) {
    return pf_stable(v, side, as_printed) + syms().tau;
  };
  // That is the limit argument not closing, not a discontinuity shown: undecided, not fails.
  EXPECT_EQ(check_pf_boundary(PfVariant::exp, PfSide::upper, f).verdict, Verdict::undecided);
  // A start value off by Delta fails, with the point where Arb balls show K(0) - target != 0.
  PfForms g = derivation_pf_forms();
  g.tmpl = [](PfVariant v, PfSide side, bool as_printed) {
    return pf_template(v, side, as_printed) + syms().delta_l;
  };
  const ClaimResult off = check_pf_boundary(PfVariant::csch, PfSide::lower, g);
  EXPECT_EQ(off.verdict, Verdict::fails);
  EXPECT_FALSE(off.witness["start_point"]["point"].empty()) << off.witness.dump();
  // The (28) misprint is shown at a point with b_l != b_u.
  EXPECT_FALSE(rec.result.witness["as_printed_start_point"]["point"].empty());
  // Its sentence is computed: the residual vanishes at b_l = b_u (GiNaC, b_l := b_u), and the
  // Arb value and point printed are the witness's.
  const auto& f28 = rec.result.findings[0];
  EXPECT_NE(f28.what.find("vanishes at b_l = b_u (GiNaC: with b_l := b_u it normalises to 0)"),
            std::string::npos)
      << f28.what;
  EXPECT_EQ(f28.what.find("unless b_l = b_u"), std::string::npos) << f28.what;
  const auto& w28 = rec.result.witness["as_printed_start_point"];
  EXPECT_NE(f28.what.find(w28["value"].get<std::string>() + " at " + w28["point"].dump()),
            std::string::npos)
      << f28.what;
  // A printed form off by Delta as well: its residual does not vanish at b_l = b_u, and the
  // sentence says so.
  PfForms h = derivation_pf_forms();
  h.tmpl = [](PfVariant v, PfSide side, bool as_printed) {
    return pf_template(v, side, as_printed) + (as_printed ? ex(syms().delta_l) : ex(0));
  };
  const ClaimResult both = check_pf_boundary(PfVariant::coth, PfSide::upper, h);
  EXPECT_EQ(both.verdict, Verdict::misprint) << both.evidence;
  ASSERT_EQ(both.findings.size(), 1u);
  EXPECT_NE(both.findings[0].what.find("is nonzero even at b_l = b_u"), std::string::npos)
      << both.findings[0].what;
  EXPECT_EQ(both.findings[0].what.find("vanishes at b_l = b_u"), std::string::npos);
}

TEST(SymbolicClaims, ANonzeroResidualIsACounterexampleOnlyWithAWitnessPoint) {
  // Identities true for x, y > 0 that GiNaC's normal() leaves nonzero (symbolic exponents,
  // radicals): no point shows them nonzero, so undecided, never fails.
  const GiNaC::possymbol x("x"), y("y"), a("a");
  const GiNaC::realsymbol r("r");  // r > 0 in the claim: the witness points are positive
  const ex powers = GiNaC::pow(x * y, a) - GiNaC::pow(x, a) * GiNaC::pow(y, a);
  const ex root = GiNaC::sqrt(GiNaC::pow(r, 2)) - r;
  const ex nested = GiNaC::pow(GiNaC::pow(r, 2), a) - GiNaC::pow(r, 2 * a);
  for (const ex& e : {powers, root, nested}) {
    ASSERT_FALSE(GiNaC::normal(e).is_zero()) << e;  // GiNaC cannot close it
    const ClaimResult u = from_residuals({{"true identity", GiNaC::normal(e)}}, "probe");
    EXPECT_EQ(u.verdict, Verdict::undecided) << u.evidence;
    EXPECT_TRUE(u.witness.is_null());
  }
  // A wrong identity fails, with the point and the ball that excludes 0 printed.
  const ex wrong = GiNaC::pow(x * y, a) - GiNaC::pow(x, a) * GiNaC::pow(y, a + 1);
  const ClaimResult f = from_residuals({{"wrong identity", GiNaC::normal(wrong)}}, "probe");
  EXPECT_EQ(f.verdict, Verdict::fails) << f.evidence;
  const nlohmann::json& w = f.witness["points"]["wrong identity"];
  ASSERT_FALSE(w.is_null());
  for (const char* sym : {"x", "y", "a"}) EXPECT_TRUE(w["point"].contains(sym)) << w.dump();
  EXPECT_NE(f.evidence.find(w["value"].get<std::string>()), std::string::npos) << f.evidence;
  // The ball at the printed point excludes 0: re-evaluated here from the printed values.
  GiNaC::exmap at;
  for (const auto& [name, sym] : std::map<std::string, ex>{{"x", x}, {"y", y}, {"a", a}}) {
    const GiNaC::numeric q(w["point"][name].get<std::string>().c_str());
    at[sym] = q;
  }
  const std::optional<Ball> v = enclose(wrong.subs(at));
  ASSERT_TRUE(v.has_value());
  EXPECT_FALSE(v->contains_zero());
}

TEST(SymbolicClaims, GeneratedFormEqualsTemplate) {
  EXPECT_EQ(verdict("pf.generated_form"), Verdict::certified);
  // The derivative of the sech lower form doubled: one identity of 16 fails.
  PfForms f = derivation_pf_forms();
  f.stable_dt = [](PfVariant v, PfSide side, bool as_printed) {
    const ex d = pf_stable_dt(v, side, as_printed);
    return v == PfVariant::sech && side == PfSide::lower ? 2 * d : d;
  };
  const ClaimResult r = check_pf_generated_form(f);
  EXPECT_EQ(r.verdict, Verdict::fails);
  EXPECT_EQ(r.witness["residuals"].size(), 1u);
}

TEST(SymbolicClaims, EtaChainRule) {
  EXPECT_EQ(verdict("sym.eta_chain_rule"), Verdict::certified);
  // A chain rule that forgets the dK/dt part (eta2 = 0) fails.
  const UbfLayerFn wrong = [](UbfVariant u) {
    UbfLayer l = ubf_layer(u);
    l.eta2 = 0;
    return l;
  };
  EXPECT_EQ(check_eta_chain_rule(wrong).verdict, Verdict::fails);
}

TEST(SymbolicClaims, Ubf30OfUbf29) {
  EXPECT_EQ(verdict("ubf.ubf30_of_ubf29"), Verdict::certified);
  // (30) without its factor 1/2 on the barrier terms fails.
  const auto tmpl = template_ubf_z1();
  const UbfZ1Fn wrong = [&](UbfVariant u, const ex& e1, const ex& sl, const ex& su) {
    const ex z = tmpl(u, e1, sl, su);
    return u == UbfVariant::ubf30 ? 2 * z - e1 : z;
  };
  EXPECT_EQ(check_ubf30_of_ubf29(wrong).verdict, Verdict::fails);
}

TEST(SymbolicClaims, Lemma3Derivative) {
  const Verdict v = verdict("lemma3.Ia_derivative");
  EXPECT_TRUE(v == Verdict::certified || v == Verdict::holds);
  EXPECT_TRUE(lemma3_derivative_residual(2).is_zero());
  EXPECT_TRUE(lemma3_derivative_residual(4).is_zero());
  // I_a with its atan sum scaled by 1 + 1e-6: fails (exactly for a = 2, at 60 digits for a = 5).
  const auto ia = template_lemma3_ia();
  const IaFn wrong = [&](int a, const ex& x) {
    return ia(a, x) + GiNaC::numeric(1, 1000000) * GiNaC::atan(x);
  };
  EXPECT_EQ(check_lemma3_derivative(wrong, 2).verdict, Verdict::fails);
  const IaFn wrong5 = [&](int a, const ex& x) {
    return a == 5 ? ia(a, x) + GiNaC::numeric(1, 1000000) * GiNaC::atan(x) : ia(a, x);
  };
  EXPECT_EQ(check_lemma3_derivative(wrong5, 5).verdict, Verdict::fails);
}

TEST(SymbolicClaims, Lemma3DerivativeReportIsTheSameEveryRun) {
  // The 60-digit residual's trailing digits follow GiNaC's term order (memory addresses): the
  // report states the decade it lies below, so two runs print the same evidence.
  const ClaimResult a = check_lemma3_derivative();
  const ClaimResult b = check_lemma3_derivative();
  EXPECT_EQ(a.evidence, b.evidence);
  EXPECT_EQ(a.worst, b.worst);
}

TEST(SymbolicClaims, Lemma3WithA2IsLemma2) {
  EXPECT_EQ(verdict("lemma3.a2_is_lemma2"), Verdict::certified);
  Lemma3A2Forms wrong = template_lemma3_a2();
  const auto t3 = wrong.t3;
  wrong.t3 = [t3](const lemmas::SettlingParams<ex>& sp) { return t3(sp) * 2; };
  const ClaimResult r = check_lemma3_a2_is_lemma2(wrong);
  EXPECT_EQ(r.verdict, Verdict::fails);
  EXPECT_EQ(r.witness["residuals"].size(), 1u);
}

TEST(SymbolicClaims, Remark1Proof) {
  EXPECT_EQ(verdict("remark1.t1_lt_t2.proof"), Verdict::certified)
      << result("remark1.t1_lt_t2.proof").result.evidence;
  // (8) with tau mu2 (q - 1) replaced by tau mu2 q: step A fails.
  const SettlingSplitFn wrong = [](const lemmas::SettlingParams<ex>& s) {
    return 1 / (s.tau * s.mu1 * (1 - s.p)) + 1 / (s.tau * s.mu2 * s.q);
  };
  const ClaimResult r = check_remark1_proof(wrong);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
}

TEST(SymbolicClaims, StableFormsEqualPrinted) {
  for (const char* id :
       {"lemma7.stable_form", "lemma8.sqrt_stable_form", "lemma8.atan_stable_form"}) {
    EXPECT_EQ(verdict(id), Verdict::certified) << result(id).result.evidence;
  }
  // A cancellation-free form with a wrong denominator (2 + sqrt(1 - x)) fails, for each lemma.
  const GapFn3 printed7 = [](const ex& w, const ex& d, const ex& e) {
    return lemmas::lemma7_gap_as_printed(w, d, e);
  };
  const GapFn3 wrong7 = [](const ex& w, const ex& d, const ex& e) {
    const ex w2 = w * w, D = (w2 + e * e) * (w2 + d * d);
    return GiNaC::abs(w) * (e * e * d * d / D) / (2 + GiNaC::sqrt(w2 * (w2 + d * d + e * e) / D));
  };
  EXPECT_EQ(check_lemma7_stable_form(wrong7, printed7).verdict, Verdict::fails);
  const GapFn2 printed8 = [](const ex& v, const ex& d) {
    return lemmas::lemma8_sqrt_gap_as_printed(v, d);
  };
  const GapFn2 wrong8 = [](const ex& v, const ex& d) {
    return lemmas::lemma8_sqrt_gap(v, 2 * d) / 2;
  };
  EXPECT_EQ(check_lemma8_sqrt_stable_form(wrong8, printed8).verdict, Verdict::fails);
  const GapFn2 printed8a = [](const ex& v, const ex& d) {
    return lemmas::lemma8_atan_gap_as_printed(v, d);
  };
  const GapFn2 wrong8a = [](const ex& v, const ex& d) {
    return 2 / GiNaC::Pi * GiNaC::abs(v) * GiNaC::atan(2 * d / GiNaC::abs(v));
  };
  EXPECT_EQ(check_lemma8_atan_stable_form(wrong8a, printed8a).verdict, Verdict::fails);
}

TEST(SymbolicClaims, Eta1Positive) {
  for (const char* u : {"ubf29", "ubf30", "ppc"}) {
    EXPECT_EQ(verdict(std::string("ubf.") + u + ".eta1_positive"), Verdict::certified) << u;
  }
  // A barrier with the wrong sign on the lower term is caught.
  const auto& s = syms();
  const ex wrong = s.c1 / GiNaC::pow(s.sl, s.m) + s.c2 / GiNaC::pow(s.su, s.n);
  EXPECT_FALSE(eta1_nonpositive_terms(wrong).empty());
  const ClaimResult r = check_eta1_positive(wrong);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;  // with a point where eta1 <= 0
  EXPECT_FALSE(r.witness["point"].is_null()) << r.witness.dump();
}

TEST(SymbolicClaims, ControlLawZ2Reading) {
  // z2 is never defined: the reading is the paper's unstated assumption, not a misprint.
  EXPECT_EQ(verdict("control.z2_reading"), Verdict::unstated);
  const auto& c = control_symbols();
  EXPECT_TRUE(control_cross_terms(c.w1 + c.zeta1).is_zero());
  // The other readings leave a residual: eta1 w2 zeta1 for z2 := w1, eta1 w2 w1 for zeta1.
  EXPECT_TRUE((control_cross_terms(c.w1) - c.w2 * c.zeta1).expand().is_zero());
  EXPECT_TRUE((control_cross_terms(c.zeta1) - c.w2 * c.w1).expand().is_zero());
  const auto& rec = result("control.z2_reading");
  ASSERT_EQ(rec.result.findings.size(), 1u);
  EXPECT_EQ(rec.result.findings[0].source, "(36)");
  // The finding names the reading the computation found, not a fixed text.
  EXPECT_NE(rec.result.findings[0].what.find("z2 := z1 = w1 + zeta1"), std::string::npos);
  EXPECT_EQ(rec.result.findings[0].what.find("z2 := w1,"), std::string::npos);
  EXPECT_NE(rec.result.findings[0].what.find("unstated"), std::string::npos);
  // A dV/dt with an extra eta1 w1 w2 term (a wrong compensator) cancels for none of the
  // readings tried: that decides nothing about the others, so undecided.
  const ClaimResult wrong = check_z2_reading(control_vdot() + c.eta1 * c.w1 * c.w2);
  EXPECT_EQ(wrong.verdict, Verdict::undecided) << wrong.evidence;
  EXPECT_TRUE(wrong.findings.empty());
  // With an extra -eta1 w2 zeta1 the cross terms are eta1 w2 (w1 - z2): the cancelling reading
  // moves to z2 := w1, and the finding with it.
  const ClaimResult moved = check_z2_reading(control_vdot() - c.eta1 * c.w2 * c.zeta1);
  EXPECT_EQ(moved.verdict, Verdict::unstated) << moved.evidence;
  ASSERT_EQ(moved.findings.size(), 1u);
  EXPECT_EQ(moved.findings[0].what.find("z2 := z1 = w1 + zeta1"), std::string::npos);
  EXPECT_NE(moved.findings[0].what.find("z2 := w1"), std::string::npos);
}

TEST(SymbolicClaims, ControlLawZ2SentenceFollowsTheTextSearch) {
  // The paper's excerpt uses z2 once, in (36) (line 375), and defines it nowhere.
  const auto& rec = result("control.z2_reading");
  ASSERT_EQ(rec.result.findings.size(), 1u);
  const auto& f = rec.result.findings[0];
  EXPECT_NE(f.what.find("defined nowhere in the scanned text"), std::string::npos) << f.what;
  EXPECT_EQ(f.what.find("the paper never defines"), std::string::npos) << f.what;
  EXPECT_NE(f.evidence.find("line 375 (36)"), std::string::npos) << f.evidence;
  // The evidence is a sentence with each reading's coefficient, not a JSON object.
  EXPECT_NE(f.evidence.front(), '{') << f.evidence;
  EXPECT_NE(f.evidence.find("z2 := z1 = w1 + zeta1: 0;"), std::string::npos) << f.evidence;
  // A text that defines z2: the sentence follows the search, undecided and no finding.
  const std::vector<numeric::PaperChunk> defining = {
      {370, 35,
       "where ${z_2} = {w_1} + {\\zeta _1}$ and\n\\begin{equation}\nu = {\\eta _1}{z_2}\n"
       "\\end{equation}"}};
  const ClaimResult d = check_z2_reading(control_vdot(), defining);
  EXPECT_EQ(d.verdict, Verdict::undecided) << d.evidence;
  EXPECT_TRUE(d.findings.empty());
  EXPECT_NE(d.evidence.find("defines z2 at line 370"), std::string::npos) << d.evidence;
  EXPECT_EQ(d.evidence.find("defined nowhere"), std::string::npos) << d.evidence;
  // A text without z2: nothing to read, undecided.
  const std::vector<numeric::PaperChunk> none = {{1, 0, "no such symbol here"}};
  const ClaimResult n = check_z2_reading(control_vdot(), none);
  EXPECT_EQ(n.verdict, Verdict::undecided) << n.evidence;
  EXPECT_NE(n.evidence.find("was not found in the scanned text (lines 1)"), std::string::npos)
      << n.evidence;
  // A use that does not define it, in another text: unstated, and the lines are that text's.
  const std::vector<numeric::PaperChunk> used = {
      {10, 2, "\\begin{equation}\nu = {\\eta _1}{z_2}\n\\end{equation}"}};
  const ClaimResult u = check_z2_reading(control_vdot(), used);
  EXPECT_EQ(u.verdict, Verdict::unstated) << u.evidence;
  ASSERT_EQ(u.findings.size(), 1u);
  EXPECT_NE(u.findings[0].evidence.find("z2 occurs at line 11 (3)"), std::string::npos)
      << u.findings[0].evidence;
  EXPECT_NE(u.findings[0].evidence.find("(lines 10-12"), std::string::npos)
      << u.findings[0].evidence;
}

}  // namespace
}  // namespace ppfxt::symbolic
