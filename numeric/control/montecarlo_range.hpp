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

}  // namespace ppfxt::numeric
