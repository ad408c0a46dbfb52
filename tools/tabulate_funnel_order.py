#!/usr/bin/env python3
"""Known values of the funnel gap K_u(t) - K_l(t) of (23)-(28) for tests/lemmas/funnel_order_test.cpp,
computed with mpmath (40 digits) straight from the printed PFs (corrected (28)), independently of
ppfxt: the gap at a few t, and for the crossing funnels the minimum of the gap over t in [0, Ts)
and where it is reached (mpmath.findroot on the derivative by a secant, started at the best point
of a 4000-point grid), and the first zero of the gap (mpmath.findroot bracketed by the grid).
Parameters: Sim II (Ts = 1.2, Delta = Delta_bar = 0.05, e_inf = ebar_inf = 0.01,
e1(0) = -2 pi/15 + pi/18), a_l = 2, b_l = 1, a_u = 1, b_u = 1.
Usage: python3 tools/tabulate_funnel_order.py   (mpmath 1.x, a few seconds)
"""
from mpmath import mp, mpf, sech, csch, coth, pi, findroot, diff

mp.dps = 40
Ts = mpf('1.2')
dl = du = mpf('0.05')
el = eu = mpf('0.01')
e0 = -2 * pi / 15 + pi / 18
Au, Al = e0 + du - eu, e0 - dl + el


def s(v, x):
    return {'sech': sech(x), 'csch': csch(x), 'coth': coth(x) - 1}[v]


def g(v, t, a, b):
    return s(v, a * t / (Ts - t) + b) / s(v, b)


def gap(v, t, al, bl, au, bu):
    return Au * g(v, t, au, bu) - Al * g(v, t, al, bl) + eu + el


for v in ['sech', 'csch', 'coth']:
    f = lambda t: gap(v, t, 2, 1, 1, 1)
    grid = [Ts * k / 4000 for k in range(4000)]
    vals = [f(t) for t in grid]
    k = min(range(len(grid)), key=lambda i: vals[i])
    tmin = findroot(lambda t: diff(f, t), grid[k])
    first = next(i for i in range(len(grid)) if vals[i] <= 0)
    t0 = findroot(f, (grid[first - 1], grid[first]), solver='anderson')
    print(f"{v}: gap(0.3) = {mp.nstr(f(mpf('0.3')), 17)}, gap(0.6) = {mp.nstr(f(mpf('0.6')), 17)}, "
          f"min gap = {mp.nstr(f(tmin), 17)} at t = {mp.nstr(tmin, 17)}, first zero t = {mp.nstr(t0, 17)}")
