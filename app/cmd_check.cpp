// ppfxt check FILE... [--samples N] [--seed S] [--only GLOB] [--max-boxes N] [--max-seconds S]
// [--out DIR] [--json] [--strict] [--strict-undecided]: the claims of the claim files
// (numeric/claim_files/claim_file.hpp), checked by numeric/claim_files/claim_check.hpp, written
// as the report verify writes (<out>/verification.json and .md, numeric/report/report.hpp; no
// figures), with a summary table on stdout (or, with --json, only the report JSON). Progress goes
// to stderr when it is a terminal. Every file is read before any claim runs; a malformed one is
// refused with FILE:LINE and exit 2, and --out is then left as it was. --strict: exit 1 if any
// claim fails; --strict-undecided: also if any is undecided.
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/output_dir.hpp"
#include "app/progress.hpp"
#include "app/verify_report.hpp"
#include "numeric/claim_files/claim_check.hpp"
#include "numeric/claim_files/claim_file.hpp"
#include "numeric/report/report.hpp"
#include "studies/verify.hpp"

namespace ppfxt::app {

namespace {

/// Largest --samples per claim (as verify's): hours of sampling.
constexpr std::uint64_t kMaxCheckSamples = 10'000'000'000;
/// Largest --max-boxes (as certify's).
constexpr std::uint64_t kMaxCheckBoxes = 10'000'000'000;
/// Most claim files of one run.
constexpr std::size_t kMaxCheckFiles = 64;

struct CheckOptions {
  std::vector<std::string> files;
  std::string samples;
  std::string seed = std::to_string(numeric::RunContext{}.seed);
  std::string only = "*";
  std::string max_boxes;
  double max_seconds = 0;
  std::string out = "check-report";
  bool json = false;
  bool strict = false;
  bool strict_undecided = false;
};

int run_check(const CheckOptions& o) {
  if (o.files.size() > kMaxCheckFiles) {
    throw UsageError(
        fmt::format("FILE: {} claim files, more than {}", o.files.size(), kMaxCheckFiles));
  }
  if (!(o.max_seconds >= 0) || !std::isfinite(o.max_seconds)) {
    throw UsageError(fmt::format(
        "--max-seconds: must be a finite number >= 0 (0 = each search's default); got {}",
        o.max_seconds));
  }
  studies::VerifyOptions so;
  so.version = PPFXT_VERSION;
  so.seed = parse_count("seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                        "seed of the sample streams");
  so.samples = o.samples.empty()
                   ? 0
                   : parse_count("samples", o.samples, 1, kMaxCheckSamples, "samples per claim");
  so.max_boxes = o.max_boxes.empty() ? 0
                                     : parse_count("max-boxes", o.max_boxes, 1, kMaxCheckBoxes,
                                                   "boxes each branch and bound may evaluate");
  so.max_seconds = o.max_seconds;
  so.only = o.only;
  std::vector<claim_files::ClaimFile> files;
  for (const auto& path : o.files) {
    try {
      files.push_back(claim_files::read_claim_file(path));
    } catch (const claim_files::ClaimFileError& e) {
      throw UsageError(e.what());
    }
  }
  numeric::Registry registry;
  try {
    registry = claim_files::claim_registry(files);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("FILE: ") + e.what() + " (claim ids are unique across the files)");
  }
  try {
    studies::select_claims(registry, o.only);
  } catch (const studies::InputError& e) {
    throw UsageError(std::string("--") + e.what());
  }

  StagedOutput output("out", o.out, verify_output_owned);
  std::unique_ptr<TerminalProgress> progress;
  if (stderr_is_terminal()) progress = std::make_unique<TerminalProgress>();
  so.progress = progress.get();
  const numeric::VerifyReport report = studies::verify(registry, so);
  const std::vector<numeric::ClaimRecord>& records = report.records;
  const numeric::ReportRun& run = report.run;
  numeric::ReportFiles staged;
  output.write([&] { staged = numeric::write_report(output.staging(), records, run); });
  output.commit();
  if (o.json) {
    print_json(numeric::report_json(records, run));
  } else {
    fmt::print("{:<32} {:<28} {:<10} {:>9} {:>8}  {}\n", "claim", "source", "verdict", "samples",
               "seconds", "evidence");
    for (const auto& r : records) {
      fmt::print("{:<32} {:<28} {:<10} {:>9} {:>8.2f}  {}\n", r.spec->id, r.spec->source,
                 numeric::verdict_name(r.verdict()), r.result.samples, r.seconds,
                 r.result.evidence);
    }
    fmt::print("\n{} claims, {} findings; report: {}, {}\n", records.size(),
               numeric::gather_findings(records).size(), output.final_path(staged.json).string(),
               output.final_path(staged.markdown).string());
  }
  return verify_exit_code(records, Strictness{o.strict, o.strict_undecided});
}

}  // namespace

Command add_check_command(CLI::App& root) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* app = root.add_subcommand(
      "check", "Check the claims of claim files (inequalities, identities, constants)");
  app->add_option("FILE", options->files, "claim files (TOML, examples/claims/)")
      ->required()
      ->type_name("FILE");
  app->add_option("--samples", options->samples,
                  fmt::format("samples per claim, 1..{} (default {})", kMaxCheckSamples,
                              claim_files::kDefaultClaimSamples))
      ->type_name("N");
  app->add_option("--seed", options->seed, "seed of every sample stream, 0..2^64-1")
      ->type_name("N")
      ->capture_default_str();
  app->add_option("--only", options->only,
                  "run only the claims whose id matches this shell glob (numeric/engine/glob.hpp)")
      ->capture_default_str();
  app->add_option("--max-boxes", options->max_boxes,
                  fmt::format("box budget of each branch and bound, 1..1e10 (default {})",
                              claim_files::kDefaultClaimBoxes))
      ->type_name("N");
  app->add_option("--max-seconds", options->max_seconds,
                  fmt::format("time budget of each branch and bound in seconds (0: {} s)",
                              claim_files::kDefaultClaimSeconds));
  app->add_option("--out", options->out, "report directory")->capture_default_str();
  app->add_flag("--json", options->json, "print only the report JSON on stdout");
  app->add_flag("--strict", options->strict, "exit 1 if any claim fails");
  app->add_flag("--strict-undecided", options->strict_undecided,
                "exit 1 if any claim fails or is undecided");
  return {app, [options] { return run_check(*options); }};
}

}  // namespace ppfxt::app
