// Performance functions (21)-(28) against the table at t in [0, 2 Ts], all variants and sides,
// (28) as printed and corrected; then the start values e1(0) - Delta and e1(0) + Delta_bar, the
// end values -e_inf and ebar_inf, and the misprint of (28): as printed it does not start at
// e1(0) + Delta_bar when b_u != b_l.
#include "lemmas/performance_function.hpp"

#include <gtest/gtest.h>

#include <array>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance of K(t), relative to the size of its terms |A| + |K_inf| (K = A g(t) + K_inf
/// cancels where A g(t) ~ -K_inf): 2^-46 (64 ulp). Near Ts the argument a t/(Ts - t) is ~1e3
/// (t = 0.999 Ts); its 1-ulp rounding is 1e3 ulp in exp(-arg), but A g(t) is then 1e-400 of the
/// terms.
inline constexpr double kPfRel = 0x1.0p-46;

constexpr std::array<PfVariant, 4> kVariants{PfVariant::exp, PfVariant::sech, PfVariant::csch,
                                             PfVariant::coth};

template <class T>
PfParams<T> row_params(const nlohmann::json& r) {
  return {param<T>(r, "e0"),     param<T>(r, "delta_l"), param<T>(r, "delta_u"),
          param<T>(r, "einf_l"), param<T>(r, "einf_u"),  param<T>(r, "Ts"),
          param<T>(r, "a_l"),    param<T>(r, "b_l"),     param<T>(r, "a_u"),
          param<T>(r, "b_u")};
}

TEST(PerformanceFunctionTable, AllVariantsMatchTable) {
  int checked = 0;
  for (const auto& r : table().at("performance_function")) {
    const auto pd = row_params<double>(r);
    const auto pm = row_params<mp50>(r);
    for (const auto& row : r["values"]) {
      const double t = std::stod(row["t"].get<std::string>());
      for (PfVariant v : kVariants) {
        for (PfSide side : {PfSide::lower, PfSide::upper}) {
          const std::string key =
              std::string(pf_name(v)) + (side == PfSide::lower ? "_lower" : "_upper");
          SCOPED_TRACE(key + " t=" + row["t"].get<std::string>() + " " + r["params"].dump());
          const mp50 A = side == PfSide::lower ? pm.e0 - pm.delta_l + pm.einf_l
                                               : pm.e0 + pm.delta_u - pm.einf_u;
          const mp50 terms = abs(A) + (side == PfSide::lower ? pm.einf_l : pm.einf_u);
          EXPECT_TRUE(near_rel(pf(v, side, t, pd), row[key], kPfRel, &terms));
          EXPECT_TRUE(
              agrees_digits(pf(v, side, mp50(t), pm), row[key], test::kMp50AgreeDigits, &terms));
          ++checked;
        }
      }
      const mp50 terms = abs(pm.e0 + pm.delta_u - pm.einf_u) + pm.einf_u;
      EXPECT_TRUE(near_rel(pf(PfVariant::coth, PfSide::upper, t, pd, true),
                           row["coth_upper_as_printed"], kPfRel, &terms));
      EXPECT_TRUE(agrees_digits(pf(PfVariant::coth, PfSide::upper, mp50(t), pm, true),
                                row["coth_upper_as_printed"], test::kMp50AgreeDigits, &terms));
    }
  }
  EXPECT_EQ(checked, 3 * 7 * 8);
}

