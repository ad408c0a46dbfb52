// The claims of Lemma 8 ((19), (20)), Section II.C, and the 50-digit analyses of their
// constants: see numeric/claims/inequality_lemma8.hpp.
#include "numeric/claims/inequality_lemma8.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include <type_traits>
#include "numeric/claims/inequality_campaign.hpp"
#include "numeric/engine/campaign.hpp"

#include "lemmas/lemma8.hpp"

namespace ppfxt::numeric::inequalities {

namespace {

std::string test_name(const char* name) {
  return std::string("tests/numeric/claims/inequality_lemma8_test.cpp:") + name;
}

// ---- Lemma 8 -----------------------------------------------------------------------------------
constexpr double kAtanFarMin = 1e6, kAtanFarMax = 1e250;  ///< far-out |v|/delta_v draws
/// Rounding of a 50-digit ratio near 1 (a few units of mp50's epsilon 1e-50).
constexpr double kMp50RatioRounding = 1e-48;

}  // namespace

// ================================ Lemma 8 (19) ===================================================
Campaign run_lemma8_sqrt(const RunContext& ctx, const Lemma8SqrtOptions& opt) {
  if (!(opt.constant_num > 0 && opt.constant_den > 0)) {
    throw std::invalid_argument("Lemma8SqrtOptions: constant_num and constant_den must be > 0");
  }
  const Campaign proto =
      make_campaign({{"lower", Strictness::non_strict}, {"upper", Strictness::strict}});
  const std::uint64_t n = ctx.samples_or(kLemma8SqrtDefaultSamples);
  return run_campaign(
      ctx, n, [&] { return proto; },
      [&](std::uint64_t i, SampleStream& rng, Campaign& c) {
        const double dv = rng.log_uniform(kScaleMin, kScaleMax);
        double v;
        const double vp = rng.uniform01();
        if (vp < 0.05) {
          v = 0;
        } else if (vp < 0.5) {  // around the maximiser v = 0.5487 dv
          v = random_sign(rng) * dv * rng.log_uniform(0.05, 5);
        } else {
          v = random_sign(rng) * dv * rng.log_uniform(1 / kFarRatio, kFarRatio);
        }
        auto point = [&] { return nlohmann::json{{"index", i}, {"v", v}, {"delta_v", dv}}; };
        auto lower = [&](auto tag) {
          using T = decltype(tag);
          return lemmas::lemma8_sqrt_gap(T(v), T(dv));
        };
        auto upper = [&](auto tag) {
          using T = decltype(tag);
          return T(lemmas::lemma8_sqrt_bound_with(T(dv), opt.constant_num, opt.constant_den) -
                   lemmas::lemma8_sqrt_gap(T(v), T(dv)));
        };
        if (i % kFormCheckStride == 0) {
          const mp50 vm(v), dm(dv);
          c.forms.add(opt.stable_form(vm, dm), lemmas::lemma8_sqrt_gap_as_printed(vm, dm), abs(vm),
                      point, i);
        }
        record(c.sides[0], i, std::abs(v), lower, point, Rounding::cancellation_free);
        record(c.sides[1], i,
               lemmas::lemma8_sqrt_bound_with(dv, opt.constant_num, opt.constant_den), upper, point,
               Rounding::cancels);
      });
}

Lemma8Sup lemma8_sqrt_sup() {
  const mp50 one(1);
  auto gap = [&](const mp50& s) { return lemmas::lemma8_sqrt_gap(mp50(exp(s)), one); };
  // The maximiser lies near v = 0.55: scan ln v in [-5, 3] (v from 0.0067 to 20).
  const auto [s, sup] = maximise(gap, -5.0, 3.0);
  return {sup, exp(s)};
}

Verdict lemma8_sqrt_verdict(const mp50& sup, int num, int den, bool counterexample) {
  const mp50 c = mp50(num) / mp50(den);
  if (counterexample || sup >= c) return Verdict::fails;
  return c - sup < mp50(1) / mp50(den) ? Verdict::holds : Verdict::loose;
}

ClaimResult check_lemma8_sqrt(const RunContext& ctx, const Lemma8SqrtOptions& opt) {
  ClaimResult r = summarise(run_lemma8_sqrt(ctx, opt));
  const Lemma8Sup sup = lemma8_sqrt_sup();
  const mp50 c = mp50(opt.constant_num) / mp50(opt.constant_den);
  const bool sampled_undecided = r.verdict == Verdict::undecided;
  r.verdict =
      lemma8_sqrt_verdict(sup.sup, opt.constant_num, opt.constant_den, !r.witness.is_null());
  if (sampled_undecided && r.verdict != Verdict::fails) r.verdict = Verdict::undecided;
  if (r.verdict == Verdict::fails && r.witness.is_null()) {
    r.witness = {{"point", {{"v", to_double(sup.argmax)}, {"delta_v", 1.0}}},
                 {"margin_mp50", to_double(c - sup.sup)},
                 {"side", "upper"}};
  }
  r.tight = {{"what",
              "sup over v of |v| - v^2 sqrt((v^2+dv^2)/(v^4+v^2 dv^2+dv^4)) for dv = 1, "
              "at 50 digits (grid + Brent on ln v)"},
             {"sup", to_double(sup.sup)},
             {"sup_30", digits(sup.sup)},
             {"argmax_v", to_double(sup.argmax)},
             {"argmax_v_20", digits(sup.argmax, 20)},
             {"printed_constant", fmt::format("{}/{}", opt.constant_num, opt.constant_den)},
             {"printed_minus_sup", to_double(c - sup.sup)},
             {"rule",
              "fails if a confirmed counterexample or sup >= c; holds if c - sup < one unit of "
              "the last printed digit (c is sup rounded up); loose otherwise"}};
  r.evidence = fmt::format(
      "{} samples, {} rechecked at 50 digits; sup_v gap/dv = {} at v = {} dv, printed {}/{} "
      "exceeds it by {:.3g}; stable form = printed form at 50 digits on {} samples",
      r.samples, r.rechecks, digits(sup.sup, 16), digits(sup.argmax, 12), opt.constant_num,
      opt.constant_den, to_double(c - sup.sup), form_points(r));
  if (r.verdict == Verdict::fails && r.witness.value("side", "") == "stable form vs printed form") {
    r.evidence = failure_text(r, "(19)");
  }
  return r;
}

// ================================ Lemma 8 (20) ===================================================
Campaign run_lemma8_atan(const RunContext& ctx, const Lemma8AtanOptions& opt) {
  if (!(opt.bound_factor > 0 && std::isfinite(opt.bound_factor))) {
    throw std::invalid_argument("Lemma8AtanOptions::bound_factor must be positive and finite");
  }
  const Campaign proto =
      make_campaign({{"lower", Strictness::non_strict}, {"upper", Strictness::strict}});
  const std::uint64_t n = ctx.samples_or(kLemma8AtanDefaultSamples);
  return run_campaign(
      ctx, n, [&] { return proto; },
      [&](std::uint64_t i, SampleStream& rng, Campaign& c) {
        const double dv = rng.log_uniform(kScaleMin, kScaleMax);
        double v;
        const double vp = rng.uniform01();
        if (vp < 0.05) {
          v = 0;
        } else if (vp < 0.35) {
          v = random_sign(rng) * dv * rng.log_uniform(0.01, 100);
        } else if (vp < 0.65) {  // far out, where double rounding puts h(v) on or over the bound
          v = random_sign(rng) * dv * rng.log_uniform(kAtanFarMin, kAtanFarMax);
        } else {
          v = random_sign(rng) * dv * rng.log_uniform(1 / kFarRatio, kFarRatio);
        }
        auto point = [&] { return nlohmann::json{{"index", i}, {"v", v}, {"delta_v", dv}}; };
        // Double: the printed expressions. Recheck: the cancellation-free forms of the same
        // quantities (lemmas/lemma8.hpp), whose relative accuracy does not depend on v; at 50
        // digits the printed form itself separates only up to |v|/dv ~ 1e15 (lemma8_atan_approach).
        auto lower = [&](auto tag) {
          using T = decltype(tag);
          if constexpr (std::is_same_v<T, double>)
            return lemmas::lemma8_atan_gap_as_printed(v, dv);
          else
            return lemmas::lemma8_atan_gap(T(v), T(dv));
        };
        auto upper = [&](auto tag) {
          using T = decltype(tag);
          // (f - 1) (2/pi) dv + margin = f (2/pi) dv - h(v): exact for the printed f = 1.
          const T f(opt.bound_factor);
          if constexpr (std::is_same_v<T, double>) {
            return f * lemmas::lemma8_atan_bound(dv) - lemmas::lemma8_atan_gap_as_printed(v, dv);
          } else {
            return T((f - 1) * lemmas::lemma8_atan_bound(T(dv)) +
                     lemmas::lemma8_atan_margin(T(v), T(dv)));
          }
        };
        // Both rechecks are cancellation-free (for f = 1; f != 1 adds a term of size |f - 1| dv).
        // Both stable forms against the printed ones (gap, and the distance to the bound).
        if (i % kFormCheckStride == 0) {
          const mp50 vm(v), dm(dv);
          const mp50 printed_gap = lemmas::lemma8_atan_gap_as_printed(vm, dm);
          c.forms.add(lemmas::lemma8_atan_gap(vm, dm), printed_gap, abs(vm), point, i);
          c.forms.add(lemmas::lemma8_atan_margin(vm, dm),
                      mp50(lemmas::lemma8_atan_bound(dm) - printed_gap), mp50(abs(vm) + dm), point,
                      i);
        }
        record(c.sides[0], i, std::abs(v), lower, point, Rounding::cancellation_free);
        record(c.sides[1], i, opt.bound_factor * lemmas::lemma8_atan_bound(dv), upper, point,
               opt.bound_factor == 1.0 ? Rounding::cancellation_free : Rounding::cancels);
      });
}

nlohmann::json lemma8_atan_approach() {
  const mp50 one(1);
  const mp200 one_h(1);
  // Monotonicity on v = 10^(k/4), k = -24 .. 120 (1e-6 .. 1e30): slope > 0, h increasing.
  // h increasing <=> its distance to the bound decreasing; the distance is compared (in its
  // stable form) because far out h itself differs from (2/pi) dv only past the 50th digit.
  bool slope_positive = true, increasing = true;
  mp50 prev_margin(2), min_slope(1);
  for (int k = -24; k <= 120; ++k) {
    const mp50 v = pow(mp50(10), mp50(k) / 4);
    const mp50 margin = lemmas::lemma8_atan_margin(v, one);
    const mp50 slope = lemmas::lemma8_atan_gap_slope(v, one);
    if (!(slope > 0)) slope_positive = false;
    if (!(margin < prev_margin)) increasing = false;
    prev_margin = margin;
    min_slope = lemmas::min_of(min_slope, slope);
  }
  // Asymptotic gap: margin / ((2/(3 pi)) dv^3/v^2) -> 1, with |ratio - 1| <= (3/5)(dv/v)^2
  // (alternating series), at v = 10^k, k = 1 .. 20.
  nlohmann::json asym = nlohmann::json::array();
  bool within_series_bound = true;
  for (int k = 1; k <= 20; ++k) {
    const mp50 v = pow(mp50(10), mp50(k));
    const mp50 margin = lemmas::lemma8_atan_margin(v, one);
    const mp50 ratio = margin / lemmas::lemma8_atan_margin_asymptote(v, one);
    const mp50 t2 = one / (v * v);
    // The ratio is good to ~1e-49 (50 digits less a few): allow that rounding in the check.
    if (!(abs(ratio - 1) <= mp50(3) / 5 * t2 + mp50(kMp50RatioRounding))) {
      within_series_bound = false;
    }
    asym.push_back(nlohmann::json{{"v_over_dv", to_double(v)},
                                  {"bound_minus_h_over_dv", to_double(margin)},
                                  {"ratio_to_asymptote", to_double(ratio)},
                                  {"ratio_minus_1_over_t2", to_double((ratio - 1) / t2)}});
  }
  // Precision the printed form needs: the largest v = 10^k where the printed (2/pi) dv - h at
  // 50 and at 200 digits agrees with the stable form to 1e-3 relative (the printed form loses
  // about 3k digits: k in |v| - (2/pi) v atan(v/dv), 2k more in (2/pi) dv minus that); and the
  // smallest v where double puts the printed h at or above the bound.
  constexpr double kAgreeRel = 1e-3;
  int last50 = 0, last200 = 0, first_double_alarm = -1;
  for (int k = 1; k <= 150; ++k) {
    const mp50 v = pow(mp50(10), mp50(k));
    const mp50 stable = lemmas::lemma8_atan_margin(v, one);
    const mp50 p50 = lemmas::lemma8_atan_bound(one) - lemmas::lemma8_atan_gap_as_printed(v, one);
    const mp200 vh = pow(mp200(10), mp200(k));
    const mp200 p200 =
        lemmas::lemma8_atan_bound(one_h) - lemmas::lemma8_atan_gap_as_printed(vh, one_h);
    if (abs(p50 - stable) <= mp50(kAgreeRel) * stable && last50 == k - 1) last50 = k;
    if (abs(static_cast<mp50>(p200) - stable) <= mp50(kAgreeRel) * stable && last200 == k - 1) {
      last200 = k;
    }
    const double vd = std::pow(10.0, k);
    if (first_double_alarm < 0 &&
        !(lemmas::lemma8_atan_bound(1.0) - lemmas::lemma8_atan_gap_as_printed(vd, 1.0) > 0)) {
      first_double_alarm = k;
    }
  }
  return {{"what",
           "h(v) = |v| - (2/pi) v atan(v/dv) = (2/pi)|v| atan(dv/|v|) increases in |v| to its sup "
           "(2/pi) dv, attained only as |v| -> inf; (2/pi) dv - h(v) ~ (2/(3 pi)) dv^3/v^2"},
          {"slope_positive_on_1e-6_to_1e30", slope_positive},
          {"h_increasing_on_1e-6_to_1e30", increasing},
          {"min_slope_on_grid", to_double(min_slope)},
          {"asymptote_within_alternating_series_bound", within_series_bound},
          {"asymptote", asym},
          {"printed_form_agrees_1e-3_at_50_digits_up_to_v_over_dv", std::pow(10.0, last50)},
          {"printed_form_agrees_1e-3_at_200_digits_up_to_v_over_dv", std::pow(10.0, last200)},
          {"double_printed_h_reaches_bound_from_v_over_dv",
           first_double_alarm < 0 ? nlohmann::json(nullptr)
                                  : nlohmann::json(std::pow(10.0, first_double_alarm))},
          {"recheck_form",
           "cancellation-free lemma8_atan_margin = (2/pi)|v|(t - atan t), t = dv/|v|, with the "
           "alternating series for t < 1/8, at 50 digits"}};
}

ClaimResult check_lemma8_atan(const RunContext& ctx, const Lemma8AtanOptions& opt) {
  ClaimResult r = summarise(run_lemma8_atan(ctx, opt));
  // Far out the relative margins (~ (dv/v)^2 / 3, down to 1e-500) underflow double and print as
  // 0: give the worst points' 50-digit margins as text.
  for (const char* side : {"lower", "upper"}) {
    auto& w = r.worst[side];
    if (!w.contains("point")) continue;
    const mp50 v(w["point"]["v"].get<double>()), dv(w["point"]["delta_v"].get<double>());
    const mp50 m = std::string_view(side) == "lower"
                       ? lemmas::lemma8_atan_gap(v, dv)
                       : mp50((mp50(opt.bound_factor) - 1) * lemmas::lemma8_atan_bound(dv) +
                              lemmas::lemma8_atan_margin(v, dv));
    w["margin_mp50_text"] = digits(m, 20);
    w["relative_margin_mp50_text"] = digits(
        mp50(m / (std::string_view(side) == "lower" ? abs(v) : lemmas::lemma8_atan_bound(dv))), 20);
  }
  r.tight = lemma8_atan_approach();
  // The constant is tight if (2/pi) dv - h(v) -> 0: the last asymptote row is at v = 1e20 dv.
  const double far_margin = r.tight["asymptote"].back()["bound_minus_h_over_dv"];
  if (r.verdict == Verdict::holds) {  // undecided samples stay undecided
    // Distance of the printed bound to the sup, in units of (2/pi) dv, bounded via v = 1e20 dv.
    const double excess = (opt.bound_factor - 1) + far_margin / lemmas::lemma8_atan_bound(1.0);
    const bool approached = excess < kTightTol && r.tight["h_increasing_on_1e-6_to_1e30"] &&
                            r.tight["slope_positive_on_1e-6_to_1e30"];
    r.verdict = approached ? Verdict::holds : Verdict::loose;
  }
  r.evidence = fmt::format(
      "{} samples (30% with |v| in 1e6..1e250 dv), {} rechecked at 50 digits in the stable form, "
      "{} double false alarms settled; h increasing, (2/pi) dv - h = (2/(3 pi)) dv^3/v^2 (1 + "
      "O(dv^2/v^2)): sup (2/pi) dv approached, never attained; stable forms = printed forms at "
      "50 digits on {} points",
      r.samples, r.rechecks, r.worst.value("double_false_alarms", 0), form_points(r));
  if (r.verdict == Verdict::fails) {
    r.evidence = failure_text(r, fmt::format("bound x {}", opt.bound_factor));
  }
  return r;
}

void register_lemma8_claims(Registry& reg) {
  reg.add({"lemma8.sqrt_bound", "Lemma 8, (19)",
           "0 <= |v| - v^2 sqrt((v^2+dv^2)/(v^4+v^2 dv^2+dv^4)) < 0.2576 dv for v in R, dv > 0",
           test_name("Lemma8Sqrt.SmallerConstantIsCaught"),
           [](const RunContext& c) { return check_lemma8_sqrt(c); }});
  reg.add({"lemma8.atan_bound", "Lemma 8, (20)",
           "0 <= |v| - (2/pi) v atan(v/dv) < (2/pi) dv for v in R, dv > 0",
           test_name("Lemma8Atan.FarOutDoubleAlarmsAreSettled"),
           [](const RunContext& c) { return check_lemma8_atan(c); }});
}

}  // namespace ppfxt::numeric::inequalities
