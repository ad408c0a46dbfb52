// ppfxt montecarlo SCENARIO.toml --runs N [--seed S] [--shard K/N] [--threads T] [--lanes ISA]
//                  --out DIR [--json]
// (DESIGN.md section 4): the robustness campaign of the scenario's [montecarlo] section
// (numeric/control/montecarlo.hpp). Writes DIR/montecarlo.json (summary per law, every run's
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
#include <sstream>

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
#include "numeric/engine/sampler.hpp"
#include "numeric/engine/workers.hpp"
#include "numeric/report/gnuplot.hpp"
#include "numeric/report/json_text.hpp"
#include "numeric/report/montecarlo_json.hpp"
#include "numeric/report/report_digest.hpp"
#include "numeric/report/scenario_output.hpp"
#include "studies/model_scenario.hpp"

namespace ppfxt::app {

namespace {

/// Largest --runs: 10^7 runs of a 20 s scenario take about a CPU-year; a larger value is a typo.
constexpr std::uint64_t kMaxRuns = 10'000'000;
/// Largest --threads (as `simulate`).
constexpr std::uint64_t kMaxThreads = 4096;
/// Bins of each histogram figure.
constexpr int kHistogramBins = 30;
/// Relative width of the one bin of a histogram whose values are all equal and so large that
/// lo + 1 rounds to lo: narrow enough to read as a single value, wide enough for gnuplot to draw.
constexpr double kSingleValueBin = 1.0 / 64;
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

/// The histogram of v as a step outline (x at bin edges), for gnuplot's lines style. Values that
/// are not finite are left out (a run whose law failed may have none to show); the bins are
/// computed on v scaled by its largest magnitude, so that no difference of two values can
/// overflow (a campaign's costs may span [1e-300, 1e300]).
numeric::PlotSeries histogram(const std::string& title, std::vector<double> v) {
  numeric::PlotSeries s;
  s.title = title;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return s;
  const auto [lo_it, hi_it] = std::minmax_element(v.begin(), v.end());
  double lo = *lo_it, hi = *hi_it;
  if (!(hi > lo)) {  // one value: the bin [lo, lo + 1], or one of relative width kSingleValueBin
    hi = lo + 1 > lo ? lo + 1 : lo + std::fabs(lo) * kSingleValueBin;
    if (!std::isfinite(hi)) hi = lo, lo -= std::fabs(lo) * kSingleValueBin;
  }
  const double scale = std::max(std::fabs(lo), std::fabs(hi));
  const double span = hi / scale - lo / scale;  // in (0, 2]
  std::vector<double> count(kHistogramBins, 0);
  for (double x : v) {
    const double at = (x / scale - lo / scale) / span * kHistogramBins;
    const double bin = std::clamp(std::floor(at), 0.0, static_cast<double>(kHistogramBins - 1));
    count[static_cast<std::size_t>(bin)] += 1;
  }
  const auto edge = [&](int b) {  // lo + b (hi - lo) / bins, without forming hi - lo
    return b == kHistogramBins ? hi : scale * (lo / scale + span * b / kHistogramBins);
  };
  s.x.push_back(lo);
  s.y.push_back(0);
  for (int b = 0; b < kHistogramBins; ++b) {
    s.x.push_back(edge(b)), s.y.push_back(count[static_cast<std::size_t>(b)]);
    s.x.push_back(edge(b + 1)), s.y.push_back(count[static_cast<std::size_t>(b)]);
  }
  s.x.push_back(hi);
  s.y.push_back(0);
  return s;
}

void draw_figures(const numeric::Scenario& sc, const numeric::MonteCarloResult& r,
                  const std::filesystem::path& dir) {
  struct Metric {
    const char* key;
    const char* label;
    std::optional<double> (*of)(const numeric::MonteCarloRecord&);  ///< none: no value to show
  };
  const Metric metrics[] = {
      {"integral_u1_sq", "int u1^2 dt [N^2 s]",
       [](const numeric::MonteCarloRecord& r) { return std::optional(r.integral_u1_sq); }},
      {"peak_abs_u1", "peak |u1| [N]",
       [](const numeric::MonteCarloRecord& r) { return std::optional(r.peak_abs_u1); }},
      {"max_abs_e1_after_Ts", "max |e1| after Ts [rad]",
       [](const numeric::MonteCarloRecord& r) { return r.max_abs_e1_after_Ts; }}};
  for (const auto& m : metrics) {
    numeric::Figure f;
    f.name = std::string("hist_") + m.key;
    f.title = sc.name + ": " + m.label + " over the Monte Carlo runs";
    f.x.label = m.label;
    f.y.label = "runs";
    for (const auto& law : r.laws) {
      std::vector<double> v;
      for (const auto& rec : r.records) {
        if (const auto x = m.of(rec); rec.law == law && x) v.push_back(*x);
      }
      f.series.push_back(histogram(law, std::move(v)));
    }
    // No value to show (no run reached Ts, or every value beyond what gnuplot reads): no figure.
    if (numeric::has_drawable_point(f)) numeric::render_png(f, dir / (f.name + ".png"));
  }
  const auto laws = numeric::campaign_laws(sc);
  for (std::size_t l = 0; l < laws.size(); ++l) {
    const numeric::Envelope& e = r.envelopes[l];
    numeric::Figure f;
    f.name = "envelope_" + laws[l]->name;
    f.title = sc.name + ": e1 of every run (" + laws[l]->label + ") in the nominal funnel";
    f.x.label = "t [s]";
    f.y.label = "e1 [rad]";
    numeric::PlotBand runs{"e1 over all runs", {}, {}, {}, 0.5, true};
    numeric::PlotSeries kl{"K_l (nominal)", {}, {}, numeric::PlotStyle::dashed_lines, 1.5};
    numeric::PlotSeries ku{"K_u (nominal)", {}, {}, numeric::PlotStyle::dashed_lines, 1.5};
    const auto& fp = laws[l]->funnel;
    for (std::size_t k = 0; k < e.e1_min.size(); ++k) {
      if (!std::isfinite(e.e1_min[k])) continue;
      const double t = static_cast<double>(k) * e.dt;
      runs.x.push_back(t), runs.lower.push_back(e.e1_min[k]), runs.upper.push_back(e.e1_max[k]);
      kl.x.push_back(t), kl.y.push_back(lemmas::pf(fp.pf, lemmas::PfSide::lower, t, fp.params));
      ku.x.push_back(t), ku.y.push_back(lemmas::pf(fp.pf, lemmas::PfSide::upper, t, fp.params));
    }
    f.bands.push_back(std::move(runs));
    f.series.push_back(std::move(kl));
    f.series.push_back(std::move(ku));
    if (numeric::has_drawable_point(f)) numeric::render_png(f, dir / (f.name + ".png"));
  }
}

void write_runs_csv(const std::filesystem::path& path, const numeric::MonteCarloResult& r) {
  std::ofstream out(path);
  out << "index,law,in_funnel,exit_time,integral_u1_sq,peak_abs_u1,max_abs_e1_after_Ts,"
         "t_enter_residual,J_alpha,L_a,m_e,d_amp,d_freq,d_phase,x1_0,x2_0\n";
  const auto num = [](double x) { return fmt::format("{:.17g}", x); };
  const auto opt = [&](const std::optional<double>& x) { return x ? num(*x) : std::string(); };
  for (const auto& rec : r.records) {
    const auto& d = rec.draw;
    out << rec.index << ',' << rec.law << ',' << (rec.in_funnel ? 1 : 0) << ','
        << opt(rec.exit_time) << ',' << num(rec.integral_u1_sq) << ',' << num(rec.peak_abs_u1)
        << ',' << opt(rec.max_abs_e1_after_Ts) << ',' << opt(rec.t_enter_residual) << ','
        << num(d.plant.J_alpha) << ',' << num(d.plant.L_a) << ',' << num(d.plant.m_e) << ','
        << num(d.plant.d_amp) << ',' << num(d.plant.d_freq) << ',' << num(d.plant.d_phase) << ','
        << num(d.x1_0) << ',' << num(d.x2_0) << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string() + " (disk full?)");
}

int run_montecarlo_command(const MonteCarloCliOptions& o) {
  const CampaignScenario cs = load_campaign_scenario(o.scenario, studies::KernelCache{!o.no_cache});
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
  }
  // Every shard runs at least one run (an empty shard has no summary to report or merge).
  if (mo.shard.count > mo.runs && dist) {
    throw UsageError(fmt::format(
        "--runs: {} runs on {} processes: a process would have no run (run at most {} processes, "
        "or more runs)",
        mo.runs, mo.shard.count, mo.runs));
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
  numeric::MonteCarloResult res;
  try {
    res = numeric::run_montecarlo(sc, mo);
  } catch (const numeric::DrawnRunError& e) {
    throw UsageError(e.what());
  }
  if (bar) fmt::print(stderr, "\r\033[K");  // the bar line is not kept
  nlohmann::json j = montecarlo_report(cs, mo, res);
  if (dist) {
    const std::vector<std::string> parts = dist->gather(dump_json(j));
    if (!dist->writes) return kDone;
    std::vector<ShardReport> shards;
    for (std::size_t r = 0; r < parts.size(); ++r) {
      shards.push_back({fmt::format("rank {}", r), nlohmann::json::parse(parts[r])});
    }
    MergedMonteCarlo merged = merge_montecarlo_reports(shards);
    j = std::move(merged.report);
    res = std::move(merged.result);
  }
  output->write([&] { write_montecarlo_output(sc, j, res, output->staging()); });
  output->commit();
  print_montecarlo_summary(j, o.json, output->target() / "montecarlo.json");
  return kDone;
}

}  // namespace

CampaignScenario load_campaign_scenario(const std::string& path,
                                        const studies::KernelCache& cache) {
  CampaignScenario out;
  try {
    out.scenario = studies::load_scenario_with_models(path, cache);
    for (const auto& r : out.scenario.runs) (void)numeric::make_law(r);
    numeric::check_law_start(out.scenario);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (!out.scenario.montecarlo) {
    throw UsageError(path +
                     ": has no [montecarlo] section (the ranges of the campaign: README, "
                     "\"ppfxt montecarlo\")");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  out.fnv1a = fmt::format("{:016x}", numeric::stream_key(bytes.str()));
  return out;
}

nlohmann::json montecarlo_report(const CampaignScenario& cs, const numeric::MonteCarloOptions& mo,
                                 const numeric::MonteCarloResult& res) {
  nlohmann::json j = numeric::to_json(res);
  j["tool"] = "ppfxt";
  j["version"] = PPFXT_VERSION;
  j["scenario"] = cs.scenario.name;
  j["source"] = cs.scenario.source;
  j["scenario_fnv1a"] = cs.fnv1a;
  j["seed"] = mo.seed;
  j["runs"] = mo.runs;
  j["shard"] = fmt::format("{}/{}", mo.shard.index, mo.shard.count);
  // The arithmetic of the runs (the lane step's instruction set, or off): shards merge only
  // with the same one, as a run's last digits depend on it.
  j["lanes"] = std::string(numeric::lane_isa_name(numeric::resolve_lane_isa(mo.lanes)));
  numeric::seal_report(j);  // the merge refuses a shard whose records or header were edited
  return j;
}

void write_montecarlo_output(const numeric::Scenario& sc, const nlohmann::json& j,
                             const numeric::MonteCarloResult& res,
                             const std::filesystem::path& dir) {
  const auto laws = numeric::campaign_laws(sc);
  const std::uint64_t seed = j.at("seed").get<std::uint64_t>();
  // The worst runs' CSVs by the step the campaign's records came from.
  const numeric::LaneIsa lanes = numeric::parse_lane_isa(j.at("lanes").get<std::string>(), "lanes");
  write_runs_csv(dir / "runs.csv", res);
  // One worst run per law, simulated side by side (each file is written by its own task).
  std::vector<std::pair<const numeric::RunSpec*, std::uint64_t>> worst;
  for (const auto& s : j.at("summary")) {
    for (const numeric::RunSpec* l : laws) {
      if (l->name == s["name"]) worst.emplace_back(l, s["worst_run"].get<std::uint64_t>());
    }
  }
  numeric::run_tasks(numeric::worker_count(0, worst.size()), worst.size(), [&](std::uint64_t k) {
    const auto& [law, index] = worst[k];
    numeric::write_run_csv(dir / ("worst_" + law->name + ".csv"),
                           numeric::resimulate(sc, *law, seed, index, lanes));
  });
  if (numeric::gnuplot_available()) draw_figures(sc, res, dir);
  std::ofstream out(dir / "montecarlo.json");
  out << dump_json(j) << "\n";
  out.close();
  if (!out) throw std::runtime_error("cannot write montecarlo.json (disk full?)");
}

void print_montecarlo_summary(const nlohmann::json& j, bool json,
                              const std::filesystem::path& where) {
  if (json) {
    print_json(j["summary"]);
    return;
  }
  fmt::print("{}: {} runs (shard {}), seed {}\n", printable(j["scenario"].get<std::string>()),
             j["runs"].get<std::uint64_t>(), j["shard"].get<std::string>(),
             j["seed"].get<std::uint64_t>());
  fmt::print("{:<18} {:>6} {:>9} {:>19} {:>12} {:>12} {:>12} {:>6}\n", "law", "runs", "in funnel",
             "95% Clopper-Pearson", "median cost", "p95 |u1|pk", "p95 |e1|>Ts", "worst");
  for (const auto& s : j["summary"]) {
    // "-": no value (no run reached Ts); "inf": beyond double (the place is in "non_finite").
    const auto quantile = [&](const char* key, const char* q, const char* fmtstr) {
      const nlohmann::json& v = s["quantiles"][key][q];
      if (!v.is_null()) return fmt::format(fmt::runtime(fmtstr), v.get<double>());
      const std::string place = std::string("quantiles.") + key + "." + q;
      const auto& nf = s["non_finite"];
      return std::find(nf.begin(), nf.end(), place) != nf.end() ? std::string("inf")
                                                                : std::string("-");
    };
    fmt::print(
        "{:<18} {:>6} {:>9.4f} {:>19} {:>12} {:>12} {:>12} {:>6}\n", s["name"].get<std::string>(),
        s["runs"].get<std::uint64_t>(), s["fraction"].get<double>(),
        fmt::format("[{:.4f}, {:.4f}]", s["clopper_pearson_95"][0].get<double>(),
                    s["clopper_pearson_95"][1].get<double>()),
        quantile("integral_u1_sq", "median", "{:.5g}"), quantile("peak_abs_u1", "p95", "{:.5g}"),
        quantile("max_abs_e1_after_Ts", "p95", "{:.4e}"), s["worst_run"].get<std::uint64_t>());
  }
  for (const auto& s : j["summary"]) {
    const auto stopped = s["stopped_non_finite"].get<std::uint64_t>();
    if (stopped == 0) continue;
    fmt::print(
        "{}: {} of {} runs stopped where the law had no finite value (counted as not in "
        "the funnel; records: stopped_non_finite)\n",
        s["name"].get<std::string>(), stopped, s["runs"].get<std::uint64_t>());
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
