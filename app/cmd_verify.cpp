// ppfxt verify (docs/design.md sections 4, 7 and 8): runs every claim of the registry (numeric
// claims in the paper's order, then the symbolic identities when ppfxt links symbolic/), writes
// <out>/verification.json, <out>/verification.md and the figures <out>/figures/*.png, and prints
// a summary table (or, with --json, only the report JSON on stdout). --list prints the selected
// claims without running them. The registry runs once, over the claims --only selects; progress
// (each claim's start, samples done, verdict: numeric::Progress) goes to stderr, and only when
// stderr is a terminal. --strict: exit 1 if any claim's verdict is `fails`;
// --strict-undecided: also if any is `undecided`.
// The run is studies/verify.hpp (verify), the files numeric/report/report.hpp.
// --out is checked before any claim runs and replaced as a whole (app/output_dir.hpp): after an
// error or a signal it is the previous report whole, never a mix. --samples and --seed are parsed
// strictly (cli.hpp parse_count): a sign, a fraction or 0 samples is refused, not wrapped.
// --threads T: the worker threads of each sampled claim (0 = all cores); the report is the same
// for every T (numeric/engine/campaign.hpp).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <regex>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/distribution.hpp"
#include "app/figures.hpp"
#include "app/merge.hpp"
#include "app/output_dir.hpp"
#include "app/progress.hpp"
#include "app/verify_report.hpp"
#include "numeric/report/gnuplot.hpp"
#include "numeric/report/report.hpp"
#include "studies/verify.hpp"

namespace ppfxt::app {

namespace {

namespace fs = std::filesystem;

/// Largest --samples: a thousand times the largest claim default (1e7, Remark 1), i.e. hours of
/// sampling; a larger count is a typo or a run that would not end.
constexpr std::uint64_t kMaxSamples = 10'000'000'000;
/// Largest --threads (as `simulate` and `montecarlo`).
constexpr std::uint64_t kMaxThreads = 4096;

struct VerifyOptions {
  std::string samples;         ///< --samples as given
  bool samples_given = false;  ///< false: each claim's own default
  std::string seed = std::to_string(numeric::RunContext{}.seed);
  std::string out = "report";
  std::string only = "*";
  std::string shard = "0/1";
  std::string threads = "0";
  bool strict = false;
  bool strict_undecided = false;
  bool json = false;
  bool list = false;
};

int run_verify(const VerifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  studies::VerifyOptions so;
  so.version = PPFXT_VERSION;
  so.seed = parse_count("seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                        "seed of the sample streams");
  so.samples = !o.samples_given ? 0
                                : parse_count("samples", o.samples, 1, kMaxSamples,
                                              "samples per sampled claim; leave --samples out "
                                              "for each claim's own default");
  so.shard = parse_shard(o.shard);
  so.threads = static_cast<unsigned>(
      parse_count("threads", o.threads, 0, kMaxThreads, "worker threads, 0 = all cores"));
  so.only = o.only;
  const numeric::Registry registry = studies::verify_registry();
  std::vector<const numeric::ClaimSpec*> selected;
  try {
    selected = studies::select_claims(registry, o.only);
  } catch (const studies::InputError& e) {
    throw UsageError(std::string("--") + e.what());
  }
  if (o.list) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto* spec : selected) {
      list.push_back({{"id", spec->id},
                      {"source", spec->source},
                      {"statement", spec->statement},
                      {"test", spec->test}});
      if (!o.json) fmt::print("{:<40} {:<14} {}\n", spec->id, spec->source, spec->statement);
    }
    if (o.json) print_json(list);
    return kDone;
  }

  Distribution* dist = distribution();
  if (dist) {
    if (so.shard.count != 1) {
      throw UsageError(
          "--shard: ppfxt-mpi gives each process its shard (rank/size); leave --shard out");
    }
    so.shard = dist->shard;
    so.record_states = true;  // even one rank's report is merged by the writer
  }
  // The output location is checked before any claim runs; the report and the figures are
  // written into a staging folder that replaces --out as a whole (app/output_dir.hpp).
  std::optional<StagedOutput> output;
  if (!dist || dist->writes) output.emplace("out", o.out, verify_output_owned);

  std::unique_ptr<TerminalProgress> progress;
  if (stderr_is_terminal() && (!dist || dist->writes))
    progress = std::make_unique<TerminalProgress>();
  so.progress = progress.get();
  const numeric::VerifyReport report = studies::verify(registry, so);
  const Strictness strict{o.strict, o.strict_undecided};
  if (!dist) return write_verify_output(*output, report, o.json, strict);

