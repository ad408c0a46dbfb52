// ppfxt verify (DESIGN.md sections 3-4): runs every claim of the registry (numeric claims in the
// paper's order, then the symbolic identities when ppfxt links symbolic/), writes
// <out>/verification.json, <out>/verification.md and the figures <out>/figures/*.png, and prints
// a summary table (or, with --json, only the report JSON on stdout). --list prints the selected
// claims without running them. The registry runs once, over the claims --only selects; progress
// (each claim's start, samples done, verdict: numeric::Progress) goes to stderr, and only when
// stderr is a terminal. --strict: exit 1 if any claim's verdict is `fails`;
// --strict-undecided: also if any is `undecided`.
// --out is checked before any claim runs and replaced as a whole (app/output_dir.hpp): after an
// error or a signal it is the previous report whole, never a mix. --samples and --seed are parsed
// strictly (cli.hpp parse_count): a sign, a fraction or 0 samples is refused, not wrapped.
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
#include "app/verify_outcome.hpp"
#include "app/verify_report.hpp"
#include "numeric/claims/all_claims.hpp"
#include "numeric/report/gnuplot.hpp"
#include "numeric/report/report.hpp"

namespace ppfxt::app {

namespace {

namespace fs = std::filesystem;

/// Largest --samples: a thousand times the largest claim default (1e7, Remark 1), i.e. hours of
/// sampling; a larger count is a typo or a run that would not end.
constexpr std::uint64_t kMaxSamples = 10'000'000'000;

struct VerifyOptions {
  std::string samples;         ///< --samples as given
  bool samples_given = false;  ///< false: each claim's own default
  std::string seed = std::to_string(numeric::RunContext{}.seed);
  std::string out = "report";
  std::string only = "*";
  std::string shard = "0/1";
  bool strict = false;
  bool strict_undecided = false;
  bool json = false;
  bool list = false;
};

int run_verify(const VerifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  numeric::RunContext ctx;
  ctx.seed = parse_count("seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                         "seed of the sample streams");
  ctx.samples = !o.samples_given ? 0
                                 : parse_count("samples", o.samples, 1, kMaxSamples,
                                               "samples per sampled claim; leave --samples out "
                                               "for each claim's own default");
  ctx.shard = parse_shard(o.shard);
  const numeric::Registry registry = verify_registry();
  std::vector<const numeric::ClaimSpec*> selected;
  for (const auto& s : registry.specs()) {
    if (numeric::glob_match(o.only, s.id)) selected.push_back(&s);
  }
  if (selected.empty()) {
    throw UsageError(fmt::format("--only: '{}' matches no claim id", o.only));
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
    if (ctx.shard.count != 1) {
      throw UsageError(
          "--shard: ppfxt-mpi gives each process its shard (rank/size); leave --shard out");
    }
    ctx.shard = dist->shard;
  }
  // The output location is checked before any claim runs; the report and the figures are
  // written into a staging folder that replaces --out as a whole (app/output_dir.hpp).
  std::optional<StagedOutput> output;
  if (!dist || dist->writes) output.emplace("out", o.out, verify_output_owned);

  // A shard keeps its campaigns' accumulators for the merge (numeric/engine/campaign_state.hpp).
  numeric::CampaignStates states(numeric::CampaignStates::Mode::record);
  if (ctx.shard.count > 1) ctx.states = &states;
  std::unique_ptr<TerminalProgress> progress;
  if (stderr_is_terminal() && (!dist || dist->writes))
    progress = std::make_unique<TerminalProgress>();
  ctx.progress = progress.get();
  std::vector<numeric::ClaimRecord> records = registry.run(ctx, o.only);
  VerifyRun run;
  run.seed = ctx.seed;
  run.samples = ctx.samples;
  run.shard = ctx.shard;
  run.only = o.only;
  run.json = o.json;
  run.strict = Strictness{o.strict, o.strict_undecided};
  run.check_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json shard_state =
      ctx.states ? shard_state_json(records, states) : nlohmann::json(nullptr);
  if (dist) {
    numeric::ReportRun rr;
    rr.version = PPFXT_VERSION;
    rr.seed = run.seed;
    rr.samples = run.samples;
    rr.shard = run.shard;
    rr.only = run.only;
    rr.shard_state = shard_state;
    const std::vector<std::string> parts =
        dist->gather(dump_json(numeric::report_json(records, rr)));
    if (!dist->writes) return kDone;
    std::vector<ShardReport> shards;
    for (std::size_t r = 0; r < parts.size(); ++r) {
      shards.push_back({fmt::format("rank {}", r), nlohmann::json::parse(parts[r])});
    }
    MergedVerify merged = merge_verify_reports(shards, registry, ctx.threads, true);
    records = std::move(merged.records);
    run.shard = numeric::Shard{};
    run.check_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return write_verify_output(*output, records, run);
  }
  return write_verify_output(*output, records, run, shard_state);
}

}  // namespace

numeric::Registry verify_registry() { return numeric::build_registry(); }

nlohmann::json shard_state_json(const std::vector<numeric::ClaimRecord>& records,
                                const numeric::CampaignStates& states) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& r : records) {
    nlohmann::json findings = nlohmann::json::array();
    for (const auto& f : r.result.findings) findings.push_back(numeric::to_json(f));
    out[r.spec->id] = {{"campaigns", states.recorded(r.spec->id)},
                       {"unmergeable", states.unmergeable(r.spec->id)},
                       {"findings", findings}};
  }
  return out;
}

int write_verify_output(StagedOutput& output, const std::vector<numeric::ClaimRecord>& records,
                        const VerifyRun& vr, const nlohmann::json& shard_state) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<fs::path> figures;
  if (numeric::gnuplot_available()) {
    output.write([&] { figures = draw_verify_figures(output.staging() / "figures"); });
  } else {
    fmt::print(stderr, "ppfxt verify: no gnuplot found at configure time, figures skipped\n");
  }

  numeric::ReportRun run;
  run.version = PPFXT_VERSION;
  run.seed = vr.seed;
  run.samples = vr.samples;
  run.shard = vr.shard;
  run.only = vr.only;
  run.wall_seconds = vr.check_seconds;
  run.shard_state = shard_state;
  numeric::ReportFiles staged;
  output.write([&] { staged = numeric::write_report(output.staging(), records, run); });
  output.commit();
  const numeric::ReportFiles files{output.final_path(staged.json),
                                   output.final_path(staged.markdown)};
  for (auto& f : figures) f = output.final_path(f);
  const double wall = vr.check_seconds +
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (vr.json) {
    print_json(numeric::report_json(records, run));
  } else {
    fmt::print("{:<40} {:<20} {:<10} {:>12} {:>9}\n", "claim", "source", "verdict", "samples",
               "seconds");
    for (const auto& r : records) {
      fmt::print("{:<40} {:<20} {:<10} {:>12} {:>9.2f}\n", r.spec->id, r.spec->source,
                 numeric::verdict_name(r.verdict()), r.result.samples, r.seconds);
    }
    const auto findings = numeric::gather_findings(records);
    fmt::print("\n{} claims, {} findings; report: {}, {}\n", records.size(), findings.size(),
               files.json.string(), files.markdown.string());
    for (const auto& f : figures) fmt::print("figure: {}\n", f.string());
    fmt::print("wall time: {:.2f} s (claims {:.2f} s)\n", wall, vr.check_seconds);
  }
  return verify_exit_code(records, vr.strict);
}

namespace {}  // namespace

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
