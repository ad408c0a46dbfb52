// Lemma 8 (19)-(20): both gaps (printed and cancellation-free) against the table; the sup of
// (19) for dv = 1 (tabulated with its argmax) lies between 0.2575 and 0.2576; the gap of (20)
// approaches (2/pi) dv from below as v -> inf; both scale linearly in dv.
#include "lemmas/lemma8.hpp"

#include <gtest/gtest.h>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// Cancellation-free gaps in double: 2^-48 (16 ulp): products, one quotient, sqrt or atan, no
/// cancellation.
inline constexpr double kLemma8Rel = 0x1.0p-48;
/// The printed gaps |v| - ... cancel: error a few ulps of |v|, measured against |v| + dv, 2^-48.
inline constexpr double kLemma8PrintedRel = 0x1.0p-48;

TEST(Lemma8Table, GapsMatchTable) {
  for (const auto& r : table().at("lemma8")) {
    SCOPED_TRACE(r.at("params").dump());
    const double v = param<double>(r, "v"), dv = param<double>(r, "dv");
    const mp50 vm(v), dm(dv);
    const mp50 terms = abs(vm) + dm;
    EXPECT_TRUE(
        near_rel(lemma8_sqrt_gap(v, dv), r["sqrt_gap"], kLemma8Rel, v == 0 ? &terms : nullptr));
    EXPECT_TRUE(
        near_rel(lemma8_atan_gap(v, dv), r["atan_gap"], kLemma8Rel, v == 0 ? &terms : nullptr));
    EXPECT_TRUE(
        near_rel(lemma8_sqrt_gap_as_printed(v, dv), r["sqrt_gap"], kLemma8PrintedRel, &terms));
    EXPECT_TRUE(
        near_rel(lemma8_atan_gap_as_printed(v, dv), r["atan_gap"], kLemma8PrintedRel, &terms));
    EXPECT_TRUE(agrees_digits(lemma8_sqrt_gap(vm, dm), r["sqrt_gap"], test::kMp50AgreeDigits,
                              v == 0 ? &terms : nullptr));
    EXPECT_TRUE(agrees_digits(lemma8_atan_gap(vm, dm), r["atan_gap"], test::kMp50AgreeDigits,
                              v == 0 ? &terms : nullptr));
    EXPECT_TRUE(agrees_digits(lemma8_sqrt_gap_as_printed(vm, dm), r["sqrt_gap"],
                              test::kMp50AgreeDigits, &terms));
    EXPECT_TRUE(agrees_digits(lemma8_atan_gap_as_printed(vm, dm), r["atan_gap"],
                              test::kMp50AgreeDigits, &terms));
  }
}

TEST(Lemma8Properties, SupremumOf19IsBetween0p2575And0p2576) {
  const auto& s = table().at("lemma8_sup");
  const mp50 vstar = ref(s["argmax"]);
  EXPECT_TRUE(agrees_digits(lemma8_sqrt_gap(vstar, mp50(1)), s["sup"]));
  // A maximum: the gap is smaller a little to either side.
  const mp50 h("1e-10");
  EXPECT_LT(lemma8_sqrt_gap(vstar - h, mp50(1)), ref(s["sup"]));
  EXPECT_LT(lemma8_sqrt_gap(vstar + h, mp50(1)), ref(s["sup"]));
  EXPECT_LT(ref(s["sup"]), lemma8_sqrt_bound(mp50(1)));       // 0.2576 holds
  EXPECT_GT(ref(s["sup"]), mp50(2575) / 10000);               // 0.2575 would not
  EXPECT_EQ(lemma8_sqrt_bound(mp50(1)) * 10000, mp50(2576));  // the printed constant, exact
}

TEST(Lemma8Properties, AtanGapApproachesTwoOverPiFromBelow) {
  const mp50 bound = lemma8_atan_bound(mp50(1));
  mp50 prev(0);
  for (const char* vs : {"1", "10", "1e3", "1e6", "1e12"}) {
    const mp50 g = lemma8_atan_gap(mp50(vs), mp50(1));
    EXPECT_GT(g, prev) << vs;  // increasing
    EXPECT_LT(g, bound) << vs;
    prev = g;
  }
  // (2/pi) v atan(1/v) = (2/pi)(1 - 1/(3 v^2) + ...): at v = 1e12 within 1e-24 of 2/pi.
  EXPECT_LT(bound - prev, mp50("1e-24"));
}

TEST(Lemma8Properties, GapsScaleLinearlyInDv) {
  for (const char* vs : {"0.3", "1", "7"}) {
    const mp50 v(vs), k("37.5");
    EXPECT_LT(abs(lemma8_sqrt_gap(v * k, k) - k * lemma8_sqrt_gap(v, mp50(1))), mp50("1e-45"));
    EXPECT_LT(abs(lemma8_atan_gap(v * k, k) - k * lemma8_atan_gap(v, mp50(1))), mp50("1e-45"));
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
