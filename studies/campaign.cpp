#include "studies/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fmt/core.h>

#include "lemmas/performance_function.hpp"
#include "numeric/engine/sampler.hpp"
#include "numeric/engine/workers.hpp"
#include "numeric/report/gnuplot.hpp"
#include "numeric/report/json_text.hpp"
#include "numeric/report/montecarlo_json.hpp"
#include "numeric/report/report_digest.hpp"
#include "numeric/report/scenario_output.hpp"
#include "studies/drawn_axioms.hpp"

namespace ppfxt::studies {

namespace {

/// Bins of each histogram figure.
constexpr int kHistogramBins = 30;
/// Relative width of the one bin of a histogram whose values are all equal and so large that
/// lo + 1 rounds to lo: narrow enough to read as a single value, wide enough for gnuplot to draw.
constexpr double kSingleValueBin = 1.0 / 64;
/// The histogram of v as a step outline (x at bin edges), for gnuplot's lines style. Values that
/// are not finite are left out (a run whose law failed may have none to show); the bins are
/// computed on v scaled by its largest magnitude, so that no difference of two values can
/// overflow (a campaign's costs may span [1e-300, 1e300]).
numeric::PlotSeries histogram(const std::string& title, std::vector<double> v) {
  numeric::PlotSeries s;
  s.title = title;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return s;
  const auto [lo_it, hi_it] = std::minmax_element(v.begin(), v.end());
  double lo = *lo_it, hi = *hi_it;
  if (!(hi > lo)) {  // one value: the bin [lo, lo + 1], or one of relative width kSingleValueBin
    hi = lo + 1 > lo ? lo + 1 : lo + std::fabs(lo) * kSingleValueBin;
    if (!std::isfinite(hi)) hi = lo, lo -= std::fabs(lo) * kSingleValueBin;
  }
  const double scale = std::max(std::fabs(lo), std::fabs(hi));
  const double span = hi / scale - lo / scale;  // in (0, 2]
  std::vector<double> count(kHistogramBins, 0);
  for (double x : v) {
    const double at = (x / scale - lo / scale) / span * kHistogramBins;
    const double bin = std::clamp(std::floor(at), 0.0, static_cast<double>(kHistogramBins - 1));
    count[static_cast<std::size_t>(bin)] += 1;
  }
  const auto edge = [&](int b) {  // lo + b (hi - lo) / bins, without forming hi - lo
    return b == kHistogramBins ? hi : scale * (lo / scale + span * b / kHistogramBins);
  };
  s.x.push_back(lo);
  s.y.push_back(0);
  for (int b = 0; b < kHistogramBins; ++b) {
    s.x.push_back(edge(b)), s.y.push_back(count[static_cast<std::size_t>(b)]);
    s.x.push_back(edge(b + 1)), s.y.push_back(count[static_cast<std::size_t>(b)]);
  }
  s.x.push_back(hi);
  s.y.push_back(0);
  return s;
}

void draw_figures(const numeric::Scenario& sc, const numeric::MonteCarloResult& r,
                  const std::filesystem::path& dir) {
  struct Metric {
    const char* key;
    const char* label;
    std::optional<double> (*of)(const numeric::MonteCarloRecord&);  ///< none: no value to show
  };
  const Metric metrics[] = {
      {"integral_u1_sq", "int u1^2 dt [N^2 s]",
       [](const numeric::MonteCarloRecord& r) { return std::optional(r.integral_u1_sq); }},
      {"peak_abs_u1", "peak |u1| [N]",
       [](const numeric::MonteCarloRecord& r) { return std::optional(r.peak_abs_u1); }},
      {"max_abs_e1_after_Ts", "max |e1| after Ts [rad]",
       [](const numeric::MonteCarloRecord& r) { return r.max_abs_e1_after_Ts; }}};
  for (const auto& m : metrics) {
    numeric::Figure f;
    f.name = std::string("hist_") + m.key;
    f.title = sc.name + ": " + m.label + " over the Monte Carlo runs";
    f.x.label = m.label;
    f.y.label = "runs";
    for (const auto& law : r.laws) {
      std::vector<double> v;
      for (const auto& rec : r.records) {
        if (const auto x = m.of(rec); rec.law == law && x) v.push_back(*x);
      }
      f.series.push_back(histogram(law, std::move(v)));
    }
    // No value to show (no run reached Ts, or every value beyond what gnuplot reads): no figure.
    if (numeric::has_drawable_point(f)) numeric::render_png(f, dir / (f.name + ".png"));
  }
  const auto laws = numeric::campaign_laws(sc);
  for (std::size_t l = 0; l < laws.size(); ++l) {
    const numeric::Envelope& e = r.envelopes[l];
    numeric::Figure f;
    f.name = "envelope_" + laws[l]->name;
    f.title = sc.name + ": e1 of every run (" + laws[l]->label + ") in the nominal funnel";
    f.x.label = "t [s]";
    f.y.label = "e1 [rad]";
    numeric::PlotBand runs{"e1 over all runs", {}, {}, {}, 0.5, true};
    numeric::PlotSeries kl{"K_l (nominal)", {}, {}, numeric::PlotStyle::dashed_lines, 1.5};
    numeric::PlotSeries ku{"K_u (nominal)", {}, {}, numeric::PlotStyle::dashed_lines, 1.5};
    const auto& fp = laws[l]->funnel;
    for (std::size_t k = 0; k < e.e1_min.size(); ++k) {
      if (!std::isfinite(e.e1_min[k])) continue;
      const double t = static_cast<double>(k) * e.dt;
      runs.x.push_back(t), runs.lower.push_back(e.e1_min[k]), runs.upper.push_back(e.e1_max[k]);
      kl.x.push_back(t), kl.y.push_back(lemmas::pf(fp.pf, lemmas::PfSide::lower, t, fp.params));
      ku.x.push_back(t), ku.y.push_back(lemmas::pf(fp.pf, lemmas::PfSide::upper, t, fp.params));
    }
    f.bands.push_back(std::move(runs));
    f.series.push_back(std::move(kl));
    f.series.push_back(std::move(ku));
    if (numeric::has_drawable_point(f)) numeric::render_png(f, dir / (f.name + ".png"));
  }
}

void write_runs_csv(const std::filesystem::path& path, const numeric::MonteCarloResult& r) {
  std::ofstream out(path);
  out << "index,law,in_funnel,exit_time,integral_u1_sq,peak_abs_u1,max_abs_e1_after_Ts,"
         "t_enter_residual,J_alpha,L_a,m_e,d_amp,d_freq,d_phase,x1_0,x2_0\n";
  const auto num = [](double x) { return fmt::format("{:.17g}", x); };
  const auto opt = [&](const std::optional<double>& x) { return x ? num(*x) : std::string(); };
  for (const auto& rec : r.records) {
    const auto& d = rec.draw;
    out << rec.index << ',' << rec.law << ',' << (rec.in_funnel ? 1 : 0) << ','
        << opt(rec.exit_time) << ',' << num(rec.integral_u1_sq) << ',' << num(rec.peak_abs_u1)
        << ',' << opt(rec.max_abs_e1_after_Ts) << ',' << opt(rec.t_enter_residual) << ','
        << num(d.plant.J_alpha) << ',' << num(d.plant.L_a) << ',' << num(d.plant.m_e) << ','
        << num(d.plant.d_amp) << ',' << num(d.plant.d_freq) << ',' << num(d.plant.d_phase) << ','
        << num(d.x1_0) << ',' << num(d.x2_0) << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string() + " (disk full?)");
}

}  // namespace

CampaignScenario load_campaign_scenario(const std::string& path, const KernelCache& cache) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read scenario file " + path);
  // As numeric::load_scenario reads: what cannot be read (a folder) parses as an empty scenario,
  // refused naming its first missing key.
  std::ostringstream text;
  text << in.rdbuf();
  const std::string bytes = text.str();
  CampaignScenario out;
  ModelScenario ms = parse_scenario_with_models(bytes, path, cache);
  out.scenario = std::move(ms.scenario);
  out.axioms = std::move(ms.axioms);
  for (const auto& r : out.scenario.runs) (void)numeric::make_law(r);
  numeric::check_law_start(out.scenario);
  if (!out.scenario.montecarlo) {
    throw std::invalid_argument(path +
                                ": has no [montecarlo] section (the ranges of the campaign: "
                                "README, \"ppfxt montecarlo\")");
  }
  out.fnv1a = fmt::format("{:016x}", numeric::stream_key(bytes));
  return out;
}

