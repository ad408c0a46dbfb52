#!/usr/bin/env python3
"""Tabulate the control law (32)-(38) of Section III.B at 60 significant digits with mpmath.

An implementation independent of lemmas/control_law.hpp: every formula is typed again here from
the paper's equations, with the paper's odd-rational powers x^(a/b) = (real b-th root of x)^a
computed as mpmath.root(x, b) ** a (a different route from the C++ sign(x)|x|^r). The tool checks
itself where two routes to the same number exist (the odd-root power against sign(x)|x|^r, dV/dt
against the chain rule through mpmath.diff of V (38)) and stops if they disagree beyond
REL_SELF_CHECK.

Inputs are IEEE doubles (or exact rationals written "num/den" for the exponents p, q): each
parameter is stored as the shortest decimal that round-trips to its double, and the value is
computed at that exact double, so a C++ test that parses the string with std::stod evaluates at
the very same point.

Output: tests/lemmas/data/control_law_table.json. Each value v comes with v + "_scale", the sum
of the absolute values of the terms of its last sum (a condition measure: a double evaluation is
expected within a few hundred ulps of the scale, not of |v|). Regenerate with:
    python3 tools/tabulate_control_law.py
"""
import json
import os
import sys

import mpmath
from mpmath import mp, mpf

mp.dps = 60
DIGITS = 55  # significant digits written per value (dps 60 keeps 5 guard digits)
REL_SELF_CHECK = mpf("1e-50")  # two routes to one number at dps 60
REL_DIFF_CHECK = mpf("1e-30")  # mpmath.diff (finite differences at dps 60) against the formula

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "lemmas", "data",
                   "control_law_table.json")


def num(s):
    """A parameter: 'a/b' is an exact rational (kept as (a, b)); anything else the double nearest."""
    if isinstance(s, str) and "/" in s:
        a, b = s.split("/")
        return (int(a), int(b)), s
    d = float(s)
    return mpf(d), repr(d)


def out(x):
    x = mpf(x)
    if x == 0:
        return "0"
    return mpmath.nstr(x, DIGITS, min_fixed=1, max_fixed=0, strip_zeros=False)


def check(a, b, what, rel=REL_SELF_CHECK):
    a, b = mpf(a), mpf(b)
    scale = max(abs(a), abs(b), mpf("1e-300"))
    if abs(a - b) > rel * scale:
        sys.exit(f"self-check failed: {what}: {a} vs {b}")


def opow(x, r):
    """x^(a/b) for b odd: the real b-th root of x raised to a (the paper's convention)."""
    a, b = r
    assert b % 2 == 1
    if x == 0:
        return mpf(0)
    y = mpmath.root(abs(x), b) ** a
    y = -y if (x < 0 and a % 2 == 1) else y
    # The other route: sign(x)^a |x|^(a/b).
    z = abs(x) ** (mpf(a) / b)
    z = -z if (x < 0 and a % 2 == 1) else z
    check(y, z, f"odd-root power {x}^({a}/{b})")
    return y


def S(a, d, e):
    """The smoothing factor of (36), (37)."""
    return mpmath.sqrt((a + d ** 2 + e ** 2) / ((a + e ** 2) * (a + d ** 2)))


def abs_sum(*terms):
    return sum(abs(t) for t in terms)


