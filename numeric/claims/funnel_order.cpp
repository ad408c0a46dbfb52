#include "numeric/claims/funnel_order.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lemmas/funnel_order.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/shipped_scenarios.hpp"
#include "numeric/proof/ball.hpp"
#include "numeric/proof/branch_and_bound.hpp"
#include "numeric/proof/dual_ball.hpp"
#include "numeric/proof/form_agreement.hpp"

namespace ppfxt::numeric {

namespace {

using detail::DualBall;
using lemmas::PfParams;
using lemmas::PfSide;
using lemmas::PfVariant;

/// Working precision of the funnel searches: the margins are >= 1e-3 of the funnel's scale, so
/// 64 bits (19 digits) leave every enclosure far tighter than needed and keep the search cheap.
constexpr long kFunnelPrecisionBits = 64;
/// The search covers t in [0, (1 - kTailFraction) Ts]; beyond it the shapes are below
/// s(b + 9 a)/s(b) (about e^(-4.5) for a >= 1/2), and the decreasing shapes close the tail with
/// one ball evaluation at (1 - kTailFraction) Ts.
constexpr double kTailFraction = 0.1;
/// The monotonicity search covers t in [0, kMonotoneFraction Ts]: beyond it dg/dt is below 1e-6
/// and its ball enclosure on a box no longer resolves the sign cheaply; the analytic argument
/// (s' < 0, argument increasing) covers all of [0, Ts).
constexpr double kMonotoneFraction = 0.75;
/// Box budget of one funnel search when the run sets none (a few tenths of a second).
constexpr std::uint64_t kFunnelMaxBoxes = 200'000;
/// Points in t of the 50-digit check of the stable shape against the printed one.
constexpr int kFormGridT = 16;

const std::vector<std::string> kOrderNames{"t", "e0", "a_l", "b_l", "a_u", "b_u"};

/// Significant digits of a double's shortest form up to which it is taken for that decimal: a
/// decimal of at most DBL_DIG = 15 digits survives the trip through a double, so its shortest
/// form is the decimal itself.
constexpr int kRecoverableDigits = std::numeric_limits<double>::digits10;
/// Digits of the exact decimal expansion of a double (the longest, a subnormal's, has 767
/// significant digits); glibc's printf prints them exactly.
constexpr int kExactDoubleDigits = 767;
/// Decimals after the point of the e1(0) range of a certified box (outward from e0 -+ width).
constexpr int kE0Decimals = 4;
/// Significant digits of a crossing's witness time: the time printed is the time evaluated.
constexpr int kWitnessTimeDigits = 9;

int significant_digits(const std::string& text) {
  int n = 0;
  bool leading = true;
  for (char ch : text) {
    if (ch == 'e' || ch == 'E') break;
    if (ch < '0' || ch > '9') continue;
    if (leading && ch == '0') continue;
    leading = false;
    ++n;
  }
  return n;
}

Ball ball_of(const Decimal& d) { return Ball::from_string(d.text); }
Ball ball_of(const DecimalRange& r) { return Ball::hull(ball_of(r.lo), ball_of(r.hi)); }

/// The range searched in double: outward from the decimal ends, so it contains the decimal box.
Range search_range(const DecimalRange& r) { return {ball_of(r.lo).lower(), ball_of(r.hi).upper()}; }

void check_range(const char* name, const DecimalRange& r) {
  const Ball lo = ball_of(r.lo), hi = ball_of(r.hi);
  const bool positive = std::string(name) == "e0" || lo.certainly_positive();
  if (!positive || !(lo <= hi) || !lo.is_finite() || !hi.is_finite()) {
    throw std::invalid_argument(
        fmt::format("funnel box: {} range [{}, {}] must be finite, "
                    "ordered and (but e0) > 0",
                    name, r.lo.text, r.hi.text));
  }
}

void check_box(const FunnelBox& b) {
  check_range("e0", b.e0);
  check_range("a_l", b.shape.a_l);
  check_range("b_l", b.shape.b_l);
  check_range("a_u", b.shape.a_u);
  check_range("b_u", b.shape.b_u);
  if (!ball_of(b.base.Ts).certainly_positive()) {
    throw std::invalid_argument("funnel box: Ts = " + b.base.Ts.text + " must be > 0");
  }
}

/// A funnel given in doubles as balls of the decimals they stand for (decimal_of).
PfParams<Ball> decimal_balls(const PfParams<double>& base) {
  PfParams<Ball> p;
  constexpr auto from = lemmas::pf_members<PfParams<double>>();
  constexpr auto to = lemmas::pf_members<PfParams<Ball>>();
  for (std::size_t i = 0; i < from.size(); ++i) p.*to[i] = ball_of(decimal_of(base.*from[i]));
  return p;
}

nlohmann::json range_json(const DecimalRange& r) { return {r.lo.text, r.hi.text}; }

nlohmann::json box_json(const FunnelBox& b) {
  return {{"Ts", b.base.Ts.text},           {"delta_l", b.base.delta_l.text},
          {"delta_u", b.base.delta_u.text}, {"einf_l", b.base.einf_l.text},
          {"einf_u", b.base.einf_u.text},   {"e0", range_json(b.e0)},
          {"a_l", range_json(b.shape.a_l)}, {"b_l", range_json(b.shape.b_l)},
          {"a_u", range_json(b.shape.a_u)}, {"b_u", range_json(b.shape.b_u)}};
}

std::string params_text(const PfParams<double>& p) {
  return fmt::format("a_l = {}, b_l = {}, a_u = {}, b_u = {}", decimal_of(p.a_l).text,
                     decimal_of(p.b_l).text, decimal_of(p.a_u).text, decimal_of(p.b_u).text);
}

/// The shipped Sim II funnel (scenarios/sim2.toml): its Ts, Delta, e_inf and e1(0).
PfParams<double> sim2_funnel() {
  const std::filesystem::path dir = shipped_scenario_dir();
  const Scenario sc = load_scenario(dir / "sim2.toml");
  if (sc.runs.empty()) throw std::runtime_error("sim2.toml has no run");
  return sc.runs.front().funnel.params;
}

/// The shape ranges of the certified boxes: a_u >= a_l and b_u >= b_l (sech, coth) / b_u <= b_l
/// (csch), inside the sufficient condition for Sim II's A_u, A_l < 0: a_l in [0.5, 0.9] against
/// a_u in [1, 2], b within 10 % below / 5 % above 1 (the scenarios' 1).
const FunnelShapeBox kCertifiedShapes{
    {{"0.5"}, {"0.9"}}, {{"0.9"}, {"0.95"}}, {{"1"}, {"2"}}, {{"1"}, {"1.05"}}};

/// Half width of the e1(0) range of the certified boxes: a fifth of the start range x1(0) +- 0.1
/// rad of the Sim II robustness campaign (sim2.toml [montecarlo]), with x1d(0) fixed; the whole
/// range costs the search more than the claim's share of `verify`.
const Decimal kE0HalfWidth{"0.02"};

/// The ranges of a and b of pf.funnel_monotone.
const DecimalRange kMonotoneA{{"0.5"}, {"2"}}, kMonotoneB{{"0.5"}, {"2"}};

/// The largest (down) or smallest (up) decimal of `step` (a power of ten, `decimals` after the
/// point: "%.*f") below / above the ball x, checked by balls.
Decimal decimal_bound(const Ball& x, double step, int decimals, bool up) {
  const auto text = [&](double v) { return Decimal{fmt::format("{:.{}f}", v, decimals)}; };
  Decimal d = text(up ? std::ceil(x.upper() / step) * step : std::floor(x.lower() / step) * step);
  while (!(up ? ball_of(d) >= x : ball_of(d) <= x)) {
    d = text(std::stod(d.text) + (up ? step : -step));
  }
  return d;
}

/// The smallest range of kE0Decimals decimals containing the ball x (outward, checked by balls).
DecimalRange decimal_hull(const Ball& x) {
  const double step = std::pow(10.0, -kE0Decimals);
  return {decimal_bound(x, step, kE0Decimals, false), decimal_bound(x, step, kE0Decimals, true)};
}

/// Significant digits of the printed bounds of the evidence (rounded outward).
constexpr int kPrintedDigits = 6;

/// x rounded outward (down for a lower bound, up for an upper one) to kPrintedDigits significant
/// digits: a printed bound is a bound.
std::string printed_bound(double x, bool up) {
  if (x == 0 || !std::isfinite(x)) return fmt::format("{}", x);
  const int e = static_cast<int>(std::floor(std::log10(std::abs(x))));
  const int decimals = std::max(0, kPrintedDigits - 1 - e);
  return decimal_bound(Ball(x), std::pow(10.0, -decimals), decimals, up).text;
}

std::string printed_range(double lo, double hi) {
  return "[" + printed_bound(lo, false) + ", " + printed_bound(hi, true) + "]";
}

/// "A_u in [lo, hi] (< 0), A_l in [lo, hi] (< 0): ...": the amplitudes A_u = e1(0) + Delta_bar -
/// ebar_inf, A_l = e1(0) - Delta + e_inf of `p` in balls, and the case of the sufficient
/// condition of lemmas/funnel_order.hpp their signs select.
std::string amplitude_case(const PfParams<Ball>& p) {
  const Ball Au = lemmas::funnel_amplitude(PfSide::upper, p);
  const Ball Al = lemmas::funnel_amplitude(PfSide::lower, p);
  const auto sign = [](const Ball& x) {
    return x.certainly_negative() ? "< 0" : x.certainly_positive() ? "> 0" : "sign not decided";
  };
  const std::string values =
      fmt::format("A_u in {} ({}), A_l in {} ({})", printed_range(Au.lower(), Au.upper()), sign(Au),
                  printed_range(Al.lower(), Al.upper()), sign(Al));
  if (Au.certainly_negative() && Al.certainly_negative()) {
    return values +
           ": both < 0, the case where the sufficient form asks a_u >= a_l and b_u >= b_l (sech, "
           "coth) / b_u <= b_l (csch), the upper bound shrinking at least as fast as the lower "
           "one rises";
  }
  if (Au.certainly_positive() && Al.certainly_positive()) {
    return values +
           ": both > 0, the case where the sufficient form asks a_u <= a_l and b_u <= b_l (sech, "
           "coth) / b_u >= b_l (csch)";
  }
  if ((Au.certainly_positive() && Al.certainly_negative()) ||
      (Au.certainly_negative() && Al.certainly_positive())) {
    return values + ": of opposite signs, the case where the sufficient form holds for all a, b";
  }
  return values + ": signs not decided by the balls, no case of the sufficient form selected";
}

}  // namespace

Decimal decimal_of(double v) {
  const std::string shortest = fmt::format("{}", v);
  if (significant_digits(shortest) <= kRecoverableDigits) return {shortest};
  char buf[kExactDoubleDigits + 32];
  std::snprintf(buf, sizeof buf, "%.*e", kExactDoubleDigits, v);
  std::string t(buf);
  const std::size_t e = t.find('e');
  std::string mant = t.substr(0, e);
  while (!mant.empty() && mant.back() == '0') mant.pop_back();
  if (!mant.empty() && mant.back() == '.') mant.pop_back();
  return {mant + t.substr(e)};
}

FunnelFixed funnel_fixed(const PfParams<double>& p) {
  return {decimal_of(p.Ts), decimal_of(p.delta_l), decimal_of(p.delta_u), decimal_of(p.einf_l),
          decimal_of(p.einf_u)};
}

PfParams<Ball> funnel_box_balls(const FunnelBox& b) {
  PfParams<Ball> p;
  p.Ts = ball_of(b.base.Ts);
  p.delta_l = ball_of(b.base.delta_l);
  p.delta_u = ball_of(b.base.delta_u);
  p.einf_l = ball_of(b.base.einf_l);
  p.einf_u = ball_of(b.base.einf_u);
  p.e0 = ball_of(b.e0);
  p.a_l = ball_of(b.shape.a_l);
  p.b_l = ball_of(b.shape.b_l);
  p.a_u = ball_of(b.shape.a_u);
  p.b_u = ball_of(b.shape.b_u);
  return p;
}

std::string shape_box_text(const FunnelShapeBox& b) {
  const auto r = [](const DecimalRange& x) {
    return fmt::format("[{}, {}]", x.lo.text, x.hi.text);
  };
  return fmt::format("a_l in {}, b_l in {}, a_u in {}, b_u in {}", r(b.a_l), r(b.b_l), r(b.a_u),
                     r(b.b_u));
}

std::string funnel_box_text(const FunnelBox& b) {
  return fmt::format(
      "Ts = {}, Delta = {}, Delta_bar = {}, e_inf = {}, ebar_inf = {}, e1(0) in [{}, {}], {}",
      b.base.Ts.text, b.base.delta_l.text, b.base.delta_u.text, b.base.einf_l.text,
      b.base.einf_u.text, b.e0.lo.text, b.e0.hi.text, shape_box_text(b.shape));
}

FunnelShapeBox certified_shape_box(PfVariant v) {
  FunnelShapeBox b = kCertifiedShapes;
  if (v == PfVariant::csch) std::swap(b.b_l, b.b_u);
  return b;
}

Decimal certified_e0_half_width() { return kE0HalfWidth; }

FunnelBox certified_box(PfVariant v, const PfParams<double>& funnel) {
  BallPrecision precision(kFunnelPrecisionBits);
  const Ball w = ball_of(kE0HalfWidth);
  const Ball e0(funnel.e0);
  return {funnel_fixed(funnel), decimal_hull(Ball::hull(e0 - w, e0 + w)), certified_shape_box(v)};
}

ClaimResult certify_funnel_order(PfVariant v, const FunnelBox& box, const CertifyBudget& budget) {
  BallPrecision precision(kFunnelPrecisionBits);
  check_box(box);
  const PfParams<Ball> P = funnel_box_balls(box);
  // The search ends at a double t* < Ts; the tail [t*, Ts) is closed from g(t*) below.
  const double t_star = (Ball(1 - kTailFraction) * P.Ts).midpoint();
  if (!(Ball(t_star) < P.Ts)) throw std::logic_error("funnel box: (1 - eps) Ts is not below Ts");
  const BoxFunction g = [&](std::span<const Ball> x) {
    PfParams<Ball> p = P;
    p.e0 = x[1], p.a_l = x[2], p.b_l = x[3], p.a_u = x[4], p.b_u = x[5];
    return -lemmas::funnel_gap_stable(v, x[0], p);
  };
  MaxSearchOptions opt;
  opt.threshold = 0;  // sup (K_l - K_u) < 0
  opt.precision_bits = kFunnelPrecisionBits;
  opt.max_boxes = kFunnelMaxBoxes;
  apply_budget(opt, budget);
  const std::vector<Range> domain{{0.0, t_star},
                                  search_range(box.e0),
                                  search_range(box.shape.a_l),
                                  search_range(box.shape.b_l),
                                  search_range(box.shape.a_u),
                                  search_range(box.shape.b_u)};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  CertificateBuilder c;
  c.domain = box_json(box);
  c.domain["t"] = {"0", box.base.Ts.text};
  c.domain["open"] = true;
  c.precision_bits = kFunnelPrecisionBits;
  c.add_search("t in [0, (1-eps) Ts] x the box: K_l - K_u < 0", s, kOrderNames);
  if (s.outcome == SearchOutcome::refuted) c.witness = witness_of(s, kOrderNames, "0: K_l >= K_u");
  // Tail t in [t*, Ts): 0 < g(t) <= g(t*) (the shapes decrease), so
  // K_u - K_l >= E + min(A_u, 0) g_u(t*) - max(A_l, 0) g_l(t*) over the whole box.
  const Ball ts(t_star);
  const Ball Au = lemmas::funnel_amplitude(PfSide::upper, P);
  const Ball Al = lemmas::funnel_amplitude(PfSide::lower, P);
  const Ball tail = P.einf_l + P.einf_u +
                    min(Au, Ball(0)) * lemmas::funnel_shape_stable(v, ts, P.Ts, P.a_u, P.b_u) -
                    max(Al, Ball(0)) * lemmas::funnel_shape_stable(v, ts, P.Ts, P.a_l, P.b_l);
  if (!tail.certainly_positive()) {
    c.left.push_back({"tail t in [(1-eps) Ts, Ts): the bound from g(t*) is not > 0",
                      {{"tail_lower", tail.lower()}}});
  }
  // The stable form searched against the printed (23)-(28) at 50 digits: t = Ts k/16, a, b in
  // {1/2, 1, 2}.
  const mp50 T(box.base.Ts.text);
  FormAgreement forms;
  for (int k = 0; k < kFormGridT; ++k) {
    for (double a : {0.5, 1.0, 2.0}) {
      for (double b : {0.5, 1.0, 2.0}) {
        const mp50 t = T * k / kFormGridT, A(a), B(b);
        const mp50 printed = lemmas::pf_shape_pre(v, t, T, A, B, B);
        forms.add(lemmas::funnel_shape_stable(v, t, T, A, B), printed, abs(printed), [&] {
          return nlohmann::json{{"t", static_cast<double>(t)}, {"a", a}, {"b", b}};
        });
      }
    }
  }
  c.add_form_check(forms);
  const bool in_condition = lemmas::funnel_order_condition(v, P);
  ClaimResult r;
  fill_search(r, s, kOrderNames);
  r.samples = s.boxes;
  r.worst["min_gap_Ku_minus_Kl"] = {-s.sup_upper, -s.sup_lower};
  r.worst["tail_lower_bound"] = tail.lower();
  r.worst["box_satisfies_funnel_order_condition"] = in_condition;
  c.enclosure = nlohmann::json::array({-s.sup_upper, -s.sup_lower});
  r.evidence = fmt::format(
      "{} (23)-(28), {}: Arb B&B on t in [0, {:.6g}] x the box ({} boxes, depth {}): "
      "min (K_u - K_l) in {}: {}; tail t > {:.6g}: K_u - K_l >= {} by the decreasing shapes; "
      "the box {} the sufficient condition of lemmas/funnel_order.hpp",
      lemmas::pf_name(v), funnel_box_text(box), t_star, s.boxes, s.max_depth,
      printed_range(-s.sup_upper, -s.sup_lower), outcome_name(s.outcome), t_star,
      printed_bound(tail.lower(), false),
      in_condition ? "satisfies" : "does not satisfy (certainly)");
  return c.finish(std::move(r));
}

ClaimResult check_paper_funnel_condition(const std::vector<FunnelCrossing>& candidates) {
  if (candidates.empty()) throw std::invalid_argument("paper_condition: no candidate funnel");
  BallPrecision precision(kFunnelPrecisionBits);
  ClaimResult r;
  nlohmann::json found = nlohmann::json::array();
  std::string parts;
  std::vector<std::string> amplitudes;  // amplitude_case of the confirmed crossings, distinct
  bool unconfirmed = false;
  for (const auto& c : candidates) {
    lemmas::validate_pf(c.params, c.pf);  // every parameter the PF reads is > 0 (the paper's rule)
    const lemmas::FunnelOrder o = lemmas::funnel_order(c.pf, c.params);
    ++r.samples;
    nlohmann::json row{
        {"pf", lemmas::pf_name(c.pf)},
        {"e0", c.params.e0},
        {"Ts", c.params.Ts},
        {"delta_l", c.params.delta_l},
        {"delta_u", c.params.delta_u},
        {"einf_l", c.params.einf_l},
        {"einf_u", c.params.einf_u},
        {"a_l", c.params.a_l},
        {"b_l", c.params.b_l},
        {"a_u", c.params.a_u},
        {"b_u", c.params.b_u},
        {"outcome", o.outcome == lemmas::FunnelOrder::Outcome::crosses   ? "crosses"
                    : o.outcome == lemmas::FunnelOrder::Outcome::ordered ? "ordered"
                                                                         : "unresolved"},
        {"t", o.t},
        {"gap_double", o.gap}};
    if (o.outcome == lemmas::FunnelOrder::Outcome::crosses) {
      // The crossing confirmed by Arb balls at the printed time (o.t_min, where the gap found in
      // double is smallest, to kWitnessTimeDigits digits) with the parameters' decimals. At o.t
      // the gap is 0 to rounding.
      const Decimal t_text{fmt::format("{:.{}g}", o.t_min, kWitnessTimeDigits)};
      const Ball gap = lemmas::funnel_gap(c.pf, ball_of(t_text), decimal_balls(c.params));
      row["t_witness"] = t_text.text;
      row["gap_ball"] = {gap.lower(), gap.upper()};
      row["condition"] = lemmas::funnel_order_condition(c.pf, c.params);
      // The sufficient condition in balls of the decimals: true = proven for the candidate.
      const bool condition = lemmas::funnel_order_condition(c.pf, decimal_balls(c.params));
      row["condition_ball"] = condition;
      if (gap.certainly_negative()) {
        parts += fmt::format(
            "{}{} with {}: K_u - K_l reaches 0 at t = {:.9g} s, is in {} at t "
            "= {} s; the sufficient condition of lemmas/funnel_order.hpp evaluates to {} there",
            parts.empty() ? "" : "; ", lemmas::pf_name(c.pf), params_text(c.params), o.t,
            printed_range(gap.lower(), gap.upper()), t_text.text,
            condition ? "true (proven in balls)" : "false (not proven in balls)");
        const std::string amp = amplitude_case(decimal_balls(c.params));
        if (std::find(amplitudes.begin(), amplitudes.end(), amp) == amplitudes.end()) {
          amplitudes.push_back(amp);
        }
        if (r.witness.is_null()) r.witness = nlohmann::json::array();
        r.witness.push_back(row);
      } else {
        unconfirmed = true;
      }
    }
    found.push_back(row);
  }
  r.worst["candidates"] = found;
  if (!r.witness.is_null()) {
    // The paper says a, b "need to be designed" and never that every a, b > 0 works: a crossing
    // shows that a condition is needed, which the paper does not state (not that it is wrong).
    r.verdict = Verdict::unstated;
    r.evidence = fmt::format(
        "every a, b > 0 as the paper requires, Sim II's Ts, Delta, e_inf and e1(0); crossings "
        "confirmed by Arb balls: {}",
        parts);
    std::string amplitude_list;
    for (const auto& a : amplitudes) amplitude_list += (amplitude_list.empty() ? "" : "; ") + a;
    r.findings.push_back(Finding{
        "(23)-(28)",
        "the PFs (23)-(28) form a funnel K_l < K_u on [0, Ts) only under a condition on a_l, b_l, "
        "a_u, b_u that the paper leaves unstated: it says they 'need to be designed' and names "
        "no rule beyond > 0, and a, b > 0 alone admit crossing funnels (the evidence). "
        "The exact condition: min over t in [0, Ts) of A_u g_u(t) - A_l g_l(t) + e_inf + ebar_inf "
        "> 0 (A_u = e1(0) + Delta_bar - ebar_inf, A_l = e1(0) - Delta + e_inf, g = s(a t/(Ts-t) + "
        "b)/s(b)); a sufficient closed form (lemmas/funnel_order.hpp): A_l <= 0 <= A_u, or A_u <= "
        "0 <= A_l, or A_u, A_l < 0 with a_u >= a_l and b_u >= b_l (sech, coth) / b_u <= b_l "
        "(csch), or A_u, A_l > 0 with those inequalities reversed. The crossing candidates "
        "(Arb balls of their decimals): " +
            amplitude_list,
        r.evidence});
  } else {
    r.verdict = unconfirmed ? Verdict::undecided : Verdict::holds;
    r.evidence = unconfirmed ? "a crossing found in double was not confirmed by Arb balls"
                             : "no candidate funnel crosses";
  }
  return r;
}

ClaimResult certify_funnel_monotone(PfVariant v, const Decimal& Ts_text, const DecimalRange& a,
                                    const DecimalRange& b, const CertifyBudget& budget) {
  BallPrecision precision(kFunnelPrecisionBits);
  const Ball Ts = ball_of(Ts_text);
  const auto ordered = [](const DecimalRange& r) {
    const Ball lo = ball_of(r.lo), hi = ball_of(r.hi);
    return lo.is_finite() && hi.is_finite() && lo <= hi;
  };
  if (!Ts.certainly_positive() || !Ts.is_finite() || !ordered(a) || !ordered(b)) {
    throw std::invalid_argument("funnel_monotone: need Ts > 0 and finite ordered a, b ranges");
  }
  // t in [0, kMonotoneFraction Ts], the end rounded up so that the search covers it.
  const double t_star = (Ball(kMonotoneFraction) * Ts).upper();
  // dg/dt of the shape of (23)-(28) (the same function of (t, a, b) for both sides, corrected
  // (28)), by forward-mode dual balls in t.
  const BoxFunction g = [&](std::span<const Ball> x) {
    const DualBall t(x[0], Ball(1)), ts{Ts}, av(x[1]), bv(x[2]);
    return lemmas::funnel_shape_stable(v, t, ts, av, bv).d;
  };
  MaxSearchOptions opt;
  opt.threshold = 0;
  opt.precision_bits = kFunnelPrecisionBits;
  opt.max_boxes = kFunnelMaxBoxes;
  apply_budget(opt, budget);
  const std::vector<std::string> names{"t", "a", "b"};
  const std::vector<Range> domain{{0.0, t_star}, search_range(a), search_range(b)};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  CertificateBuilder c;
  c.domain = {{"t", range_json(0, t_star)},
              {"a", range_json(a)},
              {"b", range_json(b)},
              {"Ts", Ts_text.text},
              {"open", false}};
  c.precision_bits = kFunnelPrecisionBits;
  c.add_search("dg/dt < 0 on t x a x b", s, names);
  if (s.outcome == SearchOutcome::refuted) c.witness = witness_of(s, names, "0: dg/dt >= 0");
  ClaimResult r;
  fill_search(r, s, names);
  r.samples = s.boxes;
  r.evidence = fmt::format(
      "{}: dg/dt by dual Arb balls, B&B on t in [0, {:.6g}] x a in [{}, {}] x b in [{}, {}] "
      "({} boxes): sup dg/dt in {}: {}; for t beyond, s' < 0 on (0, inf) (s' = -sech tanh, "
      "-csch coth, -csch^2) with the argument increasing in t; so K moves monotonically from "
      "K(0) to K_inf (dK/dt = A dg/dt)",
      lemmas::pf_name(v), t_star, a.lo.text, a.hi.text, b.lo.text, b.hi.text, s.boxes,
      printed_range(s.sup_lower, s.sup_upper), outcome_name(s.outcome));
  return c.finish(std::move(r));
}

void register_funnel_order_claims(Registry& reg) {
  const auto budget = [](const RunContext& ctx) {
    return CertifyBudget{ctx.max_boxes, ctx.max_seconds};
  };
  for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
    const std::string name(lemmas::pf_name(v));
    reg.add({"pf.funnel_order." + name + ".certified", "(23)-(28)",
             "K_l(t) < K_u(t) for every t in [0, Ts) for the " + name + " PFs, on the box " +
                 shape_box_text(certified_shape_box(v)) + ", e1(0) within " +
                 certified_e0_half_width().text +
                 " rad of Sim II's, Ts, Delta, Delta_bar, e_inf, ebar_inf of Sim II "
                 "(scenarios/sim2.toml)",
             "tests/numeric/claims/funnel_order_test.cpp:FunnelOrder.CrossingBoxIsNeverCertified",
             [budget, v](const RunContext& ctx) {
               return certify_funnel_order(v, certified_box(v, sim2_funnel()), budget(ctx));
             }});
  }
  reg.add(
      {"pf.funnel_order.paper_condition", "(23)-(28)",
       "\"a_l > 0, b_l > 0, a_u > 0, b_u > 0 need to be designed\" (the only condition "
       "printed) makes K_l(t) < K_u(t) on [0, Ts) for the PFs (23)-(28)",
       "tests/numeric/claims/funnel_order_test.cpp:FunnelOrder.PaperConditionIsUnstatedOnCrossing",
       [](const RunContext&) {
         // The lower PF rising twice as fast as the upper one shrinks (a_l = 2 a_u), the
         // rest Sim II's: the smallest factor-2 departure from a_l = a_u, which never
         // crosses (the header's convex-combination case).
         std::vector<FunnelCrossing> cands;
         for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
           PfParams<double> p = sim2_funnel();
           p.a_l = 2, p.b_l = 1, p.a_u = 1, p.b_u = 1;
           cands.push_back({v, p});
         }
         return check_paper_funnel_condition(cands);
       }});
  reg.add({"pf.funnel_monotone", "(23)-(28)",
           "the PFs (23)-(28) have \"the same properties as (21), (22)\": each bound moves "
           "monotonically from K(0) to its final value (dg/dt < 0); certified on t in [0, " +
               fmt::format("{}", kMonotoneFraction) + " Ts], a in [" + kMonotoneA.lo.text + ", " +
               kMonotoneA.hi.text + "], b in [" + kMonotoneB.lo.text + ", " + kMonotoneB.hi.text +
               "] (Sim II's Ts), the rest of [0, Ts) by the analytic argument",
           "tests/numeric/claims/funnel_order_test.cpp:FunnelOrder.MonotoneCatchesRisingShape",
           [budget](const RunContext& ctx) {
             ClaimResult all;
             all.verdict = Verdict::certified;
             std::string parts;
             for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
               ClaimResult one = certify_funnel_monotone(v, decimal_of(sim2_funnel().Ts),
                                                         kMonotoneA, kMonotoneB, budget(ctx));
               all.samples += one.samples;
               all.worst[std::string(lemmas::pf_name(v))] = one.worst;
               all.certificate =
                   all.certificate.is_null() ? nlohmann::json::object() : all.certificate;
               all.certificate[std::string(lemmas::pf_name(v))] = one.certificate;
               parts += (parts.empty() ? "" : "; ") + one.evidence;
               const Verdict ov = decided(one.verdict, "pf.funnel_monotone");
               if (ov == Verdict::fails) {
                 all.verdict = Verdict::fails;
                 all.witness = one.witness;
               } else if (ov == Verdict::undecided && all.verdict != Verdict::fails) {
                 all.verdict = Verdict::undecided;
               }
             }
             all.evidence = parts;
             return all;
           }});
}

}  // namespace ppfxt::numeric
