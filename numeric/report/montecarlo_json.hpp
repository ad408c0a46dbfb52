// The JSON of a Monte Carlo campaign (numeric/control/montecarlo.hpp): the typed summary per law
// (numeric/control/montecarlo_summary.hpp) and the whole result (records and envelopes), the one
// place their schema is written. A shard's result is read back by from_json to merge shards.
// Numbers beyond double are written null (JSON has no infinity); a summary names such places in
// "non_finite", so that they are told apart from an absent quantile (also null).
// from_json throws nlohmann::json::exception on a document of another shape.
#pragma once

#include <nlohmann/json.hpp>

#include "numeric/control/montecarlo.hpp"
#include "numeric/control/montecarlo_summary.hpp"

namespace ppfxt::numeric {

/// The summary per law: [{"name", "runs", "in_funnel", "fraction", "clopper_pearson_95",
/// "never_entered_residual", "stopped_non_finite", "quantiles": {quantity: {"min", "p05",
/// "median", "p95", "max"}}, "worst_run", "non_finite"}].
nlohmann::json summary_json(const std::vector<LawSummary>& summary);
/// summary_json(summarize(r)).
nlohmann::json summary_json(const MonteCarloResult& r);

/// Everything: {"laws", "summary", "records", "envelopes"}.
nlohmann::json to_json(const MonteCarloResult& r);
MonteCarloResult from_json(const nlohmann::json& j);

}  // namespace ppfxt::numeric
