// Tests of numeric/claims/inequalities (Lemmas 5-8, (16)-(20)) and of the stable forms added to
// lemmas/lemma5.hpp, lemma6.hpp and lemma8.hpp for them.
// Known values first: tests/numeric/claims/data/inequalities_mp60.txt, made by
// tools/tabulate_inequalities.py (mpmath, 60 digits, an independent method: Newton on the
// derivative). Then every checker on a deliberately wrong statement, which must be caught with a
// 50-digit-rechecked witness, and shard campaigns that merge to the single-run campaign.
#include "numeric/claims/inequalities.hpp"

#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lemmas/lemma5.hpp"
#include "lemmas/lemma6.hpp"
#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "numeric/claims/all_claims.hpp"

namespace {

using ppfxt::mp50;
using namespace ppfxt::numeric;
using namespace ppfxt::numeric::inequalities;
namespace lm = ppfxt::lemmas;
using mp200 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<200>>;

/// Agreement of two 50-digit computations of the same constant by different methods: Brent's
/// maximum value is good to ~48 digits (quadratic in the argmax error), its argmax to ~24.
constexpr double kSupTol = 1e-40;
constexpr double kArgmaxTol = 1e-18;
/// Test campaigns: enough samples to hit the failing regions (>= 1% of the draws), small enough
/// to keep the suite fast.
constexpr std::uint64_t kTestSamples = 20000;
/// Lemma 6 evaluates up to 64 powers per point (and rechecks them at 50 digits): fewer points.
constexpr std::uint64_t kPowerSumTestSamples = 4000;

std::map<std::string, mp50> load_table() {
  std::ifstream in(std::string(PPFXT_SOURCE_DIR) + "/tests/numeric/data/inequalities_mp60.txt");
  std::map<std::string, mp50> t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key, value;
    ls >> key >> value;
    t[key] = mp50(value);
  }
  return t;
}

const std::map<std::string, mp50>& table() {
  static const auto t = load_table();
  return t;
}

mp50 rel_err(const mp50& a, const mp50& b) { return abs(a - b) / abs(b); }

RunContext test_ctx(std::uint64_t samples = kTestSamples) {
  RunContext c;
  c.samples = samples;
  c.threads = 1;
  return c;
}

/// No near miss was left unresolved by the 200-digit rung.
void expect_all_resolved(const ClaimResult& r) {
  for (const auto& [name, side] : r.worst.items()) {
    if (side.is_object() && name != "stable_vs_printed_mp50") {
      EXPECT_EQ(side["unresolved_at_200_digits"].get<int>(), 0) << name;
    }
  }
}

void expect_confirmed_witness(const ClaimResult& r) {
  EXPECT_EQ(r.verdict, Verdict::fails);
  ASSERT_FALSE(r.witness.is_null());
  ASSERT_TRUE(r.witness.contains("margin_mp50")) << r.witness.dump();
  EXPECT_LT(r.witness["margin_mp50"].get<double>(), 0.0) << r.witness.dump();
}

void expect_same_campaign(const Campaign& a, const Campaign& b) {
  ASSERT_EQ(a.sides.size(), b.sides.size());
  for (std::size_t k = 0; k < a.sides.size(); ++k) {
    const auto &x = a.sides[k], &y = b.sides[k];
    EXPECT_EQ(x.tally.samples(), y.tally.samples()) << x.name;
    EXPECT_EQ(x.tally.rechecks(), y.tally.rechecks()) << x.name;
    EXPECT_EQ(x.tally.violations(), y.tally.violations()) << x.name;
    EXPECT_EQ(x.double_violations, y.double_violations) << x.name;
    EXPECT_EQ(x.tally.worst(), y.tally.worst()) << x.name;
    EXPECT_EQ(x.tally.witness(), y.tally.witness()) << x.name;
  }
}

