// The output of `ppfxt verify` (app/cmd_verify.cpp) written by one function, so that the single
// run, `ppfxt merge` of shard folders (app/merge.hpp) and the writing rank of `ppfxt-mpi` produce
// it by the same code: the figures, verification.json and verification.md (numeric/report/
// report.hpp) in the staging folder of --out, then the summary table (or the report JSON) on
// stdout. The run itself is studies/verify.hpp.
// The exit code of `ppfxt verify` and `ppfxt certify` (docs/design.md section 8): 0 when the run is
// done; 1 when studies::strict_failure (--strict and a claim `fails`, --strict-undecided and one
// `fails` or is `undecided`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/output_dir.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/report/report.hpp"
#include "studies/verify.hpp"

namespace ppfxt::app {

using studies::Strictness;
using studies::verify_registry;

/// kStrictFailure when studies::strict_failure, else kDone.
inline int verify_exit_code(const std::vector<numeric::ClaimRecord>& records,
                            const Strictness& strict) {
  return studies::strict_failure(records, strict) ? kStrictFailure : kDone;
}

/// Writes the figures and `report` into output's staging folder, commits it, prints the table
/// (or with `json` the report JSON); returns the exit code under `strict`.
int write_verify_output(StagedOutput& output, const numeric::VerifyReport& report, bool json,
                        const Strictness& strict);

/// The run parameters of a merged report and how it is printed (`ppfxt merge`, ppfxt-mpi).
struct VerifyRun {
  std::uint64_t seed = 0, samples = 0;
  numeric::Shard shard{};
  std::string only = "*";
  double check_seconds = 0;  ///< wall time of the claims
  bool json = false;         ///< print the report JSON instead of the table
  Strictness strict{};
};

/// The same for records merged from shards; `shard_state` (null for a whole run) goes into
/// verification.json.
int write_verify_output(StagedOutput& output, const std::vector<numeric::ClaimRecord>& records,
                        const VerifyRun& run, const nlohmann::json& shard_state = nullptr);

}  // namespace ppfxt::app
