#include "numeric/claims/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>

#include <fmt/core.h>

#include "lemmas/lemma1.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/claims/all_claims.hpp"
#include "numeric/claims/theorem1_proof.hpp"
#include "numeric/claims/theorem1_runs.hpp"
#include "numeric/control/overshoot.hpp"
#include "numeric/control/section4.hpp"
#include "numeric/control/shipped_scenarios.hpp"
#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric {

namespace {

nlohmann::json exit_json(const FunnelExit& f) {
  return nlohmann::json{{"t", f.t},    {"x1", f.x1},  {"x2", f.x2},      {"e1", f.e1},
                        {"K_l", f.Kl}, {"K_u", f.Ku}, {"cause", f.cause}};
}

std::string run_id(const RunEvidence& r) { return r.scenario + "/" + r.spec->name; }

bool signals_finite(const RunMetrics& m) {
  return std::isfinite(m.max_abs_x2) && std::isfinite(m.max_abs_z1) &&
         std::isfinite(m.max_abs_omega_hat) && std::isfinite(m.max_abs_zeta1) &&
         std::isfinite(m.max_abs_zeta2) && std::isfinite(m.max_abs_x2f) &&
         std::isfinite(m.peak_abs_u1) && std::isfinite(m.integral_u1_sq);
}

}  // namespace

ClaimResult check_funnel_runs(const std::vector<RunEvidence>& runs) {
  ClaimResult res;
  if (runs.empty()) throw std::invalid_argument("theorem1.funnel needs at least one run");
  double worst_rel = HUGE_VAL;
  nlohmann::json table = nlohmann::json::array();
  for (const auto& r : runs) {
    const auto& m = r.result->metrics;
    const auto& f = r.spec->funnel.params;
    res.samples += m.steps;
    // Relative margin of the residual set from Ts on (1 = e1 = 0, 0 = on the edge, < 0 outside).
    const double rel = std::min((f.einf_u - m.max_e1_after_Ts) / f.einf_u,
                                (m.min_e1_after_Ts + f.einf_l) / f.einf_l);
    table.push_back({{"run", run_id(r)},
                     {"funnel_left", m.funnel_exit.has_value()},
                     {"completed", m.completed},
                     {"min_e1_after_Ts", m.min_e1_after_Ts},
                     {"max_e1_after_Ts", m.max_e1_after_Ts},
                     {"residual_relative_margin", rel},
                     {"peak_abs_u1", m.peak_abs_u1},
                     {"max_abs_z1", m.max_abs_z1},
                     {"max_abs_omega_hat", m.max_abs_omega_hat}});
    if (rel < worst_rel) {
      worst_rel = rel;
      res.worst = table.back();
    }
    std::string why;
    if (m.funnel_exit) {
      why = fmt::format("e1 left the funnel at t = {:.6g} s", m.funnel_exit->t);
    } else if (!m.completed) {
      why = "the run stopped before the horizon";
    } else if (!(rel >= 0)) {
      why = fmt::format("e1 outside [-e_inf, ebar_inf] after Ts: range [{:.6g}, {:.6g}]",
                        m.min_e1_after_Ts, m.max_e1_after_Ts);
    } else if (!signals_finite(m)) {
      why = "a signal is not finite";
    }
    if (!why.empty() && res.witness.is_null()) {
      res.verdict = Verdict::fails;
      res.witness = {{"run", run_id(r)}, {"why", why}};
      if (m.funnel_exit) res.witness["exit"] = exit_json(*m.funnel_exit);
    }
  }
  res.worst["runs"] = table;
  if (res.witness.is_null()) res.verdict = Verdict::holds;
  res.evidence =
      res.verdict == Verdict::fails
          ? fmt::format("{} of {} runs: {}", res.witness["run"].get<std::string>(), runs.size(),
                        res.witness["why"].get<std::string>())
          : fmt::format(
                "{} runs inside the funnel to the horizon; from Ts on e1 uses at most {:.3g}% "
                "of [-e_inf, ebar_inf]; boundedness checked only as: every signal finite on the "
                "simulated horizon (maxima of |z1|, |Omega_hat|, |u1| in the worst case), not "
                "against the residual set (41)",
                runs.size(), 100 * (1 - worst_rel));
  return res;
}

