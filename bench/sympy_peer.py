#!/usr/bin/python3
"""The SymPy peer of the generated eta kernels: what a user gets from SymPy's cse and C99
printer on the same formulas (bench/eta_batch_bench.cpp times it against ppfxt's kernels).

The formulas are transcribed from lemmas/performance_function.hpp (PFs (21)-(28); the coth PF as
coth(x) - 1 = 2 e^(-2x) / (1 - e^(-2x)), the corrected (28) with a_u, b_u) and
lemmas/barrier_function.hpp (UBFs (29), (30), ppc); eta1 = dz1/de1 and eta2 = dz1/dt of (31) are
SymPy's derivatives. Each pair becomes one C++ function with the signature of the generated
scalar kernel: t >= Ts takes K = K_inf (dK/dt = 0), e1 outside the funnel returns 1, else the
cse'd z1, eta1, eta2 are written and 0 is returned (no domain checks: the peer is the plain
formula).

Usage: sympy_peer.py OUT.hpp      the C++ peer (namespace ppfxt::sympy_peer, EtaOut)
       sympy_peer.py --c OUT.h    the same formulas as C99 functions peer_eta_<UBF>_<PF>(pf, ubf,
                                  t, e1, out) over ppfxt_eta.h's types, for the user-compiled
                                  harness bench/eta_user_harness.c
(Debian's python3-sympy; the output is byte-identical run to run)
"""
import sys

import sympy as sp
from sympy.printing.c import C99CodePrinter

PF_FIELDS = ["e0", "delta_l", "delta_u", "einf_l", "einf_u", "Ts", "a_l", "b_l", "a_u", "b_u"]
UBF_FIELDS = ["c1", "c2", "m", "n"]
S = {name: sp.Symbol(name, real=True) for name in PF_FIELDS + UBF_FIELDS + ["t", "e1"]}
t, e1, Ts = S["t"], S["e1"], S["Ts"]


def pf_constant(v, b):
    if v == "exp":
        return sp.Integer(1)
    if v == "sech":
        return 2 * sp.exp(b) / (sp.exp(2 * b) + 1)
    if v == "csch":
        return 2 * sp.exp(b) / (sp.exp(2 * b) - 1)
    return 2 / (sp.exp(2 * b) - 1)  # coth


def pf_shape(v, a, b):
    x = a * t / (Ts - t) + b
    if v == "exp":
        return (Ts - t) / Ts * sp.exp(1 - Ts / (Ts - t))
    if v == "sech":
        return 1 / sp.cosh(x) / pf_constant(v, b)
    if v == "csch":
        return 1 / sp.sinh(x) / pf_constant(v, b)
    # coth(x) - 1 as 2 e^(-2x) / (1 - e^(-2x)): the form 2 / (e^(2x) - 1) of the template
    # overflows in its derivative (inf / inf) once 2x > 709, reached as t -> Ts.
    return 2 * sp.exp(-2 * x) / (1 - sp.exp(-2 * x)) / pf_constant(v, b)


def funnel(v):
    kl = (S["e0"] - S["delta_l"] + S["einf_l"]) * pf_shape(v, S["a_l"], S["b_l"]) - S["einf_l"]
    ku = (S["e0"] + S["delta_u"] - S["einf_u"]) * pf_shape(v, S["a_u"], S["b_u"]) + S["einf_u"]
    return kl, ku


def z1_of(u, kl, ku):
    sl, su = e1 - kl, ku - e1
    if u == "ubf29":
        return -S["c1"] / sl ** S["m"] + S["c2"] / su ** S["n"]
    if u == "ubf30":
        return e1 + (-S["c1"] / sl ** S["m"] + S["c2"] / su ** S["n"]) / 2
    return sp.log(sl / su)  # ppc


class Printer(C99CodePrinter):
    """C99 printing, parameters read from the structs (through `acc`: "." or "->")."""

    def __init__(self, acc):
        super().__init__()
        self.acc = acc

    def _print_Symbol(self, expr):
        if expr.name in PF_FIELDS:
            return "pf" + self.acc + expr.name
        if expr.name in UBF_FIELDS:
            return "ubf" + self.acc + expr.name
        return super()._print_Symbol(expr)


# The spelling of each output language: the struct access, and where each output is stored
# (the C ppfxt_eta has no Kl, Ku: locals there).
CXX = {"acc": ".", "store": lambda n: "out." + n}
C99 = {"acc": "->", "store": lambda n: n if n in ("Kl", "Ku") else "out->" + n}


