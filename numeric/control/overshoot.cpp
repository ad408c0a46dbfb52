#include "numeric/control/overshoot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ppfxt::numeric {

Overshoot measure_overshoot(const std::vector<Sample>& samples, double einf_l, double einf_u,
                            double window) {
  if (samples.size() < 2) throw std::invalid_argument("overshoot: needs at least two samples");
  Overshoot o;
  o.e0 = samples.front().e1;
  if (!std::isfinite(o.e0) || o.e0 == 0) {
    throw std::invalid_argument("overshoot: e1(0) must be finite and != 0");
  }
  const double s = o.e0 > 0 ? 1.0 : -1.0;
  o.far_final = s < 0 ? einf_u : einf_l;
  if (!(o.far_final > 0)) throw std::invalid_argument("overshoot: e_inf, ebar_inf must be > 0");
  o.window_to = samples.back().t;
  o.window_from = o.window_to - window;
  if (!(window > 0) || !(o.window_from >= samples.front().t)) {
    throw std::invalid_argument("overshoot: the oscillation window must be in (0, t_end - t_0]");
  }
  for (const Sample& x : samples) {
    if (!std::isfinite(x.e1)) throw std::invalid_argument("overshoot: e1 is not finite");
  }
  // The approach: the running minimum of f = s e1 until f first rises above it by the tolerance.
  std::size_t j = 0;  // index of the running minimum
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const double f = s * samples[k].e1;
    if (f > s * samples[j].e1 + kTurnTolerance) {
      o.turned = true;
      break;
    }
    if (f < s * samples[j].e1) j = k;
  }
  o.t_turn = samples[j].t;
  o.e1_turn = samples[j].e1;
  for (std::size_t i = 0; i <= j; ++i) {
    if (s * samples[i].e1 <= 0) {
      o.crossed = true;
      o.t_cross = samples[i].t;
      break;
    }
  }
  o.peak = std::max(0.0, -s * o.e1_turn);
  o.percent = 100 * o.peak / std::abs(o.e0);
  o.past_final = std::max(0.0, o.peak - o.far_final);
  for (const Sample& x : samples) {
    if (x.t >= o.window_from && std::abs(x.e1) >= o.oscillation) {
      o.oscillation = std::abs(x.e1);
      o.t_oscillation = x.t;
    }
  }
  return o;
}

}  // namespace ppfxt::numeric
