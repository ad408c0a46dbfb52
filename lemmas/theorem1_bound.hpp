// The right side of (39), as printed and as corrected, and the step (39) -> (40) -> (41) of the
// proof of Theorem 1, as templates over the number type (double, mp50).
// clang-format off
//   (39)  dV/dt <= -B1 - B2 - B3 + mu3   for t > t1 (x_{1,f} = alpha1, eps_f = 0)
//         B1 = c_z1 |zeta1|^(1+p) + k21/(1+p) |zeta2|^(1+p) + k11 p/(1+p) |w1|^(1+p) + k21 p/(1+p) |w2|^(1+p)
//         B2 = d_z1 |zeta1|^(1+q) + k22/(1+q) |zeta2|^(1+q) + k12 q/(1+q) |w1|^(1+q) + k22 q/(1+q) |w2|^(1+q)
//         B3 = lambda2/2 |Om|^(1+p) + c_Om |Om|^(1+q),              Om = Omega_hat - dbar1
//    printed:   c_z1 = k11/(1+p) - 1/2,  d_z1 = k12/(1+q) - 1/2,  c_Om = q/(1+q)
//    corrected: c_z1 = k11/(1+p),        d_z1 = k12/(1+q),        c_Om = lambda3 / (2^q (1+q))
// clang-format on
// Where each term comes from (dV/dt of (38) along (1), (32)-(37) with z2 = z1, eps_f = 0; the
// eta1 terms cancel, numeric/claims/identities_theorem1.cpp):
//   w1 dw1 + zeta1 dzeta1 = -k11 w1^(2+2p) S1 + k11 w1 zeta1^p - k11 |zeta1|^(1+p)
//                           -k12 |w1|^(1+q) + k12 w1 zeta1^q - k12 |zeta1|^(1+q)       (35), (36)
//   w2 dw2 + zeta2 dzeta2 = the same with k21, k22, w2, zeta2 and no smoothing factor     (35),
//   (36)
//                           + d1 w2 - Omega_hat w2^2 S2                                  (1), (36)
//   Om dOmega_hat/dt / lambda1 = Om (w2^2 S2 - lambda2 Omega_hat - lambda3 Omega_hat^q)    (37)
// Young (Lemma 5): k w zeta^r <= k/(1+r) |w|^(1+r) + k r/(1+r) |zeta|^(1+r) gives the w and zeta
// coefficients of B1, B2 (no -1/2: nothing is left to absorb once eps_f = 0; the printed -1/2 is
// valid but gives away |zeta1|^(1+p)/2 + |zeta1|^(1+q)/2 and needs k11 > (1+p)/2, k12 > (1+q)/2
// for mu1, mu2 > 0). Lemma 7 (18): w1^(2+2p) S1 >= |w1|^(1+p) - delta1 eps1/sqrt(delta1^2+eps1^2).
// |d1| <= dbar1 and Lemma 7: d1 w2 - dbar1 w2^2 S2 <= dbar1 delta2 eps2/sqrt(delta2^2 + eps2^2).
// The Omega terms: -lambda2 Om Omega_hat <= -lambda2/2 Om^2 + lambda2 dbar1^2/2, and
// Om^2 >= |Om|^(1+p) - (1-p)/2 x*^(1+p), x* = ((1+p)/2)^(1/(1-p)); with Omega_hat = Om + dbar1,
// -lambda3 Om Omega_hat^q = -lambda3 |Omega_hat|^(1+q) + lambda3 dbar1 Omega_hat^q
//   <= -lambda3/(1+q) |Omega_hat|^(1+q) + lambda3 dbar1^(1+q)/(1+q)                 (Lemma 5)
//   <= -lambda3/(2^q (1+q)) |Om|^(1+q) + 2 lambda3 dbar1^(1+q)/(1+q)
// using |Om|^(1+q) <= 2^q (|Omega_hat|^(1+q) + dbar1^(1+q)). The printed c_Om = q/(1+q) has no
// lambda3: for lambda3 < q/(1+q) no finite mu3 makes (39) true (the excess grows like
// (q/(1+q) - lambda3) |Om|^(1+q)).
// mu3 of the corrected (39) (mu3_young): the sum of the constants above.
//
// (40) from (39) with chi = (w1^2/2, w2^2/2, zeta1^2/2, zeta2^2/2, Om^2/(2 lambda1)), V = sum chi:
//   sum c_j |x_j|^(1+p) >= 2^h min_j c'_j sum chi_j^h >= 2^h min c'_j V^h,  h = (1+p)/2 <= 1 (17)
//   sum d_j |x_j|^(1+q) >= 2^h' min d'_j s^(1-h') V^h',  h' = (1+q)/2 > 1, s = 5 (the right side
//   of (17) with h = 2/(1+q) <= 1 applied to chi_j^h', raised to h': symbolic claim
//   theorem1.bound40.lemma6_substitution)
// with c'_j = c_j except c'_Om = lambda2/2 lambda1^h, d'_Om = c_Om lambda1^h'.
// (41): |w_i|, |zeta_i| <= sqrt(2 R), R = residual bound (4) of Lemma 1 with p = h, q = h'.
// Preconditions: the gains > 0, 1/2 < p < 1 < q, dbar1 >= 0, lambda1 > 0 (not checked here:
// lemmas/control_law.hpp validates the gains). Numeric types only (|x|^r by pow of |x|).
#pragma once

