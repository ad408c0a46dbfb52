// The fixed-time differentiator (33)-(34) (the uniform robust exact differentiator of the paper's
// reference [2011Uniform], Cruz-Zavala, Moreno and Fridman) in double, for numeric/ users:
// clang-format off
//   dx1f/dt = -k1f phi1(sigma) + x2f,   dx2f/dt = -k2f phi2(sigma),   sigma = x1f - input,
// clang-format on
// so x1f tracks the input and x2f its derivative (in the paper the input is alpha1 of (36)). The
// formula (phi1, phi2 of (34)) is lemmas::differentiator_rates of lemmas/control_law.hpp.
// Hot path: noexcept, allocation-free, no pow. Preconditions: k1f, k2f, mu_f > 0 (checked by the
// controller's constructor).
#pragma once

#include "lemmas/control_law.hpp"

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
  const auto r = lemmas::differentiator_rates(d.k1f, d.k2f, d.mu_f, x1f, x2f, input);
  return {r.x1f, r.x2f};
}

}  // namespace ppfxt::numeric
