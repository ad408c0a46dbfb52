#!/usr/bin/env python3
"""Tabulate the paper's formulas (lemmas/) at 60 significant digits with mpmath.

An implementation independent of lemmas/*.hpp: every formula is typed again here from the
paper (equation numbers as in PAPER.md), and the integrals of Lemma 3/4 are computed by
mpmath.quad rather than by the closed forms or the substitutions lemmas/ uses. The tool checks
itself where two routes to the same number exist (closed form against quadrature) and stops if
they disagree beyond REL_SELF_CHECK.

Inputs are IEEE doubles (or exact rationals written "num/den"): each parameter is stored as the
shortest decimal that round-trips to its double, and the value is computed at that exact double,
so a C++ test that parses the string with std::stod evaluates at the very same point.

Output: tests/lemmas/data/lemmas_table.json (values as decimal strings with DIGITS significant
digits). Regenerate with:  python3 tools/tabulate_lemmas.py
"""
import json
import os
import sys
from fractions import Fraction

import mpmath
from mpmath import mp, mpf

mp.dps = 60
DIGITS = 55  # significant digits written per value (dps 60 keeps 5 guard digits)
# Closed form against quadrature must agree to 1e-50 relative (quad at dps 60 reaches ~1e-55).
REL_SELF_CHECK = mpf("1e-50")

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "lemmas", "data",
                   "lemmas_table.json")


def num(s):
    """A parameter: 'a/b' is an exact rational; anything else is the double nearest to it."""
    if isinstance(s, str) and "/" in s:
        a, b = s.split("/")
        return mpf(int(a)) / mpf(int(b)), s
    d = float(s)
    return mpf(d), repr(d)


def out(x):
    x = mpf(x)
    if x == 0:
        return "0"
    return mpmath.nstr(x, DIGITS, min_fixed=1, max_fixed=0, strip_zeros=False)


def check(a, b, what):
    a, b = mpf(a), mpf(b)
    scale = max(abs(a), abs(b), mpf("1e-300"))
    if abs(a - b) > REL_SELF_CHECK * scale:
        sys.exit(f"self-check failed: {what}: {a} vs {b}")


def quad_log(f, lo, hi, breaks=()):
    """int_lo^hi f(V) dV (0 <= lo < hi <= inf) by mpmath.quad in u = ln V: algebraic decay at 0
    and at infinity becomes exponential, which tanh-sinh resolves to full precision. `breaks`
    are extra split points in V (e.g. where the two terms of a denominator are equal)."""
    ulo = -mp.inf if lo == 0 else mp.log(lo)
    uhi = mp.inf if hi == mp.inf else mp.log(hi)
    pts = [ulo] + sorted(mp.log(b) for b in breaks if lo < b < hi) + [uhi]
    g = lambda u: f(mp.exp(u)) * mp.exp(u)
    # mp.quad stops on an absolute error estimate: integrate g / S with S the largest |g| at the
    # finite split points, so that tiny or huge integrals get full relative precision.
    S = max(abs(g(u)) for u in pts if mp.isfinite(u))
    return S * mp.quad(lambda u: g(u) / S, pts)


def params(d):
    """Parse a dict of parameters: returns (values as mpf, values as strings)."""
    vals, strs = {}, {}
    for k, v in d.items():
        vals[k], strs[k] = num(v)
    return vals, strs


# ---------------------------------------------------------------------------------------------
# Lemma 1 (4), (5); Remark 1 (8); Remark 2 (9)
def gamma_entry(c1, c2, p, q):
    """Gamma(l) Gamma((q-1)/(q-p)) / (c1 (q-p)) (c1/c2)^l, one entry of (5)."""
    l = (1 - p) / (q - p)
    return mpmath.gamma(l) * mpmath.gamma((q - 1) / (q - p)) / (c1 * (q - p)) * (c1 / c2) ** l


def reflection_entry(c1, c2, p, q):
    """pi / (c1 (q-p) sin(l pi)) (c1/c2)^l, one entry of (9)."""
    l = (1 - p) / (q - p)
    return mp.pi / (c1 * (q - p) * mpmath.sin(l * mp.pi)) * (c1 / c2) ** l


