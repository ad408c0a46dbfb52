#include "numeric/claims/model_axioms.hpp"

#include <cmath>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/core.h>

namespace ppfxt::numeric {

namespace {

using proof::eval_ball;
using proof::ExprTree;

/// Bisection depth of model.funnel_open in t (2^kMaxDepth boxes at most).
constexpr int kMaxDepth = 18;
/// model.settles: the sample points t = Ts (1 - 10^-i), i = 2..kDecades.
constexpr int kDecades = 8;
/// model.settles: |d^j (K - K_settled)/dt^j| at the last point must be below this (in units
/// of the funnel width at t = 0; j-th derivatives scaled by Ts^j).
constexpr double kSettleTolerance = 1e-9;
/// model.settles: a deviation that is not below kSettleTolerance must fall by kDecayFactor from
/// t = Ts (1 - 10^-kDecayFrom) to the last point (four decades: at least linear decay).
constexpr int kDecayFrom = 4;
constexpr double kDecayFactor = 1e-3;
/// model.barrier_limits: s = width 2^-k for k in kBarrierExponents (Arb reaches 2^-4000, far
/// below the doubles, where a slowly diverging s^-1/7 is already 2^571); |z1| must grow
/// (over its last three points) past kBarrierLarge times (1 + |z1|) at the middle of the funnel.
constexpr int kBarrierExponents[] = {1, 4, 16, 64, 256, 1000, 4000};
constexpr double kBarrierLarge = 1e3;
/// model.eta1_positive: grid points in t on [0, Ts] (and one after) and in e1 across the funnel.
constexpr int kGridT = 64;
constexpr int kGridE = 64;
/// The test every claim of this file names.
constexpr const char* kTest = "tests/app/cmd_model_test.cpp:ModelCheck.*";

std::vector<Ball> point(const AxiomModel& m, bool midpoints) {
  std::vector<Ball> v;
  for (const Ball& b : m.values) v.push_back(midpoints ? Ball(b.midpoint()) : b);
  v.resize(m.parameters.size() + 4, Ball(0));
  return v;
}

std::string mid(const Ball& b) { return b.midpoint_str(10); }

ClaimResult initial_inside(const AxiomModel& m) {
  const ModelVar ix{m.parameters.size()};
  std::vector<Ball> v = point(m, false);
  v[ix.t()] = Ball(0);
  const Ball& e0 = m.values[m.initial];
  const Ball kl = eval_ball(m.lower, v), ku = eval_ball(m.upper, v);
  ClaimResult r;
  r.samples = 1;
  r.worst = {{"K_l(0)", kl.str(12)}, {"K_u(0)", ku.str(12)}, {"e1(0)", e0.str(12)}};
  if (kl < e0 && e0 < ku) {
    r.verdict = Verdict::certified;
    r.evidence = fmt::format("K_l(0) = {} < e1(0) = {} < K_u(0) = {} (Arb, over [values])", mid(kl),
                             mid(e0), mid(ku));
  } else if (kl >= e0 || e0 >= ku) {
    r.verdict = Verdict::fails;
    r.witness = r.worst;
    r.evidence = fmt::format("e1(0) = {} is not inside (K_l(0), K_u(0)) = ({}, {})", mid(e0),
                             mid(kl), mid(ku));
  } else {
    r.verdict = Verdict::undecided;
    r.evidence = "the balls of K_l(0), e1(0), K_u(0) overlap over [values]";
  }
  return r;
}

ClaimResult funnel_open(const AxiomModel& m) {
  const ModelVar ix{m.parameters.size()};
  const std::vector<Ball> v0 = point(m, false);
  const Ball Ts = m.values[m.settling];
  const double end = Ts.lower() * (1 - kTailFraction);
  ClaimResult r;
  const Ball gap_inf = eval_ball(m.upper_settled, v0) - eval_ball(m.lower_settled, v0);
  if (!gap_inf.certainly_positive()) {
    r.verdict =
        gap_inf.certainly_positive() || !(gap_inf <= Ball(0)) ? Verdict::undecided : Verdict::fails;
    r.witness = {{"t", ">= Ts"}, {"K_u - K_l", gap_inf.str(12)}};
    r.evidence = "the settled funnel K_u - K_l = " + mid(gap_inf) + " is not > 0";
    return r;
  }
  // Boxes [a, b] in t; a box is done when K_u - K_l is certainly > 0 on it.
  struct Box {
    double a, b;
    int depth;
  };
  std::vector<Box> todo{{0.0, end, 0}};
  std::uint64_t boxes = 0;
  while (!todo.empty()) {
    const Box bx = todo.back();
    todo.pop_back();
    ++boxes;
    std::vector<Ball> v = v0;
    v[ix.t()] = Ball::interval(bx.a, bx.b);
    const Ball gap = eval_ball(m.upper, v) - eval_ball(m.lower, v);
    if (gap.certainly_positive()) continue;
    // A point where the gap is certainly <= 0 at the midpoint values is the witness.
    const double tm = 0.5 * (bx.a + bx.b);
    std::vector<Ball> p = point(m, true);
    p[ix.t()] = Ball(tm);
    const Ball gm = eval_ball(m.upper, p) - eval_ball(m.lower, p);
    if (gm <= Ball(0)) {
      r.verdict = Verdict::fails;
      r.samples = boxes;
      r.witness = {{"t", tm}, {"K_u - K_l", gm.str(12)}, {"values", "midpoints"}};
      r.evidence =
          fmt::format("the funnel closes: K_u - K_l = {} at t = {} (midpoint values)", mid(gm), tm);
      return r;
    }
    if (bx.depth >= kMaxDepth) {
      r.verdict = Verdict::undecided;
      r.samples = boxes;
      r.evidence = fmt::format("no enclosure K_u - K_l > 0 on t in [{}, {}] at depth {}", bx.a,
                               bx.b, kMaxDepth);
      return r;
    }
    todo.push_back({tm, bx.b, bx.depth + 1});
    todo.push_back({bx.a, tm, bx.depth + 1});
  }
  r.verdict = Verdict::certified;
  r.samples = boxes;
  r.certificate = {{"domain", fmt::format("t in [0, {}]", end)}, {"boxes", boxes}};
  r.evidence = fmt::format(
      "K_u - K_l > 0 on t in [0, Ts (1 - {})] ({} Arb boxes) and settled ({}); the tail to Ts: "
      "model.settles",
      kTailFraction, boxes, mid(gap_inf));
  return r;
}

ClaimResult settles(const AxiomModel& m) {
  const ModelVar ix{m.parameters.size()};
  std::vector<Ball> v = point(m, true);
  const double Ts = m.values[m.settling].midpoint();
  v[ix.t()] = Ball(0);
  const double width =
      std::fabs((eval_ball(m.upper, v) - eval_ball(m.lower, v)).midpoint()) + 1e-300;
  ClaimResult r;
  int order = -1;
  nlohmann::json last = nlohmann::json::object();
  for (int j = 0; j <= kMaxSettleOrder; ++j) {
    bool ok = true;
    double prev = INFINITY, worst = 0, at_from = INFINITY;
    for (int i = 2; i <= kDecades && ok; ++i) {
      v[ix.t()] = Ball(Ts * (1 - std::pow(10.0, -i)));
      double dev = 0;
      for (int side = 0; side < 2; ++side) {
        const ExprTree& k = j == 0 ? (side ? m.upper : m.lower)
                                   : (side ? m.dupper : m.dlower)[static_cast<std::size_t>(j - 1)];
        const ExprTree& ks =
            j == 0 ? (side ? m.upper_settled : m.lower_settled)
                   : (side ? m.dupper_settled : m.dlower_settled)[static_cast<std::size_t>(j - 1)];
        const Ball d = eval_ball(k, v) - eval_ball(ks, v);
        if (!d.is_finite()) {
          ok = false;
          break;
        }
        dev = std::max(dev, std::fabs(d.midpoint()) + d.radius());
      }
      dev *= std::pow(Ts, j) / width;
      ++r.samples;
      if (ok && i > 3 && dev > prev && dev > kSettleTolerance) ok = false;  // not decaying
      if (i == kDecayFrom) at_from = dev;
      prev = dev;
      worst = dev;
    }
    // Converged: below the tolerance, or decaying by kDecayFactor over the last decades.
    const bool decays = worst <= kSettleTolerance || worst <= kDecayFactor * at_from;
    if (!ok || !decays) {
      last = {{"order", j}, {"scaled deviation at t = Ts (1 - 1e-8)", worst}};
      break;
    }
    order = j;
  }
  r.worst = {{"order", order}};
  if (order < 0) {
    r.verdict = Verdict::fails;
    r.witness = last;
    r.evidence = "K does not reach its settled value at Ts (" + last.dump() + ")";
  } else {
    r.verdict = Verdict::holds;
    r.tight = {{"continuous_derivative_order", order}};
    r.evidence = fmt::format(
        "K and d^j K/dt^j, j <= {}, reach the settled values at Ts (sampled at t = Ts (1 - "
        "10^-i), i = 2..{}, midpoint values){}",
        order, kDecades,
        order < kMaxSettleOrder ? "; order " + std::to_string(order + 1) + " does not" : "");
  }
  return r;
}

ClaimResult barrier_limits(const AxiomModel& m) {
  const ModelVar ix{m.parameters.size()};
  std::vector<Ball> v = point(m, true);
  v[ix.t()] = Ball(0);
  const Ball kl = eval_ball(m.lower, v), ku = eval_ball(m.upper, v);
  const double w = (ku - kl).midpoint();
  auto z1 = [&](const Ball& sl, const Ball& su) {
    v[ix.s_l()] = sl;
    v[ix.s_u()] = su;
    v[ix.e1()] = kl + sl;
    return eval_ball(m.barrier, v);
  };
  const double z_mid = std::fabs(z1(Ball(w / 2), Ball(w / 2)).midpoint()) + 1;
  ClaimResult r;
  double lo = 0, hi = 0, prev_lo = INFINITY, prev_hi = -INFINITY;
  bool monotone = true;
  int last = 0;
  for (int k : kBarrierExponents) {
    const Ball s = Ball(w) * pow(Ball(2), -k);
    const Ball zl = z1(s, Ball(w) - s), zu = z1(Ball(w) - s, s);
    lo = zl.is_finite() ? zl.upper() : -INFINITY;
    hi = zu.is_finite() ? zu.lower() : INFINITY;
    // Only the last points must grow (a smooth term may dominate far from the edge).
    if (k >= kBarrierExponents[std::size(kBarrierExponents) - 3]) {
      monotone = monotone && lo < prev_lo && hi > prev_hi;
    }
    prev_lo = lo;
    prev_hi = hi;
    last = k;
    ++r.samples;
  }
  r.worst = {{"z1(s_l = width 2^-" + std::to_string(last) + ")", lo},
             {"z1(s_u = width 2^-" + std::to_string(last) + ")", hi},
             {"1 + |z1| mid-funnel", z_mid}};
  if (monotone && lo < -kBarrierLarge * z_mid && hi > kBarrierLarge * z_mid) {
    r.verdict = Verdict::holds;
    r.evidence = fmt::format(
        "z1 falls monotonically to <= {:.3g} as s_l -> width 2^-{} and rises to >= {:.3g} as "
        "s_u does (t = 0, midpoint values; sampled, Arb)",
        lo, last, hi);
  } else {
    r.verdict = Verdict::fails;
    r.witness = r.worst;
    r.evidence = fmt::format(
        "z1 does not go to -inf at s_l -> 0+ and +inf at s_u -> 0+: z1 = {:.6g}, {:.6g} at "
        "width 2^-{}{}",
        lo, hi, last, monotone ? "" : " (not monotone)");
  }
  return r;
}

ClaimResult eta1_positive(const AxiomModel& m) {
  ClaimResult r;
  if (m.eta1_terms_positive) {
    r.verdict = Verdict::certified;
    r.evidence = "every term of eta1 is positive (GiNaC): " + m.eta1_symbolic;
    return r;
  }
  const ModelVar ix{m.parameters.size()};
  std::vector<Ball> v = point(m, true);
  const double Ts = m.values[m.settling].midpoint();
  double worst = INFINITY;
  nlohmann::json at;
  for (int i = 0; i <= kGridT; ++i) {
    const double t = Ts * i / kGridT * (i == kGridT ? 2.0 : 1.0) * (1 - 1e-3 * (i < kGridT));
    v[ix.t()] = Ball(t);
    const bool settled = i == kGridT;
    const Ball kl = eval_ball(settled ? m.lower_settled : m.lower, v);
    const Ball ku = eval_ball(settled ? m.upper_settled : m.upper, v);
    for (int j = 1; j < kGridE; ++j) {
      const Ball e1 = kl + (ku - kl) * Ball::ratio(j, kGridE);
      v[ix.e1()] = e1;
      v[ix.s_l()] = e1 - kl;
      v[ix.s_u()] = ku - e1;
      const Ball eta = eval_ball(m.eta1, v);
      ++r.samples;
      if (eta.midpoint() < worst) {
        worst = eta.midpoint();
        at = {{"t", t}, {"e1", e1.midpoint()}, {"eta1", eta.str(12)}};
      }
      if (eta <= Ball(0)) {
        r.verdict = Verdict::fails;
        r.witness = at;
        r.evidence = fmt::format("eta1 = {} <= 0 at t = {}, e1 = {} (midpoint values)", mid(eta), t,
                                 e1.midpoint());
        return r;
      }
    }
  }
  r.verdict = Verdict::holds;
  r.worst = at;
  r.evidence = fmt::format(
      "eta1 > 0 at {} points of the funnel (sampled, midpoint values; smallest {:.6g}); GiNaC "
      "did not show every term positive",
      r.samples, worst);
  return r;
}

}  // namespace

std::vector<ClaimSpec> model_axiom_specs(const AxiomModel& m) {
  const AxiomModel* p = &m;
  return {
      {"model.initial_inside", "model file", "K_l(0) < e1(0) < K_u(0)", kTest,
       [p](const RunContext&) { return initial_inside(*p); }},
      {"model.funnel_open", "model file", "K_l(t) < K_u(t) for all t >= 0", kTest,
       [p](const RunContext&) { return funnel_open(*p); }},
      {"model.settles", "model file",
       "K_l, K_u reach their settled values at Ts, with derivatives continuous up to order k",
       kTest, [p](const RunContext&) { return settles(*p); }},
      {"model.barrier_limits", "model file", "z1 -> -inf as s_l -> 0+ and +inf as s_u -> 0+", kTest,
       [p](const RunContext&) { return barrier_limits(*p); }},
      {"model.eta1_positive", "model file", "eta1 = dz1/de1 > 0 inside the funnel", kTest,
       [p](const RunContext&) { return eta1_positive(*p); }},
  };
}

}  // namespace ppfxt::numeric
