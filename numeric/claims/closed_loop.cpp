#include "numeric/claims/closed_loop.hpp"

#include <algorithm>
#include <cmath>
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
                                  const std::vector<RunEvidence>& comparisons) {
  if (comparisons.empty()) throw std::invalid_argument("fig3.small_overshoot needs a comparison");
  ClaimResult res;
  const auto row = [&](const RunEvidence& r) {
    const auto& f = r.spec->funnel.params;
    const Overshoot o = measure_overshoot(r.result->samples, f.einf_l, f.einf_u);
    res.samples += r.result->samples.size();
    return std::pair{o, nlohmann::json{{"run", run_id(r)},
                                       {"e1_0", o.e0},
                                       {"crossed_zero", o.crossed},
                                       {"t_cross", o.t_cross},
                                       {"peak_past_zero", o.peak},
                                       {"t_peak", o.t_peak},
                                       {"percent_of_e1_0", o.percent},
                                       {"far_final_value", o.far_final},
                                       {"past_final_value", o.past_final}}};
  };
  const auto [mine, mine_json] = row(proposed);
  nlohmann::json table = nlohmann::json::array({mine_json});
  std::string parts =
      fmt::format("{} {:.4g} mrad ({:.3g}%, {:.4g} mrad past ebar_inf)", run_id(proposed),
                  1e3 * mine.peak, mine.percent, 1e3 * mine.past_final);
  for (const auto& c : comparisons) {
    const auto [o, j] = row(c);
    table.push_back(j);
    parts += fmt::format("; {} {:.4g} mrad ({:.3g}%, {:.4g} mrad past)", run_id(c), 1e3 * o.peak,
                         o.percent, 1e3 * o.past_final);
    if (!(mine.peak < o.peak) && res.witness.is_null()) {
      res.witness = {{"proposed", mine_json}, {"not_larger", j}};
    }
  }
  res.worst = {{"runs", table}};
  res.verdict = res.witness.is_null() ? Verdict::holds : Verdict::fails;
  res.evidence = fmt::format(
      "far-side peak of e1 over the first excursion past 0 (recorded samples): {}; {}", parts,
      res.verdict == Verdict::holds ? "the proposed law overshoots least"
                                    : "the proposed law does not overshoot less than every "
                                      "comparison law");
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

double simulated_settling_time(const RunResult& r, double lambda1, double dbar1, double tail) {
  if (r.samples.empty()) throw std::invalid_argument("simulated_settling_time: no samples");
  const double t_end = r.samples.back().t;
  const double t_tail = (1 - tail) * t_end;
  double v_res = 0;
  for (const auto& s : r.samples) {
    if (s.t >= t_tail) v_res = std::max(v_res, lyapunov_V(s, lambda1, dbar1));
  }
  double t_settle = 0;
  for (const auto& s : r.samples) {
    if (lyapunov_V(s, lambda1, dbar1) > v_res) t_settle = s.t;
  }
  return t_settle;
}

double entry_time(const RunResult& r, double lambda1, double dbar1, double level) {
  double t_settle = 0;
  for (const auto& s : r.samples) {
    if (lyapunov_V(s, lambda1, dbar1) > level) t_settle = s.t;
  }
  return t_settle;
}

ClaimResult check_settling_bound(const std::vector<RunEvidence>& runs, double dbar1, double tau,
                                 double tail, const std::vector<double>& mu3) {
  ClaimResult res;
  nlohmann::json table = nlohmann::json::array();
  double worst_ratio = HUGE_VAL;  // T1 / T_sim, smallest over the runs
  if (!mu3.empty() && mu3.size() != runs.size()) {
    throw std::invalid_argument("check_settling_bound: one mu3 per run");
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const auto& law = r.spec->proposed;
    const auto s =
        mu3.empty() ? lyapunov_rates(law, tau)
                    : theorem1::rates_40(theorem1::law_case(r.spec->name, law, dbar1), mu3[i], tau);
    lemmas::validate(s);
    const double T1 = lemmas::settling_time_lemma1(s);
    const double T2 = lemmas::settling_time_classical(s);
    const double T_sim =
        mu3.empty() ? simulated_settling_time(*r.result, law.lambda1, dbar1, tail)
                    : entry_time(*r.result, law.lambda1, dbar1, lemmas::residual_bound_lemma1(s));
    const double V0 =
        r.result->samples.empty() ? 0 : lyapunov_V(r.result->samples.front(), law.lambda1, dbar1);
    ++res.samples;
    table.push_back(
        {{"run", run_id(r)},
         {"mu1", s.mu1},
         {"mu2", s.mu2},
         {"mu3", s.mu3},
         {"residual_level_V",
          mu3.empty() ? nlohmann::json(nullptr) : nlohmann::json(lemmas::residual_bound_lemma1(s))},
         {"p_40", s.p},
         {"q_40", s.q},
         {"tau", tau},
         {"T1", T1},
         {"T2", T2},
         {"V0", V0},
         {"T_sim", T_sim},
         {"t_enter_residual_e1", r.result->metrics.t_enter_residual
                                     ? nlohmann::json(*r.result->metrics.t_enter_residual)
                                     : nlohmann::json(nullptr)}});
    const double ratio = T_sim > 0 ? T1 / T_sim : HUGE_VAL;
    if (ratio < worst_ratio || res.worst.empty()) {
      worst_ratio = ratio;
      res.worst = table.back();
    }
    if (T_sim > T1 && res.witness.is_null()) {
      res.verdict = Verdict::fails;
      res.witness = table.back();
    }
  }
  res.worst["runs"] = table;
  if (res.verdict != Verdict::fails) {
    res.verdict = worst_ratio > kLooseFactor ? Verdict::loose : Verdict::holds;
    if (res.verdict == Verdict::loose) {
      res.tight = {{"T_sim", res.worst["T_sim"]}, {"T1", res.worst["T1"]}};
    }
  }
  if (mu3.empty()) {
    res.evidence = fmt::format(
        "T1 = {:.4g} s (T2 = {:.4g} s) for the Sim I gains (mu1 = {:.4g}, mu2 = {:.4g}, tau = {}); "
        "V of (38) reaches its residual level after {:.4g} s in the closest run (T1/T_sim = "
        "{:.3g})",
        res.worst["T1"].get<double>(), res.worst["T2"].get<double>(),
        res.worst["mu1"].get<double>(), res.worst["mu2"].get<double>(), tau,
        res.worst["T_sim"].get<double>(), worst_ratio);
  } else {
    res.evidence = fmt::format(
        "T1 = {:.4g} s (T2 = {:.4g} s) for the Sim I gains with the corrected (39) (mu1 = {:.4g}, "
        "mu2 = {:.4g}, mu3 = {:.4g} located, tau = {}); V of (38) is inside its residual set (4), "
        "V <= {:.4g}, from t = {:.4g} s on in the latest run (V0 = {:.4g})",
        res.worst["T1"].get<double>(), res.worst["T2"].get<double>(),
        res.worst["mu1"].get<double>(), res.worst["mu2"].get<double>(),
        res.worst["mu3"].get<double>(), tau, res.worst["residual_level_V"].get<double>(),
        res.worst["T_sim"].get<double>(), res.worst["V0"].get<double>());
  }
  return res;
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
  for (const auto& r : runs) out.push_back(r.scenario == s.sim1.name ? s.sim1.plant : s.sim2.plant);
  return out;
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
         "checked as: the far-side peak of e1 past 0 in the approach is smaller for the proposed "
         "law than for each comparison law",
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
           return check_small_overshoot(*mine, others);
         }});
  r.add({"theorem1.settling_bound", "Theorem 1, (38)-(40), Lemma 1",
         "w_i, zeta_i converge to the residual set (41) within a fixed time (T1 of (5) with mu1, "
         "mu2 of (40))",
         "tests/numeric/claims/closed_loop_test.cpp:ClosedLoopClaims.SettlingCheckerCatchesLateRun",
         [](const RunContext& ctx) {
           const auto& s = section4(ctx.threads);
           const auto runs = proposed_runs(s.sim1, s.res1, false);
           return check_settling_bound(runs, s.sim1.plant.d_amp, kSettlingTau, kResidualTail,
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
         "mu1))^(2/(1+p))), sqrt(2 (mu3/((1-tau) mu2))^(2/(1+q)))}",
         "tests/numeric/claims/theorem1_runs_test.cpp:Theorem1Runs.Residual41FailsForLateRun",
         [](const RunContext& ctx) {
           const auto& s = section4(ctx.threads);
           const auto runs = all_proposed_runs(s);
           const auto plants = plants_of(s, runs);
           return theorem1::check_41(runs, plants, mu3_of_runs(runs, plants, ctx.seed),
                                     kSettlingTau, kResidualTail);
         }});
}

}  // namespace ppfxt::numeric
