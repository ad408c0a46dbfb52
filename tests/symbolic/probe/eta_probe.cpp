// Probe of the generated kernels, compiled twice (-O2 and -O3 -ffast-math) by tests/CMakeLists.txt;
// codegen_test.cpp runs both and compares. Prints one line per (pair, point):
//   <ubf> <pf> <index> <rc> <interior 0|1> <z1> <eta1> <eta2> <S_z1> <S_eta1> <S_eta2>
// (values in %a hex), S the largest change of the output when e1 or t (if t < Ts) moves by one
// ulp: the size of a rounding-level perturbation of the inputs, the yardstick of the comparison.
// Points: seeded (SampleStream), t over [0, 3 Ts] with t = Ts and t -> Ts- included, e1 in the
// funnel and within 1e-9 relative of its edges.
#include <cmath>
#include <cstdio>

#include "numeric/engine/sampler.hpp"
#include "ppfxt/generated/eta_kernels.hpp"

int main() {
  using namespace ppfxt;
  const ppfxt_pf_params pf{-0.24434609527920614, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5};
  const ppfxt_ubf_params ubf{1.0, 1.0, 1.0 / 7, 1.0 / 3};
  const lemmas::UbfVariant us[] = {lemmas::UbfVariant::ubf29, lemmas::UbfVariant::ubf30,
                                   lemmas::UbfVariant::ppc};
  const lemmas::PfVariant vs[] = {lemmas::PfVariant::exp, lemmas::PfVariant::sech,
                                  lemmas::PfVariant::csch, lemmas::PfVariant::coth};
  constexpr int kProbePoints = 2000;
  for (auto u : us) {
    for (auto v : vs) {
      for (int i = 0; i < kProbePoints; ++i) {
        numeric::SampleStream rs(20261212, "symbolic.codegen.fastmath", static_cast<unsigned>(i));
        double t = 3 * pf.Ts * rs.uniform01();
        if (i % 7 == 0) t = pf.Ts;
        if (i % 7 == 1) t = pf.Ts * (1 - std::pow(10.0, -15 * rs.uniform01()));
        generated::PfOut po{};
        generated::pf_eval(v, pf, t, po);
        const double w = rs.uniform01();
        double e1 = po.Kl + (po.Ku - po.Kl) * (0.05 + 0.9 * w);
        const int interior = i % 5 != 0;
        if (!interior)
          e1 = w < 0.5 ? po.Kl + std::fabs(po.Kl) * 1e-9 * rs.uniform01()
                       : po.Ku - std::fabs(po.Ku) * 1e-9 * rs.uniform01();
        generated::EtaOut o{};
        const int rc = generated::eta(u, v, pf, ubf, t, e1, o);
        double sens[3] = {0, 0, 0};
        const double moves[4][2] = {{t, std::nextafter(e1, 1e300)},
                                    {t, std::nextafter(e1, -1e300)},
                                    {std::nextafter(t, 1e300), e1},
                                    {std::nextafter(t, -1e300), e1}};
        for (const auto& mv : moves) {
          if (!(mv[0] < pf.Ts) && !(t < pf.Ts) && mv[0] != t) continue;
          if ((mv[0] < pf.Ts) != (t < pf.Ts)) continue;  // stay on the same branch
          generated::EtaOut p{};
          if (rc != 0 || generated::eta(u, v, pf, ubf, mv[0], mv[1], p) != 0) continue;
          sens[0] = std::fmax(sens[0], std::fabs(p.z1 - o.z1));
          sens[1] = std::fmax(sens[1], std::fabs(p.eta1 - o.eta1));
          sens[2] = std::fmax(sens[2], std::fabs(p.eta2 - o.eta2));
        }
        std::printf("%s %s %d %d %d %a %a %a %a %a %a\n", lemmas::ubf_name(u).data(),
                    lemmas::pf_name(v).data(), i, rc, interior, o.z1, o.eta1, o.eta2, sens[0],
                    sens[1], sens[2]);
      }
    }
  }
  return 0;
}
