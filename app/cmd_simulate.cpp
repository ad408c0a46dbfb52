// ppfxt simulate SCENARIO.toml --out DIR [--json] [--threads N] (DESIGN.md section 4): runs every
// [[run]] of the scenario (numeric/control/section4.hpp) and writes DIR/<run>.csv, DIR/summary.json
// and the scenario's figures DIR/<figure>.png, with DIR/lyapunov_40.png (V of (38), dV/dt and the
// right side of (40) of the runs of the proposed law; their CSVs carry the columns V, dVdt, rhs40:
// numeric/control/section4.hpp). A bad scenario (unknown key, out-of-range value: the
// message names file, line and key) is exit code 2 and writes nothing. --json prints the summary
// on stdout instead of the table. --montecarlo-run I [--seed S] simulates run I of the
// scenario's campaign instead, by the campaign's step (--lanes, default auto as `montecarlo`), so
// its numbers are the campaign record's bit for bit.
// Before any simulation: --out is checked (app/output_dir.hpp: the folder is written as a whole
// through a staging folder, so an error or a signal leaves the previous output whole), and a
// scenario whose CSVs would exceed kMaxOutputBytes is refused with the estimate unless
// --allow-large-output is given. On a terminal, the simulated time of all runs is shown on stderr.
// A run that stops before its horizon where its law has no finite value (not where e1 leaves
// the funnel, which is a result) did not finish: the table shows "left ?" and a line saying
// where it stopped, and the exit code is 4 (kIncomplete), the output written all the same.
// In the table "-" is a value summary.json has as null because it is absent (no point after Ts,
// no entry into the residual band), "inf" one it has as null because it is beyond double.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/exit_status.hpp"
#include "app/output_dir.hpp"
#include "app/progress.hpp"
#include "numeric/control/montecarlo.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/section4.hpp"
#include "numeric/report/gnuplot.hpp"
#include "numeric/report/scenario_output.hpp"
#include "studies/model_scenario.hpp"

namespace ppfxt::app {

namespace {

/// Largest --threads: far above any machine's core count (a run uses at most one thread per
/// [[run]] anyway); a larger value is a typo.
constexpr std::uint64_t kMaxThreads = 4096;

/// Largest output written without --allow-large-output: about 75 times the CSVs of Sim I or Sim II
/// (3 runs of 10^4 rows, 13 MB), and still well within a laptop's free disk and memory (the
/// samples are held in memory until written, about a third of the CSV size).
constexpr std::uint64_t kMaxOutputBytes = 1'000'000'000;

/// Characters of one CSV row: 22 columns (the 19 samples and V, dVdt, rhs40 of the proposed law)
/// of at most 24 characters each ("-1.2345678901234567e-100" with 17 significant digits), the
/// commas and the newline. An upper bound per row, so the estimate does not understate the output.
constexpr std::uint64_t kCsvBytesPerRow = 22 * 24 + 22;

struct SimulateOptions {
  std::string scenario;
  std::string out;
  std::string threads = "0";
  std::string montecarlo_run;  ///< empty: the scenario itself; else run I of its campaign
  std::string seed = std::to_string(numeric::MonteCarloOptions{}.seed);
  std::string lanes;  ///< empty: off, with --montecarlo-run auto (the campaign's default)
  bool json = false;
  bool allow_large_output = false;
  bool no_cache = false;
};

/// The CSV bytes the scenario writes, estimated from its horizon, step and output_every (for
/// dopri5, whose step is a maximum, the rows are at least this many).
std::uint64_t estimated_csv_bytes(const numeric::Scenario& sc) {
  const double steps = std::floor(sc.sim.horizon / sc.sim.step) + 1;
  const double rows = std::ceil(steps / sc.sim.output_every);
  return static_cast<std::uint64_t>(rows * static_cast<double>(kCsvBytesPerRow)) * sc.runs.size();
}

/// Draws the simulated time of all runs on stderr while the scenario runs (terminal only).
class SimulationProgress {
 public:
  SimulationProgress(const numeric::Scenario& sc, std::vector<std::atomic<double>>& reached)
      : sc_(sc), reached_(reached), thread_([this] { loop(); }) {}
  ~SimulationProgress() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    thread_.join();
    fmt::print(stderr, "\r\033[K");
    std::fflush(stderr);
  }

 private:
  void loop() {
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, TerminalProgress::kRedrawInterval, [this] { return done_; })) {
      double done = 0;
      for (const auto& r : reached_) done += r.load(std::memory_order_relaxed);
      const double total = sc_.sim.horizon * static_cast<double>(sc_.runs.size());
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fmt::print(stderr, "\r\033[K{}",
                 TerminalProgress::simulation_line(sc_.name, done, total, elapsed));
      std::fflush(stderr);
    }
  }

  const numeric::Scenario& sc_;
  std::vector<std::atomic<double>>& reached_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;  ///< last: started once the members above exist
};

