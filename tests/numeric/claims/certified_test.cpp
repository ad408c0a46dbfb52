// Tests of numeric/claims/certified (the interval certificates of Lemmas 7-8 and Remark 1): each
// certificate proves its printed claim, reports the supremum enclosure, and a deliberately wrong
// constant is not certified (with a witness where the wrong claim is false).
#include "numeric/claims/certified.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>

#include "lemmas/lemma1.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/claims/all_claims.hpp"

namespace ppfxt::numeric {
namespace {

TEST(Certify, Lemma8SqrtBound) {
  const ClaimResult r = certify_lemma8_sqrt_bound();
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  // The supremum 0.25759796240152... (tools/tabulate_lemmas.py) to 10 digits.
  const double lo = r.tight["sup_lower"], hi = r.tight["sup_upper"];
  EXPECT_LE(lo, 0.2575979624015218);
  EXPECT_GE(hi, 0.2575979624015217);
  EXPECT_LT(hi - lo, 1.1e-11);
  EXPECT_NEAR(r.tight["argmax_v"].get<double>(), 0.548740622757, 1e-4);
}

TEST(Certify, Lemma8SqrtBoundCatchesAWrongConstant) {
  // 0.2575 is below the supremum: not certified, and a witness point is reported.
  const ClaimResult r = certify_lemma8_sqrt_bound(2575, 10000);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  ASSERT_FALSE(r.witness.is_null());
  EXPECT_GT(r.witness["value_lower_bound"].get<double>(), 0.2575);
  const double v = r.witness["point"]["v"];
  EXPECT_GT(v, 0.3);
  EXPECT_LT(v, 0.8);
}

TEST(Certify, Lemma8SqrtConstantComesFromLemmas) {
  // The registered certificate uses lemmas/lemma8.hpp's constant, not a default of its own.
  Registry reg;
  register_certified_claims(reg);
  for (const auto& s : reg.specs()) {
    if (s.id != "lemma8.sqrt_bound.certified") continue;
    const ClaimResult r = s.check(RunContext{});
    EXPECT_EQ(r.tight["printed"], fmt::format("{}/{}", lemmas::kLemma8PrintedConstantNum,
                                              lemmas::kLemma8PrintedConstantDen));
  }
}

TEST(Certify, ATooSmallBudgetIsUndecidedWithWhatIsLeft) {
  CertifyBudget tiny;
  tiny.max_boxes = 3;
  const ClaimResult r = certify_lemma8_sqrt_bound(2576, 10000, 4, tiny);
  ASSERT_TRUE(r.verdict.has_value());
  EXPECT_EQ(*r.verdict, Verdict::undecided) << r.evidence;
  ASSERT_TRUE(r.certificate["left"].is_array());
  const auto& left = r.certificate["left"][0];
  EXPECT_NE(left["reason"].get<std::string>().find("box budget"), std::string::npos);
  EXPECT_GE(left["boxes"].get<int>(), 1);
  EXPECT_TRUE(left["union"].contains("v"));
  // A time budget of a microsecond on Remark 1 does not decide either.
  CertifyBudget instant;
  instant.max_seconds = 1e-6;
  EXPECT_EQ(*certify_remark1({}, "1", instant).verdict, Verdict::undecided);
}

TEST(Certify, Lemma8AtanBound) {
  const ClaimResult r = certify_lemma8_atan_bound();
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  // A bound 1% below 2/pi is false (the sup 2/pi is approached as v -> inf): never certified.
  const ClaimResult wrong = certify_lemma8_atan_bound("0.99");
  EXPECT_EQ(wrong.verdict, Verdict::fails) << wrong.evidence;
  // 0.9999 (2/pi) is false only beyond v = 57 dv, outside the searched [0, 10]: the tail probe
  // finds the witness; it was reported `holds` before.
  const ClaimResult far = certify_lemma8_atan_bound("0.9999");
  EXPECT_EQ(far.verdict, Verdict::fails) << far.evidence;
  ASSERT_FALSE(far.witness.is_null());
  EXPECT_GT(far.witness["point"]["v"].get<double>(), 10.0);
  EXPECT_GT(far.witness["value_lower_bound"].get<double>(), 0.9999 * 2 / M_PI);
}

TEST(Certify, Lemma7Bound) {
  const ClaimResult r = certify_lemma7_bound();
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  const double hi = r.tight["sup_ratio_upper"];
  EXPECT_LT(hi, 1.0);
  EXPECT_GT(hi, 0.3);   // phi^(-5/2) = 0.30028 is approached as rho -> 0
  EXPECT_LT(hi, 0.32);  // both searches narrow the supremum to 1e-2
  EXPECT_GT(r.certificate["enclosure"][0].get<double>(), 0.3);
  EXPECT_EQ(r.certificate["domain"]["eps"], nlohmann::json::array({0.0, nullptr}));
  // A bound at 0.3 of the printed one is false somewhere: caught.
  const ClaimResult wrong = certify_lemma7_bound("0.3");
  EXPECT_EQ(wrong.verdict, Verdict::fails) << wrong.evidence;
  // 0.3002 is false only as rho -> 0 (C(rho) -> 0.30028 from below, C(1e-3) < 0.3002 is not
  // refuted in the 2-D box): never certified.
  const ClaimResult edge = certify_lemma7_bound("0.3002");
  EXPECT_NE(edge.verdict, Verdict::certified) << edge.evidence;
}

TEST(Certify, Remark1T1BelowT2) {
  const ClaimResult r = certify_remark1();
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  EXPECT_LT(r.tight["max_T1_over_T2_upper"].get<double>(), 1.0);
  EXPECT_EQ(r.certificate["domain"]["tau"], nlohmann::json::array({"0.05", "0.95"}));
}

TEST(Certify, Remark1ReductionsHold) {
  // The certificate's reductions, checked in mp50: (a) T1/T2 depends on (p, q) only through
  // l = (1-p)/(q-p) (and on mu1, mu2 only through mu1/mu2: tests/lemmas/remark1_test.cpp);
  // (b) T1/T2 increases with tau.
  using lemmas::SettlingParams;
  auto ratio = [](const SettlingParams<mp50>& s) {
    return lemmas::settling_time_lemma1(s) / lemmas::settling_time_classical(s);
  };
  for (const char* ls : {"0.01", "0.3", "0.5", "0.9"}) {
    const mp50 l(ls);
    const mp50 base = ratio({1 - l, 2 - l, mp50("0.7"), mp50(1), mp50(0), mp50("0.6")});
    for (const char* us : {"0.2", "3", "17"}) {
      const mp50 u(us), p = 1 - l * u;
      if (!(p > 0)) continue;
      const mp50 other = ratio({p, p + u, mp50("0.7"), mp50(1), mp50(0), mp50("0.6")});
      EXPECT_LT(abs(other - base), mp50("1e-45")) << "l=" << ls << " u=" << us;
    }
    mp50 prev(0);
    for (const char* ts : {"0.05", "0.3", "0.6", "0.9", "0.99"}) {
      const mp50 now = ratio({1 - l, 2 - l, mp50("0.7"), mp50(1), mp50(0), mp50(ts)});
      EXPECT_GT(now, prev) << "l=" << ls << " tau=" << ts;
      prev = now;
    }
  }
}

TEST(Certify, Remark1CatchesAShrunkT2) {
  // T2 scaled by 0.5 is below T1 somewhere on the box: a witness must be found.
  Remark1Box box;
  CertifyBudget budget;
  budget.max_boxes = 50'000;
  const ClaimResult r = certify_remark1(box, "0.5", budget);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  ASSERT_FALSE(r.witness.is_null());
  // The witness lies inside the stated box, in its own coordinates.
  const auto& pt = r.witness["point"];
  EXPECT_GE(pt["p"].get<double>(), 0.05);
  EXPECT_LE(pt["p"].get<double>(), 0.95);
  EXPECT_GE(pt["q"].get<double>(), 1.05);
  EXPECT_LE(pt["q"].get<double>(), 20.0);
  EXPECT_EQ(pt["tau"], "0.95");
  EXPECT_GE(pt["mu1_over_mu2"].get<double>(), 1e-3);
  EXPECT_LE(pt["mu1_over_mu2"].get<double>(), 1e3);
  EXPECT_GE(r.witness["T1_lower"].get<double>(), r.witness["T2_upper"].get<double>());
}

TEST(Certify, Remark1BoxEndsAreExactDecimals) {
  // tau_hi = 0.95 enters as the decimal 0.95, not as the double below it: a box whose tau_hi
  // is the decimal is evaluated on a ball containing 0.95 itself.
  Remark1Box box;
  box.q_hi = "3";
  const ClaimResult r = certify_remark1(box);
  EXPECT_EQ(r.verdict, Verdict::certified) << r.evidence;
  Remark1Box bad = box;
  bad.tau_hi = "0.9x";
  EXPECT_THROW(certify_remark1(bad), std::invalid_argument);
}

TEST(Certify, RegistryNamesTests) {
  Registry reg;
  register_certified_claims(reg);
  ASSERT_EQ(reg.specs().size(), 4u);
  for (const auto& s : reg.specs()) {
    EXPECT_NE(s.test.find("tests/numeric/claims/certified_test.cpp:Certify."), std::string::npos)
        << s.id;
  }
}

}  // namespace
}  // namespace ppfxt::numeric
