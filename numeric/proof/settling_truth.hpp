// Ground truth for the settling bounds of Lemmas 1-4: the time the comparison system
//   dV/dt = -mu1 V^p - mu2 V^q + mu3      (equality in (3))
// takes to fall from V0 (or from infinity) to the residual bound V_res = min{R6, R7} of (4):
//   T_exact = int_{V_res}^{V0} dV / (mu1 V^p + mu2 V^q - mu3),
// by Boost.Math quadrature, to 1e-10 relative or better (kSettlingTruthRelTol). V_res lies
// strictly above the equilibrium of the comparison system, so the integrand is finite on
// [V_res, V0]; from infinity the integral converges because q > 1.
// Method and measured accuracy: numeric/proof/settling_truth.cpp (log variable, no cancellation
// near the equilibrium, tail rescaled for q -> 1); where the logarithms of the coefficients exceed
// 1e5 in magnitude (V_res far outside the double range, q ~ 1e5 and beyond) the double version
// evaluates at 50 digits and rounds.
// Preconditions: lemmas::validate(s) and mu3 > 0 (mu3 = 0: V_res = 0 and T_exact is the Gamma
// integral of (5) with tau = 1); V0 > 0. Throws std::invalid_argument on bad parameters and
// std::domain_error if the quadrature cannot reach its tolerance.
#pragma once

#include <limits>
#include <optional>

#include "lemmas/scalar.hpp"
#include "lemmas/settling_log.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::numeric {

inline constexpr double kSettlingTruthRelTol = 1e-10;

/// T_exact from V0 (V0 = +infinity: the worst case over all initial conditions). 0 if
/// V0 <= V_res.
double settling_time_exact(const lemmas::SettlingParams<double>& s,
                           double V0 = std::numeric_limits<double>::infinity());
/// The same at 50 digits (rechecks of near misses).
mp50 settling_time_exact(const lemmas::SettlingParams<mp50>& s, const mp50& V0);

/// T_exact at 50 digits with its error estimate.
struct SettlingTimeEstimate {
  mp50 value = 0;
  mp50 error = 0;  ///< 0 only when value = 0 (V0 <= V_res)
};

/// The parameters as `settle` has them: 50 digits, complements computed exactly by the caller,
/// the scales as logarithms (so each may range over 1e-300 .. 1e300 and R6 = (.)^(1/p) beyond).
using SettlingLogParams = lemmas::SettlingLogParams;

// T_exact in the Beta variable of lemmas/power_integral.hpp, w = e^s = mu2 V^q / (mu1 V^p):
// clang-format off
//   T_exact = C int_{s_res}^{s_0} e^{l s} / ((1 + e^s) (1 - rho(s))) ds,
//   C = (mu1/mu2)^l / (mu1 (q-p)),  l = (1-p)/(q-p),  rho(s) = mu3 / (mu1 V^p + mu2 V^q) < 1,
//   rho(s) = rho_r e^{-psi(d)},  d = s - s_res,  psi(d) = kappa d + ln(1 + expm1(d) sigma_r),
//   kappa = p/(q-p), sigma_r = e^{s_res}/(1 + e^{s_res}),
//   1 - rho = (1 - rho_r) + rho_r (-expm1(-psi))     (two non-negative terms),
// clang-format on
// with 1 - rho_r = g(V_res)/f(V_res) from its exact form at V_res = R6 or R7 (no subtraction).
// The crossover of the two power terms sits at s = 0 whatever p, q, mu1, mu2; the integrand rises
// at rate l below it and falls at rate m = 1 - l above it; the layer at s_res has width
// (1 - rho_r)/(rho_r psi'(0)). The finite part is split into stretches growing geometrically
// from s_res and from 0 (tanh-sinh); beyond s_T = max(s_res, 0) + kTailOffset the Beta tail
// int e^{ls}/(1+e^s) = J(m, -s_T) is taken in closed form and only the rest, which falls at rate
// >= 1, by exp-sinh. Valid for every parameter set `settle` accepts (studies/settle.hpp).
// log_V0: ln V0, empty for V0 = infinity. Throws std::domain_error if a quadrature does not reach
// its tolerance.
SettlingTimeEstimate settling_time_exact_log(const SettlingLogParams& s,
                                             const std::optional<mp50>& log_V0);

}  // namespace ppfxt::numeric
