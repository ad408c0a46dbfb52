/* The batch kernels of ppfxt_eta.h as a user gets them: this program is compiled the way a user
 * compiles one (`cc -O2 eta_user_harness.c -lm`, no other flag: bench/eta_user_harness.sh), and
 * times, for every UBF x PF pair, ppfxt_eta_<UBF>_<PF>_n over a batch against a loop over the
 * SymPy peer (sympy_peer.h from bench/sympy_peer.py --c: SymPy's cse and C99 printer of the same
 * formulas). The batch mixes points inside and outside the funnel (kOutsideEvery), so the
 * fallback of the outside points is part of the cost.
 *
 * Output: one line per pair, "pair peer_ns ours_ns ratio" (ns per point, the medians of kTrials
 * timings; peer and ours are timed back to back in each trial, and ratio is the median of the
 * trials' peer / ours, so that a change of the machine's load between trials moves it little),
 * after a header that names the instruction set the batch used. Before timing, the codes of both
 * must agree at every point and the values to kAgreeRel where the peer's are finite (the line
 * counts the others); otherwise the program prints the point and exits 1.
 * Usage: eta_user_harness [POINTS]   (default kDefaultPoints) */
#define _POSIX_C_SOURCE 199309L /* clock_gettime also under -std=c99 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ppfxt_eta.h"
#include "sympy_peer.h"

/* How the header's PPFXT_ETA_SIMD came out (older headers leave it undefined by default). */
#ifdef PPFXT_ETA_SIMD
#define PPFXT_STR2(x) #x
#define PPFXT_STR(x) PPFXT_STR2(x)
#define kSimdSetting "PPFXT_ETA_SIMD=" PPFXT_STR(PPFXT_ETA_SIMD)
#else
#define kSimdSetting "PPFXT_ETA_SIMD undefined"
#endif

/* Points per batch (the measurement: 4096). */
#define kDefaultPoints 4096
/* One point in kOutsideEvery lies outside the funnel (5%). */
#define kOutsideEvery 20
/* Timings per pair and kernel; the median is reported. */
#define kTrials 15
/* The batch is repeated until one timing takes at least this long (ns): the clock's resolution
 * is then far below the time measured. */
#define kMinTrialNs 2.0e6
/* Relative agreement of the peer with the kernel required before timing (both are accurate
 * to about 1e-12 at these parameters; a transcription error is far larger). */
#define kAgreeRel 1e-9

typedef int (*scalar_fn)(const ppfxt_pf_params*, const ppfxt_ubf_params*, double, double,
                         ppfxt_eta*);
typedef size_t (*batch_fn)(const ppfxt_pf_params*, const ppfxt_ubf_params*, size_t, const double*,
                           const double*, double*, double*, double*, int*);
typedef void (*pf_fn)(const ppfxt_pf_params*, double, double*, double*, double*, double*);

struct pair {
  const char* name;
  scalar_fn peer;
  batch_fn batch;
  pf_fn pf;
};

