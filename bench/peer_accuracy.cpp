// ppfxt_peer_accuracy: how far the SymPy peer of the benchmarks (bench/sympy_peer.py) is from the
// generated kernels, which are within 1e-12 relative of GiNaC at 60 digits
// (tests/symbolic/codegen_test.cpp, b = 1e-4 and 1e-6 among its sets) and so serve as the
// reference here. For every UBF x PF pair and b_l = b_u = b in {0.5, 1e-2, 1e-4, 1e-6} (the
// other parameters Section IV's, m = 1/7, n = 1/3): the largest relative difference in z1,
// eta1, eta2 over t in {1e-7, ..., 1}, e1 at 30 % of the funnel's width (mid-funnel, ppc's z1
// and the symmetric funnel's eta2 are 0). It shows what the kernels' expm1 buys over the peer's
// 1 - exp (bench/README.md). Prints one line per pair; exit 1 if a point is not inside the
// funnel for both.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "ppfxt/generated/eta_kernels.hpp"
#include "ppfxt/generated/sympy_peer.hpp"

namespace {

using namespace ppfxt;
using Kernel = int (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, double, double,
                       generated::EtaOut&) noexcept;

struct Pair {
  const char* name;
  lemmas::UbfVariant u;
  lemmas::PfVariant v;
  Kernel peer;
};
// clang-format off
#define PPFXT_PAIR(U, P) Pair{#U "_" #P, lemmas::UbfVariant::U, lemmas::PfVariant::P, &sympy_peer::eta_##U##_##P}
#define PPFXT_PAIRS_OF(U) PPFXT_PAIR(U, exp), PPFXT_PAIR(U, sech), PPFXT_PAIR(U, csch), PPFXT_PAIR(U, coth)
const Pair kPairs[] = {PPFXT_PAIRS_OF(ubf29), PPFXT_PAIRS_OF(ubf30), PPFXT_PAIRS_OF(ppc)};
#undef PPFXT_PAIRS_OF
#undef PPFXT_PAIR
// clang-format on
constexpr double kB[] = {0.5, 1e-2, 1e-4, 1e-6};
constexpr double kTimes[] = {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.5, 1.0};

}  // namespace

int main() {
  const ppfxt_ubf_params ubf{1.0, 1.0, 1.0 / 7, 1.0 / 3};
  std::printf("%-11s", "pair");
  for (double b : kB) std::printf("  b = %-8g", b);
  std::printf("\n");
  for (const Pair& p : kPairs) {
    std::printf("%-11s", p.name);
    for (double b : kB) {
      const ppfxt_pf_params pf{-0.24434609527920614, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, b, 1.0, b};
      double worst = 0.0;
      for (double t : kTimes) {
        generated::PfOut k{};
        generated::pf_eval(p.v, pf, t, k);
        const double e1 = k.Kl + 0.3 * (k.Ku - k.Kl);
        generated::EtaOut ref{}, peer{};
        if (generated::eta(p.u, p.v, pf, ubf, t, e1, ref) != generated::kOk ||
            p.peer(pf, ubf, t, e1, peer) != 0) {
          std::printf("\n%s: b = %g, t = %g is not inside the funnel for both\n", p.name, b, t);
          return 1;
        }
        for (const auto& [x, y] : {std::pair{peer.z1, ref.z1}, std::pair{peer.eta1, ref.eta1},
                                   std::pair{peer.eta2, ref.eta2}}) {
          worst = std::max(worst, std::fabs(x - y) / std::fabs(y));
        }
      }
      std::printf("  %-12.2e", worst);
    }
    std::printf("\n");
  }
  return 0;
}
