// A small gnuplot driver for the report's figures (docs/design.md section 7: report/figures/*.png).
//
// render_png(figure, path) writes the data columns of every series to a temporary file next to
// the output, writes a gnuplot script (pngcairo terminal, size, title, axis labels, optional log
// axes, one line per series with its legend, optional filled bands with their edge lines), runs
// the gnuplot found at configure time (compile definition PPFXT_GNUPLOT, numeric/CMakeLists.txt)
// with posix_spawn, and renames the finished PNG into place, so a failure leaves no half-drawn
// figure. The temporary files are removed in every case.
//
// Non-finite y values (a bound whose precondition fails, a point outside a log axis) are not
// drawn: the line is broken there.
//
// Throws std::invalid_argument on a malformed figure (empty name, series whose columns differ in
// length, no series at all), std::runtime_error naming the figure when gnuplot is unavailable,
// fails, or produces no file (the message carries gnuplot's own error output).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ppfxt::numeric {

/// How one series is drawn.
enum class PlotStyle { lines, dashed_lines, points, lines_points };

/// One curve: y against x, drawn with its legend entry `title`.
struct PlotSeries {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  PlotStyle style = PlotStyle::lines;
  double line_width = 2.0;  ///< gnuplot linewidth units (1 = thinnest pngcairo line)
};

/// A filled region between lower(x) and upper(x) (e.g. a performance funnel), with its two edges
/// drawn as thin lines when `edge_lines` is set.
struct PlotBand {
  std::string title;
  std::vector<double> x;
  std::vector<double> lower;
  std::vector<double> upper;
  double fill_opacity = 0.25;  ///< 0 = transparent, 1 = solid
  bool edge_lines = true;
};

struct PlotAxis {
  std::string label;
  bool log_scale = false;
  std::optional<double> min;  ///< empty = autoscale
  std::optional<double> max;
};

struct Figure {
  std::string name;   ///< identifies the figure in error messages, e.g. "settling_vs_tau"
  std::string title;  ///< printed above the plot
  PlotAxis x;
  PlotAxis y;
  int width_px = 1000;  ///< PNG size in pixels
  int height_px = 650;
  std::string key_position = "top right";  ///< gnuplot `set key` position words
  /// gnuplot enhanced text (V_{res}, mu^2). Off by default: labels are printed verbatim.
  bool enhanced_text = false;
  std::vector<PlotBand> bands;  ///< drawn first, below the series
  std::vector<PlotSeries> series;
};

/// True when ppfxt was configured with a gnuplot (PPFXT_GNUPLOT) and that file is executable.
bool gnuplot_available();

/// Whether render_png would draw anything: some point of a band or a series is finite, of a
/// magnitude gnuplot reads (below DBL_MAX / 2) and, on a log axis, positive.
bool has_drawable_point(const Figure& figure);

/// The gnuplot executable ppfxt runs ("" when none was found at configure time).
std::string gnuplot_path();

/// Draws `figure` into the PNG file `png` (its directory must exist). See the header comment for
/// what it throws.
void render_png(const Figure& figure, const std::filesystem::path& png);

/// Kills (SIGKILL) and reaps the gnuplot that render_png is waiting for, if any, so that it writes
/// nothing more. Async-signal-safe (kill, waitpid on a lock-free atomic pid): for the signal
/// handler of the command line (app/interrupt.hpp).
void stop_running_gnuplot() noexcept;

}  // namespace ppfxt::numeric
