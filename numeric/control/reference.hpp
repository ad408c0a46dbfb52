// The reference of Section IV, (42): x1d(t) = A sin(omega t + phi), with the paper's
// A = pi/18 rad, omega = 0.3 pi rad/s, phi = -pi/2. Smooth and bounded with bounded derivatives
// (Assumption 1). Hot path: noexcept. Preconditions: finite A, omega, phi (scenario check).
#pragma once

#include <cmath>

namespace ppfxt::numeric {

struct Reference {
  double amplitude = 0;  ///< A [rad] (42): pi/18
  double omega = 0;      ///< omega [rad/s] (42): 0.3 pi
  double phase = 0;      ///< phi [rad] (42): -pi/2

  double value(double t) const noexcept { return amplitude * std::sin(omega * t + phase); }
  double rate(double t) const noexcept { return amplitude * omega * std::cos(omega * t + phase); }
};

}  // namespace ppfxt::numeric
