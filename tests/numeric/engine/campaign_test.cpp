// numeric/engine/campaign.hpp: the one campaign engine of the sampled claims. Its result does not
// depend on the thread count (even a floating-point sum, whose value depends on the order of
// the additions), the shards of --shard K/N own the samples i % N == K, progress counts this
// shard's samples, a sample's stream is the claim's, and errors propagate.
#include "numeric/engine/campaign.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace ppfxt::numeric {
namespace {

/// A sum whose value depends on the order of its terms (they span 30 decades), and the indices
/// visited, in the order they were merged.
struct SumAcc {
  double sum = 0;
  std::vector<std::uint64_t> indices;
  void merge(const SumAcc& o) {
    sum += o.sum;
    indices.insert(indices.end(), o.indices.begin(), o.indices.end());
  }
};

SumAcc run_sum(unsigned threads, Shard shard, std::uint64_t n) {
  RunContext ctx;
  ctx.threads = threads;
  ctx.shard = shard;
  return run_campaign(
      ctx.for_claim("test.sum"), n, [] { return SumAcc{}; },
      [](std::uint64_t i, SampleStream& rng, SumAcc& a) {
        a.sum += rng.log_uniform(1e-15, 1e15);
        a.indices.push_back(i);
      });
}

TEST(Campaign, TheResultDoesNotDependOnTheThreadCount) {
  constexpr std::uint64_t n = 300'000;
  const SumAcc one = run_sum(1, {}, n);
  ASSERT_EQ(one.indices.size(), n);
  for (std::uint64_t i = 0; i < n; ++i) ASSERT_EQ(one.indices[i], i);
  // The sum in another order differs in its last bits: the test can see an order change.
  double sequential = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    SampleStream rng(RunContext{}.seed, "test.sum", i);
    sequential += rng.log_uniform(1e-15, 1e15);
  }
  EXPECT_NE(sequential, one.sum);
  for (unsigned threads : {2u, 3u, 7u}) {
    const SumAcc t = run_sum(threads, {}, n);
    EXPECT_EQ(t.sum, one.sum) << threads << " threads";
    EXPECT_EQ(t.indices, one.indices) << threads << " threads";
  }
}

TEST(Campaign, ShardsOwnTheirResidueClassAndTogetherCoverEverySample) {
  constexpr std::uint64_t n = 10'007;
  std::vector<int> seen(n, 0);
  for (std::uint64_t k = 0; k < 3; ++k) {
    const SumAcc part = run_sum(2, Shard{k, 3}, n);
    EXPECT_EQ(part.indices.size(), plan_campaign(Shard{k, 3}, n).owned);
    for (std::uint64_t j = 0; j < part.indices.size(); ++j) {
      EXPECT_EQ(part.indices[j] % 3, k);
      if (j > 0) {
        EXPECT_LT(part.indices[j - 1], part.indices[j]);
      }
      ++seen[part.indices[j]];
    }
  }
  for (std::uint64_t i = 0; i < n; ++i) ASSERT_EQ(seen[i], 1) << i;
  EXPECT_EQ(plan_campaign(Shard{5, 7}, 5).owned, 0u);
  EXPECT_EQ(plan_campaign(Shard{4, 7}, 5).owned, 1u);
  EXPECT_EQ(plan_campaign(Shard{0, 1}, 0).owned, 0u);
  EXPECT_EQ(run_sum(2, Shard{5, 7}, 5).indices.size(), 0u);
}

TEST(Campaign, EachSampleGetsTheStreamOfItsClaimAndIndex) {
  RunContext ctx;
  ctx.seed = 99;
  std::vector<std::uint64_t> first(5000);
  run_campaign(
      ctx.for_claim("lemma9.x"), first.size(), [] { return SumAcc{}; },
      [&](std::uint64_t i, SampleStream& rng, SumAcc&) { first[i] = rng.bits(); });
  for (std::uint64_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i], SampleStream(99, "lemma9.x", i).bits()) << i;
  }
}

/// Records every update (thread-safe, as Progress requires).
struct RecordingProgress final : Progress {
  std::mutex mutex;
  std::vector<std::string> events;
  std::vector<std::uint64_t> done, total;
  void start(std::string_view id) override {
    const std::lock_guard lock(mutex);
    events.push_back("start " + std::string(id));
  }
  void update(std::string_view id, std::uint64_t d, std::uint64_t t) override {
    const std::lock_guard lock(mutex);
    if (events.empty() || events.back() != "update " + std::string(id)) {
      events.push_back("update " + std::string(id));
    }
    done.push_back(d);
    total.push_back(t);
  }
  void finish(std::string_view id, Verdict v, double) override {
    const std::lock_guard lock(mutex);
    events.push_back("finish " + std::string(id) + " " + std::string(verdict_name(v)));
  }
};

