/* ppfxt_eta.h's batch kernels as a user compiles them (`cc -O2 batch_default.c -lm`, with or
 * without -DPPFXT_ETA_SIMD=0), for codegen_output_test.cpp. For every UBF x PF pair at points
 * inside and outside the funnel (one in kOutsideEvery outside, t in [0, 1.1 Ts) so some at or
 * after Ts), it compares ppfxt_eta_<UBF>_<PF>_n with the scalar kernel point by point and prints
 *   vector <0|1> isa <ppfxt_eta_best_isa()>
 *   <pair> <points> <code mismatches> <points with bit-identical values> <largest difference
 *   of z1, eta1, eta2 relative to max(|scalar value|, 1) where both codes are 0>
 * and exits 0 (the test judges the numbers). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "ppfxt_eta.h"

#define kPoints 1003
#define kOutsideEvery 20

typedef int (*scalar_fn)(const ppfxt_pf_params*, const ppfxt_ubf_params*, double, double,
                         ppfxt_eta*);
typedef size_t (*batch_fn)(const ppfxt_pf_params*, const ppfxt_ubf_params*, size_t, const double*,
                           const double*, double*, double*, double*, int*);
typedef void (*pf_fn)(const ppfxt_pf_params*, double, double*, double*, double*, double*);

struct pair {
  const char* name;
  scalar_fn scalar;
  batch_fn batch;
  pf_fn pf;
};
#define PAIR(U, P) \
  { #U "_" #P, ppfxt_eta_##U##_##P, ppfxt_eta_##U##_##P##_n, ppfxt_pf_##P }
#define PAIRS_OF(U) \
  PAIR(U, exp), PAIR(U, sech), PAIR(U, csch), PAIR(U, coth), PAIR(U, coth_as_printed)
static const struct pair kPairs[] = {PAIRS_OF(ubf29), PAIRS_OF(ubf30), PAIRS_OF(ppc)};

static const ppfxt_pf_params kPf = {
    -0.24434609527920614, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5};
static const ppfxt_ubf_params kUbf = {1.0, 1.0, 1.0 / 7, 1.0 / 3};

static double uniform01(uint64_t* s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return (double)((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

static double rel(double a, double b) {
  const double d = fabs(a - b), m = fabs(b) > 1.0 ? fabs(b) : 1.0;
  return d / m;
}

int main(void) {
  static double t[kPoints], e1[kPoints], z1[kPoints], eta1[kPoints], eta2[kPoints];
  static int code[kPoints];
  size_t k, i;
#ifdef PPFXT_ETA_SIMD_X86
  printf("vector 1 isa %d\n", ppfxt_eta_best_isa());
#else
  printf("vector 0 isa %d\n", ppfxt_eta_best_isa());
#endif
  for (k = 0; k < sizeof kPairs / sizeof kPairs[0]; ++k) {
    const struct pair* p = &kPairs[k];
    uint64_t s = 20261225u;
    long mismatches = 0, identical = 0;
    double worst = 0.0;
    for (i = 0; i < kPoints; ++i) {
      double Kl, dKl, Ku, dKu;
      const double u = uniform01(&s);
      t[i] = 1.1 * kPf.Ts * uniform01(&s);
      p->pf(&kPf, t[i], &Kl, &dKl, &Ku, &dKu);
      if (i % kOutsideEvery == kOutsideEvery - 1) {
        const double beyond = (Ku - Kl) * (0.01 + 0.49 * u);
        e1[i] = (i / kOutsideEvery) % 2 ? Ku + beyond : Kl - beyond;
      } else {
        e1[i] = Kl + (Ku - Kl) * (0.01 + 0.98 * u);
      }
    }
    p->batch(&kPf, &kUbf, kPoints, t, e1, z1, eta1, eta2, code);
    for (i = 0; i < kPoints; ++i) {
      ppfxt_eta o;
      const int rc = p->scalar(&kPf, &kUbf, t[i], e1[i], &o);
      if (rc != code[i]) {
        ++mismatches;
        continue;
      }
      if (rc != PPFXT_OK) {
        ++identical;
        continue;
      }
      if (o.z1 == z1[i] && o.eta1 == eta1[i] && o.eta2 == eta2[i]) ++identical;
      worst = fmax(worst, fmax(rel(z1[i], o.z1), fmax(rel(eta1[i], o.eta1), rel(eta2[i], o.eta2))));
    }
    printf("%s %d %ld %ld %.3e\n", p->name, kPoints, mismatches, identical, worst);
  }
  return 0;
}
