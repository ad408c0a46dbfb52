#include "symbolic/model_codegen.hpp"

#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "symbolic/codegen_style.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/printer.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;

namespace {

using codegen_style::style;
using codegen_style::Style;

// The local variable that holds a parameter in the PF layer ("p_") and in the UBF layer
// ("u_"): the prefixes order the parameters among t, tau, s_l, s_u, dK as the built-in
// kernels' pf->, ubf-> do, so a model of a built-in PF prints the same operations.
std::string local(const std::string& layer, const std::string& name) { return layer + name; }

std::map<std::string, std::string> texts(const Model& m, const Style& f, const std::string& layer) {
  std::map<std::string, std::string> t;
  auto lift = [&](const std::string& x) { return f.wide ? "((long double)" + x + ")" : x; };
  for (const std::string& p : m.parameters) t[p] = lift(local(layer, p));
  t["t"] = lift("t");
  t["e1"] = lift("e1");
  for (const char* s : {"tau", "sl", "su", "Kl", "Ku", "dKl", "dKu"}) t[s] = s;
  return t;
}

// `const double p_x = params[i];` for every parameter the expressions read.
std::string declare(const Model& m, const std::string& layer, const std::vector<ex>& used,
                    const std::string& indent) {
  std::string s;
  for (std::size_t i = 0; i < m.parameters.size(); ++i) {
    bool reads = false;
    for (const ex& e : used) reads = reads || e.has(m.param_syms[i]);
    if (!reads) continue;
    s += indent + "const double " + local(layer, m.parameters[i]) + " = params[" +
         std::to_string(i) + "];\n";
  }
  return s;
}

std::string pf_function(const Model& m, const ModelLayers& L, const Style& f) {
  const std::string r = f.real, n = m.name + (f.wide ? "_wide" : "");
  const std::string deref = f.c() ? "*" : "";
  const std::string ptr = f.c() ? " *" : "& ";
  const ex settled_l = m.lower_settled, settled_u = m.upper_settled;
  std::ostringstream os;
  os << f.pre() << "void ppfxt_pf_model_" << n << "(const double *params, double t, " << r << ptr
     << "Kl,\n    " << r << ptr << "dKl, " << r << ptr << "Ku, " << r << ptr << "dKu)" << f.nx()
     << " {\n"
     << declare(m, "p_", {L.Kl, L.Ku, settled_l, settled_u, m.Ts()}, "  ");
  {
    CsePrinter p(texts(m, f, "p_"), f.math, r, f.suffix);
    if (!f.wide) p.set_function_text("expm1", kScalarExpm1);
    p.add_output(deref + "Kl", settled_l);
    p.add_output(deref + "Ku", settled_u);
    os << "  if (!(t < p_" << m.parameters[m.settling]
       << ")) { /* t >= Ts: K = K_settled, dK/dt = 0 */\n"
       << p.str("    ") << "    " << deref << "dKl = 0.0;\n    " << deref << "dKu = 0.0;\n"
       << "    return;\n  }\n";
  }
  if (f.wide) {
    os << "  const long double tau = (long double)p_" << m.parameters[m.settling]
       << " - (long double)t;\n";
  } else {
    os << "  const double tau = p_" << m.parameters[m.settling] << " - t;\n";
  }
  CsePrinter p(texts(m, f, "p_"), f.math, r, f.suffix);
  if (!f.wide) p.set_function_text("expm1", kScalarExpm1);
  p.add_output(deref + "Kl", L.Kl);
  p.add_output(deref + "dKl", L.dKl);
  p.add_output(deref + "Ku", L.Ku);
  p.add_output(deref + "dKu", L.dKu);
  os << p.str("  ") << "}\n\n";
  return os.str();
}

void ubf_outputs(CsePrinter& p, const ModelLayers& L) {
  p.set_outer_factors({"dKl", "dKu"});
  p.add_output("z1", L.z1);
  p.add_output("eta1", L.eta1);
  p.add_output("eta2", L.eta2);
}

// The parameter names, the domain check and the PF layer in double and long double.
std::string prologue(const Model& m, const ModelLayers& L, const Style& f) {
  const std::string k = "ppfxt_eta_model_" + m.name;
  const std::string ts = "params[" + std::to_string(m.settling) + "]";
  std::ostringstream os;

  // Parameter names and the domain check.
  os << "/* The number of parameters of " << k << " and the name of params[i] (0 if i is out of "
     << "range). */\n"
     << "#define PPFXT_MODEL_" << m.name << "_PARAMETERS " << m.parameters.size() << "\n"
     << f.pre() << "const char *" << k << "_parameter(int i)" << f.nx() << " {\n"
     << "  switch (i) {\n";
  for (std::size_t i = 0; i < m.parameters.size(); ++i) {
    os << "    case " << i << ":\n      return \"" << m.parameters[i] << "\";\n";
  }
  os << "    default:\n      return 0;\n  }\n}\n\n"
     << "/* The first input of " << k << " outside its domain (a parameter's name, \"t\" or "
     << "\"e1\"), or 0. */\n"
     << f.pre() << "const char *" << k << "_invalid(const double *params, double t, double e1)"
     << f.nx() << " {\n";
  for (std::size_t i = 0; i < m.parameters.size(); ++i) {
    os << "  if (!ppfxt_finite(params[" << i << "])) return \"" << m.parameters[i] << "\";\n";
  }
  os << "  if (!(" << ts << " > 0.0)) return \"" << m.parameters[m.settling] << "\";\n"
     << "  if (!(t >= 0.0 && ppfxt_finite(t))) return \"t\";\n"
     << "  if (!ppfxt_finite(e1)) return \"e1\";\n"
     << "  return 0;\n}\n\n";

  os << pf_function(m, L, style(f.lang, false)) << pf_function(m, L, style(f.lang, true));
  return os.str();
}

// The slow and hot paths of the kernel. With `bounds` (C only), the variant
// ppfxt_eta_model_<name>_bounds(params, t, e1, out, K) that also writes K[0] = K_l(t),
// K[1] = K_u(t) with PPFXT_OK (the kernel the ppfxt simulation compiles at run time).
std::string kernel_body(const Model& m, const ModelLayers& L, const Style& f, bool bounds) {
  const std::string k = "ppfxt_eta_model_" + m.name + (bounds ? "_bounds" : "");
  const std::string check = "ppfxt_eta_model_" + m.name + "_invalid";
  const std::string pfk = "ppfxt_pf_model_" + m.name;
  const std::string amp = f.c() ? "&" : "";
  const std::string out = "out->";
  const std::string fabs = f.math + "fabs";
  const std::string ts = "params[" + std::to_string(m.settling) + "]";
  const std::string ubf_decl = declare(m, "u_", {L.z1}, "    ");
  const std::string ubf_decl_wide = declare(m, "u_", {L.z1}, "      ");
  const std::string karg = bounds ? ", double *K" : "";
  const std::string kpass = bounds ? ", K" : "";
  std::ostringstream os;

  // Slow path.
  {
    const Style w = style(f.lang, true);
    CsePrinter p(texts(m, w, "u_"), w.math, w.real, w.suffix);
    ubf_outputs(p, L);
    os << "/* " << k << " in long double (used when the double evaluation is not finite or dK/dt "
       << "is tiny). keep: z1, eta1 are the double ones, and so are cld, cud, the coefficients of "
          "\n * dK_l/dt and dK_u/dt in eta2: only dK/dt is recomputed. */\n"
       << f.pre() << "int " << k << "_slow(const double *params, double t, double e1, int keep,\n"
       << "    double z1d, double eta1d, double cld, double cud, ppfxt_eta *out" << karg << ")"
       << f.nx() << " {\n"
       << "  long double Kl, dKl, Ku, dKu, z1 = z1d, eta1 = eta1d, eta2;\n"
       << "  " << pfk << "_wide(params, t, " << amp << "Kl, " << amp << "dKl, " << amp << "Ku, "
       << amp << "dKu);\n"
       << "  /* NaN: an expression is undefined at these parameters. */\n"
       << "  if (ppfxt_model_nan(Kl) || ppfxt_model_nan(Ku) || ppfxt_model_nan(dKl) ||\n"
       << "      ppfxt_model_nan(dKu))\n"
       << "    return PPFXT_INVALID_PARAMETER;\n"
       << "  if (!ppfxt_fits(Kl) || !ppfxt_fits(Ku)) return PPFXT_NOT_REPRESENTABLE;\n"
       << "  {\n"
       << "    const long double sl = (long double)e1 - Kl;\n"
       << "    const long double su = Ku - (long double)e1;\n"
       << "    if (Kl >= Ku) return PPFXT_FUNNEL_CROSSED;\n"
       << "    if (!(sl > 0.0L) || !(su > 0.0L)) return PPFXT_OUTSIDE_FUNNEL;\n"
       << "    if (keep) {\n"
       << "      eta2 = (long double)cld * dKl + (long double)cud * dKu;\n"
       << "    } else {\n"
       << ubf_decl_wide << p.str("      ") << "    }\n"
       << "  }\n"
       << "  if (ppfxt_model_nan(z1) || ppfxt_model_nan(eta1) || ppfxt_model_nan(eta2))\n"
       << "    return PPFXT_INVALID_PARAMETER;\n"
       << "  if (!ppfxt_fits(eta2)) return PPFXT_NOT_REPRESENTABLE;\n"
       << "  if (!keep && (!ppfxt_fits(z1) || !ppfxt_fits(eta1))) return PPFXT_NOT_REPRESENTABLE;\n"
       << "  " << out << "z1 = keep ? z1d : (double)z1;\n"
       << "  " << out << "eta1 = keep ? eta1d : (double)eta1;\n"
       << "  " << out << "eta2 = (double)eta2;\n"
       << (bounds ? "  K[0] = (double)Kl;\n  K[1] = (double)Ku;\n" : "")
       << "  return PPFXT_OK;\n}\n\n";
  }

  // Hot path; cl, cu are the coefficients of dK_l/dt, dK_u/dt in eta2, for the slow path.
  CsePrinter p(texts(m, f, "u_"), f.math, f.real, f.suffix);
  p.set_function_text("expm1", kScalarExpm1);
  ubf_outputs(p, L);
  {
    const DkCoefficients dk = dk_coefficients(L.eta2);
    p.add_output("cl", dk.l);
    p.add_output("cu", dk.u);
  }
  os << "/* z1, eta1 = dz1/de1, eta2 = dz1/dt of the model " << m.name
     << " at (t, e1): PPFXT_OK, PPFXT_OUTSIDE_FUNNEL,\n"
     << " * PPFXT_INVALID_PARAMETER, PPFXT_NOT_REPRESENTABLE or PPFXT_FUNNEL_CROSSED (*out "
        "written\n * only with PPFXT_OK). */\n"
     << f.pre() << "int " << k << "(const double *params, double t, double e1,\n"
     << "    ppfxt_eta *out" << karg << ")" << f.nx() << " {\n"
     << "  double Kl, dKl, Ku, dKu, z1, eta1, eta2, cl, cu;\n"
     << "  if (" << check << "(params, t, e1)) return PPFXT_INVALID_PARAMETER;\n"
     << "  " << pfk << "(params, t, " << amp << "Kl, " << amp << "dKl, " << amp << "Ku, " << amp
     << "dKu);\n"
     << "  if (!(ppfxt_finite(Kl) && ppfxt_finite(Ku) && ppfxt_finite(dKl) && "
        "ppfxt_finite(dKu)))\n"
     << "    return " << k << "_slow(params, t, e1, 0, 0.0, 0.0, 0.0, 0.0, out" << kpass << ");\n"
     << "  {\n"
     << "    const double sl = e1 - Kl;\n"
     << "    const double su = Ku - e1;\n"
     << "    if (Kl >= Ku) return PPFXT_FUNNEL_CROSSED;\n"
     << "    if (!(sl > 0.0) || !(su > 0.0)) return PPFXT_OUTSIDE_FUNNEL;\n"
     << ubf_decl << p.str("    ") << "  }\n"
     << "  {\n"
     << "    const int keep = ppfxt_finite(z1) && ppfxt_finite(eta1);\n"
     << "    const int dk = !(t < " << ts << ") || (" << fabs << "(dKl) >= PPFXT_TINY && " << fabs
     << "(dKu) >= PPFXT_TINY);\n"
     << "    if (!(keep && dk && ppfxt_finite(eta2)))\n"
     << "      return " << k << "_slow(params, t, e1, keep, z1, eta1, cl, cu, out" << kpass
     << ");\n"
     << "  }\n"
     << "  " << out << "z1 = z1;\n  " << out << "eta1 = eta1;\n  " << out << "eta2 = eta2;\n"
     << (bounds ? "  K[0] = Kl;\n  K[1] = Ku;\n" : "") << "  return PPFXT_OK;\n}\n\n";

  if (bounds) return os.str();
  // Batch form (of the kernel a header declares): the scalar kernel at every point (no SIMD
  // path for models).
  const std::string size_t_ = f.size_type();
  os << "/* The batch form of " << k << ": code[i] = " << k << "(params, t[i], e1[i], ...) for\n"
     << " * i < n, z1[i], eta1[i], eta2[i] written only where code[i] == PPFXT_OK; returns the\n"
     << " * number of such points. Each point is the scalar kernel's call (the same bits; models\n"
     << " * have no SIMD path). */\n"
     << f.pre() << size_t_ << " " << k << "_n(const double *params, " << size_t_
     << " n, const double *t,\n    const double *e1, double *z1, double *eta1, double *eta2, "
        "int *code)"
     << f.nx() << " {\n"
     << "  " << size_t_ << " i, ok = 0;\n"
     << "  for (i = 0; i < n; ++i) {\n"
     << "    ppfxt_eta o;\n"
     << "    code[i] = " << k << "(params, t[i], e1[i], &o);\n"
     << "    if (code[i] == PPFXT_OK) {\n"
     << "      z1[i] = o.z1;\n      eta1[i] = o.eta1;\n      eta2[i] = o.eta2;\n      ++ok;\n"
     << "    }\n  }\n  return ok;\n}\n\n";
  return os.str();
}

// Text for the header's comment: the expressions re-printed from their trees and names of the
// grammar (model_grammar.hpp), so never a comment's end, a control character or a byte >= 0x80;
// anything else is a broken invariant of parse_model.
const std::string& comment_text(const std::string& s) {
  for (const char c : s) {
    if (c < 0x20 || c > 0x7e) throw std::logic_error("model header: a non-printable character");
  }
  if (s.find("*/") != std::string::npos || s.find("/*") != std::string::npos) {
    throw std::logic_error("model header: a comment delimiter in '" + s + "'");
  }
  return s;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

ModelLayers model_layers(const Model& m) {
  const Symbols& s = syms();
  const ex Ts = m.Ts();
  // Every Ts - t of the model is tau (> 0 on the branch t < Ts), as in pf_stable.
  const GiNaC::exmap to_tau{{Ts - m.t, s.tau}, {m.t - Ts, -s.tau}};
  auto pf = [&](const ex& k) { return k.subs(to_tau).subs(m.t == s.t); };
  ModelLayers L;
  L.Kl = pf(m.lower);
  L.Ku = pf(m.upper);
  L.dKl = pf_time_derivative(L.Kl, s.t, s.tau, Ts);
  L.dKu = pf_time_derivative(L.Ku, s.t, s.tau, Ts);
  L.z1 = m.barrier.subs(GiNaC::exmap{{m.s_l, s.sl}, {m.s_u, s.su}, {m.e1, s.e1}});
  const ex dsl = L.z1.diff(s.sl), dsu = L.z1.diff(s.su);
  L.eta1 = L.z1.diff(s.e1) + dsl - dsu;
  L.eta2 = -dsl * s.dKl + dsu * s.dKu;
  return L;
}

std::string model_header_file(const Model& m, Lang lang) {
  return "ppfxt_eta_model_" + m.name + (lang == Lang::c ? ".h" : ".hpp");
}

std::string generate_model_header(const Model& m, Lang lang) {
  const Style f = style(lang);
  const ModelLayers L = model_layers(m);
  std::string guard = "PPFXT_ETA_MODEL_" + m.name + (f.c() ? "_H" : "_HPP");
  std::ostringstream os;
  os << "/* " << model_header_file(m, lang) << ": generated by ppfxt codegen --model from "
     << "the model '" << m.name << "'; do not edit.\n"
     << " * int ppfxt_eta_model_" << m.name
     << "(const double *params, double t, double e1, ppfxt_eta *out):\n"
     << " * z1 of the barrier, eta1 = dz1/de1, eta2 = dz1/dt (31) for the funnel\n"
     << " *   K_l(t) = " << comment_text(m.lower_text) << "\n"
     << " *   K_u(t) = " << comment_text(m.upper_text) << "   (0 <= t < Ts)\n"
     << " *   K_l = " << comment_text(m.lower_settled_text)
     << ", K_u = " << comment_text(m.upper_settled_text) << "   (t >= Ts)\n"
     << " *   z1 = " << comment_text(m.barrier_text) << ", s_l = e1 - K_l, s_u = K_u - e1\n"
     << " * params[] = {" << comment_text(join(m.parameters))
     << "}; Ts = " << m.parameters[m.settling] << ".\n"
     << " * ppfxt_eta_model_" << m.name
     << "_n(params, n, t, e1, z1, eta1, eta2, code): the same at\n"
     << " * n points (code[i] per point, outputs written where it is PPFXT_OK).\n"
     << " * Codes (ppfxt_eta.h): PPFXT_INVALID_PARAMETER when a parameter, t or e1 is not finite,\n"
     << " *   Ts <= 0 or t < 0 (ppfxt_eta_model_" << m.name << "_invalid names it), or an\n"
     << " *   expression is undefined there (NaN in long double);\n"
     << " * PPFXT_OUTSIDE_FUNNEL unless K_l(t) < e1 < K_u(t) (computed, within rounding of K);\n"
     << " * PPFXT_FUNNEL_CROSSED when K_l(t) >= K_u(t) (computed): no funnel at t;\n"
     << " * PPFXT_NOT_REPRESENTABLE when K, z1, eta1 or eta2 (long double) is beyond +-DBL_MAX;\n"
     << " * PPFXT_OK with z1, eta1, eta2 finite (never NaN or Inf); *out written only then.\n"
     << " * The double evaluation is returned when every value is finite and, for t < Ts,\n"
     << " * |dK/dt| >= PPFXT_TINY; otherwise the same expressions in long double.\n"
     << " * -ffinite-math-only (in -ffast-math) drops the NaN/Inf checks. */\n"
     << "#ifndef " << guard << "\n#define " << guard << "\n\n"
     << (f.c() ? "#include <math.h>\n#include <stddef.h>\n\n"
               : "#include <cmath>\n#include <cstddef>\n\nextern \"C++\" {\n")
     << eta_types_text() << (f.c() ? "" : "}\n") << "\n"
     << "#ifndef PPFXT_MODEL_HELPERS_DEFINED\n#define PPFXT_MODEL_HELPERS_DEFINED\n"
     << "/* 1 when x is NaN (an expression evaluated outside its domain). */\n"
     << f.pre() << "int ppfxt_model_nan(long double x)" << f.nx() << " { return !(x == x); }\n"
     << "#endif\n\n"
     << prologue(m, L, f) << kernel_body(m, L, f, false) << "#endif /* " << guard << " */\n";
  return os.str();
}

std::string generate_model_runtime_source(const Model& m) {
  const Style f = style(Lang::c);
  const ModelLayers L = model_layers(m);
  const std::string k = "ppfxt_eta_model_" + m.name;
  std::ostringstream os;
  os << "/* Generated by ppfxt from the model '" << m.name << "' for the closed-loop simulation;\n"
     << " * compiled at run time into a shared object (symbolic/model_runtime.hpp). */\n"
     << generate_model_header(m, Lang::c) << "\n"
     << kernel_body(m, L, f, true) << "/* The runtime ABI (numeric/control/model_law.hpp). */\n"
     << "int ppfxt_runtime_parameters(void) { return " << m.parameters.size() << "; }\n\n"
     << "const char *ppfxt_runtime_invalid(const double *params, double t, double e1) {\n"
     << "  return " << k << "_invalid(params, t, e1);\n}\n\n"
     << "/* out[0..4] = z1, eta1, eta2, K_l(t), K_u(t), written only with PPFXT_OK. */\n"
     << "int ppfxt_runtime_eta(const double *params, double t, double e1, double *out) {\n"
     << "  ppfxt_eta o;\n  double K[2];\n"
     << "  const int rc = " << k << "_bounds(params, t, e1, &o, K);\n"
     << "  if (rc != PPFXT_OK) return rc;\n"
     << "  out[0] = o.z1;\n  out[1] = o.eta1;\n  out[2] = o.eta2;\n"
     << "  out[3] = K[0];\n  out[4] = K[1];\n  return PPFXT_OK;\n}\n\n"
     << "/* K[0] = K_l(t), K[1] = K_u(t): PPFXT_OK, PPFXT_INVALID_PARAMETER (a parameter or t "
        "outside\n"
     << " * the domain, or an expression undefined there) or PPFXT_NOT_REPRESENTABLE. */\n"
     << "int ppfxt_runtime_funnel(const double *params, double t, double *K) {\n"
     << "  double Kl, dKl, Ku, dKu;\n"
     << "  if (" << k << "_invalid(params, t, 0.0)) return PPFXT_INVALID_PARAMETER;\n"
     << "  ppfxt_pf_model_" << m.name << "(params, t, &Kl, &dKl, &Ku, &dKu);\n"
     << "  if (!(ppfxt_finite(Kl) && ppfxt_finite(Ku))) {\n"
     << "    long double wl, wdl, wu, wdu;\n"
     << "    ppfxt_pf_model_" << m.name << "_wide(params, t, &wl, &wdl, &wu, &wdu);\n"
     << "    if (ppfxt_model_nan(wl) || ppfxt_model_nan(wu)) return PPFXT_INVALID_PARAMETER;\n"
     << "    if (!ppfxt_fits(wl) || !ppfxt_fits(wu)) return PPFXT_NOT_REPRESENTABLE;\n"
     << "    Kl = (double)wl;\n    Ku = (double)wu;\n  }\n"
     << "  K[0] = Kl;\n  K[1] = Ku;\n  return PPFXT_OK;\n}\n";
  return os.str();
}

}  // namespace ppfxt::symbolic
