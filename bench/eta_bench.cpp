// ns/call of the generated eta kernels of (31) (CSE, exp(-x) PF form) against the same three
// expressions z1, eta1, eta2 printed straight by GiNaC (naive_eta_kernels.hpp, no CSE), both
// compiled in this translation unit with the same flags. 256 seeded points inside the funnel,
// t in [0, 1.1 Ts) (Section IV parameters, m = 1/7, n = 1/3), cycled.
#include <benchmark/benchmark.h>

#include <array>
#include <string>

#include "numeric/engine/sampler.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "ppfxt/generated/naive_eta_kernels.hpp"

namespace {

using namespace ppfxt;

constexpr std::size_t kBenchPoints = 256;
const ppfxt_pf_params kPf{-0.24434609527920614, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5};
const ppfxt_ubf_params kUbf{1.0, 1.0, 1.0 / 7, 1.0 / 3};

struct Point {
  double t, e1;
};

std::array<Point, kBenchPoints> points(lemmas::PfVariant v) {
  std::array<Point, kBenchPoints> p{};
  for (std::size_t i = 0; i < kBenchPoints; ++i) {
    numeric::SampleStream rs(20261212, "bench.eta", i);
    const double t = 1.1 * kPf.Ts * rs.uniform01();
    generated::PfOut o{};
    generated::pf_eval(v, kPf, t, o);
    p[i] = {t, o.Kl + (o.Ku - o.Kl) * (0.01 + 0.98 * rs.uniform01())};
  }
  return p;
}

using NaiveKernel = int (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, double, double,
                            generated::EtaOut&) noexcept;

NaiveKernel naive_kernel(lemmas::UbfVariant u, lemmas::PfVariant v) {
  using lemmas::PfVariant;
  using lemmas::UbfVariant;
  const NaiveKernel table[3][4] = {
      {naive::eta_ubf29_exp, naive::eta_ubf29_sech, naive::eta_ubf29_csch, naive::eta_ubf29_coth},
      {naive::eta_ubf30_exp, naive::eta_ubf30_sech, naive::eta_ubf30_csch, naive::eta_ubf30_coth},
      {naive::eta_ppc_exp, naive::eta_ppc_sech, naive::eta_ppc_csch, naive::eta_ppc_coth}};
  return table[static_cast<int>(u)][static_cast<int>(v)];
}

template <class Kernel>
void run(benchmark::State& state, Kernel k, lemmas::PfVariant v) {
  const auto pts = points(v);
  std::size_t i = 0;
  generated::EtaOut out{};
  long outside = 0;
  for (auto _ : state) {
    const Point& p = pts[i++ % kBenchPoints];
    outside += k(kPf, kUbf, p.t, p.e1, out);
    benchmark::DoNotOptimize(out);
  }
  if (outside) state.SkipWithError("a benchmark point left the funnel");
}

const bool registered = [] {
  for (auto u : {lemmas::UbfVariant::ubf29, lemmas::UbfVariant::ubf30, lemmas::UbfVariant::ppc}) {
    for (auto v : {lemmas::PfVariant::exp, lemmas::PfVariant::sech, lemmas::PfVariant::csch,
                   lemmas::PfVariant::coth}) {
      const std::string pair =
          std::string(lemmas::ubf_name(u)) + "_" + std::string(lemmas::pf_name(v));
      benchmark::RegisterBenchmark(("eta_generated/" + pair).c_str(), [u, v](benchmark::State& s) {
        run(s, generated::eta_kernel(u, v), v);
      });
      benchmark::RegisterBenchmark(("eta_naive/" + pair).c_str(),
                                   [u, v](benchmark::State& s) { run(s, naive_kernel(u, v), v); });
    }
  }
  return true;
}();

}  // namespace
