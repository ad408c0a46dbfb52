// ppfxt montecarlo SCENARIO.toml --runs N [--seed S] [--shard K/N] [--threads T] [--lanes ISA]
//                  --out DIR [--json]
// (docs/design.md section 8): the robustness campaign of the scenario's [montecarlo] section
// (numeric/control/montecarlo.hpp), run by studies/campaign.hpp; this file parses the flags, calls
// it and prints. Writes DIR/montecarlo.json (summary per law, every run's
// record and the e1 envelopes; the shards' files merge exactly), DIR/runs.csv (one row per run
// and law), DIR/worst_<law>.csv (the worst run of each law, re-simulated with its samples),
// DIR/envelope_<law>.png (the band of e1 over all runs in the nominal funnel) and
// DIR/hist_<metric>.png. Prints a table per law (or the JSON with --json).
// Bad input (a scenario without [montecarlo], --runs 0, a bad --shard) is exit 2, nothing written.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/distribution.hpp"
#include "app/exit_status.hpp"
#include "app/merge.hpp"
#include "app/montecarlo_output.hpp"
#include "app/output_dir.hpp"
#include "app/progress.hpp"
#include "numeric/control/montecarlo.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/section4.hpp"
#include "numeric/report/montecarlo_json.hpp"
#include "studies/campaign.hpp"
#include "studies/model_scenario.hpp"