def body(exprs, names, indent, lang=CXX):
    temps, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"), order="canonical")
    p = Printer(lang["acc"])
    lines = [f"{indent}const double {p.doprint(s)} = {p.doprint(e)};" for s, e in temps]
    lines += [f"{indent}{lang['store'](n)} = {p.doprint(e)};" for n, e in zip(names, reduced)]
    return "\n".join(lines)


def kernel(u, v):
    kl, ku = funnel(v)
    z1 = z1_of(u, kl, ku)
    z1_inf = z1_of(u, -S["einf_l"], S["einf_u"])
    inf = body([z1_inf, sp.diff(z1_inf, e1)], ["z1", "eta1"], "    ")
    pre = body([kl, ku, z1, sp.diff(z1, e1), sp.diff(z1, t)], ["Kl", "Ku", "z1", "eta1", "eta2"],
               "  ")
    return f"""inline int eta_{u}_{v}(const ppfxt_pf_params& pf, const ppfxt_ubf_params& ubf, double t,
    double e1, generated::EtaOut& out) noexcept {{
  (void)ubf;
  if (!(t < pf.Ts)) {{
    if (!(e1 + pf.einf_l > 0.0) || !(pf.einf_u - e1 > 0.0)) return 1;
{inf}
    out.eta2 = 0.0;
    return 0;
  }}
{pre}
  if (!(e1 - out.Kl > 0.0) || !(out.Ku - e1 > 0.0)) return 1;
  return 0;
}}
"""


def c_kernel(u, v):
    """The C99 form of kernel(u, v): the same expressions, cse and funnel test."""
    kl, ku = funnel(v)
    z1 = z1_of(u, kl, ku)
    z1_inf = z1_of(u, -S["einf_l"], S["einf_u"])
    inf = body([z1_inf, sp.diff(z1_inf, e1)], ["z1", "eta1"], "    ", C99)
    pre = body([kl, ku, z1, sp.diff(z1, e1), sp.diff(z1, t)], ["Kl", "Ku", "z1", "eta1", "eta2"],
               "  ", C99)
    return f"""static inline int peer_eta_{u}_{v}(const ppfxt_pf_params *pf,
    const ppfxt_ubf_params *ubf, double t, double e1, ppfxt_eta *out) {{
  double Kl, Ku;
  (void)ubf;
  if (!(t < pf->Ts)) {{
    if (!(e1 + pf->einf_l > 0.0) || !(pf->einf_u - e1 > 0.0)) return 1;
{inf}
    out->eta2 = 0.0;
    return 0;
  }}
{pre}
  if (!(e1 - Kl > 0.0) || !(Ku - e1 > 0.0)) return 1;
  return 0;
}}
"""


def write(path, head, kernel_of, tail):
    """head, the kernel of every UBF x PF pair, tail: the peer file."""
    parts = [head]
    for u in ["ubf29", "ubf30", "ppc"]:
        for v in ["exp", "sech", "csch", "coth"]:
            parts.append(kernel_of(u, v))
    parts.append(tail)
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(parts))


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--c":
        write(sys.argv[2],
              "/* sympy_peer.h: generated by bench/sympy_peer.py --c (SymPy " + sp.__version__ +
              " cse + C99 printer); do not edit.\n"
              " * The peer of the generated eta kernels for bench/eta_user_harness.c (C99 over the"
              " types\n * of ppfxt_eta.h); z1, eta1, eta2 are written before the funnel test. */\n"
              "#ifndef PPFXT_SYMPY_PEER_H\n#define PPFXT_SYMPY_PEER_H\n\n#include <math.h>\n\n"
              "#include \"ppfxt_eta.h\"\n", c_kernel, "#endif /* PPFXT_SYMPY_PEER_H */\n")
        return
    if len(sys.argv) != 2:
        sys.exit("usage: sympy_peer.py OUT.hpp | sympy_peer.py --c OUT.h")
    write(sys.argv[1],
          "// sympy_peer.hpp: generated by bench/sympy_peer.py (SymPy " + sp.__version__ + " cse +"
          " C99 printer); do not edit.\n"
          "// The peer of the generated eta kernels for bench/eta_batch_bench.cpp; z1, eta1, eta2\n"
          "// are written before the funnel test (a plain transcription; the benchmark points are\n"
          "// inside the funnel).\n"
          "#pragma once\n\n#include <cmath>\n\n#include \"ppfxt/generated/eta_kernels.hpp\"\n\n"
          "namespace ppfxt::sympy_peer {\nusing namespace std;\n", kernel,
          "}  // namespace ppfxt::sympy_peer\n")


if __name__ == "__main__":
    main()
