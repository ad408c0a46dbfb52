// The setup the generated-kernel tests share (codegen_test.cpp, codegen_domain_test.cpp,
// model_codegen_test.cpp, model_runtime_test.cpp): the PF cases every kernel test runs (each PF
// of (21)-(28) and the printed (28)), the exponents m, n they draw, the map from a point's
// parameters to the GiNaC symbols of symbolic/derivation.hpp, field by field from the lists of
// lemmas/parameter_list.hpp, and the distance of two doubles in ulps.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <map>
#include <string>

#include "lemmas/parameter_list.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "symbolic/derivation.hpp"

namespace ppfxt::symbolic::kernel_test {

/// Distance in units in the last place between two finite doubles of any sign.
inline std::int64_t ulps(double a, double b) {
  auto ordered = [](double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

/// One PF kernel: a variant, and for coth the printed (28) or the corrected one.
struct PfCase {
  lemmas::PfVariant v;
  bool as_printed;
};
inline constexpr PfCase kPfCases[] = {{lemmas::PfVariant::exp, false},
                                      {lemmas::PfVariant::sech, false},
                                      {lemmas::PfVariant::csch, false},
                                      {lemmas::PfVariant::coth, false},
                                      {lemmas::PfVariant::coth, true}};

/// "coth_as_printed": the PF part of the kernel's name.
inline std::string case_name(const PfCase& c) {
  return std::string(lemmas::pf_name(c.v)) + (c.as_printed ? "_as_printed" : "");
}

/// The odd ratios m, n of (29) the tests draw from: 1 and small odd fractions either side of it.
inline constexpr double kExponents[] = {1.0, 1.0 / 3, 1.0 / 5, 1.0 / 7, 3.0 / 5, 5.0 / 3, 7.0 / 3};

/// Every PF and UBF symbol mapped to value(its field of pf, ubf) (value: double -> GiNaC::ex).
template <class Value>
GiNaC::exmap param_map(const ppfxt_pf_params& pf, const ppfxt_ubf_params& ubf, Value&& value) {
  const Symbols& s = syms();
  GiNaC::exmap m;
  constexpr auto pf_sym = lemmas::pf_members<Symbols>();
  constexpr auto pf_val = lemmas::pf_members<ppfxt_pf_params>();
  for (std::size_t i = 0; i < pf_sym.size(); ++i) m[s.*pf_sym[i]] = value(pf.*pf_val[i]);
  constexpr auto ubf_sym = lemmas::ubf_members<Symbols>();
  constexpr auto ubf_val = lemmas::ubf_members<ppfxt_ubf_params>();
  for (std::size_t i = 0; i < ubf_sym.size(); ++i) m[s.*ubf_sym[i]] = value(ubf.*ubf_val[i]);
  return m;
}

/// Every PF and UBF field by its name (the symbol names), as doubles.
inline std::map<std::string, double> double_map(const ppfxt_pf_params& pf,
                                                const ppfxt_ubf_params& ubf) {
  std::map<std::string, double> m;
  constexpr auto pf_val = lemmas::pf_members<ppfxt_pf_params>();
  for (std::size_t i = 0; i < pf_val.size(); ++i)
    m[std::string(lemmas::kPfParameters[i].name)] = pf.*pf_val[i];
  constexpr auto ubf_val = lemmas::ubf_members<ppfxt_ubf_params>();
  for (std::size_t i = 0; i < ubf_val.size(); ++i)
    m[std::string(lemmas::kUbfParameters[i].name)] = ubf.*ubf_val[i];
  return m;
}

}  // namespace ppfxt::symbolic::kernel_test
