// ppfxt model check MODEL.toml [--out DIR] [--json]: reads a model file (symbolic/model.hpp),
// derives eta1 = dz1/de1 of its barrier and the t-derivatives of its funnel as Arb expression
// trees (numeric/claims/model_trees.hpp, numeric/proof/expr_ball.hpp) and runs the axiom claims of
// numeric/claims/model_axioms.hpp. Prints one line per claim (with --json the report JSON of
// numeric/report instead); --out DIR writes verification.json / verification.md there (the
// folder replaced as a whole, app/output_dir.hpp). The check is studies/verify.hpp check_model.
// Exit 0 when every axiom holds or is certified, 1 when one fails or is undecided, 2 on a
// malformed model file (nothing written). Requires ppfxt::symbolic.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/output_dir.hpp"
#include "numeric/report/report.hpp"
#include "studies/verify.hpp"
#include "symbolic/model.hpp"

namespace ppfxt::app {

namespace {
struct ModelOptions {
  std::string file, out;
  bool json = false;
};

int run_model_check(const ModelOptions& o) {
  symbolic::Model m;
  try {
    m = symbolic::read_model_file(o.file);
  } catch (const symbolic::ModelError& e) {
    throw UsageError(e.what());
  }
  // --out is checked before the axioms run (app/output_dir.hpp: no link followed, no foreign
  // file replaced, nothing written until the report is whole).
  std::optional<StagedOutput> output;
  if (!o.out.empty()) output.emplace("out", o.out, report_output_owned);
  const studies::ModelCheck check = studies::check_model(m, PPFXT_VERSION);
  if (output) {
    output->write([&] { numeric::write_report(output->staging(), check.report); });
    output->commit();
  }
  if (o.json) {
    print_json(numeric::report_json(check.report));
  } else {
    fmt::print("model {} ({})\n", m.name, o.file);
    fmt::print("{:<22} {:<10} {}\n", "claim", "verdict", "evidence");
    for (const auto& r : check.report.records) {
      fmt::print("{:<22} {:<10} {}\n", r.spec->id, numeric::verdict_name(r.verdict()),
                 r.result.evidence);
    }
    fmt::print("\n{}\n", check.all_hold ? "every axiom holds" : "an axiom fails or is undecided");
  }
  return check.all_hold ? kDone : kStrictFailure;
}
}  // namespace

Command add_model_command(CLI::App& root) {
  auto o = std::make_shared<ModelOptions>();
  CLI::App* c = root.add_subcommand("model", "check a model file's funnel and barrier");
  c->require_subcommand(1);
  CLI::App* check = c->add_subcommand(
      "check", "check the axioms of a model file (exit 0 all hold, 1 one fails, 2 malformed)");
  check->add_option("MODEL", o->file, "the model file (TOML)")->required();
  check->add_option("--out", o->out, "write verification.json and verification.md here");
  check->add_flag("--json", o->json, "print only the report JSON on stdout");
  return Command{c, [o] { return run_model_check(*o); }};
}

}  // namespace ppfxt::app
