#!/usr/bin/env python3
"""Corner table for `ppfxt settle` (tests/app/settle_corners_test.cpp): the bounds of Section II.B
over the extreme corners of the domain the paper allows (p down to 1e-300 and up to 1 - 1e-300,
q from 1 + 1e-300 to 1e300, tau within 1e-15 of 0 and 1, every mu from 1e-300 to 1e300), computed
independently of ppfxt with mpmath, straight from the paper's formulas and with its own methods:
  T1 (5) by mpmath.loggamma; T2 (8); the residual level min{R6, R7} (4) as a logarithm;
  Lemma 2 (10) with mpmath.acot (= pi/2 - atan); Lemma 3 (11)-(13) with the printed I_a at a
  working precision raised by the digits its difference cancels, or for x > 1e3 by mpmath.hyp2f1
  (int_x^inf ds/(1+s^a) = x^(1-a)/(a-1) 2F1(1, (a-1)/a; (2a-1)/a; -x^-a));
  Lemma 4 (14)-(15) as printed and the tight bound with mpmath.betainc (the integrals of
  1/(c1 V^p + c2 V^q) are incomplete Beta functions);
  T_exact = int_{V_res}^{V0} dV/(mu1 V^p + mu2 V^q - mu3) by mpmath.quad in ln V with breakpoints at
  the residual layer, the crossover of the two power terms and decades in between.
Every value is evaluated at two working precisions (kDps and kDps + kDpsCheck, more where a
difference cancels) and kept only when both agree to kAgreeDigits; a value is left out ("?") where
mpmath does not agree with itself (listed on stderr).
Writes tests/app/data/settle_corners.inc: one C++ initializer per point with the texts as passed
on the command line and every value as the decimal text of its natural logarithm (T_exact, which
may be 0, as a plain decimal).
Usage: python3 tools/make_settle_corners.py   (mpmath 1.x; about 10 min on two cores)
"""
import multiprocessing
import os
import random
import sys
from fractions import Fraction
from mpmath import mp, mpf, loggamma, log, exp, pi, sin, cos, atan, acot, betainc, beta, quad, inf
from mpmath import hyp2f1, log1p, nstr

kDps = 60          # working precision (decimal digits)
kDpsCheck = 20     # the second evaluation uses this many more
kAgreeDigits = 30  # two evaluations must agree to this many digits (the table keeps 30)
kSeed = 20261215   # the random choice of corners is fixed
kRandomPoints = 200
kProcesses = 2     # the machine's cores

P = ["1e-300", "1e-50", "1e-8", "1/3", "3/5", "99999999/100000000",
     "999999999999999/1000000000000000", "9" * 300 + "/1" + "0" * 300]
Q = ["1" + "0" * 299 + "1/1" + "0" * 300, "1000000000001/1000000000000", "7/5", "2", "3",
     "1e5", "1e25", "1e300"]
TAU = ["1e-15", "1/2", "999999999999999/1000000000000000"]
MU = ["1e-300", "1", "1e300"]
MU3 = ["1e-300", "1/10", "1e300"]
V0S = ["", "", "10", "1e300", "1e-300"]


DROPPED = "?"  # a value mpmath could not confirm at two precisions: not tabulated


def frac(text):
    if "/" in text:
        n, d = text.split("/")
        return Fraction(int(n), int(d))
    return Fraction(text)


def mpq(fr):
    return mpf(fr.numerator) / fr.denominator


def stable(f, label):
    """f() evaluated at kDps and kDps + kDpsCheck digits; the value when both agree."""
    values = []
    for dps in (kDps, kDps + kDpsCheck):
        with mp.workdps(dps):
            try:
                values.append(f())
            except (ValueError, TypeError, ZeroDivisionError) as e:
                print(f"  {label}: {e}: dropped", file=sys.stderr)
                return DROPPED
    a, b = values
    if a is None or b is None:
        return None
    if a == b or abs(a - b) <= mpf(10) ** -kAgreeDigits * max(abs(a), abs(b), mpf(1) if label.startswith("log") else abs(a)):
        return b
    print(f"  {label}: {nstr(a, 20)} vs {nstr(b, 20)}: dropped", file=sys.stderr)
    return DROPPED


