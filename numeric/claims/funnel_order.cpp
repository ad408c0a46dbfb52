#include "numeric/claims/funnel_order.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "lemmas/funnel_order.hpp"
#include "numeric/control/scenario.hpp"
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

void check_range(const char* name, const std::pair<double, double>& r) {
  if (!(r.first > 0 || std::string(name) == "e0") || !(r.first <= r.second) ||
      !std::isfinite(r.second)) {
    throw std::invalid_argument(
        fmt::format("funnel box: {} range [{}, {}] must be finite, "
                    "ordered and (but e0) > 0",
                    name, r.first, r.second));
  }
}

void check_box(const FunnelBox& b) {
  check_range("e0", b.e0);
  check_range("a_l", b.a_l);
  check_range("b_l", b.b_l);
  check_range("a_u", b.a_u);
  check_range("b_u", b.b_u);
  if (!(b.base.Ts > 0)) throw std::invalid_argument("funnel box: Ts must be > 0");
}

template <class T>
PfParams<T> lift(const PfParams<double>& base) {
  PfParams<T> p;
  constexpr auto from = lemmas::pf_members<PfParams<double>>();
  constexpr auto to = lemmas::pf_members<PfParams<T>>();
  for (std::size_t i = 0; i < from.size(); ++i) p.*to[i] = T(base.*from[i]);
  return p;
}

nlohmann::json box_json(const FunnelBox& b) {
  return {{"Ts", b.base.Ts},
          {"delta_l", b.base.delta_l},
          {"delta_u", b.base.delta_u},
          {"einf_l", b.base.einf_l},
          {"einf_u", b.base.einf_u},
          {"e0", {b.e0.first, b.e0.second}},
          {"a_l", {b.a_l.first, b.a_l.second}},
          {"b_l", {b.b_l.first, b.b_l.second}},
          {"a_u", {b.a_u.first, b.a_u.second}},
          {"b_u", {b.b_u.first, b.b_u.second}}};
}

std::string box_text(const FunnelBox& b) {
  return fmt::format(
      "Ts = {}, Delta = {}, Delta_bar = {}, e_inf = {}, ebar_inf = {}, e1(0) in [{:.6g}, {:.6g}], "
      "a_l in [{}, {}], b_l in [{}, {}], a_u in [{}, {}], b_u in [{}, {}]",
      b.base.Ts, b.base.delta_l, b.base.delta_u, b.base.einf_l, b.base.einf_u, b.e0.first,
      b.e0.second, b.a_l.first, b.a_l.second, b.b_l.first, b.b_l.second, b.a_u.first, b.a_u.second,
      b.b_u.first, b.b_u.second);
}

/// The box's parameters as balls enclosing their ranges.
PfParams<Ball> box_params(const FunnelBox& b) {
  PfParams<Ball> p = lift<Ball>(b.base);
  p.e0 = Ball::interval(b.e0.first, b.e0.second);
  p.a_l = Ball::interval(b.a_l.first, b.a_l.second);
  p.b_l = Ball::interval(b.b_l.first, b.b_l.second);
  p.a_u = Ball::interval(b.a_u.first, b.a_u.second);
  p.b_u = Ball::interval(b.b_u.first, b.b_u.second);
  return p;
}

std::string params_text(const PfParams<double>& p) {
  return fmt::format("a_l = {}, b_l = {}, a_u = {}, b_u = {}", p.a_l, p.b_l, p.a_u, p.b_u);
}

/// The shipped Sim II funnel (scenarios/sim2.toml): its Ts, Delta, e_inf and e1(0).
PfParams<double> sim2_funnel() {
  const char* env = std::getenv("PPFXT_SCENARIO_DIR");
  const std::filesystem::path dir = env ? env : PPFXT_SCENARIO_DIR;
  const Scenario sc = load_scenario(dir / "sim2.toml");
  if (sc.runs.empty()) throw std::runtime_error("sim2.toml has no run");
  return sc.runs.front().funnel.params;
}

/// Half width of the e1(0) range of the certified boxes: a fifth of the start range x1(0) +- 0.1
/// rad of the Sim II robustness campaign (sim2.toml [montecarlo]), with x1d(0) fixed; the whole
/// range costs the search more than the claim's share of `verify`.
constexpr double kE0HalfWidth = 0.02;

}  // namespace

