// The elevation channel of the helicopter model (1) with the disturbance of Section IV:
//   dx1/dt = x2,
//   dx2/dt = (L_a / J_alpha) u1_bar - (g / J_alpha) m_e L_a cos(x1) + d1(t),
//   d1(t)  = d_amp sin(d_freq t + d_phase)           (Section IV: 0.3 sin(2t) rad/s^2).
// x1 is the elevation [rad], x2 its rate [rad/s], u1_bar the collective thrust [N].
// The paper defers the constants to another paper; ppfxt takes them from the Quanser 3-DOF
// helicopter data (PAPER.md; unit and source of each in scenarios/*.toml). m_e is derived from
// the gravity torque about the elevation axis (derive_effective_mass).
// Optional actuator limit (off by default, which reproduces the paper): the thrust is that of two
// motors with thrust constant K_f, each voltage limited to +-V_max, so |u1_bar| <= 2 K_f V_max.
// Preconditions (validate): J_alpha, L_a, g > 0; with saturation, K_f, V_max > 0; throws
// std::invalid_argument naming the parameter.
#pragma once

#include <cmath>

namespace ppfxt::numeric {

/// Constants of the elevation channel of (1).
struct PlantParams {
  double J_alpha = 0;     ///< moment of inertia about the elevation axis [kg m^2], > 0 (1)
  double L_a = 0;         ///< arm from the elevation axis to the body [m], > 0 (1)
  double m_e = 0;         ///< effective mass of the gravity torque m_e L_a g cos(x1) [kg] (1)
  double g = 0;           ///< gravitational acceleration [m/s^2], > 0 (1)
  double d_amp = 0;       ///< disturbance amplitude [rad/s^2], >= 0 (Section IV: 0.3)
  double d_freq = 0;      ///< disturbance angular frequency [rad/s], >= 0 (Section IV: 2)
  double d_phase = 0;     ///< disturbance phase [rad], finite (Section IV: 0; Monte Carlo draws it)
  bool saturate = false;  ///< apply the thrust limit 2 K_f V_max (off: the paper's model)
  double K_f = 0;         ///< thrust constant of one motor/propeller [N/V], > 0 if saturate
  double V_max = 0;       ///< amplifier voltage limit per motor [V], > 0 if saturate
};

/// The mass data the gravity torque is derived from (Quanser 3-DOF helicopter).
struct MassData {
  double m_body = 0;           ///< helicopter body (two motors and propellers) [kg], > 0
  double m_counterweight = 0;  ///< counterweight [kg], >= 0
  double L_w = 0;              ///< elevation axis to counterweight [m], >= 0
};

/// Gravity torque about the elevation axis at x1 = 0: g (m_body L_a - m_counterweight L_w).
/// Written as g m_e L_a as in (1), m_e = m_body - m_counterweight L_w / L_a [kg]. Point masses on
/// a massless arm (the arm's own mass is not in the public data). Can be negative (the
/// counterweight outweighs the body). Throws std::invalid_argument unless L_a > 0, m_body > 0.
double derive_effective_mass(const MassData& m, double L_a);

/// Throws std::invalid_argument naming the first parameter outside its range.
void validate(const PlantParams& p);

/// The thrust the plant receives for a commanded u1_bar (identity unless p.saturate).
inline double applied_thrust(const PlantParams& p, double u1) noexcept {
  if (!p.saturate) return u1;
  const double limit = 2 * p.K_f * p.V_max;
  return u1 > limit ? limit : (u1 < -limit ? -limit : u1);
}

/// d1(t) = amp sin(freq t + phase) of Section IV [rad/s^2], in the scalar type T (double here,
/// several lanes in the campaigns' lane step).
template <class T>
T disturbance_at(const T& amp, const T& freq, const T& phase, const T& t) {
  using std::sin;
  return amp * sin(freq * t + phase);
}

/// dx2/dt of (1) for the applied thrust u [N] and the disturbance d1, in the scalar type T.
template <class T>
T elevation_acceleration(const T& J_alpha, const T& L_a, const T& m_e, const T& g, const T& u,
                         const T& x1, const T& d1) {
  using std::cos;
  return L_a / J_alpha * u - g / J_alpha * m_e * L_a * cos(x1) + d1;
}

/// d1(t) of Section IV [rad/s^2].
inline double disturbance(const PlantParams& p, double t) noexcept {
  return disturbance_at(p.d_amp, p.d_freq, p.d_phase, t);
}

/// dx1/dt, dx2/dt of (1) for the commanded thrust u1 (saturated if p.saturate).
inline void plant_rhs(const PlantParams& p, double t, double x1, double x2, double u1, double& dx1,
                      double& dx2) noexcept {
  dx1 = x2;
  dx2 = elevation_acceleration(p.J_alpha, p.L_a, p.m_e, p.g, applied_thrust(p, u1), x1,
                               disturbance(p, t));
}

}  // namespace ppfxt::numeric