/// A number of the summary for the table: "-" where summary.json has null for an absent value (a
/// statistic after Ts of a run that ended before Ts, an entry time never reached), "inf" where
/// it has null for a value beyond double (the key is in the run's "non_finite").
std::string table_number(const nlohmann::json& run, const char* key, const char* fmtstr) {
  const nlohmann::json& v = run[key];
  if (!v.is_null()) return fmt::format(fmt::runtime(fmtstr), v.get<double>());
  const auto& nf = run["non_finite"];
  return std::find(nf.begin(), nf.end(), key) != nf.end() ? std::string("inf") : std::string("-");
}

/// The runs of the summary that stopped where their law had no finite value.
std::size_t stopped_runs(const nlohmann::json& summary) {
  std::size_t n = 0;
  for (const auto& r : summary["runs"]) n += r["stopped_non_finite"].get<bool>() ? 1 : 0;
  return n;
}

/// One line per run that stopped where its law had no finite value: where, and what its numbers
/// then cover.
void print_stopped_runs(const nlohmann::json& summary) {
  const double horizon = summary["horizon"].get<double>();
  for (const auto& r : summary["runs"]) {
    if (!r["stopped_non_finite"].get<bool>()) continue;
    const auto& f = r["law_failure"];
    const auto num = [](const nlohmann::json& v) {
      return v.is_null() ? std::string("not finite") : fmt::format("{:.6g}", v.get<double>());
    };
    fmt::print(
        "{}: did not finish: stopped at t = {} s of {} s where the law has no finite value "
        "(x1 = {}, x2 = {}); its numbers cover [0, {}] s only (summary.json: law_failure)\n",
        r["name"].get<std::string>(), num(f["t"]), horizon, num(f["x1"]), num(f["x2"]),
        num(f["t"]));
  }
}

