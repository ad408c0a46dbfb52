// The elevation controller of Section III.B, (31)-(38), written once as templates over the scalar
// type T (double for the controller step, mp50 for rechecks, GiNaC::ex for dV/dt):
// clang-format off
//   (31) dz1/dt = eta1 de1/dt + eta2,  e1 = x1 - x1d,  z1 = UBF(e1; K_l(t), K_u(t)) (29)/(30)/ppc
//   (32) w1 = z1 - zeta1,   w2 = x2 - x1f - zeta2
//   (33) dx1f/dt = -k1f phi1(sigma_f) + x2f,  dx2f/dt = -k2f phi2(sigma_f),  sigma_f = x1f - alpha1
//   (34) phi1(s) = sig(s)^(1/2) + mu_f sig(s)^(3/2)
//        phi2(s) = sgn(s)/2 + 2 mu_f s + (3/2) mu_f^2 sig(s)^2
//   (35) dzeta1/dt = -k11 zeta1^p - k12 zeta1^q + eta1 (x1f - alpha1) + eta1 zeta2
//        dzeta2/dt = -k21 zeta2^p - k22 zeta2^q - eta1 zeta1
//   (36) alpha1 = dx1d/dt - (eta2 + k12 w1^q + k11 w1^(1+2p) S(w1^(2+2p); delta1, eps1)) / eta1
//        u1 = (J/L_a) (-k21 w2^p - k22 w2^q + (g/J) m_e L_a cos x1 + dx1f/dt - eta1 z2
//                      - Omega_hat w2 S(w2^2; delta2, eps2))
//   (37) dOmega_hat/dt = lambda1 (w2^2 S(w2^2; delta2, eps2) - lambda2 Omega_hat
//                                 - lambda3 Omega_hat^q)
//   (38) V = (Omega_hat - dbar1)^2 / (2 lambda1) + (w1^2 + zeta1^2 + w2^2 + zeta2^2) / 2
//   S(a; d, e) = sqrt((a + d^2 + e^2) / ((a + e^2)(a + d^2)))     smoothing factor of (36), (37)
// clang-format on
// Powers of the odd ratios p, q, 1 + 2p are sign(x)|x|^r and 2 + 2p is |x|^r, through the hook of
// lemmas/signed_power.hpp (formal powers for GiNaC::ex).
//
// Inputs the law does not compute: z1, eta1 = dz1/de1 and eta2 = dz1/dt of (29)/(30)/ppc
// (lemmas/barrier_function.hpp over the funnel of lemmas/performance_function.hpp) arrive as
// FunnelTerms: the numeric controller takes them from the generated kernels (derived from those
// templates by symbolic/derivation.cpp), the symbolic dV/dt keeps them as symbols; x1d and its
// rate come from the reference (42).
//
// The symbol z2 in (36) is not defined by the paper. Z2Reading::z1 reads it as z1: then the cross
// terms eta1 w1 w2 of w1 dw1/dt and -eta1 (z1 - zeta1) w2 of w2 dw2/dt cancel in dV/dt of (38)
// (claim `control.z2_reading`, numeric/claims/identities_control.cpp). Z2Reading::w1 is the other
// plausible reading, which leaves eta1 zeta1 w2.
//
// Closed loop (closed_loop_rates): along the plant (1), dx1/dt = x2 and
// dx2/dt = (L_a/J) u1 - (g/J) m_e L_a cos x1 + d1, in the error coordinates (w1, w2, zeta1, zeta2,
// Omega_hat), with the differentiator error eps_f = x1f - alpha1 and the x1f rate dx1f/dt that
// (36) uses kept as inputs (the proof of Theorem 1 sets eps_f = 0 for t > t1); lyapunov_rate is
// dV/dt of (38) along any rates.
//
// Preconditions (validate_control_law, for double parameters): 1/2 < p < 1 and q > 1 odd ratios
// (35); k11, k12, k21, k22, delta1, epsilon1, delta2, epsilon2, lambda1, lambda2, lambda3, k1f,
// k2f, mu_f finite and > 0; throws std::invalid_argument naming the parameter and its equation. The
// formulas check nothing: for double they are noexcept and allocation-free and pass inf/NaN on
// (the caller turns them into a status); eta1 != 0 is needed by (36) (eta1 > 0 inside the funnel).
// differentiator_rates is for numeric types only (sgn is not formal).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "lemmas/rational.hpp"
#include "lemmas/scalar.hpp"
#include "lemmas/signed_power.hpp"

