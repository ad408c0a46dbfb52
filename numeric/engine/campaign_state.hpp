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
// does not depend on the order of the parts (MarginTally: counts, and ties that go to the lower
// sample index). A claim whose campaign has an accumulator without them is marked `unmergeable`
// and the merge refuses it by id.
// Throws std::logic_error when a replay asks for a campaign the shards did not record.
#pragma once

#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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
  /// record: a campaign of `claim` whose accumulator keeps no state.
  void mark_unmergeable(const std::string& claim) {
    std::lock_guard lock(mutex_);
    unmergeable_.insert(claim);
  }
  /// The states recorded for `claim` (empty: the claim ran no campaign).
  std::vector<nlohmann::json> recorded(const std::string& claim) const {
    std::lock_guard lock(mutex_);
    const auto it = recorded_.find(claim);
    return it == recorded_.end() ? std::vector<nlohmann::json>{} : it->second;
  }
  bool unmergeable(const std::string& claim) const {
    std::lock_guard lock(mutex_);
    return unmergeable_.count(claim) > 0;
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
  std::set<std::string> unmergeable_;
  std::map<std::string, std::vector<std::vector<nlohmann::json>>> replay_;
  std::map<std::string, std::size_t> cursor_;
};

}  // namespace ppfxt::numeric
