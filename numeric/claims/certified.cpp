#include "numeric/claims/certified.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/claims/all_claims.hpp"
#include "numeric/proof/certificate.hpp"
#include "numeric/proof/dual_ball.hpp"
#include "numeric/proof/form_agreement.hpp"

namespace ppfxt::numeric {

namespace {
using detail::DualBall;

/// Grid of the 50-digit stable-vs-printed check: x = 10^(k/4), k = -32..32 (1e-8 .. 1e8).
constexpr int kFormGridQuarterDecades = 32;

/// A Lemma 8 form against its printed expression at 50 digits on that grid (dv = 1, v > 0; the
/// scale of the printed difference is |v|).
template <class Stable, class Printed>
FormAgreement lemma8_form_check(const Stable& stable, const Printed& printed) {
  FormAgreement forms;
  for (int k = -kFormGridQuarterDecades; k <= kFormGridQuarterDecades; ++k) {
    const mp50 v = pow(mp50(10), mp50(k) / 4);
    forms.add(stable(v), printed(v), v, [&] {
      return nlohmann::json{{"v", static_cast<double>(v)}, {"delta_v", 1}};
    });
  }
  return forms;
}

/// The certificate of a Lemma 8 bound: the domain (v real, dv > 0, open), the search on v in
/// [0, V] and, if it refuted, its witness (a point ball above `bound_text`).
CertificateBuilder lemma8_certificate(const MaxSearchResult& s, long precision_bits,
                                      const std::string& bound_text) {
  CertificateBuilder c;
  c.domain = {
      {"v", range_json(-HUGE_VAL, HUGE_VAL)}, {"delta_v", range_json(0, HUGE_VAL)}, {"open", true}};
  c.precision_bits = precision_bits;
  c.add_search("v in [0, V]", s, {"v"});
  if (s.outcome == SearchOutcome::refuted) c.witness = witness_of(s, {"v"}, bound_text);
  return c;
}

}  // namespace

ClaimResult certify_lemma8_sqrt_bound(long num, long den, double v_max,
                                      const CertifyBudget& budget) {
  // sup enclosure width: 1e-11 gives the supremum to 10 significant digits.
  constexpr double kSupTolerance = 1e-11;
  constexpr long kPrecisionBits = 128;
  if (!(num > 0 && den > 0 && v_max > 1)) {
    throw std::invalid_argument("certify_lemma8_sqrt_bound: need num, den > 0 and V > 1");
  }
  BallPrecision precision(kPrecisionBits);
  const Ball bound = Ball::ratio(num, den);
  MaxSearchOptions opt;
  // num/den is not a double: certify below its lower end, refute above its upper end.
  opt.threshold = bound.lower();
  opt.refute_threshold = bound.upper();
  opt.sup_tolerance = kSupTolerance;
  opt.precision_bits = kPrecisionBits;
  apply_budget(opt, budget);
  // Nonnegativity (the left inequality) is analytic, not searched: the cancellation-free form is
  // |v| x / (1 + sqrt(1 - x)) with 0 < x = dv^4/(v^4 + v^2 dv^2 + dv^4) <= 1, a product of
  // nonnegative factors, zero only at v = 0.
  const auto gap = [](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    return lemmas::lemma8_sqrt_gap(v, T(1));
  };
  const BoxFunction g = [&](std::span<const Ball> x) { return mean_value_enclosure(gap, x[0]); };
  const std::vector<Range> domain{{0.0, v_max}};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  CertificateBuilder c = lemma8_certificate(s, kPrecisionBits, "num/den");
  // Tail v >= V: x = 1/(v^4 + v^2 + 1) <= 1/v^4 and 1 + sqrt(1 - x) >= 1, so
  // gap(v) <= v x <= 1/v^3 <= 1/V^3, below the bound and below what the search reached.
  const Ball tail = Ball(1) / pow(Ball(v_max), 3);
  if (!(tail < bound && tail.upper() < s.sup_lower)) {
    c.left.push_back({"tail v > V: 1/V^3 not below the bound", {{"tail_bound", tail.upper()}}});
  }
  const FormAgreement forms = lemma8_form_check(
      [](const mp50& v) { return lemmas::lemma8_sqrt_gap(v, mp50(1)); },
      [](const mp50& v) { return lemmas::lemma8_sqrt_gap_as_printed(v, mp50(1)); });
  c.add_form_check(forms);
  c.enclosure = nlohmann::json::array({s.sup_lower, s.sup_upper});
  ClaimResult r;
  fill_search(r, s, {"v"});
  r.worst["tail_bound_v_ge_V"] = tail.upper();
  r.worst["V"] = v_max;
  r.worst["stable_vs_printed_mp50"] = forms.json();
  r.tight = nlohmann::json{{"sup_lower", s.sup_lower},
                           {"sup_upper", s.sup_upper},
                           {"argmax_v", s.argmax.empty() ? 0.0 : s.argmax[0]},
                           {"printed", fmt::format("{}/{}", num, den)}};
  r.evidence = fmt::format(
      "dv = 1 by homogeneity; B&B on v in [0, {}] ({} boxes, depth {}): sup gap in {} vs {}/{}: "
      "{}; v > {}: gap <= 1/v^3 <= {:.3g}; v < 0 by evenness; gap >= 0 as a product of "
      "nonnegative factors; stable form = printed form at 50 digits on {} points",
      v_max, s.boxes, s.max_depth, fmt_range(s.sup_lower, s.sup_upper), num, den,
      outcome_name(s.outcome), v_max, tail.upper(), forms.points());
  return c.finish(std::move(r));
}

ClaimResult certify_lemma8_atan_bound(const std::string& factor, double v_max,
                                      const CertifyBudget& budget) {
  constexpr long kPrecisionBits = 128;
  // Doublings of V at which the tail is probed for a counterexample when a bound below 2/pi is
  // claimed: the gap reaches (2/pi)(1 - 1/(3 v^2)) at v, so 2^60 V covers any factor below 1 by
  // more than 1e-30.
  constexpr int kTailProbes = 60;
  if (!(v_max > 1)) throw std::invalid_argument("certify_lemma8_atan_bound: need V > 1");
  BallPrecision precision(kPrecisionBits);
  const Ball two_over_pi = Ball(2) / Ball::pi();
  const Ball f = Ball::from_string(factor);
  if (!f.certainly_positive()) {
    throw std::invalid_argument("certify_lemma8_atan_bound: factor must be > 0, got " + factor);
  }
  const Ball bound = two_over_pi * f;
  MaxSearchOptions opt;
  opt.threshold = bound.lower();
  opt.refute_threshold = bound.upper();
  opt.precision_bits = kPrecisionBits;
  apply_budget(opt, budget);
  const BoxFunction g = [&](std::span<const Ball> x) {
    const Ball& v = x[0];
    // A box reaching v = 0: 0 <= (2/pi) v atan(1/v) <= v (atan <= pi/2), so [0, hi] encloses it.
    if (!(v.lower() > 0)) return Ball::interval(0, v.upper());
    return lemmas::lemma8_atan_gap(v, Ball(1));
  };
  const std::vector<Range> domain{{0.0, v_max}};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  CertificateBuilder c = lemma8_certificate(s, kPrecisionBits, "factor (2/pi)");
  // Tail v >= V: atan(y) <= y - y^3/3 + y^5/5 for y = 1/v > 0, so
  //   gap(v) = (2/pi) v atan(1/v) <= (2/pi) (1 - 1/(3 v^2) + 1/(5 v^4)) < (2/pi)
  // whenever 5 v^2 > 3; it is below factor (2/pi) for every v >= V when factor >= 1.
  const Ball vv(v_max);
  const bool tail_below_2_over_pi = (Ball(5) * vv * vv - 3).certainly_positive();
  const bool tail_closed = tail_below_2_over_pi && f >= Ball(1);
  if (!tail_closed && c.witness.is_null()) {
    // The gap tends to 2/pi: probe the tail for a point ball certainly above the bound.
    for (int k = 1; k <= kTailProbes && c.witness.is_null(); ++k) {
      const Ball v = Ball(v_max) * pow(Ball(2), k);
      const Ball gap = lemmas::lemma8_atan_gap(v, Ball(1));
      if (gap > bound) {
        c.witness = {{"point", {{"v", v.midpoint()}, {"delta_v", 1}}},
                     {"value_lower_bound", gap.lower()},
                     {"note", "Arb ball at a tail point lies certainly above factor (2/pi)"}};
      }
    }
    if (c.witness.is_null()) {
      c.left.push_back({"tail v > V: the bound factor (2/pi) is not shown above the gap there",
                        {{"factor", factor}}});
    }
  }
  // sup = 2/pi exactly: the gap stays below 2/pi and gap(v) >= (2/pi)(1 - 1/(3 v^2)).
  const Ball far(1e6);
  const Ball approach = two_over_pi * (Ball(1) - Ball(1) / (3 * far * far));
  const FormAgreement forms = lemma8_form_check(
      [](const mp50& v) { return lemmas::lemma8_atan_gap(v, mp50(1)); },
      [](const mp50& v) { return lemmas::lemma8_atan_gap_as_printed(v, mp50(1)); });
  c.add_form_check(forms);
  c.enclosure = nlohmann::json::array({approach.lower(), two_over_pi.upper()});
  ClaimResult r;
  fill_search(r, s, {"v"});
  r.worst["V"] = v_max;
  r.worst["stable_vs_printed_mp50"] = forms.json();
  r.tight = nlohmann::json{{"sup", two_over_pi.midpoint()},
                           {"attained", false},
                           {"approach", "gap(v) >= (2/pi)(1 - 1/(3 v^2)) -> 2/pi as v -> inf"}};
  r.evidence = fmt::format(
      "dv = 1 by homogeneity; B&B on v in [0, {}] ({} boxes): gap < {} (2/pi): {}; v > {}: "
      "atan(y) <= y - y^3/3 + y^5/5 gives gap < 2/pi (5 V^2 - 3 > 0 checked in Ball){}; sup 2/pi "
      "approached as v -> inf, not attained; stable form = printed form at 50 digits on {} points",
      v_max, s.boxes, factor, outcome_name(s.outcome), v_max,
      tail_closed ? "" : ", which does not close the tail for this factor", forms.points());
  return c.finish(std::move(r));
}

ClaimResult certify_lemma7_bound(const std::string& factor, double rho_split,
                                 const CertifyBudget& budget) {
  if (!(rho_split > 0 && rho_split <= 1)) {
    throw std::invalid_argument("certify_lemma7_bound: need 0 < rho_split <= 1");
  }
  constexpr long kPrecisionBits = 128;
  // t range [0, T]; for t >= T the ratio is below sqrt(1 + rho^2)/T <= sqrt(2)/T (rho <= 1).
  constexpr double kTMax = 16;
  BallPrecision precision(kPrecisionBits);
  const Ball f = Ball::from_string(factor);
  if (!f.certainly_positive()) {
    throw std::invalid_argument("certify_lemma7_bound: factor must be > 0, got " + factor);
  }
  MaxSearchOptions opt;
  opt.threshold = f.lower();
  opt.refute_threshold = f.upper();
  opt.precision_bits = kPrecisionBits;
  // The supremum of the ratio (~0.30, the printed bound is loose by a factor ~3) to 1e-2: the
  // plain ball evaluation converges only linearly in the box width on this 2-D domain.
  opt.sup_tolerance = 1e-2;
  opt.max_boxes = 400'000;
  apply_budget(opt, budget);
  const Ball ln10 = log(Ball(10));
  const BoxFunction g = [&](std::span<const Ball> x) {
    // x[0] = t = w/eps, x[1] = s = log10(rho); delta = 1, eps = rho.
    const Ball eps = exp(x[1] * ln10);
    const Ball w = eps * x[0];
    return lemmas::lemma7_gap(w, Ball(1), eps) / lemmas::lemma7_bound(Ball(1), eps);
  };
  // The 2-D search starts at or below rho_split (log10 rounded outward in Arb), so that with the
  // rho < rho_split bound below no rho in (0, 1] is left out.
  const std::vector<Range> domain{{0.0, kTMax}, {(log(Ball(rho_split)) / ln10).lower(), 0.0}};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  CertificateBuilder c;
  c.domain = {{"w", range_json(-HUGE_VAL, HUGE_VAL)},
              {"delta", range_json(0, HUGE_VAL)},
              {"eps", range_json(0, HUGE_VAL)},
              {"open", true}};
  c.precision_bits = kPrecisionBits;
  c.add_search("t in [0, T] x log10 rho in [log10 rho_split, 0]", s, {"t", "log10_rho"});
  if (s.outcome == SearchOutcome::refuted) {
    c.witness = witness_of(s, {"t", "log10_rho"}, "factor eps delta / sqrt(eps^2 + delta^2)");
    // The same point in the claim's own variables (delta = 1, eps = 10^s, w = eps t), inside
    // the stated domain w real, delta, eps > 0.
    const double eps = std::pow(10.0, s.argmax[1]);
    c.witness["point_w_delta_eps"] = {
        {"w", eps * s.argmax[0]},
        {"delta", 1},
        {"eps", eps},
        {"note", "rounded to double; the ball was at (t, log10_rho)"}};
  }
  // Tail t >= T: x = 1/((1+t^2)(1+rho^2 t^2)) <= 1/t^2 and the ratio is
  // t sqrt(1+rho^2) x / (1 + sqrt(1-x)) <= sqrt(1+rho^2)/t <= sqrt(2)/T.
  const Ball tail = sqrt(Ball(2)) / Ball(kTMax);
  if (!(tail < f)) c.left.push_back({"tail t > T of the 2-D search", {{"tail", tail.upper()}}});
  // rho < rho_split: x <= x0 = 1/(1+t^2) and x/(1 + sqrt(1-x)) increases with x, so the ratio is
  // at most sqrt(1 + rho^2) g(t), g(t) = t x0/(1 + sqrt(1 - x0)) = t/((1+t^2)(1 + t/sqrt(1+t^2)))
  // (sup g = phi^(-5/2) = 0.3003 at sinh(2 asinh t) = 2); g(t) <= 1/t for the tail.
  const Ball lift = sqrt(Ball(1) + Ball(rho_split) * Ball(rho_split));
  MaxSearchOptions opt0 = opt;
  const Ball threshold0 = f / lift;
  // g is an upper bound, not the claim: a point of g above the threshold only means that this
  // argument does not close rho < rho_split (undecided), so the search stops there.
  opt0.threshold = threshold0.lower();
  opt0.refute_threshold = threshold0.lower();
  opt0.sup_tolerance = opt.sup_tolerance;  // so the claim's enclosure is as narrow as the 2-D one
  const BoxFunction g0 = [](std::span<const Ball> x) {
    const Ball& t = x[0];
    const Ball one_t2 = Ball(1) + t * t;
    return t / (one_t2 * (Ball(1) + t / sqrt(one_t2)));
  };
  const std::vector<Range> domain0{{0.0, kTMax}};
  MaxSearchResult s0;
  if (c.witness.is_null()) {
    s0 = maximize_below(g0, domain0, opt0);
    if (s0.outcome == SearchOutcome::refuted) {
      c.left.push_back(
          {"rho < rho_split: sqrt(1 + rho_split^2) g(t) reaches the bound, so this "
           "argument does not close rho -> 0",
           {{"sup_g_lower", s0.sup_lower}, {"threshold", threshold0.lower()}}});
    }
    c.add_search("rho < rho_split: sqrt(1 + rho_split^2) g(t), t in [0, T]", s0, {"t"});
    if (!(Ball(1) / Ball(kTMax) < threshold0)) {
      c.left.push_back({"tail t > T of the rho -> 0 bound", {{"tail", 1 / kTMax}}});
    }
  }
  FormAgreement forms;
  for (int k = -kFormGridQuarterDecades; k <= kFormGridQuarterDecades; k += 2) {
    for (int j = -8; j <= 8; j += 4) {
      const mp50 w = pow(mp50(10), mp50(k) / 4), eps = pow(mp50(10), mp50(j) / 2);
      forms.add(lemmas::lemma7_gap(w, mp50(1), eps), lemmas::lemma7_gap_as_printed(w, mp50(1), eps),
                w, [&] {
                  return nlohmann::json{{"w", static_cast<double>(w)},
                                        {"delta", 1},
                                        {"eps", static_cast<double>(eps)}};
                });
    }
  }
  c.add_form_check(forms);
  // The ratio sup over all rho: at least what the 2-D search reached, at most the larger upper
  // end of the two searches.
  c.enclosure = nlohmann::json::array(
      {s.sup_lower, std::max(s.sup_upper, (Ball(s0.sup_upper) * lift).upper())});
  ClaimResult r;
  fill_search(r, s, {"t", "log10_rho"});
  r.worst["tail_bound_t_ge_T"] = tail.upper();
  r.worst["rho_below_split_sup_g_upper"] = s0.sup_upper;
  r.worst["stable_vs_printed_mp50"] = forms.json();
  r.tight = nlohmann::json{{"sup_ratio_lower", s.sup_lower},
                           {"sup_ratio_upper", c.enclosure[1]},
                           {"printed_ratio", factor}};
  r.evidence = fmt::format(
      "delta = 1 (homogeneous), rho = eps/delta in (0, 1] (symmetry eps <-> delta), w = eps t; "
      "B&B on t in [0, {}] x log10 rho in [{:g}, 0] ({} boxes, depth {}): sup gap/bound in {} vs "
      "{}: {}; rho < {:g}: ratio <= sqrt(1 + rho^2) g(t), sup g < {:.6g} ({} boxes): {}; t > {}: "
      "ratio <= sqrt(2)/t; w < 0 by evenness; gap >= 0 as |w| x/(1 + sqrt(1-x)), 0 < x <= 1; "
      "stable form = printed form at 50 digits on {} points",
      kTMax, std::log10(rho_split), s.boxes, s.max_depth, fmt_range(s.sup_lower, s.sup_upper),
      factor, outcome_name(s.outcome), rho_split, s0.sup_upper, s0.boxes, outcome_name(s0.outcome),
      kTMax, forms.points());
  return c.finish(std::move(r));
}

namespace {

/// An exact decimal of the Remark 1 box as a Ball (throws std::invalid_argument naming it).
Ball box_end(const std::string& name, const std::string& text) {
  try {
    return Ball::from_string(text);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("certify_remark1: " + name + " = '" + text + "' is not a number");
  }
}

}  // namespace

ClaimResult certify_remark1(const Remark1Box& box, const std::string& t2_factor,
                            const CertifyBudget& budget) {
  constexpr long kPrecisionBits = 64;  // boxes, not digits, limit the enclosures here
  BallPrecision precision(kPrecisionBits);
  const Ball p_lo = box_end("p_lo", box.p_lo), p_hi = box_end("p_hi", box.p_hi);
  const Ball q_lo = box_end("q_lo", box.q_lo), q_hi = box_end("q_hi", box.q_hi);
  const Ball tau_lo = box_end("tau_lo", box.tau_lo), tau_hi = box_end("tau_hi", box.tau_hi);
  const Ball s_lo = box_end("log10_mu_ratio_lo", box.log10_mu_ratio_lo);
  const Ball s_hi = box_end("log10_mu_ratio_hi", box.log10_mu_ratio_hi);
  const Ball t2f = box_end("t2_factor", t2_factor);
  if (!(p_lo.certainly_positive() && p_lo <= p_hi && p_hi < Ball(1) && q_lo > Ball(1) &&
        q_lo <= q_hi && tau_lo.certainly_positive() && tau_lo <= tau_hi && tau_hi < Ball(1) &&
        s_lo <= s_hi && t2f.certainly_positive())) {
    throw std::invalid_argument(
        "certify_remark1: need 0 < p_lo <= p_hi < 1 < q_lo <= q_hi, 0 < tau_lo <= tau_hi < 1, "
        "log10_mu_ratio_lo <= log10_mu_ratio_hi and t2_factor > 0");
  }
  MaxSearchOptions opt;
  opt.threshold = 0;
  opt.precision_bits = kPrecisionBits;
  opt.max_boxes = 1'000'000;
  apply_budget(opt, budget);
  const Ball ln10 = log(Ball(10));
  // Two reductions, both exact (and checked in certify_test on sample points):
  // (a) With mu2 = 1, mu1 = r, u = q - p (so 1 - p = l u, q - 1 = (1 - l) u):
  //       E6/T2 = G tau^l r^l / (1/l + r/(1-l)),  E7/T2 = G tau^(1-l) r^l / (1/l + r/(1-l)),
  //     G = Gamma(l) Gamma(1-l): T1/T2 depends on (p, q) only through l = (1-p)/(q-p). The
  //     (p, q) box maps onto l in [(1-p_hi)/(q_hi-p_hi), (1-p_lo)/(q_lo-p_lo)] (l decreases in
  //     p and in q); the search runs on that l range with u = 1 (p = 1 - l, q = 2 - l).
  // (b) Both ratios increase with tau (tau^l, tau^(1-l), 0 < l < 1): the supremum over
  //     tau in [tau_lo, tau_hi] is at tau_hi.
  // The l range and the log10 l domain are rounded outward from the exact box (Arb balls).
  const Ball l_lo = (Ball(1) - p_hi) / (q_hi - p_hi);
  const Ball l_hi = (Ball(1) - p_lo) / (q_lo - p_lo);
  const Range log10_l{(log(l_lo) / ln10).lower(), (log(l_hi) / ln10).upper()};
  const Range log10_mu{s_lo.lower(), s_hi.upper()};
  // T1/T2 - 1 at (log10 l, log10(mu1/mu2)); mu2 = 1, mu3 = 0 (T1, T2 do not read mu3).
  const auto ratio_minus_one = [&](const auto& lam, const auto& s10) {
    using T = std::decay_t<decltype(lam)>;
    const T ln10_t(ln10);
    const T l = exp(lam * ln10_t);
    const lemmas::SettlingParams<T> s{T(1) - l, T(2) - l, exp(s10 * ln10_t), T(1), T(0), T(tau_hi)};
    const T t1 = lemmas::settling_time_lemma1(s);
    const T t2 = lemmas::settling_time_classical(s) * T(t2f);
    return t1 / t2 - T(1);  // T1 < T2  <=>  T1/T2 - 1 < 0
  };
  const BoxFunction g = [&](std::span<const Ball> x) {
    const Ball plain = ratio_minus_one(x[0], x[1]);
    if (x[0].is_exact() && x[1].is_exact()) return plain;
    // Mean-value form: g(m) + dg/dx0 (X0 - m0) + dg/dx1 (X1 - m1), slopes over the box.
    const Ball m0(x[0].midpoint()), m1(x[1].midpoint());
    const Ball at_mid = ratio_minus_one(m0, m1);
    const Ball d0 = ratio_minus_one(DualBall(x[0], Ball(1)), DualBall(x[1], Ball(0))).d;
    const Ball d1 = ratio_minus_one(DualBall(x[0], Ball(0)), DualBall(x[1], Ball(1))).d;
    const Ball mvf = at_mid + d0 * (x[0] - m0) + d1 * (x[1] - m1);
    return mvf.is_finite() && mvf.upper() < plain.upper() ? mvf : plain;
  };
  const std::vector<Range> domain{log10_l, log10_mu};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  CertificateBuilder c;
  c.domain = {{"p", {box.p_lo, box.p_hi}},
              {"q", {box.q_lo, box.q_hi}},
              {"tau", {box.tau_lo, box.tau_hi}},
              {"log10_mu1_over_mu2", {box.log10_mu_ratio_lo, box.log10_mu_ratio_hi}},
              {"mu2", "any > 0 (homogeneity)"},
              {"open", false}};
  c.precision_bits = kPrecisionBits;
  c.add_search("log10 l x log10(mu1/mu2) at tau = tau_hi", s, {"log10_l", "log10_mu1_over_mu2"});
  ClaimResult r;
  fill_search(r, s, {"log10_l", "log10_mu1_over_mu2"});
  const double l_star = s.argmax.empty() ? 0 : std::pow(10.0, s.argmax[0]);
  r.worst["argmax"]["l"] = l_star;
  if (s.outcome == SearchOutcome::refuted) {
    // A witness in the box's own coordinates: (p, q) inside the box with (1-p)/(q-p) = l, tau the
    // exact tau_hi, and T1 >= T2 re-evaluated there in Ball from those exact doubles.
    const Ball l(l_star), mu1(std::pow(10.0, s.argmax[1]));
    std::optional<std::pair<double, double>> pq;
    for (const Ball& p : {p_hi, p_lo}) {  // q = p + (1 - p)/l
      const double pd = p.midpoint();
      const double qd = (Ball(pd) + (Ball(1) - Ball(pd)) / l).midpoint();
      if (!pq && Ball(pd) >= p_lo && Ball(pd) <= p_hi && Ball(qd) >= q_lo && Ball(qd) <= q_hi) {
        pq = {{pd, qd}};
      }
    }
    for (const Ball& q : {q_lo, q_hi}) {  // p = (1 - l q)/(1 - l)
      const double qd = q.midpoint();
      const double pd = ((Ball(1) - l * Ball(qd)) / (Ball(1) - l)).midpoint();
      if (!pq && Ball(pd) >= p_lo && Ball(pd) <= p_hi && Ball(qd) >= q_lo && Ball(qd) <= q_hi) {
        pq = {{pd, qd}};
      }
    }
    if (pq) {
      const lemmas::SettlingParams<Ball> at{Ball(pq->first), Ball(pq->second), mu1,
                                            Ball(1),         Ball(0),          tau_hi};
      const Ball t1 = lemmas::settling_time_lemma1(at);
      const Ball t2 = lemmas::settling_time_classical(at) * t2f;
      if (t1 >= t2) {
        c.witness = {{"point",
                      {{"p", pq->first},
                       {"q", pq->second},
                       {"tau", box.tau_hi},
                       {"mu1_over_mu2", mu1.midpoint()}}},
                     {"T1_lower", t1.lower()},
                     {"T2_upper", t2.upper()},
                     {"note", "Arb balls at this point of the box: T1 >= T2 certainly"}};
      }
    }
    if (c.witness.is_null()) {
      c.left.push_back(
          {"a refuting point of the search has no confirmed preimage in the box", {{"l", l_star}}});
    }
  }
  c.enclosure = nlohmann::json::array({1 + s.sup_lower, 1 + s.sup_upper});
  r.tight = nlohmann::json{{"max_T1_over_T2_lower", 1 + s.sup_lower},
                           {"max_T1_over_T2_upper", 1 + s.sup_upper},
                           {"min_T2_over_T1_lower", 1 / (1 + s.sup_upper)}};
  r.evidence = fmt::format(
      "mu2 = 1 (T1/T2 depends on mu1/mu2 only), T1/T2 depends on (p, q) only through "
      "l = (1-p)/(q-p) and increases with tau; box p in [{}, {}], q in [{}, {}], tau in [{}, {}], "
      "log10(mu1/mu2) in [{}, {}] (exact decimals as Arb balls) -> B&B on log10 l in "
      "[{:.9g}, {:.9g}] x log10(mu1/mu2) at tau = {}: {} boxes, depth {}, max T1/T2 in {}: {}",
      box.p_lo, box.p_hi, box.q_lo, box.q_hi, box.tau_lo, box.tau_hi, box.log10_mu_ratio_lo,
      box.log10_mu_ratio_hi, log10_l.first, log10_l.second, box.tau_hi, s.boxes, s.max_depth,
      fmt_range(1 + s.sup_lower, 1 + s.sup_upper), outcome_name(s.outcome));
  return c.finish(std::move(r));
}

void register_certified_claims(Registry& reg) {
  const auto budget = [](const RunContext& ctx) {
    return CertifyBudget{ctx.max_boxes, ctx.max_seconds};
  };
  reg.add({"lemma8.sqrt_bound.certified", "Lemma 8, (19)",
           "0 <= |v| - v^2 sqrt((v^2 + dv^2)/(v^4 + v^2 dv^2 + dv^4)) < 0.2576 dv for all real v",
           "tests/numeric/claims/certified_test.cpp:Certify.Lemma8SqrtBound",
           [budget](const RunContext& ctx) {
             return certify_lemma8_sqrt_bound(lemmas::kLemma8PrintedConstantNum,
                                              lemmas::kLemma8PrintedConstantDen, 4, budget(ctx));
           }});
  reg.add({"lemma8.atan_bound.certified", "Lemma 8, (20)",
           "0 <= |v| - (2/pi) v atan(v/dv) < (2/pi) dv for all real v",
           "tests/numeric/claims/certified_test.cpp:Certify.Lemma8AtanBound",
           [budget](const RunContext& ctx) {
             return certify_lemma8_atan_bound("1", 10, budget(ctx));
           }});
  reg.add(
      {"lemma7.bound.certified", "Lemma 7, (18)",
       "0 <= |w| - w^2 sqrt((w^2+delta^2+eps^2)/((w^2+eps^2)(w^2+delta^2))) < eps delta / "
       "sqrt(eps^2+delta^2) for all real w and delta, eps > 0",
       "tests/numeric/claims/certified_test.cpp:Certify.Lemma7Bound",
       [budget](const RunContext& ctx) { return certify_lemma7_bound("1", 1e-3, budget(ctx)); }});
  reg.add({"remark1.t1_lt_t2.certified", "Remark 1, (8)",
           "T1 < T2, here on p in [0.05, 0.95], q in [1.05, 20], tau in [0.05, 0.95], mu1/mu2 in "
           "[1e-3, 1e3]",
           "tests/numeric/claims/certified_test.cpp:Certify.Remark1T1BelowT2",
           [budget](const RunContext& ctx) { return certify_remark1({}, "1", budget(ctx)); }});
}

}  // namespace ppfxt::numeric
