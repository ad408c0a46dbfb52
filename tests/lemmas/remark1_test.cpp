// Remark 1 (8): T2 against the table; T1 < T2 at the table points; scaling of T1/T2.
#include "lemmas/remark1.hpp"

#include <gtest/gtest.h>

#include "lemmas/lemma1.hpp"
#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// T2 is two divisions and a sum of positive terms: 8 ulp (2^-49) covers the rounding of the
/// products, quotients and the sum (each <= 0.5 ulp; the inputs are exact).
inline constexpr double kT2Rel = 0x1.0p-49;

TEST(Remark1Table, T2MatchesTable) {
  for (const auto& r : table().at("lemma1")) {
    SCOPED_TRACE(r.at("params").dump());
    EXPECT_TRUE(near_rel(settling_time_classical(settling_row<double>(r)), r["T2"], kT2Rel));
    EXPECT_TRUE(agrees_digits(settling_time_classical(settling_row<mp50>(r)), r["T2"]));
  }
}

TEST(Remark1Properties, T1BelowT2AtTablePoints) {
  for (const auto& r : table().at("lemma1")) {
    EXPECT_LT(test::ref(r["T1"]), test::ref(r["T2"])) << r.at("params").dump();
  }
}

TEST(Remark1Properties, RatioDependsOnMuOnlyThroughMu1OverMu2) {
  // T1 and T2 are both homogeneous of degree -1 in (mu1, mu2): T(k mu1, k mu2) = T(mu1, mu2)/k,
  // so T1/T2 depends on mu1, mu2 only through mu1/mu2 (the reduction the certificate uses).
  const SettlingParams<mp50> s{mp50(3) / 5, mp50(5) / 3, mp50(2), mp50(3), mp50(0), mp50(1) / 3};
  for (int e = -6; e <= 6; e += 3) {
    const mp50 k = pow(mp50(10), e) * mp50(7) / 3;
    SettlingParams<mp50> t = s;
    t.mu1 *= k;
    t.mu2 *= k;
    const mp50 r1 = settling_time_lemma1(s) / settling_time_classical(s);
    const mp50 r2 = settling_time_lemma1(t) / settling_time_classical(t);
    EXPECT_LT(static_cast<double>(abs(r1 - r2) / r1), 1e-45) << "k=" << k;
    EXPECT_LT(static_cast<double>(abs(settling_time_lemma1(t) * k / settling_time_lemma1(s) - 1)),
              1e-45);
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
