// Tests of numeric/claims/theorem1_proof.hpp: the located mu3 of (39) against the known values of
// tools/theorem1_mu3.py (mpmath, 30 digits), and each checker on a case where it must fail.
#include "numeric/claims/theorem1_proof.hpp"

#include <cmath>
#include <string>

#include <fmt/core.h>
#include <gtest/gtest.h>

namespace ppfxt::numeric::theorem1 {
namespace {

// python3 tools/theorem1_mu3.py (Sim I / II gains, dbar1 = 0.3):
constexpr double kSupPBracket = 0.0200367290866388654;      // k11 sup of the Lemma 7 gap
constexpr double kSupOmegaBracket = 0.0140639873329887773;  // dbar1 sup gap + sup over Om
constexpr double kSupTotal = 0.0341007164196276427;
constexpr double kMu3Young = 0.103544829758177264;
constexpr double kMu2Corrected = 0.0174059581260479208;
/// The located supremum is a maximiser's value: within 1e-6 relative of the true one.
constexpr double kSupRel = 1e-6;

RunContext ctx_for(const char* id) {
  RunContext c;
  return c.for_claim(id);
}

TEST(Theorem1Proof, LocatedSupremaMatchMpmath) {
  const LawCase c = scenario_cases().at(0);
  EXPECT_NEAR(locate_sup(c, Bracket::p_terms, lemmas::Bound39Form::corrected, 1, 2000).value,
              kSupPBracket, kSupRel * kSupPBracket);
  EXPECT_NEAR(locate_sup(c, Bracket::omega_terms, lemmas::Bound39Form::corrected, 1, 2000).value,
              kSupOmegaBracket, kSupRel * kSupOmegaBracket);
  EXPECT_NEAR(mu3_39(c, 1), kSupTotal, kSupRel * kSupTotal);
  EXPECT_NEAR(mu3_young(c, Bracket::all), kMu3Young, 1e-15);
  EXPECT_NEAR(rates_40(c, kSupTotal, 0.5).mu2, kMu2Corrected, 1e-15);
}

TEST(Theorem1Proof, BracketFailsWithWrongCoefficient) {
  const auto& cases = scenario_cases();
  const auto ctx = ctx_for("theorem1.test.bracket");
  EXPECT_EQ(check_bracket(ctx, Bracket::p_terms, cases, 2, 300).verdict, Verdict::holds);
  // k11 instead of k11 p/(1+p) on |w1|^(1+p): more than Young gives, the corrected form fails.
  CoefficientScale k;
  k.cp[lemmas::kW1] = (1 + 0.6) / 0.6;
  const auto bad = check_bracket(ctx, Bracket::p_terms, cases, 2, 300, k);
  EXPECT_EQ(bad.verdict, Verdict::fails);
  EXPECT_FALSE(bad.witness.is_null());
  // The printed Omega bracket: no finite mu3 for lambda3 = 0.1 < q/(1+q).
  const auto om = check_bracket(ctx, Bracket::omega_terms, cases, 2, 300);
  EXPECT_EQ(om.verdict, Verdict::misprint);
  EXPECT_NEAR(om.witness["growth"]["exponent"].get<double>(), 1 + 5.0 / 3, 1e-3);
  ASSERT_EQ(om.findings.size(), 1u);
}

// The (39) finding is built from what was computed: which gains, whether the paper gives their
// lambda3 (it does not: the scenario assumes 0.1), and the growth as a sentence with its numbers.
TEST(Theorem1Proof, OmegaFindingStatesItsNumbersAndTheirSource) {
  const auto om = check_bracket(ctx_for("theorem1.test.bracket"), Bracket::omega_terms,
                                scenario_cases(), 2, 300);
  ASSERT_EQ(om.findings.size(), 1u);
  const auto& f = om.findings[0];
  EXPECT_NE(f.what.find("for the sim1 gains (lambda3 = 0.1 (the scenario's assumption: the paper "
                        "gives no value), q = 5/3), lambda3 < q/(1+q) = 0.625"),
            std::string::npos)
      << f.what;
  EXPECT_EQ(f.what.find("Sim I/II lambda3"), std::string::npos) << f.what;
  // The growth is measured between two points of one ray: the sentence says so, and claims no
  // more than that (no "no finite mu3 makes (39) true").
  EXPECT_NE(f.what.find("between |Om| = 1e5 and 1e6"), std::string::npos) << f.what;
  EXPECT_EQ(f.what.find("no finite mu3"), std::string::npos) << f.what;
  // A sentence, not a JSON object; its numbers are the witness's.
  ASSERT_FALSE(f.evidence.empty());
  EXPECT_NE(f.evidence.front(), '{') << f.evidence;
  const auto& g = om.witness["growth"];
  EXPECT_NE(f.evidence.find(fmt::format("{:.4g} at 1e6", g["excess_at_1e6"].get<double>())),
            std::string::npos)
      << f.evidence;
  EXPECT_NE(
      f.evidence.find(fmt::format("x{:.4g} per decade", g["factor_per_decade"].get<double>())),
      std::string::npos)
      << f.evidence;
}

// A printed bracket above Young's mu3 whose excess stays bounded needs a larger mu3, which (39)
// allows (it only asks mu3 > 0): not a failure. lambda3 = 1 > q/(1+q) with the Sim I gains.
TEST(Theorem1Proof, BoundedPrintedExcessHoldsWithTheMu3ItNeeds) {
  LawCase c = scenario_cases().at(0);
  c.gains.lambda3 = 1;
  const auto r = check_bracket(ctx_for("theorem1.test.bounded"), Bracket::omega_terms, {c}, 0, 600);
  EXPECT_EQ(r.verdict, Verdict::holds) << r.evidence;
  EXPECT_TRUE(r.findings.empty());
  ASSERT_TRUE(r.tight.contains("printed_mu3_needed")) << r.tight.dump();
  ASSERT_EQ(r.tight["printed_mu3_needed"].size(), 1u);
  const auto& need = r.tight["printed_mu3_needed"][0];
  EXPECT_GT(need["mu3_needed_printed"].get<double>(), need["mu3_young"].get<double>());
  EXPECT_NE(r.evidence.find("with a larger mu3"), std::string::npos) << r.evidence;
}

TEST(Theorem1Proof, QBracketEqualityCasesAreDecidedByYoungsIdentityNotByPrecision) {
  const auto& cases = scenario_cases();
  const auto ctx = ctx_for("theorem1.test.q_bracket");
  // On zeta_i = w_i the corrected margin is 0 identically: at 50 digits it is a rounding-level
  // residue of terms of size 4e8 (200 digits give one of 1e-190; its sign means nothing) ...
  const LawCase c = cases.at(0);
  StatePoint pt;
  pt.x = {-0.6922522985581644, 466.0313584184458, -0.6922522985581644, 466.0313584184458,
          -0.2786138057257363};
  pt.eta1 = 0.10312779096604163, pt.eta2 = 4.973031184492035, pt.x1 = -1.4886975257319333;
  pt.x1d_rate = -0.4150619782082884, pt.dx1f = -0.013225310291593725, pt.d1 = 0.3;
  const double m =
      static_cast<double>(excess_mp50(c, Bracket::q_terms, lemmas::Bound39Form::corrected, pt));
  EXPECT_LT(std::fabs(m), 1e-35);
  // ... and the campaign, which samples that case on purpose, counts it as an equality by the
  // identity (theorem1.bound39.q_equality) instead of leaving the claim undecided.
  const auto r = check_bracket(ctx, Bracket::q_terms, cases, 2, 2000);
  EXPECT_EQ(r.verdict, Verdict::holds) << r.evidence;
  EXPECT_NE(
      r.evidence.find("samples on zeta_i = w_i not evaluated: there the corrected margin is 0"),
      std::string::npos)
      << r.evidence;
  // Only the evaluated samples count as samples; the identity's are counted apart.
  const auto skipped = r.worst["samples_not_evaluated_on_zeta_i_eq_w_i"].get<std::uint64_t>();
  EXPECT_GT(skipped, 0u);
  EXPECT_EQ(r.samples + skipped, 4u * 2000u);
  EXPECT_NE(r.evidence.find(fmt::format("at {} samples", r.samples)), std::string::npos)
      << r.evidence;
  // A wrong coefficient is not covered by the identity: it fails there as elsewhere.
  CoefficientScale k;
  k.cq[lemmas::kW1] = 1.5;
  EXPECT_EQ(check_bracket(ctx, Bracket::q_terms, cases, 2, 2000, k).verdict, Verdict::fails);
}

TEST(Theorem1Proof, TotalFindsMu3AndPrintedGrowth) {
  const auto r = check_total(ctx_for("theorem1.test.total"), scenario_cases(), 5000);
  EXPECT_EQ(r.verdict, Verdict::misprint);
  EXPECT_NEAR(r.tight.at(0)["mu3_located"].get<double>(), kSupTotal, kSupRel * kSupTotal);
  // The same gains with lambda3 > q/(1+q): the printed (39) has a finite mu3.
  LawCase c = scenario_cases().at(0);
  c.gains.lambda3 = 1;
  EXPECT_EQ(check_total(ctx_for("theorem1.test.total"), {c}, 2000).verdict, Verdict::holds);
}

}  // namespace
}  // namespace ppfxt::numeric::theorem1