def law_row(spec):
    """(32)-(37) at a plant and controller state, for given funnel terms z1, eta1, eta2."""
    P, strs = {}, {}
    for k, v in spec.items():
        P[k], strs[k] = num(v)
    p, q = P["p"], P["q"]
    one_plus_2p = (p[1] + 2 * p[0], p[1])
    two_plus_2p = (2 * p[1] + 2 * p[0], p[1])
    w1 = P["z1"] - P["zeta1"]  # (32)
    w2 = P["x2"] - P["x1f"] - P["zeta2"]  # (32)
    a1 = opow(w1, two_plus_2p)
    S1 = S(a1, P["delta1"], P["epsilon1"])
    inner = [P["eta2"], P["k12"] * opow(w1, q), P["k11"] * opow(w1, one_plus_2p) * S1]
    alpha1 = P["x1d_rate"] - sum(inner) / P["eta1"]  # (36)
    sigma = P["x1f"] - alpha1  # (33)
    sgn = mpmath.sign(sigma)
    phi1 = sgn * abs(sigma) ** mpf("0.5") + P["mu_f"] * sgn * abs(sigma) ** mpf("1.5")  # (34)
    phi2 = sgn / 2 + 2 * P["mu_f"] * sigma + mpf(3) / 2 * P["mu_f"] ** 2 * sgn * sigma ** 2
    dx1f = -P["k1f"] * phi1 + P["x2f"]  # (33)
    dx2f = -P["k2f"] * phi2
    z1t = [-P["k11"] * opow(P["zeta1"], p), -P["k12"] * opow(P["zeta1"], q),
           P["eta1"] * (P["x1f"] - alpha1), P["eta1"] * P["zeta2"]]
    z2t = [-P["k21"] * opow(P["zeta2"], p), -P["k22"] * opow(P["zeta2"], q),
           -P["eta1"] * P["zeta1"]]
    S2 = S(w2 ** 2, P["delta2"], P["epsilon2"])
    J, L, me, g = P["J_alpha"], P["L_a"], P["m_e"], P["g"]
    r = {}

    def u1_of(z2):
        terms = [-P["k21"] * opow(w2, p), -P["k22"] * opow(w2, q), g / J * me * L * mpmath.cos(P["x1"]),
                 dx1f, -P["eta1"] * z2, -P["omega_hat"] * w2 * S2]
        return J / L * sum(terms), abs(J / L) * abs_sum(*terms)

    omt = [w2 ** 2 * S2, -P["lambda2"] * P["omega_hat"], -P["lambda3"] * opow(P["omega_hat"], q)]
    u1_z1, u1_z1_s = u1_of(P["z1"])
    u1_w1, u1_w1_s = u1_of(w1)
    vals = {
        "w1": (w1, abs_sum(P["z1"], P["zeta1"])),
        "w2": (w2, abs_sum(P["x2"], P["x1f"], P["zeta2"])),
        "alpha1": (alpha1, abs(P["x1d_rate"]) + abs_sum(*inner) / abs(P["eta1"])),
        "sigma_f": (sigma, abs_sum(P["x1f"], alpha1)),
        "dx1f": (dx1f, abs_sum(P["k1f"] * phi1, P["x2f"])),
        "dx2f": (dx2f, abs(P["k2f"]) * abs_sum(sgn / 2, 2 * P["mu_f"] * sigma,
                                               mpf(3) / 2 * P["mu_f"] ** 2 * sigma ** 2)),
        "dzeta1": (sum(z1t), abs_sum(*z1t)),
        "dzeta2": (sum(z2t), abs_sum(*z2t)),
        "u1_z1": (u1_z1, u1_z1_s),
        "u1_w1": (u1_w1, u1_w1_s),
        "domega": (P["lambda1"] * sum(omt), abs(P["lambda1"]) * abs_sum(*omt)),
    }
    for k, (v, s) in vals.items():
        r[k] = out(v)
        r[k + "_scale"] = out(s)
    return {"params": strs, "values": r}


def closed_loop_row(spec):
    """The error-state rates along (1), (31)-(37) and V, dV/dt of (38)."""
    P, strs = {}, {}
    for k, v in spec.items():
        P[k], strs[k] = num(v)
    p, q = P["p"], P["q"]
    one_plus_2p = (p[1] + 2 * p[0], p[1])
    two_plus_2p = (2 * p[1] + 2 * p[0], p[1])
    J, L, me, g = P["J_alpha"], P["L_a"], P["m_e"], P["g"]
    eta1, eta2 = P["eta1"], P["eta2"]

    def rates(w1, w2, zeta1, zeta2, om):
        S1 = S(opow(w1, two_plus_2p), P["delta1"], P["epsilon1"])
        alpha1 = P["x1d_rate"] - (eta2 + P["k12"] * opow(w1, q) +
                                  P["k11"] * opow(w1, one_plus_2p) * S1) / eta1  # (36)
        x1f = alpha1 + P["eps_f"]
        x2 = w2 + x1f + zeta2  # (32)
        z1_rate = eta1 * (x2 - P["x1d_rate"]) + eta2  # (31)
        S2 = S(w2 ** 2, P["delta2"], P["epsilon2"])
        u1 = J / L * (-P["k21"] * opow(w2, p) - P["k22"] * opow(w2, q) +
                      g / J * me * L * mpmath.cos(P["x1"]) + P["dx1f"] - eta1 * P["z2"] -
                      om * w2 * S2)  # (36)
        x2_rate = L / J * u1 - g / J * me * L * mpmath.cos(P["x1"]) + P["d1"]  # (1)
        dzeta1 = (-P["k11"] * opow(zeta1, p) - P["k12"] * opow(zeta1, q) + eta1 * P["eps_f"] +
                  eta1 * zeta2)  # (35)
        dzeta2 = -P["k21"] * opow(zeta2, p) - P["k22"] * opow(zeta2, q) - eta1 * zeta1  # (35)
        dom = P["lambda1"] * (w2 ** 2 * S2 - P["lambda2"] * om - P["lambda3"] * opow(om, q))
        return [z1_rate - dzeta1, x2_rate - P["dx1f"] - dzeta2, dzeta1, dzeta2, dom]

    def V(w1, w2, zeta1, zeta2, om):  # (38)
        return ((om - P["dbar1"]) ** 2 / (2 * P["lambda1"]) +
                (w1 ** 2 + zeta1 ** 2 + w2 ** 2 + zeta2 ** 2) / 2)

    x = [P["w1"], P["w2"], P["zeta1"], P["zeta2"], P["omega_hat"]]
    rr = rates(*x)
    terms = [(x[4] - P["dbar1"]) * rr[4] / P["lambda1"]] + [x[i] * rr[i] for i in range(4)]
    vdot = sum(terms)
    # The other route: dV/dt = grad V . rates, with grad V by mpmath.diff.
    grad = [mpmath.diff(lambda h, i=i: V(*[x[j] + (h if j == i else 0) for j in range(5)]), 0)
            for i in range(5)]
    check(sum(gi * ri for gi, ri in zip(grad, rr)), vdot, "dV/dt by the chain rule", REL_DIFF_CHECK)
    names = ["w1", "w2", "zeta1", "zeta2", "omega_hat"]
    r = {}
    for n, v in zip(names, rr):
        r["rate_" + n] = out(v)
    r["V"] = out(V(*x))
    r["vdot"] = out(vdot)
    r["vdot_scale"] = out(abs_sum(*terms))
    return {"params": strs, "values": r}


