#include "numeric/claims/theorem1_runs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "lemmas/lemma1.hpp"

namespace ppfxt::numeric::theorem1 {

namespace {

struct RunTrace {
  double t1 = 0, mu3_run = -HUGE_VAL, t_worst = 0, max_eps_after_t1 = 0, V0 = 0;
  double t_enter = 0;  ///< last time V exceeds the residual bound (4) (0: never)
  double max_state_after_T1 = 0, max_state_tail = 0;
  double max_state_0 = 0;                ///< max |w_i|, |zeta_i| at the first sample
  bool states_left = false;              ///< some sample has a state above the (41) bound
  double t_states_last_out = 0;          ///< the last such sample [s]
  std::optional<double> t_states_enter;  ///< measured entry into the (41) box for good [s]
  std::uint64_t steps = 0;
};

/// The trace of one run; `bound` is the (41) bound the states' entry time is measured against
/// (0: none measured).
RunTrace trace_run(const RunEvidence& ev, const PlantParams& plant,
                   const lemmas::SettlingParams<double>& s40, double T1, double tail,
                   double bound) {
  const auto& samples = ev.result->samples;
  // mu1, mu2 of s40 are those of the trace (bound40_rates_of: both from the corrected (39));
  // tau enters neither them nor V, dV/dt, t1 or mu3_run, so run_scenario's trace serves.
  std::optional<LyapunovTrace> own;
  if (!ev.lyapunov) own = lyapunov_trace(ev.spec->proposed, plant, *ev.result, s40.tau);
  const LyapunovTrace& lt = ev.lyapunov ? *ev.lyapunov : *own;
  RunTrace tr;
  tr.t1 = lt.t1;
  tr.mu3_run = lt.mu3_run;
  tr.t_worst = lt.t_of_mu3_run;
  tr.max_eps_after_t1 = lt.max_abs_eps_f_after_t1;
  tr.steps = lt.steps_after_t1;
  const double R = lemmas::residual_bound_lemma1(s40);
  const double t_end = samples.empty() ? 0 : samples.back().t;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& smp = samples[i];
    const double V = lt.at[i].V;
    if (i == 0) tr.V0 = V;
    if (V > R) tr.t_enter = smp.t;
    const double xmax = std::max(
        {std::fabs(smp.w1), std::fabs(smp.w2), std::fabs(smp.zeta1), std::fabs(smp.zeta2)});
    if (smp.t >= T1) tr.max_state_after_T1 = std::max(tr.max_state_after_T1, xmax);
    if (smp.t >= (1 - tail) * t_end) tr.max_state_tail = std::max(tr.max_state_tail, xmax);
    if (i == 0) tr.max_state_0 = xmax;
    if (bound > 0 && xmax > bound) {
      tr.states_left = true;
      tr.t_states_last_out = smp.t;
      tr.t_states_enter.reset();
    } else if (tr.states_left && !tr.t_states_enter) {
      tr.t_states_enter = smp.t;
    }
  }
  if (!ev.result->metrics.completed) tr.t_states_enter.reset();
  return tr;
}

std::string run_name(const RunEvidence& r) { return r.scenario + "/" + r.spec->name; }

}  // namespace

ClaimResult check_40_along_runs(const std::vector<RunEvidence>& runs,
                                const std::vector<PlantParams>& plants,
                                const std::vector<double>& mu3_39, double tau) {
  if (runs.size() != plants.size() || runs.size() != mu3_39.size() || runs.empty()) {
    throw std::invalid_argument("check_40_along_runs: one plant and one mu3 per run, >= 1 run");
  }
  ClaimResult r;
  nlohmann::json table = nlohmann::json::array();
  double worst_ratio = -HUGE_VAL;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const LawCase lc = law_case(run_name(runs[i]), runs[i].spec->proposed, plants[i].d_amp);
    const auto s40 = rates_40(lc, mu3_39[i], tau);
    const RunTrace tr = trace_run(runs[i], plants[i], s40, 0, 0, 0);
    r.samples += tr.steps;
    const double ratio = tr.mu3_run / mu3_39[i];
    table.push_back({{"run", run_name(runs[i])},
                     {"t1", tr.t1},
                     {"steps_after_t1", tr.steps},
                     {"max_abs_eps_f_after_t1", tr.max_eps_after_t1},
                     {"mu1", s40.mu1},
                     {"mu2", s40.mu2},
                     {"mu3_39", mu3_39[i]},
                     {"mu3_run", tr.mu3_run},
                     {"t_of_mu3_run", tr.t_worst}});
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      r.worst = table.back();
    }
    if (!(tr.mu3_run <= mu3_39[i]) && r.witness.is_null()) {
      r.verdict = Verdict::fails;
      r.witness = table.back();
    }
  }
  r.worst["runs"] = table;
  if (!r.verdict) r.verdict = Verdict::holds;
  r.tight = {{"largest_mu3_run_over_mu3_39", worst_ratio}};
  r.evidence = fmt::format(
      "{} runs, {} recorded steps after t1 (|x1f - alpha1| < {:g} from t1 on): the smallest mu3 "
      "making (40) true along a run is at most {:.4g} of the mu3 (39) needs ({} {:.4g} vs {:.4g}, "
      "mu1 = {:.4g}, mu2 = {:.4g})",
      runs.size(), r.samples, kEpsFLevel, worst_ratio, r.worst["run"].get<std::string>(),
      r.worst["mu3_run"].get<double>(), r.worst["mu3_39"].get<double>(),
      r.worst["mu1"].get<double>(), r.worst["mu2"].get<double>());
  return r;
}

