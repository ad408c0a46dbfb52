// libFuzzer target: the generated kernels on arbitrary doubles. The input gives the 14 parameter
// fields, t and e1 as raw 64-bit patterns (any double: NaN, Inf, subnormal, huge) and one byte
// choosing the UBF x PF pair. Checked against the header's contract (ppfxt_eta.h): the code is
// 0..3; 2 exactly when the documented domain is left; 0 only with finite outputs; out untouched
// unless 0; the C header and the C++ header give the same code and the same outputs (except
// that the C++ kernel, which also returns K and dK/dt, may say 3 where the C one says 0).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "ppfxt/generated/eta_kernels.hpp"
#include "ppfxt_eta.h"

namespace {

using CKernel = int (*)(const ppfxt_pf_params*, const ppfxt_ubf_params*, double, double,
                        ppfxt_eta*);
const CKernel kC[3][5] = {{ppfxt_eta_ubf29_exp, ppfxt_eta_ubf29_sech, ppfxt_eta_ubf29_csch,
                           ppfxt_eta_ubf29_coth, ppfxt_eta_ubf29_coth_as_printed},
                          {ppfxt_eta_ubf30_exp, ppfxt_eta_ubf30_sech, ppfxt_eta_ubf30_csch,
                           ppfxt_eta_ubf30_coth, ppfxt_eta_ubf30_coth_as_printed},
                          {ppfxt_eta_ppc_exp, ppfxt_eta_ppc_sech, ppfxt_eta_ppc_csch,
                           ppfxt_eta_ppc_coth, ppfxt_eta_ppc_coth_as_printed}};

bool is_finite(double x) { return std::isfinite(x); }
bool pos(double x) { return is_finite(x) && x > 0; }

/// The documented domain, read from the header comment (not from the generated checks).
bool in_domain(const double* f, int u, int v) {
  if (!is_finite(f[0])) return false;
  for (int i = 1; i <= 5; ++i)
    if (!pos(f[i])) return false;
  if (v != 0) {
    for (int i = 6; i <= 9; ++i)
      if (!(i == 8 && v == 4) && !pos(f[i])) return false;
  }
  if (u != 2) {
    for (int i = 10; i <= 13; ++i)
      if (!pos(f[i])) return false;
  }
  return f[14] >= 0 && is_finite(f[14]) && is_finite(f[15]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kDoubles = 16;
  if (size < kDoubles * 8 + 1) return 0;
  double f[kDoubles];
  std::memcpy(f, data, sizeof f);
  const int pick = data[kDoubles * 8] % 15;
  const int u = pick / 5, v = pick % 5;
  const ppfxt_pf_params pf{f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8], f[9]};
  const ppfxt_ubf_params ubf{f[10], f[11], f[12], f[13]};
  const double t = f[14], e1 = f[15];
  constexpr double kSentinel = 4242.0;
  ppfxt_eta c{kSentinel, kSentinel, kSentinel};
  const int rc = kC[u][v](&pf, &ubf, t, e1, &c);
  using ppfxt::lemmas::PfVariant;
  using ppfxt::lemmas::UbfVariant;
  const UbfVariant uv[] = {UbfVariant::ubf29, UbfVariant::ubf30, UbfVariant::ppc};
  const PfVariant pv[] = {PfVariant::exp, PfVariant::sech, PfVariant::csch, PfVariant::coth,
                          PfVariant::coth};
  ppfxt::generated::EtaOut o{kSentinel, kSentinel, kSentinel, kSentinel,
                             kSentinel, kSentinel, kSentinel};
  const int rcpp = ppfxt::generated::eta(uv[u], pv[v], pf, ubf, t, e1, o, v == 4);
  // The C++ kernel also returns K and dK/dt: it may say 3 where C (z1, eta1, eta2 only) says 0.
  if (rc < 0 || rc > PPFXT_FUNNEL_CROSSED ||
      !(rc == rcpp || (rc == PPFXT_OK && rcpp == PPFXT_NOT_REPRESENTABLE))) {
    std::abort();
  }
  if ((rc == PPFXT_INVALID_PARAMETER) != !in_domain(f, u, v)) std::abort();
  if (rc == PPFXT_OK) {
    for (double y : {c.z1, c.eta1, c.eta2})
      if (!is_finite(y)) std::abort();
    if (rcpp == PPFXT_OK) {
      for (double y : {o.Kl, o.Ku, o.dKl, o.dKu})
        if (!is_finite(y)) std::abort();
      if (c.z1 != o.z1 || c.eta1 != o.eta1 || c.eta2 != o.eta2) std::abort();
    }
  }
  if (rcpp != PPFXT_OK) {
    if (o.z1 != kSentinel || o.Kl != kSentinel || o.dKu != kSentinel) std::abort();
  }
  if (rc != PPFXT_OK) {
    if (c.z1 != kSentinel || c.eta1 != kSentinel || c.eta2 != kSentinel) std::abort();
  }
  return 0;
}