def quad_full(c1, c2, p, q):
    """int_0^inf dV / (c1 V^p + c2 V^q) by quadrature, split where the two terms are equal."""
    vs = (c1 / c2) ** (1 / (q - p))
    f = lambda V: 1 / (c1 * V**p + c2 * V**q)
    return quad_log(f, 0, mp.inf, [vs])


SETTLING_SETS = [
    # the paper's Sim I exponents, moderate gains
    {"p": 0.6, "q": 5 / 3, "mu1": 2.0, "mu2": 3.0, "mu3": 0.1, "tau": 0.5},
    # p near 0, q near 1, tau near 0
    {"p": 1e-3, "q": 1.001, "mu1": 0.5, "mu2": 4.0, "mu3": 1e-2, "tau": 1e-3},
    # p near 1, q large, tau near 1
    {"p": 0.999, "q": 50.0, "mu1": 1e-3, "mu2": 1e3, "mu3": 1.0, "tau": 0.999},
    # scales over decades
    {"p": 0.25, "q": 3.0, "mu1": 1e4, "mu2": 1e-4, "mu3": 1e-6, "tau": 0.3},
    {"p": 0.5, "q": 1.5, "mu1": 1e-5, "mu2": 1e5, "mu3": 1e3, "tau": 0.7},
    # q very close to 1 and p close to 1: l near 1/2 region with tiny q - p
    {"p": 0.9, "q": 1.1, "mu1": 7.0, "mu2": 0.02, "mu3": 5.0, "tau": 0.05},
]


def lemma1_rows():
    rows = []
    for d in SETTLING_SETS:
        v, s = params(d)
        p, q, mu1, mu2, mu3, tau = v["p"], v["q"], v["mu1"], v["mu2"], v["mu3"], v["tau"]
        t7 = gamma_entry(mu1, tau * mu2, p, q)
        t6 = gamma_entry(tau * mu1, mu2, p, q)
        r7 = reflection_entry(mu1, tau * mu2, p, q)
        r6 = reflection_entry(tau * mu1, mu2, p, q)
        check(t7, r7, "T1 entry 1 vs reflection")
        check(t6, r6, "T1 entry 2 vs reflection")
        if q - p > mpf("0.01"):  # quadrature only where the integrand is not nearly 1/V
            check(t7, quad_full(mu1, tau * mu2, p, q), "T1 entry 1 vs quad")
        t2 = 1 / (tau * mu1 * (1 - p)) + 1 / (tau * mu2 * (q - 1))
        R6 = (mu3 / ((1 - tau) * mu1)) ** (1 / p)
        R7 = (mu3 / ((1 - tau) * mu2)) ** (1 / q)
        rows.append({
            "params": s,
            "l": out((1 - p) / (q - p)),
            "T1_split7": out(t7),
            "T1_split6": out(t6),
            "T1": out(max(t7, t6)),
            "T1_reflection": out(max(r7, r6)),
            "T2": out(t2),
            "R6": out(R6),
            "R7": out(R7),
            "residual_bound": out(min(R6, R7)),
        })
    return rows


# ---------------------------------------------------------------------------------------------
# Lemma 2 (10): p + q = 2 (q = 2 - p stored; dyadic p keep it exact)
LEMMA2_SETS = [
    {"p": 0.5, "mu1": 2.0, "mu2": 3.0, "mu3": 0.1, "tau": 0.5},
    {"p": 0.0078125, "mu1": 1.0, "mu2": 1.0, "mu3": 1e-3, "tau": 0.0009765625},
    {"p": 0.998046875, "mu1": 1e-3, "mu2": 1e3, "mu3": 1.0, "tau": 0.998046875},
    {"p": 0.25, "mu1": 1e4, "mu2": 1e-4, "mu3": 1e-6, "tau": 0.25},
    {"p": 0.75, "mu1": 1e-5, "mu2": 1e5, "mu3": 1e3, "tau": 0.75},
    {"p": 0.375, "mu1": 5.0, "mu2": 0.5, "mu3": 1e2, "tau": 0.125},
]


