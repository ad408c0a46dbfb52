// The overshoot of a run's tracking error e1 (Fig. 3, "small overshoot"), measured on the
// recorded samples (every output_every-th step of the run). e1 starts at e1(0) != 0 and
// approaches 0; the approach overshoots when e1 crosses to the far side of 0. With
// s = sgn(e1(0)):
//   peak       = max of -s e1(t) over the first far-side excursion, i.e. from the first sample
//                with s e1 <= 0 to the next sample with s e1 > 0 (or the end); 0 if e1 never
//                crosses 0 (a monotone approach);
//   percent    = 100 peak / |e1(0)| (the classical percent overshoot);
//   past_final = max(0, peak - far_final): how far the excursion goes past the final value of
//                the far-side funnel bound (ebar_inf = K_u(inf) if e1(0) < 0, e_inf = -K_l(inf) if
//                e1(0) > 0), i.e. past the far edge of the residual set [-e_inf, ebar_inf].
// Between samples e1 may peak higher by at most max|de1/dt| times half the sample spacing.
// Throws std::invalid_argument on fewer than two samples, e1(0) = 0 or a non-finite e1, and
// when far_final is not > 0.
#pragma once

#include <vector>

#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric {

struct Overshoot {
  double e0 = 0;          ///< e1 at the first sample [rad]
  bool crossed = false;   ///< e1 reached the far side of 0
  double t_cross = 0;     ///< first sample on the far side [s] (crossed only)
  double peak = 0;        ///< far-side peak of the first excursion [rad]
  double t_peak = 0;      ///< where it is reached [s] (crossed only)
  double percent = 0;     ///< 100 peak / |e0|
  double far_final = 0;   ///< the far-side final funnel value used [rad]
  double past_final = 0;  ///< max(0, peak - far_final) [rad]
};

/// The overshoot of the recorded e1 against the funnel's final values e_inf (lower) and
/// ebar_inf (upper).
Overshoot measure_overshoot(const std::vector<Sample>& samples, double einf_l, double einf_u);

}  // namespace ppfxt::numeric
