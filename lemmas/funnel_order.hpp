// clang-format off
// The funnel of (21)-(28) is a funnel only if K_l(t) < K_u(t) on [0, Ts); the paper states only
// a_l, b_l, a_u, b_u > 0. Write every PF as K(t) = A g(t) + K_inf with the shape
//   g(t) = s(a t/(Ts - t) + b) / s(b),  s = sech (23)/(24), csch (25)/(26), coth - 1 (27)/(28),
// (exp (21)/(22): g = (Ts - t)/Ts exp(1 - Ts/(Ts - t)), the same for both sides), so
//   K_u(t) - K_l(t) = A_u g_u(t) - A_l g_l(t) + E,
//   A_u = e1(0) + Delta_bar - ebar_inf,  A_l = e1(0) - Delta + e_inf,  E = e_inf + ebar_inf,
// with K_u - K_l = Delta + Delta_bar at t = 0 and E for t >= Ts. Each g decreases strictly from
// g(0) to 0 (s is strictly decreasing on (0, inf): s' = -sech tanh, -csch coth, -csch^2; its
// argument increases with t), so each bound moves monotonically to its final value.
// g decreases with a (all three) and with b for sech and coth-1 (d/db log g = tanh b - tanh(b+y),
// resp. 2/(1-e^(-2(b+y))) - 2/(1-e^(-2b)), both < 0), but increases with b for csch
// (d/db log g = coth b - coth(b+y) > 0), y = a t/(Ts - t).
// Sufficient condition for K_l < K_u on [0, Ts) (funnel_order_condition), each case a one-line
// bound with u = g_u, l = g_l in (0, 1]:
//   A_l <= 0 <= A_u:                         K_u - K_l >= E > 0;
//   A_u <= 0 <= A_l:                         K_u - K_l >= E - |A_u| - A_l = Delta + Delta_bar > 0;
//   A_u, A_l > 0 and g_u >= g_l on [0, Ts):  K_u - K_l >= (A_u - A_l) l + E
//                                                      = (Delta + Delta_bar) l + E (1 - l) > 0;
//   A_u, A_l < 0 and g_u <= g_l on [0, Ts):  the same bound with u for l.
// and g_u <= g_l holds when a_u >= a_l and b_u >= b_l (sech, coth) / b_u <= b_l (csch); g_u >= g_l
// with the inequalities reversed; exp always has g_u = g_l. The condition is not necessary: the
// exact test is funnel_order (below), which finds min_t (K_u - K_l) by bisection on [0, Ts] with
// the enclosure given by the monotone shapes: on [t0, t1], g in [g(t1), g(t0)].
// clang-format on
// Templates over T (double, mp50, Ball). Preconditions: validate_pf holds for the variant (the
// caller checks it); funnel_order throws std::invalid_argument when Ts is not > 0.
// The printed (28) (as_printed) is covered by funnel_order only: its upper shape starts at
// (coth b_l - 1)/(coth b_u - 1), not 1, and funnel_order_condition answers false for it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "lemmas/performance_function.hpp"

