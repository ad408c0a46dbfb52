#include "studies/verify.hpp"

#include <chrono>
#include <cmath>

#include <fmt/core.h>

#include "numeric/claims/all_claims.hpp"
#include "numeric/claims/model_trees.hpp"

namespace ppfxt::studies {

namespace {

bool any_claim_is(const std::vector<numeric::ClaimRecord>& records, numeric::Verdict v) {
  for (const auto& r : records) {
    if (r.verdict() == v) return true;
  }
  return false;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

numeric::Registry verify_registry() { return numeric::build_registry(); }

std::vector<const numeric::ClaimSpec*> select_claims(const numeric::Registry& registry,
                                                     const std::string& only) {
  std::vector<const numeric::ClaimSpec*> selected;
  for (const auto& s : registry.specs()) {
    if (numeric::glob_match(only, s.id)) selected.push_back(&s);
  }
  if (selected.empty()) {
    throw InputError("only", fmt::format("only: '{}' matches no claim id", only));
  }
  return selected;
}

numeric::VerifyReport verify(const numeric::Registry& registry, const VerifyOptions& o) {
  select_claims(registry, o.only);
  const auto t0 = std::chrono::steady_clock::now();
  numeric::RunContext ctx;
  ctx.seed = o.seed;
  ctx.samples = o.samples;
  ctx.shard = o.shard;
  ctx.threads = o.threads;
  ctx.max_boxes = o.max_boxes;
  ctx.max_seconds = o.max_seconds;
  ctx.progress = o.progress;
  // A shard keeps its campaigns' accumulators for the merge (numeric/engine/campaign_state.hpp).
  numeric::CampaignStates states(numeric::CampaignStates::Mode::record);
  if (ctx.shard.count > 1 || o.record_states) ctx.states = &states;
  std::vector<numeric::ClaimRecord> records = registry.run(ctx, o.only);
  numeric::ReportRun run;
  run.version = o.version;
  run.seed = o.seed;
  run.samples = o.samples;
  run.shard = o.shard;
  run.only = o.only;
  run.wall_seconds = seconds_since(t0);
  if (ctx.states) run.shard_state = shard_state_json(records, states);
  return numeric::make_verify_report(std::move(records), std::move(run));
}

nlohmann::json shard_state_json(const std::vector<numeric::ClaimRecord>& records,
                                const numeric::CampaignStates& states) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& r : records) {
    nlohmann::json findings = nlohmann::json::array();
    for (const auto& f : r.result.findings) findings.push_back(numeric::to_json(f));
    out[r.spec->id] = {{"campaigns", states.recorded(r.spec->id)}, {"findings", findings}};
  }
  return out;
}

bool strict_failure(const std::vector<numeric::ClaimRecord>& records, const Strictness& strict) {
  const bool fail =
      (strict.fails || strict.undecided) && any_claim_is(records, numeric::Verdict::fails);
  const bool open = strict.undecided && any_claim_is(records, numeric::Verdict::undecided);
  return fail || open;
}

numeric::Registry certify_registry() {
  numeric::Registry registry;
  numeric::register_certified_claims(registry);
  return registry;
}

std::vector<numeric::ClaimRecord> certify(const numeric::Registry& registry,
                                          const CertifyOptions& o) {
  if (!(o.max_seconds >= 0) || !std::isfinite(o.max_seconds)) {
    throw InputError("max-seconds",
                     fmt::format("max-seconds: must be a finite number >= 0 (0 = no limit); "
                                 "got {}",
                                 o.max_seconds));
  }
  bool any = false;
  for (const auto& s : registry.specs()) any = any || numeric::glob_match(o.only, s.id);
  if (!any) {
    std::string ids;
    for (const auto& s : registry.specs()) ids += (ids.empty() ? "" : ", ") + s.id;
    throw InputError(
        "only", fmt::format("only: '{}' matches no certified claim (claims: {})", o.only, ids));
  }
  numeric::RunContext ctx;
  ctx.max_boxes = o.max_boxes;
  ctx.max_seconds = o.max_seconds;
  return registry.run(ctx, o.only);
}

ModelCheck check_model(const symbolic::Model& m, const std::string& version) {
  ModelCheck out;
  out.model = std::make_unique<const numeric::AxiomModel>(symbolic::axiom_model(m));
  out.specs = numeric::model_axiom_specs(*out.model);
  numeric::RunContext ctx;
  std::vector<numeric::ClaimRecord> records;
  out.all_hold = true;
  for (const auto& s : out.specs) {
    records.push_back(numeric::Registry::run_one(s, ctx));
    const numeric::Verdict v = records.back().verdict();
    out.all_hold =
        out.all_hold && (v == numeric::Verdict::holds || v == numeric::Verdict::certified);
  }
  numeric::ReportRun run;
  run.version = version;
  run.only = "model." + m.name;
  for (const auto& r : records) run.wall_seconds += r.seconds;
  out.report = numeric::make_verify_report(std::move(records), std::move(run));
  return out;
}

}  // namespace ppfxt::studies
