#include "numeric/report/gnuplot.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

extern char** environ;

namespace ppfxt::numeric {

namespace {

namespace fs = std::filesystem;

/// gnuplot's single-quoted string: only the quote itself needs escaping (doubled).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  out += '\'';
  return out;
}

std::string title_clause(const std::string& title) {
  return title.empty() ? std::string("notitle") : "title " + quoted(title);
}

std::string range_bound(const std::optional<double>& v) {
  return v ? fmt::format("{:.17g}", *v) : std::string("*");
}

/// gnuplot reads a number of larger magnitude as undefined (its VERYLARGE, DBL_MAX / 2), and
/// stops on a plot whose points are all undefined.
constexpr double kGnuplotLargest = std::numeric_limits<double>::max() / 2;

/// A value can be drawn on this axis: finite, of a magnitude gnuplot reads, and positive on a
/// log axis.
bool drawable(double v, const PlotAxis& axis) {
  return std::isfinite(v) && std::fabs(v) < kGnuplotLargest && (!axis.log_scale || v > 0);
}

std::string style_clause(const PlotSeries& s) {
  switch (s.style) {
    case PlotStyle::lines:
      return fmt::format("with lines lw {:g}", s.line_width);
    case PlotStyle::dashed_lines:
      return fmt::format("with lines lw {:g} dt 2", s.line_width);
    case PlotStyle::points:
      return "with points pt 7 ps 0.6";
    case PlotStyle::lines_points:
      return fmt::format("with linespoints lw {:g} pt 7 ps 0.6", s.line_width);
  }
  return "with lines";
}

/// Removes the listed files when it goes out of scope (success or throw).
struct TempFiles {
  std::vector<fs::path> paths;
  ~TempFiles() {
    for (const auto& p : paths) {
      std::error_code ec;
      fs::remove(p, ec);
    }
  }
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void validate(const Figure& f) {
  if (f.name.empty()) throw std::invalid_argument("figure: name must not be empty");
  if (f.series.empty() && f.bands.empty()) {
    throw std::invalid_argument("figure " + f.name + ": needs at least one series or band");
  }
  if (f.width_px <= 0 || f.height_px <= 0) {
    throw std::invalid_argument("figure " + f.name + ": width_px and height_px must be > 0");
  }
  for (const auto& s : f.series) {
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument("figure " + f.name + ": series '" + s.title +
                                  "' has x and y columns of different lengths");
    }
  }
  for (const auto& b : f.bands) {
    if (b.x.size() != b.lower.size() || b.x.size() != b.upper.size()) {
      throw std::invalid_argument("figure " + f.name + ": band '" + b.title +
                                  "' has columns of different lengths");
    }
  }
}

/// The gnuplot child being waited for (0: none), for stop_running_gnuplot().
std::atomic<pid_t> g_running_child{0};
static_assert(std::atomic<pid_t>::is_always_lock_free, "read from a signal handler");

/// Runs `gnuplot script`, stdout and stderr into `log`; returns the wait status.
int run_gnuplot(const std::string& exe, const fs::path& script, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  const std::string script_arg = script.string();
  std::vector<char*> argv{const_cast<char*>(exe.c_str()), const_cast<char*>(script_arg.c_str()),
                          nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -rc;  // negative: spawn failed with errno rc
  g_running_child.store(pid);
  int status = 0;
  int result = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result = -errno;
      break;
    }
  }
  g_running_child.store(0);
  return result < 0 ? result : status;
}

}  // namespace

std::string gnuplot_path() {
#ifdef PPFXT_GNUPLOT
  return PPFXT_GNUPLOT;
#else
  return "";
#endif
}

void stop_running_gnuplot() noexcept {
  const pid_t pid = g_running_child.exchange(0);
  if (pid <= 0) return;
  ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}

bool has_drawable_point(const Figure& figure) {
  for (const auto& b : figure.bands) {
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      if (drawable(b.x[i], figure.x) && drawable(b.lower[i], figure.y) &&
          drawable(b.upper[i], figure.y))
        return true;
    }
  }
  for (const auto& s : figure.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (drawable(s.x[i], figure.x) && drawable(s.y[i], figure.y)) return true;
    }
  }
  return false;
}

bool gnuplot_available() {
  const std::string exe = gnuplot_path();
  return !exe.empty() && ::access(exe.c_str(), X_OK) == 0;
}