CampaignReport run_campaign(const CampaignScenario& cs, const numeric::MonteCarloOptions& o,
                            const std::string& version) {
  check_drawn_axioms(cs.scenario, cs.axioms, o);
  CampaignReport rep;
  rep.result = numeric::run_montecarlo(cs.scenario, o);
  rep.summary = numeric::summarize(rep.result);
  CampaignHeader& h = rep.header;
  h.version = version;
  h.scenario = cs.scenario.name;
  h.source = cs.scenario.source;
  h.scenario_fnv1a = cs.fnv1a;
  h.seed = o.seed;
  h.runs = o.runs;
  h.shard = o.shard;
  return rep;
}

CampaignReport campaign_report_of_merge(const nlohmann::json& merged,
                                        numeric::MonteCarloResult result) {
  CampaignReport rep;
  CampaignHeader& h = rep.header;
  try {
    h.tool = merged.at("tool").get<std::string>();
    h.version = merged.at("version").get<std::string>();
    h.scenario = merged.at("scenario").get<std::string>();
    h.source = merged.at("source").get<std::string>();
    h.scenario_fnv1a = merged.at("scenario_fnv1a").get<std::string>();
    h.seed = merged.at("seed").get<std::uint64_t>();
    h.runs = merged.at("runs").get<std::uint64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("the merged report's header: ") + e.what());
  }
  h.shard = numeric::Shard{};
  rep.result = std::move(result);
  rep.summary = numeric::summarize(rep.result);
  return rep;
}