int run_simulate(const SimulateOptions& o) {
  std::error_code ec;
  if (std::filesystem::is_directory(o.scenario, ec)) {
    throw UsageError("scenario: '" + o.scenario + "' is a folder, not a file (scenarios/*.toml)");
  }
  numeric::Scenario sc;
  try {
    sc = studies::load_scenario_with_models(o.scenario, studies::KernelCache{!o.no_cache});
    for (const auto& r : sc.runs) (void)numeric::make_law(r);  // validate every law first
    numeric::check_law_start(sc);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (!o.montecarlo_run.empty()) {
    if (!sc.montecarlo) {
      throw UsageError("--montecarlo-run: " + o.scenario + " has no [montecarlo] section");
    }
    const std::uint64_t index =
        parse_count("montecarlo-run", o.montecarlo_run, 0,
                    std::numeric_limits<std::uint64_t>::max(), "index of a Monte Carlo run");
    const std::uint64_t seed =
        parse_count("seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                    "seed of the Monte Carlo campaign");
    try {
      sc = numeric::montecarlo_scenario(sc, seed, index);
    } catch (const numeric::DrawnRunError& e) {
      throw UsageError(e.what());
    }
  }
  const auto threads = static_cast<unsigned>(
      parse_count("threads", o.threads, 0, kMaxThreads, "worker threads, 0 = all cores"));
  numeric::LaneIsa lanes = numeric::LaneIsa::off;
  try {
    const std::string text =
        o.lanes.empty() ? (o.montecarlo_run.empty() ? "off" : "auto") : o.lanes;
    lanes = numeric::resolve_lane_isa(numeric::parse_lane_isa(text, "--lanes"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::uint64_t estimate = estimated_csv_bytes(sc);
  if (estimate > kMaxOutputBytes && !o.allow_large_output) {
    throw UsageError(fmt::format(
        "{}: the CSVs would take about {:.3g} GB ({} runs, horizon {} s, step {} s, "
        "output_every {}), above the limit of {:.3g} GB: raise simulation.output_every, shorten "
        "simulation.horizon, or pass --allow-large-output",
        o.scenario, static_cast<double>(estimate) / 1e9, sc.runs.size(), sc.sim.horizon,
        sc.sim.step, sc.sim.output_every, static_cast<double>(kMaxOutputBytes) / 1e9));
  }
  // The output location is checked before the simulation; everything is written into a staging
  // folder that replaces --out as a whole (app/output_dir.hpp).
  StagedOutput output("out", o.out, simulate_output_owned);
  const std::filesystem::path& dir = output.staging();

  std::vector<std::atomic<double>> reached(sc.runs.size());
  numeric::ScenarioResult res;
  {
    std::unique_ptr<SimulationProgress> progress;
    if (stderr_is_terminal()) progress = std::make_unique<SimulationProgress>(sc, reached);
    res = numeric::run_scenario(sc, threads, reached.data(), lanes);
  }
  output.write([&] {
    for (const auto& r : res.runs) {
      numeric::write_run_csv(dir / (r.spec->name + ".csv"), r.result,
                             r.lyapunov ? &*r.lyapunov : nullptr);
    }
  });
  std::vector<std::filesystem::path> figures;
  if (numeric::gnuplot_available()) {
    output.write([&] {
      figures = numeric::draw_scenario_figures(sc, res, dir);
      if (const auto f = numeric::draw_lyapunov_figure(sc, res, dir)) figures.push_back(*f);
    });
  } else {
    fmt::print(stderr, "ppfxt simulate: gnuplot not available, figures skipped\n");
  }
  nlohmann::json summary = numeric::scenario_summary_json(sc, res);
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : figures) files.push_back(output.final_path(f).string());
  summary["figures"] = files;
  output.write([&] {
    std::ofstream out(dir / "summary.json");
    out << dump_json(summary) << "\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write summary.json (disk full?)");
  });
  output.commit();
  if (o.json) {
    print_json(summary);
    if (stopped_runs(summary) == 0) return kDone;
    fmt::print(stderr,
               "ppfxt simulate: {} run(s) stopped where the law had no finite value "
               "(\"stopped_non_finite\", \"law_failure\"): exit code 4\n",
               stopped_runs(summary));
    return kIncomplete;
  }
  fmt::print("{}: {}\n", printable(sc.name), printable(sc.description));
  fmt::print("{:<14} {:>6} {:>9} {:>12} {:>11} {:>13} {:>10} {:>10} {:>7}\n", "run", "left",
             "t_left", "max|e1|>=Ts", "overshoot", "int u1^2", "peak|u1|", "t_enter", "wall");
  for (const auto& r : summary["runs"]) {
    const auto& ex = r["funnel_exit"];
    // A run that stopped where its law had no finite value did not show whether e1 stays in.
    const char* left =
        r["funnel_left"].get<bool>() ? "yes" : (r["stopped_non_finite"].get<bool>() ? "?" : "no");
    fmt::print("{:<14} {:>6} {:>9} {:>12} {:>11} {:>13} {:>10} {:>10} {:>6.2f}s\n",
               r["name"].get<std::string>(), left,
               ex.is_null() ? std::string("-") : fmt::format("{:.4f}", ex["t"].get<double>()),
               table_number(r, "max_abs_e1_after_Ts", "{:.4e}"),
               table_number(r, "overshoot", "{:.4e}"), table_number(r, "integral_u1_sq", "{:.6g}"),
               table_number(r, "peak_abs_u1", "{:.5g}"),
               table_number(r, "t_enter_residual", "{:.4f}"), r["seconds"].get<double>());
  }
  print_stopped_runs(summary);
  fmt::print("summary: {}\n", (output.target() / "summary.json").string());
  for (const auto& f : figures) fmt::print("figure: {}\n", output.final_path(f).string());
  fmt::print("wall time: {:.2f} s\n", res.seconds);
  return stopped_runs(summary) == 0 ? kDone : kIncomplete;
  return kDone;
}

}  // namespace

Command add_simulate_command(CLI::App& root) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* app = root.add_subcommand(
      "simulate", "Run a Section IV scenario: per-run CSV, summary.json and figures");
  app->add_option("scenario", options->scenario, "scenario file (scenarios/*.toml)")->required();
  app->add_option("--out", options->out, "output directory")->required();
  app->add_option("--threads", options->threads,
                  fmt::format("worker threads, 0..{} (0 = all cores)", kMaxThreads))
      ->type_name("N")
      ->capture_default_str();
  app->add_option("--montecarlo-run", options->montecarlo_run,
                  "simulate run I of the scenario's Monte Carlo campaign instead (with --seed)")
      ->type_name("I");
  app->add_option("--seed", options->seed, "seed of the Monte Carlo campaign (--montecarlo-run)")
      ->capture_default_str();
  app->add_option("--lanes", options->lanes,
                  "the campaigns' lane step: auto, avx512, avx2 or off (default off; with "
                  "--montecarlo-run auto, as montecarlo, so the run is the campaign's bit for bit)")
      ->type_name("ISA");
  app->add_flag("--json", options->json, "print the summary JSON on stdout");
  app->add_flag("--no-cache", options->no_cache,
                "compile a law.model kernel into a private folder, removed after: the kernel "
                "cache is neither read nor written");
  app->add_flag(
      "--allow-large-output", options->allow_large_output,
      fmt::format("write CSVs larger than {:.3g} GB (refused otherwise, with the estimate)",
                  static_cast<double>(kMaxOutputBytes) / 1e9));
  return {app, [options] { return run_simulate(*options); }};
}

}  // namespace ppfxt::app
