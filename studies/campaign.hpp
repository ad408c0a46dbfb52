// The work of `ppfxt montecarlo` (docs/design.md section 4) as library functions: the scenario
// file read once for the campaign, the campaign run with its model laws' axioms checked first,
// and its output written into a folder. The result is typed (CampaignReport: the run's header,
// the records and envelopes, the summary per law); montecarlo.json is its serialisation by
// campaign_report_json, the one place its header is written:
//   {"tool", "version", "scenario", "source", "scenario_fnv1a", "seed", "runs", "shard",
//    "laws", "summary", "records", "envelopes", "digest"}
// ("laws", "summary", "records", "envelopes": numeric/report/montecarlo_json.hpp; no lane width:
// every width gives the same digits, numeric/control/lane_simulation.hpp).
// "scenario_fnv1a" is the FNV-1a hash of the bytes of the scenario file that were parsed
// (numeric/engine/sampler.hpp stream_key): shards of different scenario files are refused by the
// merge even when their names agree. "digest" is the report's own
// (numeric/report/report_digest.hpp): the merge refuses a shard whose records or header do not
// match it.
// Errors: std::invalid_argument (bad input: the scenario file, a law, no [montecarlo] section, a
// drawn run that cannot run, numeric::DrawnRunError); std::runtime_error when a file cannot be
// written.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/control/lane_simulation.hpp"
#include "numeric/control/montecarlo.hpp"
#include "numeric/control/montecarlo_summary.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/engine/claim.hpp"
#include "studies/model_scenario.hpp"

namespace ppfxt::studies {

/// A scenario file loaded for a campaign: its model laws bound, every law built and its start
/// checked, with the hash of the bytes parsed.
struct CampaignScenario {
  numeric::Scenario scenario;
  ModelAxioms axioms;
  std::string fnv1a;  ///< 16 hex digits
};

/// Reads `path` once, hashes and parses those bytes (std::invalid_argument as above, also when
/// the scenario has no [montecarlo] section); `cache` says whether model kernels go through the
/// run-time cache (--no-cache).
CampaignScenario load_campaign_scenario(const std::string& path, const KernelCache& cache = {});

/// What a report says of the run that wrote it.
struct CampaignHeader {
  std::string tool = "ppfxt";
  std::string version;
  std::string scenario;  ///< the scenario's name
  std::string source;    ///< the scenario file as named on the command line
  std::string scenario_fnv1a;
  std::uint64_t seed = 0;
  std::uint64_t runs = 0;
  numeric::Shard shard;
};

/// A campaign (or the merge of its shards): the header, the result and its summary per law.
struct CampaignReport {
  CampaignHeader header;
  numeric::MonteCarloResult result;
  std::vector<numeric::LawSummary> summary;  ///< numeric::summarize(result)
};

/// The runs `o.shard` owns of the campaign of `cs` by `o`: the model laws' axioms at every drawn
/// e1(0) are checked first (studies/drawn_axioms.hpp), then numeric::run_montecarlo.
/// `version` is the tool's, for the header.
CampaignReport run_campaign(const CampaignScenario& cs, const numeric::MonteCarloOptions& o,
                            const std::string& version);

/// The report of merged shards: `merged` is the merged montecarlo.json (its header taken from the
/// shards' files, read by the merge, with "shard" "0/1"), `result` the merged campaign.
/// std::invalid_argument when a header key is missing or not of its type.
CampaignReport campaign_report_of_merge(const nlohmann::json& merged,
                                        numeric::MonteCarloResult result);

/// montecarlo.json of the report (see above), sealed with its digest.
nlohmann::json campaign_report_json(const CampaignReport& report);

/// Writes montecarlo.json, runs.csv, worst_<law>.csv (the worst run of each law re-simulated with
/// its samples, by the report's seed and lane step) and, when gnuplot was found at configure
/// time, envelope_<law>.png and hist_<metric>.png into `dir` (a staging folder).
void write_campaign_output(const numeric::Scenario& sc, const CampaignReport& report,
                           const std::filesystem::path& dir);

}  // namespace ppfxt::studies