  const std::vector<std::string> parts = dist->gather(dump_json(numeric::report_json(report)));
  if (!dist->writes) return kDone;
  std::vector<ShardReport> shards;
  for (std::size_t r = 0; r < parts.size(); ++r) {
    shards.push_back({fmt::format("rank {}", r), nlohmann::json::parse(parts[r])});
  }
  MergedVerify merged = merge_verify_reports(shards, registry, so.threads);
  VerifyRun run;
  run.seed = so.seed;
  run.samples = so.samples;
  run.only = o.only;
  run.json = o.json;
  run.strict = strict;
  run.check_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return write_verify_output(*output, merged.records, run);
}

}  // namespace

int write_verify_output(StagedOutput& output, const std::vector<numeric::ClaimRecord>& records,
                        const VerifyRun& vr, const nlohmann::json& shard_state) {
  numeric::ReportRun run;
  run.version = PPFXT_VERSION;
  run.seed = vr.seed;
  run.samples = vr.samples;
  run.shard = vr.shard;
  run.only = vr.only;
  run.wall_seconds = vr.check_seconds;
  run.shard_state = shard_state;
  return write_verify_output(output, numeric::make_verify_report(records, std::move(run)), vr.json,
                             vr.strict);
}

int write_verify_output(StagedOutput& output, const numeric::VerifyReport& report, bool json,
                        const Strictness& strict) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<fs::path> figures;
  if (numeric::gnuplot_available()) {
    output.write([&] { figures = draw_verify_figures(output.staging() / "figures"); });
  } else {
    fmt::print(stderr, "ppfxt verify: no gnuplot found at configure time, figures skipped\n");
  }

  numeric::ReportFiles staged;
  output.write([&] { staged = numeric::write_report(output.staging(), report); });
  output.commit();
  const numeric::ReportFiles files{output.final_path(staged.json),
                                   output.final_path(staged.markdown)};
  for (auto& f : figures) f = output.final_path(f);
  const double claims_seconds = report.run.wall_seconds;
  const double wall =
      claims_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (json) {
    print_json(numeric::report_json(report));
  } else {
    fmt::print("{:<40} {:<20} {:<10} {:>12} {:>9}\n", "claim", "source", "verdict", "samples",
               "seconds");
    for (const auto& r : report.records) {
      fmt::print("{:<40} {:<20} {:<10} {:>12} {:>9.2f}\n", r.spec->id, r.spec->source,
                 numeric::verdict_name(r.verdict()), r.result.samples, r.seconds);
    }
    fmt::print("\n{} claims, {} findings; report: {}, {}\n", report.records.size(),
               report.findings.size(), files.json.string(), files.markdown.string());
    for (const auto& f : figures) fmt::print("figure: {}\n", f.string());
    fmt::print("wall time: {:.2f} s (claims {:.2f} s)\n", wall, claims_seconds);
  }
  return verify_exit_code(report.records, strict);
}

Command add_verify_command(CLI::App& root) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* app = root.add_subcommand(
      "verify", "Check every claim of the paper; write the report and the figures");
  app->add_option("--samples", options->samples,
                  fmt::format("samples per sampled claim, 1..{} (default: each claim's own, e.g. "
                              "1e7 for Remark 1)",
                              kMaxSamples))
      ->type_name("N");
  app->add_option("--seed", options->seed, "seed of every sample stream, 0..2^64-1")
      ->type_name("N")
      ->capture_default_str();
  app->add_option("--out", options->out, "report directory")->capture_default_str();
  app->add_option("--only", options->only,
                  "run only the claims whose id matches this shell glob: * ? [abc] [a-z] [!x] "
                  "\\c (numeric/engine/glob.hpp)")
      ->capture_default_str();
  app->add_option("--shard", options->shard, "run shard K of N (K/N, 0 <= K < N)")
      ->capture_default_str();
  app->add_option("--threads", options->threads,
                  fmt::format("worker threads of each sampled claim, 0..{} (0 = all cores); the "
                              "report does not depend on it",
                              kMaxThreads))
      ->capture_default_str();
  app->add_flag("--strict", options->strict, "exit 1 if any claim fails");
  app->add_flag("--strict-undecided", options->strict_undecided,
                "exit 1 if any claim fails or is undecided (a proof that did not finish)");
  app->add_flag("--json", options->json, "print only the report JSON on stdout");
  app->add_flag(
      "--list", options->list,
      "list the selected claims (id, source, statement, test) and exit without running them");
  return {app, [options, app] {
            options->samples_given = app->count("--samples") > 0;
            return run_verify(*options);
          }};
}

}  // namespace ppfxt::app
