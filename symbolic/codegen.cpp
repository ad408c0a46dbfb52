#include "symbolic/codegen.hpp"

#include <array>
#include <cctype>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lemmas/parameter_list.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/printer.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;

namespace {

using lemmas::kPfParameters;
using lemmas::kUbfParameters;
using lemmas::Parameter;

// The generated code is printed in four flavours: C or C++, and the double hot path or the
// long double slow path ("wide") of the same expressions.
struct Style {
  Lang lang;
  bool wide = false;
  std::string pf, ubf;  // "pf->" or "pf."
  std::string math;     // "" or "std::"
  std::string suffix;   // "" or "l" (C long double functions)
  std::string real;     // "double" or "long double"
  std::string fabs() const { return math + "fabs" + suffix; }
};

Style style(Lang lang, bool wide = false) {
  Style st{lang, wide, "pf->", "ubf->", "", "", "double"};
  if (lang == Lang::cpp) st.pf = "pf.", st.ubf = "ubf.", st.math = "std::";
  if (wide) st.real = "long double", st.suffix = lang == Lang::c ? "l" : "";
  return st;
}

std::map<std::string, std::string> symbol_text(const Style& st) {
  std::map<std::string, std::string> m;
  // The wide flavour lifts every parameter to long double before any arithmetic on it.
  auto lift = [&](const std::string& x) { return st.wide ? "((long double)" + x + ")" : x; };
  for (const Parameter& f : kPfParameters)
    m[std::string(f.name)] = lift(st.pf + std::string(f.name));
  for (const Parameter& f : kUbfParameters)
    m[std::string(f.name)] = lift(st.ubf + std::string(f.name));
  m["t"] = lift("t");
  m["e1"] = lift("e1");
  for (const char* f : {"tau", "sl", "su", "Kl", "Ku", "dKl", "dKu"}) m[f] = f;
  return m;
}

std::string pf_suffix(PfVariant v, bool as_printed) {
  return std::string(lemmas::pf_name(v)) + (as_printed ? "_as_printed" : "");
}

// The fields of ppfxt_pf_params (ppfxt_ubf_params) a PF (UBF) reads, in list order.
std::vector<Parameter> pf_fields(PfVariant v, bool as_printed) {
  std::vector<Parameter> f;
  for (const Parameter& p : kPfParameters)
    if (lemmas::pf_reads(p, v, as_printed)) f.push_back(p);
  return f;
}
std::vector<Parameter> ubf_fields(UbfVariant u) {
  std::vector<Parameter> f;
  for (const Parameter& p : kUbfParameters)
    if (lemmas::ubf_reads(p, u)) f.push_back(p);
  return f;
}

// "first invalid field" and "inside the box" functions of one PF or UBF.
std::string check_functions(const Style& st, const std::string& name, const std::string& kind,
                            const std::vector<Parameter>& fields) {
  const bool c = st.lang == Lang::c;
  const std::string arg = kind == "pf"
                              ? (c ? "const ppfxt_pf_params *pf" : "const ppfxt_pf_params& pf")
                              : (c ? "const ppfxt_ubf_params *ubf" : "const ppfxt_ubf_params& ubf");
  const std::string acc = kind == "pf" ? st.pf : st.ubf;
  const std::string pre = c ? "static inline " : "inline ";
  const std::string fn = c ? "ppfxt_" + kind + "_" + name : kind + "_" + name;
  const std::string nx = c ? "" : " noexcept";
  std::ostringstream os;
  os << "/* The first field " << fn << " reads that is outside its domain, or 0. */\n"
     << pre << "const char *" << fn << "_invalid(" << arg << ")" << nx << " {\n";
  if (fields.empty()) os << "  (void)" << kind << ";\n";
  // A finite field may be any number; a positive or odd-ratio one must be > 0 (a double cannot
  // show the odd ratio).
  for (const Parameter& f : fields) {
    const std::string x = acc + std::string(f.name);
    if (f.rule == lemmas::Rule::finite) {
      os << "  if (!ppfxt_finite(" << x << ")) return \"" << f.name << "\";\n";
    } else {
      os << "  if (!(" << x << " > 0.0 && ppfxt_finite(" << x << "))) return \"" << f.name
         << "\";\n";
    }
  }
  os << "  return 0;\n}\n";
  os << "/* 1 when every field " << fn << " reads is inside the box of the double evaluation. */\n"
     << pre << "int " << fn << "_in_box(" << arg << ")" << nx << " {\n";
  if (fields.empty()) {
    os << "  (void)" << kind << ";\n  return 1;\n}\n\n";
    return os.str();
  }
  os << "  return ";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string x = acc + std::string(fields[i].name);
    os << (i ? " &\n         " : "");
    if (fields[i].rule == lemmas::Rule::finite) {
      os << "ppfxt_in_box_abs(" << x << ")";
    } else {
      os << "ppfxt_in_box(" << x << ")";
    }
  }
  os << ";\n}\n\n";
  return os.str();
}

// PF layer: K_l, dK_l/dt, K_u, dK_u/dt with CSE across the four.
std::string pf_function(const Style& st, PfVariant v, bool as_printed) {
  CsePrinter p(symbol_text(st), st.math, st.real, st.suffix);
  const bool c = st.lang == Lang::c;
  const std::string deref = c ? "*" : "";
  p.add_output(deref + "Kl", pf_stable(v, PfSide::lower, as_printed));
  p.add_output(deref + "dKl", pf_stable_dt(v, PfSide::lower, as_printed));
  p.add_output(deref + "Ku", pf_stable(v, PfSide::upper, as_printed));
  p.add_output(deref + "dKu", pf_stable_dt(v, PfSide::upper, as_printed));
  std::ostringstream os;
  const std::string name = pf_suffix(v, as_printed) + (st.wide ? "_wide" : "");
  const std::string r = st.real;
  if (c) {
    os << "static inline void ppfxt_pf_" << name << "(const ppfxt_pf_params *pf, double t, " << r
       << " *Kl, " << r << " *dKl,\n    " << r << " *Ku, " << r << " *dKu) {\n";
  } else {
    os << "inline void pf_" << name << "(const ppfxt_pf_params& pf, double t, " << r << "& Kl, "
       << r << "& dKl,\n    " << r << "& Ku, " << r << "& dKu) noexcept {\n";
  }
  os << "  if (!(t < " << st.pf << "Ts)) { /* t >= Ts: K = K_inf exactly, dK/dt = 0 */\n"
     << "    " << deref << "Kl = -" << st.pf << "einf_l;\n"
     << "    " << deref << "dKl = 0.0;\n"
     << "    " << deref << "Ku = " << st.pf << "einf_u;\n"
     << "    " << deref << "dKu = 0.0;\n"
     << "    return;\n  }\n";
  if (st.wide) {
    os << "  const long double tau = (long double)" << st.pf << "Ts - (long double)t;\n";
  } else {
    os << "  const double tau = " << st.pf << "Ts - t;\n";
  }
  os << p.str("  ") << "}\n\n";
  return os.str();
}

// The UBF layer of one pair printed into `p` (outputs z1, eta1, eta2 and the guards).
void ubf_outputs(CsePrinter& p, UbfVariant u) {
  const auto& s = syms();
  const UbfLayer layer = ubf_layer(u);
  p.set_outer_factors({"dKl", "dKu"});
  p.add_output("z1", layer.z1);
  p.add_output("eta1", layer.eta1);
  p.add_output("eta2", layer.eta2);
  if (u == UbfVariant::ppc) {
    p.add_output("gl", s.sl / s.su);
  } else {
    p.add_output("gl", GiNaC::pow(s.sl, -s.m));
    p.add_output("gu", GiNaC::pow(s.su, -s.n));
  }
}

