// Tests of numeric/control/plant.hpp: the elevation channel of (1) with the Quanser data.
#include "numeric/control/plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace ppfxt::numeric {
namespace {

// A few ulps of the handful of operations in each formula.
constexpr double kRelTol = 1e-14;

PlantParams quanser() {
  PlantParams p;
  p.J_alpha = 0.91;
  p.L_a = 0.6604;
  p.g = 9.81;
  p.m_e = derive_effective_mass(MassData{1.15, 1.87, 0.4699}, p.L_a);
  p.d_amp = 0.3;
  p.d_freq = 2.0;
  p.K_f = 0.22;
  p.V_max = 24.0;
  return p;
}

TEST(Plant, EffectiveMassFromGravityTorque) {
  // m_e L_a = m_body L_a - m_w L_w: 1.15 * 0.6604 - 1.87 * 0.4699 = 0.75946 - 0.878713 = -0.119253
  const double me = derive_effective_mass(MassData{1.15, 1.87, 0.4699}, 0.6604);
  EXPECT_NEAR(me * 0.6604, 0.75946 - 0.878713, 1e-15);
  EXPECT_NEAR(me, -0.18057692307692308, 1e-15);
  EXPECT_LT(me, 0);  // the published counterweight outweighs the body (see sim1.toml)
}

TEST(Plant, RhsKnownValue) {
  const PlantParams p = quanser();
  double dx1 = 0, dx2 = 0;
  // At x1 = 0, t = pi/4 (d1 = 0.3 sin(pi/2) = 0.3), u1 = 2 N:
  // dx2 = 0.6604/0.91 * 2 - 9.81/0.91 * m_e * 0.6604 + 0.3
  const double t = std::acos(-1.0) / 4;
  plant_rhs(p, t, 0.0, 1.25, 2.0, dx1, dx2);
  EXPECT_EQ(dx1, 1.25);
  const double expect = 0.6604 / 0.91 * 2 - 9.81 / 0.91 * p.m_e * 0.6604 + 0.3;
  EXPECT_NEAR(dx2, expect, kRelTol * std::fabs(expect));
}

TEST(Plant, SaturationOffByDefaultAndClampsWhenOn) {
  PlantParams p = quanser();
  EXPECT_EQ(applied_thrust(p, 100.0), 100.0);
  p.saturate = true;
  const double limit = 2 * 0.22 * 24.0;  // 10.56 N
  EXPECT_DOUBLE_EQ(applied_thrust(p, 100.0), limit);
  EXPECT_DOUBLE_EQ(applied_thrust(p, -100.0), -limit);
  EXPECT_EQ(applied_thrust(p, 3.0), 3.0);
}

TEST(Plant, ValidateNamesTheParameter) {
  PlantParams p = quanser();
  p.J_alpha = 0;
  try {
    validate(p);
    FAIL() << "J_alpha = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("J_alpha"), std::string::npos);
  }
  p = quanser();
  p.saturate = true;
  p.V_max = -1;
  EXPECT_THROW(validate(p), std::invalid_argument);
  EXPECT_THROW(derive_effective_mass(MassData{0, 1, 1}, 0.66), std::invalid_argument);
}

}  // namespace
}  // namespace ppfxt::numeric