ClaimResult check_control_effort(const std::vector<RunEvidence>& designed,
                                 const RunEvidence& classical) {
  ClaimResult res;
  const auto& c = classical.result->metrics;
  nlohmann::json table = nlohmann::json::array();
  const RunEvidence* best = nullptr;
  double best_ratio = HUGE_VAL;
  for (const auto& d : designed) {
    const auto& m = d.result->metrics;
    ++res.samples;
    const double energy_ratio = m.integral_u1_sq / c.integral_u1_sq;
    const double peak_ratio = m.peak_abs_u1 / c.peak_abs_u1;
    table.push_back({{"run", run_id(d)},
                     {"m", ratio_text(d.spec->m)},
                     {"n", ratio_text(d.spec->n)},
                     {"integral_u1_sq", m.integral_u1_sq},
                     {"peak_abs_u1", m.peak_abs_u1},
                     {"energy_ratio_to_classical", energy_ratio},
                     {"peak_ratio_to_classical", peak_ratio},
                     {"completed", m.completed}});
    if (m.completed && energy_ratio < 1 && peak_ratio < 1 && energy_ratio < best_ratio) {
      best_ratio = energy_ratio;
      best = &d;
    }
  }
  res.worst = {{"classical",
                {{"run", run_id(classical)},
                 {"integral_u1_sq", c.integral_u1_sq},
                 {"peak_abs_u1", c.peak_abs_u1}}},
               {"designed", table}};
  if (!c.completed || best == nullptr) {
    res.verdict = Verdict::fails;
    res.witness = res.worst;
    res.evidence =
        "no m = n of the scenario reduces both int u1^2 and peak |u1| below the "
        "classical barrier";
    return res;
  }
  res.verdict = Verdict::holds;
  res.tight = {{"best_run", run_id(*best)},
               {"m", ratio_text(best->spec->m)},
               {"energy_ratio_to_classical", best_ratio}};
  std::string parts;
  for (const auto& row : table) {
    parts +=
        fmt::format("{}m=n={}: {:.4g}x", parts.empty() ? "" : ", ", row["m"].get<std::string>(),
                    row["energy_ratio_to_classical"].get<double>());
  }
  res.evidence = fmt::format(
      "int u1^2 relative to the classical barrier: {} (peak |u1| {:.4g} N "
      "for the classical barrier)",
      parts, c.peak_abs_u1);
  return res;
}