// UBF layer composed with a PF function: the kernel of one pair (hot path, slow path, checks).
std::string eta_function(const Style& st, UbfVariant u, PfVariant v, bool as_printed) {
  const bool c = st.lang == Lang::c;
  const Style wst = style(st.lang, true);
  const std::string ubfn(lemmas::ubf_name(u));
  const std::string pfn = pf_suffix(v, as_printed);
  const std::string name = ubfn + "_" + pfn;
  const std::string kpre = c ? "ppfxt_eta_" : "eta_";
  const std::string ppre = c ? "ppfxt_pf_" : "pf_";
  const std::string upre = c ? "ppfxt_ubf_" : "ubf_";
  const std::string amp = c ? "&" : "";
  const std::string pfa = c ? "const ppfxt_pf_params *pf" : "const ppfxt_pf_params& pf";
  const std::string ubfa = c ? "const ppfxt_ubf_params *ubf" : "const ppfxt_ubf_params& ubf";
  const std::string outa = c ? "ppfxt_eta *out" : "EtaOut& out";
  const std::string out = c ? "out->" : "out.";
  const std::string nx = c ? "" : " noexcept";
  const std::string pre = c ? "static inline " : "inline ";
  std::ostringstream os;

  // Domain check.
  os << "/* The first input of " << kpre << name << " outside its domain (a field name, \"t\" or "
     << "\"e1\"), or 0. */\n"
     << pre << "const char *" << kpre << name << "_invalid(" << pfa << ", " << ubfa
     << ", double t,\n    double e1)" << nx << " {\n"
     << "  const char *w = " << ppre << pfn << "_invalid(pf);\n"
     << "  if (w) return w;\n"
     << "  w = " << upre << ubfn << "_invalid(ubf);\n"
     << "  if (w) return w;\n"
     << "  if (!(t >= 0.0 && ppfxt_finite(t))) return \"t\";\n"
     << "  if (!ppfxt_finite(e1)) return \"e1\";\n"
     << "  return 0;\n}\n\n";

  // Slow path: the same expressions in long double.
  {
    CsePrinter p(symbol_text(wst), wst.math, wst.real, wst.suffix);
    ubf_outputs(p, u);
    const std::string ld = "long double";
    os << "/* " << kpre << name << " in long double (used when the double evaluation leaves its "
       << "box). keep: z1, eta1 (and K) are the double ones. */\n"
       << (c ? "static inline int " : "inline int ") << kpre << name << "_slow(" << pfa << ", "
       << ubfa << ", double t,\n    double e1, int keep, double z1d, double eta1d, " << outa << ")"
       << nx << " {\n"
       << "  " << ld << " Kl, dKl, Ku, dKu, z1, eta1, eta2, gl, gu;\n"
       << "  " << ppre << pfn << "_wide(pf, t, " << amp << "Kl, " << amp << "dKl, " << amp << "Ku, "
       << amp << "dKu);\n"
       << "  const " << ld << " sl = (long double)e1 - Kl;\n"
       << "  const " << ld << " su = Ku - (long double)e1;\n"
       << "  if (Kl >= Ku) return PPFXT_FUNNEL_CROSSED;\n"
       << "  if (!(sl > 0.0L) || !(su > 0.0L)) return PPFXT_OUTSIDE_FUNNEL;\n";
    if (u == UbfVariant::ppc) os << "  (void)ubf;\n";
    os << p.str("  ");
    os << "  (void)gl;\n  (void)gu;\n"
       << "  (void)dKl;\n  (void)dKu;\n";
    // The C++ kernel also returns K and dK/dt (EtaOut): they must fit as well.
    os << (c ? "  if (!ppfxt_fits(eta2)) return PPFXT_NOT_REPRESENTABLE;\n"
             : "  if (!ppfxt_fits(eta2) || !ppfxt_fits(dKl) || !ppfxt_fits(dKu))\n"
               "    return PPFXT_NOT_REPRESENTABLE;\n")
       << "  if (!keep && (!ppfxt_fits(z1) || !ppfxt_fits(eta1)"
       << (c ? "" : " || !ppfxt_fits(Kl) || !ppfxt_fits(Ku)") << "))\n"
       << "    return PPFXT_NOT_REPRESENTABLE;\n"
       << "  " << out << "z1 = keep ? z1d : (double)z1;\n"
       << "  " << out << "eta1 = keep ? eta1d : (double)eta1;\n"
       << "  " << out << "eta2 = (double)eta2;\n";
    if (!c) {
      os << "  if (!keep) {\n    out.Kl = (double)Kl;\n    out.Ku = (double)Ku;\n  }\n"
         << "  out.dKl = (double)dKl;\n  out.dKu = (double)dKu;\n";
    }
    os << "  return PPFXT_OK;\n}\n\n";
  }

  // Hot path.
  CsePrinter p(symbol_text(st), st.math, st.real, st.suffix);
  ubf_outputs(p, u);
  if (c) {
    os << "static inline int ppfxt_eta_" << name
       << "(const ppfxt_pf_params *pf, const ppfxt_ubf_params *ubf,\n"
       << "    double t, double e1, ppfxt_eta *out) {\n";
  } else {
    os << "inline int eta_" << name
       << "(const ppfxt_pf_params& pf, const ppfxt_ubf_params& ubf, double t,\n"
       << "    double e1, EtaOut& out) noexcept {\n";
  }
  // Every field inside the box is inside its domain (finite: |x| <= BOX_MAX; positive:
  // [BOX_MIN, BOX_MAX]), so the field-by-field check runs only outside the box or for a t or e1
  // that may be outside theirs.
  os << "  double Kl, dKl, Ku, dKu, z1, eta1, eta2, gl, gu = 1.0;\n"
     << "  /* Inside the box every field is inside its domain: the fields are checked one by one\n"
     << "   * only outside it, or where t or e1 may be outside theirs. */\n"
     << "  const int box = " << ppre << pfn << "_in_box(pf) & " << upre << ubfn << "_in_box(ubf);\n"
     << "  if (!(box & (t >= 0.0) & ppfxt_finite(t) & ppfxt_finite(e1)) &&\n"
     << "      " << kpre << name << "_invalid(pf, ubf, t, e1))\n"
     << "    return PPFXT_INVALID_PARAMETER;\n"
     << "  /* t = 0: K_l(0) = e0 - delta_l" << (as_printed ? "" : ", K_u(0) = e0 + delta_u")
     << " exactly; the sign of the distance is exact. */\n"
     << "  if (t == 0.0 && !(ppfxt_sum3(e1, -" << st.pf << "e0, " << st.pf
     << "delta_l) > 0.0)) return PPFXT_OUTSIDE_FUNNEL;\n";
  if (!as_printed) {
    os << "  if (t == 0.0 && !(ppfxt_sum3(" << st.pf << "e0, -e1, " << st.pf
       << "delta_u) > 0.0)) return PPFXT_OUTSIDE_FUNNEL;\n";
  }
  os << "  /* Outside the box the double K may overflow or underflow: all in long double. */\n"
     << "  if (!box) return " << kpre << name << "_slow(pf, ubf, t, e1, 0, 0.0, 0.0, out);\n"
     << "  " << ppre << pfn << "(pf, t, " << amp << "Kl, " << amp << "dKl, " << amp << "Ku, " << amp
     << "dKu);\n"
     << "  {\n"
     << "    const double sl = e1 - Kl;\n"
     << "    const double su = Ku - e1;\n"
     << "    if (Kl >= Ku) return PPFXT_FUNNEL_CROSSED;\n"
     << "    if (!(sl > 0.0) || !(su > 0.0)) return PPFXT_OUTSIDE_FUNNEL;\n";
  if (u == UbfVariant::ppc) os << "    (void)ubf;\n";
  os << p.str("    ") << "  }\n";
  const std::string guard_g = u == UbfVariant::ppc ? "(gl >= PPFXT_TINY) & (gl <= PPFXT_HUGE)"
                                                   : "(gl >= PPFXT_TINY) & (gu >= PPFXT_TINY)";
  os << "  {\n"
     << "    const int keep = ppfxt_finite(z1) & ppfxt_finite(eta1) & " << guard_g << ";\n"
     << "    const int dk = (!(t < " << st.pf << "Ts)) | ((" << st.fabs()
     << "(dKl) >= PPFXT_TINY) & (" << st.fabs() << "(dKu) >= PPFXT_TINY));\n"
     << "    if (!(keep & dk & ppfxt_finite(eta2))) {\n"
     << "      const int rc = " << kpre << name << "_slow(pf, ubf, t, e1, keep, z1, eta1, out);\n";
  if (!c)
    os << "      if (rc == PPFXT_OK && keep) {\n        out.Kl = Kl;\n        out.Ku = Ku;\n      "
          "}\n";
  os << "      return rc;\n    }\n"
     << "  }\n"
     << "  (void)gu;\n"
     << "  " << out << "z1 = z1;\n  " << out << "eta1 = eta1;\n  " << out << "eta2 = eta2;\n";
  if (!c) {
    os << "  out.Kl = Kl;\n  out.Ku = Ku;\n  out.dKl = dKl;\n  out.dKu = dKu;\n";
  }
  os << "  return PPFXT_OK;\n}\n\n";
  return os.str();
}

