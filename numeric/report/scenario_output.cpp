#include "numeric/report/scenario_output.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "numeric/report/gnuplot.hpp"
#include "numeric/report/json_text.hpp"

namespace ppfxt::numeric {

namespace {

nlohmann::json exit_json(const std::optional<FunnelExit>& f) {
  if (!f) return nullptr;
  return nlohmann::json{{"t", f->t},    {"x1", f->x1},  {"x2", f->x2},      {"e1", f->e1},
                        {"K_l", f->Kl}, {"K_u", f->Ku}, {"cause", f->cause}};
}

const char* controller_name(LawKind k) {
  switch (k) {
    case LawKind::proposed:
      return "proposed";
    case LawKind::proposed_no_pf:
      return "proposed_no_pf";
    case LawKind::cfb:
      return "cfb";
  }
  return "?";
}

/// The Lyapunov figure shows t up to this many times the largest Ts of its runs: the transient
/// (over by Ts, the funnel's settling time) and then the residual regime that mu3 sets.
constexpr double kLyapunovFigureTs = 3;

template <class F>
std::vector<double> column(const RunResult& r, F f) {
  std::vector<double> v;
  v.reserve(r.samples.size());
  for (const auto& s : r.samples) v.push_back(f(s));
  return v;
}

}  // namespace

nlohmann::json run_summary_json(const RunSpec& spec, const RunResult& result, double seconds) {
  const auto& m = result.metrics;
  // A statistic over the points after Ts: null when there is none (the run ended before Ts).
  const auto after_Ts = [&](double v) { return m.after_Ts ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json j{{"name", spec.name},
                   {"label", spec.label},
                   {"controller", controller_name(spec.kind)},
                   {"pf", std::string(lemmas::pf_name(spec.funnel.pf))},
                   {"Ts", spec.funnel.params.Ts},
                   {"e_inf", spec.funnel.params.einf_l},
                   {"ebar_inf", spec.funnel.params.einf_u},
                   {"completed", m.completed},
                   {"t_end", m.t_end},
                   {"funnel_left", m.funnel_exit.has_value()},
                   {"funnel_exit", exit_json(m.funnel_exit)},
                   {"law_failure", exit_json(m.law_failure)},
                   {"stopped_non_finite", m.stopped_non_finite()},
                   {"max_abs_e1_after_Ts", after_Ts(m.max_abs_e1_after_Ts)},
                   {"min_e1_after_Ts", after_Ts(m.min_e1_after_Ts)},
                   {"max_e1_after_Ts", after_Ts(m.max_e1_after_Ts)},
                   {"max_e1", m.max_e1},
                   {"overshoot", m.overshoot},
                   {"integral_u1_sq", m.integral_u1_sq},
                   {"peak_abs_u1", m.peak_abs_u1},
                   {"t_enter_residual", m.t_enter_residual ? nlohmann::json(*m.t_enter_residual)
                                                           : nlohmann::json(nullptr)},
                   {"bounded",
                    {{"max_abs_x2", m.max_abs_x2},
                     {"max_abs_z1", m.max_abs_z1},
                     {"max_abs_omega_hat", m.max_abs_omega_hat},
                     {"max_abs_zeta1", m.max_abs_zeta1},
                     {"max_abs_zeta2", m.max_abs_zeta2},
                     {"max_abs_x2f", m.max_abs_x2f}}},
                   {"steps", m.steps},
                   {"rhs_calls", m.rhs_calls},
                   {"halvings", m.halvings},
                   {"seconds", seconds}};
  if (spec.kind != LawKind::cfb) {
    j["ubf"] = spec.kind == LawKind::proposed ? std::string(lemmas::ubf_name(spec.proposed.ubf))
                                              : std::string("none");
    j["m"] = ratio_text(spec.m);
    j["n"] = ratio_text(spec.n);
    j["c1"] = spec.proposed.ubf_params.c1;
    j["c2"] = spec.proposed.ubf_params.c2;
    j["z2_reading"] = spec.proposed.z2 == Z2Reading::z1 ? "z1" : "w1";
  }
  // JSON has no infinity: a number beyond double is written null, as an absent one is, and
  // named in "non_finite" so the two nulls are told apart.
  j["non_finite"] = null_non_finite(j);
  if (spec.funnel.model) {  // law.model: the model file's funnel (and barrier)
    j["pf"] = "model " + spec.funnel.model->kernel->name;
    j["model_file"] = spec.model_file;
    if (spec.kind == LawKind::proposed) j["ubf"] = j["pf"];
  }
  return j;
}

nlohmann::json scenario_summary_json(const Scenario& sc, const ScenarioResult& res) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : res.runs) {
    runs.push_back(run_summary_json(*r.spec, r.result, r.seconds));
    if (r.lyapunov) runs.back()["lyapunov_40"] = lyapunov_summary_json(*r.lyapunov);
  }
  nlohmann::json columns = sample_columns();
  for (const auto& c : lyapunov_columns()) columns.push_back(c);
  const char* integrator = sc.sim.integrator == Integrator::rk4 ? "rk4" : "dopri5";
  return nlohmann::json{{"scenario", sc.name},    {"description", sc.description},
                        {"source", sc.source},    {"integrator", integrator},
                        {"step", sc.sim.step},    {"horizon", sc.sim.horizon},
                        {"m_e", sc.plant.m_e},    {"runs", runs},
                        {"csv_columns", columns}, {"seconds", res.seconds}};
}

