// The claim of Lemma 7 ((18)), Section II.C, and the 50-digit analysis of its tight constant:
// see numeric/claims/inequality_lemma7.hpp.
#include "numeric/claims/inequality_lemma7.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include <vector>
#include "numeric/claims/inequality_campaign.hpp"
#include "numeric/engine/campaign.hpp"

#include "lemmas/lemma7.hpp"

namespace ppfxt::numeric::inequalities {

namespace {

std::string test_name(const char* name) {
  return std::string("tests/numeric/claims/inequality_lemma7_test.cpp:") + name;
}

// ---- Lemma 7 -----------------------------------------------------------------------------------
constexpr double kRhoSampleMax = 1e12;  ///< eps/delta in [1e-12, 1e12]

}  // namespace

// ================================ Lemma 7 (18) ===================================================
Campaign run_lemma7(const RunContext& ctx, const Lemma7Options& opt) {
  if (!(opt.bound_factor > 0 && std::isfinite(opt.bound_factor))) {
    throw std::invalid_argument("Lemma7Options::bound_factor must be positive and finite");
  }
  const Campaign proto =
      make_campaign({{"lower", Strictness::non_strict}, {"upper", Strictness::strict}});
  const std::uint64_t n = ctx.samples_or(kLemma7DefaultSamples);
  return run_campaign(
      ctx, n, [&] { return proto; },
      [&](std::uint64_t i, SampleStream& rng, Campaign& c) {
        const double delta = rng.log_uniform(kScaleMin, kScaleMax);
        const double rho =
            rng.chance(0.1) ? 1.0 : rng.log_uniform(1 / kRhoSampleMax, kRhoSampleMax);
        const double eps = delta * rho;
        const double small = std::min(delta, eps), large = std::max(delta, eps);
        double w;
        const double wp = rng.uniform01();
        if (wp < 0.05) {
          w = 0;
        } else if (wp < 0.4) {  // around the maximiser, which sits near 0.5-0.8 min(eps, delta)
          w = random_sign(rng) * small * rng.log_uniform(0.05, 20);
        } else {
          w = random_sign(rng) * (rng.chance(0.5) ? small : large) *
              rng.log_uniform(1 / kFarRatio, kFarRatio);
        }
        auto point = [&] {
          return nlohmann::json{{"index", i}, {"w", w}, {"delta", delta}, {"eps", eps}};
        };
        auto lower = [&](auto tag) {
          using T = decltype(tag);
          return lemmas::lemma7_gap(T(w), T(delta), T(eps));
        };
        auto upper = [&](auto tag) {
          using T = decltype(tag);
          return T(T(opt.bound_factor) * lemmas::lemma7_bound(T(delta), T(eps)) -
                   lemmas::lemma7_gap(T(w), T(delta), T(eps)));
        };
        // Both stable: the gap is a product of positive factors, the upper margin (bound - gap) is
        // at least 0.7 of the bound for the printed constant (C < 0.3003).
        if (i % kFormCheckStride == 0) {
          const mp50 wm(w), dm(delta), em(eps);
          c.forms.add(opt.stable_form(wm, dm, em), lemmas::lemma7_gap_as_printed(wm, dm, em),
                      abs(wm), point, i);
        }
        record(c.sides[0], i, std::abs(w), lower, point, Rounding::cancellation_free);
        record(c.sides[1], i, opt.bound_factor * lemmas::lemma7_bound(delta, eps), upper, point,
               Rounding::cancels);
      });
}

// C(rho) for delta = 1: the gap over the bound, maximised over s = ln w.
//
// Limit rho -> 0 (eps -> 0, delta = 1) with w = eps u: x -> 1/(1 + u^2) and the gap over eps
// tends to u / (sqrt(1+u^2) (sqrt(1+u^2) + u)); with u = sinh(t) this is tanh(t) e^(-t), whose
// maximum is at sinh(2t) = 2, i.e. e^(2t) = 2 + sqrt 5 = phi^3, where tanh t = 1/phi and
// e^(-t) = phi^(-3/2): C(0+) = phi^(-5/2) = 0.3002831..., at u = sinh t = phi^(-1/2).
// Symmetry: gap(w; delta, eps) and the bound are symmetric in (delta, eps) and homogeneous of
// degree 1 in (w, delta, eps), so C(rho) = C(1/rho) and argmax(rho) = rho argmax(1/rho).
Lemma7Tight lemma7_tight_constant(const mp50& rho) {
  if (!(rho > 0)) throw std::invalid_argument("lemma7_tight_constant: rho = eps/delta must be > 0");
  const mp50 one(1);
  const mp50 bound = lemmas::lemma7_bound(one, rho);
  auto ratio = [&](const mp50& s) { return lemmas::lemma7_gap(mp50(exp(s)), one, rho) / bound; };
  const double lr = static_cast<double>(log(rho));
  const double lo = std::min(lr, 0.0) - 4, hi = std::max(lr, 0.0) + 2;
  const auto [s, c] = maximise(ratio, lo, hi);
  return {rho, c, exp(s)};
}

mp50 lemma7_tight_limit() {
  const mp50 phi = (mp50(1) + sqrt(mp50(5))) / 2;
  return pow(phi, mp50(-5) / 2);
}

ClaimResult check_lemma7(const RunContext& ctx, const Lemma7Options& opt) {
  ClaimResult r = summarise(run_lemma7(ctx, opt));
  // The tight constant over rho = 10^(k/2), k = -16..16.
  constexpr int kHalfDecades = 16;
  std::vector<Lemma7Tight> rows;
  for (int k = -kHalfDecades; k <= kHalfDecades; ++k) {
    rows.push_back(lemma7_tight_constant(pow(mp50(10), mp50(k) / 2)));
  }
  const mp50 limit = lemma7_tight_limit();
  mp50 sym_c(0), sym_w(0), table_max(0);
  bool monotone = true;
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& a = rows[k];
    const auto& b = rows[rows.size() - 1 - k];  // rho -> 1/rho
    sym_c = lemmas::max_of(sym_c, mp50(abs(a.C - b.C)));
    sym_w = lemmas::max_of(sym_w, mp50(abs(a.argmax - a.rho * b.argmax) / a.argmax));
    table_max = lemmas::max_of(table_max, a.C);
    if (k > 0 && a.rho <= 1 && !(a.C < rows[k - 1].C)) monotone = false;  // decreasing to rho = 1
    table.push_back(nlohmann::json{
        {"rho", to_double(a.rho)},
        {"C", to_double(a.C)},
        {"C_30", digits(a.C)},
        {"argmax_w", to_double(a.argmax)},
        {"argmax_over_min_eps_delta", to_double(a.argmax / lemmas::min_of(a.rho, mp50(1)))}});
  }
  const mp50 sup_c = lemmas::max_of(limit, table_max);
  const mp50 printed(opt.bound_factor);
  const auto& first = rows.front();  // rho = 1e-8
  r.tight = {
      {"what",
       "C(rho) = sup_w gap(w) / (eps delta / sqrt(eps^2 + delta^2)), rho = eps/delta, "
       "delta = 1, at 50 digits (grid + Brent)"},
      {"printed_constant", opt.bound_factor},
      {"sup_C", to_double(sup_c)},
      {"sup_C_30", digits(sup_c)},
      {"sup_C_analytic",
       "phi^(-5/2), phi = (1+sqrt 5)/2, the limit rho -> 0 and rho -> inf "
       "(not attained); argmax -> eps phi^(-1/2) (resp. delta phi^(-1/2))"},
      {"limit_phi_pow_minus_5_2_30", digits(limit)},
      {"limit_minus_C_at_rho_1e-8", to_double(limit - first.C)},
      {"limit_minus_C_over_rho2_at_rho_1e-8",
       to_double((limit - first.C) / (first.rho * first.rho))},
      {"phi_pow_minus_7_2_over_2", to_double(pow((mp50(1) + sqrt(mp50(5))) / 2, mp50(-7) / 2) / 2)},
      {"rule",
       "fails if a confirmed counterexample or sup C >= printed; holds if printed - sup C "
       "< 1e-30 (the printed constant is the tight one); loose otherwise"},
      {"argmax_over_eps_at_rho_1e-8", to_double(first.argmax / first.rho)},
      {"phi_pow_minus_1_2", to_double(sqrt(mp50(2) / (mp50(1) + sqrt(mp50(5)))))},
      {"min_C_at_rho_1", to_double(rows[kHalfDecades].C)},
      {"C_decreasing_on_rho_le_1", monotone},
      {"symmetry_max_abs_C_rho_minus_C_inv_rho", to_double(sym_c)},
      {"symmetry_max_rel_argmax_rho_minus_rho_argmax_inv_rho", to_double(sym_w)},
      {"table", table}};
  if (r.verdict != Verdict::fails && sup_c >= printed) {
    // The sampler missed it, the analysis does not: the maximiser at the smallest rho.
    r.verdict = Verdict::fails;
    r.witness = {
        {"point", {{"w", to_double(first.argmax)}, {"delta", 1.0}, {"eps", to_double(first.rho)}}},
        {"margin_mp50", to_double((printed - first.C) * lemmas::lemma7_bound(mp50(1), first.rho))},
        {"side", "upper"}};
  }
  if (r.verdict == Verdict::holds) {  // undecided samples stay undecided
    r.verdict = printed - sup_c < mp50(kTightTol) ? Verdict::holds : Verdict::loose;
  }
  r.evidence = fmt::format(
      "{} samples, no counterexample on either side{}; tight constant C(eps/delta) in "
      "[{:.6f}, {:.6f}): min at eps = delta, sup phi^(-5/2) = {:.10f} as eps/delta -> 0 or inf, "
      "against the printed {}; stable form = printed form at 50 digits on {} samples",
      r.samples, r.verdict == Verdict::fails ? " NOT (see witness)" : "",
      to_double(rows[kHalfDecades].C), to_double(sup_c), to_double(limit), opt.bound_factor,
      form_points(r));
  if (r.verdict == Verdict::fails) {
    r.evidence = failure_text(r, fmt::format("bound x {}", opt.bound_factor)) +
                 fmt::format("; sup C = {:.10f}", to_double(sup_c));
  }
  if (r.verdict == Verdict::loose) {
    r.findings.push_back(
        {"Lemma 7",
         fmt::format("(18) holds but its bound is loose by a factor {:.4g}: gap < C eps delta / "
                     "sqrt(eps^2 + delta^2) with the tight C = sup_rho C(rho) = {} (computed at 50 "
                     "digits, phi^(-5/2) = {} in the limit eps/delta -> 0 or inf), against the "
                     "printed {}",
                     to_double(printed / sup_c), digits(sup_c, 12), digits(limit, 12),
                     opt.bound_factor),
         r.evidence});
  }
  return r;
}

void register_lemma7_claims(Registry& reg) {
  reg.add({"lemma7.bound", "Lemma 7, (18)",
           "0 <= |w| - w^2 sqrt((w^2+delta^2+eps^2)/((w^2+eps^2)(w^2+delta^2))) < eps delta / "
           "sqrt(eps^2+delta^2) for w in R, delta, eps > 0",
           test_name("Lemma7.ScaledBoundIsCaught"),
           [](const RunContext& c) { return check_lemma7(c); }});
}

}  // namespace ppfxt::numeric::inequalities