// "typedef struct { double e0, delta_l, ...; } ppfxt_pf_params;": the C struct of one list, its
// fields in list order (the order of DESIGN.md section 5).
template <std::size_t N>
std::string c_struct(const std::array<Parameter, N>& list, const char* type) {
  std::string s = "typedef struct { double ";
  for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + std::string(list[i].name);
  return s + "; } " + type + ";\n";
}

// The PF fields exp ignores, "a_l, b_l, a_u, b_u".
std::string ignored_by_exp() {
  std::string s;
  for (const Parameter& p : kPfParameters) {
    if (lemmas::pf_reads(p, PfVariant::exp, false)) continue;
    s += (s.empty() ? "" : ", ") + std::string(p.name);
  }
  return s;
}

// clang-format off
const char* const kTypesRest =
    "typedef struct { double z1, eta1, eta2; } ppfxt_eta;\n"
    "\n"
    "/* Return codes of every kernel (out is written only with PPFXT_OK). */\n"
    "#define PPFXT_OK 0                /* inside the funnel: z1, eta1, eta2 finite */\n"
    "#define PPFXT_OUTSIDE_FUNNEL 1    /* e1 not strictly inside (K_l(t), K_u(t)) */\n"
    "#define PPFXT_INVALID_PARAMETER 2 /* an input outside the domain (the _invalid function names it) */\n"
    "#define PPFXT_NOT_REPRESENTABLE 3 /* inside, but an output is beyond +-DBL_MAX */\n"
    "#define PPFXT_FUNNEL_CROSSED 4    /* K_l(t) >= K_u(t): these parameters give no funnel at t */\n"
    "\n"
    "/* The box of the double evaluation: every positive field a kernel reads in\n"
    " * [PPFXT_BOX_MIN, PPFXT_BOX_MAX] = [2^-16, 2^16] and |e0| <= PPFXT_BOX_MAX. There, and when\n"
    " * s_l^-m, s_u^-n (s_l/s_u for ppc) and, for t < Ts, |dK_l/dt|, |dK_u/dt| are at least\n"
    " * PPFXT_TINY = 2^-900 (and s_l/s_u at most PPFXT_HUGE = 2^900), and z1, eta1, eta2 are\n"
    " * finite, the double evaluation is returned; otherwise the kernel recomputes in long double\n"
    " * (the _slow function; z1, eta1 are kept from double when only dK/dt was tiny). */\n"
    "#define PPFXT_BOX_MIN 1.52587890625e-05\n"
    "#define PPFXT_BOX_MAX 65536.0\n"
    "#define PPFXT_TINY 1.1830521861667747e-271\n"
    "#define PPFXT_HUGE 8.4527124981706439e+270\n"
    "/* DBL_MAX, the largest finite double (spelled out: this header needs only <math.h>). */\n"
    "#define PPFXT_DBL_MAX 1.7976931348623157e+308\n"
    "\n"
    "/* The tests below use & on their comparisons (each is 0 or 1), not &&: no branch per field on\n"
    " * the kernels' hot path. */\n"
    "static inline int ppfxt_finite(double x) { return (x > -HUGE_VAL) & (x < HUGE_VAL); }\n"
    "static inline int ppfxt_fits(long double x) {\n"
    "  return x >= -(long double)PPFXT_DBL_MAX && x <= (long double)PPFXT_DBL_MAX;\n"
    "}\n"
    "static inline int ppfxt_in_box(double x) { return (x >= PPFXT_BOX_MIN) & (x <= PPFXT_BOX_MAX); }\n"
    "static inline int ppfxt_in_box_abs(double x) {\n"
    "  return (x >= -PPFXT_BOX_MAX) & (x <= PPFXT_BOX_MAX);\n"
    "}\n"
    "/* a + b + c, with the sign of the exact sum (two error-free sums; NaN if a partial sum\n"
    " * overflows). */\n"
    "static inline double ppfxt_sum3(double a, double b, double c) {\n"
    "  const double s = a + b, bs = s - a, es = (a - (s - bs)) + (b - bs);\n"
    "  const double r = s + c, br = r - s, er = (s - (r - br)) + (c - br);\n"
    "  return r + (er + es);\n"
    "}\n"
    "#endif\n\n";
// clang-format on

std::string types_text() {
  return "#ifndef PPFXT_ETA_TYPES_DEFINED\n"
         "#define PPFXT_ETA_TYPES_DEFINED\n"
         "/* Parameters of the performance functions (21)-(28); " +
         ignored_by_exp() + " are ignored by exp. */\n" +
         c_struct(kPfParameters, "ppfxt_pf_params") +
         "/* Parameters of the barrier functions (29), (30) (ignored by ppc). */\n" +
         c_struct(kUbfParameters, "ppfxt_ubf_params") + kTypesRest;
}

