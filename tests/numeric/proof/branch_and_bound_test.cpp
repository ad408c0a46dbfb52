// Tests of numeric/proof/branch_and_bound: on a function with a known supremum the search
// certifies above it, refutes below it, and a budget too small to decide leaves boxes.
#include "numeric/proof/branch_and_bound.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace ppfxt::numeric {
namespace {

/// g(x) = x (1 - x) on [0, 1]: sup 1/4 at x = 1/2.
const BoxFunction kParabola = [](std::span<const Ball> x) { return x[0] * (1 - x[0]); };
const std::vector<Range> kUnit{{0.0, 1.0}};

TEST(BranchAndBound, MaximizeBelowOnAKnownFunction) {
  MaxSearchOptions opt;
  opt.threshold = 0.2500001;
  opt.sup_tolerance = 1e-9;
  const MaxSearchResult s = maximize_below(kParabola, kUnit, opt);
  EXPECT_EQ(s.outcome, SearchOutcome::certified);
  EXPECT_LE(s.sup_lower, 0.25);
  EXPECT_GE(s.sup_upper, 0.25);
  EXPECT_LT(s.sup_upper - s.sup_lower, 1e-8);
  opt.threshold = 0.2499;
  const MaxSearchResult r = maximize_below(kParabola, kUnit, opt);
  EXPECT_EQ(r.outcome, SearchOutcome::refuted);
  EXPECT_GE(r.sup_lower, 0.2499);
  ASSERT_EQ(r.argmax.size(), 1u);
  EXPECT_NEAR(r.argmax[0], 0.5, 0.01);
}

TEST(BranchAndBound, ATooSmallBudgetLeavesBoxesAndSaysWhy) {
  MaxSearchOptions opt;
  opt.threshold = 0.25 + 1e-12;  // true, but needs many bisections near x = 1/2
  opt.max_boxes = 5;
  const MaxSearchResult s = maximize_below(kParabola, kUnit, opt);
  EXPECT_EQ(s.outcome, SearchOutcome::undecided);
  EXPECT_EQ(s.stop_reason, "box budget");
  EXPECT_GT(s.left_boxes, 0u);
  ASSERT_EQ(s.left_hull.size(), 1u);
  EXPECT_LE(s.left_hull[0].first, 0.5);
  EXPECT_GE(s.left_hull[0].second, 0.5);
}

TEST(BranchAndBound, RejectsAnEmptyOrInvertedDomain) {
  const MaxSearchOptions opt;
  const std::vector<Range> inverted{{1.0, 0.0}}, empty;
  EXPECT_THROW(maximize_below(kParabola, inverted, opt), std::invalid_argument);
  EXPECT_THROW(maximize_below(kParabola, empty, opt), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