#include <array>
#include <cstddef>

#include "lemmas/control_law.hpp"
#include "lemmas/lemma1.hpp"
#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::lemmas {

/// Which right side of (39).
enum class Bound39Form { printed, corrected };

/// The number of terms in V of (38): w1, w2, zeta1, zeta2, Omega_hat - dbar1 (s of (17)).
inline constexpr std::size_t kLyapunovTerms = 5;

/// Coefficients of (39), in the order zeta1, zeta2, w1, w2, Om: cp of |x|^(1+p), cq of |x|^(1+q).
template <class T>
struct Bound39Coefficients {
  std::array<T, kLyapunovTerms> cp{}, cq{};
};

/// Index of each term in Bound39Coefficients.
enum Bound39Term : std::size_t { kZeta1 = 0, kZeta2 = 1, kW1 = 2, kW2 = 3, kOmega = 4 };

/// The coefficients of (39), printed or corrected (header comment), for exponents p, q.
template <class T>
Bound39Coefficients<T> bound39_coefficients(const ControlGains<T>& g, const T& p, const T& q,
                                            Bound39Form form) {
  const T half = T(1) / T(2);
  const bool printed = form == Bound39Form::printed;
  Bound39Coefficients<T> c;
  c.cp[kZeta1] = g.k11 / (1 + p) - (printed ? half : T(0));
  c.cp[kZeta2] = g.k21 / (1 + p);
  c.cp[kW1] = g.k11 * p / (1 + p);
  c.cp[kW2] = g.k21 * p / (1 + p);
  c.cp[kOmega] = g.lambda2 / 2;
  c.cq[kZeta1] = g.k12 / (1 + q) - (printed ? half : T(0));
  c.cq[kZeta2] = g.k22 / (1 + q);
  c.cq[kW1] = g.k12 * q / (1 + q);
  c.cq[kW2] = g.k22 * q / (1 + q);
  c.cq[kOmega] = printed ? q / (1 + q) : g.lambda3 / (pow(T(2), q) * (1 + q));
  return c;
}

/// The three brackets of (39) at the error state s (each >= 0 when its coefficients are).
template <class T>
struct Bound39Brackets {
  T b1{}, b2{}, b3{};  ///< the |x|^(1+p) terms, the |x|^(1+q) terms, the Omega terms
};

