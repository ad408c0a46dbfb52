// The shards of every claim merge to its single run (numeric/engine/campaign_state.hpp): the
// registry is walked, so a claim added later is covered without a new test, and a claim whose
// accumulator keeps no state (or drops part of it) fails here. The claims as registered decide
// `holds` or a finding on the default streams; the checkers given a wrong formula (the test hooks
// of their own tests) fill the parts of the accumulators that only a failing claim uses:
// witnesses, counterexample counts, unreached samples.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "numeric/claims/all_claims.hpp"
#include "numeric/claims/inequality_lemma7.hpp"
#include "numeric/claims/settling_lemma1.hpp"
#include "numeric/claims/theorem1_proof.hpp"
#include "tests/numeric/claims/shard_merge_support.hpp"

namespace ppfxt::numeric {
namespace {

/// Samples of each sampled claim in the walk (claims with a fixed sample count keep theirs): a
/// few hundred per shard, enough for near misses and rechecks on both blocks of a campaign.
constexpr std::uint64_t kWalkSamples = 1200;
constexpr std::uint64_t kWalkShards = 3;

RunContext walk_context() {
  RunContext ctx;
  ctx.seed = 4242;
  ctx.samples = kWalkSamples;
  ctx.threads = 2;
  return ctx;
}

TEST(ShardMerge, EveryClaimOfTheRegistryMergesFromShardsToTheSingleRun) {
  const Registry registry = build_registry();
  std::size_t sampled = 0;
  for (const auto& spec : registry.specs()) {
    const ShardMergeSeen seen = expect_shards_merge_to_single(spec, walk_context(), kWalkShards);
    if (seen.campaigns > 0) {
      ++sampled;
      // A shard evaluates its part of the samples, not all of them.
      if (seen.single_samples >= kWalkShards) {
        EXPECT_LT(seen.shard0_samples, seen.single_samples) << spec.id;
      }
    }
  }
  // The sampled claims of the paper's lemmas, remarks and Theorem 1's proof steps.
  EXPECT_GE(sampled, 18u);
}

ClaimSpec spec_of(const std::string& id, std::function<ClaimResult(const RunContext&)> check) {
  return {id, "test", "a checker given a wrong formula", "shard_merge_test", std::move(check)};
}

TEST(ShardMerge, AFailingResidualSetMergesWithItsWitnessAndUnreachedSamples) {
  // The level of the claim's own test: at or below the comparison equilibrium.
  const settling::Formula below{[](const settling::Params& s) {
                                  return std::min(std::pow(s.mu3 / (2 * s.mu1), 1 / s.p),
                                                  std::pow(s.mu3 / (2 * s.mu2), 1 / s.q));
                                },
                                [](const settling::ParamsMp& m) {
                                  const mp50 r6 = pow(m.mu3 / (2 * m.mu1), 1 / m.p);
                                  const mp50 r7 = pow(m.mu3 / (2 * m.mu2), 1 / m.q);
                                  return r6 < r7 ? r6 : r7;
                                }};
  RunContext ctx = walk_context();
  ctx.samples = 300;
  const auto spec = spec_of("lemma1.residual_set", [&](const RunContext& c) {
    return settling::check_residual_set(c, below);
  });
  expect_shards_merge_to_single(spec, ctx, kWalkShards);
  EXPECT_EQ(Registry::run_one(spec, ctx).verdict(), Verdict::fails);
}

TEST(ShardMerge, FailingSampledClaimsMergeWithTheirWitnesses) {
  RunContext ctx = walk_context();
  const ClaimSpec specs[] = {
      spec_of("remark1.t1_lt_t2",
              [](const RunContext& c) { return settling::check_remark1(c, "0.5"); }),
      spec_of("lemma7.bound",
              [](const RunContext& c) {
                inequalities::Lemma7Options opt;
                opt.bound_factor = 0.2;  // below the tight constant: counterexamples
                return inequalities::check_lemma7(c, opt);
              }),
  };
  for (const auto& spec : specs) {
    expect_shards_merge_to_single(spec, ctx, kWalkShards);
    EXPECT_EQ(Registry::run_one(spec, ctx).verdict(), Verdict::fails) << spec.id;
  }
}

TEST(ShardMerge, AFailingTheorem1BracketMergesWithItsWitness) {
  // The claim's own test's wrong coefficient: k11 instead of k11 p/(1+p) on |w1|^(1+p).
  theorem1::CoefficientScale k;
  k.cp[lemmas::kW1] = (1 + 0.6) / 0.6;
  const auto spec = spec_of("theorem1.bound39.p_bracket", [&](const RunContext& c) {
    return theorem1::check_bracket(c, theorem1::Bracket::p_terms, theorem1::scenario_cases(), 2,
                                   300, k);
  });
  expect_shards_merge_to_single(spec, walk_context(), kWalkShards);
  EXPECT_EQ(Registry::run_one(spec, walk_context()).verdict(), Verdict::fails);
}

}  // namespace
}  // namespace ppfxt::numeric
