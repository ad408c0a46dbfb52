// The campaigns' step: up to 8 closed-loop runs of one law advanced together, one run per SIMD
// lane (lanes = runs), or one run alone, by the classical RK4 of numeric/control/simulation.cpp
// with the same step points. The formulas are the scalar ones instantiated with a lane type:
// lemmas::proposed_law (32)-(37), or the law without PF, or cfb_law
// (numeric/control/cfb_controller.hpp); the plant (1) by elevation_acceleration and
// disturbance_at (numeric/control/plant.hpp); the eta terms (21)-(31) by each run's generated
// scalar kernel (LaneHooks::scalar_eta). The elementary functions of the law and the plant are
// SLEEF's deterministic ones (exp, log, sin, cos within 1 ulp; the same bits at every width and on
// every x86-64 processor) in place of libm's, and two powers of one base share a root
// (SignedPowerOps<Lane>). So a run's values are the same at 8, 4 and 1 lanes, bit for bit, and
// depend on its own inputs only, never on the other lanes.
//
// This header is the plain-data interface between the driver (numeric/control/lane_simulation.cpp,
// compiled for the build's target) and lane_step_isa.cpp, compiled once per width (-mavx512f: 8
// lanes; -mavx2 -mfma: 4 lanes; the build's target: 1 lane), the wider ones entered only on a
// processor that has their instruction set. The driver keeps every part that is not arithmetic
// of the step (the measurement noise, the reference (42), the eta kernel, the metrics) behind
// LaneHooks, so that no code shared with the rest of the program is compiled for another
// instruction set.
// Preconditions (the driver's): 1 <= lanes <= the entry's width, the law's parameters valid (the
// controllers' constructors checked them), no actuator saturation. Entries are noexcept.
#pragma once

#include <cstdint>

#include "lemmas/control_law.hpp"
#include "numeric/control/cfb_controller.hpp"
#include "numeric/control/controller.hpp"
#include "numeric/control/plant.hpp"
#include "numeric/control/reference.hpp"

namespace ppfxt::numeric::lanes {

inline constexpr int kMaxLanes = 16;
/// x1, x2, the five controller states, int u1^2: the State of simulation.cpp.
inline constexpr int kStateSize = 8;

enum class LaneLaw { proposed, no_pf, cfb };

/// One lane at an accepted step point: the plant and cost states, the law's outputs there, and
/// the worst status of the step's stages (StepStatus::ok when every stage was evaluated).
/// Trivial (no member initialisers): lane_step_isa.cpp fills it without calling a constructor.
struct LaneRow {
  double x1, x2, cost;
  double x1d;  ///< x1d(t) of (42) at the point
  double z1, u1, omega_hat, zeta1, zeta2, x1f, x2f, alpha1, w1, w2, eta1, eta2;
  StepStatus status;        ///< of the law at the point
  StepStatus stage_status;  ///< of the stages since the last point
};

struct LaneProblem {
  LaneLaw law = LaneLaw::proposed;
  lemmas::Z2Reading z2 = lemmas::Z2Reading::z1;  ///< proposed and no_pf
  lemmas::LawConstants<double> constants{};      ///< proposed and no_pf
  CfbConstants<double> cfb{};                    ///< LaneLaw::cfb
  int lanes = 0;                                 ///< lanes in use
  PlantParams plant[kMaxLanes] = {};
  double x0[kMaxLanes][kStateSize] = {};  ///< each lane's state at t = 0
  double step = 0;                        ///< RK4 step [s]
  std::uint64_t steps = 0;                ///< step points after t = 0
  /// Optional: x1d and its rate at the stage times (point 2i at t_i, 2i + 1 at the midpoint of
  /// step i); a point whose time is not the stage's exactly is asked of the reference hook.
  const ReferenceTable::Point* reference_points = nullptr;
  std::uint64_t reference_point_count = 0;
};

/// What the driver computes for the lane step (ctx is the driver's).
struct LaneHooks {
  void* ctx = nullptr;
  /// The measurement noise n1, n2 of lanes [0, lanes) at time t, and the first time after t at
  /// which any of them changes (the end of the hold interval; +inf without noise): the lane step
  /// keeps them until then (its stage times do not decrease).
  double (*measure)(void* ctx, double t, double* n1, double* n2) = nullptr;
  /// x1d(t) and dx1d/dt of (42).
  void (*reference)(void* ctx, double t, double* x1d, double* rate) = nullptr;
  /// The scalar eta kernel of lane k at (t, e1): the StepStatus, and z1, eta1, eta2 in out[3].
  StepStatus (*scalar_eta)(void* ctx, int k, double t, double e1, double* out) = nullptr;
  /// The rows of lanes [0, lanes) at the accepted point t (t = 0 first); false: stop stepping.
  bool (*record)(void* ctx, double t, const LaneRow* rows) = nullptr;
};

/// The step for 8 lanes (AVX-512F), 4 lanes (AVX2 and FMA) and 1 lane (any x86-64 processor).
/// Call the first two only where the processor has the instruction set.
void run_lanes_avx512(const LaneProblem& p, const LaneHooks& h) noexcept;
void run_lanes_avx2(const LaneProblem& p, const LaneHooks& h) noexcept;
void run_lanes_one(const LaneProblem& p, const LaneHooks& h) noexcept;
/// The runs the wider entries step together (at most kMaxLanes).
int lanes_of_avx2() noexcept;
int lanes_of_avx512() noexcept;

}  // namespace ppfxt::numeric::lanes
