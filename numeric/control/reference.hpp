// The reference of Section IV, (42): x1d(t) = A sin(omega t + phi), with the paper's
// A = pi/18 rad, omega = 0.3 pi rad/s, phi = -pi/2. Smooth and bounded with bounded derivatives
// (Assumption 1). Hot path: noexcept. Preconditions: finite A, omega, phi (scenario check).
//
// ReferenceTable holds x1d and its rate at the times the fixed-step RK4 of the simulations
// evaluates (t_i = i h and t_i + (t_(i+1) - t_i)/2), computed by Reference itself: a campaign's
// runs look them up instead of evaluating sin and cos per run (the values are bit for bit the
// same). Its constructor allocates 3 doubles per half step (about 10 MB for Sim II).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace ppfxt::numeric {

struct Reference {
  double amplitude = 0;  ///< A [rad] (42): pi/18
  double omega = 0;      ///< omega [rad/s] (42): 0.3 pi
  double phase = 0;      ///< phi [rad] (42): -pi/2

  double value(double t) const noexcept { return amplitude * std::sin(omega * t + phase); }
  double rate(double t) const noexcept { return amplitude * omega * std::cos(omega * t + phase); }
  bool operator==(const Reference&) const = default;
};

/// Reference at the stage times of `steps` RK4 steps of size `step` (> 0).
class ReferenceTable {
 public:
  ReferenceTable(const Reference& r, double step, std::uint64_t steps) : r_(r), step_(step) {
    at_.resize(2 * steps + 1);
    double t = 0;
    for (std::uint64_t i = 0; i <= steps; ++i) {
      at_[2 * i] = {t, r.value(t), r.rate(t)};
      if (i == steps) break;
      const double t_next = static_cast<double>(i + 1) * step;
      const double t_mid = t + 0.5 * (t_next - t);
      at_[2 * i + 1] = {t_mid, r.value(t_mid), r.rate(t_mid)};
      t = t_next;
    }
  }
  const Reference& reference() const noexcept { return r_; }
  double step() const noexcept { return step_; }

  /// One tabulated time: point 2i is t_i, point 2i + 1 the midpoint stage of step i.
  struct Point {
    double t = 0, x1d = 0, rate = 0;
  };
  const Point* points() const noexcept { return at_.data(); }
  std::uint64_t size() const noexcept { return at_.size(); }

 private:
  Reference r_;
  double step_;
  std::vector<Point> at_;
};

}  // namespace ppfxt::numeric
