#!/usr/bin/env python3
"""Corner table for `ppfxt settle` (tests/app/settle_test.cpp, SettleCorners): the bounds of
Section II.B over the extreme corners of the domain the paper allows (p down to 1e-300 and up to
1 - 1e-300, q from 1 + 1e-300 to 1e300, tau within 1e-15 of 0 and 1, every mu from 1e-300 to
1e300), computed independently of ppfxt with mpmath, straight from the paper's formulas and with
its own methods:
  T1 (5) by mpmath.loggamma; T2 (8); the residual level min{R6, R7} (4) as a logarithm;
  Lemma 2 (10) with mpmath.acot (= pi/2 - atan); Lemma 3 (11)-(13) with the printed I_a at a
  working precision raised by the digits its difference cancels, or for x > 1e3 by mpmath.hyp2f1
  (int_x^inf ds/(1+s^a) = x^(1-a)/(a-1) 2F1(1, (a-1)/a; (2a-1)/a; -x^-a));
  Lemma 4 (14)-(15) as printed and the tight bound with mpmath.betainc (the integrals of
  1/(c1 V^p + c2 V^q) are incomplete Beta functions); where a Beta integral is formed as
  B(a, b) minus an incomplete one, at a working precision raised by the digits that difference
  can cancel (log10 B(a, b): 305 for l = (1-p)/(q-p) = 1e-305);
  T_exact = int_{V_res}^{V0} dV/(mu1 V^p + mu2 V^q - mu3) by two methods: mpmath.quad in ln V with
  breakpoints at the residual layer, the crossover of the two power terms and decades in
  between (at kDps), and mpmath.quad in the Beta variable s = ln(mu2/mu1) + (q-p) ln V measured
  from the residual level, with 1 - rho from the exact form at V_res (at kDps + kDpsCheck).
Every value is evaluated at two working precisions (kDps and kDps + kDpsCheck, more where a
difference cancels; T_exact by the two methods) and kept only when both agree to kAgreeDigits; a
value is left out ("?") where the two do not agree (listed on stderr).
Writes tests/app/data/settle_corners.inc: one C++ initializer per point with the texts as passed
on the command line and every value as the decimal text of its natural logarithm (T_exact, which
may be 0, as a plain decimal).
Usage: python3 tools/make_settle_corners.py   (mpmath 1.x; about 40 min on two idle cores)
       python3 tools/make_settle_corners.py --update-missing
           recomputes T_exact only where the table has "?", keeping everything else
"""
import multiprocessing
import os
import random
import sys
from fractions import Fraction
from mpmath import mp, mpf, loggamma, log, exp, pi, sin, cos, atan, acot, betainc, beta, quad, inf
from mpmath import hyp2f1, log1p, expm1, nstr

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


def cancel_digits(a, b):
    """Decimal digits B(a, b) - (an integral >= 1/(2 max(a, b))) may cancel, plus a margin."""
    return int(max(0, log(1 / a + 1 / b, 10))) + 10


def mpq(fr):
    return mpf(fr.numerator) / fr.denominator


def stable(f, label, g=None):
    """f() evaluated at kDps and kDps + kDpsCheck digits (or f() at kDps and a second method g()
    at kDps + kDpsCheck); the value when both agree."""
    values = []
    for dps, h in ((kDps, f), (kDps + kDpsCheck, g or f)):
        with mp.workdps(dps):
            try:
                values.append(h())
            except (ValueError, TypeError, ZeroDivisionError, IndexError) as e:
                print(f"  {label}: {e}: dropped", file=sys.stderr)
                return DROPPED
    a, b = values
    if a is None or b is None:
        return None
    if a == b or abs(a - b) <= mpf(10) ** -kAgreeDigits * max(abs(a), abs(b), mpf(1) if label.startswith("log") else abs(a)):
        return b
    print(f"  {label}: {nstr(a, 20)} vs {nstr(b, 20)}: dropped", file=sys.stderr)
    return DROPPED


kSplitDepth = 48  # bisections aquad may make of one interval (a factor 2^48 in width)
kQuadBudget = 300  # quad calls one refined integral may make before it is dropped
_quad_calls = [0]


