// The output of `ppfxt verify` (app/cmd_verify.cpp) written by one function, so that the single
// run, `ppfxt merge` of shard folders (app/merge.hpp) and the writing rank of `ppfxt-mpi` produce
// it by the same code: the figures, verification.json and verification.md in the staging folder
// of --out, then the summary table (or the report JSON) on stdout.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/output_dir.hpp"
#include "app/verify_outcome.hpp"
#include "numeric/engine/campaign_state.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::app {

/// Every claim `ppfxt verify` knows: the numeric ones, then the symbolic identities when ppfxt
/// links symbolic/.
numeric::Registry verify_registry();

/// The run parameters of a report and how it is printed.
struct VerifyRun {
  std::uint64_t seed = 0, samples = 0;
  numeric::Shard shard{};
  std::string only = "*";
  double check_seconds = 0;  ///< wall time of the claims
  bool json = false;         ///< print the report JSON instead of the table
  Strictness strict{};
};

/// The "shard_state" of a shard's verification.json: per claim id {"campaigns": [state...],
/// "findings": [...]} (numeric/engine/campaign_state.hpp).
nlohmann::json shard_state_json(const std::vector<numeric::ClaimRecord>& records,
                                const numeric::CampaignStates& states);

/// Writes the figures and the report into output's staging folder, commits it, prints; returns
/// the exit code (verify_outcome.hpp). `shard_state` (null for a whole run) goes into
/// verification.json.
int write_verify_output(StagedOutput& output, const std::vector<numeric::ClaimRecord>& records,
                        const VerifyRun& run, const nlohmann::json& shard_state = nullptr);

}  // namespace ppfxt::app
