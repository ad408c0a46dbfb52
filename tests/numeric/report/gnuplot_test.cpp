// Tests of numeric/report/gnuplot.cpp: a figure is rendered into a real PNG; malformed figures and
// a failing gnuplot are reported with the figure's name, and leave no file behind.
#include "numeric/report/gnuplot.hpp"

#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include "tests/temp_dir.hpp"

namespace ppfxt::numeric {
namespace {

namespace fs = std::filesystem;

using ppfxt::test::TempDir;

/// The eight bytes every PNG file starts with (PNG specification, section 5.2).
constexpr std::array<unsigned char, 8> kPngSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

bool has_png_signature(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::array<unsigned char, 8> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  return in.gcount() == 8 && head == kPngSignature;
}

Figure sample_figure() {
  Figure f;
  f.name = "test_figure";
  f.title = "y = x^2 and y = x^3 (it's a test)";
  f.x = {"x", true, std::nullopt, std::nullopt};
  f.y = {"y", true, std::nullopt, std::nullopt};
  PlotSeries sq{"x^2", {}, {}, PlotStyle::lines, 2.0};
  PlotSeries cube{"x^3", {}, {}, PlotStyle::dashed_lines, 2.0};
  PlotBand band{"between", {}, {}, {}, 0.25, true};
  for (int i = 1; i <= 50; ++i) {
    const double x = 0.1 * i;
    sq.x.push_back(x);
    sq.y.push_back(x * x);
    cube.x.push_back(x);
    // a non-finite value breaks the line instead of failing
    cube.y.push_back(i == 25 ? std::nan("") : x * x * x);
    band.x.push_back(x);
    band.lower.push_back(std::min(x * x, x * x * x));
    band.upper.push_back(std::max(x * x, x * x * x));
  }
  f.series = {sq, cube};
  f.bands = {band};
  return f;
}

TEST(Gnuplot, RendersAPngWithItsSignature) {
  if (!gnuplot_available()) GTEST_SKIP() << "ppfxt was configured without gnuplot";
  TempDir dir;
  const fs::path png = dir.path / "figure.png";
  render_png(sample_figure(), png);
  ASSERT_TRUE(fs::exists(png));
  EXPECT_TRUE(has_png_signature(png));
  // Only the PNG is left: the data, script and log files are temporary.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(Gnuplot, MismatchedColumnsAreRejectedWithTheFigureName) {
  TempDir dir;
  Figure f = sample_figure();
  f.series[0].y.pop_back();
  try {
    render_png(f, dir.path / "bad.png");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("test_figure"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path / "bad.png"));
}

TEST(Gnuplot, GnuplotErrorNamesTheFigureAndLeavesNothing) {
  if (!gnuplot_available()) GTEST_SKIP() << "ppfxt was configured without gnuplot";
  TempDir dir;
  Figure f = sample_figure();
  f.key_position = "no such key position";  // gnuplot rejects this `set key` line
  try {
    render_png(f, dir.path / "broken.png");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("figure test_figure"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(Gnuplot, NothingDrawableIsAnError) {
  if (!gnuplot_available()) GTEST_SKIP() << "ppfxt was configured without gnuplot";
  TempDir dir;
  Figure f;
  f.name = "empty_log";
  f.y.log_scale = true;
  f.series = {PlotSeries{"negative", {1, 2}, {-1, -2}, PlotStyle::lines, 1}};
  EXPECT_THROW(render_png(f, dir.path / "e.png"), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir.path));
}

}  // namespace
}  // namespace ppfxt::numeric