GAINS = {"k11": "1.0", "k12": "1.5", "k21": "2.0", "k22": "6.0", "delta1": "0.1",
         "epsilon1": "0.1", "delta2": "0.1", "epsilon2": "0.1", "lambda1": "1.0",
         "lambda2": "0.1", "lambda3": "0.1", "k1f": "20.0", "k2f": "200.0", "mu_f": "1.0"}
MODEL = {"J_alpha": "0.91", "L_a": "0.6604", "m_e": "-0.18065", "g": "9.81"}

LAW_POINTS = [
    # The Sim II gains, a state near the start of a run (positive w1, negative zeta2).
    dict(GAINS, **MODEL, p="3/5", q="5/3", z1="0.8", eta1="12.5", eta2="-3.25", x1d_rate="0.05",
         x1="-0.35", x2="0.3", x1f="0.25", x2f="-0.1", zeta1="0.02", zeta2="-0.03",
         omega_hat="0.07"),
    # Negative w1, w2, zeta1 and Omega_hat: every odd power on a negative base.
    dict(GAINS, **MODEL, p="3/5", q="5/3", z1="-1.7", eta1="3.0", eta2="0.4", x1d_rate="-0.12",
         x1="0.2", x2="-0.6", x1f="0.1", x2f="0.3", zeta1="-0.25", zeta2="0.15",
         omega_hat="-0.4"),
    # Other exponents (p = 7/9, q = 9/7) and gains; x1f above alpha1 (sgn(sigma_f) = +1).
    dict(GAINS, **MODEL, p="7/9", q="9/7", k11="2.5", k12="0.75", k21="4.0", k22="1.25",
         delta1="0.3", epsilon1="0.05", delta2="0.02", epsilon2="0.4", z1="2.5", eta1="40.0",
         eta2="15.0", x1d_rate="0.2", x1="1.1", x2="1.9", x1f="3.0", x2f="0.5", zeta1="0.6",
         zeta2="-1.2", omega_hat="1.3"),
    # Small errors (w1 ~ 1e-4, w2 ~ 1e-5): S near its maximum, powers far below their base.
    dict(GAINS, **MODEL, p="5/7", q="11/3", z1="0.0001", eta1="1.0", eta2="0.0",
         x1d_rate="0.0", x1="0.0", x2="1e-05", x1f="0.0", x2f="0.0", zeta1="0.0",
         zeta2="0.0", omega_hat="0.3"),
]

CLOSED_LOOP_POINTS = [
    dict(GAINS, **MODEL, p="3/5", q="5/3", w1="0.3", w2="-0.2", zeta1="0.05", zeta2="-0.04",
         omega_hat="0.1", eta1="12.5", eta2="-3.25", z2="0.35", x1="-0.35", x1d_rate="0.05",
         eps_f="0.001", dx1f="0.7", d1="0.25", dbar1="0.3"),
    dict(GAINS, **MODEL, p="7/9", q="9/7", w1="-1.1", w2="0.6", zeta1="-0.3", zeta2="0.2",
         omega_hat="-0.5", eta1="3.0", eta2="0.4", z2="-1.4", x1="0.2", x1d_rate="-0.12",
         eps_f="-0.02", dx1f="-1.5", d1="-0.1", dbar1="0.3"),
]


def main():
    table = {
        "tool": "tools/tabulate_control_law.py",
        "mpmath_dps": mp.dps,
        "digits": DIGITS,
        "law": [law_row(s) for s in LAW_POINTS],
        "closed_loop": [closed_loop_row(s) for s in CLOSED_LOOP_POINTS],
    }
    with open(OUT, "w") as f:
        json.dump(table, f, indent=1)
        f.write("\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