const std::vector<std::string>& lyapunov_columns() {
  static const std::vector<std::string> cols{"V", "dVdt", "rhs40"};
  return cols;
}

nlohmann::json lyapunov_summary_json(const LyapunovTrace& tr) {
  const bool defined = tr.steps_after_t1 > 0;
  return nlohmann::json{
      {"columns", lyapunov_columns()},
      {"V", "(38): (Omega_hat - dbar1)^2/(2 lambda1) + (w1^2 + zeta1^2 + w2^2 + zeta2^2)/2"},
      {"dVdt", "dV/dt of (38) along the plant (1) under the law (32)-(37), at the recorded state"},
      {"rhs40", "(40): -mu1 V^p_40 - mu2 V^q_40 + mu3"},
      {"mu1", tr.s40.mu1},
      {"mu2", tr.s40.mu2},
      {"p_40", tr.s40.p},
      {"q_40", tr.s40.q},
      {"mu3", defined ? nlohmann::json(tr.mu3_run) : nlohmann::json(nullptr)},
      {"mu3_is",
       "the smallest mu3 making (40) hold at every recorded step after t1 (as "
       "theorem1.bound40.along_runs finds it); mu1, mu2 from the corrected (39) with Lemma 6"},
      {"t1", tr.t1},
      {"eps_f_level", kEpsFLevel},
      {"t_of_mu3", defined ? nlohmann::json(tr.t_of_mu3_run) : nlohmann::json(nullptr)},
      {"steps_after_t1", tr.steps_after_t1},
      {"max_abs_eps_f_after_t1", tr.max_abs_eps_f_after_t1}};
}

void write_run_csv(const std::filesystem::path& path, const RunResult& result,
                   const LyapunovTrace* lyapunov) {
  if (lyapunov && lyapunov->at.size() != result.samples.size()) {
    throw std::logic_error("write_run_csv: the Lyapunov trace is not that of the run");
  }
  std::FILE* f = std::fopen(path.string().c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  const auto fail = [&](int err) {
    std::fclose(f);
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             (err ? std::strerror(err) : "write error"));
  };
  try {
    const auto& cols = sample_columns();
    for (std::size_t i = 0; i < cols.size(); ++i) {
      fmt::print(f, "{}{}", i ? "," : "", cols[i]);
    }
    if (lyapunov) {
      for (const auto& c : lyapunov_columns()) fmt::print(f, ",{}", c);
    }
    fmt::print(f, "\n");
    for (std::size_t row = 0; row < result.samples.size(); ++row) {
      const Sample& s = result.samples[row];
      fmt::print(f,
                 "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
                 "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}",
                 s.t, s.x1, s.x2, s.x1d, s.e1, s.Kl, s.Ku, s.z1, s.u1, s.omega_hat, s.zeta1,
                 s.zeta2, s.x1f, s.x2f, s.alpha1, s.w1, s.w2, s.eta1, s.eta2);
      if (lyapunov) {
        const LyapunovPoint& pt = lyapunov->at[row];
        fmt::print(f, ",{:.17g},{:.17g},", pt.V, pt.vdot);
        if (lyapunov->steps_after_t1 > 0) fmt::print(f, "{:.17g}", lyapunov->rhs40(row));
      }
      fmt::print(f, "\n");
    }
  } catch (const std::system_error& e) {  // fmt::print: a write failed (full disk)
    fail(e.code().value());
  }
  if (std::fflush(f) != 0 || std::ferror(f)) fail(errno);
  if (std::fclose(f) != 0) {
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  }
}