/// Runs `run(ctx)` as one campaign and as shards 0/3, 1/3, 2/3 merged; they must agree.
template <class Run>
void expect_shards_merge(const Run& run, std::uint64_t samples = kTestSamples) {
  const Campaign whole = run(test_ctx(samples));
  RunContext c = test_ctx(samples);
  c.shard = {0, 3};
  Campaign merged = run(c);
  EXPECT_LT(merged.sides[0].tally.samples(), whole.sides[0].tally.samples());
  for (std::uint64_t k = 1; k < 3; ++k) {
    c.shard = {k, 3};
    merged.merge(run(c));
  }
  expect_same_campaign(whole, merged);
  // Two threads give the same campaign as one.
  RunContext two = test_ctx(samples);
  two.threads = 2;
  expect_same_campaign(whole, run(two));
}

// ---------------------------------------------------------------- known values ----------------
TEST(KnownValues, Lemma8SupMatchesMpmath) {
  const Lemma8Sup s = lemma8_sqrt_sup();
  EXPECT_LT(rel_err(s.sup, table().at("lemma8_sup")), mp50(kSupTol)) << s.sup.str(50);
  EXPECT_LT(rel_err(s.argmax, table().at("lemma8_argmax")), mp50(kArgmaxTol)) << s.argmax.str(30);
  // Against the printed constant: below it, by less than one unit of its 4th decimal.
  EXPECT_LT(s.sup, mp50("0.2576"));
  EXPECT_GT(s.sup, mp50("0.2575"));
}

TEST(KnownValues, Lemma7TightConstantMatchesMpmath) {
  for (const char* r : {"1e-8", "1e-2", "0.1", "1", "10", "1e4"}) {
    const Lemma7Tight t = lemma7_tight_constant(mp50(r));
    EXPECT_LT(rel_err(t.C, table().at(std::string("lemma7_C_rho_") + r)), mp50(kSupTol)) << r;
    EXPECT_LT(rel_err(t.argmax, table().at(std::string("lemma7_w_rho_") + r)), mp50(kArgmaxTol))
        << r;
  }
  EXPECT_LT(rel_err(lemma7_tight_limit(), table().at("lemma7_limit")), mp50(1e-45));
}

TEST(KnownValues, Lemma8AtanMarginMatchesMpmath) {
  for (int k : {1, 3, 10, 30}) {
    const mp50 v = pow(mp50(10), k);
    const mp50 want = table().at("lemma8_atan_margin_v_1e" + std::to_string(k));
    EXPECT_LT(rel_err(lm::lemma8_atan_margin(v, mp50(1)), want), mp50(1e-45)) << k;
    EXPECT_LT(rel_err(lm::lemma8_atan_margin(-v, mp50(1)), want), mp50(1e-45)) << k;
  }
  // At v = 0 the distance is the whole bound.
  EXPECT_EQ(lm::lemma8_atan_margin(0.0, 2.0), lm::lemma8_atan_bound(2.0));
}

// ---------------------------------------------------------------- stable forms ----------------
TEST(Lemma5Forms, LogAndRelativeFormsAgreeWithPrinted) {
  for (const char* p1 : {"0.3", "1.7", "12.5"}) {
    for (const char* p2 : {"-0.001", "0.9", "4"}) {
      for (const char* g1 : {"1e-3", "0.5", "3"}) {
        for (const char* g2 : {"0.01", "2"}) {
          const mp50 a(p1), b(p2), x(g1), y(g2);
          const mp50 lhs = lm::lemma5_lhs(a, b, x, y), rhs = lm::lemma5_rhs(a, b, x, y);
          const mp50 la = log(abs(a)), lb = log(abs(b));
          EXPECT_LT(abs(lm::lemma5_log_lhs(la, lb, x, y) - log(lhs)), mp50(1e-45));
          EXPECT_LT(abs(lm::lemma5_log_rhs(la, lb, x, y) - log(rhs)), mp50(1e-45));
          EXPECT_LT(abs(lm::lemma5_relative_gap(a, b, x, y) - (1 - lhs / rhs)), mp50(1e-45));
          // Swapped weights, against the printed right side with the exponents' roles swapped.
          const mp50 swapped = lm::lemma5_rhs(a, b, y, x);
          EXPECT_LT(abs(lm::lemma5_relative_gap_weighted(a, b, x, y, y / (x + y), x / (x + y)) -
                        (1 - lhs / swapped)),
                    mp50(1e-45));
        }
      }
    }
  }
}