def case(pt, qt, m1t, m2t, m3t, tat, V0t):
    print(f"{(pt[:20], qt[:20], m1t, m2t, m3t, tat, V0t)}", file=sys.stderr)
    P_, Q_, TAU_ = frac(pt), frac(qt), frac(tat)
    M1, M2, M3 = frac(m1t), frac(m2t), frac(m3t)
    out = {}

    def base():
        p, q, tau = mpq(P_), mpq(Q_), mpq(TAU_)
        omp, qm1, omt = mpq(1 - P_), mpq(Q_ - 1), mpq(1 - TAU_)
        qmp = mpq(Q_ - P_)
        l, m = mpq((1 - P_) / (Q_ - P_)), mpq((Q_ - 1) / (Q_ - P_))
        L1, L2, L3, Lt, Lomt = log(mpq(M1)), log(mpq(M2)), log(mpq(M3)), log(tau), log(omt)
        return p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt

    def log_full(lc1, lc2):
        p, q, tau, omp, qm1, omt, qmp, l, m, *_ = base()
        return loggamma(l) + loggamma(m) - lc1 - log(qmp) + l * (lc1 - lc2)

    def log_C(lc1, lc2):
        p, q, tau, omp, qm1, omt, qmp, l, m, *_ = base()
        return l * (lc1 - lc2) - lc1 - log(qmp)

    def log_W(lc1, lc2, logV):
        p, q, tau, omp, qm1, omt, qmp, *_ = base()
        return lc2 - lc1 + qmp * logV

    def beta_lower(a, b, lw):
        """int_0^W w^(a-1)/(1+w)^(a+b) dw = B(W/(1+W); a, b) from ln W (exact complements)."""
        W = exp(lw)
        if lw <= 0:
            return betainc(a, b, 0, W / (1 + W))
        return beta(a, b) - betainc(b, a, 0, 1 / (1 + W))

    def logs():
        p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt = base()
        l6 = (L3 - Lomt - L1) / p
        l7 = (L3 - Lomt - L2) / q
        return l6, l7

    out["T1"] = stable(lambda: max(log_full(base()[9], base()[12] + base()[10]),
                                   log_full(base()[12] + base()[9], base()[10])), "log T1")

    def T2():
        p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt = base()
        return log(exp(-(Lt + L1)) / omp + exp(-(Lt + L2)) / qm1)
    out["T2"] = stable(T2, "log T2")
    out["residual_V"] = stable(lambda: min(logs()), "log residual_V")

    def tight():
        p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt = base()
        l6, l7 = logs()
        vals = []
        for lc1, lc2, lr in ((Lt + L1, L2, l6), (L1, Lt + L2, l7)):
            lw = log_W(lc1, lc2, lr)
            # tail = C int_W^inf w^(l-1)/(1+w) dw = C B(1/(1+W); m, l)
            W = exp(lw)
            if lw >= 0:
                t = betainc(m, l, 0, 1 / (1 + W))
            else:
                t = beta(m, l) - betainc(l, m, 0, W / (1 + W))
            vals.append(log_C(lc1, lc2) + log(t))
        return max(vals)
    out["lemma4_tight"] = stable(tight, "log tight")

    def lemma4():
        p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt = base()
        l6, l7 = logs()
        vals, bounds = [], []
        for full_c, lr in (((Lt + L1, L2), l6), ((L1, Lt + L2), l7)):
            full = exp(log_full(*full_c))
            head = exp(log_C(L1, L2)) * beta_lower(l, m, log_W(L1, L2, lr))
            floor = full * mpf(10) ** (kAgreeDigits + 5 - mp.dps)
            if full - head > floor:
                vals.append(log(full - head))
            else:  # cancelled beyond the working precision: known only to be below floor
                bounds.append(log(floor))
        if not vals or (bounds and max(bounds) >= max(vals)):
            raise ValueError("full - head cancels beyond the working precision")
        return max(vals)
    out["lemma4"] = stable(lemma4, "log lemma4")

    out["lemma2"] = None
    if P_ + Q_ == 2:
        def lemma2():
            p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt = base()
            tbar = -log(omp) - (Lt + L1 + L2) / 2
            a6 = exp((L2 - Lt - L1) / 2 + omp / p * (L3 - Lomt - L1))
            a7 = exp((Lt + L2 - L1) / 2 + omp / (2 - p) * (L3 - Lomt - L2))
            return tbar + log(max(acot(a6), acot(a7)))
        out["lemma2"] = stable(lemma2, "log lemma2")

    out["lemma3_a"] = 0
    out["lemma3"] = None
    A = (Q_ - P_) / (1 - P_)
    if A.denominator == 1 and 2 <= A <= 50:
        a = int(A)
        out["lemma3_a"] = a

        def bracket(lx):
            x = exp(lx)
            if lx > log(1000):
                return log(x ** (1 - a) / (a - 1) * hyp2f1(1, mpf(a - 1) / a, mpf(2 * a - 1) / a, -x ** (-a)))
            extra = int(max(0, (a - 1) * lx / log(10))) + 10
            with mp.extradps(extra):
                def Ia(x):
                    s1 = s2 = mpf(0)
                    for k in range(1, a // 2 + 1):
                        phi = pi * (2 * k - 1) / a
                        s1 += sin(phi) * atan((x - cos(phi)) / sin(phi))
                        s2 += cos(phi) * log(x * x - 2 * x * cos(phi) + 1)
                    return mpf(a % 2) / a * log(x + 1) + mpf(2) / a * s1 - s2 / a
                return log(pi / (a * sin(pi / a)) - Ia(x) + Ia(mpf(0)))

        def lemma3():
            p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt = base()
            tb3 = (Lt + L1 - L2) / a - log(omp) - Lt - L1
            x3 = (L2 - Lt - L1) / a + omp / p * (L3 - Lomt - L1)
            tb4 = (L1 - Lt - L2) / a - log(omp) - L1
            x4 = (Lt + L2 - L1) / a + omp / q * (L3 - Lomt - L2)
            return max(tb3 + bracket(x3), tb4 + bracket(x4))
        out["lemma3"] = stable(lemma3, "log lemma3")

    def texact():
        p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt = base()
        l6, l7 = logs()
        yres = min(l6, l7)
        yend = log(mpq(frac(V0t))) if V0t else inf
        if yend <= yres:
            return mpf(0)
        mu1, mu2, mu3 = exp(L1), exp(L2), exp(L3)

        def f(y):
            d = mu1 * exp((p - 1) * y) + mu2 * exp((q - 1) * y) - mu3 * exp(-y)
            return 1 / d
        yc = (L1 - L2) / qmp  # crossover of the two power terms
        pts = {yres, yc}
        for k in range(-40, 4, 2):
            pts.add(yres + mpf(10) ** k)
        for k in range(0, 8):
            pts.add(yc - mpf(10) ** k / qmp)
            pts.add(yc + mpf(10) ** k / qmp)
        for k in range(0, 400, 3):
            for sgn in (-1, 1):
                pts.add(sgn * mpf(10) ** k)
        pts = sorted(x for x in pts if yres <= x < yend)
        pts = [x for i, x in enumerate(pts) if i == 0 or x != pts[i - 1]]
        # mpmath's quad stops on an absolute error of epsilon: scale the integrand to O(1) by its
        # largest value at the breakpoints (1e-300 for mu = 1e300 would stop after one level).
        scale = max(f(x) for x in pts[1:] + [pts[0] + (pts[1] - pts[0]) / 2 if len(pts) > 1 else pts[0] + 1])
        f0 = f
        f = lambda y: f0(y) / scale  # noqa: E731
        total = mpf(0)
        segs = pts + [yend]
        for lo, hi in zip(segs[:-1], segs[1:]):
            if hi == inf:
                # the fall beyond: substitute y = lo + t/(q-1)
                total += quad(lambda t: f(lo + t / qm1) / qm1, [0, 1, 10, 100, inf])
            else:
                total += quad(f, [lo, hi])
        return total * scale
    out["T_exact"] = stable(texact, "T_exact")
    return out


def cases():
    fixed = [
        ("3/5", "7/5", "1", "1", "1/10", "1/2", ""),
        ("3/5", "1e25", "1", "1", "1/10", "1/2", ""),
        ("3/5", "1e50", "1", "1", "1/10", "1/2", ""),
        ("1e-50", "7/5", "1", "1", "1/10", "1/2", ""),
        ("1e-300", "7/5", "1", "1", "1/10", "1/2", ""),
        ("999999999999999/1000000000000000", "3", "1", "1", "1/10", "1/2", ""),
        ("999999999999999/1000000000000000", "2", "1", "1", "1/10", "1/2", ""),
        ("1/3", "1000000000001/1000000000000", "1", "1", "1/10", "1/2", ""),
        ("999999999999/1000000000000", "3/2", "1", "1", "1/10", "1/2", ""),
        ("3/5", "7/5", "1e300", "1e-300", "1/10", "1/2", ""),
        ("3/5", "7/5", "1e300", "1e300", "1e300", "1/2", ""),
        ("99999999999999999/100000000000000000", "3", "1", "1", "1/10", "1/2", ""),
        ("1/2", "3/2", "1", "1", "1/10", "1e-15", ""),
        ("1/2", "3/2", "1", "1", "1/10", "999999999999999/1000000000000000", ""),
        ("1/2", "2", "3/2", "3", "1/20", "7/10", ""),     # Lemma 3, a = 3
        ("1/2", "4", "1", "1", "1/10", "1/2", ""),        # a = 7
        ("3/5", "7/5", "1", "1", "1/10", "1/2", "10"),
    ]
    rng = random.Random(kSeed)
    out = list(fixed)
    while len(out) < len(fixed) + kRandomPoints:
        p = rng.choice(P)
        if rng.random() < 0.15:  # p + q = 2 (Lemmas 2 and 3 with a = 2)
            q = str(2 - frac(p))
        else:
            q = rng.choice(Q)
        out.append((p, q, rng.choice(MU), rng.choice(MU), rng.choice(MU3), rng.choice(TAU),
                    rng.choice(V0S)))
    return out


def text(v, digits=kAgreeDigits):
    if v is DROPPED:
        return '"?"'
    return '""' if v is None else '"' + nstr(v, digits, min_fixed=-1, max_fixed=-1) + '"'


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "..", "tests", "app", "data", "settle_corners.inc")
    lines = [f"// Generated by tools/make_settle_corners.py (mpmath {kDps} and {kDps + kDpsCheck} "
             f"digits, agreeing to {kAgreeDigits}); do not edit.",
             "// p, q, mu1, mu2, mu3, tau, V0 (\"\" = infinity); ln T1, ln T2, ln residual_V, ln lemma2,",
             "// lemma3 a (0 = null), ln lemma3, ln lemma4, ln lemma4_tight, T_exact (\"\" = null or not",
             '// tabulated); "?" = mpmath could not confirm the value at two precisions (not checked)']
    with multiprocessing.Pool(kProcesses) as pool:
        results = pool.starmap(case, cases())
    for c, r in zip(cases(), results):
        texts = ", ".join(f'"{t}"' for t in c)
        vals = ", ".join(text(r[k]) for k in ("T1", "T2", "residual_V", "lemma2"))
        vals += f", {r['lemma3_a']}, " + ", ".join(text(r[k]) for k in ("lemma3", "lemma4", "lemma4_tight", "T_exact"))
        lines.append(f"{{{texts}, {vals}}},")
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