namespace ppfxt::app {

namespace {

/// Largest --runs: 10^7 runs of a 20 s scenario take about a CPU-year; a larger value is a typo.
constexpr std::uint64_t kMaxRuns = 10'000'000;
/// Largest --threads (as `simulate`).
constexpr std::uint64_t kMaxThreads = 4096;
/// Largest output written without --allow-large-output (as `simulate`): the records are held in
/// memory until written, and a campaign that large is more likely a typo than a plan.
constexpr std::uint64_t kMaxOutputBytes = 1'000'000'000;
/// Bytes one (run, law) record takes in montecarlo.json and runs.csv together: about 450 and
/// 250 (17-digit numbers); rounded up so the estimate does not understate the output.
constexpr std::uint64_t kBytesPerRecord = 1000;

struct MonteCarloCliOptions {
  std::string scenario, out, runs, seed = std::to_string(numeric::MonteCarloOptions{}.seed),
                                   shard = "0/1", threads = "0", lanes = "auto";
  bool json = false;
  bool allow_large_output = false;
  bool no_cache = false;
};

/// The place of the quantile `name` in numeric::kSummaryQuantileNames.
constexpr std::size_t quantile_at(std::string_view name) {
  for (std::size_t i = 0; i < std::size(numeric::kSummaryQuantileNames); ++i) {
    if (name == numeric::kSummaryQuantileNames[i]) return i;
  }
  throw std::logic_error("quantile_at: not a quantile of the summary");
}

int run_montecarlo_command(const MonteCarloCliOptions& o) {
  const CampaignScenario cs =
      campaign_scenario_argument(o.scenario, studies::KernelCache{!o.no_cache});
  const numeric::Scenario& sc = cs.scenario;
  numeric::MonteCarloOptions mo;
  mo.runs = parse_count("runs", o.runs, 1, kMaxRuns, "Monte Carlo runs");
  mo.seed = parse_count("seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                        "seed of the campaign");
  mo.shard = parse_shard(o.shard);
  mo.threads = static_cast<unsigned>(
      parse_count("threads", o.threads, 0, kMaxThreads, "worker threads, 0 = all cores"));
  try {
    mo.lanes = numeric::resolve_lane_isa(numeric::parse_lane_isa(o.lanes, "--lanes"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  Distribution* dist = distribution();
  if (dist) {
    if (mo.shard.count != 1) {
      throw UsageError(
          "--shard: ppfxt-mpi gives each process its shard (rank/size); leave "
          "--shard out");
    }
    mo.shard = dist->shard;
    // More processes than runs: the runs are split into --runs shards, one run each, and the
    // processes beyond them hold none (a shard with no run has no summary to report or merge).
    if (mo.shard.count > mo.runs) mo.shard.count = mo.runs;
  }
  if (dist && mo.shard.index >= mo.runs) {
    (void)dist->gather(std::string());  // collective: the writer skips an empty part
    return kDone;
  }
  if (mo.shard.index >= mo.runs) {
    throw UsageError(fmt::format(
        "--shard: {} runs split into {} shards: shard {}/{} would hold no run (shard K holds the "
        "runs i with i mod N = K: K < --runs)",
        mo.runs, mo.shard.count, mo.shard.index, mo.shard.count));
  }
  // The size limit concerns what is written: under ppfxt-mpi the writer writes all runs.
  const numeric::Shard written = dist ? numeric::Shard{} : mo.shard;
  const std::uint64_t owned = mo.runs / written.count + (written.index < mo.runs % written.count);
  const std::uint64_t estimate = owned * numeric::campaign_laws(sc).size() * kBytesPerRecord;
  if (estimate > kMaxOutputBytes && !o.allow_large_output) {
    throw UsageError(fmt::format(
        "--runs: {} runs of {} laws would write about {:.3g} GB of records, above the limit of "
        "{:.3g} GB: run fewer, split them with --shard K/N, or pass --allow-large-output",
        owned, numeric::campaign_laws(sc).size(), static_cast<double>(estimate) / 1e9,
        static_cast<double>(kMaxOutputBytes) / 1e9));
  }
  std::optional<StagedOutput> output;
  if (!dist || dist->writes) output.emplace("out", o.out, montecarlo_output_owned);
  std::unique_ptr<TerminalProgress> bar;
  if (stderr_is_terminal() && (!dist || dist->writes)) {
    bar = std::make_unique<TerminalProgress>();
    bar->start("montecarlo");
  }
  mo.progress = bar.get();
  studies::CampaignReport report;
  try {
    report = studies::run_campaign(cs, mo, PPFXT_VERSION);
  } catch (const numeric::DrawnRunError& e) {
    throw UsageError(e.what());
  }
  if (bar) fmt::print(stderr, "\r\033[K");  // the bar line is not kept
  if (dist) {
    const std::vector<std::string> parts =
        dist->gather(dump_json(studies::campaign_report_json(report)));
    if (!dist->writes) return kDone;
    std::vector<ShardReport> shards;
    for (std::size_t r = 0; r < parts.size(); ++r) {
      if (parts[r].empty()) continue;  // a process beyond the runs
      shards.push_back({fmt::format("rank {}", r), nlohmann::json::parse(parts[r])});
    }
    MergedMonteCarlo merged = merge_montecarlo_reports(shards);
    report = studies::campaign_report_of_merge(merged.report, std::move(merged.result));
  }
  output->write([&] { studies::write_campaign_output(sc, report, output->staging()); });
  output->commit();
  print_montecarlo_summary(report, o.json, output->target() / "montecarlo.json");
  return kDone;
}

}  // namespace

CampaignScenario campaign_scenario_argument(const std::string& path,
                                            const studies::KernelCache& cache) {
  try {
    return studies::load_campaign_scenario(path, cache);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

void print_montecarlo_summary(const studies::CampaignReport& report, bool json,
                              const std::filesystem::path& where) {
  if (json) {
    print_json(numeric::summary_json(report.summary));
    return;
  }
  const studies::CampaignHeader& h = report.header;
  fmt::print("{}: {} runs (shard {}/{}), seed {}\n", printable(h.scenario), h.runs, h.shard.index,
             h.shard.count, h.seed);
  fmt::print("{:<18} {:>6} {:>9} {:>19} {:>12} {:>12} {:>12} {:>6}\n", "law", "runs", "in funnel",
             "95% Clopper-Pearson", "median cost", "p95 |u1|pk", "p95 |e1|>Ts", "worst");
  constexpr std::size_t kMedian = quantile_at("median"), kP95 = quantile_at("p95");
  // "-": no value (no run reached Ts); "inf": beyond double (montecarlo.json has null there).
  const auto quantile = [](const numeric::QuantileSet& q, std::size_t at, const char* fmtstr) {
    const std::optional<double>& v = q.at[at];
    if (!v) return std::string("-");
    if (!std::isfinite(*v)) return std::string("inf");
    return fmt::format(fmt::runtime(fmtstr), *v);
  };
  for (const numeric::LawSummary& s : report.summary) {
    fmt::print(
        "{:<18} {:>6} {:>9.4f} {:>19} {:>12} {:>12} {:>12} {:>6}\n", s.name, s.runs, s.fraction,
        fmt::format("[{:.4f}, {:.4f}]", s.clopper_pearson_95.first, s.clopper_pearson_95.second),
        quantile(s.integral_u1_sq, kMedian, "{:.5g}"), quantile(s.peak_abs_u1, kP95, "{:.5g}"),
        quantile(s.max_abs_e1_after_Ts, kP95, "{:.4e}"), s.worst_run);
  }
  for (const numeric::LawSummary& s : report.summary) {
    if (s.stopped_non_finite == 0) continue;
    fmt::print(
        "{}: {} of {} runs stopped where the law had no finite value (counted as not in "
        "the funnel; records: stopped_non_finite)\n",
        s.name, s.stopped_non_finite, s.runs);
  }
  fmt::print("report: {}\n", where.string());
}

Command add_montecarlo_command(CLI::App& root) {
  auto options = std::make_shared<MonteCarloCliOptions>();
  CLI::App* app = root.add_subcommand("montecarlo",
                                      "Robustness campaign over a scenario's [montecarlo] ranges");
  app->add_option("scenario", options->scenario, "scenario file with a [montecarlo] section")
      ->required();
  app->add_option("--runs", options->runs, fmt::format("campaign size N, 1..{}", kMaxRuns))
      ->required();
  app->add_option("--seed", options->seed, "seed: run i is a pure function of (seed, i)")
      ->capture_default_str();
  app->add_option("--shard", options->shard, "run the runs i with i mod N = K (K/N)")
      ->capture_default_str();
  app->add_option("--threads", options->threads, "worker threads (0 = all cores)")
      ->capture_default_str();
  app->add_option("--lanes", options->lanes,
                  "runs stepped together in SIMD lanes: auto, avx512 (8), avx2 (4) or off")
      ->capture_default_str();
  app->add_option("--out", options->out, "output directory")->required();
  app->add_flag("--json", options->json, "print the summary per law as JSON on stdout");
  app->add_flag("--no-cache", options->no_cache,
                "compile a law.model kernel into a private folder, removed after: the kernel "
                "cache is neither read nor written");
  app->add_flag("--allow-large-output", options->allow_large_output,
                fmt::format("write more than {:.3g} GB of records (refused otherwise)",
                            static_cast<double>(kMaxOutputBytes) / 1e9));
  return {app, [options] { return run_montecarlo_command(*options); }};
}

}  // namespace ppfxt::app
