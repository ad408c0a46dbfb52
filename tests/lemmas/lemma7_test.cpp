// Lemma 7 (18): the gap (as printed and cancellation-free) and the bound against the table;
// then the inequality at the table points, evenness in w, and the two forms agree.
#include "lemmas/lemma7.hpp"

#include <gtest/gtest.h>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// Cancellation-free gap and the bound in double: 2^-48 (16 ulp): a handful of products and
/// quotients, one sqrt, no cancellation (x and 1 + sqrt(1 - x) are sums of positives).
inline constexpr double kLemma7Rel = 0x1.0p-48;
/// The printed gap |w| - w^2 sqrt(...) cancels: its error is a few ulps of |w|, so it is
/// measured against |w| + delta + eps (the size of the terms), 2^-48.
inline constexpr double kLemma7PrintedRel = 0x1.0p-48;

TEST(Lemma7Table, GapAndBoundMatchTable) {
  for (const auto& r : table().at("lemma7")) {
    SCOPED_TRACE(r.at("params").dump());
    const double w = param<double>(r, "w"), d = param<double>(r, "delta"),
                 e = param<double>(r, "eps");
    const mp50 wm(w), dm(d), em(e);
    const mp50 terms = abs(wm) + dm + em;
    EXPECT_TRUE(near_rel(lemma7_gap(w, d, e), r["gap"], kLemma7Rel));
    EXPECT_TRUE(near_rel(lemma7_gap_as_printed(w, d, e), r["gap"], kLemma7PrintedRel, &terms));
    EXPECT_TRUE(near_rel(lemma7_bound(d, e), r["bound"], kLemma7Rel));
    EXPECT_TRUE(agrees_digits(lemma7_gap(wm, dm, em), r["gap"]));
    EXPECT_TRUE(
        agrees_digits(lemma7_gap_as_printed(wm, dm, em), r["gap"], test::kMp50AgreeDigits, &terms));
    EXPECT_TRUE(agrees_digits(lemma7_bound(dm, em), r["bound"]));
  }
}

TEST(Lemma7Properties, InequalityHoldsAtTablePointsAndGapIsEven) {
  for (const auto& r : table().at("lemma7")) {
    const mp50 gap = ref(r["gap"]);
    EXPECT_GE(gap, mp50(0));
    EXPECT_LT(gap, ref(r["bound"]));
    const double w = param<double>(r, "w"), d = param<double>(r, "delta"),
                 e = param<double>(r, "eps");
    EXPECT_EQ(lemma7_gap(w, d, e), lemma7_gap(-w, d, e));
  }
}

TEST(Lemma7Properties, StableFormEqualsPrintedFormInMp50) {
  for (const char* ws : {"0.001", "0.3", "1", "4", "100"}) {
    const mp50 w(ws), d("0.7"), e("1.9");
    EXPECT_LT(abs(lemma7_gap(w, d, e) - lemma7_gap_as_printed(w, d, e)), mp50("1e-45")) << ws;
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