namespace ppfxt::lemmas {

/// The shape g of side `side` at t, g(t) = 0 for t >= Ts (the limit): K = A g + K_inf.
template <class T>
T funnel_shape(PfVariant v, PfSide side, const T& t, const PfParams<T>& p,
               bool as_printed = false) {
  if (!(t < p.Ts)) return T(0);
  if (side == PfSide::lower) return pf_shape_pre(v, t, p.Ts, p.a_l, p.b_l, p.b_l);
  const bool misprint = as_printed && v == PfVariant::coth;
  return pf_shape_pre(v, t, p.Ts, misprint ? p.a_l : p.a_u, misprint ? p.b_l : p.b_u, p.b_u);
}

/// The shape g of (23)-(28) (corrected (28)) written with E = exp(-x), x = a t/(Ts - t) + b, for
/// ball arithmetic: cosh and sinh of a wide ball (x spans decades near Ts) enclose 0 and 1/cosh is
/// then unbounded, while E stays in a tight enclosure of small numbers. Same value as
/// pf_shape_pre (1/sech b = (e^b + e^-b)/2, 1/csch b = (e^b - e^-b)/2, 1/(coth b - 1) =
/// (e^(2b) - 1)/2):
///   sech: (e^b + e^-b) E/(1 + E^2);  csch: (e^b - e^-b) E/(1 - E^2);
///   coth: (e^(2b) - 1) E^2/(1 - E^2);  exp: (21)/(22) itself.  t < Ts, a, b > 0.
template <class T>
T funnel_shape_stable(PfVariant v, const T& t, const T& Ts, const T& a, const T& b) {
  if (v == PfVariant::exp) return (Ts - t) / Ts * exp(T(1) - Ts / (Ts - t));  // (21)/(22)
  const T E = exp(-(a * t / (Ts - t) + b));
  const T E2 = E * E;
  switch (v) {
    case PfVariant::sech:
      return (exp(b) + exp(-b)) * E / (T(1) + E2);
    case PfVariant::csch:
      return (exp(b) - exp(-b)) * E / (T(1) - E2);
    case PfVariant::coth:
      return (exp(T(2) * b) - T(1)) * E2 / (T(1) - E2);
    case PfVariant::exp:
      break;
  }
  return (Ts - t) / Ts * exp(T(1) - Ts / (Ts - t));
}

/// K_u(t) - K_l(t) on [0, Ts) from funnel_shape_stable (corrected (28)).
template <class T>
T funnel_gap_stable(PfVariant v, const T& t, const PfParams<T>& p) {
  return (p.e0 + p.delta_u - p.einf_u) * funnel_shape_stable(v, t, p.Ts, p.a_u, p.b_u) -
         (p.e0 - p.delta_l + p.einf_l) * funnel_shape_stable(v, t, p.Ts, p.a_l, p.b_l) + p.einf_l +
         p.einf_u;
}

/// The amplitudes A_l, A_u of (21)-(28).
template <class T>
T funnel_amplitude(PfSide side, const PfParams<T>& p) {
  return side == PfSide::lower ? p.e0 - p.delta_l + p.einf_l : p.e0 + p.delta_u - p.einf_u;
}

/// K_u(t) - K_l(t) from the shapes (t >= Ts: e_inf + ebar_inf).
template <class T>
T funnel_gap(PfVariant v, const T& t, const PfParams<T>& p, bool as_printed = false) {
  return funnel_amplitude(PfSide::upper, p) * funnel_shape(v, PfSide::upper, t, p, as_printed) -
         funnel_amplitude(PfSide::lower, p) * funnel_shape(v, PfSide::lower, t, p, as_printed) +
         p.einf_l + p.einf_u;
}

/// g_u <= g_l on [0, Ts) for the corrected (23)-(28) (`faster` = true), or g_u >= g_l (false),
/// from the monotonicity of g in a and b (sufficient, not necessary).
template <class T>
bool funnel_shape_order(PfVariant v, const PfParams<T>& p, bool upper_faster) {
  if (v == PfVariant::exp) return true;
  const bool b_rises_decay = v != PfVariant::csch;  // g decreases with b: sech, coth
  if (upper_faster) {
    return p.a_u >= p.a_l && (b_rises_decay ? p.b_u >= p.b_l : p.b_u <= p.b_l);
  }
  return p.a_u <= p.a_l && (b_rises_decay ? p.b_u <= p.b_l : p.b_u >= p.b_l);
}

/// The sufficient condition of the header for K_l < K_u on [0, Ts) (corrected (23)-(28) and
/// (21)-(22)). With Ball, comparisons are "certainly", so true means proven for the whole box.
template <class T>
bool funnel_order_condition(PfVariant v, const PfParams<T>& p, bool as_printed = false) {
  if (as_printed && v == PfVariant::coth) return false;
  const T Au = funnel_amplitude(PfSide::upper, p), Al = funnel_amplitude(PfSide::lower, p);
  if (Al <= T(0) && Au >= T(0)) return true;
  if (Au <= T(0) && Al >= T(0)) return true;
  if (Au > T(0) && Al > T(0)) return funnel_shape_order(v, p, false);
  if (Au < T(0) && Al < T(0)) return funnel_shape_order(v, p, true);
  return false;
}

/// The outcome of funnel_order.
struct FunnelOrder {
  enum class Outcome { ordered, crosses, unresolved } outcome = Outcome::unresolved;
  double t = 0;    ///< crosses: the earliest t found with K_u - K_l <= margin; else the argmin
  double gap = 0;  ///< K_u - K_l at t (double)
  std::uint64_t intervals = 0;  ///< intervals evaluated
  /// crosses: the smallest K_u - K_l on a grid of kFunnelMinGrid points of [t, Ts) and where.
  double min_gap = 0, t_min = 0;
};

/// Grid of the reported minimum of a crossing funnel (a report, not a decision).
inline constexpr int kFunnelMinGrid = 1024;

/// Relative rounding margin of funnel_order in double: K_u - K_l is a sum of three terms each
/// below |A_u| + |A_l| + E in size, evaluated with a few dozen roundings of the elementary
/// functions; 64 ulp of that scale covers them, so a gap the search calls positive is positive.
inline constexpr double kFunnelGapRoundingUlps = 64;
/// Bisection depth of funnel_order: intervals of Ts 2^-48, below the resolution of t in double
/// relative to Ts beyond that.
inline constexpr int kFunnelOrderMaxDepth = 48;

/// Decides K_l(t) < K_u(t) for every t in [0, Ts) in double: `ordered` at once when the
/// sufficient condition funnel_order_condition holds (a theorem, not a computation in double:
/// a gap that shrinks to e_inf + ebar_inf below the rounding margin near Ts is no crossing);
/// else `crosses` with the earliest t found where K_u - K_l <= the rounding margin (a funnel not
/// resolved in double is refused too), `ordered` when every interval's lower bound is above the
/// margin, `unresolved` only if the depth limit is reached without either (a tangency within
/// rounding). Throws std::invalid_argument if Ts is not > 0.
inline FunnelOrder funnel_order(PfVariant v, const PfParams<double>& p, bool as_printed = false) {
  if (!(p.Ts > 0)) throw std::invalid_argument("funnel_order: Ts must be > 0");
  if (funnel_order_condition(v, p, as_printed)) {
    FunnelOrder ordered;
    ordered.outcome = FunnelOrder::Outcome::ordered;
    return ordered;
  }
  const double Au = funnel_amplitude(PfSide::upper, p), Al = funnel_amplitude(PfSide::lower, p);
  const double E = p.einf_l + p.einf_u;
  const double margin = kFunnelGapRoundingUlps * std::numeric_limits<double>::epsilon() *
                        (std::abs(Au) + std::abs(Al) + E);
  const auto u = [&](double t) { return funnel_shape(v, PfSide::upper, t, p, as_printed); };
  const auto l = [&](double t) { return funnel_shape(v, PfSide::lower, t, p, as_printed); };
  // Lower bound of K_u - K_l on [t0, t1] from the shapes' values at the ends (both decrease).
  const auto lower = [&](double u0, double u1, double l0, double l1) {
    return (Au >= 0 ? Au * u1 : Au * u0) - (Al >= 0 ? Al * l0 : Al * l1) + E;
  };
  struct Interval {
    double t0, t1, u0, u1, l0, l1;
    int depth;
  };
  FunnelOrder out;
  out.gap = HUGE_VAL;
  std::vector<Interval> stack{{0, p.Ts, u(0), 0, l(0), 0, 0}};
  bool unresolved = false;
  while (!stack.empty()) {
    const Interval I = stack.back();
    stack.pop_back();
    ++out.intervals;
    const double g0 = Au * I.u0 - Al * I.l0 + E;
    if (g0 < out.gap) out.gap = g0, out.t = I.t0;
    if (g0 <= margin) {
      out.outcome = FunnelOrder::Outcome::crosses;
      out.t = I.t0, out.gap = g0;
      out.min_gap = g0, out.t_min = I.t0;
      for (int k = 1; k < kFunnelMinGrid; ++k) {
        const double t = I.t0 + (p.Ts - I.t0) * k / kFunnelMinGrid;
        const double g = Au * u(t) - Al * l(t) + E;
        if (g < out.min_gap) out.min_gap = g, out.t_min = t;
      }
      return out;  // intervals are taken left to right: the earliest crossing found
    }
    if (lower(I.u0, I.u1, I.l0, I.l1) > margin) continue;
    if (I.depth >= kFunnelOrderMaxDepth) {
      unresolved = true;
      continue;
    }
    const double tm = I.t0 + (I.t1 - I.t0) / 2;
    const double um = u(tm), lm = l(tm);
    stack.push_back({tm, I.t1, um, I.u1, lm, I.l1, I.depth + 1});  // right half after the left
    stack.push_back({I.t0, tm, I.u0, um, I.l0, lm, I.depth + 1});
  }
  out.outcome = unresolved ? FunnelOrder::Outcome::unresolved : FunnelOrder::Outcome::ordered;
  return out;
}

/// The refusal text for a funnel that funnel_order did not find ordered (scenario files,
/// `ppfxt eta`): the crossing time, the gap and every parameter of the funnel.
inline std::string funnel_crossing_message(PfVariant v, const PfParams<double>& p,
                                           const FunnelOrder& o, bool as_printed = false) {
  char head[160];
  if (o.outcome == FunnelOrder::Outcome::crosses) {
    std::snprintf(head, sizeof head,
                  "the funnel crosses: K_u(t) - K_l(t) reaches 0 at t = %.9g s (and %.6g at t = "
                  "%.6g s)",
                  o.t, o.min_gap, o.t_min);
  } else {
    std::snprintf(head, sizeof head,
                  "the funnel is not resolved in double: K_u(t) - K_l(t) = %.6g at t = %.9g s",
                  o.gap, o.t);
  }
  char params[400];
  std::snprintf(params, sizeof params,
                " for the %s PFs%s with e1(0) = %.9g, Delta = %.9g, Delta_bar = %.9g, e_inf = "
                "%.9g, ebar_inf = %.9g, Ts = %.9g, a_l = %.9g, b_l = %.9g, a_u = %.9g, b_u = %.9g",
                std::string(pf_name(v)).c_str(), as_printed ? " ((28) as printed)" : "", p.e0,
                p.delta_l, p.delta_u, p.einf_l, p.einf_u, p.Ts, p.a_l, p.b_l, p.a_u, p.b_u);
  return std::string(head) + params +
         "; (21)-(28) need K_l(t) < K_u(t) on [0, Ts), which a, b > 0 alone do not give (a "
         "sufficient condition: lemmas/funnel_order.hpp, e.g. a_u >= a_l and b_u >= b_l (csch: "
         "b_u <= b_l) when e1(0) + Delta_bar - ebar_inf and e1(0) - Delta + e_inf are both < 0)";
}

}  // namespace ppfxt::lemmas
