#include "numeric/control/plant.hpp"

#include <stdexcept>
#include <string>

namespace ppfxt::numeric {

namespace {
void need(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}
}  // namespace

double derive_effective_mass(const MassData& m, double L_a) {
  need(L_a > 0, "plant.L_a must be > 0 (arm length in (1))");
  need(m.m_body > 0, "plant.m_body must be > 0");
  need(m.m_counterweight >= 0, "plant.m_counterweight must be >= 0");
  need(m.L_w >= 0, "plant.L_w must be >= 0");
  return m.m_body - m.m_counterweight * m.L_w / L_a;
}

void validate(const PlantParams& p) {
  need(p.J_alpha > 0 && std::isfinite(p.J_alpha), "plant.J_alpha must be > 0 (inertia in (1))");
  need(p.L_a > 0 && std::isfinite(p.L_a), "plant.L_a must be > 0 (arm length in (1))");
  need(p.g > 0 && std::isfinite(p.g), "plant.g must be > 0 (gravity in (1))");
  need(std::isfinite(p.m_e), "plant.m_e must be finite");
  need(p.d_amp >= 0 && std::isfinite(p.d_amp), "plant.d_amp must be >= 0 (d1 of Section IV)");
  need(p.d_freq >= 0 && std::isfinite(p.d_freq), "plant.d_freq must be >= 0 (d1 of Section IV)");
  need(std::isfinite(p.d_phase), "plant.d_phase must be finite (d1 of Section IV)");
  if (p.saturate) {
    need(p.K_f > 0 && std::isfinite(p.K_f), "plant.K_f must be > 0 when saturation is on");
    need(p.V_max > 0 && std::isfinite(p.V_max), "plant.V_max must be > 0 when saturation is on");
  }
}

}  // namespace ppfxt::numeric