ClaimResult check_small_overshoot(const RunEvidence& proposed,
                                  const std::vector<RunEvidence>& comparisons, double window) {
  if (comparisons.empty()) throw std::invalid_argument("fig3.small_overshoot needs a comparison");
  ClaimResult res;
  const auto row = [&](const RunEvidence& r) {
    const auto& f = r.spec->funnel.params;
    const Overshoot o = measure_overshoot(r.result->samples, f.einf_l, f.einf_u, window);
    res.samples += r.result->samples.size();
    return std::pair{o, nlohmann::json{{"run", run_id(r)},
                                       {"e1_0", o.e0},
                                       {"turned", o.turned},
                                       {"t_turn", o.t_turn},
                                       {"e1_at_turn", o.e1_turn},
                                       {"crossed_zero_on_approach", o.crossed},
                                       {"t_cross", o.crossed ? nlohmann::json(o.t_cross)
                                                             : nlohmann::json(nullptr)},
                                       {"approach_overshoot", o.peak},
                                       {"percent_of_e1_0", o.percent},
                                       {"far_final_value", o.far_final},
                                       {"past_final_value", o.past_final},
                                       {"oscillation_window", {o.window_from, o.window_to}},
                                       {"oscillation_amplitude", o.oscillation},
                                       {"t_oscillation_amplitude", o.t_oscillation}}};
  };
  const auto text = [](const std::string& id, const Overshoot& o) {
    const std::string turn = o.turned ? fmt::format("turns at t = {:.3f} s", o.t_turn)
                                      : fmt::format("no turning point to t = {:.3f} s", o.t_turn);
    return fmt::format("{}: {} mrad past 0 on the approach ({}{}), steady oscillation {} mrad", id,
                       fmt::format("{:.2f}", 1e3 * o.peak), turn,
                       o.crossed ? fmt::format(", crossing 0 at t = {:.3f} s", o.t_cross)
                                 : std::string(", without crossing 0"),
                       fmt::format("{:.2f}", 1e3 * o.oscillation));
  };
  const auto [mine, mine_json] = row(proposed);
  nlohmann::json table = nlohmann::json::array({mine_json});
  std::string parts = text(run_id(proposed), mine);
  std::vector<std::string> not_larger;
  for (const auto& c : comparisons) {
    const auto [o, j] = row(c);
    table.push_back(j);
    parts += "; " + text(run_id(c), o);
    if (!(mine.peak < o.peak)) {
      not_larger.push_back(run_id(c));
      if (res.witness.is_null()) res.witness = {{"proposed", mine_json}, {"not_larger", j}};
    }
  }
  res.worst = {{"runs", table}};
  res.verdict = res.witness.is_null() ? Verdict::holds : Verdict::fails;
  std::string who;
  for (const auto& n : not_larger) who += (who.empty() ? "" : ", ") + n;
  res.evidence = fmt::format(
      "overshoot = how far e1 goes past 0 before its first turning point, oscillation = max |e1| "
      "over the last {:g} s (both on the recorded samples): {}; {}",
      window, parts,
      res.verdict == Verdict::holds
          ? std::string("the proposed law's approach overshoots least")
          : fmt::format("the proposed law's approach does not overshoot less than {}", who));
  return res;
}

lemmas::SettlingParams<double> lyapunov_rates(const ProposedLawParams& law, double tau) {
  const double p = law.p.value<double>(), q = law.q.value<double>();
  const double cp[] = {law.k11 / (1 + p) - 0.5, law.k21 / (1 + p), law.k11 * p / (1 + p),
                       law.k21 * p / (1 + p), law.lambda2 / 2 * std::pow(law.lambda1, (1 + p) / 2)};
  const double cq[] = {law.k12 / (1 + q) - 0.5, law.k22 / (1 + q), law.k12 * q / (1 + q),
                       law.k22 * q / (1 + q), q / (1 + q) * std::pow(law.lambda1, (1 + q) / 2)};
  const double cpmin = *std::min_element(std::begin(cp), std::end(cp));
  const double cqmin = *std::min_element(std::begin(cq), std::end(cq));
  if (!(cpmin > 0)) {
    throw std::domain_error(fmt::format("(39): k11/(1+p) - 1/2 = {} must be > 0", cp[0]));
  }
  if (!(cqmin > 0)) {
    throw std::domain_error(fmt::format("(39): k12/(1+q) - 1/2 = {} must be > 0", cq[0]));
  }
  constexpr double kComponents = 5;  // w1, w2, zeta1, zeta2, Omega error
  lemmas::SettlingParams<double> s;
  s.p = (1 + p) / 2;
  s.q = (1 + q) / 2;
  s.mu1 = std::pow(2.0, s.p) * cpmin;
  s.mu2 = std::pow(kComponents, 1 - s.q) * std::pow(2.0, s.q) * cqmin;
  s.mu3 = 0;
  s.tau = tau;
  return s;
}

double lyapunov_V(const Sample& s, double lambda1, double dbar1) {
  const double om = s.omega_hat - dbar1;
  return 0.5 * om * om / lambda1 +
         0.5 * (s.w1 * s.w1 + s.w2 * s.w2 + s.zeta1 * s.zeta1 + s.zeta2 * s.zeta2);
}