TEST(Lemma5Forms, EqualityCaseIsExactAndExtremesStayFinite) {
  EXPECT_EQ(lm::lemma5_relative_gap(3.25, -3.25, 1e-6, 1e3), 0.0);
  EXPECT_EQ(lm::lemma5_relative_gap(mp50("1e-300"), mp50("-1e-300"), mp50(7), mp50("1e-6")), 0);
  EXPECT_EQ(lm::lemma5_relative_gap(0.0, 0.0, 1.0, 2.0), 0.0);
  EXPECT_EQ(lm::lemma5_relative_gap(0.0, 5.0, 1.0, 2.0), 1.0);
  // |psi|^g overflows double here; the log form does not.
  const double g = lm::lemma5_relative_gap(1e300, 1e-300, 1e3, 1e3);
  EXPECT_DOUBLE_EQ(g, 1.0);
  const double ll = lm::lemma5_log_lhs(std::log(1e300), std::log(1e200), 1e3, 1e3);
  const double lr = lm::lemma5_log_rhs(std::log(1e300), std::log(1e200), 1e3, 1e3);
  EXPECT_TRUE(std::isfinite(ll) && std::isfinite(lr));
  EXPECT_LT(ll, lr);
  // Second order near the tie: 1 - lhs/rhs ~ w1 w2 D^2 / 2 for D = g ln(b/a) -> 0.
  const mp50 a(2), b = a * (1 + mp50("1e-12")), x(1), y(3);
  const mp50 D = (x + y) * log(b / a), w1 = x / (x + y), w2 = y / (x + y);
  EXPECT_LT(rel_err(lm::lemma5_relative_gap(a, b, x, y), w1 * w2 * D * D / 2), mp50(1e-10));
}

TEST(Lemma6Forms, UpperRelativeGapAgreesAndIsExactForEqualEntries) {
  const std::vector<mp50> chi = {mp50("0.5"), mp50("-3"), mp50(0), mp50("1e-7"), mp50("22")};
  for (const char* hs : {"1e-9", "0.3", "0.999", "1"}) {
    const mp50 h(hs);
    const std::span<const mp50> sp(chi);
    EXPECT_LT(abs(lm::lemma6_upper_relative_gap(sp, h) -
                  (1 - lm::lemma6_middle(sp, h) / lm::lemma6_right(sp, h))),
              mp50(1e-45))
        << hs;
  }
  // 64 equal doubles: their sum is exact in mp50, so the form is exactly 0 (header comment).
  const std::vector<mp50> eq(64, mp50(-0.1));
  EXPECT_EQ(lm::lemma6_upper_relative_gap(std::span<const mp50>(eq), mp50("0.37")), 0);
  const std::vector<double> zeros(5, 0.0);
  EXPECT_EQ(lm::lemma6_upper_relative_gap(std::span<const double>(zeros), 0.5), 0.0);
}

TEST(Lemma8Forms, AtanMarginSlopeAndAsymptote) {
  for (int k = -3; k <= 20; ++k) {
    const mp200 v = pow(mp200(10), k), one(1);
    // The printed form at 200 digits still resolves the margin to 1e-100 up to v ~ 1e30.
    const mp200 printed = lm::lemma8_atan_bound(one) - lm::lemma8_atan_gap_as_printed(v, one);
    EXPECT_LT(abs(lm::lemma8_atan_margin(v, one) - printed) / printed, mp200(1e-100)) << k;
    // Slope: central difference of h.
    const mp200 dx = v * mp200("1e-40");
    const mp200 num =
        (lm::lemma8_atan_gap(mp200(v + dx), one) - lm::lemma8_atan_gap(mp200(v - dx), one)) /
        (2 * dx);
    EXPECT_LT(abs(lm::lemma8_atan_gap_slope(v, one) - num) / num, mp200(1e-30)) << k;
    EXPECT_GT(lm::lemma8_atan_gap_slope(v, one), 0);
  }
  const mp50 v("1e8"), one(1);
  EXPECT_LT(rel_err(lm::lemma8_atan_margin(v, one), lm::lemma8_atan_margin_asymptote(v, one)),
            mp50(1e-15));
}

