// Lemma 5 (16): both sides against the table; the inequality and its equality case.
#include "lemmas/lemma5.hpp"

#include <gtest/gtest.h>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance of (16): 2^-46 (64 ulp). pow(|psi|, g) has relative error ~ eps (1 + g ln|psi|)
/// from the rounding of g ln|psi| (up to 20 * ln 1.5 and 2 * ln 1e8 = 37 in the table).
inline constexpr double kLemma5Rel = 0x1.0p-46;

TEST(Lemma5Table, BothSidesMatchTable) {
  for (const auto& r : table().at("lemma5")) {
    SCOPED_TRACE(r.at("params").dump());
    auto d = [&](const char* k) { return param<double>(r, k); };
    auto m = [&](const char* k) { return param<mp50>(r, k); };
    EXPECT_TRUE(near_rel(lemma5_lhs(d("psi1"), d("psi2"), d("g1"), d("g2")), r["lhs"], kLemma5Rel));
    EXPECT_TRUE(near_rel(lemma5_rhs(d("psi1"), d("psi2"), d("g1"), d("g2")), r["rhs"], kLemma5Rel));
    EXPECT_TRUE(agrees_digits(lemma5_lhs(m("psi1"), m("psi2"), m("g1"), m("g2")), r["lhs"]));
    EXPECT_TRUE(agrees_digits(lemma5_rhs(m("psi1"), m("psi2"), m("g1"), m("g2")), r["rhs"]));
  }
}

TEST(Lemma5Properties, HoldsAndIsTightOnlyAtEqualMagnitudes) {
  for (const auto& r : table().at("lemma5")) {
    const mp50 lhs = ref(r["lhs"]), rhs = ref(r["rhs"]);
    EXPECT_LE(lhs, rhs * (1 + mp50("1e-50")));
    const bool equal_mag = abs(param<mp50>(r, "psi1")) == abs(param<mp50>(r, "psi2"));
    EXPECT_EQ(equal_mag, abs(rhs - lhs) <= mp50("1e-45") * rhs) << r.at("params").dump();
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
