// ppfxt certify [--only GLOB] [--max-boxes N] [--max-seconds S] [--strict] [--strict-undecided]
// [--json] (docs/design.md section 8): runs the interval (Arb ball) certificates of
// numeric/claims/certified.hpp and prints a table claim | source | verdict | boxes | seconds |
// evidence, or with --json one object {"tool": "ppfxt", "version", "claims": [...]} with, per
// claim, id, source, verdict (certified | fails | undecided), domain, boxes, max_depth,
// precision_bits, seconds, enclosure, witness, left and evidence. Budgets too small to decide give
// `undecided`. Exit 0 when done (a claim that is not certified is reported, not an error) or 1
// under --strict / --strict-undecided (app/verify_outcome.hpp); 2 when --only matches no claim or
// a budget is out of range.
#include <cmath>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/verify_outcome.hpp"
#include "numeric/claims/all_claims.hpp"
#include "numeric/engine/claim.hpp"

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

/// One claim as `certify --json` prints it: the certificate's fields at the top level.
nlohmann::json certificate_json(const numeric::ClaimRecord& r) {
  nlohmann::json j{{"id", r.spec->id},
                   {"source", r.spec->source},
                   {"verdict", std::string(numeric::verdict_name(r.verdict()))},
                   {"seconds", r.seconds},
                   {"witness", r.result.witness},
                   {"tight", r.result.tight},
                   {"evidence", r.result.evidence}};
  const nlohmann::json& c = r.result.certificate;
  for (const char* key : {"domain", "boxes", "max_depth", "precision_bits", "enclosure", "left"}) {
    j[key] = c.is_object() && c.contains(key) ? c[key] : nlohmann::json(nullptr);
  }
  return j;
}

int run_certify(const CertifyOptions& o) {
  if (!(o.max_seconds >= 0) || !std::isfinite(o.max_seconds)) {
    throw UsageError(
        fmt::format("--max-seconds: must be a finite number >= 0 (0 = no limit); "
                    "got {}",
                    o.max_seconds));
  }
  numeric::Registry registry;
  numeric::register_certified_claims(registry);
  bool any = false;
  for (const auto& s : registry.specs()) any = any || numeric::glob_match(o.only, s.id);
  if (!any) {
    std::string ids;
    for (const auto& s : registry.specs()) ids += (ids.empty() ? "" : ", ") + s.id;
    throw UsageError(
        fmt::format("--only: '{}' matches no certified claim (claims: {})", o.only, ids));
  }
  numeric::RunContext ctx;
  ctx.max_boxes = o.max_boxes_text.empty()
                      ? 0
                      : parse_count("max-boxes", o.max_boxes_text, 1, kMaxBoxes,
                                    "boxes each interval search may evaluate");
  ctx.max_seconds = o.max_seconds;
  const std::vector<numeric::ClaimRecord> records = registry.run(ctx, o.only);
  if (o.json) {
    nlohmann::json claims = nlohmann::json::array();
    for (const auto& r : records) claims.push_back(certificate_json(r));
    print_json(nlohmann::json{{"tool", "ppfxt"}, {"version", PPFXT_VERSION}, {"claims", claims}});
  } else {
    fmt::print("{:<30} {:<15} {:<10} {:>9} {:>8}  {}\n", "claim", "source", "verdict", "boxes",
               "seconds", "evidence");
    for (const auto& r : records) {
      fmt::print("{:<30} {:<15} {:<10} {:>9} {:>8.2f}  {}\n", r.spec->id, r.spec->source,
                 numeric::verdict_name(r.verdict()), r.result.samples, r.seconds,
                 r.result.evidence);
      const nlohmann::json& left = r.result.certificate.value("left", nlohmann::json(nullptr));
      if (left.is_array()) {
        for (const auto& l : left) {
          fmt::print("{:<30} left: {}\n", "", dump_json(l, -1));
        }
      }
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