// clang-format off
const char* const kSimdHead =
    "#ifndef PPFXT_ETA_SIMD_DEFINED\n"
    "#define PPFXT_ETA_SIMD_DEFINED\n"
    "/* Batch kernels ppfxt_eta_<UBF>_<PF>_n(pf, ubf, n, t, e1, z1, eta1, eta2, code): code[i] is\n"
    " * the scalar kernel's code for point i; z1[i], eta1[i], eta2[i] are written only where it is\n"
    " * PPFXT_OK; the return value is the number of such points. Instruction sets, chosen at run\n"
    " * time by ppfxt_eta_best_isa() (the _n_isa form takes one explicitly: it must be supported\n"
    " * by the processor):\n"
    " *   PPFXT_ISA_SCALAR  the scalar kernel point by point (always available),\n"
    " *   PPFXT_ISA_AVX2    4 lanes (AVX2 and FMA), PPFXT_ISA_AVX512  8 lanes (AVX-512F).\n"
    " * The vector paths are compiled when the includer defines PPFXT_ETA_SIMD: 1 = glibc libmvec\n"
    " * (link -lm; the build's default), 2 = SLEEF's 1-ulp functions (link -lsleef); x86-64 GCC or\n"
    " * Clang. No -ffast-math is needed or assumed. A lane keeps the vector result only when its\n"
    " * code is 0 beyond doubt: t > 0 and finite, e1 finite, s_l and s_u above PPFXT_BATCH_EDGE\n"
    " * times the size of the funnel (|K_l| + |K_u| + |e0| + delta_l + delta_u + einf_l + einf_u),\n"
    " * s^-m (s_l/s_u for ppc) and, for t < Ts, |dK/dt| at least PPFXT_BATCH_GUARD PPFXT_TINY\n"
    " * (s_l/s_u at most PPFXT_HUGE / PPFXT_BATCH_GUARD), |z1|, |eta1|, |eta2| at most\n"
    " * PPFXT_DBL_MAX / PPFXT_BATCH_GUARD. Every other lane, and every point when a parameter is\n"
    " * outside the box, is computed by the scalar kernel (compiled for the includer's target,\n"
    " * never inlined into the vector code). So the codes are the scalar kernel's for every point;\n"
    " * the values are the same expressions with the vector functions, within the scalar kernels'\n"
    " * bound above against GiNaC at 60 digits (tests/symbolic/codegen_batch_test.cpp). */\n"
    "#define PPFXT_ISA_SCALAR 0\n"
    "#define PPFXT_ISA_AVX2 1\n"
    "#define PPFXT_ISA_AVX512 2\n"
    "/* 2^-30: the vector K differs from the scalar K by a few ulps of the funnel's size (the vector\n"
    " * functions are within 4 ulps); a lane this close to an edge goes to the scalar kernel. */\n"
    "#define PPFXT_BATCH_EDGE 9.3132257461547852e-10\n"
    "/* The factor by which a vector guard must pass (vector and scalar values differ by far less\n"
    " * than a factor 2). */\n"
    "#define PPFXT_BATCH_GUARD 16.0\n"
    "#if defined(PPFXT_ETA_SIMD) && defined(__x86_64__) && defined(__GNUC__)\n"
    "#define PPFXT_ETA_SIMD_X86 1\n"
    "#include <immintrin.h>\n"
    "#define PPFXT_TARGET_AVX2 __attribute__((target(\"avx2,fma\")))\n"
    "#define PPFXT_TARGET_AVX512 __attribute__((target(\"avx512f\")))\n"
    "typedef double ppfxt_v4 __attribute__((vector_size(32)));\n"
    "typedef long long ppfxt_v4i __attribute__((vector_size(32)));\n"
    "typedef double ppfxt_v8 __attribute__((vector_size(64)));\n"
    "typedef long long ppfxt_v8i __attribute__((vector_size(64)));\n"
    "#if PPFXT_ETA_SIMD == 2\n"
    "#define PPFXT_V4F(f) Sleef_##f##d4_u10avx2\n"
    "#define PPFXT_V8F(f) Sleef_##f##d8_u10avx512f\n"
    "#define PPFXT_V4F2(f) Sleef_##f##d4_u10avx2\n"
    "#define PPFXT_V8F2(f) Sleef_##f##d8_u10avx512f\n"
    "#elif PPFXT_ETA_SIMD == 1\n"
    "#define PPFXT_V4F(f) _ZGVdN4v_##f\n"
    "#define PPFXT_V8F(f) _ZGVeN8v_##f\n"
    "#define PPFXT_V4F2(f) _ZGVdN4vv_##f\n"
    "#define PPFXT_V8F2(f) _ZGVeN8vv_##f\n"
    "#else\n"
    "#error \"PPFXT_ETA_SIMD must be 1 (libmvec) or 2 (SLEEF)\"\n"
    "#endif\n";
// clang-format on

// The unary vector functions the printer may call (symbolic/printer.hpp), and the binary one.
constexpr const char* kVecUnary[] = {"exp", "expm1", "log", "sinh", "cosh", "tanh"};

struct Lanes {
  int w;             // lanes
  std::string t;     // "ppfxt_v4"
  std::string attr;  // "PPFXT_TARGET_AVX2"
  std::string mm;    // "__m256d"
  std::string f;     // "PPFXT_V4F"
  std::string sqrt;  // "_mm256_sqrt_pd"
};
const Lanes kLanes[] = {
    {4, "ppfxt_v4", "PPFXT_TARGET_AVX2", "__m256d", "PPFXT_V4F", "_mm256_sqrt_pd"},
    {8, "ppfxt_v8", "PPFXT_TARGET_AVX512", "__m512d", "PPFXT_V8F", "_mm512_sqrt_pd"}};

std::string simd_prelude() {
  std::ostringstream os;
  os << kSimdHead;
  // Declared here, with the target attribute: sleef.h declares its vector functions only when
  // the translation unit is compiled for AVX, glibc's math.h its libmvec variants only under
  // __FAST_MATH__ (as OpenMP simd variants).
  // const, nothrow: the vector functions read nothing but their arguments, set no errno and do
  // not throw, so a call on parameters only (coth's expm1(-2 b)) is hoisted out of the loop over
  // the blocks.
  os << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n"
     << "/* SLEEF 1-ulp (u10) and libmvec AVX2 (d) and AVX-512 (e) variants. */\n";
  for (const Lanes& l : kLanes) {
    const std::string isa = l.w == 4 ? "d" : "e", wn = std::to_string(l.w);
    const std::string sleef = l.w == 4 ? "d4_u10avx2" : "d8_u10avx512f";
    const std::string args2 = "(" + l.mm + ", " + l.mm + ");\n";
    const std::string decl = l.attr + " __attribute__((const, nothrow)) " + l.mm;
    os << decl << " _ZGV" << isa << "N" << wn << "vv_pow" << args2;
    os << decl << " Sleef_pow" << sleef << args2;
    for (const char* f : kVecUnary) {
      os << decl << " _ZGV" << isa << "N" << wn << "v_" << f << "(" << l.mm << ");\n";
      os << decl << " Sleef_" << f << sleef << "(" << l.mm << ");\n";
    }
  }
  os << "#ifdef __cplusplus\n}\n#endif\n";
  for (const Lanes& l : kLanes) {
    const std::string p = "static inline " + l.attr + " " + l.t + " " + l.t + "_";
    const std::string v = l.t, vi = l.t + "i";
    os << "/* " << l.w
       << " lanes: broadcast, select (m ? a : b lane by lane), |x|, functions. */\n";
    os << p << "set1(double x) {\n  const " << v << " r = {x";
    for (int k = 1; k < l.w; ++k) os << ", x";
    os << "};\n  return r;\n}\n";
    os << p << "sel(" << vi << " m, " << v << " a, " << v << " b) {\n"
       << "  return (" << v << ")(((" << vi << ")a & m) | ((" << vi << ")b & ~m));\n}\n";
    os << p << "abs(" << v << " x) {\n  return " << v << "_sel((" << vi << ")(x < " << v
       << "_set1(0.0)), -x, x);\n}\n";
    os << p << "sqrt(" << v << " x) { return (" << v << ")" << l.sqrt << "((" << l.mm << ")x); }\n";
    os << p << "pow(" << v << " x, " << v << " y) {\n  return (" << v << ")" << l.f << "2(pow)(("
       << l.mm << ")x, (" << l.mm << ")y);\n}\n";
    for (const char* f : kVecUnary)
      os << p << f << "(" << v << " x) { return (" << v << ")" << l.f << "(" << f << ")((" << l.mm
         << ")x); }\n";
  }
  os << "static inline int ppfxt_eta_best_isa(void) {\n"
     << "  __builtin_cpu_init();\n"
     << "  if (__builtin_cpu_supports(\"avx512f\")) return PPFXT_ISA_AVX512;\n"
     << "  if (__builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\"))\n"
     << "    return PPFXT_ISA_AVX2;\n"
     << "  return PPFXT_ISA_SCALAR;\n}\n"
     << "#else\n"
     << "static inline int ppfxt_eta_best_isa(void) { return PPFXT_ISA_SCALAR; }\n"
     << "#endif\n#endif\n\n";
  return os.str();
}