// ---------------------------------------------------------------- checkers --------------------
TEST(Lemma5Young, HoldsAsPrinted) {
  const ClaimResult r = check_lemma5_young(test_ctx());
  EXPECT_EQ(r.verdict, Verdict::holds) << r.witness.dump();
  EXPECT_EQ(r.samples, kTestSamples);
  EXPECT_GT(r.rechecks, 0u);  // the equality cases are always rechecked
  EXPECT_EQ(r.worst["young"]["relative_margin"].get<double>(), 0.0);  // equality is reached
  expect_all_resolved(r);
}

TEST(Lemma5Young, SwappedWeightsAreCaught) {
  YoungOptions o;
  o.swap_weights = true;
  const ClaimResult r = check_lemma5_young(test_ctx(), o);
  expect_confirmed_witness(r);
  const auto& p = r.witness["point"];
  // The witness violates the swapped inequality at 50 digits, recomputed here from the printed
  // sides (not the log form the checker used).
  const mp50 a(p["psi1"].get<double>()), b(p["psi2"].get<double>());
  const mp50 x(p["gamma1"].get<double>()), y(p["gamma2"].get<double>());
  const mp50 g = x + y;
  const mp50 la = log(abs(a)), lb = log(abs(b));
  const mp50 log_swapped_rhs = lm::lemma5_log_rhs(la, lb, y, x);
  EXPECT_GT(lm::lemma5_log_lhs(la, lb, x, y), log_swapped_rhs) << p.dump() << g;
}

TEST(Lemma6PowerSum, HoldsAsPrinted) {
  for (bool upper : {false, true}) {
    const RunContext c = test_ctx(kPowerSumTestSamples);
    const ClaimResult r = upper ? check_lemma6_upper(c) : check_lemma6_lower(c);
    EXPECT_EQ(r.verdict, Verdict::holds) << upper << r.witness.dump();
    EXPECT_EQ(r.worst[upper ? "upper" : "lower"]["relative_margin"].get<double>(), 0.0);
    expect_all_resolved(r);
  }
}

TEST(Lemma6PowerSum, HAboveOneIsCaught) {
  PowerSumOptions o;
  o.h_max = 1.5;
  for (bool upper : {false, true}) {
    const RunContext c = test_ctx(kPowerSumTestSamples / 4);  // nearly every point is rechecked
    const ClaimResult r = upper ? check_lemma6_upper(c, o) : check_lemma6_lower(c, o);
    expect_confirmed_witness(r);
    EXPECT_GT(r.witness["point"]["h"].get<double>(), 1.0);
  }
  EXPECT_THROW(check_lemma6_lower(test_ctx(), PowerSumOptions{0.0}), std::invalid_argument);
}

