// The studies of `ppfxt verify`, `ppfxt certify` and `ppfxt model check` (docs/design.md section
// 1): each runs its claims and returns the typed report (numeric/report/report.hpp VerifyReport:
// records, findings, run), which numeric/report writes; app/ parses the flags, writes and prints.
//   verify        every claim of verify_registry() that --only selects, in registry order; a shard
//                 run (shard.count > 1) keeps its campaigns' accumulators for the merge as the
//                 report's shard_state (numeric/engine/campaign_state.hpp);
//   certify       the interval (Arb ball) certificates of numeric/claims/certified.hpp;
//   check_model   the axiom claims of a model file (numeric/claims/model_axioms.hpp).
// Bad options throw studies::InputError naming the option (studies/input_error.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/claims/model_axioms.hpp"
#include "numeric/engine/campaign_state.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/report/report.hpp"
#include "studies/input_error.hpp"
#include "symbolic/model.hpp"

namespace ppfxt::studies {

/// Every claim `ppfxt verify` knows: the numeric ones, then the symbolic identities.
numeric::Registry verify_registry();

/// The specs of `registry` whose id matches the glob `only`, in registry order. Throws
/// InputError("only", ...) when none does.
std::vector<const numeric::ClaimSpec*> select_claims(const numeric::Registry& registry,
                                                     const std::string& only);

struct VerifyOptions {
  std::uint64_t seed = numeric::RunContext{}.seed;
  std::uint64_t samples = 0;  ///< 0: each claim's own default
  numeric::Shard shard{};
  std::string only = "*";
  unsigned threads = numeric::RunContext{}.threads;
  std::uint64_t max_boxes = 0;  ///< each branch and bound's box budget (0: its own default)
  double max_seconds = 0;       ///< each branch and bound's time budget (0: its own default)
  /// Keep the campaigns' states in the report (shard_state) even for one shard: an MPI rank's
  /// report is merged by the writer whatever the number of ranks.
  bool record_states = false;
  numeric::Progress* progress = nullptr;  ///< may be null
  std::string version = "unknown";        ///< written into the report (PPFXT_VERSION)
};

/// Runs the claims `options.only` selects (it must match one: select_claims). The report's
/// run.wall_seconds is the wall time of the claims.
numeric::VerifyReport verify(const numeric::Registry& registry, const VerifyOptions& options);

/// The "shard_state" of a shard's verification.json: per claim id {"campaigns": [state...],
/// "findings": [...]} (numeric/engine/campaign_state.hpp).
nlohmann::json shard_state_json(const std::vector<numeric::ClaimRecord>& records,
                                const numeric::CampaignStates& states);

/// What makes a verify or certify run a strict failure (exit 1).
struct Strictness {
  bool fails = false;      ///< --strict
  bool undecided = false;  ///< --strict-undecided (implies --strict)
};

/// True when `strict` asks for it and a record's verdict is `fails` (or, under
/// `undecided`, `undecided`: a proof that did not finish). `misprint` and `loose` are findings
/// about the paper, not failures of a claim as the suite states it, so they never count. Throws
/// std::logic_error for a record without a verdict.
bool strict_failure(const std::vector<numeric::ClaimRecord>& records, const Strictness& strict);

/// The interval certificates `ppfxt certify` runs.
numeric::Registry certify_registry();

struct CertifyOptions {
  std::string only = "*";
  std::uint64_t max_boxes = 0;  ///< box budget of each search (0: each certificate's own)
  double max_seconds = 0;       ///< time budget of each search in seconds (0: none)
};

/// Runs the certificates of `registry` (certify_registry(); the records point into it) that
/// `options.only` selects. Throws InputError("only", ...) when it matches none (naming the
/// certified claims), InputError("max-seconds", ...) unless max_seconds is a finite number >= 0.
std::vector<numeric::ClaimRecord> certify(const numeric::Registry& registry,
                                          const CertifyOptions& options);

/// A model file's axioms checked: the model's trees and claims (the claims refer to `model`, the
/// report's records point into `specs`: a ModelCheck moves but is not copied), the report (its
/// run's `only` is "model.<name>", its wall seconds the sum of the claims') and whether every axiom
/// holds or is certified.
struct ModelCheck {
  ModelCheck() = default;
  ModelCheck(const ModelCheck&) = delete;
  ModelCheck& operator=(const ModelCheck&) = delete;
  ModelCheck(ModelCheck&&) = default;
  ModelCheck& operator=(ModelCheck&&) = default;

  std::unique_ptr<const numeric::AxiomModel> model;
  std::vector<numeric::ClaimSpec> specs;
  numeric::VerifyReport report;
  bool all_hold = false;
};

ModelCheck check_model(const symbolic::Model& model, const std::string& version);

}  // namespace ppfxt::studies
