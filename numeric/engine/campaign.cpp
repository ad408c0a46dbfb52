#include "numeric/engine/campaign.hpp"

#include <algorithm>

namespace ppfxt::numeric {

namespace {

/// Blocks of a campaign. The block bounds fix the order in which floating-point accumulators add
/// up (RatioStats' sum of logarithms), so they are a constant of the report, not of the machine:
/// the owned samples are cut into kCampaignBlocks halves, which keeps the two cores of the
/// machine ppfxt is sized for busy; a different count would change the last bits of such sums.
constexpr std::uint64_t kCampaignBlocks = 2;
/// Below this many owned samples per block a campaign is one block (thread start-up would cost
/// more than the samples).
constexpr std::uint64_t kMinSamplesPerBlock = 512;

}  // namespace

std::uint64_t CampaignPlan::begin(std::uint64_t b) const {
  const std::uint64_t size = (owned + blocks - 1) / blocks;  // the last block may be shorter
  return std::min(owned, b * size);
}

CampaignPlan plan_campaign(const Shard& shard, std::uint64_t n) {
  CampaignPlan plan;
  plan.shard = shard;
  plan.owned = n > shard.index ? (n - shard.index - 1) / shard.count + 1 : 0;
  plan.blocks = plan.owned >= kCampaignBlocks * kMinSamplesPerBlock ? kCampaignBlocks : 1;
  return plan;
}

}  // namespace ppfxt::numeric