TEST(Lemma7, LooseWithTightConstant) {
  const ClaimResult r = check_lemma7(test_ctx());
  EXPECT_EQ(r.verdict, Verdict::loose) << r.witness.dump();
  EXPECT_TRUE(r.witness.is_null());
  const auto& t = r.tight;
  EXPECT_NEAR(t["sup_C"].get<double>(), 0.30028310600077760, 1e-16);
  EXPECT_TRUE(t["C_decreasing_on_rho_le_1"].get<bool>());
  EXPECT_LT(t["symmetry_max_abs_C_rho_minus_C_inv_rho"].get<double>(), 1e-40);
  EXPECT_LT(t["symmetry_max_rel_argmax_rho_minus_rho_argmax_inv_rho"].get<double>(), 1e-18);
  EXPECT_NEAR(t["argmax_over_eps_at_rho_1e-8"].get<double>(), t["phi_pow_minus_1_2"].get<double>(),
              1e-7);
  // The approach to the limit, measured: phi^(-5/2) - C(rho) ~ (phi^(-7/2)/2) rho^2.
  EXPECT_NEAR(t["limit_minus_C_over_rho2_at_rho_1e-8"].get<double>(),
              t["phi_pow_minus_7_2_over_2"].get<double>(), 1e-9);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0].source, "Lemma 7");
}

TEST(Lemma7, ScaledBoundIsCaught) {
  Lemma7Options o;
  o.bound_factor = 0.2;
  const ClaimResult r = check_lemma7(test_ctx(), o);
  expect_confirmed_witness(r);
  EXPECT_EQ(r.witness["side"], "upper");
  const auto& p = r.witness["point"];
  const mp50 w(p["w"].get<double>()), d(p["delta"].get<double>()), e(p["eps"].get<double>());
  EXPECT_GT(lm::lemma7_gap_as_printed(w, d, e), mp50(0.2) * lm::lemma7_bound(d, e));
}

TEST(Lemma7, AWrongStableFormFailsTheClaim) {
  // The claim samples the cancellation-free form; if that form is not the printed (18), the
  // claim must fail, even though the (wrong) form itself stays below the bound.
  const ClaimResult good = check_lemma7(test_ctx());
  EXPECT_GT(good.worst["stable_vs_printed_mp50"]["points"].get<int>(), 100);
  EXPECT_EQ(good.worst["stable_vs_printed_mp50"]["disagreements"], 0);
  Lemma7Options o;
  o.stable_form = [](const mp50& w, const mp50& d, const mp50& e) {
    return lm::lemma7_gap(w, d, e) * mp50("0.999");
  };
  const ClaimResult r = check_lemma7(test_ctx(), o);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_EQ(r.witness["side"], "stable form vs printed form");
  EXPECT_NE(r.evidence.find("cancellation-free form differs"), std::string::npos);
}

TEST(Lemma8Sqrt, AWrongStableFormFailsTheClaim) {
  Lemma8SqrtOptions o;
  o.stable_form = [](const mp50& v, const mp50& dv) {
    return lm::lemma8_sqrt_gap(v, dv) + mp50("1e-30") * abs(v);
  };
  const ClaimResult r = check_lemma8_sqrt(test_ctx(), o);
  EXPECT_EQ(r.verdict, Verdict::fails) << r.evidence;
  EXPECT_EQ(r.witness["side"], "stable form vs printed form");
}

TEST(Lemma8Sqrt, HoldsAsPrinted) {
  const ClaimResult r = check_lemma8_sqrt(test_ctx());
  EXPECT_EQ(r.verdict, Verdict::holds) << r.witness.dump();
  EXPECT_NEAR(r.tight["sup"].get<double>(), 0.25759796240152180, 1e-16);
  expect_all_resolved(r);
}

TEST(Lemma8Sqrt, SmallerConstantIsCaught) {
  Lemma8SqrtOptions o;
  o.constant_num = 2575;
  const ClaimResult r = check_lemma8_sqrt(test_ctx(), o);
  expect_confirmed_witness(r);
  const auto& p = r.witness["point"];
  const mp50 v(p["v"].get<double>()), dv(p["delta_v"].get<double>());
  EXPECT_GT(lm::lemma8_sqrt_gap_as_printed(v, dv), mp50("0.2575") * dv);
}

TEST(Lemma8Sqrt, VerdictRule) {
  const mp50 sup = table().at("lemma8_sup");
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 2576, 10000, false), Verdict::holds);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 2576, 10000, true), Verdict::fails);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 2575, 10000, false), Verdict::fails);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 2577, 10000, false), Verdict::loose);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 26, 100, false), Verdict::holds);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 27, 100, false), Verdict::loose);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 257598, 1000000, false), Verdict::holds);
  EXPECT_EQ(lemma8_sqrt_verdict(sup, 257597, 1000000, false), Verdict::fails);
}