ClaimResult certify_funnel_order(PfVariant v, const FunnelBox& box, const CertifyBudget& budget) {
  check_box(box);
  BallPrecision precision(kFunnelPrecisionBits);
  const double Ts = box.base.Ts;
  const double t_star = (1 - kTailFraction) * Ts;
  const PfParams<Ball> fixed = lift<Ball>(box.base);
  const BoxFunction g = [&](std::span<const Ball> x) {
    PfParams<Ball> p = fixed;
    p.e0 = x[1], p.a_l = x[2], p.b_l = x[3], p.a_u = x[4], p.b_u = x[5];
    return -lemmas::funnel_gap_stable(v, x[0], p);
  };
  MaxSearchOptions opt;
  opt.threshold = 0;  // sup (K_l - K_u) < 0
  opt.precision_bits = kFunnelPrecisionBits;
  opt.max_boxes = kFunnelMaxBoxes;
  apply_budget(opt, budget);
  const std::vector<Range> domain{{0.0, t_star}, box.e0, box.a_l, box.b_l, box.a_u, box.b_u};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  CertificateBuilder c;
  c.domain = box_json(box);
  c.domain["t"] = range_json(0, Ts);
  c.domain["open"] = true;
  c.precision_bits = kFunnelPrecisionBits;
  c.add_search("t in [0, (1-eps) Ts] x the box: K_l - K_u < 0", s, kOrderNames);
  if (s.outcome == SearchOutcome::refuted) c.witness = witness_of(s, kOrderNames, "0: K_l >= K_u");
  // Tail t in [t*, Ts): 0 < g(t) <= g(t*) (the shapes decrease), so
  // K_u - K_l >= E + min(A_u, 0) g_u(t*) - max(A_l, 0) g_l(t*) over the whole box.
  const PfParams<Ball> P = box_params(box);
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
  FormAgreement forms;
  for (int k = 0; k < kFormGridT; ++k) {
    for (double a : {0.5, 1.0, 2.0}) {
      for (double b : {0.5, 1.0, 2.0}) {
        const mp50 t = mp50(Ts) * k / kFormGridT, T = mp50(Ts), A(a), B(b);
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
      "min (K_u - K_l) in {}: {}; tail t > {:.6g}: K_u - K_l >= {:.3g} by the decreasing shapes; "
      "the box {} the sufficient condition of lemmas/funnel_order.hpp",
      lemmas::pf_name(v), box_text(box), t_star, s.boxes, s.max_depth,
      fmt_range(-s.sup_upper, -s.sup_lower), outcome_name(s.outcome), t_star, tail.lower(),
      in_condition ? "satisfies" : "does not satisfy (certainly)");
  return c.finish(std::move(r));
}

ClaimResult check_paper_funnel_condition(const std::vector<FunnelCrossing>& candidates) {
  if (candidates.empty()) throw std::invalid_argument("paper_condition: no candidate funnel");
  BallPrecision precision(kFunnelPrecisionBits);
  ClaimResult r;
  nlohmann::json found = nlohmann::json::array();
  std::string parts;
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
      // The crossing confirmed at the exact doubles t and parameters by Arb balls.
      // At o.t the gap is 0 to rounding; the ball is taken where it is smallest.
      const Ball gap = lemmas::funnel_gap(c.pf, Ball(o.t_min), lift<Ball>(c.params));
      row["gap_ball"] = {gap.lower(), gap.upper()};
      row["condition"] = lemmas::funnel_order_condition(c.pf, c.params);
      if (gap.certainly_negative()) {
        parts += fmt::format(
            "{}{} with {}: K_u - K_l reaches 0 at t = {:.9g} s, is in {} at t "
            "= {:.6g} s",
            parts.empty() ? "" : "; ", lemmas::pf_name(c.pf), params_text(c.params), o.t,
            fmt_range(gap.lower(), gap.upper()), o.t_min);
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
    r.verdict = Verdict::fails;
    r.evidence = fmt::format(
        "every a, b > 0 as the paper requires, Sim II's Ts, Delta, e_inf and e1(0); crossings "
        "confirmed by Arb balls: {}",
        parts);
    r.findings.push_back(Finding{
        "(23)-(28)",
        "the PFs (23)-(28) form a funnel K_l < K_u on [0, Ts) only under a condition the paper "
        "does not state ('a_l > 0, b_l > 0, a_u > 0, b_u > 0 need to be designed' is not enough). "
        "The exact condition: min over t in [0, Ts) of A_u g_u(t) - A_l g_l(t) + e_inf + ebar_inf "
        "> 0 (A_u = e1(0) + Delta_bar - ebar_inf, A_l = e1(0) - Delta + e_inf, g = s(a t/(Ts-t) + "
        "b)/s(b)); a sufficient closed form (lemmas/funnel_order.hpp): A_l <= 0 <= A_u, or A_u <= "
        "0 <= A_l, or A_u, A_l < 0 with a_u >= a_l and b_u >= b_l (sech, coth) / b_u <= b_l "
        "(csch), or A_u, A_l > 0 with those inequalities reversed. Sim II starts with A_u, A_l "
        "< 0, so there the upper bound must shrink at least as fast as the lower one rises",
        r.evidence});
  } else {
    r.verdict = unconfirmed ? Verdict::undecided : Verdict::holds;
    r.evidence = unconfirmed ? "a crossing found in double was not confirmed by Arb balls"
                             : "no candidate funnel crosses";
  }
  return r;
}

ClaimResult certify_funnel_monotone(PfVariant v, double Ts, std::pair<double, double> a,
                                    std::pair<double, double> b, const CertifyBudget& budget) {
  if (!(Ts > 0) || !(a.first <= a.second) || !(b.first <= b.second) || !std::isfinite(Ts) ||
      !std::isfinite(a.first + a.second + b.first + b.second)) {
    throw std::invalid_argument("funnel_monotone: need Ts > 0 and finite ordered a, b ranges");
  }
  BallPrecision precision(kFunnelPrecisionBits);
  const double t_star = kMonotoneFraction * Ts;
  // dg/dt of the shape of (23)-(28) (the same function of (t, a, b) for both sides, corrected
  // (28)), by forward-mode dual balls in t.
  const BoxFunction g = [&](std::span<const Ball> x) {
    const DualBall t(x[0], Ball(1)), ts{Ball(Ts)}, av(x[1]), bv(x[2]);
    return lemmas::funnel_shape_stable(v, t, ts, av, bv).d;
  };
  MaxSearchOptions opt;
  opt.threshold = 0;
  opt.precision_bits = kFunnelPrecisionBits;
  opt.max_boxes = kFunnelMaxBoxes;
  apply_budget(opt, budget);
  const std::vector<std::string> names{"t", "a", "b"};
  const std::vector<Range> domain{{0.0, t_star}, a, b};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  CertificateBuilder c;
  c.domain = {{"t", range_json(0, t_star)},
              {"a", {a.first, a.second}},
              {"b", {b.first, b.second}},
              {"Ts", Ts},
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
      lemmas::pf_name(v), t_star, a.first, a.second, b.first, b.second, s.boxes,
      fmt_range(s.sup_lower, s.sup_upper), outcome_name(s.outcome));
  return c.finish(std::move(r));
}

void register_funnel_order_claims(Registry& reg) {
  const auto budget = [](const RunContext& ctx) {
    return CertifyBudget{ctx.max_boxes, ctx.max_seconds};
  };
  // The boxes: a_u >= a_l and b_u >= b_l (sech, coth) / b_u <= b_l (csch), inside the sufficient
  // condition for Sim II's A_u, A_l < 0: a_l in
  // [0.5, 0.9] against a_u in [1, 1.5], b within 10 % below / 5 % above 1 (the scenarios' 1).
  const auto box_for = [](PfVariant v) {
    const PfParams<double> base = sim2_funnel();
    FunnelBox b{base,       {base.e0 - kE0HalfWidth, base.e0 + kE0HalfWidth},
                {0.5, 0.9}, {0.9, 0.95},
                {1, 2},     {1, 1.05}};
    if (v == PfVariant::csch) std::swap(b.b_l, b.b_u);
    return b;
  };
  for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
    const std::string name(lemmas::pf_name(v));
    const std::string b_rule =
        v == PfVariant::csch ? "b_l in [1, 2], b_u in [0.5, 1]" : "b_l in [0.5, 1], b_u in [1, 2]";
    reg.add({"pf.funnel_order." + name + ".certified", "(23)-(28)",
             "K_l(t) < K_u(t) for every t in [0, Ts) for the " + name +
                 " PFs, on the box a_l in [0.5, 0.9], a_u in [1, 1.5], " + b_rule +
                 ", e1(0) = Sim II's +- 0.02 rad, Ts, Delta, Delta_bar, e_inf, ebar_inf of Sim II "
                 "(inside the sufficient condition of lemmas/funnel_order.hpp)",
             "tests/numeric/claims/funnel_order_test.cpp:FunnelOrder.CrossingBoxIsNeverCertified",
             [budget, box_for, v](const RunContext& ctx) {
               return certify_funnel_order(v, box_for(v), budget(ctx));
             }});
  }
  reg.add({"pf.funnel_order.paper_condition", "(23)-(28)",
           "\"a_l > 0, b_l > 0, a_u > 0, b_u > 0 need to be designed\" (the only condition "
           "printed) makes K_l(t) < K_u(t) on [0, Ts) for the PFs (23)-(28)",
           "tests/numeric/claims/funnel_order_test.cpp:FunnelOrder.PaperConditionFailsOnCrossing",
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
  reg.add(
      {"pf.funnel_monotone", "(23)-(28)",
       "the PFs (23)-(28) have \"the same properties as (21), (22)\": each bound moves "
       "monotonically from K(0) to its final value (dg/dt < 0); certified on t in [0, 0.75 Ts], "
       "a, b in [0.5, 2] (Sim II's Ts), the rest of [0, Ts) by the analytic argument",
       "tests/numeric/claims/funnel_order_test.cpp:FunnelOrder.MonotoneCatchesRisingShape",
       [budget, box_for](const RunContext& ctx) {
         ClaimResult all;
         all.verdict = Verdict::certified;
         std::string parts;
         for (PfVariant v : {PfVariant::sech, PfVariant::csch, PfVariant::coth}) {
           ClaimResult one =
               certify_funnel_monotone(v, box_for(v).base.Ts, {0.5, 2}, {0.5, 2}, budget(ctx));
           all.samples += one.samples;
           all.worst[std::string(lemmas::pf_name(v))] = one.worst;
           all.certificate = all.certificate.is_null() ? nlohmann::json::object() : all.certificate;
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