def tail_quad(c1, c2, p, q, R):
    """int_R^inf dV / (c1 V^p + c2 V^q) by mpmath.quad, split at decades and the crossover."""
    vs = (c1 / c2) ** (1 / (q - p))
    f = lambda V: 1 / (c1 * V**p + c2 * V**q)
    return quad_log(f, R, mp.inf, [vs])


def head_quad(c1, c2, p, q, X):
    """int_0^X dV / (c1 V^p + c2 V^q) by mpmath.quad."""
    if X == 0:
        return mpf(0)
    vs = (c1 / c2) ** (1 / (q - p))
    f = lambda V: 1 / (c1 * V**p + c2 * V**q)
    return quad_log(f, 0, X, [vs])


def lemma2_rows():
    rows = []
    for d in LEMMA2_SETS:
        v, s = params(d)
        p, mu1, mu2, mu3, tau = v["p"], v["mu1"], v["mu2"], v["mu3"], v["tau"]
        q = 2 - p
        s["q"] = repr(float(q))
        tbar = 1 / ((1 - p) * mp.sqrt(tau * mu1 * mu2))
        a6 = mp.sqrt(mu2 / (tau * mu1)) * (mu3 / ((1 - tau) * mu1)) ** ((1 - p) / p)
        a7 = mp.sqrt(tau * mu2 / mu1) * (mu3 / ((1 - tau) * mu2)) ** ((1 - p) / (2 - p))
        t6 = tbar * (mp.pi / 2 - mp.atan(a6))
        t7 = tbar * (mp.pi / 2 - mp.atan(a7))
        R6 = (mu3 / ((1 - tau) * mu1)) ** (1 / p)
        R7 = (mu3 / ((1 - tau) * mu2)) ** (1 / q)
        check(t6, tail_quad(tau * mu1, mu2, p, q, R6), "Lemma 2 split 6 vs quad")
        check(t7, tail_quad(mu1, tau * mu2, p, q, R7), "Lemma 2 split 7 vs quad")
        rows.append({"params": s, "Tbar": out(tbar), "split6": out(t6), "split7": out(t7),
                     "bound": out(max(t6, t7))})
    return rows


# ---------------------------------------------------------------------------------------------
# Lemma 3 (11)-(13)
IA_X = ["0", "1e-6", "0.3", "1", "2.5", "10", "1e3", "1e6"]


