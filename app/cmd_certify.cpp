// ppfxt certify [--only GLOB] [--max-boxes N] [--max-seconds S] [--strict] [--strict-undecided]
// [--json] (docs/design.md section 8): runs the interval (Arb ball) certificates of
// numeric/claims/certified.hpp and prints a table claim | source | verdict | boxes | seconds |
// evidence, or with --json one object {"tool": "ppfxt", "version", "claims": [...]} with, per
// claim, id, source, verdict (certified | fails | undecided), domain, boxes, max_depth,
// precision_bits, seconds, enclosure, witness, left and evidence. Budgets too small to decide give
// `undecided`. Exit 0 when done (a claim that is not certified is reported, not an error) or 1
// under --strict / --strict-undecided (app/verify_report.hpp); 2 when --only matches no claim or
// a budget is out of range. The run is studies/verify.hpp (certify), the JSON
// numeric/report/certify_report.hpp.
#include <memory>
#include <string>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/verify_report.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/report/certify_report.hpp"
#include "studies/verify.hpp"

namespace ppfxt::app {

namespace {

/// Largest --max-boxes: 1e10, days of the slowest certificate (Remark 1, about 50 us a box).
constexpr std::uint64_t kMaxBoxes = 10'000'000'000;

struct CertifyOptions {
  std::string only = "*";
  std::string max_boxes_text;  ///< --max-boxes as given (empty: each certificate's own)
  double max_seconds = 0;
  bool strict = false;
  bool strict_undecided = false;
  bool json = false;
};

int run_certify(const CertifyOptions& o) {
  studies::CertifyOptions co;
  co.only = o.only;
  co.max_seconds = o.max_seconds;
  co.max_boxes = o.max_boxes_text.empty() ? 0
                                          : parse_count("max-boxes", o.max_boxes_text, 1, kMaxBoxes,
                                                        "boxes each interval search may evaluate");
  const numeric::Registry registry = studies::certify_registry();
  std::vector<numeric::ClaimRecord> records;
  try {
    records = studies::certify(registry, co);
  } catch (const studies::InputError& e) {
    throw UsageError(std::string("--") + e.what());
  }
  if (o.json) {
    print_json(numeric::certify_report_json(records, PPFXT_VERSION));
  } else {
    fmt::print("{:<30} {:<15} {:<10} {:>9} {:>8}  {}\n", "claim", "source", "verdict", "boxes",
               "seconds", "evidence");
    for (const auto& r : records) {
      fmt::print("{:<30} {:<15} {:<10} {:>9} {:>8.2f}  {}\n", r.spec->id, r.spec->source,
                 numeric::verdict_name(r.verdict()), r.result.samples, r.seconds,
                 r.result.evidence);
      for (const auto& l : numeric::certificate_left_lines(r))
        fmt::print("{:<30} left: {}\n", "", l);
    }
  }
  return verify_exit_code(records, Strictness{o.strict, o.strict_undecided});
}

}  // namespace

Command add_certify_command(CLI::App& root) {
  auto options = std::make_shared<CertifyOptions>();
  CLI::App* app = root.add_subcommand(
      "certify", "Interval (Arb ball) proofs of Lemma 7, Lemma 8 and Remark 1 on stated domains");
  app->add_option("--only", options->only,
                  "run only the claims whose id matches this shell glob: * ? [abc] [a-z] [!x] "
                  "\\c (numeric/engine/glob.hpp)");
  app->add_option("--max-boxes", options->max_boxes_text,
                  "box budget of each search, N in 1..1e10 (default: each certificate's own); a "
                  "budget too small to decide gives `undecided`");
  app->add_option("--max-seconds", options->max_seconds,
                  "time budget of each search in seconds (0 = none)");
  app->add_flag("--strict", options->strict, "exit 1 if any claim fails");
  app->add_flag("--strict-undecided", options->strict_undecided,
                "exit 1 if any claim fails or is undecided");
  app->add_flag("--json", options->json, "one JSON object on stdout");
  return {app, [options] { return run_certify(*options); }};
}

}  // namespace ppfxt::app