nlohmann::json campaign_report_json(const CampaignReport& report) {
  const CampaignHeader& h = report.header;
  nlohmann::json j = numeric::to_json(report.result);
  j["tool"] = h.tool;
  j["version"] = h.version;
  j["scenario"] = h.scenario;
  j["source"] = h.source;
  j["scenario_fnv1a"] = h.scenario_fnv1a;
  j["seed"] = h.seed;
  j["runs"] = h.runs;
  j["shard"] = fmt::format("{}/{}", h.shard.index, h.shard.count);
  numeric::seal_report(j);  // the merge refuses a shard whose records or header were edited
  return j;
}

void write_campaign_output(const numeric::Scenario& sc, const CampaignReport& report,
                           const std::filesystem::path& dir) {
  const auto laws = numeric::campaign_laws(sc);
  write_runs_csv(dir / "runs.csv", report.result);
  // One worst run per law, simulated side by side (each file is written by its own task), by the
  // campaign's step (at any width the records' digits).
  std::vector<std::pair<const numeric::RunSpec*, std::uint64_t>> worst;
  for (const numeric::LawSummary& s : report.summary) {
    for (const numeric::RunSpec* l : laws) {
      if (l->name == s.name) worst.emplace_back(l, s.worst_run);
    }
  }
  const CampaignHeader& h = report.header;
  numeric::run_tasks(numeric::worker_count(0, worst.size()), worst.size(), [&](std::uint64_t k) {
    const auto& [law, index] = worst[k];
    numeric::write_run_csv(
        dir / ("worst_" + law->name + ".csv"),
        numeric::resimulate(sc, *law, h.seed, index, numeric::LaneIsa::automatic));
  });
  if (numeric::gnuplot_available()) draw_figures(sc, report.result, dir);
  std::ofstream out(dir / "montecarlo.json");
  out << numeric::json_text(campaign_report_json(report)) << "\n";
  out.close();
  if (!out) throw std::runtime_error("cannot write montecarlo.json (disk full?)");
}

}  // namespace ppfxt::studies
