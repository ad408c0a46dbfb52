#include "numeric/control/overshoot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ppfxt::numeric {

Overshoot measure_overshoot(const std::vector<Sample>& samples, double einf_l, double einf_u) {
  if (samples.size() < 2) throw std::invalid_argument("overshoot: needs at least two samples");
  Overshoot o;
  o.e0 = samples.front().e1;
  if (!std::isfinite(o.e0) || o.e0 == 0) {
    throw std::invalid_argument("overshoot: e1(0) must be finite and != 0");
  }
  const double s = o.e0 > 0 ? 1.0 : -1.0;
  o.far_final = s < 0 ? einf_u : einf_l;
  if (!(o.far_final > 0)) throw std::invalid_argument("overshoot: e_inf, ebar_inf must be > 0");
  for (const Sample& x : samples) {
    if (!std::isfinite(x.e1)) throw std::invalid_argument("overshoot: e1 is not finite");
    const double far = -s * x.e1;  // > 0 on the far side of 0
    if (!o.crossed) {
      if (far < 0) continue;
      o.crossed = true;
      o.t_cross = x.t;
      o.peak = far;
      o.t_peak = x.t;
      continue;
    }
    if (far < 0) break;  // back on the near side: the first excursion is over
    if (far > o.peak) o.peak = far, o.t_peak = x.t;
  }
  o.percent = 100 * o.peak / std::abs(o.e0);
  o.past_final = std::max(0.0, o.peak - o.far_final);
  return o;
}

}  // namespace ppfxt::numeric
