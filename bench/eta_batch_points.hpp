// The points and checks the batch benchmarks share (eta_batch_bench.cpp,
// eta_batch_sleef_bench.cpp): 256 seeded points inside the funnel of one PF, t in [0, 1.1 Ts),
// Section IV parameters with m = 1/7, n = 1/3 (the set of eta_bench.cpp), and the comparison of a
// kernel's values with the scalar kernel's before a benchmark is timed.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "numeric/engine/sampler.hpp"
#include "ppfxt/generated/eta_kernels.hpp"

namespace ppfxt::bench_eta {

inline constexpr std::size_t kBenchPoints = 256;
/// Relative agreement required of a kernel with the scalar one before it is timed (the kernels
/// are accurate to 1e-12; a transcription error is far larger).
inline constexpr double kAgreeRel = 1e-9;
inline const ppfxt_pf_params kPf{
    -0.24434609527920614, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5};
inline const ppfxt_ubf_params kUbf{1.0, 1.0, 1.0 / 7, 1.0 / 3};

using BatchFn = std::size_t (*)(int, const ppfxt_pf_params&, const ppfxt_ubf_params&, std::size_t,
                                const double*, const double*, double*, double*, double*,
                                int*) noexcept;
using ScalarFn = int (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, double, double,
                         generated::EtaOut&) noexcept;

struct Points {
  std::array<double, kBenchPoints> t, e1;
};
struct Outputs {
  std::array<double, kBenchPoints> z1{}, eta1{}, eta2{};
  std::array<int, kBenchPoints> code{};
};

inline Points points(lemmas::PfVariant v) {
  Points p{};
  for (std::size_t i = 0; i < kBenchPoints; ++i) {
    numeric::SampleStream rs(20261212, "bench.eta", i);
    const double t = 1.1 * kPf.Ts * rs.uniform01();
    generated::PfOut o{};
    generated::pf_eval(v, kPf, t, o);
    p.t[i] = t;
    p.e1[i] = o.Kl + (o.Ku - o.Kl) * (0.01 + 0.98 * rs.uniform01());
  }
  return p;
}

inline bool close(double a, double b) { return std::fabs(a - b) <= kAgreeRel * (1 + std::fabs(b)); }

/// k at every point, outputs stored (the loop the scalar and peer benchmarks time).
inline void loop(ScalarFn k, const Points& p, Outputs& o) {
  for (std::size_t i = 0; i < kBenchPoints; ++i) {
    generated::EtaOut r;
    o.code[i] = k(kPf, kUbf, p.t[i], p.e1[i], r);
    o.z1[i] = r.z1;
    o.eta1[i] = r.eta1;
    o.eta2[i] = r.eta2;
  }
}

/// Every point inside (code 0) for both, values within kAgreeRel.
inline bool loop_agrees(ScalarFn k, ScalarFn scalar, const Points& p) {
  Outputs a, b;
  loop(k, p, a);
  loop(scalar, p, b);
  for (std::size_t i = 0; i < kBenchPoints; ++i) {
    if (a.code[i] != 0 || b.code[i] != 0) return false;
    if (!close(a.z1[i], b.z1[i]) || !close(a.eta1[i], b.eta1[i]) || !close(a.eta2[i], b.eta2[i]))
      return false;
  }
  return true;
}

inline bool batch_agrees(BatchFn batch, int isa, ScalarFn scalar, const Points& p, Outputs& o) {
  Outputs b;
  loop(scalar, p, b);
  if (batch(isa, kPf, kUbf, kBenchPoints, p.t.data(), p.e1.data(), o.z1.data(), o.eta1.data(),
            o.eta2.data(), o.code.data()) != kBenchPoints)
    return false;
  for (std::size_t i = 0; i < kBenchPoints; ++i) {
    if (b.code[i] != 0) return false;
    if (!close(o.z1[i], b.z1[i]) || !close(o.eta1[i], b.eta1[i]) || !close(o.eta2[i], b.eta2[i]))
      return false;
  }
  return true;
}

}  // namespace ppfxt::bench_eta