std::vector<std::filesystem::path> draw_scenario_figures(const Scenario& sc,
                                                         const ScenarioResult& res,
                                                         const std::filesystem::path& dir) {
  std::map<std::string, const ScenarioRun*> by_name;
  for (const auto& r : res.runs) by_name[r.spec->name] = &r;
  std::vector<std::filesystem::path> written;
  for (const auto& fs : sc.figures) {
    Figure fig;
    fig.name = fs.name;
    fig.title = fs.title;
    fig.x.label = "t [s]";
    if (fs.t_max > 0) fig.x.max = fs.t_max;
    for (const auto& name : fs.runs) {
      const ScenarioRun& r = *by_name.at(name);
      const auto t = column(r.result, [](const Sample& s) { return s.t; });
      const std::string& label = r.spec->label;
      if (fs.kind == "u1") {
        fig.y.label = "u1 [N]";
        fig.series.push_back({label, t, column(r.result, [](const Sample& s) { return s.u1; })});
      } else if (fs.kind == "e1_funnel") {
        fig.y.label = "e1 [rad]";
        fig.key_position = "bottom right";
        if (fig.bands.empty()) {
          fig.bands.push_back({"funnel K_l(t) < e1 < K_u(t)", t,
                               column(r.result, [](const Sample& s) { return s.Kl; }),
                               column(r.result, [](const Sample& s) { return s.Ku; })});
        }
        fig.series.push_back({label, t, column(r.result, [](const Sample& s) { return s.e1; })});
      } else {
        fig.y.label = "signal";
        const std::string suffix = fs.runs.size() > 1 ? " (" + name + ")" : "";
        fig.series.push_back({"Omega_hat" + suffix, t,
                              column(r.result, [](const Sample& s) { return s.omega_hat; })});
        fig.series.push_back(
            {"zeta1" + suffix, t, column(r.result, [](const Sample& s) { return s.zeta1; })});
        fig.series.push_back(
            {"zeta2" + suffix, t, column(r.result, [](const Sample& s) { return s.zeta2; })});
      }
    }
    const auto png = dir / (fs.name + ".png");
    render_png(fig, png);
    written.push_back(png);
  }
  return written;
}

std::optional<std::filesystem::path> draw_lyapunov_figure(const Scenario& sc,
                                                          const ScenarioResult& res,
                                                          const std::filesystem::path& dir) {
  Figure fig;
  fig.name = "lyapunov_40";
  fig.title = sc.name + ": V of (38), dV/dt and the right side of (40) (mu3 of the run after t1)";
  fig.x.label = "t [s]";
  fig.y.label = "V [V], dV/dt and rhs40 [V/s]";
  fig.key_position = "bottom right";
  std::size_t traced = 0;
  double Ts = 0;
  for (const auto& r : res.runs) {
    if (!r.lyapunov) continue;
    ++traced;
    Ts = std::max(Ts, r.spec->funnel.params.Ts);
  }
  fig.x.max = std::min(sc.sim.horizon, kLyapunovFigureTs * Ts);
  for (const auto& r : res.runs) {
    if (!r.lyapunov) continue;
    const LyapunovTrace& tr = *r.lyapunov;
    const auto t = column(r.result, [](const Sample& s) { return s.t; });
    const std::string suffix = traced > 1 ? " (" + r.spec->name + ")" : "";
    std::vector<double> V, vdot, rhs;
    for (std::size_t i = 0; i < tr.at.size(); ++i) {
      V.push_back(tr.at[i].V);
      vdot.push_back(tr.at[i].vdot);
      rhs.push_back(tr.steps_after_t1 > 0 ? tr.rhs40(i) : std::nan(""));
    }
    fig.series.push_back({"V" + suffix, t, V});
    fig.series.push_back({"dV/dt" + suffix, t, vdot});
    const std::string mu3 = tr.steps_after_t1 > 0 ? fmt::format("mu3 = {:.4g}", tr.mu3_run)
                                                  : std::string("no step after t1");
    fig.series.push_back({"rhs40, " + mu3 + suffix, t, rhs, PlotStyle::dashed_lines});
  }
  if (fig.series.empty()) return std::nullopt;
  const auto png = dir / (fig.name + ".png");
  render_png(fig, png);
  return png;
}

}  // namespace ppfxt::numeric