SettlingEntry settling_entry(const RunResult& r, double lambda1, double dbar1, double level) {
  SettlingEntry e;
  if (r.samples.empty()) throw std::invalid_argument("settling_entry: no samples");
  e.V0 = lyapunov_V(r.samples.front(), lambda1, dbar1);
  e.t_end = r.samples.back().t;
  bool outside = false;
  for (const auto& s : r.samples) {
    const double V = lyapunov_V(s, lambda1, dbar1);
    e.V_max = std::max(e.V_max, V);
    if (V > level) {
      e.left = true;
      outside = true;
      e.t_last_outside = s.t;
    } else if (outside) {
      outside = false;
      e.t_enter = s.t;
    }
  }
  e.inside_at_end = !outside;
  if (!e.left || outside || !r.metrics.completed) e.t_enter.reset();
  return e;
}

ClaimResult check_settling_bound(const std::vector<RunEvidence>& runs, double dbar1, double tau,
                                 const std::vector<double>& mu3) {
  if (runs.empty() || mu3.size() != runs.size()) {
    throw std::invalid_argument("check_settling_bound: one mu3 per run, >= 1 run");
  }
  ClaimResult res;
  nlohmann::json table = nlohmann::json::array();
  const nlohmann::json* latest = nullptr;  // the measured entry time closest to T1
  double worst_ratio = HUGE_VAL;           // T1 / t_enter, smallest over the measured entries
  std::size_t measured = 0, inside = 0, still_out = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const auto& law = r.spec->proposed;
    const auto s = theorem1::rates_40(theorem1::law_case(r.spec->name, law, dbar1), mu3[i], tau);
    lemmas::validate(s);
    const double T1 = lemmas::settling_time_lemma1(s);
    const double T2 = lemmas::settling_time_classical(s);
    const double R = lemmas::residual_bound_lemma1(s);
    const SettlingEntry e = settling_entry(*r.result, law.lambda1, dbar1, R);
    res.samples += r.result->samples.size();
    const char* status = e.t_enter                     ? "entered"
                         : !e.left                     ? "inside from the start"
                         : r.result->metrics.completed ? "outside at the horizon"
                                                       : "stopped before the horizon";
    table.push_back(
        {{"run", run_id(r)},
         {"mu1", s.mu1},
         {"mu2", s.mu2},
         {"mu3", s.mu3},
         {"residual_level_V", R},
         {"p_40", s.p},
         {"q_40", s.q},
         {"tau", tau},
         {"T1", T1},
         {"T2", T2},
         {"V0", e.V0},
         {"V0_over_residual_level", e.V0 / R},
         {"status", status},
         {"t_enter", e.t_enter ? nlohmann::json(*e.t_enter) : nlohmann::json(nullptr)},
         {"t_last_outside", e.left ? nlohmann::json(e.t_last_outside) : nlohmann::json(nullptr)},
         {"t_end", e.t_end}});
    if (!e.left) ++inside;
    // V above its residual level after T1, whether or not it enters later: (5) is broken.
    if (e.left && e.t_last_outside > T1 && res.witness.is_null()) {
      res.verdict = Verdict::fails;
      res.witness = table.back();
    }
    if (e.t_enter) {
      ++measured;
      const double ratio = T1 / *e.t_enter;
      if (ratio < worst_ratio) worst_ratio = ratio, res.worst = table.back();
    } else if (e.left) {
      ++still_out;
    }
  }
  if (measured > 0) latest = &res.worst;
  const auto base = fmt::format(
      "T1 = {:.4g} s (T2 = {:.4g} s) for the Sim I gains with the corrected (39) (mu1 = {:.4g}, "
      "mu2 = {:.4g}, mu3 = {:.4g} located, tau = {}); residual set (4) V <= {:.4g}; {} runs: {} "
      "start inside it (they test nothing about T1), {} enter it from outside, {} are outside "
      "at their last sample",
      table[0]["T1"].get<double>(), table[0]["T2"].get<double>(), table[0]["mu1"].get<double>(),
      table[0]["mu2"].get<double>(), table[0]["mu3"].get<double>(), tau,
      table[0]["residual_level_V"].get<double>(), runs.size(), inside, measured, still_out);
  if (res.verdict == Verdict::fails) {
    res.evidence =
        fmt::format("{}; {} is above its residual level at t = {:.4g} s > T1 = {:.4g} s", base,
                    res.witness["run"].get<std::string>(),
                    res.witness["t_last_outside"].get<double>(), res.witness["T1"].get<double>());
  } else if (!latest) {
    res.verdict = Verdict::undecided;
    res.worst = table[0];
    res.evidence = base +
                   "; no run enters the residual set from outside within its horizon, so "
                   "no entry time is measured against T1";
  } else {
    res.verdict = worst_ratio > kLooseFactor ? Verdict::loose : Verdict::holds;
    res.tight = {{"t_enter", res.worst["t_enter"]}, {"T1", res.worst["T1"]}};
    res.evidence = fmt::format(
        "{}; the latest entry is {} at t = {:.4g} s (V0 = {:.4g}, {:.3g} times the level): "
        "T1/t_enter = {:.3g} (sampled runs: the time of these starts, not the worst case)",
        base, res.worst["run"].get<std::string>(), res.worst["t_enter"].get<double>(),
        res.worst["V0"].get<double>(), res.worst["V0_over_residual_level"].get<double>(),
        worst_ratio);
  }
  res.worst["runs"] = table;
  return res;
}

