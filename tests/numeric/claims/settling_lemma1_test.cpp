// Tests of numeric/claims/settling_lemma1.* (Lemma 1, Remarks 1-2): each checker is handed a
// formula that must fail and shown to catch it with a 50-digit-rechecked witness; shards merge to
// the single-run result and threads do not matter; the double Remark 1 margin agrees with Arb;
// the registered claims reach their verdicts on small runs.
#include "numeric/claims/settling_lemma1.hpp"

#include "numeric/proof/ball.hpp"
#include "numeric/proof/remark1_margin.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "lemmas/lemma4.hpp"
#include "lemmas/remark1.hpp"
#include "lemmas/scalar.hpp"
#include "numeric/claims/all_claims.hpp"
#include "tests/numeric/claims/settling_test_support.hpp"

namespace {

using namespace ppfxt::numeric;
using namespace ppfxt::numeric::settling;
using ppfxt::mp50;

TEST(ClaimsSettling, Remark1CatchesSlightlySmallT2) {
  // The sampled claim evaluates the printed (5) and (8) on every sample: the true statement has
  // near misses (the tight stratum), all decided at 50 digits, and no counterexample.
  const auto ctx = ctx_with(2);
  constexpr std::uint64_t n = 200'000;
  const auto good = check_t1_lt_t2(ctx.for_claim("remark1.t1_lt_t2"), n);
  EXPECT_EQ(good.tally.violations(), 0u);
  EXPECT_GT(good.tally.rechecks(), 0u);
  EXPECT_GT(good.tight_samples, 0u);
  EXPECT_LT(good.tally.worst_relative_margin(), 1e-12);  // the tight stratum reaches T2/T1 -> 1
  EXPECT_GT(good.tally.worst_relative_margin(), 0.0);
  EXPECT_EQ(good.tally.unresolved(), 0u);
  // A T2 too small by one part in 1e9 is wrong only where T2/T1 < 1 + 1e-9: the tight stratum
  // must find such points and confirm them at 50 digits.
  const auto slight = check_t1_lt_t2(ctx.for_claim("remark1.t1_lt_t2"), n, "0.999999999").tally;
  EXPECT_GT(slight.violations(), 0u);
  const ClaimResult r = result_from_tally(slight, "slightly small T2");
  EXPECT_EQ(r.verdict, Verdict::fails);
  EXPECT_LT(r.witness["margin_mp50"].get<double>(), 0.0);
  const auto half = check_t1_lt_t2(ctx.for_claim("remark1.t1_lt_t2"), 20'000, "0.5").tally;
  EXPECT_GT(half.violations(), 1000u);
}

TEST(ClaimsSettling, Remark1DoubleMarginErrorIsFarBelowTheNearMissThreshold) {
  // The near-miss threshold kRemark1NearMissRel rests on this: over the Remark 1 sample
  // (including its tight stratum and the edges p, q -> 1, q = 1e6, tau -> 0, 1), the double
  // margin 1 - T1/T2 of the printed formulas is within 1e-12 of its Arb value.
  double worst = 0;
  for (std::uint64_t i = 0; i < 20'000; ++i) {
    SampleStream rng(20261212, "remark1.t1_lt_t2", i);
    const Params s = sample_remark1(rng);
    const double m =
        1 - ppfxt::lemmas::settling_time_lemma1(s) / ppfxt::lemmas::settling_time_classical(s);
    ppfxt::BallPrecision precision(kRemark1RecheckBits);
    const ppfxt::lemmas::SettlingParams<ppfxt::Ball> b{ppfxt::Ball(s.p),   ppfxt::Ball(s.q),
                                                       ppfxt::Ball(s.mu1), ppfxt::Ball(s.mu2),
                                                       ppfxt::Ball(0.0),   ppfxt::Ball(s.tau)};
    const ppfxt::Ball exact = ppfxt::Ball(1) - ppfxt::lemmas::settling_time_lemma1(b) /
                                                   ppfxt::lemmas::settling_time_classical(b);
    const double err = std::abs(m - exact.midpoint());
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-12) << "p=" << s.p << " q=" << s.q << " tau=" << s.tau;
  }
  EXPECT_LT(worst * 1e3, kRemark1NearMissRel);
  std::printf("[claims_settling] double Remark 1 margin vs Arb: max abs error %.3g\n", worst);
}

TEST(ClaimsSettling, Remark1RegisteredClaimFailsOnAShrunkT2) {
  RunContext ctx = ctx_with(2);
  ctx.samples = 100'000;
  const ClaimResult good = check_remark1(ctx.for_claim("remark1.t1_lt_t2"));
  EXPECT_EQ(good.verdict, Verdict::holds) << good.evidence;
  const ClaimResult bad = check_remark1(ctx.for_claim("remark1.t1_lt_t2"), "0.999999999");
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  EXPECT_FALSE(bad.witness.is_null());
}

TEST(ClaimsSettling, Remark1DecompositionCatchesAWrongTerm) {
  RunContext ctx = ctx_with(2);
  ctx.samples = 20'000;
  const ClaimResult good =
      check_remark1_decomposition(ctx.for_claim("remark1.log_ratio_decomposition"));
  EXPECT_EQ(good.verdict, Verdict::holds) << good.evidence;
  EXPECT_GT(good.worst["identity_mp50"]["points"].get<int>(), 1000);
  // term2 off by 1e-12 (positive still): only the 50-digit identity with the printed formulas
  // can see it.
  const Remark1Decomposition base = remark1_decomposition();
  const Remark1Decomposition shifted{[&](const Params& s) {
                                       auto r = base.value(s);
                                       r.term2 += 1e-12;
                                       return r;
                                     },
                                     [&](const ParamsMp& m) {
                                       auto r = base.value_mp(m);
                                       r.term2 += mp50("1e-12");
                                       return r;
                                     }};
  const ClaimResult bad =
      check_remark1_decomposition(ctx.for_claim("remark1.log_ratio_decomposition"), shifted);
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  EXPECT_EQ(bad.witness["part"], "term1 + term2 + tau part = ln T2 - ln T1");
  // term1 with the weights swapped (ln(1 + (1-m)(r-1)) - m ln r) goes negative: a part fails,
  // with a 50-digit witness (no clamp hides it).
  const Remark1Decomposition swapped{
      [&](const Params& s) {
        auto r = base.value(s);
        const double l = ppfxt::lemmas::reflection_l(s.p, s.q), m = std::min(l, 1 - l);
        const double rho = l < 0.5 ? s.mu1 / s.mu2 : s.mu2 / s.mu1;
        r.term1 = std::log1p((1 - m) * (rho - 1)) - m * std::log(rho);
        return r;
      },
      [&](const ParamsMp& p) {
        auto r = base.value_mp(p);
        const mp50 l = ppfxt::lemmas::reflection_l(p.p, p.q);
        const mp50 m = l < mp50(0.5) ? l : mp50(1 - l);
        const mp50 rho = l < mp50(0.5) ? mp50(p.mu1 / p.mu2) : mp50(p.mu2 / p.mu1);
        r.term1 = log(1 + (1 - m) * (rho - 1)) - m * log(rho);
        return r;
      }};
  const ClaimResult neg =
      check_remark1_decomposition(ctx.for_claim("remark1.log_ratio_decomposition"), swapped);
  EXPECT_EQ(neg.verdict, Verdict::fails) << neg.evidence;
}

TEST(ClaimsSettling, ShardsMergeToSingleRunAndThreadsDoNotMatter) {
  constexpr std::uint64_t n = 60'000;
  const auto single =
      check_t1_lt_t2(ctx_with(1).for_claim("remark1.t1_lt_t2"), n, "0.999999999").tally;
  const auto two =
      check_t1_lt_t2(ctx_with(2).for_claim("remark1.t1_lt_t2"), n, "0.999999999").tally;
  MarginTally merged(Strictness::strict);
  for (std::uint64_t k = 0; k < 3; ++k) {
    merged.merge(
        check_t1_lt_t2(ctx_with(2, Shard{k, 3}).for_claim("remark1.t1_lt_t2"), n, "0.999999999")
            .tally);
  }
  for (const MarginTally* t : std::initializer_list<const MarginTally*>{&two, &merged}) {
    EXPECT_EQ(t->samples(), single.samples());
    EXPECT_EQ(t->rechecks(), single.rechecks());
    EXPECT_EQ(t->violations(), single.violations());
    EXPECT_EQ(t->worst(), single.worst());
  }
  EXPECT_EQ(single.samples(), n);
  EXPECT_GT(single.violations(), 0u);  // a run where the worst case is a real witness
}

TEST(ClaimsSettling, ResidualSetHolds) {
  const auto rec = run_one("lemma1.residual_set", 300);
  EXPECT_EQ(rec.result.verdict, Verdict::holds) << rec.result.evidence;
  EXPECT_EQ(rec.result.samples, 300u);
}

TEST(ClaimsSettling, Remark2Holds) {
  const auto rec = run_one("remark2.reflection", 3000);
  EXPECT_EQ(rec.result.verdict, Verdict::holds) << rec.result.evidence;
  EXPECT_LT(rec.result.worst["max_relative_deviation_mp50"].get<double>(), 1e-30);
}

TEST(ClaimsSettling, ResidualSetCatchesLevelBelowEquilibrium) {
  // min{(mu3/(2 mu1))^(1/p), (mu3/(2 mu2))^(1/q)}: each term of mu1 V^p + mu2 V^q is at most
  // mu3/2 there, so the level is at or below the comparison equilibrium and dV/dt >= 0 on it.
  const Formula below{[](const Params& s) {
                        return std::min(std::pow(s.mu3 / (2 * s.mu1), 1 / s.p),
                                        std::pow(s.mu3 / (2 * s.mu2), 1 / s.q));
                      },
                      [](const ParamsMp& m) {
                        const mp50 r6 = pow(m.mu3 / (2 * m.mu1), 1 / m.p);
                        const mp50 r7 = pow(m.mu3 / (2 * m.mu2), 1 / m.q);
                        return r6 < r7 ? r6 : r7;
                      }};
  const ClaimResult good = check_residual_set(ctx_samples(300, "lemma1.residual_set"));
  EXPECT_EQ(good.verdict, Verdict::holds) << good.evidence;
  const ClaimResult bad = check_residual_set(ctx_samples(300, "lemma1.residual_set"), below);
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  ASSERT_TRUE(bad.witness.contains("margin_mp50")) << bad.witness.dump();
  EXPECT_LT(bad.witness["margin_mp50"].get<double>(), 0.0);  // drift >= 0 at the witness
  EXPECT_GT(bad.witness["violations"].get<std::uint64_t>(), 0u);
}

TEST(ClaimsSettling, Remark2CatchesPerturbedReflection) {
  // (9) with pi/sin(l pi) (1 + 1e-9): 1e-9 relative off, far above the 1e-30 asked at 50 digits.
  static constexpr double kPerturbation = 1e-9;
  const Formula perturbed{
      [](const Params& s) {
        return ppfxt::lemmas::settling_time_lemma1_reflection(s) * (1 + kPerturbation);
      },
      [](const ParamsMp& m) {
        return mp50(ppfxt::lemmas::settling_time_lemma1_reflection(m) * (1 + mp50(kPerturbation)));
      }};
  const ClaimResult bad = check_reflection(ctx_samples(300, "remark2.reflection"), perturbed);
  EXPECT_EQ(bad.verdict, Verdict::fails) << bad.evidence;
  const double dev = bad.worst["max_relative_deviation_mp50"].get<double>();
  EXPECT_NEAR(dev, kPerturbation, 1e-3 * kPerturbation);
  ASSERT_TRUE(bad.witness.contains("l")) << bad.witness.dump();
  EXPECT_NE(bad.witness["T1_9"].get<double>(), bad.witness["T1_5"].get<double>());
}

}  // namespace
