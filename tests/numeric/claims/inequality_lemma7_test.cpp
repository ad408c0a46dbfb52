// Tests of numeric/claims/inequality_lemma7.* (Lemma 7, (18)): the tight constant against
// mpmath, the claim loose with its tight constant, a scaled bound and a wrong stable form caught;
// the campaign merges over shards and threads.
#include "numeric/claims/inequality_lemma7.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lemmas/lemma5.hpp"
#include "lemmas/lemma6.hpp"
#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "numeric/claims/all_claims.hpp"
#include "tests/numeric/claims/inequality_test_support.hpp"

namespace {

using ppfxt::mp50;
using namespace ppfxt::numeric;
using namespace ppfxt::numeric::inequalities;
using namespace ppfxt::numeric::inequalities::test_support;
namespace lm = ppfxt::lemmas;

TEST(KnownValues, Lemma7TightConstantMatchesMpmath) {
  for (const char* r : {"1e-8", "1e-2", "0.1", "1", "10", "1e4"}) {
    const Lemma7Tight t = lemma7_tight_constant(mp50(r));
    EXPECT_LT(rel_err(t.C, table().at(std::string("lemma7_C_rho_") + r)), mp50(kSupTol)) << r;
    EXPECT_LT(rel_err(t.argmax, table().at(std::string("lemma7_w_rho_") + r)), mp50(kArgmaxTol))
        << r;
  }
  EXPECT_LT(rel_err(lemma7_tight_limit(), table().at("lemma7_limit")), mp50(1e-45));
}

TEST(Lemma7, LooseWithTightConstant) {
  const ClaimResult r = check_lemma7(test_ctx("lemma7.bound"));
  EXPECT_EQ(r.verdict, Verdict::loose) << r.witness.dump();
  EXPECT_TRUE(r.witness.is_null());
  const auto& t = r.tight;
  EXPECT_NEAR(t["sup_C"].get<double>(), 0.30028310600077760, 1e-16);
  EXPECT_TRUE(t["C_decreasing_on_rho_le_1"].get<bool>());
  EXPECT_LT(t["symmetry_max_abs_C_rho_minus_C_inv_rho"].get<double>(), 1e-40);
  EXPECT_LT(t["symmetry_max_rel_argmax_rho_minus_rho_argmax_inv_rho"].get<double>(), 1e-18);
  EXPECT_NEAR(t["argmax_over_eps_at_rho_1e-8"].get<double>(), t["phi_pow_minus_1_2"].get<double>(),
              1e-7);
  // The approach to the limit, measured: phi^(-5/2) - C(rho) ~ (phi^(-7/2)/2) rho^2.
  EXPECT_NEAR(t["limit_minus_C_over_rho2_at_rho_1e-8"].get<double>(),
              t["phi_pow_minus_7_2_over_2"].get<double>(), 1e-9);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0].source, "Lemma 7");
}

TEST(Lemma7, ScaledBoundIsCaught) {
  Lemma7Options o;
  o.bound_factor = 0.2;
  const ClaimResult r = check_lemma7(test_ctx("lemma7.bound"), o);
  expect_confirmed_witness(r);
  EXPECT_EQ(r.witness["side"], "upper");
  const auto& p = r.witness["point"];
  const mp50 w(p["w"].get<double>()), d(p["delta"].get<double>()), e(p["eps"].get<double>());
  EXPECT_GT(lm::lemma7_gap_as_printed(w, d, e), mp50(0.2) * lm::lemma7_bound(d, e));
}

TEST(Lemma7, AWrongStableFormFailsTheClaim) {
  // The claim samples the cancellation-free form; if that form is not the printed (18), the
  // claim must fail, even though the (wrong) form itself stays below the bound.
  const ClaimResult good = check_lemma7(test_ctx("lemma7.bound"));
  EXPECT_GT(good.worst["stable_vs_printed_mp50"]["points"].get<int>(), 100);
  EXPECT_EQ(good.worst["stable_vs_printed_mp50"]["disagreements"], 0);
  Lemma7Options o;
  o.stable_form = [](const mp50& w, const mp50& d, const mp50& e) {
    return lm::lemma7_gap(w, d, e) * mp50("0.999");
  };
  const ClaimResult r = check_lemma7(test_ctx("lemma7.bound"), o);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_EQ(r.witness["side"], "stable form vs printed form");
  EXPECT_NE(r.evidence.find("cancellation-free form differs"), std::string::npos);
}

TEST(Lemma7Shards, MergeToTheSingleRunWhateverTheThreads) {
  expect_shards_merge("lemma7.bound",
                      [](const RunContext& c) { return run_lemma7(c, Lemma7Options{0.2}); });
}

}  // namespace