Scenario far_start_scenario(const Scenario& sim1, std::uint64_t seed, std::uint64_t runs) {
  if (runs == 0) throw std::invalid_argument("far_start_scenario: runs must be >= 1");
  std::vector<const RunSpec*> laws;
  for (const auto& r : sim1.runs) {
    if (r.kind == LawKind::proposed && r.proposed.ubf != lemmas::UbfVariant::ppc) {
      laws.push_back(&r);
    }
  }
  if (laws.empty()) {
    throw std::invalid_argument(sim1.source +
                                ": no [[run]] of the proposed law with UBF (29)/(30)");
  }
  Scenario sc = sim1;
  sc.name = sim1.name + "_far_start";
  sc.description = fmt::format(
      "{} laws from far outside the residual set (4): Omega_hat(0), zeta1(0), zeta2(0) drawn "
      "(seed {})",
      sim1.name, seed);
  sc.figures.clear();
  sc.montecarlo.reset();
  sc.runs.clear();
  const auto signed_draw = [&](const char* key, std::uint64_t i) {
    SampleStream st(seed, std::string("theorem1.far_start.") + key, i);
    const double m = st.uniform(kFarZetaLo, kFarZetaHi);
    return st.chance(0.5) ? m : -m;
  };
  for (std::uint64_t i = 0; i < runs; ++i) {
    RunSpec r = *laws[i % laws.size()];
    r.name = fmt::format("{}_far{}", r.name, i);
    r.label += fmt::format(", far start {}", i);
    r.proposed.omega_hat_0 =
        SampleStream(seed, "theorem1.far_start.omega_hat_0", i).uniform(kFarOmegaLo, kFarOmegaHi);
    r.proposed.zeta1_0 = signed_draw("zeta1_0", i);
    r.proposed.zeta2_0 = signed_draw("zeta2_0", i);
    sc.runs.push_back(std::move(r));
  }
  return sc;
}

