// The MEX source of `ppfxt codegen --lang mex` (docs/design.md section 9): ppfxt_eta_mex.c, one
// MATLAB / GNU Octave MEX function (C, mex.h API) over the kernels of (31) in ppfxt_eta.h
// (docs/design.md section 9), which it includes and which is written beside it:
//   [z1, eta1, eta2, code, invalid] = ppfxt_eta_mex(UBF, PF, pf, ubf, t, e1)
// evaluates ppfxt_eta_<UBF>_<PF> at every point (t(i), e1(i)) and returns the kernel's codes
// (0 ok, 1 outside the funnel, 2 invalid parameter, 3 not representable, 4 funnel crossed); z1,
// eta1, eta2 are the kernel's outputs where the code is 0 and NaN elsewhere (the kernel writes
// nothing there). The comment at the top of the generated file is its manual. Output is
// byte-identical run to run. With a model file, the same over the model's kernel
// (generate_model_mex_source).
#pragma once

#include <string>
#include <string_view>

#include "symbolic/model.hpp"

namespace ppfxt::symbolic {

/// The name the MEX source gives the C header it includes (write it beside the source).
inline constexpr std::string_view kMexHeaderFile = "ppfxt_eta.h";
/// The file name of the MEX source; MATLAB and Octave name the function after it.
inline constexpr std::string_view kMexSourceFile = "ppfxt_eta_mex.c";

/// ppfxt_eta_mex.c over `c_header`, the text of ppfxt_eta.h (generate_eta_header(Lang::c)).
/// Throws std::logic_error if c_header does not define exactly the kernels of every UBF x PF
/// pair (all_ubf_variants() x all_pf_variants(), coth also as printed) or not the parameter
/// structs of docs/design.md section 9.
std::string generate_mex_source(std::string_view c_header);

/// The file name of a model's MEX source, ppfxt_eta_model_<name>_mex.c: MATLAB and Octave name
/// the function after it.
std::string model_mex_source_file(const Model& m);

/// The MEX source of `ppfxt codegen --lang mex --model M.toml` over the model's C kernel in
/// `c_header` (generate_model_header(m, Lang::c)), which it includes as
/// model_header_file(m, Lang::c) (write it beside the source):
///   [z1, eta1, eta2, code, invalid] = ppfxt_eta_model_<name>_mex(params, t, e1)
/// params: a struct naming every parameter of the model, or a vector of them in its order; the
/// other arguments and outputs as ppfxt_eta_mex. Throws std::logic_error if c_header does not
/// define the model's kernel and its _invalid function.
std::string generate_model_mex_source(const Model& m, std::string_view c_header);

}  // namespace ppfxt::symbolic
