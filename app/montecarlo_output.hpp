// The output of `ppfxt montecarlo` (app/cmd_montecarlo.cpp) as one value, so that a single run,
// the merge of shard folders (`ppfxt merge`, app/merge.hpp) and the ranks of `ppfxt-mpi` write it
// by the same code: montecarlo.json is
//   {"tool", "version", "scenario", "source", "scenario_fnv1a", "seed", "runs", "shard",
//    "lanes", "laws", "summary", "records", "envelopes", "digest"}
// (numeric/control/montecarlo.hpp to_json plus the run parameters; "lanes" is the instruction set
// of the lane step the runs used, numeric/control/lane_simulation.hpp, or "off"). "scenario_fnv1a"
// is the FNV-1a hash of the scenario file's bytes (numeric/engine/sampler.hpp stream_key): shards
// of different scenario files are refused by the merge even when their names agree. "digest"
// is the report's own (numeric/report/report_digest.hpp): the merge refuses a shard whose
// records or header do not match it.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "numeric/control/montecarlo.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/report/montecarlo_json.hpp"
#include "studies/model_scenario.hpp"

namespace ppfxt::app {

/// A scenario file loaded for a campaign, with the hash of its bytes. Throws UsageError when the
/// file cannot be read or parsed, a law cannot be built, or it has no [montecarlo] section;
/// `cache` says whether model kernels go through the run-time cache (--no-cache).
struct CampaignScenario {
  numeric::Scenario scenario;
  std::string fnv1a;  ///< 16 hex digits
};
CampaignScenario load_campaign_scenario(const std::string& path,
                                        const studies::KernelCache& cache = {});

/// montecarlo.json of the campaign `res` (the runs `o.shard` owns) of `sc`.
nlohmann::json montecarlo_report(const CampaignScenario& sc, const numeric::MonteCarloOptions& o,
                                 const numeric::MonteCarloResult& res);

/// Writes montecarlo.json (`report`), runs.csv, worst_<law>.csv and, when gnuplot was found at
/// configure time, the figures into `dir` (a staging folder).
void write_montecarlo_output(const numeric::Scenario& sc, const nlohmann::json& report,
                             const numeric::MonteCarloResult& res,
                             const std::filesystem::path& dir);

/// Prints the table per law (or, with `json`, the summary JSON) on stdout; `where` is the final
/// path of montecarlo.json.
void print_montecarlo_summary(const nlohmann::json& report, bool json,
                              const std::filesystem::path& where);

}  // namespace ppfxt::app