// Whether `text` uses the identifier `id` (not as part of a longer one).
bool uses_identifier(const std::string& text, const std::string& id) {
  auto ident = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
  for (std::size_t at = text.find(id); at != std::string::npos; at = text.find(id, at + 1)) {
    const bool left = at == 0 || !ident(text[at - 1]);
    const bool right = at + id.size() >= text.size() || !ident(text[at + id.size()]);
    if (left && right) return true;
  }
  return false;
}

// The batch entry points of one kernel: the lane function for 4 and 8 lanes (the kernel's hot
// path over SIMD lanes, with the clean mask of kSimdHead), the block loops, the per-point scalar
// call, and _n_isa / _n.
std::string batch_functions(const Style& st, UbfVariant u, PfVariant v, bool as_printed) {
  const bool c = st.lang == Lang::c;
  const std::string ubfn(lemmas::ubf_name(u));
  const std::string pfn = pf_suffix(v, as_printed);
  const std::string name = (c ? "ppfxt_eta_" : "eta_") + ubfn + "_" + pfn;
  const std::string ppre = c ? "ppfxt_pf_" : "pf_";
  const std::string upre = c ? "ppfxt_ubf_" : "ubf_";
  const std::string pfa = c ? "const ppfxt_pf_params *pf" : "const ppfxt_pf_params& pf";
  const std::string ubfa = c ? "const ppfxt_ubf_params *ubf" : "const ppfxt_ubf_params& ubf";
  const std::string nx = c ? "" : " noexcept";
  const std::string pre = c ? "static inline " : "inline ";
  const std::string size = c ? "size_t" : "std::size_t";
  const std::string arrays =
      "const double *t, const double *e1, double *z1, double *eta1,\n"
      "    double *eta2, int *code";
  std::ostringstream os;

  // One point by the scalar kernel; out of line, so that it is the includer's scalar code.
  os << "/* Point i of a batch by the scalar " << name << ": 1 when its code is 0. */\n"
     << (c ? "static __attribute__((noinline, unused)) int " : "[[gnu::noinline]] inline int ")
     << name << "_point(" << pfa << ", " << ubfa << ", " << size << " i,\n    " << arrays << ")"
     << nx << " {\n"
     << "  " << (c ? "ppfxt_eta o;\n" : "EtaOut o{};\n") << "  const int rc = " << name
     << "(pf, ubf, t[i], e1[i], " << (c ? "&o" : "o") << ");\n"
     << "  code[i] = rc;\n"
     << "  if (rc != PPFXT_OK) return 0;\n"
     << "  z1[i] = o.z1;\n  eta1[i] = o.eta1;\n  eta2[i] = o.eta2;\n  return 1;\n}\n\n";

  os << "#ifdef PPFXT_ETA_SIMD_X86\n";
  for (const Lanes& l : kLanes) {
    const std::string vt = l.t, vi = l.t + "i", w = std::to_string(l.w);
    std::map<std::string, std::string> sym;
    for (const Parameter& f : kPfParameters) sym[std::string(f.name)] = "p_" + std::string(f.name);
    for (const Parameter& f : kUbfParameters) sym[std::string(f.name)] = "p_" + std::string(f.name);
    for (const char* f : {"t", "e1", "tau", "sl", "su", "Kl", "Ku", "dKl", "dKu"}) sym[f] = f;
    CsePrinter pp(sym, vt + "_", vt, "");
    pp.add_output("Kl", pf_stable(v, PfSide::lower, as_printed));
    pp.add_output("dKl", pf_stable_dt(v, PfSide::lower, as_printed));
    pp.add_output("Ku", pf_stable(v, PfSide::upper, as_printed));
    pp.add_output("dKu", pf_stable_dt(v, PfSide::upper, as_printed));
    CsePrinter up(sym, vt + "_", vt, "");
    ubf_outputs(up, u);
    const std::string pf_body = pp.str("    "), ubf_body = up.str("    ");
    const std::string body = pf_body + ubf_body;
    std::ostringstream params;
    for (const Parameter& f : kPfParameters) {
      const std::string n(f.name);
      const bool always = n == "Ts" || n == "einf_l" || n == "einf_u";
      if (n == "e0") {  // per lane where e0p is set: a campaign's runs have their own e1(0)
        params << "  " << vt << " p_e0 = " << vt << "_set1(" << st.pf << "e0);\n"
               << "  if (e0p) __builtin_memcpy(&p_e0, e0p, sizeof p_e0);\n";
      } else if (always || uses_identifier(body, "p_" + n))
        params << "  const " << vt << " p_" << n << " = " << vt << "_set1(" << st.pf << n << ");\n";
    }
    for (const Parameter& f : kUbfParameters) {
      const std::string n(f.name);
      if (uses_identifier(body, "p_" + n))
        params << "  const " << vt << " p_" << n << " = " << vt << "_set1(" << st.ubf << n
               << ");\n";
    }
    const std::string z = vt + "_set1(0.0)";
    os << "/* Lanes [0, " << w << ") of " << name << " (the hot path) in " << l.w
       << "-lane SIMD, lane k with e0 = e0p[k] in place of pf's e0 where e0p is\n * not null; "
          "clean[k] != 0 where lane k's result is returned with code 0 (kSimdHead above\n * "
          "PPFXT_ISA_SCALAR). */\n"
       << pre << l.attr << " void " << name << "_v" << w << "(" << pfa << ", " << ubfa
       << ",\n    const double *e0p, const double *tp, const double *e1p, double *z1p, double "
          "*eta1p,\n    double *eta2p,"
       << " long long *cleanp)" << nx << " {\n"
       << "  " << vt << " t, e1, Kl, dKl, Ku, dKu, z1, eta1, eta2, gl, gu = " << vt
       << "_set1(1.0);\n"
       << "  __builtin_memcpy(&t, tp, sizeof t);\n"
       << "  __builtin_memcpy(&e1, e1p, sizeof e1);\n"
       << (u == UbfVariant::ppc ? "  (void)ubf;\n" : "") << params.str() << "  const " << vi
       << " before = (" << vi << ")(t < p_Ts);\n"
       << "  {\n    const " << vt << " tau = p_Ts - t;\n"
       << pf_body << "  }\n"
       << "  Kl = " << vt << "_sel(before, Kl, -p_einf_l);\n"
       << "  dKl = " << vt << "_sel(before, dKl, " << z << ");\n"
       << "  Ku = " << vt << "_sel(before, Ku, p_einf_u);\n"
       << "  dKu = " << vt << "_sel(before, dKu, " << z << ");\n"
       << "  const " << vt << " sl = e1 - Kl;\n"
       << "  const " << vt << " su = Ku - e1;\n"
       << "  {\n"
       << ubf_body << "  }\n"
       << "  {\n"
       << "    const " << vt << " size = " << vt << "_abs(p_e0) + " << st.pf << "delta_l + "
       << st.pf << "delta_u + " << st.pf << "einf_l +\n      " << st.pf << "einf_u;\n"
       << "    const " << vt << " edge = (" << vt << "_abs(Kl) + " << vt << "_abs(Ku) + size) * "
       << "PPFXT_BATCH_EDGE;\n"
       << "    const " << vt << " tiny = " << vt << "_set1(PPFXT_TINY * PPFXT_BATCH_GUARD);\n"
       << "    const " << vt << " big = " << vt << "_set1(PPFXT_DBL_MAX / PPFXT_BATCH_GUARD);\n"
       << "    const " << vi << " dk = ~before | ((" << vi << ")(" << vt << "_abs(dKl) >= tiny) & ("
       << vi << ")(" << vt << "_abs(dKu) >= tiny));\n"
       << "    " << vi << " ok = (" << vi << ")(t > " << z << ") & (" << vi << ")(t < " << vt
       << "_set1(HUGE_VAL));\n"
       << "    ok &= (" << vi << ")(e1 > " << vt << "_set1(-HUGE_VAL)) & (" << vi << ")(e1 < " << vt
       << "_set1(HUGE_VAL));\n"
       << "    ok &= (" << vi << ")(sl > edge) & (" << vi << ")(su > edge) & dk;\n";
    if (u == UbfVariant::ppc) {
      os << "    ok &= (" << vi << ")(gl >= tiny) & (" << vi << ")(gl <= " << vt
         << "_set1(PPFXT_HUGE / PPFXT_BATCH_GUARD));\n"
         << "    (void)gu;\n";
    } else {
      os << "    ok &= (" << vi << ")(gl >= tiny) & (" << vi << ")(gu >= tiny);\n";
    }
    os << "    ok &= (" << vi << ")(" << vt << "_abs(z1) <= big) & (" << vi << ")(" << vt
       << "_abs(eta1) <= big) & (" << vi << ")(" << vt << "_abs(eta2) <= big);\n"
       << "    __builtin_memcpy(cleanp, &ok, sizeof ok);\n"
       << "  }\n"
       << "  __builtin_memcpy(z1p, &z1, sizeof z1);\n"
       << "  __builtin_memcpy(eta1p, &eta1, sizeof eta1);\n"
       << "  __builtin_memcpy(eta2p, &eta2, sizeof eta2);\n"
       << "}\n\n";
    os << "/* The whole blocks of " << w << " points of a batch; returns the points done, adds "
       << "the code 0 ones to *ok. */\n"
       << pre << l.attr << " " << size << " " << name << "_blocks" << w << "(" << pfa << ", "
       << ubfa << ", " << size << " n,\n    " << arrays << ", " << size << " *ok)" << nx
       << " {\n"
       // Local copies of the parameters: the stores into the outputs cannot alias them, so what
       // reads parameters only (coth's expm1(-2 b)) is computed once, outside the loop.
       << "  const ppfxt_pf_params pf_copy = " << (c ? "*" : "") << "pf;\n"
       << "  const ppfxt_ubf_params ubf_copy = " << (c ? "*" : "") << "ubf;\n"
       << "  " << size << " i = 0;\n"
       << "  for (; i + " << w << " <= n; i += " << w << ") {\n"
       << "    double zv[" << w << "], e1v[" << w << "], e2v[" << w << "];\n"
       << "    long long clean[" << w << "];\n"
       << "    int k;\n"
       << "    " << name << "_v" << w << "(" << (c ? "&" : "") << "pf_copy, " << (c ? "&" : "")
       << "ubf_copy, (const double *)0, t + i, e1 + i, zv, e1v,\n        e2v, clean);\n"
       << "    for (k = 0; k < " << w << "; ++k) {\n"
       << "      if (clean[k]) {\n"
       << "        z1[i + k] = zv[k];\n        eta1[i + k] = e1v[k];\n"
       << "        eta2[i + k] = e2v[k];\n        code[i + k] = PPFXT_OK;\n"
       << "        ++*ok;\n"
       << "      } else {\n"
       << "        *ok += " << name << "_point(pf, ubf, i + k, t, e1, z1, eta1, eta2, code);\n"
       << "      }\n    }\n  }\n  return i;\n}\n\n";
  }
  os << "#endif\n\n";

  os << "/* " << name << " at n points with the instruction set isa (PPFXT_ISA_SCALAR, _AVX2, "
     << "_AVX512;\n * supported by the processor): the number of points with code 0. */\n"
     << pre << size << " " << name << "_n_isa(int isa, " << pfa << ", " << ubfa << ",\n    " << size
     << " n, " << arrays << ")" << nx << " {\n"
     << "  " << size << " i = 0, ok = 0;\n"
     << "  if (" << ppre << pfn << "_invalid(pf) || " << upre << ubfn << "_invalid(ubf)) {\n"
     << "    for (; i < n; ++i) code[i] = PPFXT_INVALID_PARAMETER;\n"
     << "    return 0;\n  }\n"
     << "#ifdef PPFXT_ETA_SIMD_X86\n"
     << "  if (" << ppre << pfn << "_in_box(pf) && " << upre << ubfn << "_in_box(ubf)) {\n"
     << "    if (isa == PPFXT_ISA_AVX512)\n"
     << "      i = " << name << "_blocks8(pf, ubf, n, t, e1, z1, eta1, eta2, code, &ok);\n"
     << "    else if (isa == PPFXT_ISA_AVX2)\n"
     << "      i = " << name << "_blocks4(pf, ubf, n, t, e1, z1, eta1, eta2, code, &ok);\n"
     << "  }\n"
     << "#else\n  (void)isa;\n#endif\n"
     << "  for (; i < n; ++i) ok += " << name
     << "_point(pf, ubf, i, t, e1, z1, eta1, eta2, code);\n"
     << "  return ok;\n}\n\n"
     << "/* " << name << " at n points (the instruction set of ppfxt_eta_best_isa()). */\n"
     << pre << size << " " << name << "_n(" << pfa << ", " << ubfa << ", " << size << " n,\n    "
     << arrays << ")" << nx << " {\n"
     << "  return " << name
     << "_n_isa(ppfxt_eta_best_isa(), pf, ubf, n, t, e1, z1, eta1, eta2, "
        "code);\n}\n\n";
  return os.str();
}