/// B1, B2, B3 of (39) at s (Om = omega_hat - dbar1).
template <class T>
Bound39Brackets<T> bound39_brackets(const Bound39Coefficients<T>& c, const ErrorState<T>& s,
                                    const T& dbar1, const T& p, const T& q) {
  const std::array<T, kLyapunovTerms> x{abs(s.zeta1), abs(s.zeta2), abs(s.w1), abs(s.w2),
                                        abs(s.omega_hat - dbar1)};
  const auto pw = [](const T& a, const T& r) { return a == 0 ? T(0) : T(pow(a, r)); };
  Bound39Brackets<T> b;
  for (std::size_t j = 0; j < kOmega; ++j) {
    b.b1 += c.cp[j] * pw(x[j], 1 + p);
    b.b2 += c.cq[j] * pw(x[j], 1 + q);
  }
  b.b3 = c.cp[kOmega] * pw(x[kOmega], 1 + p) + c.cq[kOmega] * pw(x[kOmega], 1 + q);
  return b;
}

/// mu3 of the corrected (39), bracket by bracket (header comment): what Lemma 7 leaves of the
/// w1 smoothing (b1), nothing (b2), and the disturbance and Omega constants (b3).
template <class T>
Bound39Brackets<T> bound39_mu3_young(const ControlGains<T>& g, const T& p, const T& q,
                                     const T& dbar1) {
  const T one = T(1);
  Bound39Brackets<T> m;
  m.b1 = g.k11 * g.delta1 * g.epsilon1 / sqrt(g.delta1 * g.delta1 + g.epsilon1 * g.epsilon1);
  m.b2 = T(0);
  const T xstar = pow((one + p) / 2, one / (one - p));
  m.b3 = dbar1 * g.delta2 * g.epsilon2 / sqrt(g.delta2 * g.delta2 + g.epsilon2 * g.epsilon2) +
         g.lambda2 * dbar1 * dbar1 / 2 + g.lambda2 / 2 * (one - p) / 2 * pow(xstar, one + p) +
         2 * g.lambda3 * pow(dbar1, one + q) / (one + q);
  return m;
}

/// mu1, mu2 of (40) from the coefficients of (39) (header comment); `upper_constant_h_gt_1` is
/// the constant of the power-mean step for h' > 1, s^(1-h') (pass 1 to see the left side of (17)
/// used with h' > 1 fail).
template <class T>
SettlingParams<T> bound40_rates(const Bound39Coefficients<T>& c, const T& lambda1, const T& p,
                                const T& q, const T& tau, const T& mu3,
                                const T& upper_constant_h_gt_1) {
  SettlingParams<T> s;
  s.p = (1 + p) / 2;
  s.q = (1 + q) / 2;
  T cpmin = c.cp[kOmega] * pow(lambda1, s.p), cqmin = c.cq[kOmega] * pow(lambda1, s.q);
  for (std::size_t j = 0; j < kOmega; ++j) {
    cpmin = min_of(cpmin, c.cp[j]);
    cqmin = min_of(cqmin, c.cq[j]);
  }
  s.mu1 = pow(T(2), s.p) * cpmin;
  s.mu2 = pow(T(2), s.q) * upper_constant_h_gt_1 * cqmin;
  s.mu3 = mu3;
  s.tau = tau;
  return s;
}

/// s^(1-h') with s = kLyapunovTerms: sum chi^h' >= s^(1-h') (sum chi)^h' for h' > 1 ((17) with
/// h = 1/h' on chi^h').
template <class T>
T power_mean_constant(const T& h) {
  return pow(T(kLyapunovTerms), T(1) - h);
}

/// mu1 V^h + mu2 V^h' of (40) (the part the brackets of (39) must dominate).
template <class T>
T bound40_decay(const SettlingParams<T>& s, const T& V) {
  return s.mu1 * pow(V, s.p) + s.mu2 * pow(V, s.q);
}

/// (41): the bound on |w_i|, |zeta_i|, sqrt(2 R) with R the residual bound (4) on V.
template <class T>
T residual_bound_41(const SettlingParams<T>& s) {
  return sqrt(T(2) * residual_bound_lemma1(s));
}

}  // namespace ppfxt::lemmas
