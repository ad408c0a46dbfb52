// The fixed-time differentiator (33)-(34) (the uniform robust exact differentiator of the paper's
// reference [2011Uniform], Cruz-Zavala, Moreno and Fridman):
//   dx1f/dt = -k1f phi1(sigma) + x2f,   dx2f/dt = -k2f phi2(sigma),   sigma = x1f - input,
//   phi1(s) = sig(s)^(1/2) + mu_f sig(s)^(3/2),
//   phi2(s) = sgn(s)/2 + 2 mu_f s + (3/2) mu_f^2 sig(s)^2,
// so x1f tracks the input and x2f its derivative (in the paper the input is alpha1 of (36)).
// Hot path: noexcept, allocation-free, no pow (sig^(1/2), sig^(3/2), sig^2 via sqrt and products).
// Preconditions: k1f, k2f, mu_f > 0 (checked by the controller's constructor).
#pragma once

#include <cmath>

namespace ppfxt::numeric {

struct DifferentiatorParams {
  double k1f = 0;   ///< > 0, gain of phi1 (33) [1/s^(1/2) scale]
  double k2f = 0;   ///< > 0, gain of phi2 (33)
  double mu_f = 0;  ///< > 0, weight of the uniform (fixed-time) terms (34)
};

struct DifferentiatorRates {
  double dx1f = 0, dx2f = 0;
};

/// (33)-(34) at the state (x1f, x2f) for the current input value.
inline DifferentiatorRates differentiator_rhs(const DifferentiatorParams& d, double x1f, double x2f,
                                              double input) noexcept {
  const double sigma = x1f - input;
  const double root = std::sqrt(std::fabs(sigma));
  const double sgn = sigma > 0 ? 1.0 : (sigma < 0 ? -1.0 : 0.0);
  const double phi1 = sgn * root + d.mu_f * sigma * root;
  const double phi2 =
      0.5 * sgn + 2 * d.mu_f * sigma + 1.5 * d.mu_f * d.mu_f * sigma * std::fabs(sigma);
  return {-d.k1f * phi1 + x2f, -d.k2f * phi2};
}

}  // namespace ppfxt::numeric