std::string all_kernels(const Style& st) {
  std::string s;
  const Style wst = style(st.lang, true);
  for (PfVariant v : all_pf_variants()) {
    s += check_functions(st, std::string(lemmas::pf_name(v)), "pf", pf_fields(v, false));
  }
  s += check_functions(st, "coth_as_printed", "pf", pf_fields(PfVariant::coth, true));
  for (UbfVariant u : all_ubf_variants()) {
    s += check_functions(st, std::string(lemmas::ubf_name(u)), "ubf", ubf_fields(u));
  }
  for (PfVariant v : all_pf_variants()) {
    s += pf_function(st, v, false);
    s += pf_function(wst, v, false);
  }
  s += pf_function(st, PfVariant::coth, true);
  s += pf_function(wst, PfVariant::coth, true);
  for (UbfVariant u : all_ubf_variants()) {
    for (PfVariant v : all_pf_variants()) {
      s += eta_function(st, u, v, false);
      s += batch_functions(st, u, v, false);
    }
    s += eta_function(st, u, PfVariant::coth, true);
    s += batch_functions(st, u, PfVariant::coth, true);
  }
  return s;
}

std::string enum_name(UbfVariant u) {
  return "lemmas::UbfVariant::" + std::string(lemmas::ubf_name(u));
}
std::string enum_name(PfVariant v) {
  return "lemmas::PfVariant::" + std::string(lemmas::pf_name(v));
}

