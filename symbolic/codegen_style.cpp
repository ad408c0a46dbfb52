#include "symbolic/codegen_style.hpp"

#include "symbolic/derivation.hpp"

namespace ppfxt::symbolic::codegen_style {

using lemmas::kPfParameters;
using lemmas::kUbfParameters;
using lemmas::Parameter;
using lemmas::PfVariant;
using lemmas::UbfVariant;

Style style(Lang lang, bool wide) {
  const bool cpp = lang == Lang::cpp;
  return Style{lang,
               wide,
               cpp ? "pf." : "pf->",
               cpp ? "ubf." : "ubf->",
               cpp ? "std::" : "",
               wide && !cpp ? "l" : "",
               wide ? "long double" : "double"};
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

}  // namespace ppfxt::symbolic::codegen_style
