#include "symbolic/codegen.hpp"

#include <map>
#include <sstream>
#include <string>

#include "symbolic/derivation.hpp"
#include "symbolic/printer.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;

namespace {

const char* const kPfFields[] = {"e0", "delta_l", "delta_u", "einf_l", "einf_u",
                                 "Ts", "a_l",     "b_l",     "a_u",    "b_u"};
const char* const kUbfFields[] = {"c1", "c2", "m", "n"};

struct Style {
  Lang lang;
  std::string pf, ubf;  // "pf->" or "pf."
  std::string math;     // "" or "std::"
};

Style style(Lang lang) {
  if (lang == Lang::c) return {lang, "pf->", "ubf->", ""};
  return {lang, "pf.", "ubf.", "std::"};
}

std::map<std::string, std::string> symbol_text(const Style& st) {
  std::map<std::string, std::string> m;
  for (const char* f : kPfFields) m[f] = st.pf + f;
  for (const char* f : kUbfFields) m[f] = st.ubf + f;
  for (const char* f : {"t", "tau", "e1", "sl", "su", "Kl", "Ku", "dKl", "dKu"}) m[f] = f;
  return m;
}

std::string pf_suffix(PfVariant v, bool as_printed) {
  return std::string(lemmas::pf_name(v)) + (as_printed ? "_as_printed" : "");
}

// PF layer: K_l, dK_l/dt, K_u, dK_u/dt with CSE across the four.
std::string pf_function(const Style& st, PfVariant v, bool as_printed) {
  CsePrinter p(symbol_text(st), st.math);
  const bool c = st.lang == Lang::c;
  const std::string deref = c ? "*" : "";
  p.add_output(deref + "Kl", pf_stable(v, PfSide::lower, as_printed));
  p.add_output(deref + "dKl", pf_stable_dt(v, PfSide::lower, as_printed));
  p.add_output(deref + "Ku", pf_stable(v, PfSide::upper, as_printed));
  p.add_output(deref + "dKu", pf_stable_dt(v, PfSide::upper, as_printed));
  std::ostringstream os;
  const std::string name = pf_suffix(v, as_printed);
  if (c) {
    os << "static inline void ppfxt_pf_" << name
       << "(const ppfxt_pf_params *pf, double t, double *Kl, double *dKl, double *Ku,\n"
       << "    double *dKu) {\n";
  } else {
    os << "inline void pf_" << name
       << "(const ppfxt_pf_params& pf, double t, double& Kl, double& dKl, double& Ku,\n"
       << "    double& dKu) noexcept {\n";
  }
  os << "  if (!(t < " << st.pf << "Ts)) { /* t >= Ts: K = K_inf exactly, dK/dt = 0 */\n"
     << "    " << deref << "Kl = -" << st.pf << "einf_l;\n"
     << "    " << deref << "dKl = 0.0;\n"
     << "    " << deref << "Ku = " << st.pf << "einf_u;\n"
     << "    " << deref << "dKu = 0.0;\n"
     << "    return;\n  }\n"
     << "  const double tau = " << st.pf << "Ts - t;\n"
     << p.str("  ") << "}\n\n";
  return os.str();
}

// UBF layer composed with a PF function: the kernel of one pair.
std::string eta_function(const Style& st, UbfVariant u, PfVariant v, bool as_printed) {
  const UbfLayer layer = ubf_layer(u);
  CsePrinter p(symbol_text(st), st.math);
  const bool c = st.lang == Lang::c;
  const std::string out = c ? "out->" : "out.";
  std::ostringstream os;
  const std::string name = std::string(lemmas::ubf_name(u)) + "_" + pf_suffix(v, as_printed);
  if (c) {
    os << "static inline int ppfxt_eta_" << name
       << "(const ppfxt_pf_params *pf, const ppfxt_ubf_params *ubf,\n"
       << "    double t, double e1, ppfxt_eta *out) {\n";
  } else {
    os << "inline int eta_" << name
       << "(const ppfxt_pf_params& pf, const ppfxt_ubf_params& ubf, double t,\n"
       << "    double e1, EtaOut& out) noexcept {\n";
  }
  os << "  double Kl, dKl, Ku, dKu;\n";
  if (c) {
    os << "  ppfxt_pf_" << pf_suffix(v, as_printed) << "(pf, t, &Kl, &dKl, &Ku, &dKu);\n";
  } else {
    os << "  pf_" << pf_suffix(v, as_printed) << "(pf, t, Kl, dKl, Ku, dKu);\n";
  }
  os << "  const double sl = e1 - Kl;\n"
     << "  const double su = Ku - e1;\n"
     << "  if (!(sl > 0.0) || !(su > 0.0)) return PPFXT_OUTSIDE_FUNNEL;\n";
  if (u == UbfVariant::ppc) os << "  (void)ubf;\n";
  p.set_outer_factors({"dKl", "dKu"});
  p.add_output(out + "z1", layer.z1);
  p.add_output(out + "eta1", layer.eta1);
  p.add_output(out + "eta2", layer.eta2);
  os << p.str("  ");
  if (!c) {
    os << "  out.Kl = Kl;\n  out.Ku = Ku;\n  out.dKl = dKl;\n  out.dKu = dKu;\n";
  }
  os << "  return 0;\n}\n\n";
  return os.str();
}

const char* const kTypes =
    "#ifndef PPFXT_ETA_TYPES_DEFINED\n"
    "#define PPFXT_ETA_TYPES_DEFINED\n"
    "/* Parameters of the performance functions (21)-(28); a_l, b_l, a_u, b_u are ignored by exp. "
    "*/\n"
    "typedef struct { double e0, delta_l, delta_u, einf_l, einf_u, Ts, a_l, b_l, a_u, b_u; } "
    "ppfxt_pf_params;\n"
    "/* Parameters of the barrier functions (29), (30) (ignored by ppc). */\n"
    "typedef struct { double c1, c2, m, n; } ppfxt_ubf_params;\n"
    "typedef struct { double z1, eta1, eta2; } ppfxt_eta;\n"
    "#define PPFXT_OUTSIDE_FUNNEL 1\n"
    "#endif\n\n";

std::string all_kernels(const Style& st) {
  std::string s;
  for (PfVariant v : all_pf_variants()) s += pf_function(st, v, false);
  s += pf_function(st, PfVariant::coth, true);
  for (UbfVariant u : all_ubf_variants()) {
    for (PfVariant v : all_pf_variants()) s += eta_function(st, u, v, false);
    s += eta_function(st, u, PfVariant::coth, true);
  }
  return s;
}

std::string enum_name(UbfVariant u) {
  return "lemmas::UbfVariant::" + std::string(lemmas::ubf_name(u));
}
std::string enum_name(PfVariant v) {
  return "lemmas::PfVariant::" + std::string(lemmas::pf_name(v));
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
       << " * PF in {exp, sech, csch, coth, coth_as_printed}: returns 0 inside the funnel\n"
       << " * K_l(t) < e1 < K_u(t), PPFXT_OUTSIDE_FUNNEL (1) otherwise (out untouched).\n"
       << " * coth is the corrected (28) (a_u, b_u); coth_as_printed uses a_l, b_l as printed.\n"
       << " * Outputs are finite for every t >= 0 and every e1 inside the funnel. */\n"
       << "#ifndef PPFXT_ETA_H\n#define PPFXT_ETA_H\n\n#include <math.h>\n\n"
       << kTypes << all_kernels(st) << "#endif /* PPFXT_ETA_H */\n";
    return os.str();
  }
  os << "// ppfxt/generated/eta_kernels.hpp: generated by ppfxt-codegen; do not edit.\n"
     << "// eta1 = dz1/de1, eta2 = dz1/dt of (31) for every UBF x PF pair (symbolic/codegen.hpp).\n"
     << "#pragma once\n\n#include <cmath>\n\n"
     << "#include \"lemmas/barrier_function.hpp\"\n#include \"lemmas/performance_function.hpp\"\n\n"
     << "extern \"C++\" {\n"
     << kTypes << "}\n\n"
     << "namespace ppfxt::generated {\n\n"
     << "/// z1 (29)/(30)/ppc, eta1, eta2 (31), and the funnel K_l, K_u with dK/dt.\n"
     << "struct EtaOut {\n  double z1, eta1, eta2, Kl, Ku, dKl, dKu;\n};\n\n"
     << "inline constexpr int kOutsideFunnel = PPFXT_OUTSIDE_FUNNEL;\n\n"
     << all_kernels(st)
     << "using EtaKernel = int (*)(const ppfxt_pf_params&, const ppfxt_ubf_params&, double, "
        "double,\n"
     << "                          EtaOut&) noexcept;\n\n"
     << "/// The kernel of one pair; as_printed selects the printed (28) for coth (else ignored).\n"
     << "inline EtaKernel eta_kernel(lemmas::UbfVariant u, lemmas::PfVariant v,\n"
     << "                            bool as_printed = false) noexcept {\n";
  for (UbfVariant u : all_ubf_variants()) {
    os << "  if (u == " << enum_name(u) << ") {\n";
    for (PfVariant v : all_pf_variants()) {
      const std::string base =
          "eta_" + std::string(lemmas::ubf_name(u)) + "_" + std::string(lemmas::pf_name(v));
      if (v == PfVariant::coth) {
        os << "    if (v == " << enum_name(v) << ") return as_printed ? &" << base
           << "_as_printed : &" << base << ";\n";
      } else {
        os << "    if (v == " << enum_name(v) << ") return &" << base << ";\n";
      }
    }
    os << "  }\n";
  }
  os << "  return nullptr;\n}\n\n"
     << "/// Evaluates one pair: 0 inside the funnel, kOutsideFunnel otherwise (out untouched).\n"
     << "inline int eta(lemmas::UbfVariant u, lemmas::PfVariant v, const ppfxt_pf_params& pf,\n"
     << "               const ppfxt_ubf_params& ubf, double t, double e1, EtaOut& out,\n"
     << "               bool as_printed = false) noexcept {\n"
     << "  const EtaKernel k = eta_kernel(u, v, as_printed);\n"
     << "  return k ? k(pf, ubf, t, e1, out) : kOutsideFunnel;\n}\n\n"
     << "/// K_l, dK_l/dt, K_u, dK_u/dt of one PF variant (t >= Ts: K_inf, 0).\n"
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

std::string generate_naive_header() {
  const auto& s = syms();
  std::ostringstream os;
  os << "// ppfxt/generated/naive_eta_kernels.hpp: generated by ppfxt-codegen; do not edit.\n"
     << "// The benchmark baseline: z1, eta1, eta2 of the full expressions printed straight by\n"
     << "// GiNaC (print_csrc_double, no CSE); fixed only by the t >= Ts branch and the funnel "
        "test.\n"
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
      for (const char* fld : kPfFields) os << "  const double " << fld << " = pf." << fld << ";\n";
      for (const char* fld : kUbfFields) {
        os << "  const double " << fld << " = ubf." << fld << ";\n  (void)" << fld << ";\n";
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
  os << "}  // namespace ppfxt::naive\n";
  return os.str();
}

}  // namespace ppfxt::symbolic
