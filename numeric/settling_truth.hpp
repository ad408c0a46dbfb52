// Ground truth for the settling bounds of Lemmas 1-4: the time the comparison system
//   dV/dt = -mu1 V^p - mu2 V^q + mu3      (equality in (3))
// takes to fall from V0 (or from infinity) to the residual bound V_res = min{R6, R7} of (4):
//   T_exact = int_{V_res}^{V0} dV / (mu1 V^p + mu2 V^q - mu3),
// by Boost.Math quadrature, to 1e-10 relative or better (kSettlingTruthRelTol). V_res lies
// strictly above the equilibrium of the comparison system, so the integrand is finite on
// [V_res, V0]; from infinity the integral converges because q > 1.
// Method and measured accuracy: numeric/settling_truth.cpp (log variable, no cancellation near
// the equilibrium, tail rescaled for q -> 1); where the logarithms of the coefficients exceed
// 1e5 in magnitude (V_res far outside the double range, q ~ 1e5 and beyond) the double version
// evaluates at 50 digits and rounds.
// Preconditions: lemmas::validate(s) and mu3 > 0 (mu3 = 0: V_res = 0 and T_exact is the Gamma
// integral of (5) with tau = 1); V0 > 0. Throws std::invalid_argument on bad parameters and
// std::domain_error if the quadrature cannot reach its tolerance.
#pragma once

#include <limits>

#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::numeric {

inline constexpr double kSettlingTruthRelTol = 1e-10;

/// T_exact from V0 (V0 = +infinity: the worst case over all initial conditions). 0 if
/// V0 <= V_res.
double settling_time_exact(const lemmas::SettlingParams<double>& s,
                           double V0 = std::numeric_limits<double>::infinity());
/// The same at 50 digits (rechecks of near misses).
mp50 settling_time_exact(const lemmas::SettlingParams<mp50>& s, const mp50& V0);

}  // namespace ppfxt::numeric
