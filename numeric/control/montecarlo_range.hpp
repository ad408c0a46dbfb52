// The [montecarlo] range of x1(0) against the funnel (21)-(28) at t = 0. A campaign rebuilds each
// run's funnel from its own e1(0) = x1(0) - x1d(0) (numeric/control/montecarlo.hpp), so
//   K_l(0) = e1(0) - Delta,  K_u(0) = e1(0) + Delta_bar            ((21)-(28) at t = 0)
// and e1(0) lies inside the open funnel in exact arithmetic; in double it does only while Delta,
// Delta_bar are above the rounding of e1(0). And the funnel's order depends on e1(0): A_l, A_u of
// lemmas/funnel_order.hpp move with it, so a sech/csch/coth funnel ordered at the scenario's x1(0)
// may cross at a drawn one. At each t the gap K_u(t) - K_l(t) = A_u g_u(t) - A_l g_l(t) + E is
// affine in e1(0) (slope g_u(t) - g_l(t)), so it is positive at every e1(0) of an interval when
// it is positive at both ends: the ends of the range decide the order for the whole range. The
// same holds for K_l(0) < e1(0) < K_u(0) (both differences are constants, -Delta and Delta_bar).
// The paper's constraint: e1(0) inside the funnel, K_l(0) < e1(0) < K_u(0), and K_l < K_u on
// [0, Ts) ((21)-(28); the paper states the first only).
//
// And the truncated normal of a range, drawn by the inverse CDF: x = mean + sd Phi^-1(u), u
// uniform on [Phi(alpha), Phi(beta)], alpha = (lo - mean)/sd, beta = (hi - mean)/sd. A range above
// the mean (alpha > 0) is drawn mirrored, -x from [-hi, -lo], so that Phi is evaluated in its
// lower tail, where erfc gives it to full relative precision (1 - Phi(alpha) would round to 0).
#pragma once

#include <string>
#include <vector>

#include "numeric/control/montecarlo_spec.hpp"
#include "numeric/control/scenario.hpp"

namespace ppfxt::numeric {

/// Why the x1 range [lo, hi] (every distribution draws inside it) cannot be drawn: the first run
/// of `campaign` (names; empty = all runs) whose funnel at an end of the range has e1(0) outside
/// (K_l(0), K_u(0)) (runs of the funnel law, LawKind::proposed) or is not ordered
/// (lemmas::funnel_order, every run: all are measured against it). Empty when every x1 in the
/// range is fine. x1d0 = x1d(0) of the reference [rad].
std::string x1_range_funnel_problem(const ParamRange& x1, double x1d0,
                                    const std::vector<RunSpec>& runs,
                                    const std::vector<std::string>& campaign);

/// The normal CDF interval [Phi(alpha), Phi(beta)] a truncated normal draws u from, mirrored
/// (`mirrored` set: the draw is mean - sd Phi^-1(u)) when the range is above the mean.
struct NormalInterval {
  double a = 0, b = 0;
  bool mirrored = false;
};
NormalInterval normal_interval(const ParamRange& r);

/// Why the truncated normal of `r` cannot be drawn in double: its mass on [lo, hi] is below the
/// least normal double (the range is more than about 37 sd from the mean), so Phi(alpha) and
/// Phi(beta) do not tell the range's points apart. Empty when it can.
std::string normal_range_problem(const ParamRange& r);

}  // namespace ppfxt::numeric
