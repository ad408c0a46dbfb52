#include "symbolic/codegen.hpp"

#include <array>
#include <cctype>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lemmas/parameter_list.hpp"
#include "symbolic/codegen_batch.hpp"
#include "symbolic/codegen_style.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/printer.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;

namespace {

using codegen_batch::batch_functions;
using codegen_batch::simd_prelude;
using codegen_style::pf_fields;
using codegen_style::pf_suffix;
using codegen_style::style;
using codegen_style::Style;
using codegen_style::symbol_text;
using codegen_style::ubf_fields;
using codegen_style::ubf_outputs;
using lemmas::kPfParameters;
using lemmas::kUbfParameters;
using lemmas::Parameter;

// "first invalid field" and "inside the box" functions of one PF or UBF.
std::string check_functions(const Style& st, const std::string& name, const std::string& kind,
                            const std::vector<Parameter>& fields) {
  const bool c = st.c();
  const std::string arg = kind == "pf"
                              ? (c ? "const ppfxt_pf_params *pf" : "const ppfxt_pf_params& pf")
                              : (c ? "const ppfxt_ubf_params *ubf" : "const ppfxt_ubf_params& ubf");
  const std::string acc = kind == "pf" ? st.pf : st.ubf;
  const std::string pre = st.pre();
  const std::string fn = c ? "ppfxt_" + kind + "_" + name : kind + "_" + name;
  const std::string nx = st.nx();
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
  if (!st.wide) p.set_function_text("expm1", kScalarExpm1);
  const bool c = st.c();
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

// UBF layer composed with a PF function: the kernel of one pair (hot path, slow path, checks).
std::string eta_function(const Style& st, UbfVariant u, PfVariant v, bool as_printed) {
  const bool c = st.c();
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
  const std::string nx = st.nx();
  const std::string pre = st.pre();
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

  // Slow path: the same expressions in long double; with keep, only K and dK/dt (the UBF
  // layer's double values are inside their box).
  {
    CsePrinter p(symbol_text(wst), wst.math, wst.real, wst.suffix);
    ubf_outputs(p, u);
    const std::string ld = "long double";
    os << "/* " << kpre << name << " in long double (used when the double evaluation leaves its "
       << "box). keep: z1, eta1 (and K) are the double ones, and so are cld, cud, the "
          "coefficients\n * of dK_l/dt and dK_u/dt in eta2 (dz1/dK_l, dz1/dK_u): only dK/dt is "
          "recomputed. */\n"
       << st.pre() << "int " << kpre << name << "_slow(" << pfa << ", " << ubfa
       << ", double t,\n    double e1, int keep, double z1d, double eta1d, double cld, "
       << "double cud, " << outa << ")" << nx << " {\n"
       << "  " << ld << " Kl, dKl, Ku, dKu, z1 = z1d, eta1 = eta1d, eta2, gl, gu;\n"
       << "  " << ppre << pfn << "_wide(pf, t, " << amp << "Kl, " << amp << "dKl, " << amp << "Ku, "
       << amp << "dKu);\n"
       << "  const " << ld << " sl = (long double)e1 - Kl;\n"
       << "  const " << ld << " su = Ku - (long double)e1;\n"
       << "  if (Kl >= Ku) return PPFXT_FUNNEL_CROSSED;\n"
       << "  if (!(sl > 0.0L) || !(su > 0.0L)) return PPFXT_OUTSIDE_FUNNEL;\n"
       << "  if (keep) {\n"
       << "    eta2 = (long double)cld * dKl + (long double)cud * dKu;\n"
       << "  } else {\n";
    if (u == UbfVariant::ppc) os << "    (void)ubf;\n";
    os << p.str("    ") << "    (void)gl;\n    (void)gu;\n  }\n"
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

  // Hot path; cl, cu are the coefficients of dK_l/dt, dK_u/dt in eta2 (linear in them), for the
  // slow path.
  CsePrinter p(symbol_text(st), st.math, st.real, st.suffix);
  p.set_function_text("expm1", kScalarExpm1);
  ubf_outputs(p, u);
  {
    const DkCoefficients dk = dk_coefficients(ubf_layer(u).eta2);
    p.add_output("cl", dk.l);
    p.add_output("cu", dk.u);
  }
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
  os << "  double Kl, dKl, Ku, dKu, z1, eta1, eta2, gl, gu = 1.0, cl, cu;\n"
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
     << "  if (!box) return " << kpre << name
     << "_slow(pf, ubf, t, e1, 0, 0.0, 0.0, 0.0, 0.0, out);\n"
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
     << "      const int rc = " << kpre << name
     << "_slow(pf, ubf, t, e1, keep, z1, eta1, cl, cu, out);\n";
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
// fields in list order (the order of docs/design.md section 9).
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
    " * (the _slow function; when only dK/dt was tiny, z1, eta1 and the coefficients of dK/dt\n"
    " * in eta2 are kept from double and only K, dK/dt are recomputed). */\n"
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
    "/* expm1(y) of the double kernels: where e^y <= 1/2, exp(y) - 1 loses nothing to\n"
    " * cancellation (within 1 ulp more than exp's error) and glibc's exp is the faster. */\n"
    "static inline double ppfxt_expm1(double y) {\n"
    "  return y <= -0.69314718055994531 ? exp(y) - 1.0 : expm1(y);\n"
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

}  // namespace ppfxt::symbolic