#define PAIR(U, P) \
  { #U "_" #P, peer_eta_##U##_##P, ppfxt_eta_##U##_##P##_n, ppfxt_pf_##P }
static const struct pair kPairs[] = {PAIR(ubf29, exp),  PAIR(ubf29, sech), PAIR(ubf29, csch),
                                     PAIR(ubf29, coth), PAIR(ubf30, exp),  PAIR(ubf30, sech),
                                     PAIR(ubf30, csch), PAIR(ubf30, coth), PAIR(ppc, exp),
                                     PAIR(ppc, sech),   PAIR(ppc, csch),   PAIR(ppc, coth)};

/* The Section IV parameters of the benchmarks (bench/eta_batch_points.hpp). */
static const ppfxt_pf_params kPf = {
    -0.24434609527920614, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5};
static const ppfxt_ubf_params kUbf = {1.0, 1.0, 1.0 / 7, 1.0 / 3};

/* splitmix64: a seeded stream, the same points on every machine. */
static uint64_t next_u64(uint64_t* s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
static double uniform01(uint64_t* s) { return (double)(next_u64(s) >> 11) * 0x1.0p-53; }

static double now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

struct buffers {
  double *t, *e1, *z1, *eta1, *eta2;
  int* code;
};

/* t in [0, 1.1 Ts); inside: e1 in the middle 98% of (K_l, K_u); every kOutsideEvery-th point
 * beyond an edge by 1% to 50% of the funnel's width. */
static void make_points(const struct pair* p, size_t n, struct buffers* b) {
  uint64_t s = 20261225u;
  size_t i;
  for (i = 0; i < n; ++i) {
    double Kl, dKl, Ku, dKu;
    const double t = 1.1 * kPf.Ts * uniform01(&s), u = uniform01(&s);
    p->pf(&kPf, t, &Kl, &dKl, &Ku, &dKu);
    b->t[i] = t;
    if (i % kOutsideEvery == kOutsideEvery - 1) {
      const double beyond = (Ku - Kl) * (0.01 + 0.49 * u);
      b->e1[i] = (i / kOutsideEvery) % 2 ? Ku + beyond : Kl - beyond;
    } else {
      b->e1[i] = Kl + (Ku - Kl) * (0.01 + 0.98 * u);
    }
  }
}

static void peer_loop(const struct pair* p, size_t n, struct buffers* b) {
  size_t i;
  for (i = 0; i < n; ++i) {
    ppfxt_eta o;
    b->code[i] = p->peer(&kPf, &kUbf, b->t[i], b->e1[i], &o);
    b->z1[i] = o.z1;
    b->eta1[i] = o.eta1;
    b->eta2[i] = o.eta2;
  }
}

static void batch_call(const struct pair* p, size_t n, struct buffers* b) {
  p->batch(&kPf, &kUbf, n, b->t, b->e1, b->z1, b->eta1, b->eta2, b->code);
}

static int close_to(double a, double b) { return fabs(a - b) <= kAgreeRel * (1.0 + fabs(b)); }

static int finite3(const struct buffers* a, size_t i) {
  return isfinite(a->z1[i]) && isfinite(a->eta1[i]) && isfinite(a->eta2[i]);
}

/* 1 when the batch's codes equal the peer's at every point and its values agree where the
 * peer's are finite (the plain formula overflows to inf / inf in dK/dt as t -> Ts for some PFs;
 * *peer_nan counts those points). */
static int agrees(const struct pair* p, size_t n, struct buffers* a, struct buffers* b,
                  size_t* peer_nan) {
  size_t i;
  *peer_nan = 0;
  peer_loop(p, n, a);
  batch_call(p, n, b);
  for (i = 0; i < n; ++i) {
    if (a->code[i] != b->code[i]) {
      fprintf(stderr, "%s: point %zu (t %a, e1 %a): code %d from the peer, %d from the batch\n",
              p->name, i, b->t[i], b->e1[i], a->code[i], b->code[i]);
      return 0;
    }
    if (b->code[i] != PPFXT_OK) continue;
    if (!finite3(a, i)) {
      ++*peer_nan;
      continue;
    }
    if (!close_to(a->z1[i], b->z1[i]) || !close_to(a->eta1[i], b->eta1[i]) ||
        !close_to(a->eta2[i], b->eta2[i])) {
      fprintf(stderr, "%s: point %zu (t %a, e1 %a): peer %a %a %a, batch %a %a %a\n", p->name, i,
              b->t[i], b->e1[i], a->z1[i], a->eta1[i], a->eta2[i], b->z1[i], b->eta1[i],
              b->eta2[i]);
      return 0;
    }
  }
  return 1;
}

/* ns per point of one timing of f, repeated reps times. */
static double time_ns(void (*f)(const struct pair*, size_t, struct buffers*), const struct pair* p,
                      size_t n, struct buffers* b, long reps) {
  long r;
  const double start = now_ns();
  for (r = 0; r < reps; ++r) f(p, n, b);
  return (now_ns() - start) / ((double)reps * (double)n);
}

static long reps_for(void (*f)(const struct pair*, size_t, struct buffers*), const struct pair* p,
                     size_t n, struct buffers* b) {
  long reps = 1;
  while (time_ns(f, p, n, b, reps) * (double)reps * (double)n < kMinTrialNs) reps *= 2;
  return reps;
}

static int alloc(struct buffers* b, size_t n) {
  b->t = malloc(n * sizeof *b->t);
  b->e1 = malloc(n * sizeof *b->e1);
  b->z1 = malloc(n * sizeof *b->z1);
  b->eta1 = malloc(n * sizeof *b->eta1);
  b->eta2 = malloc(n * sizeof *b->eta2);
  b->code = malloc(n * sizeof *b->code);
  return b->t && b->e1 && b->z1 && b->eta1 && b->eta2 && b->code;
}

int main(int argc, char** argv) {
  size_t n = kDefaultPoints, k;
  struct buffers a, b;
  const int isa = ppfxt_eta_best_isa();
  if (argc > 2 || (argc == 2 && (n = strtoul(argv[1], 0, 10)) == 0)) {
    fprintf(stderr, "usage: eta_user_harness [POINTS]   (POINTS a positive integer)\n");
    return 2;
  }
  if (!alloc(&a, n) || !alloc(&b, n)) {
    fprintf(stderr, "eta_user_harness: out of memory for %zu points\n", n);
    return 3;
  }
  printf("# %zu points, 1 in %d outside the funnel; batch: %s (%s)\n", n, kOutsideEvery,
         isa == PPFXT_ISA_AVX512 ? "AVX-512"
         : isa == PPFXT_ISA_AVX2 ? "AVX2"
                                 : "scalar loop",
         kSimdSetting);
  printf("# pair peer_ns_per_point ours_ns_per_point peer/ours\n");
  for (k = 0; k < sizeof kPairs / sizeof kPairs[0]; ++k) {
    const struct pair* p = &kPairs[k];
    double peer[kTrials], ours[kTrials], ratio[kTrials];
    long peer_reps, our_reps;
    size_t peer_nan;
    int trial;
    make_points(p, n, &a);
    memcpy(b.t, a.t, n * sizeof *a.t);
    memcpy(b.e1, a.e1, n * sizeof *a.e1);
    if (!agrees(p, n, &a, &b, &peer_nan)) return 1;
    peer_reps = reps_for(peer_loop, p, n, &a);
    our_reps = reps_for(batch_call, p, n, &b);
    for (trial = 0; trial < kTrials; ++trial) {
      peer[trial] = time_ns(peer_loop, p, n, &a, peer_reps);
      ours[trial] = time_ns(batch_call, p, n, &b, our_reps);
      ratio[trial] = peer[trial] / ours[trial];
    }
    qsort(peer, kTrials, sizeof peer[0], cmp_double);
    qsort(ours, kTrials, sizeof ours[0], cmp_double);
    qsort(ratio, kTrials, sizeof ratio[0], cmp_double);
    printf("%s %.2f %.2f %.2f", p->name, peer[kTrials / 2], ours[kTrials / 2], ratio[kTrials / 2]);
    if (peer_nan) printf("   # the peer's values are not finite at %zu points", peer_nan);
    printf("\n");
  }
  return 0;
}
