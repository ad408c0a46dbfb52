// The command-filtered backstepping (CFB) comparison law of Sim II. The paper cites its [2.li2021]
// "without RBFNN" but does not print the law; ppfxt implements the standard CFB of Farrell,
// Polycarpou, Sharma and Dong (IEEE TAC 54(6), 2009) on the elevation channel of (1), with no
// neural network and no disturbance estimate:
//   e1 = x1 - x1d,             alpha1 = -k1 e1 + dx1d/dt              (virtual law)
//   dx1c/dt = x2c,             dx2c/dt = -2 zeta_c omega_c x2c - omega_c^2 (x1c - alpha1)
//                                                                     (2nd-order command filter)
//   dxi1/dt = -k1 xi1 + (x1c - alpha1)                                (filter-error compensation)
//   v1 = e1 - xi1,  e2 = x2 - x1c,
//   u1 = (J/L_a) (-k2 e2 - v1 + x2c + (g/J) m_e L_a cos x1).
// With V = (v1^2 + e2^2)/2: dV/dt = -k1 v1^2 - k2 e2^2 + e2 d1 (input-to-state stable in d1).
// Hot path: evaluate() is noexcept and allocation-free; non-finite outputs give
// StepStatus::non_finite with zero outputs. Constructor throws std::invalid_argument unless
// k1, k2, omega_c, zeta_c > 0.
#pragma once

#include <cmath>

#include "numeric/control/controller.hpp"
#include "numeric/control/plant.hpp"
#include "numeric/control/reference.hpp"

namespace ppfxt::numeric {

struct CfbParams {
  double k1 = 0;       ///< > 0, virtual-law gain [1/s]
  double k2 = 0;       ///< > 0, control gain [1/s]
  double omega_c = 0;  ///< > 0, command-filter natural frequency [rad/s]
  double zeta_c = 0;   ///< > 0, command-filter damping [1]
  Reference reference{};
  PlantParams model{};  ///< J_alpha, L_a, m_e, g the law uses
};

struct CfbState {
  double x1c = 0, x2c = 0;  ///< command filter
  double xi1 = 0;           ///< compensation signal
};

struct CfbEval {
  double u1 = 0;
  CfbState dot{};
  double e1 = 0, alpha1 = 0, v1 = 0, e2 = 0;
};

/// The law's constants, formed once: the gains and the model terms J_alpha / L_a and
/// (g / J_alpha) m_e L_a of u1.
template <class T>
struct CfbConstants {
  T k1{}, k2{}, omega_c{}, zeta_c{};
  T input_gain{};     ///< J_alpha / L_a [kg m]
  T gravity_coeff{};  ///< (g / J_alpha) m_e L_a [1/s^2]
};

/// What one evaluation of the law gives, in the scalar type T.
template <class T>
struct CfbTerms {
  T u1{}, dx1c{}, dx2c{}, dxi1{}, alpha1{}, v1{}, e2{};
};

/// The law above at e1 = x1 - x1d, the reference rate dx1d/dt, the plant state (x1, x2) and the
/// law's state (x1c, x2c, xi1), in the scalar type T (double for CfbController, several lanes for
/// the campaigns' lane step, numeric/control/lane_step_isa.cpp). No checks.
template <class T>
CfbTerms<T> cfb_law(const CfbConstants<T>& c, const T& e1, const T& x1d_rate, const T& x1,
                    const T& x2, const T& x1c, const T& x2c, const T& xi1) {
  using std::cos;
  CfbTerms<T> o;
  o.alpha1 = -c.k1 * e1 + x1d_rate;
  const T filt_err = x1c - o.alpha1;
  o.v1 = e1 - xi1;
  o.e2 = x2 - x1c;
  o.u1 = c.input_gain * (-c.k2 * o.e2 - o.v1 + x2c + c.gravity_coeff * cos(x1));
  o.dx1c = x2c;
  o.dx2c = T(-2) * c.zeta_c * c.omega_c * x2c - c.omega_c * c.omega_c * filt_err;
  o.dxi1 = -c.k1 * xi1 + filt_err;
  return o;
}

class CfbController {
 public:
  explicit CfbController(const CfbParams& params);
  const CfbParams& params() const noexcept { return p_; }
  const CfbConstants<double>& constants() const noexcept { return c_; }
  StepStatus evaluate(double t, double x1, double x2, const CfbState& s,
                      CfbEval& out) const noexcept;
  /// The filter starts on its input: x1c(0) = alpha1(0), x2c(0) = 0, xi1(0) = 0.
  CfbState initial_state(double x1_0, double x2_0) const;

 private:
  CfbParams p_;
  CfbConstants<double> c_;
};

}  // namespace ppfxt::numeric