namespace ppfxt::lemmas {

/// How the undefined z2 of (36) is read.
enum class Z2Reading { z1, w1 };

/// The gains of (33)-(37): the paper requires each > 0 and leaves them to the designer.
template <class T>
struct ControlGains {
  T k11{}, k12{};                     ///< > 0, gains of zeta1 and w1 in (35), (36) [1/s]
  T k21{}, k22{};                     ///< > 0, gains of zeta2 and w2 in (35), (36) [1/s]
  T delta1{}, epsilon1{};             ///< > 0, smoothing of alpha1 (36) [rad^(1+p)]
  T delta2{}, epsilon2{};             ///< > 0, smoothing of u1 (36) and of (37) [rad/s]
  T lambda1{}, lambda2{}, lambda3{};  ///< > 0, adaptive law (37) [1]
  T k1f{}, k2f{};                     ///< > 0, differentiator gains (33)
  T mu_f{};                           ///< > 0, weight of the uniform (fixed-time) terms (34)
};

/// The gains g in the scalar type T (T(x) of each field).
template <class T, class U>
ControlGains<T> gains_as(const ControlGains<U>& g) {
  ControlGains<T> r;
  r.k11 = T(g.k11), r.k12 = T(g.k12), r.k21 = T(g.k21), r.k22 = T(g.k22);
  r.delta1 = T(g.delta1), r.epsilon1 = T(g.epsilon1), r.delta2 = T(g.delta2);
  r.epsilon2 = T(g.epsilon2), r.lambda1 = T(g.lambda1), r.lambda2 = T(g.lambda2);
  r.lambda3 = T(g.lambda3), r.k1f = T(g.k1f), r.k2f = T(g.k2f), r.mu_f = T(g.mu_f);
  return r;
}

/// The controller's model of the elevation channel of (1) (the law cancels its gravity term).
template <class T>
struct ControlModel {
  T J_alpha{};  ///< moment of inertia about the elevation axis [kg m^2], > 0 (1)
  T L_a{};      ///< arm from the elevation axis to the body [m], > 0 (1)
  T m_e{};      ///< effective mass of the gravity torque [kg] (1)
  T g{};        ///< gravitational acceleration [m/s^2], > 0 (1)
};

/// The exponents of (35)-(37) as power hooks: p, q and 1 + 2p (odd numerators).
template <class T>
struct LawExponents {
  SignedPower<T> p, q, one_plus_2p;
};

/// z1 of (29)/(30)/ppc and its partial derivatives eta1 = dz1/de1, eta2 = dz1/dt of (31).
template <class T>
struct FunnelTerms {
  T z1{}, eta1{}, eta2{};
};

/// The controller's state: the differentiator (33), the compensation signals (35) and the
/// adaptive estimate (37). Also used for its time derivative.
template <class T>
struct LawState {
  T x1f{}, x2f{};      ///< differentiator (33)
  T zeta1{}, zeta2{};  ///< compensation signals (35)
  T omega_hat{};       ///< adaptive estimate (37)
};

/// What one evaluation of the law produces.
template <class T>
struct LawOutput {
  T u1{};             ///< u1_bar of (36) [N]
  LawState<T> dot{};  ///< time derivative of the controller state, (33), (35), (37)
  T alpha1{};         ///< virtual control (36)
  T w1{}, w2{};       ///< tracking errors (32)
  T sigma_f{};        ///< x1f - alpha1 (33)
};

/// The error coordinates of Theorem 1: (32)'s w1, w2, (35)'s zeta1, zeta2 and (37)'s Omega_hat
/// (also used for their time derivatives).
template <class T>
struct ErrorState {
  T w1{}, w2{}, zeta1{}, zeta2{}, omega_hat{};
};

/// What the closed-loop rates need beyond the error state.
template <class T>
struct ClosedLoopInputs {
  T eta1{}, eta2{};  ///< (31)
  T z2{};            ///< the z2 of (36) (z2_of for a reading, a symbol to keep it open)
  T x1{};            ///< elevation [rad], in cos x1 of (1) and (36)
  T x1d_rate{};      ///< dx1d/dt of the reference (42) [rad/s]
  T eps_f{};         ///< differentiator error x1f - alpha1 (33) [rad/s]
  T dx1f{};          ///< dx1f/dt, the rate (36) uses [rad/s^2]
  T d1{};            ///< disturbance d1 of (1) [rad/s^2]
};

/// The constants of the law, formed once from the parameters.
template <class T>
struct LawConstants {
  ControlGains<T> gains;
  LawExponents<T> pow;
  T delta1_sq{}, epsilon1_sq{};  ///< delta1^2, epsilon1^2 of S in (36)
  T delta2_sq{}, epsilon2_sq{};  ///< delta2^2, epsilon2^2 of S in (36), (37)
  T input_gain{};                ///< J_alpha / L_a of (36)
  T gravity_coeff{};             ///< (g / J_alpha) m_e L_a of (36), times cos x1
};

/// p, q and 1 + 2p from exact ratios (numeric types; the exponents are num/den in T). Throws
/// std::invalid_argument unless 1/2 < p < 1 and q > 1 are odd ratios (35).
template <class T>
LawExponents<T> law_exponents(const Ratio& p, const Ratio& q) {
  const double pd = p.value<double>(), qd = q.value<double>();
  if (!(p.is_odd_ratio() && pd > 0.5 && pd < 1)) {
    throw std::invalid_argument("p = " + p.str() +
                                " must be an odd ratio with 1/2 < p < 1 per (35)");
  }
  if (!(q.is_odd_ratio() && qd > 1)) {
    throw std::invalid_argument("q = " + q.str() + " must be an odd ratio with q > 1 per (35)");
  }
  return {make_signed_power<T>(p, "p"), make_signed_power<T>(q, "q"),
          make_signed_power<T>(Ratio::make(p.den + 2 * p.num, p.den), "1+2p")};
}

/// Throws std::invalid_argument naming the first gain that is not finite and > 0.
inline void validate_control_gains(const ControlGains<double>& g) {
  const auto need = [](double v, const char* name, const char* eq) {
    if (!(v > 0 && std::isfinite(v))) {
      throw std::invalid_argument(std::string(name) + " must be > 0 per " + eq);
    }
  };
  need(g.k11, "k11", "(35)");
  need(g.k12, "k12", "(35)");
  need(g.k21, "k21", "(35)");
  need(g.k22, "k22", "(35)");
  need(g.delta1, "delta1", "(36)");
  need(g.epsilon1, "epsilon1", "(36)");
  need(g.delta2, "delta2", "(36)");
  need(g.epsilon2, "epsilon2", "(36)");
  need(g.lambda1, "lambda1", "(37)");
  need(g.lambda2, "lambda2", "(37)");
  need(g.lambda3, "lambda3", "(37)");
  need(g.k1f, "k1f", "(33)");
  need(g.k2f, "k2f", "(33)");
  need(g.mu_f, "mu_f", "(34)");
}

/// The exponents (35) and the gains (33)-(37); throws std::invalid_argument naming the first
/// parameter outside its range.
inline void validate_control_law(const Ratio& p, const Ratio& q, const ControlGains<double>& g) {
  (void)law_exponents<double>(p, q);
  validate_control_gains(g);
}

/// The law's constants from its gains, exponents and model (no checks; see validate_*).
template <class T>
LawConstants<T> law_constants(const ControlGains<T>& g, const LawExponents<T>& e,
                              const ControlModel<T>& m) {
  LawConstants<T> c;
  c.gains = g;
  c.pow = e;
  c.delta1_sq = g.delta1 * g.delta1;
  c.epsilon1_sq = g.epsilon1 * g.epsilon1;
  c.delta2_sq = g.delta2 * g.delta2;
  c.epsilon2_sq = g.epsilon2 * g.epsilon2;
  c.input_gain = m.J_alpha / m.L_a;
  c.gravity_coeff = m.g / m.J_alpha * m.m_e * m.L_a;
  return c;
}

/// S(a; delta, epsilon) = sqrt((a + delta^2 + epsilon^2) / ((a + epsilon^2)(a + delta^2))), a >= 0,
/// from the squares (36), (37).
template <class T>
T smoothing(const T& a, const T& delta_sq,
            const T& epsilon_sq) noexcept(std::is_floating_point_v<T>) {
  return sqrt((a + delta_sq + epsilon_sq) / ((a + epsilon_sq) * (a + delta_sq)));
}

/// z2 of (36) under a reading: z1 or w1.
template <class T>
T z2_of(Z2Reading r, const T& z1, const T& w1) noexcept(std::is_floating_point_v<T>) {
  return r == Z2Reading::z1 ? z1 : w1;
}

/// (32) w1 = z1 - zeta1.
template <class T>
T tracking_error_w1(const T& z1, const T& zeta1) noexcept(std::is_floating_point_v<T>) {
  return z1 - zeta1;
}

/// (32) w2 = x2 - x1f - zeta2.
template <class T>
T tracking_error_w2(const T& x2, const T& x1f,
                    const T& zeta2) noexcept(std::is_floating_point_v<T>) {
  return x2 - x1f - zeta2;
}

/// (36) alpha1 from w1's powers w1^q and w1^(1+2p).
template <class T>
T virtual_control(const LawConstants<T>& c, const T& x1d_rate, const T& eta1, const T& eta2,
                  const T& w1, const T& w1_q,
                  const T& w1_1p2p) noexcept(std::is_floating_point_v<T>) {
  const T a1 = abs_pow_plus_one(w1, w1_1p2p, c.pow.one_plus_2p);  // |w1|^(2+2p)
  return x1d_rate - (eta2 + c.gains.k12 * w1_q +
                     c.gains.k11 * w1_1p2p * smoothing(a1, c.delta1_sq, c.epsilon1_sq)) /
                        eta1;
}

/// (36) alpha1.
template <class T>
T virtual_control(const LawConstants<T>& c, const T& x1d_rate, const T& eta1, const T& eta2,
                  const T& w1) noexcept(std::is_floating_point_v<T>) {
  T w1_q, w1_1p2p;
  signed_power_pair(w1, c.pow.q, c.pow.one_plus_2p, w1_q, w1_1p2p);
  return virtual_control(c, x1d_rate, eta1, eta2, w1, w1_q, w1_1p2p);
}

/// (33)-(34): dx1f/dt and dx2f/dt for the differentiator input `input` (alpha1 in (33)).
/// sig(s)^(1/2), sig(s)^(3/2) and sig(s)^2 by sqrt and products (no pow). Numeric types only.
template <class T>
LawState<T> differentiator_rates(const T& k1f, const T& k2f, const T& mu_f, const T& x1f,
                                 const T& x2f,
                                 const T& input) noexcept(std::is_floating_point_v<T>) {
  static_assert(is_numeric_scalar_v<T>, "(34) has sgn: numeric types only");
  const T sigma = x1f - input;
  const T root = sqrt(abs(sigma));
  const T sgn = sign_of(sigma);
  const T half = T(1) / T(2), three_halves = T(3) / T(2);
  const T phi1 = sgn * root + mu_f * sigma * root;
  const T phi2 = half * sgn + T(2) * mu_f * sigma + three_halves * mu_f * mu_f * sigma * abs(sigma);
  LawState<T> d;
  d.x1f = -k1f * phi1 + x2f;
  d.x2f = -k2f * phi2;
  return d;
}

/// (35) dzeta1/dt from zeta1^p, zeta1^q and sigma_f = x1f - alpha1.
template <class T>
T compensation_rate1(const ControlGains<T>& g, const T& zeta1_p, const T& zeta1_q, const T& eta1,
                     const T& sigma_f, const T& zeta2) noexcept(std::is_floating_point_v<T>) {
  return -g.k11 * zeta1_p - g.k12 * zeta1_q + eta1 * sigma_f + eta1 * zeta2;
}

/// (35) dzeta2/dt from zeta2^p, zeta2^q.
template <class T>
T compensation_rate2(const ControlGains<T>& g, const T& zeta2_p, const T& zeta2_q, const T& eta1,
                     const T& zeta1) noexcept(std::is_floating_point_v<T>) {
  return -g.k21 * zeta2_p - g.k22 * zeta2_q - eta1 * zeta1;
}

/// (36) u1 from w2's powers w2^p, w2^q and S2 = S(w2^2; delta2, epsilon2).
template <class T>
T control_input(const LawConstants<T>& c, const T& x1, const T& w2, const T& w2_p, const T& w2_q,
                const T& S2, const T& dx1f, const T& eta1, const T& z2,
                const T& omega_hat) noexcept(std::is_floating_point_v<T>) {
  return c.input_gain * (-c.gains.k21 * w2_p - c.gains.k22 * w2_q + c.gravity_coeff * cos(x1) +
                         dx1f - eta1 * z2 - omega_hat * w2 * S2);
}

/// (37) dOmega_hat/dt from Omega_hat^q and S2 = S(w2^2; delta2, epsilon2).
template <class T>
T adaptive_rate(const ControlGains<T>& g, const T& w2, const T& S2, const T& omega_hat,
                const T& omega_hat_q) noexcept(std::is_floating_point_v<T>) {
  return g.lambda1 * (w2 * w2 * S2 - g.lambda2 * omega_hat - g.lambda3 * omega_hat_q);
}

/// The law (32)-(37) at the plant state (x1, x2) and controller state s, for the funnel terms f
/// and the reference rate dx1d/dt. Numeric types only (the differentiator (34)).
template <class T>
void proposed_law(const LawConstants<T>& c, Z2Reading reading, const FunnelTerms<T>& f,
                  const T& x1d_rate, const T& x1, const T& x2, const LawState<T>& s,
                  LawOutput<T>& out) noexcept(std::is_floating_point_v<T>) {
  const ControlGains<T>& g = c.gains;
  // Order of evaluation (timing only; each value is the same expression in any order): the
  // powers that do not depend on the funnel terms (Omega_hat^q, the zeta1 and zeta2 powers) sit
  // between the dependent steps of the chain eta -> w1 powers -> alpha1 (sqrt, division) ->
  // sigma_f, so that the processor overlaps them with that chain's latency.
  const T omega_q = c.pow.q(s.omega_hat);              // (37)
  const T w1 = tracking_error_w1(f.z1, s.zeta1);       // (32)
  const T w2 = tracking_error_w2(x2, s.x1f, s.zeta2);  // (32)
  T w1_q, w1_1p2p;
  signed_power_pair(w1, c.pow.q, c.pow.one_plus_2p, w1_q, w1_1p2p);
  T z1p, z1q, z2p, z2q;
  signed_power_pair(s.zeta1, c.pow.p, c.pow.q, z1p, z1q);                            // (35)
  const T alpha1 = virtual_control(c, x1d_rate, f.eta1, f.eta2, w1, w1_q, w1_1p2p);  // (36)
  signed_power_pair(s.zeta2, c.pow.p, c.pow.q, z2p, z2q);                            // (35)
  const T sigma = s.x1f - alpha1;                                                    // (33)
  const LawState<T> diff = differentiator_rates(g.k1f, g.k2f, g.mu_f, s.x1f, s.x2f, alpha1);
  T w2p, w2q;
  signed_power_pair(w2, c.pow.p, c.pow.q, w2p, w2q);
  const T dzeta1 = compensation_rate1(g, z1p, z1q, f.eta1, sigma, s.zeta2);  // (35)
  const T dzeta2 = compensation_rate2(g, z2p, z2q, f.eta1, s.zeta1);         // (35)
  const T S2 = smoothing(w2 * w2, c.delta2_sq, c.epsilon2_sq);
  const T u1 = control_input(c, x1, w2, w2p, w2q, S2, diff.x1f, f.eta1, z2_of(reading, f.z1, w1),
                             s.omega_hat);                          // (36)
  const T domega = adaptive_rate(g, w2, S2, s.omega_hat, omega_q);  // (37)
  out.u1 = u1;
  out.dot.x1f = diff.x1f;
  out.dot.x2f = diff.x2f;
  out.dot.zeta1 = dzeta1;
  out.dot.zeta2 = dzeta2;
  out.dot.omega_hat = domega;
  out.alpha1 = alpha1;
  out.w1 = w1;
  out.w2 = w2;
  out.sigma_f = sigma;
}

/// The rates of the error state along the plant (1) (model m) under the law (31)-(37): with
/// z1 = w1 + zeta1 (32), x1f = alpha1 + eps_f and x2 = w2 + x1f + zeta2 (32), so that
/// de1/dt = x2 - dx1d/dt; u1 of (36) uses in.dx1f, and dw2/dt = dx2/dt - in.dx1f - dzeta2/dt.
template <class T>
ErrorState<T> closed_loop_rates(const LawConstants<T>& c, const ControlModel<T>& m,
                                const ErrorState<T>& s, const ClosedLoopInputs<T>& in) {
  const ControlGains<T>& g = c.gains;
  const T alpha1 = virtual_control(c, in.x1d_rate, in.eta1, in.eta2, s.w1);  // (36)
  const T x1f = alpha1 + in.eps_f;
  const T x2 = s.w2 + x1f + s.zeta2;                         // (32)
  const T z1_rate = in.eta1 * (x2 - in.x1d_rate) + in.eta2;  // (31), de1/dt = x2 - dx1d/dt
  T z1p, z1q, z2p, z2q, w2p, w2q;
  signed_power_pair(s.zeta1, c.pow.p, c.pow.q, z1p, z1q);
  signed_power_pair(s.zeta2, c.pow.p, c.pow.q, z2p, z2q);
  signed_power_pair(s.w2, c.pow.p, c.pow.q, w2p, w2q);
  const T S2 = smoothing(s.w2 * s.w2, c.delta2_sq, c.epsilon2_sq);
  const T u1 = control_input(c, in.x1, s.w2, w2p, w2q, S2, in.dx1f, in.eta1, in.z2, s.omega_hat);
  const T x2_rate = m.L_a / m.J_alpha * u1 - m.g / m.J_alpha * m.m_e * m.L_a * cos(in.x1) + in.d1;
  ErrorState<T> r;
  r.zeta1 = compensation_rate1(g, z1p, z1q, in.eta1, in.eps_f, s.zeta2);        // (35)
  r.zeta2 = compensation_rate2(g, z2p, z2q, in.eta1, s.zeta1);                  // (35)
  r.w1 = z1_rate - r.zeta1;                                                     // (32)
  r.w2 = x2_rate - in.dx1f - r.zeta2;                                           // (32)
  r.omega_hat = adaptive_rate(g, s.w2, S2, s.omega_hat, c.pow.q(s.omega_hat));  // (37)
  return r;
}

/// (38) V with the disturbance bound dbar1 the estimate tends to.
template <class T>
T lyapunov_function(const ErrorState<T>& s, const T& dbar1, const T& lambda1) {
  const T om = s.omega_hat - dbar1;
  return om * om / (T(2) * lambda1) +
         (s.w1 * s.w1 + s.zeta1 * s.zeta1 + s.w2 * s.w2 + s.zeta2 * s.zeta2) / T(2);
}

/// dV/dt of (38) along the rates `r` of the error state s (dbar1 constant).
template <class T>
T lyapunov_rate(const ErrorState<T>& s, const ErrorState<T>& r, const T& dbar1, const T& lambda1) {
  return (s.omega_hat - dbar1) * r.omega_hat / lambda1 + s.w1 * r.w1 + s.w2 * r.w2 +
         s.zeta1 * r.zeta1 + s.zeta2 * r.zeta2;
}

}  // namespace ppfxt::lemmas
