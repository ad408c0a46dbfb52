// Shared by the tests that shards of a claim merge to its single run
// (tests/numeric/claims/shard_merge_test.cpp): a claim run whole and as N shards that record
// their campaigns (numeric/engine/campaign_state.hpp), the shards merged as `ppfxt merge` does
// (numeric::replay_claim), and the merged record compared with the whole run's, timings aside.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "numeric/engine/campaign_state.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

/// A record as the report has it (its JSON and its findings), without the timing.
inline nlohmann::json untimed(const ClaimRecord& r) {
  nlohmann::json j = to_json(r);
  j.erase("seconds");
  nlohmann::json findings = nlohmann::json::array();
  for (const auto& f : r.result.findings) findings.push_back(to_json(f));
  j["findings"] = findings;
  // Through text, as a shard's report reaches the merge (NaN is written as null).
  return nlohmann::json::parse(j.dump());
}

/// What expect_shards_merge_to_single saw.
struct ShardMergeSeen {
  std::size_t campaigns = 0;         ///< campaigns of the claim (0: computed whole)
  std::uint64_t single_samples = 0;  ///< samples of the whole run's record (sampled claims)
  std::uint64_t shard0_samples = 0;  ///< samples of shard 0's record
};

/// Runs `spec` as `shards` shards on `ctx` (seed, samples, threads) and, when it runs sample
/// campaigns, whole, and expects the shards' merge to be the whole run's record, timings aside.
/// A claim without campaigns is computed whole by every shard (nothing but run_campaign reads
/// the shard; `ppfxt merge` refuses shards that disagree on it): it runs once, as shard 0.
inline ShardMergeSeen expect_shards_merge_to_single(const ClaimSpec& spec, const RunContext& ctx,
                                                    std::uint64_t shards) {
  SCOPED_TRACE("claim " + spec.id + ", " + std::to_string(shards) + " shards");
  ShardMergeSeen seen;
  RunContext whole = ctx;
  whole.shard = Shard{};
  whole.states = nullptr;
  std::vector<std::vector<nlohmann::json>> states;
  for (std::uint64_t k = 0; k < shards; ++k) {
    CampaignStates rec(CampaignStates::Mode::record);
    RunContext part = whole;
    part.shard = Shard{k, shards};
    part.states = &rec;
    const ClaimRecord r = Registry::run_one(spec, part);
    // Through text, as a shard's report reaches the merge.
    states.push_back(nlohmann::json::parse(nlohmann::json(rec.recorded(spec.id)).dump())
                         .get<std::vector<nlohmann::json>>());
    if (k > 0) continue;
    seen.shard0_samples = r.result.samples;
    seen.campaigns = states.front().size();
    if (seen.campaigns == 0) return seen;
  }
  const ClaimRecord single = Registry::run_one(spec, whole);
  seen.single_samples = single.result.samples;
  EXPECT_EQ(untimed(replay_claim(spec, whole, states)), untimed(single));
  return seen;
}

}  // namespace ppfxt::numeric