TEST(Campaign, ProgressCountsTheSamplesOfThisShard) {
  RecordingProgress progress;
  RunContext ctx;
  ctx.progress = &progress;
  ctx.threads = 2;
  ctx.shard = {1, 2};
  constexpr std::uint64_t n = 100'001;
  const std::uint64_t owned = plan_campaign(ctx.shard, n).owned;
  ASSERT_EQ(owned, 50'000u);
  run_campaign(
      ctx.for_claim("test.progress"), n, [] { return SumAcc{}; },
      [](std::uint64_t, SampleStream&, SumAcc&) {});
  ASSERT_GT(progress.done.size(), 2u);  // progress while running, not only at the end
  for (std::size_t k = 0; k < progress.done.size(); ++k) {
    EXPECT_EQ(progress.total[k], owned);
    EXPECT_LE(progress.done[k], owned);
  }
  EXPECT_EQ(progress.done.back(), owned);
  EXPECT_EQ(progress.events, (std::vector<std::string>{"update test.progress"}));
}

TEST(Campaign, TheRegistryReportsEachClaimsStartProgressAndVerdict) {
  Registry r;
  for (const char* id : {"lemma9.a", "lemma9.b"}) {
    r.add({id, "Lemma 9", "statement", "tests/numeric/engine/campaign_test.cpp:Campaign.X",
           [](const RunContext& c) {
             ClaimResult res;
             res.samples =
                 run_campaign(
                     c, 10'000, [] { return SumAcc{}; },
                     [](std::uint64_t i, SampleStream&, SumAcc& a) { a.indices.push_back(i); })
                     .indices.size();
             res.verdict = c.claim == "lemma9.a" ? Verdict::holds : Verdict::loose;
             return res;
           }});
  }
  RecordingProgress progress;
  RunContext ctx;
  ctx.progress = &progress;
  const auto records = r.run(ctx);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1].result.samples, 10'000u);
  EXPECT_EQ(progress.events, (std::vector<std::string>{
                                 "start lemma9.a", "update lemma9.a", "finish lemma9.a holds",
                                 "start lemma9.b", "update lemma9.b", "finish lemma9.b loose"}));
}

TEST(Campaign, AClaimWhoseShardOwnsNoSampleDoesNotHold) {
  // `verify --shard 5/10 --samples 3`: shards 0..2 own one sample each, shard 5 none.
  Registry r;
  r.add({"lemma9.sampled", "Lemma 9", "statement",
         "tests/numeric/engine/campaign_test.cpp:Campaign.X", [](const RunContext& c) {
           ClaimResult res;
           res.samples =
               run_campaign(
                   c, 3, [] { return SumAcc{}; },
                   [](std::uint64_t i, SampleStream&, SumAcc& a) { a.indices.push_back(i); })
                   .indices.size();
           res.verdict = Verdict::holds;  // no violation among the samples evaluated
           res.evidence = "no violation";
           return res;
         }});
  RecordingProgress progress;
  RunContext ctx;
  ctx.progress = &progress;
  ctx.shard = {5, 10};
  const auto empty = r.run(ctx);
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_EQ(empty[0].result.samples, 0u);
  EXPECT_EQ(empty[0].verdict(), Verdict::undecided);
  EXPECT_EQ(empty[0].result.evidence.rfind("no samples in this shard", 0), 0u)
      << empty[0].result.evidence;
  EXPECT_EQ(progress.events.back(), "finish lemma9.sampled undecided");
  // A shard that owns a sample keeps the checker's verdict, and so does the unsharded run.
  ctx.shard = {2, 10};
  EXPECT_EQ(r.run(ctx)[0].verdict(), Verdict::holds);
  ctx.shard = {};
  const auto whole = r.run(ctx);
  EXPECT_EQ(whole[0].verdict(), Verdict::holds);
  EXPECT_EQ(whole[0].result.samples, 3u);
}

TEST(Campaign, RefusesAContextWithoutAClaimAndPassesOnErrors) {
  const auto noop = [](std::uint64_t, SampleStream&, SumAcc&) {};
  EXPECT_THROW(run_campaign(
                   RunContext{}, 10, [] { return SumAcc{}; }, noop),
               std::logic_error);
  RunContext ctx;
  ctx.threads = 2;
  EXPECT_THROW(run_campaign(
                   ctx.for_claim("test.error"), 50'000, [] { return SumAcc{}; },
                   [](std::uint64_t i, SampleStream&, SumAcc&) {
                     if (i == 40'000) throw std::domain_error("sample 40000");
                   }),
               std::domain_error);
}

}  // namespace
}  // namespace ppfxt::numeric