def I_a(a, x):
    """(13) as printed."""
    kT = a % 2
    s_atan = mpf(0)
    s_log = mpf(0)
    for k in range(1, a // 2 + 1):
        phi = mp.pi * (2 * k - 1) / a
        s_atan += mp.sin(phi) * mp.atan((x - mp.cos(phi)) / mp.sin(phi))
        s_log += mp.cos(phi) * mp.log(x * x - 2 * x * mp.cos(phi) + 1)
    return mpf(kT) / a * mp.log(x + 1) + mpf(2) / a * s_atan - s_log / a


def ia_rows():
    rows = []
    for a in range(2, 17):
        full = mp.pi / (a * mp.sin(mp.pi / a))
        check(full, quad_log(lambda s: 1 / (1 + s**a), 0, mp.inf, [1]), f"full integral a={a}")
        vals = {}
        for xs in IA_X:
            x, xr = num(xs)
            ia = I_a(a, x)
            integ = quad_log(lambda s: 1 / (1 + s**a), 0, x, [1]) if x > 0 else mpf(0)
            check(ia - I_a(a, 0), integ, f"I_{a}({xs}) vs quad")
            vals[xr] = {"Ia": out(ia), "integral_0_x": out(integ)}
        rows.append({"a": a, "full_integral": out(full), "Ia0": out(I_a(a, 0)), "x": vals})
    return rows


# (a, p) with q = a - (a-1) p exact in double
LEMMA3_SETS = [
    {"a": 2, "p": 0.5, "mu1": 2.0, "mu2": 3.0, "mu3": 0.1, "tau": 0.5},
    {"a": 3, "p": 0.5, "mu1": 1.0, "mu2": 2.0, "mu3": 0.5, "tau": 0.25},
    {"a": 4, "p": 0.25, "mu1": 1e3, "mu2": 1e-3, "mu3": 1e-4, "tau": 0.875},
    {"a": 5, "p": 0.96875, "mu1": 0.1, "mu2": 10.0, "mu3": 1.0, "tau": 0.015625},
    {"a": 8, "p": 0.875, "mu1": 3.0, "mu2": 0.25, "mu3": 2.0, "tau": 0.5},
    {"a": 16, "p": 0.9375, "mu1": 1.0, "mu2": 1.0, "mu3": 1e-2, "tau": 0.984375},
]


def lemma3_rows():
    rows = []
    for d in LEMMA3_SETS:
        a = d["a"]
        v, s = params({k: x for k, x in d.items() if k != "a"})
        p, mu1, mu2, mu3, tau = v["p"], v["mu1"], v["mu2"], v["mu3"], v["tau"]
        q = a - (a - 1) * p
        assert mpf(float(q)) == q
        s["q"] = repr(float(q))
        full = mp.pi / (a * mp.sin(mp.pi / a))
        x3 = (mu2 / (tau * mu1)) ** (mpf(1) / a) * (mu3 / ((1 - tau) * mu1)) ** ((1 - p) / p)
        x4 = (tau * mu2 / mu1) ** (mpf(1) / a) * (mu3 / ((1 - tau) * mu2)) ** ((1 - p) / q)
        tb3 = (tau * mu1 / mu2) ** (mpf(1) / a) / ((1 - p) * tau * mu1)
        tb4 = (mu1 / (tau * mu2)) ** (mpf(1) / a) / ((1 - p) * mu1)
        t3 = tb3 * (full - I_a(a, x3) + I_a(a, 0))
        t4 = tb4 * (full - I_a(a, x4) + I_a(a, 0))
        R6 = (mu3 / ((1 - tau) * mu1)) ** (1 / p)
        R7 = (mu3 / ((1 - tau) * mu2)) ** (1 / q)
        check(t3, tail_quad(tau * mu1, mu2, p, q, R6), "Lemma 3 T3 vs quad")
        check(t4, tail_quad(mu1, tau * mu2, p, q, R7), "Lemma 3 T4 vs quad")
        rows.append({"a": a, "params": s, "x3": out(x3), "x4": out(x4), "T3": out(t3),
                     "T4": out(t4), "bound": out(max(t3, t4)),
                     # size of the terms T3/T4 are differences of (for cancellation tolerances)
                     "T3_terms": out(tb3 * (full + abs(I_a(a, x3)) + abs(I_a(a, 0)))),
                     "T4_terms": out(tb4 * (full + abs(I_a(a, x4)) + abs(I_a(a, 0))))})
    return rows


# ---------------------------------------------------------------------------------------------
# Lemma 4 (14)-(15) and power integrals
LEMMA4_SETS = [
    {"p": "3/5", "q": "5/3", "mu1": 2.0, "mu2": 3.0, "mu3": 0.1, "tau": 0.5},
    {"p": "1/2", "q": "3/2", "mu1": 1.0, "mu2": 2.0, "mu3": 0.5, "tau": 0.25},  # p + q = 2
    {"p": "1/100", "q": "101/100", "mu1": 0.5, "mu2": 4.0, "mu3": 1e-2, "tau": 0.01},
    {"p": "99/100", "q": "30/1", "mu1": 1e-2, "mu2": 1e2, "mu3": 1.0, "tau": 0.99},
    {"p": "1/4", "q": "3/1", "mu1": 1e4, "mu2": 1e-4, "mu3": 1e-6, "tau": 0.3},
    {"p": "5/7", "q": "7/5", "mu1": 1e-3, "mu2": 1e3, "mu3": 1e2, "tau": 0.7},
]


def ratio(s):
    f = Fraction(s)
    return f.numerator, f.denominator


def lemma4_rows():
    rows = []
    for d in LEMMA4_SETS:
        v, s = params(d)
        p, q, mu1, mu2, mu3, tau = v["p"], v["q"], v["mu1"], v["mu2"], v["mu3"], v["tau"]
        p2, p1 = ratio(d["p"])
        q2, q1 = ratio(d["q"])
        l = (1 - p) / (q - p)
        cT = mp.pi / mp.sin(l * mp.pi)
        x5 = (mu3 / ((1 - tau) * mu1)) ** (mpf(1) / (p2 * q1))
        x6 = (mu3 / ((1 - tau) * mu2)) ** (mpf(1) / (p1 * q2))

        def I_ef_definite(x):
            # int_0^x p1 q1 y^(p1 q1 - 1) / (mu1 y^(p2 q1) + mu2 y^(p1 q2)) dy, as printed (15)
            if x == 0:
                return mpf(0)
            n = p1 * q1
            f = lambda y: n * y ** (n - 1) / (mu1 * y ** (p2 * q1) + mu2 * y ** (p1 * q2))
            ys = (mu1 / mu2) ** (mpf(1) / (p1 * q2 - p2 * q1))
            # in u = ln y the integrand grows like exp((n - p2 q1) u): split on that scale
            layers = [x * mp.exp(-mpf(j) / n) for j in (1, 10, 100, 1000, 10000, 100000)]
            return quad_log(f, 0, x, [ys] + layers)

        i5 = I_ef_definite(x5)
        i6 = I_ef_definite(x6)
        check(i5, head_quad(mu1, mu2, p, q, x5 ** (p1 * q1)), "I_ef vs head in V")
        t5 = cT / (tau * mu1 * (q - p)) * (tau * mu1 / mu2) ** l - i5
        t6 = cT / (mu1 * (q - p)) * (mu1 / (tau * mu2)) ** l - i6
        R6 = (mu3 / ((1 - tau) * mu1)) ** (1 / p)
        R7 = (mu3 / ((1 - tau) * mu2)) ** (1 / q)
        tight6 = tail_quad(tau * mu1, mu2, p, q, R6)
        tight7 = tail_quad(mu1, tau * mu2, p, q, R7)
        check(tight6 + head_quad(tau * mu1, mu2, p, q, R6), reflection_entry(tau * mu1, mu2, p, q),
              "tail + head = full")
        rows.append({"params": s, "x5": out(x5), "x6": out(x6), "Ief5": out(i5),
                     "Ief6": out(i6), "T5": out(t5), "T6": out(t6), "bound": out(max(t5, t6)),
                     "tight_split6": out(tight6), "tight_split7": out(tight7),
                     "tight": out(max(tight6, tight7))})
    return rows


POWER_SETS = [
    # c1, c2, p, q, X (head), R (tail)
    {"c1": 1.0, "c2": 1.0, "p": 0.5, "q": 1.5, "X": 1.0, "R": 1.0},
    {"c1": 2.0, "c2": 3.0, "p": 0.6, "q": 5 / 3, "X": 1e-3, "R": 1e-3},
    {"c1": 1e-4, "c2": 1e4, "p": 0.999, "q": 1.001, "X": 1e6, "R": 1e-6},
    {"c1": 1e3, "c2": 1e-3, "p": 1e-3, "q": 40.0, "X": 10.0, "R": 10.0},
    {"c1": 0.7, "c2": 0.05, "p": 0.25, "q": 3.0, "X": 1e-9, "R": 1e9},
    {"c1": 5.0, "c2": 5.0, "p": 0.9, "q": 1.1, "X": 123.0, "R": 0.5},
]


def power_rows():
    rows = []
    for d in POWER_SETS:
        v, s = params(d)
        c1, c2, p, q = v["c1"], v["c2"], v["p"], v["q"]
        rows.append({"params": s, "head": out(head_quad(c1, c2, p, q, v["X"])),
                     "tail": out(tail_quad(c1, c2, p, q, v["R"]))})
    return rows


# ---------------------------------------------------------------------------------------------
# Lemmas 5-8 (16)-(20)
LEMMA5_SETS = [
    {"psi1": 0.3, "psi2": -2.0, "g1": 0.5, "g2": 1.5},
    {"psi1": 1e-8, "psi2": 1e8, "g1": 1e-3, "g2": 1e-3},
    {"psi1": -7.0, "psi2": 7.0, "g1": 3.0, "g2": 0.25},  # equality case |psi1| = |psi2|
    {"psi1": 1.5, "psi2": 0.1, "g1": 20.0, "g2": 0.01},
    {"psi1": 1e3, "psi2": 1e-3, "g1": 0.9, "g2": 0.1},
    {"psi1": 0.0, "psi2": 2.0, "g1": 1.0, "g2": 2.0},
]
LEMMA6_SETS = [
    {"chi": [0.3, -2.0, 5.0], "h": 0.5},
    {"chi": [1e-8, 1e8], "h": 1e-3},
    {"chi": [1.0, 1.0, 1.0, 1.0], "h": 0.25},
    {"chi": [-3.0], "h": 0.7},
    {"chi": [2.0, -0.5], "h": 1.0},
    {"chi": [1e-3, 2e-3, 3e-3, 1e3, -1e2], "h": 0.999},
]
LEMMA7_SETS = [  # w, delta, eps
    {"w": 0.0, "delta": 1.0, "eps": 1.0},
    {"w": 0.7, "delta": 1.0, "eps": 2.0},
    {"w": -0.7, "delta": 1.0, "eps": 2.0},
    {"w": 1e6, "delta": 1.0, "eps": 1.0},
    {"w": 1e-3, "delta": 1e-3, "eps": 1e3},
    {"w": 3.0, "delta": 0.1, "eps": 0.2},
]
LEMMA8_V = [0.0, 1e-3, 0.5, -1.0, 1.2, 2.0, 10.0, -1e3, 1e6]
LEMMA8_DV = [1.0, 0.01, 100.0]
# Working precision for the printed gaps of (18)-(20): |v| - v^2 sqrt(...) loses up to
# 4 log10(|v|/dv) = 24 digits at |v| = 1e6 dv, so evaluate them with 60 extra digits.
GAP_DPS = 120


def lemma5_6_7_8():
    l5 = []
    for d in LEMMA5_SETS:
        v, s = params(d)
        a, b, g1, g2 = abs(v["psi1"]), abs(v["psi2"]), v["g1"], v["g2"]
        g = g1 + g2
        l5.append({"params": s, "lhs": out(a**g1 * b**g2),
                   "rhs": out(g1 / g * a**g + g2 / g * b**g)})
    l6 = []
    for d in LEMMA6_SETS:
        chi = [mpf(float(c)) for c in d["chi"]]
        h = mpf(float(d["h"]))
        tot = sum(abs(c) for c in chi)
        l6.append({"chi": [repr(float(c)) for c in d["chi"]], "h": repr(float(d["h"])),
                   "left": out(tot**h), "middle": out(sum(abs(c) ** h for c in chi)),
                   "right": out(mpf(len(chi)) ** (1 - h) * tot**h)})
    l7 = []
    for d in LEMMA7_SETS:
        v, s = params(d)
        w, de, ep = v["w"], v["delta"], v["eps"]
        w2 = w * w
        with mp.workdps(GAP_DPS):  # the printed gap cancels ~2 log10|w| digits
            gap = abs(w) - w2 * mp.sqrt((w2 + de**2 + ep**2) / ((w2 + ep**2) * (w2 + de**2)))
        l7.append({"params": s, "gap": out(gap), "bound": out(ep * de / mp.sqrt(ep**2 + de**2))})
    l8 = []
    for dv_ in LEMMA8_DV:
        for v_ in LEMMA8_V:
            v, s = params({"v": v_ * dv_, "dv": dv_})
            x, dv = v["v"], v["dv"]
            with mp.workdps(GAP_DPS):  # the printed gaps cancel ~4 log10|v/dv| digits
                g19 = abs(x) - x * x * mp.sqrt((x**2 + dv**2) / (x**4 + x**2 * dv**2 + dv**4))
                g20 = abs(x) - 2 / mp.pi * x * mp.atan(x / dv)
            l8.append({"params": s, "sqrt_gap": out(g19), "atan_gap": out(g20)})
    # The supremum of (19)'s gap for dv = 1: maximise over v > 0 (for the certify claim report).
    g = lambda x: abs(x) - x * x * mp.sqrt((x**2 + 1) / (x**4 + x**2 + 1))
    def dg(v):  # g'(v) for v > 0, written out: r = (v^2+1)/(v^4+v^2+1)
        D = v**4 + v**2 + 1
        r = (v**2 + 1) / D
        dr = (2 * v * D - (v**2 + 1) * (4 * v**3 + 2 * v)) / D**2
        return 1 - 2 * v * mp.sqrt(r) - v**2 * dr / (2 * mp.sqrt(r))

    vstar = mp.findroot(dg, (mpf("0.5"), mpf(1)), solver="illinois")
    return l5, l6, l7, l8, {"argmax": out(vstar), "sup": out(g(vstar)),
                            "sqrt_bound": "0.2576", "atan_sup": out(2 / mp.pi)}


# ---------------------------------------------------------------------------------------------
# Performance functions (21)-(28)
PF_SETS = [
    {"e0": -0.24434609527920614, "delta_l": 0.05, "delta_u": 0.05, "einf_l": 0.03,
     "einf_u": 0.03, "Ts": 1.2, "a_l": 1.0, "b_l": 0.5, "a_u": 2.0, "b_u": 1.5},
    {"e0": 0.5, "delta_l": 0.1, "delta_u": 0.2, "einf_l": 0.01, "einf_u": 0.02, "Ts": 3.0,
     "a_l": 0.3, "b_l": 0.1, "a_u": 0.3, "b_u": 0.1},
    {"e0": 0.0, "delta_l": 1.0, "delta_u": 1.0, "einf_l": 0.1, "einf_u": 0.1, "Ts": 0.01,
     "a_l": 5.0, "b_l": 3.0, "a_u": 0.5, "b_u": 0.01},
]
PF_T_FRACTIONS = [0.0, 0.125, 0.5, 0.875, 0.9990234375, 1.0, 2.0]


def pf_value(variant, side, t, P, as_printed=False):
    Ts = P["Ts"]
    if side == "lower":
        A = P["e0"] - P["delta_l"] + P["einf_l"]
        Kinf = -P["einf_l"]
        a, b, bc = P["a_l"], P["b_l"], P["b_l"]
    else:
        A = P["e0"] + P["delta_u"] - P["einf_u"]
        Kinf = P["einf_u"]
        a, b, bc = P["a_u"], P["b_u"], P["b_u"]
        if as_printed and variant == "coth":
            a, b = P["a_l"], P["b_l"]  # (28) as printed: a_l, b_l inside coth, c_3u with b_u
    if t >= Ts:
        return Kinf
    arg = a * t / (Ts - t) + b
    if variant == "exp":
        return A * (Ts - t) / Ts * mp.exp(1 - Ts / (Ts - t)) + Kinf
    if variant == "sech":
        c = 2 * mp.exp(bc) / (mp.exp(2 * bc) + 1)
        return A / c * mp.sech(arg) + Kinf
    if variant == "csch":
        c = 2 * mp.exp(bc) / (mp.exp(2 * bc) - 1)
        return A / c * mp.csch(arg) + Kinf
    c = 2 / (mp.exp(2 * bc) - 1)
    return A / c * (mp.coth(arg) - 1) + Kinf


def pf_rows():
    rows = []
    for d in PF_SETS:
        P, s = params(d)
        vals = []
        for fr in PF_T_FRACTIONS:
            t = mpf(float(fr * float(P["Ts"])))
            row = {"t": repr(float(t))}
            for variant in ("exp", "sech", "csch", "coth"):
                for side in ("lower", "upper"):
                    row[f"{variant}_{side}"] = out(pf_value(variant, side, t, P))
            row["coth_upper_as_printed"] = out(pf_value("coth", "upper", t, P, True))
            vals.append(row)
        rows.append({"params": s, "values": vals})
    return rows


# UBFs (29), (30), ppc on the positive distances
UBF_SETS = [
    {"e1": 0.0, "Kl": -0.1, "Ku": 0.2, "c1": 1.0, "c2": 1.0, "m": "1/1", "n": "1/1"},
    {"e1": -0.2, "Kl": -0.29, "Ku": -0.19, "c1": 1.0, "c2": 1.0, "m": "1/7", "n": "1/7"},
    {"e1": 0.05, "Kl": -0.03, "Ku": 0.0500001, "c1": 0.2, "c2": 0.2, "m": "1/3", "n": "5/3"},
    {"e1": 1.0, "Kl": 0.999999, "Ku": 3.0, "c1": 2.0, "c2": 0.5, "m": "3/5", "n": "1/5"},
    {"e1": -5.0, "Kl": -10.0, "Ku": 10.0, "c1": 1e-3, "c2": 1e3, "m": "7/3", "n": "3/7"},
    {"e1": 0.01, "Kl": -0.01, "Ku": 0.03, "c1": 1.0, "c2": 1.0, "m": "1/5", "n": "1/5"},
]


def ubf_rows():
    rows = []
    for d in UBF_SETS:
        v, s = params(d)
        e1, Kl, Ku, c1, c2, m, n = (v[k] for k in ("e1", "Kl", "Ku", "c1", "c2", "m", "n"))
        m2, m1 = ratio(d["m"])
        n2, n1 = ratio(d["n"])
        assert m1 % 2 and m2 % 2 and n1 % 2 and n2 % 2
        sl = e1 - Kl  # computed in mp from the doubles: exact inputs, exact differences
        su = Ku - e1

        def oddpow(x, num_, den_):  # x^(num/den), real odd root convention sign(x)|x|^r
            return mp.sign(x) * abs(x) ** (mpf(num_) / den_)

        z29 = c1 / oddpow(Kl - e1, m2, m1) + c2 / oddpow(Ku - e1, n2, n1)
        z30 = (oddpow(Kl - e1, m2, m1) * e1 + c1) / (2 * oddpow(Kl - e1, m2, m1)) + \
              (oddpow(Ku - e1, n2, n1) * e1 + c2) / (2 * oddpow(Ku - e1, n2, n1))
        rows.append({"params": s, "s_l": out(sl), "s_u": out(su), "ubf29": out(z29),
                     "ubf30": out(z30), "ppc": out(mp.log(sl / su))})
    return rows


def main():
    l5, l6, l7, l8, l8sup = lemma5_6_7_8()
    table = {
        "header": {
            "tool": "tools/tabulate_lemmas.py",
            "mpmath_version": mpmath.__version__,
            "python_version": sys.version.split()[0],
            "dps": mp.dps,
            "digits_written": DIGITS,
            "inputs": "each parameter string is the shortest decimal of an IEEE double (values "
                      "computed at that exact double) or an exact rational 'num/den'",
            "self_check_rel": out(REL_SELF_CHECK),
        },
        "lemma1": lemma1_rows(),
        "lemma2": lemma2_rows(),
        "lemma3_Ia": ia_rows(),
        "lemma3": lemma3_rows(),
        "lemma4": lemma4_rows(),
        "power_integral": power_rows(),
        "lemma5": l5,
        "lemma6": l6,
        "lemma7": l7,
        "lemma8": l8,
        "lemma8_sup": l8sup,
        "performance_function": pf_rows(),
        "barrier_function": ubf_rows(),
    }
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        json.dump(table, f, indent=1)
        f.write("\n")
    print(f"wrote {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