ClaimResult check_41(const std::vector<RunEvidence>& runs, const std::vector<PlantParams>& plants,
                     const std::vector<double>& mu3_39, double tau, double tail) {
  if (runs.size() != plants.size() || runs.size() != mu3_39.size() || runs.empty()) {
    throw std::invalid_argument("check_41: one plant and one mu3 per run, >= 1 run");
  }
  ClaimResult r;
  nlohmann::json table = nlohmann::json::array();
  double worst_ratio = HUGE_VAL;  // bound / simulated tail maximum
  double worst_time = HUGE_VAL;   // T1 / the states' measured entry time
  nlohmann::json latest;          // the run with the measured entry closest to T1
  std::size_t measured = 0, inside = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const LawCase lc = law_case(run_name(runs[i]), runs[i].spec->proposed, plants[i].d_amp);
    const auto s40 = rates_40(lc, mu3_39[i], tau);
    const double T1 = lemmas::settling_time_lemma1(s40);
    const double bound = lemmas::residual_bound_41(s40);
    const RunTrace tr = trace_run(runs[i], plants[i], s40, T1, tail, bound);
    const double t_end = runs[i].result->samples.empty() ? 0 : runs[i].result->samples.back().t;
    r.samples += runs[i].result->samples.size();
    table.push_back({{"run", run_name(runs[i])},
                     {"mu1", s40.mu1},
                     {"mu2", s40.mu2},
                     {"mu3", s40.mu3},
                     {"tau", tau},
                     {"T1", T1},
                     {"t_end", t_end},
                     {"residual_bound_41", bound},
                     {"V0", tr.V0},
                     {"residual_bound_V_4", lemmas::residual_bound_lemma1(s40)},
                     {"t_V_enters_residual_set", tr.t_enter},
                     {"max_abs_w_zeta_0", tr.max_state_0},
                     {"t_states_enter_41", tr.t_states_enter ? nlohmann::json(*tr.t_states_enter)
                                                             : nlohmann::json(nullptr)},
                     {"max_abs_w_zeta_after_T1",
                      T1 < t_end ? nlohmann::json(tr.max_state_after_T1) : nlohmann::json(nullptr)},
                     {"max_abs_w_zeta_tail", tr.max_state_tail}});
    if (!tr.states_left) ++inside;
    const double ratio = tr.max_state_tail > 0 ? bound / tr.max_state_tail : HUGE_VAL;
    if (ratio < worst_ratio) {
      worst_ratio = ratio;
      r.worst = table.back();
    }
    if (tr.t_states_enter) {
      ++measured;
      const double time_ratio = T1 / *tr.t_states_enter;
      if (time_ratio < worst_time) worst_time = time_ratio, latest = table.back();
    }
    const bool late = tr.t_enter > T1 || (tr.states_left && tr.t_states_last_out > T1) ||
                      (T1 < t_end && tr.max_state_after_T1 > bound);
    if (late && r.witness.is_null()) {
      r.verdict = Verdict::fails;
      r.witness = table.back();
    }
  }
  r.worst["runs"] = table;
  if (!r.verdict) {
    if (measured == 0) {
      r.verdict = Verdict::undecided;
    } else {
      r.verdict =
          worst_ratio > kLooseFactor || worst_time > kLooseFactor ? Verdict::loose : Verdict::holds;
      r.tight = {{"residual_bound_41", r.worst["residual_bound_41"]},
                 {"max_abs_w_zeta_tail", r.worst["max_abs_w_zeta_tail"]},
                 {"t_states_enter_41", latest["t_states_enter_41"]},
                 {"T1", latest["T1"]}};
    }
  }
  const std::string size = fmt::format(
      "(41) with mu1 = {:.4g}, mu2 = {:.4g}, mu3 = {:.4g} (tau = {}): |w_i|, |zeta_i| <= {:.4g}; "
      "the runs reach at most {:.4g} over the last {:g}% ({}; bound/simulated >= {:.3g}); T1 = "
      "{:.4g} s; {} runs, {} start inside the bound",
      r.worst["mu1"].get<double>(), r.worst["mu2"].get<double>(), r.worst["mu3"].get<double>(), tau,
      r.worst["residual_bound_41"].get<double>(), r.worst["max_abs_w_zeta_tail"].get<double>(),
      100 * tail, r.worst["run"].get<std::string>(), worst_ratio, r.worst["T1"].get<double>(),
      runs.size(), inside);
  if (r.verdict == Verdict::fails) {
    r.evidence = fmt::format(
        "{}; {} is outside after T1 = {:.4g} s (V above its residual set (4) until t = {:.4g} s, "
        "max |w_i|, |zeta_i| after T1 {})",
        size, r.witness["run"].get<std::string>(), r.witness["T1"].get<double>(),
        r.witness["t_V_enters_residual_set"].get<double>(),
        r.witness["max_abs_w_zeta_after_T1"].is_null()
            ? std::string("not reached")
            : fmt::format("{:.4g}", r.witness["max_abs_w_zeta_after_T1"].get<double>()));
  } else if (measured == 0) {
    r.evidence = size +
                 "; no run's states enter the bound from outside within its horizon, so no "
                 "convergence time is measured against T1";
  } else {
    r.evidence = fmt::format(
        "{}; {} runs enter it from outside, the latest {} at t = {:.4g} s (max |w_i|, |zeta_i| = "
        "{:.4g} at t = 0): T1/t_enter = {:.3g}",
        size, measured, latest["run"].get<std::string>(), latest["t_states_enter_41"].get<double>(),
        latest["max_abs_w_zeta_0"].get<double>(), worst_time);
  }
  return r;
}

}  // namespace ppfxt::numeric::theorem1