// The body of a C++ function of (u, v, as_printed) that returns `before` + the pair's kernel
// name + `after` for every UBF x PF pair (the printed (28) when as_printed, for coth).
std::string dispatch(const std::string& before, const std::string& after) {
  std::ostringstream os;
  for (UbfVariant u : all_ubf_variants()) {
    os << "  if (u == " << enum_name(u) << ") {\n";
    for (PfVariant v : all_pf_variants()) {
      const std::string base = before + "eta_" + std::string(lemmas::ubf_name(u)) + "_" +
                               std::string(lemmas::pf_name(v));
      os << "    if (v == " << enum_name(v) << ") return ";
      if (v == PfVariant::coth) os << "as_printed ? " << base << "_as_printed" << after << " : ";
      os << base << after << ";\n";
    }
    os << "  }\n";
  }
  return os.str();
}

// eta_<pair>_formula for the benchmark: the hot path of the C++ kernel eta_<pair> alone (the PF
// function, the funnel test and the UBF layer), without the domain and box tests, the t = 0
// and K_l >= K_u tests, the guards and the long double path: what the guarantees cost.
std::string formula_kernels() {
  const Style st = style(Lang::cpp);
  std::ostringstream os;
  for (UbfVariant u : all_ubf_variants()) {
    for (PfVariant v : all_pf_variants()) {
      CsePrinter p(symbol_text(st), st.math, st.real, st.suffix);
      ubf_outputs(p, u);
      const std::string name = std::string(lemmas::ubf_name(u)) + "_" + pf_suffix(v, false);
      os << "/// The hot path of generated::eta_" << name << " without its checks (bench only).\n"
         << "inline int eta_" << name << "_formula(const ppfxt_pf_params& pf, "
         << "const ppfxt_ubf_params& ubf,\n    double t, double e1, generated::EtaOut& out) "
            "noexcept {\n"
         << "  double Kl, dKl, Ku, dKu, z1, eta1, eta2, gl, gu = 1.0;\n"
         << "  generated::pf_" << pf_suffix(v, false) << "(pf, t, Kl, dKl, Ku, dKu);\n"
         << "  const double sl = e1 - Kl;\n"
         << "  const double su = Ku - e1;\n"
         << "  if (!(sl > 0.0) || !(su > 0.0)) return PPFXT_OUTSIDE_FUNNEL;\n";
      if (u == UbfVariant::ppc) os << "  (void)ubf;\n";
      os << p.str("  ") << "  (void)gl;\n  (void)gu;\n"
         << "  out.z1 = z1;\n  out.eta1 = eta1;\n  out.eta2 = eta2;\n"
         << "  out.Kl = Kl;\n  out.Ku = Ku;\n  out.dKl = dKl;\n  out.dKu = dKu;\n"
         << "  return PPFXT_OK;\n}\n\n";
    }
  }
  return os.str();
}

}  // namespace

