// ppfxt certify [--only GLOB] [--json] (DESIGN.md section 4): runs the interval (Arb ball)
// certificates of numeric/certify.hpp and prints a table claim | source | verdict | boxes |
// seconds | evidence, or with --json one object {"tool": "ppfxt", "version", "claims": [...]}
// with each claim as numeric::to_json writes it. Exit 0 when done (a claim that is not
// certified is reported, not an error); 2 when --only matches no claim.
#include <memory>
#include <string>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "numeric/claim.hpp"
#include "numeric/claims.hpp"

namespace ppfxt::app {

namespace {

struct CertifyOptions {
  std::string only = "*";
  bool json = false;
};

int run_certify(const CertifyOptions& o) {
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
  const numeric::RunContext ctx;
  const std::vector<numeric::ClaimRecord> records = registry.run(ctx, o.only);
  if (o.json) {
    nlohmann::json claims = nlohmann::json::array();
    for (const auto& r : records) claims.push_back(numeric::to_json(r));
    print_json(nlohmann::json{{"tool", "ppfxt"}, {"version", PPFXT_VERSION}, {"claims", claims}});
    return kDone;
  }
  fmt::print("{:<30} {:<15} {:<10} {:>9} {:>8}  {}\n", "claim", "source", "verdict", "boxes",
             "seconds", "evidence");
  for (const auto& r : records) {
    fmt::print("{:<30} {:<15} {:<10} {:>9} {:>8.2f}  {}\n", r.spec->id, r.spec->source,
               numeric::verdict_name(r.result.verdict), r.result.samples, r.seconds,
               r.result.evidence);
  }
  return kDone;
}

}  // namespace

Command add_certify_command(CLI::App& root) {
  auto options = std::make_shared<CertifyOptions>();
  CLI::App* app = root.add_subcommand(
      "certify", "Interval (Arb ball) proofs of Lemma 7, Lemma 8 and Remark 1 on stated domains");
  app->add_option("--only", options->only,
                  "run only the claims whose id matches this shell glob: * ? [abc] [a-z] [!x] "
                  "\\c (numeric/glob.hpp)");
  app->add_flag("--json", options->json, "one JSON object on stdout");
  return {app, [options] { return run_certify(*options); }};
}

}  // namespace ppfxt::app
