#include "app/figures.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

#include "numeric/report/gnuplot.hpp"
#include "studies/settle.hpp"

namespace ppfxt::app {

namespace {

namespace fs = std::filesystem;
using numeric::PlotSeries;
using numeric::PlotStyle;
using studies::compute_settle_bounds;
using studies::double_number;
using studies::exact_number;
using studies::SettleBounds;
using studies::SettleInput;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TauSweep {
  std::vector<double> tau, T1, T2, lemma2, lemma3, lemma4, lemma4_tight, T_exact, residual_V;
};

TauSweep sweep(const SettlingFigureSet& set) {
  if (set.tau_points < 2 || !(set.tau_min > 0 && set.tau_max < 1 && set.tau_min < set.tau_max)) {
    throw std::invalid_argument(
        "SettlingFigureSet: needs 0 < tau_min < tau_max < 1 and "
        "tau_points >= 2");
  }
  TauSweep s;
  SettleInput in;
  in.p = exact_number(set.p);
  in.q = exact_number(set.q);
  in.mu1 = double_number(set.mu1);
  in.mu2 = double_number(set.mu2);
  in.mu3 = double_number(set.mu3);
  for (int i = 0; i < set.tau_points; ++i) {
    const double tau =
        set.tau_min + (set.tau_max - set.tau_min) * i / static_cast<double>(set.tau_points - 1);
    in.tau = double_number(tau);
    const SettleBounds b = compute_settle_bounds(in);
    s.tau.push_back(tau);
    s.T1.push_back(b.T1);
    s.T2.push_back(b.T2);
    s.lemma2.push_back(b.lemma2.value_or(kNaN));
    s.lemma3.push_back(b.lemma3 ? b.lemma3->bound : kNaN);
    s.lemma4.push_back(b.lemma4.value_or(kNaN));
    s.lemma4_tight.push_back(b.lemma4_tight);
    s.T_exact.push_back(b.T_exact);
    s.residual_V.push_back(b.residual_V);
  }
  return s;
}

std::string set_text(const SettlingFigureSet& set) {
  return fmt::format("p = {}, q = {}, mu1 = {}, mu2 = {}, mu3 = {}", set.p.str(), set.q.str(),
                     set.mu1, set.mu2, set.mu3);
}

}  // namespace

std::vector<fs::path> draw_verify_figures(const fs::path& dir, const SettlingFigureSet& set) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  const TauSweep s = sweep(set);
  long a = 0;
  lemma3_precondition(exact_number(set.p), exact_number(set.q), &a);
  std::vector<fs::path> written;

  numeric::Figure bounds;
  bounds.name = "settling_bounds_vs_tau";
  bounds.title = "Settling-time bounds against tau (" + set_text(set) + ")";
  bounds.x = {"tau (split scalar of (6)-(7))", false, 0.0, 1.0};
  bounds.y = {"settling time bound [s]", true, std::nullopt, std::nullopt};
  bounds.series = {
      PlotSeries{"T2 (8), classical", s.tau, s.T2, PlotStyle::lines, 2},
      PlotSeries{"T1 (5), Lemma 1", s.tau, s.T1, PlotStyle::lines, 2},
      PlotSeries{"Lemma 4 as printed (14)", s.tau, s.lemma4, PlotStyle::lines, 2},
      PlotSeries{"Lemma 2 (10)", s.tau, s.lemma2, PlotStyle::lines, 4},
      PlotSeries{fmt::format("Lemma 3 (11), a = {}", a), s.tau, s.lemma3, PlotStyle::points, 1},
      PlotSeries{"Lemma 4 tight (each split to its residual level)", s.tau, s.lemma4_tight,
                 PlotStyle::dashed_lines, 2},
      PlotSeries{"T_exact (comparison system, quadrature)", s.tau, s.T_exact, PlotStyle::lines, 3},
  };
  written.push_back(dir / (bounds.name + ".png"));
  numeric::render_png(bounds, written.back());

  numeric::Figure tradeoff;
  tradeoff.name = "settling_tradeoff";
  tradeoff.title = fmt::format(
      "Trade-off set by tau in [{}, {}]: settling bound vs residual set "
      "({})",
      set.tau_min, set.tau_max, set_text(set));
  tradeoff.x = {"residual bound V_res = min{R6, R7} of (4); tau grows to the right", true,
                std::nullopt, std::nullopt};
  tradeoff.y = {"settling time [s]", true, std::nullopt, std::nullopt};
  tradeoff.series = {
      PlotSeries{"T1 (5)", s.residual_V, s.T1, PlotStyle::lines_points, 2},
      PlotSeries{"Lemma 4 tight bound", s.residual_V, s.lemma4_tight, PlotStyle::lines_points, 2},
      PlotSeries{"T_exact", s.residual_V, s.T_exact, PlotStyle::lines_points, 2},
  };
  written.push_back(dir / (tradeoff.name + ".png"));
  numeric::render_png(tradeoff, written.back());
  return written;
}

}  // namespace ppfxt::app
