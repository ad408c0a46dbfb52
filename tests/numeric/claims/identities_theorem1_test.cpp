// The symbolic steps of the proof of Theorem 1 (numeric/claims/identities_theorem1.cpp): each check
// proves its cancellation for the law's templates and fails for a dV/dt with a deliberate error.
#include "numeric/claims/identities_theorem1.hpp"

#include <gtest/gtest.h>

namespace ppfxt::symbolic {
namespace {

using ppfxt::numeric::Verdict;

TEST(Theorem1Claims, ZetaCrossFailsWithWrongCompensator) {
  const auto& s = theorem1_symbols();
  EXPECT_EQ(check_theorem1_zeta_cross().verdict, Verdict::certified);
  // dzeta2/dt with +eta1 zeta1 instead of -eta1 zeta1 (35): the cross terms add up.
  Theorem1Vdot v = theorem1_vdot();
  v.zeta_part = (v.zeta_part + 2 * s.eta1 * s.zeta1 * s.zeta2).expand();
  const auto r = check_theorem1_zeta_cross(v);
  EXPECT_EQ(r.verdict, Verdict::fails);
  EXPECT_FALSE(r.witness.is_null());
}

TEST(Theorem1Claims, WCrossFailsForZ2ReadAsW1) {
  const auto& s = theorem1_symbols();
  EXPECT_EQ(check_theorem1_w_cross().verdict, Verdict::certified);
  // z2 := w1 leaves -eta1 zeta1 w2 in w2 dw2/dt.
  const auto r = check_theorem1_w_cross(theorem1_vdot(s.w1));
  EXPECT_EQ(r.verdict, Verdict::fails);
  EXPECT_NE(r.evidence.find("zeta1"), std::string::npos) << r.evidence;
}

TEST(Theorem1Claims, EpsFFailsWithExtraDifferentiatorTerm) {
  const auto& s = theorem1_symbols();
  EXPECT_EQ(check_theorem1_eps_f().verdict, Verdict::certified);
  Theorem1Vdot v = theorem1_vdot();
  v.w_part = (v.w_part + s.eta1 * s.w2 * s.eps_f).expand();
  EXPECT_EQ(check_theorem1_eps_f(v).verdict, Verdict::fails);
  // A dV/dt that kept the x1f rate (u1 without dx1f/dt) fails too.
  Theorem1Vdot u = theorem1_vdot();
  u.w_part = (u.w_part - s.w2 * s.x1f_dot).expand();
  EXPECT_EQ(check_theorem1_eps_f(u).verdict, Verdict::fails);
}

TEST(Theorem1Claims, RemainderFailsWithWrongCoefficient) {
  const auto& s = theorem1_symbols();
  EXPECT_EQ(check_theorem1_remainder().verdict, Verdict::certified);
  // k11 zeta1^(1+p) with coefficient 1/2 too small (the -1/2 of (39) taken into dV/dt).
  Theorem1Vdot v = theorem1_vdot();
  v.zeta_part = (v.zeta_part + GiNaC::pow(s.zeta1, 1 + s.p) / 2).expand();
  EXPECT_EQ(check_theorem1_remainder(v).verdict, Verdict::fails);
}

TEST(Theorem1Claims, QEqualityFailsForAWrongB2Coefficient) {
  // Corrected: B2 + the q terms of dV/dt vanish at zeta_i = w_i; printed: |zeta1|^(1+q)/2 is
  // left. A B2 with k22/(1+q) |zeta2|^(1+q) doubled breaks both identities.
  const auto& s = theorem1_symbols();
  EXPECT_EQ(check_theorem1_q_equality().verdict, Verdict::certified);
  const GiNaC::ex extra = s.k22 / (1 + s.q) * GiNaC::pow(s.zeta2, 1 + s.q);
  EXPECT_EQ(check_theorem1_q_equality(extra).verdict, Verdict::fails);
}

TEST(Theorem1Claims, EveryEta1TermCancelsInTheTotal) {
  const auto& s = theorem1_symbols();
  const GiNaC::ex vdot = theorem1_vdot().total().subs(s.eps_f == 0).expand();
  EXPECT_TRUE(GiNaC::normal(vdot.coeff(s.eta1, 1)).is_zero());
  EXPECT_FALSE(vdot.has(s.eta1));
  EXPECT_FALSE(vdot.has(s.eta2));
}

// (40)'s h' = (1+q)/2 > 1 term comes from Lemma 6 by a substitution (h = 2/(1+q) on
// chi_k^h'): the constant 5^(1-h') of lemmas::power_mean_constant is the one it gives; another
// constant (5^(h'-1), or 1: (17) used as stated with h > 1) fails with a witness.
TEST(Theorem1Claims, Lemma6SubstitutionGivesTheConstantOf40) {
  const auto r = check_theorem1_lemma6_substitution();
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  EXPECT_TRUE(r.findings.empty());
  const auto inverted = check_theorem1_lemma6_substitution(
      [](const GiNaC::ex& hp) { return GiNaC::pow(GiNaC::ex(5), hp - 1); });
  EXPECT_EQ(inverted.verdict, Verdict::fails) << inverted.evidence;
  EXPECT_FALSE(inverted.witness.is_null());
  const auto one =
      check_theorem1_lemma6_substitution([](const GiNaC::ex&) { return GiNaC::ex(1); });
  EXPECT_EQ(one.verdict, Verdict::fails) << one.evidence;
}

}  // namespace
}  // namespace ppfxt::symbolic
