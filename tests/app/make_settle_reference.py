#!/usr/bin/env python3
"""Reference values for `ppfxt settle` (tests/app/settle_test.cpp), computed independently of
ppfxt with mpmath at 50 significant digits, straight from the paper's formulas:
  T1 (5), T2 (8), the residual bound min{R6, R7} (4), Lemma 2 (10), Lemma 3 (11)-(13) with I_a as
  printed (checked here against the quadrature of 1/(1+s^a)), Lemma 4 (14)-(15) as printed
  (I_ef(x) - I_ef(0) = int_0^{x^(p1 q1)} dV/(mu1 V^p + mu2 V^q)), the tight bound (each split of
  (6)/(7) integrated down to its residual level) and T_exact = int_{V_res}^{V0} dV/(mu1 V^p +
  mu2 V^q - mu3).
Writes tests/app/data/settle_reference.inc (a C++ initializer list, 17 significant digits).
Usage: python3 tests/app/make_settle_reference.py   (mpmath 1.x; run from anywhere)
"""
import os
from mpmath import mp, mpf, gamma, pi, sin, cos, atan, log, sqrt, quad, inf, floor

mp.dps = 50
PRECISION_NOTE = "mpmath, mp.dps = 50"

# (label, p text, q text, p value, q value, exact p (num, den) or None, exact q, mu1, mu2, mu3,
#  tau, V0 text or None)
CASES = [
    ("p_plus_q_2", "3/5", "7/5", "1", "1", "0.1", "0.5", None),
    ("paper_exponents", "3/5", "5/3", "2", "0.5", "0.2", "0.3", None),
    ("lemma3_a3", "1/2", "2", "1.5", "3", "0.05", "0.7", None),
    ("irrational_p", "sqrt(2)/2", "3/2", "1", "2", "0.1", "0.4", None),
    ("from_V0", "3/5", "7/5", "1", "1", "0.1", "0.5", "10"),
]


def parse(text):
    if text == "sqrt(2)/2":
        return sqrt(2) / 2, None
    if "/" in text:
        n, d = text.split("/")
        return mpf(n) / mpf(d), (int(n), int(d))
    return mpf(text), (int(text), 1) if "." not in text else None


