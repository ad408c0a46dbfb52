#!/usr/bin/env python3
"""Reference values of the 95% Clopper-Pearson interval for tests/numeric/control/montecarlo_test.cpp.

lo = I^-1_{0.025}(k, n - k + 1), hi = I^-1_{0.975}(k + 1, n - k) (regularised incomplete beta,
inverted by 200 bisections in mpmath at 40 digits; lo = 0 for k = 0, hi = 1 for k = n).
Prints the C++ table rows {k, n, lo, hi}. Run: python3 tools/tabulate_clopper_pearson.py
"""
import mpmath as mp

mp.mp.dps = 40
CASES = [(0, 10), (10, 10), (5, 10), (97, 100), (1, 1000), (999, 1000)]


def ibeta_inv(a, b, p):
    lo, hi = mp.mpf(0), mp.mpf(1)
    for _ in range(200):
        m = (lo + hi) / 2
        if mp.betainc(a, b, 0, m, regularized=True) < p:
            lo = m
        else:
            hi = m
    return (lo + hi) / 2


for k, n in CASES:
    lo = mp.mpf(0) if k == 0 else ibeta_inv(k, n - k + 1, mp.mpf("0.025"))
    hi = mp.mpf(1) if k == n else ibeta_inv(k + 1, n - k, mp.mpf("0.975"))
    print(f"    {{{k}, {n}, {mp.nstr(lo, 17, min_fixed=-1, max_fixed=1)}, {mp.nstr(hi, 17, min_fixed=-1, max_fixed=1)}}},")