TEST(Lemma8Atan, FarOutDoubleAlarmsAreSettled) {
  const ClaimResult r = check_lemma8_atan(test_ctx());
  EXPECT_EQ(r.verdict, Verdict::holds) << r.witness.dump();
  EXPECT_TRUE(r.witness.is_null());
  // The printed form in double reaches or passes the bound far out: the recheck settles it.
  EXPECT_GT(r.worst["upper"]["double_violations"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(r.worst["upper"]["confirmed_violations"].get<std::uint64_t>(), 0u);
  expect_all_resolved(r);
  // The worst upper margin is positive at 50 digits, though far below double's range.
  EXPECT_GT(mp50(r.worst["upper"]["margin_mp50_text"].get<std::string>()), 0);
  const auto& t = r.tight;
  EXPECT_TRUE(t["slope_positive_on_1e-6_to_1e30"].get<bool>());
  EXPECT_TRUE(t["h_increasing_on_1e-6_to_1e30"].get<bool>());
  EXPECT_TRUE(t["asymptote_within_alternating_series_bound"].get<bool>());
  // (ratio - 1)/t^2 -> -3/5; at v = 1e20 dv, t^2 = 1e-40 and 50-digit rounding of the ratio
  // (~1e-50) leaves ~1e-10 of it.
  EXPECT_NEAR(t["asymptote"].back()["ratio_minus_1_over_t2"].get<double>(), -0.6, 1e-9);
  // The printed form loses ~3 log10(v/dv) digits: 50 digits resolve it to v ~ 1e15 dv, 200
  // digits to v ~ 1e65 dv.
  const double up50 = t["printed_form_agrees_1e-3_at_50_digits_up_to_v_over_dv"];
  const double up200 = t["printed_form_agrees_1e-3_at_200_digits_up_to_v_over_dv"];
  EXPECT_GE(up50, 1e13);
  EXPECT_LE(up50, 1e17);
  EXPECT_GE(up200, 1e62);
  EXPECT_LE(up200, 1e68);
}

TEST(Lemma8Atan, SmallerBoundIsCaught) {
  Lemma8AtanOptions o;
  o.bound_factor = 0.999;
  const ClaimResult r = check_lemma8_atan(test_ctx(), o);
  expect_confirmed_witness(r);
  EXPECT_EQ(r.witness["side"], "upper");
}

// ---------------------------------------------------------------- shards ----------------------
TEST(Shards, MergeToTheSingleRun) {
  expect_shards_merge([](const RunContext& c) { return run_lemma5_young(c); });
  expect_shards_merge([](const RunContext& c) { return run_lemma5_young(c, YoungOptions{true}); });
  expect_shards_merge([](const RunContext& c) { return run_lemma6_power_sum(c, false); },
                      kPowerSumTestSamples);
  expect_shards_merge(
      [](const RunContext& c) { return run_lemma6_power_sum(c, true, PowerSumOptions{1.5}); },
      kPowerSumTestSamples / 4);
  expect_shards_merge([](const RunContext& c) { return run_lemma7(c, Lemma7Options{0.2}); });
  expect_shards_merge([](const RunContext& c) { return run_lemma8_sqrt(c); });
  expect_shards_merge([](const RunContext& c) { return run_lemma8_atan(c); });
}

TEST(Registry, RegistersTheSixClaims) {
  Registry reg;
  register_inequality_claims(reg);
  std::vector<std::string> ids;
  for (const auto& s : reg.specs()) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"lemma5.young", "lemma6.power_sum_lower",
                                           "lemma6.power_sum_upper", "lemma7.bound",
                                           "lemma8.sqrt_bound", "lemma8.atan_bound"}));
}

}  // namespace