def I_a(a, x):
    kT = a % 2
    s1 = mpf(0)
    s2 = mpf(0)
    for k in range(1, a // 2 + 1):
        phi = pi * (2 * k - 1) / a
        s1 += sin(phi) * atan((x - cos(phi)) / sin(phi))
        s2 += cos(phi) * log(x * x - 2 * x * cos(phi) + 1)
    return mpf(kT) / a * log(x + 1) + mpf(2) / a * s1 - s2 / a


def full(c1, c2, p, q):
    """int_0^inf dV/(c1 V^p + c2 V^q) via the Gamma form of (5)."""
    l = (1 - p) / (q - p)
    return gamma(l) * gamma((q - 1) / (q - p)) / (c1 * (q - p)) * (c1 / c2) ** l


def head(c1, c2, p, q, X):
    return quad(lambda V: 1 / (c1 * V ** p + c2 * V ** q), [0, min(X, 1), X] if X > 1 else [0, X])


def tail(c1, c2, p, q, R):
    pts = [R, max(R, 1) * 2, inf] if R < 1 else [R, 2 * R, inf]
    return quad(lambda V: 1 / (c1 * V ** p + c2 * V ** q), pts)


def case(label, pt, qt, m1, m2, m3, ta, V0t):
    p, pr = parse(pt)
    q, qr = parse(qt)
    mu1, mu2, mu3, tau = mpf(m1), mpf(m2), mpf(m3), mpf(ta)
    V0 = mpf(V0t) if V0t else inf
    l = (1 - p) / (q - p)
    T1 = max(full(mu1, tau * mu2, p, q), full(tau * mu1, mu2, p, q))
    T2 = 1 / (tau * mu1 * (1 - p)) + 1 / (tau * mu2 * (q - 1))
    R6 = (mu3 / ((1 - tau) * mu1)) ** (1 / p)
    R7 = (mu3 / ((1 - tau) * mu2)) ** (1 / q)
    Vres = min(R6, R7)
    out = {"T1": T1, "T2": T2, "residual_V": Vres}
    exact = pr is not None and qr is not None
    from fractions import Fraction
    lemma2 = lemma3 = lemma4 = None
    a = None
    if exact:
        P, Q = Fraction(*pr), Fraction(*qr)
        if P + Q == 2:
            Tbar = 1 / ((1 - p) * sqrt(tau * mu1 * mu2))
            lemma2 = Tbar * max(pi / 2 - atan(sqrt(mu2 / (tau * mu1)) * (mu3 / ((1 - tau) * mu1)) ** ((1 - p) / p)),
                                pi / 2 - atan(sqrt(tau * mu2 / mu1) * (mu3 / ((1 - tau) * mu2)) ** ((1 - p) / (2 - p))))
        A = (Q - P) / (1 - P)
        if A.denominator == 1 and A >= 2:
            a = int(A)
            x3 = (mu2 / (tau * mu1)) ** (mpf(1) / a) * (mu3 / ((1 - tau) * mu1)) ** ((1 - p) / p)
            x4 = (tau * mu2 / mu1) ** (mpf(1) / a) * (mu3 / ((1 - tau) * mu2)) ** ((1 - p) / q)
            fullint = pi / (a * sin(pi / a))
            for x in (x3, x4):  # the printed I_a is an antiderivative of 1/(1+s^a)
                qv = quad(lambda s: 1 / (1 + s ** a), [0, x])
                assert abs((I_a(a, x) - I_a(a, 0)) - qv) < mpf(10) ** -40, (label, a, x)
            Tb3 = (tau * mu1 / mu2) ** (mpf(1) / a) / ((1 - p) * tau * mu1)
            Tb4 = (mu1 / (tau * mu2)) ** (mpf(1) / a) / ((1 - p) * mu1)
            lemma3 = max(Tb3 * (fullint - I_a(a, x3) + I_a(a, 0)), Tb4 * (fullint - I_a(a, x4) + I_a(a, 0)))
        cT = pi / sin(l * pi)
        T5 = cT / (tau * mu1 * (q - p)) * (tau * mu1 / mu2) ** l - head(mu1, mu2, p, q, R6)
        T6 = cT / (mu1 * (q - p)) * (mu1 / (tau * mu2)) ** l - head(mu1, mu2, p, q, R7)
        lemma4 = max(T5, T6)
    tight = max(tail(tau * mu1, mu2, p, q, R6), tail(mu1, tau * mu2, p, q, R7))
    f = lambda V: 1 / (mu1 * V ** p + mu2 * V ** q - mu3)
    if V0 <= Vres:
        Texact = mpf(0)
    elif V0 == inf:
        Texact = quad(f, [Vres, Vres * 2, max(4 * Vres, 1), inf])
    else:
        Texact = quad(f, [Vres, Vres * 2, V0])
    out.update({"lemma2": lemma2, "lemma3": lemma3, "lemma3_a": a, "lemma4": lemma4,
                "lemma4_tight": tight, "T_exact": Texact})
    return out


def cxx(v):
    return "kNull" if v is None else mp.nstr(v, 17, min_fixed=-1, max_fixed=-1).replace("e", "e")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    lines = [f"// Generated by tests/app/make_settle_reference.py ({PRECISION_NOTE}); do not edit.",
             "// label, p, q, mu1, mu2, mu3, tau, V0 (\"\" = infinity), T1, T2, lemma2, lemma3 a (0 = null),",
             "// lemma3, lemma4, lemma4_tight, residual_V, T_exact"]
    for c in CASES:
        r = case(*c)
        label, pt, qt, m1, m2, m3, ta, V0t = c
        vals = ", ".join(cxx(r[k]) for k in ("T1", "T2", "lemma2"))
        vals += f", {r['lemma3_a'] or 0}, " + ", ".join(
            cxx(r[k]) for k in ("lemma3", "lemma4", "lemma4_tight", "residual_V", "T_exact"))
        lines.append(f'{{"{label}", "{pt}", "{qt}", "{m1}", "{m2}", "{m3}", "{ta}", "{V0t or ""}", {vals}}},')
    path = os.path.join(here, "data", "settle_reference.inc")
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
