// The benchmark's formula kernels naive::eta_<pair>_formula (symbolic/codegen_baselines.hpp):
// the hot path of generated::eta_<pair> without its checks. Where the kernel takes its hot path
// (parameters inside the box, t and e1 inside the funnel and away from the guards) the two agree
// bit for bit in every output, so eta_formula against eta_scalar in bench/ measures the checks
// and nothing else; where a check decides (an invalid field) they differ.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "ppfxt/generated/eta_kernels.hpp"
#include "ppfxt/generated/naive_eta_kernels.hpp"

namespace ppfxt::symbolic {
namespace {

using lemmas::PfVariant;
using lemmas::UbfVariant;
using Kernel = int (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, double, double,
                       generated::EtaOut&) noexcept;

struct Pair {
  const char* name;
  UbfVariant u;
  PfVariant v;
  Kernel formula;
};
// clang-format off
#define PPFXT_PAIR(U, P) Pair{#U "_" #P, UbfVariant::U, PfVariant::P, &naive::eta_##U##_##P##_formula}
#define PPFXT_PAIRS_OF(U) PPFXT_PAIR(U, exp), PPFXT_PAIR(U, sech), PPFXT_PAIR(U, csch), PPFXT_PAIR(U, coth)
const Pair kPairs[] = {PPFXT_PAIRS_OF(ubf29), PPFXT_PAIRS_OF(ubf30), PPFXT_PAIRS_OF(ppc)};
#undef PPFXT_PAIRS_OF
#undef PPFXT_PAIR
// clang-format on

// Section IV's funnel (the benchmark's set): inside the box of the double evaluation.
const ppfxt_pf_params kPf{-0.24434609527920614, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5};
const ppfxt_ubf_params kUbf{1.0, 1.0, 1.0 / 7, 1.0 / 3};
// Grid: t in (0, Ts - 0.06] (away from t = 0's exact test and from the dK/dt guard near Ts,
// where dK/dt of sech, csch and coth underflows) and past Ts; e1 across the funnel's inside.
constexpr int kTimes = 20;
constexpr int kLevels = 9;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const generated::EtaOut& a, const generated::EtaOut& b) {
  return same_bits(a.z1, b.z1) && same_bits(a.eta1, b.eta1) && same_bits(a.eta2, b.eta2) &&
         same_bits(a.Kl, b.Kl) && same_bits(a.Ku, b.Ku) && same_bits(a.dKl, b.dKl) &&
         same_bits(a.dKu, b.dKu);
}

// The code of k at (t, e1) and its outputs (all zero unless written).
int evaluate(Kernel k, const ppfxt_pf_params& pf, double t, double e1, generated::EtaOut& o) {
  o = generated::EtaOut{};
  return k(pf, kUbf, t, e1, o);
}

TEST(FormulaKernels, AreTheKernelsHotPathBitForBit) {
  for (const Pair& p : kPairs) {
    const Kernel scalar = generated::eta_kernel(p.u, p.v);
    int compared = 0;
    for (int i = 1; i <= kTimes + 2; ++i) {
      const double t = i <= kTimes ? (kPf.Ts - 0.06) * i / kTimes : kPf.Ts * (1.0 + (i - kTimes));
      generated::PfOut k{};
      generated::pf_eval(p.v, kPf, t, k);
      for (int j = 1; j <= kLevels; ++j) {
        const double e1 = k.Kl + (k.Ku - k.Kl) * j / (kLevels + 1);
        generated::EtaOut a, b;
        const int ra = evaluate(scalar, kPf, t, e1, a);
        const int rb = evaluate(p.formula, kPf, t, e1, b);
        ASSERT_EQ(ra, generated::kOk) << p.name << " t=" << t << " e1=" << e1;
        EXPECT_EQ(rb, ra) << p.name << " t=" << t << " e1=" << e1;
        EXPECT_TRUE(same(a, b)) << p.name << " t=" << t << " e1=" << e1 << ": eta2 " << a.eta2
                                << " vs " << b.eta2;
        ++compared;
      }
    }
    EXPECT_EQ(compared, (kTimes + 2) * kLevels) << p.name;
  }
}

TEST(FormulaKernels, LackTheKernelsChecks) {
  for (const Pair& p : kPairs) {
    const Kernel scalar = generated::eta_kernel(p.u, p.v);
    // Ts < 0 violates the PF's domain (Ts > 0): the kernel refuses; the formula takes t >= Ts,
    // K = K_inf, and returns a number for the meaningless funnel.
    ppfxt_pf_params bad = kPf;
    bad.Ts = -1.2;
    generated::EtaOut a, b;
    EXPECT_EQ(evaluate(scalar, bad, 0.5, 0.0, a), generated::kInvalidParameter) << p.name;
    EXPECT_EQ(evaluate(p.formula, bad, 0.5, 0.0, b), generated::kOk) << p.name;
  }
}

}  // namespace
}  // namespace ppfxt::symbolic
