// The campaign engine of every sampled claim (docs/design.md section 5): threads, shards, progress.
//
// run_campaign(ctx, n, make, fn) calls fn(i, stream, acc) for every sample index i < n that the
// shard owns (--shard K/N: i % N == K), with stream = SampleStream(ctx.seed, ctx.claim, i), so a
// sample is a pure function of (seed, claim id, i) whatever process, thread or shard draws it.
//
// Blocks: the owned samples, in index order, are cut into contiguous blocks whose bounds depend
// on the number of owned samples only (plan_campaign), never on the thread count. Each block
// fills its own accumulator (make() builds one, in place: Acc needs no copy or move) and the
// accumulators are merged in block order (Acc::merge(const Acc&)). So a campaign gives the same
// accumulator on any number of threads (ctx.threads, numeric/engine/workers.hpp), floating-point
// sums included; and where the statistics are order-free (MarginTally, FormAgreement: ties go to
// the lower sample index) the accumulators of the N shards merge to the single run's.
//
// Progress: ctx.report(done, owned), done = owned samples evaluated so far (this shard only),
// every kProgressEvery samples of a block, from the worker threads, then (owned, owned) once all
// are done.
//
// ctx.campaign_log (numeric/engine/claim.hpp): each sampling campaign is counted, and whether it
// owned no sample (Registry::run_one then refuses a `holds` on this shard).
//
// ctx.states (numeric/engine/campaign_state.hpp): in record mode the accumulator's state() is
// kept after the campaign; in replay mode no sample is evaluated and the merge of the recorded
// shards' accumulators is returned. Every accumulator a shard run meets must be a
// StatefulAccumulator (the test that walks the registry runs every claim sharded).
//
// Throws std::logic_error when ctx.claim is empty (the stream key would not be the claim's) and
// when ctx.states is set and Acc keeps no state; an exception of fn propagates (that of the
// lowest failing block) once every thread stopped.
#pragma once

#include <atomic>
#include <concepts>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "numeric/engine/campaign_state.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/engine/sampler.hpp"
#include "numeric/engine/workers.hpp"

namespace ppfxt::numeric {

/// Progress is reported every this many samples of a block: often enough for a bar redrawn every
/// 100 ms (the fastest claims evaluate ~1e6 samples/s per thread), rarely enough that the
/// atomic counter costs nothing.
inline constexpr std::uint64_t kProgressEvery = 4096;

/// Which samples a campaign of n samples evaluates on a shard, and how they are cut into blocks.
struct CampaignPlan {
  Shard shard{};
  std::uint64_t owned = 0;   ///< samples i < n with shard.owns(i)
  std::uint64_t blocks = 1;  ///< >= 1
  /// Sample index of the k-th owned sample, k < owned.
  std::uint64_t index(std::uint64_t k) const { return shard.index + k * shard.count; }
  /// First owned ordinal of block b: blocks of ceil(owned / blocks) samples, the last one
  /// shorter (b <= blocks; begin(blocks) == owned).
  std::uint64_t begin(std::uint64_t b) const;
};

/// The plan of a campaign of n samples on `shard` (the block count: kCampaignBlocks,
/// numeric/engine/campaign.cpp).
CampaignPlan plan_campaign(const Shard& shard, std::uint64_t n);

/// An accumulator that a shard can keep and a merge rebuild (numeric/engine/campaign_state.hpp).
template <class Acc>
concept StatefulAccumulator = requires(const Acc& a, Acc& b, const nlohmann::json& j) {
  { a.state() } -> std::convertible_to<nlohmann::json>;
  b.load_state(j);
};

template <class Make, class Fn>
auto run_campaign(const RunContext& ctx, std::uint64_t n, Make&& make, Fn&& fn) {
  using Acc = decltype(make());
  if (ctx.claim.empty()) {
    throw std::logic_error(
        "run_campaign: RunContext::claim is empty (the sample streams are keyed "
        "on the claim id: run the claim through Registry::run_one)");
  }
  const std::string claim(ctx.claim);
  if (ctx.states && ctx.states->mode() == CampaignStates::Mode::replay) {
    if constexpr (StatefulAccumulator<Acc>) {
      std::unique_ptr<Acc> acc(new Acc(make()));
      for (const auto& state : ctx.states->next_replay(claim)) {
        Acc part(make());
        part.load_state(state);
        acc->merge(part);
      }
      return std::move(*acc);
    } else {
      throw std::logic_error("merge: claim " + claim + " has a campaign that keeps no state");
    }
  }
  const CampaignPlan plan = plan_campaign(ctx.shard, n);
  if (ctx.campaign_log) {
    ++ctx.campaign_log->campaigns;
    if (plan.owned == 0) ++ctx.campaign_log->empty;
  }
  std::vector<std::unique_ptr<Acc>> accs(plan.blocks);
  std::atomic<std::uint64_t> done{0};
  run_tasks(worker_count(ctx.threads, plan.blocks), plan.blocks, [&](std::uint64_t b) {
    accs[b] = std::unique_ptr<Acc>(new Acc(make()));
    Acc& acc = *accs[b];
    const std::uint64_t k0 = plan.begin(b), k1 = plan.begin(b + 1);
    for (std::uint64_t k = k0; k < k1; ++k) {
      const std::uint64_t i = plan.index(k);
      SampleStream rng(ctx.seed, ctx.claim, i);
      fn(i, rng, acc);
      if ((k - k0 + 1) % kProgressEvery == 0) {
        ctx.report(done.fetch_add(kProgressEvery) + kProgressEvery, plan.owned);
      }
    }
    done += (k1 - k0) % kProgressEvery;
  });
  ctx.report(plan.owned, plan.owned);
  for (std::uint64_t b = 1; b < plan.blocks; ++b) accs[0]->merge(*accs[b]);
  if (ctx.states) {
    if constexpr (StatefulAccumulator<Acc>) {
      ctx.states->record(claim, accs[0]->state());
    } else {
      throw std::logic_error("shard run: claim " + claim +
                             " has a campaign whose accumulator keeps no state to merge");
    }
  }
  return std::move(*accs[0]);
}

}  // namespace ppfxt::numeric