TEST(PerformanceFunctionProperties, StartAndEndValues) {
  for (const auto& r : table().at("performance_function")) {
    const auto p = row_params<mp50>(r);
    for (PfVariant v : kVariants) {
      const mp50 kl0 = pf(v, PfSide::lower, mp50(0), p), ku0 = pf(v, PfSide::upper, mp50(0), p);
      EXPECT_LT(abs(kl0 - (p.e0 - p.delta_l)), mp50("1e-45")) << pf_name(v);
      EXPECT_LT(abs(ku0 - (p.e0 + p.delta_u)), mp50("1e-45")) << pf_name(v);
      EXPECT_EQ(pf(v, PfSide::lower, p.Ts, p), -p.einf_l);
      EXPECT_EQ(pf(v, PfSide::upper, 3 * p.Ts, p), p.einf_u);
      // Approach to the end value: at t = Ts (1 - 1e-6) within 1e-6 of the terms.
      const mp50 t = p.Ts * (1 - mp50("1e-6"));
      EXPECT_LT(abs(pf(v, PfSide::lower, t, p) + p.einf_l), mp50("1e-6")) << pf_name(v);
    }
  }
}

TEST(PerformanceFunctionProperties, FiniteInDoubleAsTApproachesTs) {
  // a t/(Ts - t) passes 710 (cosh overflows in double) as t -> Ts: every variant stays finite
  // and tends to its end value.
  const auto p = row_params<double>(table().at("performance_function")[0]);
  for (PfVariant v : kVariants) {
    for (double frac : {1 - 1e-3, 1 - 1e-6, 1 - 1e-12, std::nextafter(1.0, 0.0)}) {
      const double t = p.Ts * frac;
      const double kl = pf(v, PfSide::lower, t, p), ku = pf(v, PfSide::upper, t, p);
      ASSERT_TRUE(std::isfinite(kl) && std::isfinite(ku)) << pf_name(v) << " t/Ts=" << frac;
      EXPECT_NEAR(kl, -p.einf_l, 1e-3) << pf_name(v);
      EXPECT_NEAR(ku, p.einf_u, 1e-3) << pf_name(v);
    }
  }
}

TEST(PerformanceFunctionProperties, Eq28AsPrintedMissesItsStartWhenBuDiffersFromBl) {
  auto p = row_params<mp50>(table().at("performance_function")[0]);
  ASSERT_NE(p.b_u, p.b_l);
  const mp50 start = p.e0 + p.delta_u;
  const mp50 printed = pf(PfVariant::coth, PfSide::upper, mp50(0), p, true);
  const mp50 corrected = pf(PfVariant::coth, PfSide::upper, mp50(0), p);
  EXPECT_LT(abs(corrected - start), mp50("1e-45"));
  EXPECT_GT(abs(printed - start), mp50("1e-3")) << "printed (28) starts at " << printed;
  // With b_u = b_l (and a_u = a_l) the printed and corrected forms coincide.
  p.b_u = p.b_l;
  p.a_u = p.a_l;
  EXPECT_EQ(pf(PfVariant::coth, PfSide::upper, mp50("0.3"), p, true),
            pf(PfVariant::coth, PfSide::upper, mp50("0.3"), p));
}

TEST(PerformanceFunctionProperties, ValidateNamesTheParameter) {
  PfParams<double> ok{-0.2, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 0.5, 1, 0.5};
  EXPECT_NO_THROW(validate_pf(ok, PfVariant::coth));
  auto msg = [&](auto change, PfVariant v) {
    PfParams<double> p = ok;
    change(p);
    try {
      validate_pf(p, v);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(msg([](auto& p) { p.Ts = 0; }, PfVariant::exp), "Ts must be > 0 per (21)");
  EXPECT_EQ(msg([](auto& p) { p.delta_u = -1; }, PfVariant::exp),
            "delta_u (Delta_bar) must be > 0 per (22)");
  EXPECT_EQ(msg([](auto& p) { p.einf_l = 0; }, PfVariant::sech),
            "einf_l (e_inf) must be > 0 per (21)");
  EXPECT_EQ(msg([](auto& p) { p.b_u = 0; }, PfVariant::csch), "b_u must be > 0 per (23)-(28)");
  EXPECT_EQ(msg([](auto& p) { p.b_u = 0; }, PfVariant::exp), "no throw");  // exp ignores a, b
}

}  // namespace
}  // namespace ppfxt::lemmas
