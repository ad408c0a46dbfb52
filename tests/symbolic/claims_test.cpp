// symbolic/claims.hpp: every symbolic claim gets the verdict its computation gives, and each
// checker fails on a case where it must (a wrong identity is not certified).
#include "symbolic/claims.hpp"

#include <gtest/gtest.h>

#include <map>

#include "symbolic/derivation.hpp"

namespace ppfxt::symbolic {
namespace {

using GiNaC::ex;
using lemmas::PfSide;
using lemmas::PfVariant;
using ppfxt::numeric::Verdict;

std::map<std::string, ppfxt::numeric::ClaimRecord> run_all() {
  static ppfxt::numeric::Registry reg;
  static bool once = false;
  if (!once) {
    register_symbolic_claims(reg);
    once = true;
  }
  std::map<std::string, ppfxt::numeric::ClaimRecord> out;
  for (auto& r : reg.run(ppfxt::numeric::RunContext{})) out[r.spec->id] = r;
  return out;
}

const std::map<std::string, ppfxt::numeric::ClaimRecord>& results() {
  static const auto r = run_all();
  return r;
}

Verdict verdict(const std::string& id) {
  const auto it = results().find(id);
  EXPECT_NE(it, results().end()) << id;
  return it == results().end() ? Verdict::fails : it->second.result.verdict;
}

TEST(SymbolicClaims, EveryClaimNamesAnExistingTestAndPrintsItsEvidence) {
  for (const auto& [id, rec] : results()) {
    EXPECT_EQ(rec.spec->test.rfind("tests/symbolic/claims_test.cpp:", 0), 0u) << id;
    std::printf("%-32s %-10s %s\n", id.c_str(),
                std::string(ppfxt::numeric::verdict_name(rec.result.verdict)).c_str(),
                rec.result.evidence.substr(0, 160).c_str());
  }
}

TEST(SymbolicClaims, Phi2IsPhi1TimesDerivative) {
  EXPECT_EQ(verdict("sym.phi2_eq_phi1_dphi1"), Verdict::certified);
}

TEST(SymbolicClaims, PfConstants) { EXPECT_EQ(verdict("pf.constants"), Verdict::certified); }

TEST(SymbolicClaims, PfBoundaryAndContinuity) {
  for (PfVariant v : all_pf_variants()) {
    for (const char* side : {"lower", "upper"}) {
      const std::string id =
          std::string("pf.") + std::string(lemmas::pf_name(v)) + "." + side + ".boundary";
      const bool misprint = v == PfVariant::coth && std::string(side) == "upper";
      EXPECT_EQ(verdict(id), misprint ? Verdict::misprint : Verdict::certified) << id;
    }
  }
  const auto& rec = results().at("pf.coth.upper.boundary");
  ASSERT_EQ(rec.result.findings.size(), 1u);
  EXPECT_EQ(rec.result.findings[0].source, "(28)");
  // The continuity checker fails where it must: K itself does not tend to 0 (K_inf kept).
  std::string ev;
  EXPECT_EQ(pf_continuity_failure(PfVariant::sech, PfSide::lower, false, 2, &ev), -1) << ev;
}

TEST(SymbolicClaims, GeneratedFormEqualsTemplate) {
  EXPECT_EQ(verdict("pf.generated_form"), Verdict::certified);
}

TEST(SymbolicClaims, EtaChainRule) { EXPECT_EQ(verdict("sym.eta_chain_rule"), Verdict::certified); }

TEST(SymbolicClaims, Ubf30OfUbf29) { EXPECT_EQ(verdict("ubf.ubf30_of_ubf29"), Verdict::certified); }

TEST(SymbolicClaims, Lemma3Derivative) {
  const Verdict v = verdict("lemma3.Ia_derivative");
  EXPECT_TRUE(v == Verdict::certified || v == Verdict::holds);
  EXPECT_TRUE(lemma3_derivative_residual(2).is_zero());
  EXPECT_TRUE(lemma3_derivative_residual(4).is_zero());
}

TEST(SymbolicClaims, Lemma3WithA2IsLemma2) {
  EXPECT_EQ(verdict("lemma3.a2_is_lemma2"), Verdict::certified);
}

TEST(SymbolicClaims, Eta1Positive) {
  for (const char* u : {"ubf29", "ubf30", "ppc"}) {
    EXPECT_EQ(verdict(std::string("ubf.") + u + ".eta1_positive"), Verdict::certified) << u;
  }
  // A barrier with the wrong sign on the lower term is caught.
  const auto& s = syms();
  const ex wrong = s.c1 / GiNaC::pow(s.sl, s.m) + s.c2 / GiNaC::pow(s.su, s.n);
  EXPECT_FALSE(eta1_nonpositive_terms(wrong).empty());
}

TEST(SymbolicClaims, ControlLawZ2Reading) {
  EXPECT_EQ(verdict("control.z2_reading"), Verdict::misprint);
  const auto& c = control_symbols();
  EXPECT_TRUE(control_cross_terms(c.w1 + c.zeta1).is_zero());
  // The other readings leave a residual: eta1 w2 zeta1 for z2 := w1, eta1 w2 w1 for zeta1.
  EXPECT_TRUE((control_cross_terms(c.w1) - c.w2 * c.zeta1).expand().is_zero());
  EXPECT_TRUE((control_cross_terms(c.zeta1) - c.w2 * c.w1).expand().is_zero());
  const auto& rec = results().at("control.z2_reading");
  ASSERT_EQ(rec.result.findings.size(), 1u);
  EXPECT_EQ(rec.result.findings[0].source, "(36)");
}

}  // namespace
}  // namespace ppfxt::symbolic
