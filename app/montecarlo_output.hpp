// The command-line side of a campaign's output (studies/campaign.hpp does the work), shared by
// `ppfxt montecarlo` (app/cmd_montecarlo.cpp), `ppfxt merge` (app/cmd_merge.cpp) and the ranks of
// `ppfxt-mpi`: the scenario loaded with bad input as UsageError (exit 2), and the table per law
// printed from the typed summary.
#pragma once

#include <filesystem>
#include <string>

#include "studies/campaign.hpp"
#include "studies/model_scenario.hpp"

namespace ppfxt::app {

using studies::CampaignScenario;

/// The scenario file SCENARIO of the command line (studies::load_campaign_scenario); its
/// std::invalid_argument becomes UsageError.
CampaignScenario campaign_scenario_argument(const std::string& path,
                                            const studies::KernelCache& cache = {});

/// Prints the table per law (or, with `json`, the summary JSON) on stdout; `where` is the final
/// path of montecarlo.json.
void print_montecarlo_summary(const studies::CampaignReport& report, bool json,
                              const std::filesystem::path& where);

}  // namespace ppfxt::app