std::string generate_eta_header(Lang lang) {
  const Style st = style(lang);
  std::ostringstream os;
  if (lang == Lang::c) {
    os << "/* ppfxt_eta.h: generated by ppfxt-codegen; do not edit.\n"
       << " * eta1 = dz1/de1 and eta2 = dz1/dt of (31) for the UBFs (29), (30), ppc and the\n"
       << " * performance functions (21)-(28). Self-contained C99 (also valid C++).\n"
       << " * int ppfxt_eta_<UBF>_<PF>(pf, ubf, t, e1, out), UBF in {ubf29, ubf30, ppc},\n"
       << " * PF in {exp, sech, csch, coth, coth_as_printed}. coth is the corrected (28) (a_u, "
          "b_u);\n"
       << " * coth_as_printed uses a_l, b_l as printed.\n"
       << " *\n"
       << " * Domain (else PPFXT_INVALID_PARAMETER; ppfxt_eta_<UBF>_<PF>_invalid names the "
          "input):\n"
       << " *   t >= 0 and e1 finite; pf->e0 finite; pf->delta_l, delta_u, einf_l, einf_u, Ts\n"
       << " *   finite and > 0; a_l, b_l, a_u, b_u finite and > 0 where the PF reads them (sech,\n"
       << " *   csch, coth; coth_as_printed reads a_l, b_l, b_u; exp none); ubf->c1, c2, m, n\n"
       << " *   finite and > 0 for ubf29, ubf30 (ppc reads none: ubf may be any).\n"
       << " * Inside the domain the kernel returns\n"
       << " *   PPFXT_OUTSIDE_FUNNEL  unless K_l(t) < e1 < K_u(t) (computed; exact at t = 0, "
          "where\n"
       << " *                         K = e0 - delta_l, e0 + delta_u, and at t >= Ts, where\n"
       << " *                         K = -einf_l, einf_u; elsewhere within rounding of K),\n"
       << " *   PPFXT_FUNNEL_CROSSED  when K_l(t) >= K_u(t) (computed): the parameters give no\n"
       << " *                         funnel at t (sech, csch, coth with some a, b: `ppfxt eta`\n"
       << " *                         and the scenario reader refuse such parameters with the\n"
       << " *                         crossing time; lemmas/funnel_order.hpp),\n"
       << " *   PPFXT_NOT_REPRESENTABLE when z1, eta1 or eta2 (evaluated in long double) is "
          "beyond\n"
       << " *                         +-DBL_MAX (the C++ header: also K_l, K_u, dK_l/dt, "
          "dK_u/dt),\n"
       << " *   PPFXT_OK              otherwise, with z1, eta1, eta2 finite (never NaN or Inf).\n"
       << " * *out is written only with PPFXT_OK. Accuracy: the double expressions in the box\n"
       << " * (PPFXT_BOX_MIN below), long double rounded to double outside it; relative 1e-12, or\n"
       << " * 256 eps times the size of the terms that cancel (tests/symbolic/codegen*_test.cpp,\n"
       << " * against GiNaC at 60 digits). The long double\n"
       << " * evaluation needs the x87/quad range (LDBL_MAX_EXP 16384); where long double is\n"
       << " * double it adds no range. -ffinite-math-only (in -ffast-math) lets the compiler drop\n"
       << " * the NaN/Inf checks: the domain check then holds for finite inputs only. */\n"
       << "#ifndef PPFXT_ETA_H\n#define PPFXT_ETA_H\n\n#include <math.h>\n#include <stddef.h>\n\n"
       << types_text() << simd_prelude() << all_kernels(st) << "#endif /* PPFXT_ETA_H */\n";
    return os.str();
  }
  os << "// ppfxt/generated/eta_kernels.hpp: generated by ppfxt-codegen; do not edit.\n"
     << "// eta1 = dz1/de1, eta2 = dz1/dt of (31) for every UBF x PF pair (symbolic/codegen.hpp).\n"
     << "// Domain, return codes and accuracy: as ppfxt_eta.h (the comment above PPFXT_OK); "
        "EtaOut\n"
     << "// also carries K_l, K_u, dK_l/dt, dK_u/dt (written only with kOk).\n"
     << "#pragma once\n\n#include <cmath>\n#include <cstddef>\n\n"
     << "#include \"lemmas/barrier_function.hpp\"\n#include \"lemmas/performance_function.hpp\"\n\n"
     << "extern \"C++\" {\n"
     << types_text() << "}\n\n"
     << simd_prelude() << "namespace ppfxt::generated {\n\n"
     << "/// z1 (29)/(30)/ppc, eta1, eta2 (31), and the funnel K_l, K_u with dK/dt.\n"
     << "struct EtaOut {\n  double z1, eta1, eta2, Kl, Ku, dKl, dKu;\n};\n\n"
     << "/// Return codes (ppfxt_eta.h): 0, outside the funnel, invalid input, not representable,\n"
     << "/// funnel crossed (K_l(t) >= K_u(t)).\n"
     << "inline constexpr int kOk = PPFXT_OK;\n"
     << "inline constexpr int kOutsideFunnel = PPFXT_OUTSIDE_FUNNEL;\n"
     << "inline constexpr int kInvalidParameter = PPFXT_INVALID_PARAMETER;\n"
     << "inline constexpr int kNotRepresentable = PPFXT_NOT_REPRESENTABLE;\n"
     << "inline constexpr int kFunnelCrossed = PPFXT_FUNNEL_CROSSED;\n\n"
     << all_kernels(st)
     << "using EtaKernel = int (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, double, "
        "double,\n"
     << "                          EtaOut&) noexcept;\n\n"
     << "/// The kernel of one pair; as_printed selects the printed (28) for coth (else ignored).\n"
     << "inline EtaKernel eta_kernel(lemmas::UbfVariant u, lemmas::PfVariant v,\n"
     << "                            bool as_printed = false) noexcept {\n";
  os << dispatch("&", "") << "  return nullptr;\n}\n\n"
     << "/// Evaluates one pair: kOk, kOutsideFunnel, kInvalidParameter, kNotRepresentable or\n"
     << "/// kFunnelCrossed\n"
     << "/// (out written only with kOk).\n"
     << "inline int eta(lemmas::UbfVariant u, lemmas::PfVariant v, const ppfxt_pf_params& pf,\n"
     << "               const ppfxt_ubf_params& ubf, double t, double e1, EtaOut& out,\n"
     << "               bool as_printed = false) noexcept {\n"
     << "  const EtaKernel k = eta_kernel(u, v, as_printed);\n"
     << "  return k ? k(pf, ubf, t, e1, out) : kInvalidParameter;\n}\n\n"
     << "/// The first input of the pair's kernel outside its domain (\"Ts\", \"c1\", \"t\", ...), "
        "or\n"
     << "/// nullptr: the input a kInvalidParameter is about.\n"
     << "inline const char* eta_invalid_parameter(lemmas::UbfVariant u, lemmas::PfVariant v,\n"
     << "                                         const ppfxt_pf_params& pf,\n"
     << "                                         const ppfxt_ubf_params& ubf, double t, double "
        "e1,\n"
     << "                                         bool as_printed = false) noexcept {\n";
  os << dispatch("", "_invalid(pf, ubf, t, e1)") << "  return \"ubf\";\n}\n\n"
     << "/// K_l, dK_l/dt, K_u, dK_u/dt of one PF variant (t >= Ts: K_inf, 0), the double\n"
     << "/// evaluation only: inside its box (PPFXT_BOX_MIN) and the domain of the kernels.\n"
     << "struct PfOut {\n  double Kl, dKl, Ku, dKu;\n};\n"
     << "inline void pf_eval(lemmas::PfVariant v, const ppfxt_pf_params& pf, double t, PfOut& o,\n"
     << "                    bool as_printed = false) noexcept {\n"
     << "  switch (v) {\n";
  for (PfVariant v : all_pf_variants()) {
    os << "    case " << enum_name(v) << ":\n";
    if (v == PfVariant::coth) {
      os << "      if (as_printed) {\n"
         << "        pf_coth_as_printed(pf, t, o.Kl, o.dKl, o.Ku, o.dKu);\n"
         << "        return;\n      }\n";
    }
    os << "      pf_" << lemmas::pf_name(v) << "(pf, t, o.Kl, o.dKl, o.Ku, o.dKu);\n"
       << "      return;\n";
  }
  os << "  }\n}\n\n}  // namespace ppfxt::generated\n";
  return os.str();
}

std::string eta_types_text() { return types_text(); }

std::string generate_naive_header() {
  const auto& s = syms();
  std::ostringstream os;
  os << "// ppfxt/generated/naive_eta_kernels.hpp: generated by ppfxt-codegen; do not edit.\n"
     << "// The benchmark baselines: eta_<pair>, z1, eta1, eta2 of the full expressions printed\n"
     << "// straight by GiNaC (print_csrc_double, no CSE), fixed only by the t >= Ts branch and\n"
     << "// the funnel test; eta_<pair>_formula, the hot path of generated::eta_<pair> without\n"
     << "// its checks and long double path (what the guarantees cost).\n"
     << "#pragma once\n\n#include <cmath>\n\n#include \"ppfxt/generated/eta_kernels.hpp\"\n\n"
     << "namespace ppfxt::naive {\nusing namespace std;\n\n";
  auto csrc = [](const ex& e) {
    std::ostringstream o;
    e.print(GiNaC::print_csrc_double(o));
    return o.str();
  };
  for (UbfVariant u : all_ubf_variants()) {
    const UbfLayer inf = ubf_layer(u);
    const ex sl_inf = s.e1 + s.einf_l, su_inf = s.einf_u - s.e1;
    for (PfVariant v : all_pf_variants()) {
      const FullEta f = full_eta(u, v, false);
      os << "inline int eta_" << lemmas::ubf_name(u) << "_" << lemmas::pf_name(v)
         << "(const ppfxt_pf_params& pf, const ppfxt_ubf_params& ubf, double t,\n"
         << "    double e1, generated::EtaOut& out) noexcept {\n";
      for (const Parameter& f : kPfParameters) {
        os << "  const double " << f.name << " = pf." << f.name << ";\n";
      }
      for (const Parameter& f : kUbfParameters) {
        os << "  const double " << f.name << " = ubf." << f.name << ";\n  (void)" << f.name
           << ";\n";
      }
      os << "  (void)a_l; (void)b_l; (void)a_u; (void)b_u;\n"
         << "  if (!(t < Ts)) {\n"
         << "    if (!(e1 + einf_l > 0.0) || !(einf_u - e1 > 0.0)) return 1;\n"
         << "    const double sl = " << csrc(sl_inf) << ", su = " << csrc(su_inf) << ";\n"
         << "    out.z1 = " << csrc(inf.z1) << ";\n"
         << "    out.eta1 = " << csrc(inf.eta1) << ";\n"
         << "    out.eta2 = 0.0;\n    return 0;\n  }\n"
         << "  const double Kl = " << csrc(f.Kl) << ";\n"
         << "  const double Ku = " << csrc(f.Ku) << ";\n"
         << "  if (!(e1 - Kl > 0.0) || !(Ku - e1 > 0.0)) return 1;\n"
         << "  out.z1 = " << csrc(f.z1) << ";\n"
         << "  out.eta1 = " << csrc(f.eta1) << ";\n"
         << "  out.eta2 = " << csrc(f.eta2) << ";\n"
         << "  return 0;\n}\n\n";
    }
  }
  os << formula_kernels() << "}  // namespace ppfxt::naive\n";
  return os.str();
}

}  // namespace ppfxt::symbolic