void render_png(const Figure& figure, const fs::path& png) {
  validate(figure);
  if (!gnuplot_available()) {
    throw std::runtime_error("figure " + figure.name +
                             ": no gnuplot (ppfxt was configured without one; apt-get install "
                             "gnuplot-nox and reconfigure)");
  }
  static std::atomic<unsigned> counter{0};
  const fs::path dir = png.has_parent_path() ? png.parent_path() : fs::path(".");
  const std::string stem = fmt::format(".{}.ppfxt-{}-{}", png.filename().string(),
                                       static_cast<long>(::getpid()), counter++);
  TempFiles temp;
  const fs::path data = dir / (stem + ".dat");
  const fs::path script = dir / (stem + ".gp");
  const fs::path log = dir / (stem + ".log");
  const fs::path tmp_png = dir / (stem + ".png");
  temp.paths = {data, script, log, tmp_png};

  // Data: one gnuplot index block per band and per series that has a drawable point (blocks
  // separated by two blank lines); a single blank line breaks a line where a value cannot be
  // drawn. gnuplot counts blocks by blank lines, so a block never starts with one, never holds two
  // in a row, and a band or series with nothing drawable (e.g. every value undefined) has no block
  // and is left out of the plot: gnuplot would otherwise stop with "all points undefined".
  std::ostringstream dat;
  std::vector<std::string> plots;
  int block = 0;
  /// The rows of one block, with at most one blank line between two rows.
  struct Block {
    std::string text;
    std::size_t rows = 0;
    bool broken = false;  ///< a point since the last row could not be drawn
    void row(const std::string& r) {
      if (broken && rows > 0) text += '\n';
      text += r;
      ++rows;
      broken = false;
    }
    void gap() { broken = true; }
  };
  for (const auto& b : figure.bands) {
    Block k;
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      if (drawable(b.x[i], figure.x) && drawable(b.lower[i], figure.y) &&
          drawable(b.upper[i], figure.y)) {
        k.row(fmt::format("{:.17g} {:.17g} {:.17g}\n", b.x[i], b.lower[i], b.upper[i]));
      } else {
        k.gap();
      }
    }
    if (k.rows == 0) continue;
    dat << k.text << "\n\n";
    const std::string src = fmt::format("{} index {}", quoted(data.string()), block);
    plots.push_back(fmt::format("{} using 1:2:3 with filledcurves fs transparent solid {:g} {}",
                                src, b.fill_opacity, title_clause(b.title)));
    if (b.edge_lines) {
      plots.push_back(fmt::format("{} using 1:2 with lines lw 1 lc rgb 'gray30' notitle", src));
      plots.push_back(fmt::format("{} using 1:3 with lines lw 1 lc rgb 'gray30' notitle", src));
    }
    ++block;
  }
  for (const auto& s : figure.series) {
    Block k;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (drawable(s.x[i], figure.x) && drawable(s.y[i], figure.y)) {
        k.row(fmt::format("{:.17g} {:.17g}\n", s.x[i], s.y[i]));
      } else {
        k.gap();
      }
    }
    if (k.rows == 0) continue;
    dat << k.text << "\n\n";
    plots.push_back(fmt::format("{} index {} using 1:2 {} {}", quoted(data.string()), block,
                                style_clause(s), title_clause(s.title)));
    ++block;
  }
  if (plots.empty()) {
    throw std::runtime_error("figure " + figure.name + ": no drawable point in any series");
  }
  {
    std::ofstream out(data);
    out << dat.str();
    if (!out) {
      throw std::runtime_error("figure " + figure.name + ": cannot write " + data.string() + ": " +
                               std::strerror(errno));
    }
  }

  std::ostringstream gp;
  gp << fmt::format("set terminal pngcairo size {},{} {} font ',11'\n", figure.width_px,
                    figure.height_px, figure.enhanced_text ? "enhanced" : "noenhanced");
  gp << "set output " << quoted(tmp_png.string()) << "\n";
  if (!figure.title.empty()) gp << "set title " << quoted(figure.title) << "\n";
  gp << "set xlabel " << quoted(figure.x.label) << "\n";
  gp << "set ylabel " << quoted(figure.y.label) << "\n";
  if (figure.x.log_scale) gp << "set logscale x\n";
  if (figure.y.log_scale) gp << "set logscale y\n";
  gp << fmt::format("set xrange [{}:{}]\n", range_bound(figure.x.min), range_bound(figure.x.max));
  gp << fmt::format("set yrange [{}:{}]\n", range_bound(figure.y.min), range_bound(figure.y.max));
  gp << "set key " << figure.key_position << " box opaque\n";
  gp << "set grid\n";
  gp << "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) {
    gp << (i ? ", \\\n     " : "") << plots[i];
  }
  gp << "\nunset output\n";
  {
    std::ofstream out(script);
    out << gp.str();
    if (!out) {
      throw std::runtime_error("figure " + figure.name + ": cannot write " + script.string() +
                               ": " + std::strerror(errno));
    }
  }

  const int status = run_gnuplot(gnuplot_path(), script, log);
  if (status < 0) {
    throw std::runtime_error(fmt::format("figure {}: cannot start {}: {}", figure.name,
                                         gnuplot_path(), std::strerror(-status)));
  }
  const std::string messages = read_all(log);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(
        fmt::format("figure {}: gnuplot failed (status {}): {}", figure.name, status, messages));
  }
  std::error_code ec;
  if (!fs::exists(tmp_png, ec) || fs::file_size(tmp_png, ec) == 0) {
    throw std::runtime_error(
        fmt::format("figure {}: gnuplot wrote no image: {}", figure.name, messages));
  }
  fs::rename(tmp_png, png, ec);
  if (ec) {
    throw std::runtime_error(fmt::format("figure {}: cannot move the image to {}: {}", figure.name,
                                         png.string(), ec.message()));
  }
}

}  // namespace ppfxt::numeric
