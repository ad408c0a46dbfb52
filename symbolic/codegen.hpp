// The code generator of (31): eta1 = dz1/de1 and eta2 = dz1/dt for every UBF x PF pair, as
//   - the C++ header numeric/ includes (ppfxt/generated/eta_kernels.hpp, namespace
//     ppfxt::generated: EtaOut, eta_<ubf>_<pf>, eta_<ubf>_coth_as_printed, eta(), eta_kernel(),
//     eta_invalid_parameter(), the codes kOk .. kNotRepresentable),
//   - the self-contained C99/C++ header ppfxt_eta.h of docs/design.md section 9,
//   - the benchmark's baselines (symbolic/codegen_baselines.hpp).
// Every kernel: checks its domain first (PPFXT_INVALID_PARAMETER, and <kernel>_invalid names the
// input); t >= Ts takes the branch K = K_inf, dK/dt = 0 exactly; t < Ts uses the overflow-free PF
// form of symbolic/derivation.hpp; outside the funnel K_l < e1 < K_u (exact at t = 0) it returns
// PPFXT_OUTSIDE_FUNNEL; the double evaluation is used inside its box (parameters in
// [2^-16, 2^16], no subnormal or non-finite intermediate among those listed in the header),
// else the same expressions are evaluated in long double (<kernel>_slow; where only dK/dt left
// its box, only K and dK/dt, eta2 then from the double coefficients dz1/dK of its terms), and a
// result beyond +-DBL_MAX is PPFXT_NOT_REPRESENTABLE. The output is written only with
// PPFXT_OK. The header's comment states the domain and the codes. Output is byte-identical run
// to run.
#pragma once

#include <string>

namespace ppfxt::symbolic {

enum class Lang { c, cpp };

/// The types block's expm1 of the double kernels: exp(y) - 1 where e^y <= 1/2 (no
/// cancellation there; glibc's exp is faster than its expm1), else expm1(y).
inline constexpr const char* kScalarExpm1 = "ppfxt_expm1";

/// ppfxt_eta.h (Lang::c) or ppfxt/generated/eta_kernels.hpp (Lang::cpp).
std::string generate_eta_header(Lang lang);

/// The types block every generated header shares (guarded by PPFXT_ETA_TYPES_DEFINED): the
/// parameter structs, ppfxt_eta, the codes PPFXT_OK .. PPFXT_NOT_REPRESENTABLE, the box and
/// PPFXT_TINY, ppfxt_finite, ppfxt_fits; C99 (also valid C++).
std::string eta_types_text();

}  // namespace ppfxt::symbolic
