#!/usr/bin/env python3
"""Tabulate the constants of Lemmas 7 and 8 (equations (18)-(20)) at 60 significant digits with
mpmath, independently of the C++ code (Newton on the analytic-free numerical derivative of the
gap in ln v, not Brent), for tests/numeric/claims/inequality_lemma7_test.cpp and
inequality_lemma8_test.cpp.

Output: tests/numeric/claims/data/inequalities_mp60.txt, lines `key value` (value with 60 digits).
  lemma8_sup, lemma8_argmax        sup over v of the (19) gap for delta_v = 1, and its maximiser
  lemma7_C_rho_<r>, lemma7_w_rho_<r>  C(rho) = sup_w gap / (eps delta/sqrt(eps^2+delta^2)),
                                   delta = 1, eps = rho, and the maximising w
  lemma7_limit                     phi^(-5/2), the limit of C(rho) as rho -> 0
  lemma8_atan_margin_v_<v>         (2/pi) - h(v) for delta_v = 1, h(v) = (2/pi) v atan(1/v)
Usage: python3 tools/tabulate_inequalities.py [OUTFILE]
"""
import sys

from mpmath import mp, mpf, sqrt, exp, atan, pi, findroot, diff, nstr

DIGITS = 60
mp.dps = DIGITS + 20  # working precision: 20 guard digits


def gap8(v):
    # (19) gap, cancellation-free: |v| x / (1 + sqrt(1 - x)), x = 1/(v^4 + v^2 + 1)
    x = 1 / (v**4 + v**2 + 1)
    return v * x / (1 + sqrt(1 - x))


def gap7(w, rho):
    x = rho**2 / ((w**2 + rho**2) * (w**2 + 1))
    return w * x / (1 + sqrt(1 - x))


def argmax_log(f, s0):
    s = findroot(lambda u: diff(lambda z: f(exp(z)), u), s0)
    return exp(s), f(exp(s))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "tests/numeric/claims/data/inequalities_mp60.txt"
    lines = [f"# made by tools/tabulate_inequalities.py, mpmath {DIGITS} digits (dps {mp.dps})"]
    v, s = argmax_log(gap8, mpf("-0.6"))
    lines.append(f"lemma8_sup {nstr(s, DIGITS)}")
    lines.append(f"lemma8_argmax {nstr(v, DIGITS)}")
    for r in ["1e-8", "1e-2", "0.1", "1", "10", "1e4"]:
        rho = mpf(r)
        bound = rho / sqrt(rho**2 + 1)
        # start near the maximiser: w ~ 0.786 min(rho, 1), 0.473 at rho = 1
        w0 = mpf("0.7") * min(rho, 1)
        w, c = argmax_log(lambda w: gap7(w, rho) / bound, mp.log(w0))
        lines.append(f"lemma7_C_rho_{r} {nstr(c, DIGITS)}")
        lines.append(f"lemma7_w_rho_{r} {nstr(w, DIGITS)}")
    phi = (1 + sqrt(5)) / 2
    lines.append(f"lemma7_limit {nstr(phi ** (-mpf(5) / 2), DIGITS)}")
    for k in [1, 3, 10, 30]:
        with mp.workdps(DIGITS + 3 * k + 20):  # the printed difference cancels ~3k digits
            vv = mpf(10) ** k
            m = 2 / pi - 2 / pi * vv * atan(1 / vv)
            lines.append(f"lemma8_atan_margin_v_1e{k} {nstr(m, DIGITS)}")
    with open(out, "w") as fh:
        fh.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