def aquad(f, lo, hi, tol, depth=0):
    """int_lo^hi f by mpmath.quad, bisected until quad's own error estimate is at most tol (an
    absolute error; None: one quad, no bisection). An integrand that grows or falls by e^1000
    across a breakpoint interval defeats a single tanh-sinh rule: it returns 4 digits and no
    complaint."""
    if tol is None:
        return quad(f, [lo, hi])
    # mpmath's error estimate is on an absolute scale (10^-prec at best): the integrand is
    # scaled to O(1) on the interval first (1e-329 would be "exact" after one level)
    _quad_calls[0] += 1
    if _quad_calls[0] > kQuadBudget:
        raise ValueError(f"more than {kQuadBudget} bisections: dropped")
    w = abs(quad(f, [lo, hi]))
    if w == 0:
        return w
    v, err = quad(lambda x: f(x) / w, [lo, hi], error=True)
    v, err = v * w, err * w
    if err <= tol:
        return v
    if depth >= kSplitDepth:
        raise ValueError(f"quadrature on [{nstr(lo, 8)}, {nstr(hi, 8)}] does not converge")
    mid = (lo + hi) / 2
    return aquad(f, lo, mid, tol, depth + 1) + aquad(f, mid, hi, tol, depth + 1)


def refined(integral):
    """integral(tol) with tol = None (one quad per breakpoint interval) gives the size of the
    result; integral(tol) again with every interval bisected to an error of 10^-(kAgreeDigits + 5)
    of it (the two methods must then agree to kAgreeDigits)."""
    rough = integral(None)
    if rough == 0:
        return rough
    _quad_calls[0] = 0
    return integral(abs(rough) * mpf(10) ** -(kAgreeDigits + 5))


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
        if lw <= 0:
            return betainc(a, b, 0, exp(lw) / (1 + exp(lw)))
        # B(a, b) - B(1/(1+W); b, a): the head is at least int_0^1 >= 1/(2a), B(a, b) ~ 1/a + 1/b.
        with mp.extradps(cancel_digits(a, b)):
            W = exp(lw)
            v = beta(a, b) - betainc(b, a, 0, 1 / (1 + W))
        return +v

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
            if lw >= 0:
                t = betainc(m, l, 0, 1 / (1 + exp(lw)))
            else:
                # B(m, l) - B(W/(1+W); l, m): the tail is at least int_1^inf >= 1/(2m) while
                # B(m, l) ~ 1/l + 1/m, so the difference cancels up to log10(B(m, l)) digits (305
                # for l = 1e-305): evaluated with that many more.
                with mp.extradps(cancel_digits(l, m)):
                    W = exp(lw)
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
        return refined(texact_at)

    def texact_at(tol):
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
            # the residual layer, in ln V and in the Beta variable's units 1/(q-p) (for q = 1e300
            # the layer at V_res is 1e-300 wide in ln V)
            pts.add(yres + mpf(10) ** k)
            pts.add(yres + mpf(10) ** k / qmp)
        for k in range(0, 8):
            pts.add(yc - mpf(10) ** k / qmp)
            pts.add(yc + mpf(10) ** k / qmp)
        for k in range(0, 400, 3):
            for sgn in (-1, 1):
                pts.add(sgn * mpf(10) ** k)
        if yend != inf:
            # the layer below a finite V0, where the integrand peaks when it grows with V
            for k in range(-40, 4, 2):
                pts.add(yend - mpf(10) ** k)
                pts.add(yend - mpf(10) ** k / qmp)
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
                total += aquad(f, lo, hi, None if tol is None else tol / scale)
                # Beyond the crossover the integrand falls like e^{-(q-1) y}: the rest from hi is
                # below f(hi) (hi - yc + 1/(q-1)); once that is negligible next to the integral
                # so far, the rest is dropped (saves the empty decades up to 1e400). Measured
                # against the integral, not against the integrand's peak: the residual layer
                # may be 1e-315 wide in ln V (q = 1e300, tau = 1e-15).
                if hi > yc + 2 / qm1 and f(hi) * (hi - yc + 1 / qm1) < abs(total) * mpf(10) ** -(mp.dps + 5):
                    break
        return total * scale

    def texact_beta():
        return refined(texact_beta_at)

    def texact_beta_at(tol):
        """The same integral in the Beta variable s = ln(mu2/mu1) + (q-p) ln V, d = s - s_res:
        T = C int_{s_res}^{s_end} e^{l s - softplus(s)} / (1 - rho) ds,
        rho = rho_r e^{-kappa d - D(d)}, D(d) = softplus(s) - softplus(s_res),
        rho_r from the exact form of the branch that is the minimum. For s_res < 0 the stretch
        next to s_res is integrated in d, the rest in s (where s is O(1), s = s_res + d would
        lose it for |s_res| up to 1e600)."""
        p, q, tau, omp, qm1, omt, qmp, l, m, L1, L2, L3, Lt, Lomt = base()
        l6, l7 = logs()
        yres = min(l6, l7)
        yend = log(mpq(frac(V0t))) if V0t else inf
        if yend <= yres:
            return mpf(0)
        kappa = p / qmp
        if l6 <= l7:  # V_res = R6: mu1 R6^p = mu3/(1-tau), rho_r = (1-tau)/(1 + (1-tau) mu2 R6^q/mu3)
            log_rho_r = Lomt - softplus(Lomt + L2 + q * l6 - L3)
        else:
            log_rho_r = Lomt - softplus(Lomt + L1 + p * l7 - L3)
        s_res = L2 - L1 + qmp * yres
        s_end = L2 - L1 + qmp * yend if yend != inf else inf
        sp_res = softplus(s_res)

        def h(s, d):
            sp = softplus(s)
            lead = l * s - sp
            if lead < -mpf(10) ** 6:
                return mpf(0)
            return exp(lead) / -expm1(log_rho_r - kappa * d - (sp - sp_res))

        log_C = l * (L1 - L2) - L1 - log(qmp)
        tol_s = None if tol is None else tol / exp(log_C)
        # stretch next to s_res, in d
        d_split = -s_res / 2 if s_res < 0 else inf
        d_end = min(d_split, s_end - s_res)
        pts = {mpf(0)} | {mpf(10) ** k for k in range(-40, 400, 2) if mpf(10) ** k < d_end}
        if d_end != inf:
            # the layer below the upper limit, where e^{l s} peaks for a finite V0
            pts |= {d_end - mpf(10) ** k for k in range(-40, 400, 2) if mpf(10) ** k < d_end}
        pts = sorted(pts)
        total = mpf(0)
        for lo, hi in zip(pts, pts[1:] + [d_end]):
            if hi == inf:
                total += quad(lambda t: h(s_res + lo + t / m, lo + t / m) / m, [0, 1, 10, 100, inf])
            else:
                total += aquad(lambda d: h(s_res + d, d), lo, hi, tol_s)
                # s_res >= 0: the integrand falls like e^{-m d} from the start (beyond the
                # layer); stop once the rest is negligible
                if d_split == inf and hi > 2 / m and \
                        h(s_res + hi, hi) * (hi + 1 / m) < total * mpf(10) ** -(mp.dps + 5):
                    break
        if s_res < 0 and s_end > s_res / 2:
            # the rest, in s: breakpoints at -10^k, 0, 10^k
            lo_s = s_res / 2
            pts = {lo_s, mpf(0)}
            for k in range(-2, 400, 2):
                pts |= {-mpf(10) ** k, mpf(10) ** k}
            if s_end != inf:
                pts |= {s_end - mpf(10) ** k for k in range(-40, 400, 2)}
            pts = sorted(x for x in pts if lo_s <= x < s_end)
            for lo, hi in zip(pts, pts[1:] + [s_end]):
                if hi == inf:
                    total += quad(lambda t: h(lo + t / m, lo + t / m - s_res) / m,
                                  [0, 1, 10, 100, inf])
                    break
                total += aquad(lambda s: h(s, s - s_res), lo, hi, tol_s)
                # past the crossover the integrand falls like e^{-m s}: stop once the rest is
                # negligible
                if hi > 2 / m and h(hi, hi - s_res) * (hi + 1 / m) < total * mpf(10) ** -(mp.dps + 5):
                    break
        return total * exp(log_C)

    def softplus(x):
        return x + log1p(exp(-x)) if x > 0 else log1p(exp(x))

    # Two methods at the two precisions: the quadrature in ln V at kDps, the one in the Beta
    # variable at kDps + kDpsCheck; kept only where they agree to kAgreeDigits.
    out["T_exact"] = stable(texact, "T_exact", texact_beta)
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


def t_exact_only(*c):
    return text(case(*c)["T_exact"])


def update_missing(path):
    """Recomputes T_exact where the table has "?" (the rest of each row, and every other row,
    as it is): the same case() as a full run, on the rows a full run would change when only the
    T_exact quadrature has improved."""
    with open(path) as fh:
        lines = fh.read().split("\n")
    rows = [i for i, l in enumerate(lines) if l.startswith("{") and l.endswith('"?"},')]
    cs = []
    for i in rows:
        cells = lines[i][1:-2].split(", ")
        cs.append(tuple(x.strip('"') for x in cells[:7]))
    with multiprocessing.Pool(kProcesses) as pool:
        texts = pool.starmap(t_exact_only, cs)
    for i, t in zip(rows, texts):
        lines[i] = lines[i][: -len('"?"},')] + t + "},"
    with open(path, "w") as fh:
        fh.write("\n".join(lines))
    tabulated = sum(t != text(DROPPED) for t in texts)
    print(f"{len(rows)} rows recomputed, {tabulated} now tabulated", file=sys.stderr)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "..", "tests", "app", "data", "settle_corners.inc")
    if sys.argv[1:] == ["--update-missing"]:
        update_missing(path)
        return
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
