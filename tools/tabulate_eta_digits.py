#!/usr/bin/env python3
"""Reference values for `ppfxt eta` (tests/app/cmd_eta_test.cpp, tests/numeric/proof/
eta_ball_test.cpp), computed independently of ppfxt with mpmath at 100 significant digits from the
paper's formulas and the exact decimal inputs:
  K_l, K_u of (21)-(28) (exp, sech, csch, coth; K = K_inf for t >= Ts), z1 of (29), (30) and the
  classical ppc ln(s_l/s_u), eta1 = dz1/de1 and eta2 = dz1/dt of (31) and dK/dt by mpmath's
  numerical differentiation (mp.diff; dK/dt = eta2 = 0 for t >= Ts).
Each value is printed as ppfxt prints it: correctly rounded (ties to even) to 17 significant
digits, in C's %.17g form with the trailing zeros of the fraction dropped; "0" for an exact zero.
The same values are computed again at 120 digits, and each must round to the same text and lie
at least 1e-40 (relative) away from a rounding boundary: otherwise the script stops.
Writes tests/app/data/eta_digits.inc (a C++ initializer list).
Usage: python3 tools/tabulate_eta_digits.py   (mpmath 1.x; run from anywhere; a few seconds)
"""
import os
from decimal import Decimal, Context, ROUND_HALF_EVEN
from fractions import Fraction

from mpmath import mp, mpf, exp, cosh, sinh, log, diff

DIGITS = 17

# The README's example parameters (README.md, `ppfxt eta`).
README = {"e0": "-0.2443", "delta-l": "0.05", "delta-u": "0.05", "einf-l": "0.03",
          "einf-u": "0.03", "Ts": "1.2", "c1": "1", "c2": "1", "m": "1/7", "n": "1/7"}
SHAPED = dict(README, **{"a-l": "1", "b-l": "1", "a-u": "1", "b-u": "1", "m": "1/3", "n": "1/5"})

# (label, ubf, pf, t, e1, parameters)
CASES = [
    ("readme_example", "29", "exp", "0.5", "-0.1", README),
    ("cancel_1e-12", "29", "exp", "1.2", "1e-12", README),
    ("cancel_1e-17", "29", "exp", "1.2", "1e-17", README),
    ("upper_edge_1e-17", "29", "exp", "0", "-0.19430000000000001", README),
    ("ubf30_sech", "30", "sech", "0.3", "-0.2", SHAPED),
    ("ppc_coth", "ppc", "coth", "0.6", "-0.05", SHAPED),
    ("ubf29_csch", "29", "csch", "0.9", "0.01", SHAPED),
]


def exact(text):
    """The exact rational of a decimal or fraction as ppfxt reads it."""
    if "/" in text:
        n, d = text.split("/")
        return Fraction(int(n), int(d))
    return Fraction(Decimal(text))


def num(text):
    q = exact(text)
    return mpf(q.numerator) / mpf(q.denominator)


def K(pf, side, t, p):
    e0, Ts = num(p["e0"]), num(p["Ts"])
    if side == "l":
        inf, A, a, b = -num(p["einf-l"]), e0 - num(p["delta-l"]) + num(p["einf-l"]), "a-l", "b-l"
    else:
        inf, A, a, b = num(p["einf-u"]), e0 + num(p["delta-u"]) - num(p["einf-u"]), "a-u", "b-u"
    if t >= Ts:
        return inf
    if pf == "exp":
        return A * (Ts - t) / Ts * exp(1 - Ts / (Ts - t)) + inf
    a, b = num(p[a]), num(p[b])
    x = a * t / (Ts - t) + b
    if pf == "sech":
        c = 2 * exp(b) / (exp(2 * b) + 1)
        return A / c / cosh(x) + inf
    if pf == "csch":
        c = 2 * exp(b) / (exp(2 * b) - 1)
        return A / c / sinh(x) + inf
    c = 2 / (exp(2 * b) - 1)
    return A / c * (cosh(x) / sinh(x) - 1) + inf


