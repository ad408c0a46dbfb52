// Tests of app/progress.cpp: the bar line shows the claim, a bar proportional to the samples
// done, the counts and the rate.
#include "app/progress.hpp"

#include <gtest/gtest.h>

namespace ppfxt::app {
namespace {

TEST(TerminalProgress, BarLineShowsCountsAndRate) {
  const std::string half = TerminalProgress::bar_line("remark1.t1_lt_t2", 500, 1000, 2.0);
  EXPECT_NE(half.find("remark1.t1_lt_t2"), std::string::npos);
  EXPECT_NE(half.find("[############------------]"), std::string::npos) << half;
  EXPECT_NE(half.find("500/1000"), std::string::npos) << half;
  EXPECT_NE(half.find("2.5e+02/s"), std::string::npos) << half;
  const std::string done = TerminalProgress::bar_line("x", 1000, 1000, 0.0);
  EXPECT_NE(done.find(std::string(TerminalProgress::kBarWidth, '#')), std::string::npos);
  // More done than announced (a claim that over-reports) does not overflow the bar.
  const std::string over = TerminalProgress::bar_line("x", 2000, 1000, 1.0);
  EXPECT_NE(over.find(std::string(TerminalProgress::kBarWidth, '#') + "]"), std::string::npos);
}

TEST(TerminalProgress, SimulationLineShowsSimulatedTimeAndTimeLeft) {
  // A quarter of 3 runs x 20 s simulated after 3 s: 9 s left at that rate.
  const std::string line = TerminalProgress::simulation_line("sim2", 15.0, 60.0, 3.0);
  EXPECT_NE(line.find("sim2"), std::string::npos) << line;
  EXPECT_NE(line.find("[######------------------]"), std::string::npos) << line;
  EXPECT_NE(line.find("15.0/60.0 s simulated"), std::string::npos) << line;
  EXPECT_NE(line.find("elapsed 3 s, ~9 s left"), std::string::npos) << line;
  // Nothing simulated yet: no estimate.
  EXPECT_NE(TerminalProgress::simulation_line("s", 0, 60, 1).find("? left"), std::string::npos);
}

}  // namespace
}  // namespace ppfxt::app
