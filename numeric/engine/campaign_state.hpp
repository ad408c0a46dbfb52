// The states of a claim's campaigns, kept by a shard run and merged by `ppfxt merge`
// (docs/design.md section 5). A sampled claim's record is a function of its campaigns' accumulators
// (numeric/engine/campaign.hpp), not of its samples one by one, so shards of a verify run merge
// exactly when each shard keeps its accumulators and the merge runs the claim's checker again
// with the merged accumulators in place of the samples:
//   record: run_campaign stores acc.state() after each campaign of the claim, in call order;
//   replay: run_campaign evaluates no sample: it returns the merge, in shard order, of the
//           accumulators load_state() rebuilds from the shards' states of that campaign.
// An accumulator is mergeable when it has `nlohmann::json state() const` and
// `void load_state(const nlohmann::json&)` (a round trip to the same accumulator) and its merge
// does not depend on the order of the parts: counts, worst points whose ties go to the lower
// sample index (MarginTally, FormAgreement, DeviationStats, RatioStats), exact sums (ExactSum).
// Every accumulator of a claim is one (run_campaign refuses another in a shard run).
// Throws std::logic_error when a replay asks for a campaign the shards did not record.
//
// replay_claim(spec, ctx, shards) is the merge of one claim (`ppfxt merge`, ppfxt-mpi's writer
// and the tests alike): the claim's checker runs again, each of its campaigns replaying the
// shards' states of that campaign; so what a checker does after its campaigns (rechecks of the
// merged near misses, located suprema, the verdict) is done once, on the merged accumulators.
#pragma once

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

class CampaignStates {
 public:
  enum class Mode { record, replay };
  explicit CampaignStates(Mode mode) : mode_(mode) {}
  Mode mode() const { return mode_; }

  /// record: the state of the next campaign of `claim`.
  void record(const std::string& claim, nlohmann::json state) {
    std::lock_guard lock(mutex_);
    recorded_[claim].push_back(std::move(state));
  }
  /// The states recorded for `claim` (empty: the claim ran no campaign).
  std::vector<nlohmann::json> recorded(const std::string& claim) const {
    std::lock_guard lock(mutex_);
    const auto it = recorded_.find(claim);
    return it == recorded_.end() ? std::vector<nlohmann::json>{} : it->second;
  }

  /// replay: the shards' states of every campaign of `claim`, [campaign][shard].
  void set_replay(const std::string& claim, std::vector<std::vector<nlohmann::json>> states) {
    std::lock_guard lock(mutex_);
    replay_[claim] = std::move(states);
    cursor_[claim] = 0;
  }
  /// replay: the shards' states of the next campaign of `claim`.
  std::vector<nlohmann::json> next_replay(const std::string& claim) {
    std::lock_guard lock(mutex_);
    const auto it = replay_.find(claim);
    std::size_t& k = cursor_[claim];
    if (it == replay_.end() || k >= it->second.size()) {
      throw std::logic_error("merge: claim " + claim +
                             " ran a campaign that its shards did not record");
    }
    return it->second[k++];
  }

 private:
  Mode mode_;
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<nlohmann::json>> recorded_;
  std::map<std::string, std::vector<std::vector<nlohmann::json>>> replay_;
  std::map<std::string, std::size_t> cursor_;
};

/// The record of `spec` merged from its shards: shards[k] holds the states shard k/N recorded for
/// it (CampaignStates::recorded), one per campaign in call order. `ctx` is the run's context
/// (seed, samples, threads; its shard and states are replaced). Throws std::invalid_argument when
/// the shards ran different numbers of campaigns or none (a claim without campaigns is not
/// replayed: every shard computed it whole), and what the accumulators' load_state throws on a
/// state no shard run writes.
inline ClaimRecord replay_claim(const ClaimSpec& spec, RunContext ctx,
                                const std::vector<std::vector<nlohmann::json>>& shards) {
  if (shards.empty() || shards.front().empty()) {
    throw std::invalid_argument("merge: claim " + spec.id + " has no campaign states to replay");
  }
  std::vector<std::vector<nlohmann::json>> campaigns(shards.front().size());
  for (std::size_t k = 0; k < shards.size(); ++k) {
    if (shards[k].size() != campaigns.size()) {
      throw std::invalid_argument("merge: claim " + spec.id + ": shard " + std::to_string(k) +
                                  " ran " + std::to_string(shards[k].size()) +
                                  " campaigns, shard 0 " + std::to_string(campaigns.size()));
    }
    for (std::size_t c = 0; c < campaigns.size(); ++c) campaigns[c].push_back(shards[k][c]);
  }
  CampaignStates replay(CampaignStates::Mode::replay);
  replay.set_replay(spec.id, std::move(campaigns));
  ctx.shard = Shard{};
  ctx.states = &replay;
  return Registry::run_one(spec, ctx);
}

}  // namespace ppfxt::numeric
