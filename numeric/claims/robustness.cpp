#include "numeric/claims/robustness.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <fmt/core.h>

#include "numeric/control/montecarlo.hpp"
#include "numeric/control/montecarlo_summary.hpp"
#include "numeric/control/shipped_scenarios.hpp"

namespace ppfxt::numeric {

ClaimResult check_robust_funnel(const Scenario& scenario, const RobustOptions& o) {
  if (!scenario.montecarlo) {
    throw std::invalid_argument(scenario.source + ": theorem1.robust needs a [montecarlo] section");
  }
  Scenario sc = scenario;
  sc.montecarlo->runs = {o.law};
  if (campaign_laws(sc).size() != 1) {
    throw std::invalid_argument(scenario.source + ": no [[run]] named " + o.law);
  }
  MonteCarloOptions mo;
  mo.runs = o.runs;
  mo.seed = o.seed;
  mo.threads = o.threads;
  mo.lanes = kRobustLanes;
  const MonteCarloResult res = run_montecarlo(sc, mo);
  const std::vector<LawSummary> summaries = summarize(res);
  if (summaries.size() != 1) throw std::logic_error("claim robust: a campaign of one law expected");
  const LawSummary& summary = summaries.front();
  const std::uint64_t k = summary.in_funnel;
  const std::uint64_t n = summary.runs;
  const auto [lo, hi] = summary.clopper_pearson_95;

  ClaimResult r;
  r.samples = n;
  r.worst = {{"scenario", sc.name},
             {"law", o.law},
             {"seed", o.seed},
             {"runs", n},
             {"in_funnel", k},
             {"clopper_pearson_95", {lo, hi}},
             {"step", "scalar (lanes " + std::string(lane_isa_name(kRobustLanes)) + ")"},
             {"worst_run", summary.worst_run}};
  const MonteCarloRecord* first_out = nullptr;
  for (const auto& rec : res.records) {
    if (!rec.in_funnel && (!first_out || rec.index < first_out->index)) first_out = &rec;
  }
  // The file as shipped (scenarios/<name>): the report does not depend on where it was read.
  const std::string replay =
      fmt::format("ppfxt simulate scenarios/{} --montecarlo-run {{}} --seed {} --lanes {}",
                  std::filesystem::path(scenario.source).filename().string(), o.seed,
                  lane_isa_name(kRobustLanes));
  if (first_out) {
    r.verdict = Verdict::fails;
    r.witness = {{"run", first_out->index},
                 {"exit_time", first_out->exit_time ? nlohmann::json(*first_out->exit_time)
                                                    : nlohmann::json(nullptr)},
                 {"J_alpha", first_out->draw.plant.J_alpha},
                 {"L_a", first_out->draw.plant.L_a},
                 {"d_amp", first_out->draw.plant.d_amp},
                 {"d_freq", first_out->draw.plant.d_freq},
                 {"d_phase", first_out->draw.plant.d_phase},
                 {"x1_0", first_out->draw.x1_0},
                 {"replay", fmt::format(fmt::runtime(replay), first_out->index)}};
    r.evidence = fmt::format(
        "{} of {} perturbed {} runs of the {} law leave the funnel (first: run {}, replay with "
        "`{}`); share inside {:.4g}, 95% Clopper-Pearson [{:.4g}, {:.4g}]",
        n - k, n, sc.name, o.law, first_out->index,
        fmt::format(fmt::runtime(replay), first_out->index), static_cast<double>(k) / n, lo, hi);
    return r;
  }
  r.verdict = Verdict::holds;
  r.evidence = fmt::format(
      "all {} perturbed {} runs of the {} law keep the funnel to the horizon (seed {}); 95% "
      "Clopper-Pearson interval of the share [{:.4g}, {:.4g}]: at most {:.3g}% of such plants "
      "leave it at 95% confidence (a sampled bound, not a proof; larger campaigns: ppfxt "
      "montecarlo)",
      n, sc.name, o.law, o.seed, lo, hi, 100 * (1 - lo));
  return r;
}

void register_robustness_claims(Registry& r) {
  r.add({"theorem1.robust", "Theorem 1",
         "e1 stays in the funnel (K_l, K_u) for every plant of the class the theorem assumes; "
         "checked on a seeded robustness campaign of Sim II (scenarios/sim2.toml [montecarlo]: "
         "perturbed inertia, arm, masses, disturbance, start and measurement noise): every run "
         "of the proposed law keeps the funnel to the horizon, with the 95% Clopper-Pearson "
         "interval of the share",
         "tests/numeric/claims/robustness_test.cpp:Robustness.LargePerturbationsLeaveTheFunnel",
         [](const RunContext& ctx) {
           const std::filesystem::path dir = shipped_scenario_dir();
           RobustOptions o;
           o.seed = ctx.seed;
           o.threads = ctx.threads;
           return check_robust_funnel(load_scenario(dir / "sim2.toml"), o);
         }});
}

}  // namespace ppfxt::numeric