def z1(ubf, e1, kl, ku, p):
    sl, su = e1 - kl, ku - e1
    assert sl > 0 and su > 0, "outside the funnel"
    if ubf == "ppc":
        return log(sl / su)
    c1, c2, m, n = num(p["c1"]), num(p["c2"]), num(p["m"]), num(p["n"])
    bar = -c1 / sl ** m + c2 / su ** n
    return bar if ubf == "29" else e1 + bar / 2


def values(case):
    _, ubf, pf, t_text, e1_text, p = case
    t, e1 = num(t_text), num(e1_text)
    after = exact(t_text) >= exact(p["Ts"])
    kl, ku = K(pf, "l", t, p), K(pf, "u", t, p)
    if exact(t_text) == 0:  # K(0) = e0 - Delta, e0 + Delta_bar exactly (the PFs' normalisation)
        kl, ku = num(p["e0"]) - num(p["delta-l"]), num(p["e0"]) + num(p["delta-u"])
    z = z1(ubf, e1, kl, ku, p)
    eta1 = diff(lambda x: z1(ubf, x, kl, ku, p), e1)
    if after:
        dkl = dku = eta2 = mpf(0)
    else:
        dkl = diff(lambda s: K(pf, "l", s, p), t)
        dku = diff(lambda s: K(pf, "u", s, p), t)
        eta2 = diff(lambda s: z1(ubf, e1, K(pf, "l", s, p), K(pf, "u", s, p), p), t)
    return [z, eta1, eta2, kl, ku, dkl, dku]


def rounded(x):
    """(text, relative distance to the nearest rounding boundary) of x at DIGITS digits."""
    if x == 0:
        return "0", None
    d = Decimal(mp.nstr(x, 60, strip_zeros=False))
    r = Context(prec=DIGITS, rounding=ROUND_HALF_EVEN).plus(d)
    sign, digits, e = r.as_tuple()
    ds = "".join(map(str, digits))
    X = e + len(ds) - 1  # decimal exponent of the first digit
    ulp = Decimal(1).scaleb(X - DIGITS + 1)
    margin = abs(abs(ulp / 2 - abs(d - r)) / d)
    if -4 <= X < DIGITS:
        if X >= 0:
            mant = ds[: X + 1] + "." + ds[X + 1:]
        else:
            mant = "0." + "0" * (-X - 1) + ds
        expo = ""
    else:
        mant = ds[0] + "." + ds[1:]
        expo = "e%s%02d" % ("-" if X < 0 else "+", abs(X))
    mant = mant.rstrip("0").rstrip(".")
    return ("-" if sign else "") + mant + expo, margin


def table(dps):
    mp.dps = dps
    return [[rounded(v) for v in values(c)] for c in CASES]


def main():
    hi = table(120)
    lo = table(100)
    lines = []
    for case, a, b in zip(CASES, lo, hi):
        for (ta, ma), (tb, _) in zip(a, b):
            assert ta == tb, (case[0], ta, tb)
            assert ma is None or ma > Decimal("1e-40"), (case[0], ta, "near a rounding boundary")
        label, ubf, pf, t, e1, p = case
        args = ", ".join('"%s", "%s"' % ("--" + k, v) for k, v in sorted(p.items()))
        vals = ", ".join('"%s"' % x for x, _ in a)
        lines.append('{"%s", {"--ubf", "%s", "--pf", "%s", "--t", "%s", "--e1", "%s", %s},\n'
                     ' {%s}},' % (label, ubf, pf, t, e1, args, vals))
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "app", "data",
                       "eta_digits.inc")
    with open(out, "w") as f:
        f.write("// Generated by tools/tabulate_eta_digits.py (mpmath, mp.dps = 100 and 120); "
                "do not edit.\n// label, the `ppfxt eta` arguments, then z1, eta1, eta2, Kl, Ku, "
                "dKl, dKu correctly rounded\n// to %d significant digits (%%.17g form, trailing "
                "zeros dropped).\n" % DIGITS)
        f.write("\n".join(lines) + "\n")
    print("wrote", os.path.normpath(out))


if __name__ == "__main__":
    main()
