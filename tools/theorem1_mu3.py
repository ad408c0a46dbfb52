#!/usr/bin/env python3
"""Known values for the proof of Theorem 1 at the Sim I / II gains (tests/numeric/claims/
theorem1_proof_test.cpp, tests/lemmas/theorem1_bound_test.cpp), computed independently with
mpmath at 30 digits from the closed forms of lemmas/theorem1_bound.hpp's header comment:
  sup of the Lemma 7 gap g(v) = v - v^2 sqrt((v^2 + d^2 + e^2)/((v^2 + e^2)(v^2 + d^2))), v >= 0
  sup over Om of -l2 Om (Om + db) - l3 Om sig(Om + db)^q + l2/2 |Om|^(1+p) + c |Om|^(1+q)
  (c = l3 / (2^q (1+q)), the corrected (39)), and Young's mu3, mu1, mu2 of (40).
The supremum of dV/dt + B1 + B2 + B3 (t > t1) is k11 sup g (delta1, eps1) + dbar1 sup g (delta2,
eps2) + sup over Om (the w, zeta parts are <= 0, = 0 at zeta_i = w_i)."""
import mpmath as mp

mp.mp.dps = 30
k11, k12, k21, k22 = mp.mpf(1), mp.mpf('1.5'), mp.mpf(2), mp.mpf(6)
d1 = e1 = d2 = e2 = mp.mpf('0.1')
l1, l2, l3, db = mp.mpf(1), mp.mpf('0.1'), mp.mpf('0.1'), mp.mpf('0.3')
p, q = mp.mpf(3) / 5, mp.mpf(5) / 3


def gap(v, d, e):
    return v - v**2 * mp.sqrt((v**2 + d**2 + e**2) / ((v**2 + e**2) * (v**2 + d**2)))


def sup1(f, a, b):
    xs = [a + (b - a) * i / 4000 for i in range(4001)]
    x0 = max(xs, key=f)
    lo, hi = x0 - (b - a) / 4000, x0 + (b - a) / 4000
    for _ in range(200):  # golden-section search on the bracketing cell
        m1, m2 = lo + (hi - lo) * mp.mpf('0.381966'), hi - (hi - lo) * mp.mpf('0.381966')
        if f(m1) < f(m2):
            lo = m1
        else:
            hi = m2
    x = (lo + hi) / 2
    return f(x), x


sig = lambda x, r: mp.sign(x) * abs(x)**r
c_om = l3 / (2**q * (1 + q))
om = lambda w: -l2 * w * (w + db) - l3 * w * sig(w + db, q) + l2 / 2 * abs(w)**(1 + p) + c_om * abs(w)**(1 + q)
g1, v1 = sup1(lambda v: gap(v, d1, e1), mp.mpf('0.001'), mp.mpf(1))
g2, _ = sup1(lambda v: gap(v, d2, e2), mp.mpf('0.001'), mp.mpf(1))
so, wo = sup1(om, mp.mpf(-3), mp.mpf(3))
print('sup Lemma 7 gap (delta = eps = 0.1):', g1, 'at v =', v1)
print('sup Omega part:', so, 'at Om =', wo)
print('p bracket sup k11 g1:', k11 * g1)
print('omega bracket sup dbar g2 + sup Om:', db * g2 + so)
print('mu3 total:', k11 * g1 + db * g2 + so)
xs = ((1 + p) / 2)**(1 / (1 - p))
young = (k11 * d1 * e1 / mp.sqrt(d1**2 + e1**2), db * d2 * e2 / mp.sqrt(d2**2 + e2**2) + l2 * db**2 / 2 +
         l2 / 2 * (1 - p) / 2 * xs**(1 + p) + 2 * l3 * db**(1 + q) / (1 + q))
print('mu3 Young b1, b3, total:', young[0], young[1], young[0] + young[1])
h, hq = (1 + p) / 2, (1 + q) / 2
cp = [k11 / (1 + p), k21 / (1 + p), k11 * p / (1 + p), k21 * p / (1 + p), l2 / 2 * l1**h]
cq = [k12 / (1 + q), k22 / (1 + q), k12 * q / (1 + q), k22 * q / (1 + q), c_om * l1**hq]
mu1, mu2 = 2**h * min(cp), 2**hq * 5**(1 - hq) * min(cq)
print('mu1, mu2 (corrected):', mu1, mu2)
mu3 = k11 * g1 + db * g2 + so
r6 = (mu3 / (mp.mpf('0.5') * mu1))**(1 / h)
r7 = (mu3 / (mp.mpf('0.5') * mu2))**(1 / hq)
print('residual V (4), bound (41):', min(r6, r7), mp.sqrt(2 * min(r6, r7)))
