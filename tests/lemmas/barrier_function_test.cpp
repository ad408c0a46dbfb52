// Barrier functions (29), (30) and ppc against the table (which evaluates (29)/(30) as printed
// on K - e1 with the real odd root sign(x)|x|^m); then (30) = e1 + (29)/2, the barrier limits
// at the funnel edges, and ppc's symmetry.
#include "lemmas/barrier_function.hpp"

#include <gtest/gtest.h>

#include "lemmas/rational.hpp"
#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance, relative to the size of the terms c1 s_l^-m + c2 s_u^-n (+|e1| for (30)):
/// 2^-46 (64 ulp). The distances s = e1 - K are exact or 1-ulp roundings of the inputs, and
/// pow(s, m) multiplies their relative error by m <= 7/3.
inline constexpr double kUbfRel = 0x1.0p-46;

template <class T>
UbfParams<T> row_params(const nlohmann::json& r) {
  return {param<T>(r, "c1"), param<T>(r, "c2"), param<T>(r, "m"), param<T>(r, "n")};
}

TEST(BarrierFunctionTable, AllVariantsMatchTable) {
  for (const auto& r : table().at("barrier_function")) {
    SCOPED_TRACE(r["params"].dump());
    const auto ud = row_params<double>(r);
    const auto um = row_params<mp50>(r);
    const double e1 = param<double>(r, "e1"), Kl = param<double>(r, "Kl"),
                 Ku = param<double>(r, "Ku");
    const mp50 e1m(e1), Klm(Kl), Kum(Ku);
    const mp50 terms = um.c1 / pow(e1m - Klm, um.m) + um.c2 / pow(Kum - e1m, um.n) + abs(e1m);
    const mp50 one(1);
    const mp50 log_scale = std::max(abs(test::ref(r["ppc"])), one);
    EXPECT_TRUE(near_rel(ubf(UbfVariant::ubf29, e1, Kl, Ku, ud), r["ubf29"], kUbfRel, &terms));
    EXPECT_TRUE(near_rel(ubf(UbfVariant::ubf30, e1, Kl, Ku, ud), r["ubf30"], kUbfRel, &terms));
    EXPECT_TRUE(near_rel(ubf(UbfVariant::ppc, e1, Kl, Ku, ud), r["ppc"], kUbfRel, &log_scale));
    EXPECT_TRUE(agrees_digits(ubf(UbfVariant::ubf29, e1m, Klm, Kum, um), r["ubf29"],
                              test::kMp50AgreeDigits, &terms));
    EXPECT_TRUE(agrees_digits(ubf(UbfVariant::ubf30, e1m, Klm, Kum, um), r["ubf30"],
                              test::kMp50AgreeDigits, &terms));
    EXPECT_TRUE(agrees_digits(ubf(UbfVariant::ppc, e1m, Klm, Kum, um), r["ppc"],
                              test::kMp50AgreeDigits, &log_scale));
  }
}

TEST(BarrierFunctionProperties, Ubf30IsE1PlusHalfOf29) {
  const UbfParams<mp50> u{mp50(1), mp50(2), mp50(1) / 7, mp50(3) / 5};
  for (const char* es : {"-0.05", "0", "0.07"}) {
    const mp50 e1(es), Kl("-0.1"), Ku("0.1");
    const mp50 d =
        ubf(UbfVariant::ubf30, e1, Kl, Ku, u) - (e1 + ubf(UbfVariant::ubf29, e1, Kl, Ku, u) / 2);
    EXPECT_LT(abs(d), mp50("1e-45"));
  }
}

TEST(BarrierFunctionProperties, DivergesAtTheFunnelEdges) {
  const UbfParams<double> u{1, 1, 1.0 / 7, 1.0 / 7};
  for (UbfVariant v : {UbfVariant::ubf29, UbfVariant::ubf30, UbfVariant::ppc}) {
    EXPECT_LT(ubf(v, -0.1 + 1e-12, -0.1, 0.1, u), ubf(v, -0.1 + 1e-6, -0.1, 0.1, u));
    EXPECT_LT(ubf(v, -0.1 + 1e-12, -0.1, 0.1, u), -2.0) << ubf_name(v);
    EXPECT_GT(ubf(v, 0.1 - 1e-12, -0.1, 0.1, u), 2.0) << ubf_name(v);
  }
  // ppc vanishes in the middle of the funnel and is odd about it.
  EXPECT_EQ(ubf(UbfVariant::ppc, 0.0, -0.1, 0.1, u), 0.0);
  EXPECT_DOUBLE_EQ(ubf(UbfVariant::ppc, 0.03, -0.1, 0.1, u),
                   -ubf(UbfVariant::ppc, -0.03, -0.1, 0.1, u));
}

}  // namespace
}  // namespace ppfxt::lemmas
