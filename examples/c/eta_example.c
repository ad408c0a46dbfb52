/* Downstream example (C99): the generated kernel ppfxt_eta_ubf29_exp of the installed
 * ppfxt_eta.h -- the barrier (29) with m = n = 1/7 in the funnel (21)-(22) of the paper's Sim I
 * (e0 = x1(0) - x1d(0) = -0.2443, Delta = Delta_bar = 0.05, e_inf = ebar_inf = 0.03, Ts = 1.2 s;
 * scenarios/sim1.toml) -- at a few points inside the funnel, one outside it, one with t < 0,
 * and once with an invalid parameter (Ts = 0).
 * Prints one line per point: "t e1 code z1 eta1 eta2", every double with 17 significant digits
 * (so it reads back exactly), NaN where the code is not PPFXT_OK (the kernel leaves its output
 * untouched there), then "invalid Ts code NAME" for the invalid parameter. Exit 0 when every
 * code is the one the point was chosen for, 1 otherwise. */
#include <ppfxt_eta.h>
#include <stdio.h>

/* One evaluation point and the code the kernel must return there. */
struct point {
  double t, e1;
  int expected;
};

int main(void) {
  const ppfxt_pf_params pf = {-0.2443, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 1.0, 1.0, 1.0};
  const ppfxt_ubf_params ubf = {1.0, 1.0, 1.0 / 7.0, 1.0 / 7.0};
  const struct point points[] = {
      {0.0, -0.2443, PPFXT_OK},             /* t = 0: the middle of (e0 - Delta, e0 + Delta) */
      {0.3, -0.13, PPFXT_OK},               /* K_l(0.3) = -0.172, K_u(0.3) = -0.0905 */
      {0.6, -0.05, PPFXT_OK},               /* K_l(0.6) = -0.0786, K_u(0.6) = -0.0113 */
      {0.9, 0.0, PPFXT_OK},                 /* K_l(0.9) = -0.0333, K_u(0.9) = 0.0272 */
      {1.2, 0.01, PPFXT_OK},                /* t = Ts: K = -e_inf, ebar_inf exactly */
      {2.0, -0.029, PPFXT_OK},              /* settled, 0.001 from K_l */
      {0.6, 0.0, PPFXT_OUTSIDE_FUNNEL},     /* above K_u(0.6) */
      {-1.0, 0.0, PPFXT_INVALID_PARAMETER}, /* t < 0 is outside the domain */
  };
  const int n = (int)(sizeof points / sizeof points[0]);
  ppfxt_pf_params bad = pf;
  ppfxt_eta out;
  int i, failures = 0, rc;

  printf("# ppfxt_eta_ubf29_exp, Sim I funnel (exp PF, Ts = 1.2), barrier (29), m = n = 1/7\n");
  printf("# t e1 code z1 eta1 eta2\n");
  for (i = 0; i < n; ++i) {
    rc = ppfxt_eta_ubf29_exp(&pf, &ubf, points[i].t, points[i].e1, &out);
    if (rc == PPFXT_OK) {
      printf("%.17g %.17g %d %.17g %.17g %.17g\n", points[i].t, points[i].e1, rc, out.z1, out.eta1,
             out.eta2);
    } else {
      printf("%.17g %.17g %d NaN NaN NaN\n", points[i].t, points[i].e1, rc);
    }
    if (rc != points[i].expected) {
      fprintf(stderr, "eta_example: t = %g, e1 = %g: code %d, expected %d\n", points[i].t,
              points[i].e1, rc, points[i].expected);
      ++failures;
    }
  }
  bad.Ts = 0.0;
  rc = ppfxt_eta_ubf29_exp(&bad, &ubf, 0.5, -0.2443, &out);
  printf(
      "invalid Ts %d %s\n", rc,
      rc == PPFXT_INVALID_PARAMETER ? ppfxt_eta_ubf29_exp_invalid(&bad, &ubf, 0.5, -0.2443) : "-");
  if (rc != PPFXT_INVALID_PARAMETER) ++failures;
  return failures ? 1 : 0;
}