namespace {

/// The shipped scenarios, simulated once per process on `threads` workers (RunContext::threads
/// of the first claim that asks; the runs do not depend on the thread count).
struct Section4 {
  Scenario sim1, sim2;
  ScenarioResult res1, res2;
};

const Section4& section4(unsigned threads) {
  static std::once_flag once;
  static Section4 s;
  static std::exception_ptr error;
  std::call_once(once, [threads] {
    try {
      const std::filesystem::path dir = shipped_scenario_dir();
      s.sim1 = load_scenario(dir / "sim1.toml");
      s.sim2 = load_scenario(dir / "sim2.toml");
      s.res1 = run_scenario(s.sim1, threads);
      s.res2 = run_scenario(s.sim2, threads);
    } catch (...) {
      error = std::current_exception();
    }
  });
  if (error) std::rethrow_exception(error);
  return s;
}

std::vector<RunEvidence> evidence(const Scenario& sc, const ScenarioResult& res) {
  std::vector<RunEvidence> out;
  for (const auto& r : res.runs) {
    out.push_back({sc.name, r.spec, &r.result, r.lyapunov ? &*r.lyapunov : nullptr});
  }
  return out;
}

/// The runs of the proposed law (32)-(37) in a scenario; with the classical ppc barrier or with
/// the new UBFs (29)/(30) only.
std::vector<RunEvidence> proposed_runs(const Scenario& sc, const ScenarioResult& res,
                                       bool include_classical) {
  std::vector<RunEvidence> out;
  for (const auto& e : evidence(sc, res)) {
    if (e.spec->kind != LawKind::proposed) continue;
    if (!include_classical && e.spec->proposed.ubf == lemmas::UbfVariant::ppc) continue;
    out.push_back(e);
  }
  return out;
}

/// Every run of the proposed law in Sim I and Sim II (classical barrier and no-PF runs included).
std::vector<RunEvidence> all_proposed_runs(const Section4& s) {
  std::vector<RunEvidence> runs = proposed_runs(s.sim1, s.res1, true);
  for (const auto& e : proposed_runs(s.sim2, s.res2, true)) runs.push_back(e);
  return runs;
}

std::vector<PlantParams> plants_of(const Section4& s, const std::vector<RunEvidence>& runs) {
  std::vector<PlantParams> out;
  for (const auto& r : runs) {
    if (r.scenario != s.sim1.name && r.scenario != s.sim2.name &&
        r.scenario != s.sim1.name + "_far_start") {
      throw std::logic_error("plants_of: a run of an unknown scenario " + r.scenario);
    }
    out.push_back(r.scenario == s.sim2.name ? s.sim2.plant : s.sim1.plant);
  }
  return out;
}

/// The far-start runs (far_start_scenario of Sim I, kFarStartRuns), simulated once per seed in
/// the process on `threads` workers.
struct FarStart {
  Scenario sc;
  ScenarioResult res;
};

const FarStart& far_start(const Section4& s, std::uint64_t seed, unsigned threads) {
  static std::mutex mutex;
  static std::map<std::uint64_t, std::unique_ptr<FarStart>> done;
  std::lock_guard lock(mutex);
  std::unique_ptr<FarStart>& slot = done[seed];
  if (!slot) {
    auto f = std::make_unique<FarStart>();
    f->sc = far_start_scenario(s.sim1, seed, kFarStartRuns);
    f->res = run_scenario(f->sc, threads);  // its specs point into f->sc, which stays put
    slot = std::move(f);
  }
  return *slot;
}

/// `runs` followed by the far-start runs of the seed.
std::vector<RunEvidence> with_far_start(std::vector<RunEvidence> runs, const Section4& s,
                                        const RunContext& ctx) {
  const FarStart& f = far_start(s, ctx.seed, ctx.threads);
  for (const auto& e : evidence(f.sc, f.res)) runs.push_back(e);
  return runs;
}

/// mu3 of (39) for each run's gains (theorem1::mu3_39: 2e4 samples and local searches), computed
/// once per distinct gain set and seed in the process: theorem1.settling_bound,
/// theorem1.bound40.along_runs and theorem1.residual41 ask for the same Section IV gains; the memo
/// lives beside the runs.
std::vector<double> mu3_of_runs(const std::vector<RunEvidence>& runs,
                                const std::vector<PlantParams>& plants, std::uint64_t seed) {
  struct Done {
    std::uint64_t seed;
    theorem1::LawCase c;
    double mu3;
  };
  static std::mutex mutex;
  static std::vector<Done> done;
  const auto same = [](const theorem1::LawCase& a, const theorem1::LawCase& b) {
    const auto& x = a.gains;
    const auto& y = b.gains;
    return x.k11 == y.k11 && x.k12 == y.k12 && x.k21 == y.k21 && x.k22 == y.k22 &&
           x.delta1 == y.delta1 && x.epsilon1 == y.epsilon1 && x.delta2 == y.delta2 &&
           x.epsilon2 == y.epsilon2 && x.lambda1 == y.lambda1 && x.lambda2 == y.lambda2 &&
           x.lambda3 == y.lambda3 && a.p == b.p && a.q == b.q && a.dbar1 == b.dbar1;
  };
  // Held while a missing mu3 is located: a claim asking for the same gains meanwhile waits for
  // it instead of locating it again.
  std::lock_guard lock(mutex);
  std::vector<double> out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto c = theorem1::law_case("gains", runs[i].spec->proposed, plants[i].d_amp);
    const auto it = std::find_if(done.begin(), done.end(),
                                 [&](const Done& d) { return d.seed == seed && same(d.c, c); });
    if (it != done.end()) {
      out.push_back(it->mu3);
      continue;
    }
    const double mu3 = theorem1::mu3_39(c, seed);
    done.push_back({seed, std::move(c), mu3});
    out.push_back(mu3);
  }
  return out;
}

