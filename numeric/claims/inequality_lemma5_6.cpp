// The claims of Lemma 5 ((16)) and Lemma 6 ((17)), Section II.C: see
// numeric/claims/inequality_lemma5_6.hpp.
#include "numeric/claims/inequality_lemma5_6.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "numeric/claims/inequality_campaign.hpp"
#include "numeric/engine/campaign.hpp"

#include "lemmas/lemma5.hpp"
#include "lemmas/lemma6.hpp"

namespace ppfxt::numeric::inequalities {

namespace {

std::string test_name(const char* name) {
  return std::string("tests/numeric/claims/inequality_lemma5_6_test.cpp:") + name;
}

// ---- Lemma 5 -----------------------------------------------------------------------------------
constexpr double kGammaMin = 1e-6, kGammaMax = 1e3;  ///< exponent range sampled (brief)
constexpr double kPsiMin = 1e-300, kPsiMax = 1e300;  ///< |psi| range: the whole double range
constexpr double kNearEqualMin = 1e-15, kNearEqualMax = 1e-1;  ///< relative offset of near ties

// ---- Lemma 6 -----------------------------------------------------------------------------------
constexpr double kChiBaseMin = 1e-100, kChiBaseMax = 1e100;  ///< common scale of a sample's chi
constexpr double kChiSpread = 1e30;  ///< entries within 1e-30 .. 1e30 of the scale (60 decades)
constexpr double kSmallHMin = 1e-15, kSmallHMax = 1e-1;  ///< the h -> 0 draws

}  // namespace

// ================================ Lemma 5 (16) ===================================================
Campaign run_lemma5_young(const RunContext& ctx, const YoungOptions& opt) {
  const Campaign proto = make_campaign({{"young", Strictness::non_strict}});
  const std::uint64_t n = ctx.samples_or(kYoungDefaultSamples);
  return run_campaign(
      ctx, n, [&] { return proto; },
      [&](std::uint64_t i, SampleStream& rng, Campaign& c) {
        const double g1 = rng.log_uniform(kGammaMin, kGammaMax);
        const double g2 = rng.chance(0.1) ? g1 : rng.log_uniform(kGammaMin, kGammaMax);
        const double psi1 =
            rng.chance(0.05) ? 0.0 : random_sign(rng) * rng.log_uniform(kPsiMin, kPsiMax);
        double psi2;
        const double pattern = rng.uniform01();
        if (pattern < 0.1) {  // equal magnitudes: the equality case
          psi2 = random_sign(rng) * psi1;
        } else if (pattern < 0.2) {  // near ties, where the gap is second order in the offset
          psi2 = psi1 * (1 + random_sign(rng) * rng.log_uniform(kNearEqualMin, kNearEqualMax));
        } else if (pattern < 0.45) {
          psi2 = 0;
        } else {
          psi2 = random_sign(rng) * rng.log_uniform(kPsiMin, kPsiMax);
        }
        auto margin = [&](auto tag) {
          using T = decltype(tag);
          const T G1(g1), G2(g2), P1(psi1), P2(psi2);
          if (!opt.swap_weights) return lemmas::lemma5_relative_gap(P1, P2, G1, G2);
          const T G = G1 + G2;
          return lemmas::lemma5_relative_gap_weighted(P1, P2, G1, G2, G2 / G, G1 / G);
        };
        auto point = [&] {
          return nlohmann::json{
              {"index", i}, {"psi1", psi1}, {"psi2", psi2}, {"gamma1", g1}, {"gamma2", g2}};
        };
        // The relative gap cancels in its numerator: ~ w1 w2 D^2 / 2 against terms ~ w2 |D|, with
        // D = g ln|psi2/psi1|, |D| >= 2e-22 for distinct doubles psi and g >= 2e-6, and
        // min(w1, w2) >= 1e-9 for gamma in [1e-6, 1e3]: at most ~31 digits are lost (and ~19
        // more of D's own digits from ln|psi2| - ln|psi1|, which only enter relatively), so 50
        // digits keep >= 19 and decide the sign however small the gap (D = 0: an exact 0).
        record(c.sides[0], i, 1.0, margin, point, Rounding::cancellation_free);
      });
}

ClaimResult check_lemma5_young(const RunContext& ctx, const YoungOptions& opt) {
  ClaimResult r = summarise(run_lemma5_young(ctx, opt));
  const auto& t = r.worst["young"];
  r.evidence = fmt::format(
      "{} samples, gamma in [1e-6, 1e3], |psi| in [1e-300, 1e300] (log space), 10% equal "
      "magnitudes, 10% near ties; smallest relative gap 1 - lhs/rhs = {:.3g}; {} rechecked at 50 "
      "digits",
      r.samples, t.value("relative_margin", 0.0), r.rechecks);
  if (r.verdict == Verdict::fails) r.evidence += "; counterexample confirmed at 50 digits";
  return r;
}

// ================================ Lemma 6 (17) ===================================================
Campaign run_lemma6_power_sum(const RunContext& ctx, bool upper, const PowerSumOptions& opt) {
  if (!(opt.h_max > 0 && opt.h_max <= 4)) {
    throw std::invalid_argument("PowerSumOptions::h_max must lie in (0, 4]");
  }
  const Campaign proto = make_campaign({{upper ? "upper" : "lower", Strictness::non_strict}});
  const std::uint64_t n = ctx.samples_or(kPowerSumDefaultSamples);
  return run_campaign(
      ctx, n, [&] { return proto; },
      [&](std::uint64_t i, SampleStream& rng, Campaign& c) {
        const int s = static_cast<int>(rng.chance(0.25) ? rng.integer(1, 3)
                                                        : rng.integer(1, kPowerSumMaxEntries));
        double h;
        const double hp = rng.uniform01();
        if (hp < 0.05) {
          h = 1;  // equality case of both sides
        } else if (hp < 0.15) {
          h = rng.log_uniform(kSmallHMin, kSmallHMax);  // h -> 0
        } else {
          h = rng.edge_biased(0, 1);
        }
        h *= opt.h_max;
        std::array<double, kPowerSumMaxEntries> chi{};
        const double base = rng.log_uniform(kChiBaseMin, kChiBaseMax);
        const double pattern = rng.uniform01();
        if (pattern < 0.1) {  // all magnitudes equal: equality case of the right side
          for (int k = 0; k < s; ++k) chi[k] = random_sign(rng) * base;
        } else if (pattern < 0.2) {  // one entry non-zero: equality case of the left side
          chi[rng.integer(0, s - 1)] = random_sign(rng) * base;
        } else {
          for (int k = 0; k < s; ++k) {
            chi[k] = rng.chance(0.15)
                         ? 0.0
                         : random_sign(rng) * base * rng.log_uniform(1 / kChiSpread, kChiSpread);
          }
        }
        auto point = [&] {
          return nlohmann::json{{"index", i},
                                {"s", s},
                                {"h", h},
                                {"chi", std::vector<double>(chi.begin(), chi.begin() + s)}};
        };
        // The equality cases of (17), exact on the drawn doubles: h = 1 (both sides), at most one
        // nonzero entry (left = middle), all magnitudes equal (middle = right).
        int nonzero = 0;
        bool equal_magnitudes = true;
        for (int k = 0; k < s; ++k) {
          nonzero += chi[k] != 0;
          equal_magnitudes = equal_magnitudes && std::abs(chi[k]) == std::abs(chi[0]);
        }
        if (opt.h_max == 1 && (h == 1 || (upper ? equal_magnitudes : nonzero <= 1))) {
          ++c.sides[0].equalities;
          return;
        }
        if (upper) {
          auto margin = [&](auto tag) {
            using T = decltype(tag);
            std::array<T, kPowerSumMaxEntries> x;
            for (int k = 0; k < s; ++k) x[k] = T(chi[k]);
            const std::span<const T> sp(x.data(), s);
            if (h == 1) {  // h_max != 1 (the test hook): the equality cases are not skipped
              const T right = lemmas::lemma6_right(sp, T(h));
              return right == 0 ? T(0) : T(1 - lemmas::lemma6_middle(sp, T(h)) / right);
            }
            return lemmas::lemma6_upper_relative_gap(sp, T(h));
          };
          record(c.sides[0], i, 1.0, margin, point, Rounding::cancels);
        } else {
          auto margin = [&](auto tag) {
            using T = decltype(tag);
            std::array<T, kPowerSumMaxEntries> x;
            for (int k = 0; k < s; ++k) x[k] = T(chi[k]);
            const std::span<const T> sp(x.data(), s);
            return T(lemmas::lemma6_middle(sp, T(h)) - lemmas::lemma6_left(sp, T(h)));
          };
          const std::span<const double> sp(chi.data(), s);
          record(c.sides[0], i, lemmas::lemma6_middle(sp, h), margin, point, Rounding::cancels);
        }
      });
}

namespace {
ClaimResult check_lemma6(const RunContext& ctx, bool upper, const PowerSumOptions& opt) {
  ClaimResult r = summarise(run_lemma6_power_sum(ctx, upper, opt));
  const auto& t = r.worst[upper ? "upper" : "lower"];
  r.evidence = fmt::format(
      "{} samples, s in 1..64, h in (0, {}] (5% h = {}, 10% h in [1e-15, 0.1]), entries over 60 "
      "decades, zeros and ties; smallest relative margin {:.3g}; {} rechecked at 50 digits; {} "
      "points drawn in an equality case of this side ({}), equal by the lemma, not sampled",
      r.samples, opt.h_max, opt.h_max, t.value("relative_margin", 0.0), r.rechecks,
      t.value("equality_cases_not_sampled", std::uint64_t{0}),
      upper ? "h = 1 or equal magnitudes" : "h = 1 or at most one nonzero entry");
  if (r.verdict == Verdict::fails) r.evidence += "; counterexample confirmed at 50 digits";
  return r;
}
}  // namespace

ClaimResult check_lemma6_lower(const RunContext& ctx, const PowerSumOptions& opt) {
  return check_lemma6(ctx, false, opt);
}
ClaimResult check_lemma6_upper(const RunContext& ctx, const PowerSumOptions& opt) {
  return check_lemma6(ctx, true, opt);
}

void register_lemma5_6_claims(Registry& reg) {
  reg.add({"lemma5.young", "Lemma 5, (16)",
           "|psi1|^g1 |psi2|^g2 <= g1/(g1+g2) |psi1|^(g1+g2) + g2/(g1+g2) |psi2|^(g1+g2) for all "
           "psi1, psi2 in R, g1, g2 > 0",
           test_name("Lemma5Young.SwappedWeightsAreCaught"),
           [](const RunContext& c) { return check_lemma5_young(c); }});
  reg.add({"lemma6.power_sum_lower", "Lemma 6, (17)",
           "(sum_k |chi_k|)^h <= sum_k |chi_k|^h for chi_k in R, k = 1..s, 0 < h <= 1",
           test_name("Lemma6PowerSum.HAboveOneIsCaught"),
           [](const RunContext& c) { return check_lemma6_lower(c); }});
  reg.add({"lemma6.power_sum_upper", "Lemma 6, (17)",
           "sum_k |chi_k|^h <= s^(1-h) (sum_k |chi_k|)^h for chi_k in R, k = 1..s, 0 < h <= 1",
           test_name("Lemma6PowerSum.HAboveOneIsCaught"),
           [](const RunContext& c) { return check_lemma6_upper(c); }});
}

}  // namespace ppfxt::numeric::inequalities
