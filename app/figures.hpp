// The figures of `ppfxt verify` (docs/design.md section 7), drawn into <out>/figures/ with
// numeric/report/gnuplot.hpp from the lemmas/ templates and numeric::settling_time_exact through
// studies/settle.hpp (no formula is re-typed here):
//   settling_bounds_vs_tau.png  T1 (5), T2 (8), Lemma 2 (10), Lemma 3 (11) with a = 2, Lemma 4
//                               (14) as printed and tight, and T_exact, against tau in (0, 1);
//   settling_tradeoff.png       the trade-off tau sets: settling bound (T1, tight bound, T_exact)
//                               against the residual-set size V_res (4), tau running along the
//                               curves.
// Throws std::runtime_error naming the figure if gnuplot fails (numeric::render_png).
#pragma once

#include <filesystem>
#include <vector>

#include "lemmas/rational.hpp"

namespace ppfxt::app {

/// The parameter set of the settling figures. p + q = 2 is chosen so that every bound of
/// Section II.B applies at once: Lemma 2 (p + q = 2), Lemma 3 with a = (q - p)/(1 - p) = 2, and
/// Lemma 4 (p, q rational). mu1 = mu2 puts both splits (6)/(7) on the same scale, so the curves'
/// shape comes from tau alone; mu3 = 0.1 keeps the residual set well below the level V = 1 where
/// the two terms of (3) are equal, i.e. the settling phase dominates.
struct SettlingFigureSet {
  lemmas::Ratio p{3, 5};  ///< exponent p, dimensionless, 0 < p < 1 (3)
  lemmas::Ratio q{7, 5};  ///< exponent q, dimensionless, q > 1 (3); p + q = 2 (10)
  double mu1 = 1.0;       ///< gain of V^p, [V^(1-p)/s], > 0 (3)
  double mu2 = 1.0;       ///< gain of V^q, [V^(1-q)/s], > 0 (3)
  double mu3 = 0.1;       ///< perturbation bound, [V/s], 0 < mu3 < inf (3)
  double tau_min = 0.01;  ///< first tau of the grid, dimensionless, in (0, 1) (4)
  double tau_max = 0.99;  ///< last tau of the grid
  int tau_points = 99;    ///< grid size (uniform in tau)
};

/// Draws both figures into `dir` (created if missing); returns the files written.
std::vector<std::filesystem::path> draw_verify_figures(const std::filesystem::path& dir,
                                                       const SettlingFigureSet& set = {});

}  // namespace ppfxt::app
