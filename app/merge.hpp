// The merge of a campaign's shards (`ppfxt merge`, app/cmd_merge.cpp, and `ppfxt-mpi`,
// app/distribution.hpp): the reports of the runs `--shard 0/N` ... `--shard N-1/N` of one
// campaign become the report of the whole campaign, identical to the single run `--shard 0/1`
// for the same seed (timings aside).
//
// A set of shards is refused (UsageError, exit 2, naming the shards) when
//   - a shard K/N is missing, or two reports are the same shard K/N;
//   - the reports disagree on what they are shards of: the tool version, the seed, the shard
//     count N, and for montecarlo the scenario (name and file hash), the run count and the laws;
//     for verify the claim selection (--only), the sample count (--samples) and the claims run;
//   - a report does not match its digest (numeric/report/report_digest.hpp: a record, the
//     header or a state edited or damaged since its shard run wrote it), or has none;
//   - a report is not one a shard run writes (its records do not belong to its shard, a run or
//     a law twice, a law the campaign does not simulate, a key is missing).
// The merged montecarlo report carries the digest of the single run's (the same bytes).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/control/montecarlo.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/report/montecarlo_json.hpp"

namespace ppfxt::app {

/// One shard's report: `name` says where it came from in messages ("shards/s0", "rank 1").
struct ShardReport {
  std::string name;
  nlohmann::json report;
};

/// The merged montecarlo.json and the campaign it describes.
struct MergedMonteCarlo {
  nlohmann::json report;
  numeric::MonteCarloResult result;
};
MergedMonteCarlo merge_montecarlo_reports(const std::vector<ShardReport>& shards);

/// The merged verify run: the records in registry order, as the single run returns them.
struct MergedVerify {
  std::uint64_t seed = 0, samples = 0;
  std::string only;
  std::vector<numeric::ClaimRecord> records;
};
/// `registry` must be the one the shards ran (the same version): the claims of the reports are
/// looked up in it by id. A claim whose campaign keeps no state to merge is refused, unless
/// `rerun_unmergeable` (ppfxt-mpi's writer): then it is run whole here, with a note on stderr.
MergedVerify merge_verify_reports(const std::vector<ShardReport>& shards,
                                  const numeric::Registry& registry, unsigned threads,
                                  bool rerun_unmergeable = false);

/// The shard K/N of a report's "shard" text; throws UsageError naming `name` when it is not one.
numeric::Shard report_shard(const std::string& name, const nlohmann::json& report);

}  // namespace ppfxt::app