/// The window at the end of the 20 s Sim II horizon over which fig3.small_overshoot reports the
/// steady oscillation: [10 s, 20 s], long after Ts = 1.2 s and every approach's turning point,
/// and longer than one period of the reference (42) (6.67 s) and three of the disturbance (pi s).
constexpr double kOscillationWindow = 10;

/// tau of Lemma 1 for the settling claim: the paper leaves it open; 1/2 splits (6)-(7) evenly.
constexpr double kSettlingTau = 0.5;
/// The residual level of V is its maximum over the last quarter of the horizon.
constexpr double kResidualTail = 0.25;

}  // namespace

void register_closed_loop_claims(Registry& r) {
  r.add({"theorem1.funnel", "Theorem 1",
         "the attitude tracking error converges to a predefined region within a designer-defined "
         "time while the whole variables of the system are FxT bounded; checked on the Section IV "
         "runs as: K_l < e1 < K_u at every step, e1 in [-e_inf, ebar_inf] for t >= Ts, and every "
         "signal finite to the horizon (finiteness, not a stated bound)",
         "tests/numeric/claims/closed_loop_test.cpp:ClosedLoopClaims.FunnelCheckerCatchesExit",
         [](const RunContext& ctx) {
           const auto& s = section4(ctx.threads);
           std::vector<RunEvidence> runs = proposed_runs(s.sim1, s.res1, false);
           for (const auto& e : proposed_runs(s.sim2, s.res2, true)) runs.push_back(e);
           return check_funnel_runs(runs);
         }});
  r.add({"fig2.control_effort", "Remark 3, Fig. 2",
         "by selecting appropriate designed parameters, the newly developed UBFs can effectively "
         "diminish the consumption of the control input energy caused by the introduction of "
         "constraints",
         "tests/numeric/claims/closed_loop_test.cpp:ClosedLoopClaims.EffortCheckerFailsWithoutGain",
         [](const RunContext& ctx) {
           const auto& s = section4(ctx.threads);
           std::optional<RunEvidence> classical;
           for (const auto& e : proposed_runs(s.sim1, s.res1, true)) {
             if (e.spec->proposed.ubf == lemmas::UbfVariant::ppc) classical = e;
           }
           if (!classical) throw std::runtime_error("sim1.toml has no classical (ppc) run");
           return check_control_effort(proposed_runs(s.sim1, s.res1, false), *classical);
         }});
  r.add({"fig3.small_overshoot", "Fig. 3",
         "\"Furthermore, the tracking error owns better transient behavior, especially small "
         "overshoot.\" (Sim II: the proposed law against the law without PF and the CFB law); "
         "checked as: how far e1 goes past 0 before its first turning point (the approach's "
         "overshoot, numeric/control/overshoot.hpp) is smaller for the proposed law than for each "
         "comparison law; the steady oscillation (max |e1| over the last 10 s) is reported beside "
         "it, not judged",
         "tests/numeric/claims/closed_loop_test.cpp:ClosedLoopClaims.OvershootCheckerCatchesLarger",
         [](const RunContext& ctx) {
           const auto& s = section4(ctx.threads);
           std::optional<RunEvidence> mine;
           std::vector<RunEvidence> others;
           for (const auto& e : evidence(s.sim2, s.res2)) {
             if (e.spec->kind == LawKind::proposed && !mine) {
               mine = e;
             } else if (e.spec->kind != LawKind::proposed) {
               others.push_back(e);
             }
           }
           if (!mine) throw std::runtime_error("sim2.toml has no run of the proposed law");
           return check_small_overshoot(*mine, others, kOscillationWindow);
         }});
  r.add(
      {"theorem1.settling_bound", "Theorem 1, (38)-(40), Lemma 1",
       "w_i, zeta_i converge to the residual set (41) within a fixed time (T1 of (5) with mu1, "
       "mu2 of (40)); checked as: V of (38) enters the residual set (4) of Lemma 1 before T1 on "
       "the Sim I runs and on seeded runs of the Sim I laws started far outside it "
       "(Omega_hat(0), zeta1(0), zeta2(0) drawn); undecided unless some run enters from outside",
       "tests/numeric/claims/closed_loop_test.cpp:ClosedLoopClaims.SettlingFailsWhenEntryIsAfterT1",
       [](const RunContext& ctx) {
         const auto& s = section4(ctx.threads);
         const auto runs = with_far_start(proposed_runs(s.sim1, s.res1, false), s, ctx);
         return check_settling_bound(runs, s.sim1.plant.d_amp, kSettlingTau,
                                     mu3_of_runs(runs, plants_of(s, runs), ctx.seed));
       }});
  r.add(
      {"theorem1.bound40.along_runs", "(40)",
       "dV/dt <= -mu1 V^((1+p)/2) - mu2 V^((1+q)/2) + mu3 along the closed loop for t > t1 (every "
       "Sim I and Sim II run of the proposed law, at every recorded step)",
       "tests/numeric/claims/theorem1_runs_test.cpp:Theorem1Runs.AlongRunsFailsWithSmallMu3",
       [](const RunContext& ctx) {
         const auto& s = section4(ctx.threads);
         const auto runs = all_proposed_runs(s);
         const auto plants = plants_of(s, runs);
         return theorem1::check_40_along_runs(runs, plants, mu3_of_runs(runs, plants, ctx.seed),
                                              kSettlingTau);
       }});
  r.add({"theorem1.residual41", "(41)",
         "w_i, zeta_i converge within a fixed time to |w_i|, |zeta_i| <= min{sqrt(2 (mu3/((1-tau) "
         "mu1))^(2/(1+p))), sqrt(2 (mu3/((1-tau) mu2))^(2/(1+q)))}; checked on every Section IV "
         "run of the proposed law and on seeded far-start runs of the Sim I laws: the bound "
         "against the states over the last quarter of each run, and the states' entry time into "
         "it against T1 (undecided unless some run enters from outside)",
         "tests/numeric/claims/theorem1_runs_test.cpp:Theorem1Runs.Residual41FailsForLateRun",
         [](const RunContext& ctx) {
           const auto& s = section4(ctx.threads);
           const auto runs = with_far_start(all_proposed_runs(s), s, ctx);
           const auto plants = plants_of(s, runs);
           return theorem1::check_41(runs, plants, mu3_of_runs(runs, plants, ctx.seed),
                                     kSettlingTau, kResidualTail);
         }});
}

}  // namespace ppfxt::numeric
