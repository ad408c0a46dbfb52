// The overshoot of a run's tracking error e1 on its approach to 0 (Fig. 3, "small overshoot")
// and, separately, the amplitude of the oscillation it settles into, measured on the recorded
// samples t_0 < t_1 < ... (every output_every-th step of the run). With s = sgn(e1(0)) and
// f_k = s e1(t_k) (f_0 = |e1(0)| > 0; the approach makes f fall towards 0):
//   turning point  the first local minimum of f: t_turn = t_j with j the first index of
//                  min_{i < k} f_i, where k is the first sample with f_k > min_{i < k} f_i +
//                  kTurnTolerance (f rises again by more than the tolerance); the approach is
//                  [t_0, t_turn]. With no such k the approach lasts to the last sample
//                  (turned = false) and t_turn is where f is least.
//   peak           max(0, -f_j) = how far the approach takes e1 past 0 (0 if e1 does not reach
//                  the far side of 0 before its turning point, whatever it does later);
//   crossed        some f_i <= 0 with i <= j; t_cross the first such t_i;
//   percent        100 peak / |e1(0)| (the classical percent overshoot);
//   past_final     max(0, peak - far_final): how far the approach goes past the final value of
//                  the far-side funnel bound (ebar_inf = K_u(inf) if e1(0) < 0, e_inf = -K_l(inf)
//                  if e1(0) > 0), i.e. past the far edge of the residual set [-e_inf, ebar_inf];
//   oscillation    max |e1(t_k)| over the window t_k in [t_end - window, t_end] at the end of the
//                  run (t_end the last sample): the amplitude of the steady oscillation, which the
//                  approach's peak does not include.
// Between samples e1 may go further by at most max|de1/dt| times half the sample spacing.
// Throws std::invalid_argument on fewer than two samples, e1(0) = 0 or a non-finite e1, when
// far_final is not > 0, and when the window is not in (0, t_end - t_0].
#pragma once

#include <vector>

#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric {

/// The smallest rise of s e1 above its running minimum taken as the turning point [rad]. e1 is
/// the plant's angle, a C^1 function of t sampled without measurement noise in the nominal runs,
/// so every real rise counts; the tolerance keeps rounding-level wiggles (ulp(0.5 rad) = 1e-16)
/// and the RK4 step's local error (below 1e-12 rad at h = 1e-4 s) from being taken for one, and
/// is 1e3 times below the 1 mrad scale on which the overshoots are compared and printed.
inline constexpr double kTurnTolerance = 1e-6;

struct Overshoot {
  double e0 = 0;             ///< e1 at the first sample [rad]
  bool turned = false;       ///< s e1 rose again by more than kTurnTolerance within the run
  double t_turn = 0;         ///< the approach's turning point (the first local minimum of s e1) [s]
  double e1_turn = 0;        ///< e1 there [rad]
  bool crossed = false;      ///< e1 reached the far side of 0 before (or at) the turning point
  double t_cross = 0;        ///< first sample on the far side [s] (crossed only)
  double peak = 0;           ///< max(0, -s e1(t_turn)): the approach's excursion past 0 [rad]
  double percent = 0;        ///< 100 peak / |e0|
  double far_final = 0;      ///< the far-side final funnel value used [rad]
  double past_final = 0;     ///< max(0, peak - far_final) [rad]
  double window_from = 0;    ///< the oscillation window [window_from, window_to] [s]
  double window_to = 0;      ///< the last sample's time [s]
  double oscillation = 0;    ///< max |e1| over the window [rad]
  double t_oscillation = 0;  ///< where it is reached [s]
};

/// The approach's overshoot of the recorded e1 against the funnel's final values e_inf (lower)
/// and ebar_inf (upper), and the oscillation amplitude over the last `window` seconds.
Overshoot measure_overshoot(const std::vector<Sample>& samples, double einf_l, double einf_u,
                            double window);

}  // namespace ppfxt::numeric
