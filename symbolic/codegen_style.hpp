// The spelling of the generated kernels that codegen.cpp, codegen_batch.cpp and
// codegen_baselines.cpp share (internal to the code generator, symbolic/codegen.hpp): the four
// flavours of the printed code, the C text of every symbol of symbolic/derivation.hpp, the PF
// part of a kernel's name, the parameter fields a PF or UBF reads, and the UBF layer of (29),
// (30), ppc as printer outputs.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lemmas/barrier_function.hpp"
#include "lemmas/parameter_list.hpp"
#include "lemmas/performance_function.hpp"
#include "symbolic/codegen.hpp"
#include "symbolic/printer.hpp"

namespace ppfxt::symbolic::codegen_style {

// The generated code is printed in four flavours: C or C++, and the double hot path or the
// long double slow path ("wide") of the same expressions. The built-in kernels (codegen.cpp,
// codegen_batch.cpp) and the model kernels (model_codegen.cpp) print through the same Style.
struct Style {
  Lang lang;
  bool wide = false;
  std::string pf, ubf;  // "pf->" or "pf."
  std::string math;     // "" or "std::"
  std::string suffix;   // "" or "l" (C long double functions)
  std::string real;     // "double" or "long double"
  std::string fabs() const { return math + "fabs" + suffix; }
  bool c() const { return lang == Lang::c; }
  /// How a generated function is declared: "static inline " or "inline ", and its tail after
  /// the parameter list ("" or " noexcept").
  std::string pre() const { return c() ? "static inline " : "inline "; }
  std::string nx() const { return c() ? "" : " noexcept"; }
  /// The spelling of size_t ("size_t" or "std::size_t").
  std::string size_type() const { return c() ? "size_t" : "std::size_t"; }
};

/// The flavour of `lang`, double (or long double: wide).
Style style(Lang lang, bool wide = false);

/// Every GiNaC symbol name of derivation.hpp mapped to its C text in the flavour `st` ("pf->Ts",
/// "((long double)pf->Ts)", "t", "sl").
std::map<std::string, std::string> symbol_text(const Style& st);

/// "coth" or "coth_as_printed": the PF part of a kernel's name.
std::string pf_suffix(lemmas::PfVariant v, bool as_printed);

/// The fields of ppfxt_pf_params (ppfxt_ubf_params) a PF (UBF) reads, in list order.
std::vector<lemmas::Parameter> pf_fields(lemmas::PfVariant v, bool as_printed);
std::vector<lemmas::Parameter> ubf_fields(lemmas::UbfVariant u);

/// The UBF layer of one pair added to `p`: outputs z1, eta1, eta2 and the guards gl (and gu).
void ubf_outputs(CsePrinter& p, lemmas::UbfVariant u);

}  // namespace ppfxt::symbolic::codegen_style
