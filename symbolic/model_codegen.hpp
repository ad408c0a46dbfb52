// The code generator of a model file (symbolic/model.hpp): eta1 = dz1/de1 and eta2 = dz1/dt
// of (31) for the user's funnel K_l, K_u and barrier z1(s_l, s_u), printed by the same
// two-layer derivation and CSE printer as the built-in kernels (symbolic/codegen.hpp):
//   PF layer   K_l, K_u in t and tau = Ts - t (every Ts - t of the model written as tau), their
//              derivatives dK/dt by pf_time_derivative (derivation.hpp: the chain rule through
//              x = c t / tau where K has one such ratio, as the built-in PFs, else
//              dK/dt|_tau - dK/dtau|_t); t >= Ts: K_settled, dK/dt = 0;
//   UBF layer  z1, eta1 = dz1/de1 + dz1/ds_l - dz1/ds_u, eta2 = -dz1/ds_l dK_l/dt + dz1/ds_u
//   dK_u/dt.
// The header declares
//   int ppfxt_eta_model_<name>(const double *params, double t, double e1, ppfxt_eta *out)
// params[] in the model's parameter order, with the codes of ppfxt_eta.h: PPFXT_INVALID_PARAMETER
// when a parameter, t or e1 is not finite, Ts <= 0 or t < 0 (ppfxt_eta_model_<name>_invalid
// names it), or when an expression is undefined there (NaN in long double, e.g. log of a
// negative number); PPFXT_OUTSIDE_FUNNEL unless K_l(t) < e1 < K_u(t) (computed); PPFXT_NOT_
// REPRESENTABLE when K, z1, eta1 or eta2 is beyond +-DBL_MAX in long double; PPFXT_OK with z1,
// eta1, eta2 finite. The double evaluation is returned when K, dK/dt, z1, eta1, eta2 are finite
// and, for t < Ts, |dK/dt| >= PPFXT_TINY; otherwise the same expressions in long double (where
// z1, eta1 are finite, only K and dK/dt, eta2 then from the double coefficients dz1/dK).
// *out is written only with PPFXT_OK. Output is byte-identical run to run.
// Throws std::invalid_argument when an expression cannot be printed (printer.hpp).
#pragma once

#include <string>

#include "symbolic/codegen.hpp"
#include "symbolic/model.hpp"

namespace ppfxt::symbolic {

/// The file name of the header: ppfxt_eta_model_<name>.h (Lang::c) or .hpp (Lang::cpp).
std::string model_header_file(const Model& m, Lang lang);

/// The self-contained header of the model's kernel (C99, or C++ with std:: and noexcept).
std::string generate_model_header(const Model& m, Lang lang);

/// The C99 source the simulation compiles at run time (symbolic/model_runtime.hpp): the C header
/// of the model, its variant ppfxt_eta_model_<name>_bounds that also writes K_l(t), K_u(t), and
/// the runtime ABI, four functions with external linkage and fixed names:
///   int ppfxt_runtime_parameters(void)                       the length of params[]
///   const char *ppfxt_runtime_invalid(params, t, e1)         as ppfxt_eta_model_<name>_invalid
///   int ppfxt_runtime_eta(params, t, e1, double out[5])      the kernel's code; with PPFXT_OK
///                                                            out = z1, eta1, eta2, K_l, K_u
///   int ppfxt_runtime_funnel(params, t, double K[2])         K_l(t), K_u(t); PPFXT_OK,
///                                                            PPFXT_INVALID_PARAMETER or
///                                                            PPFXT_NOT_REPRESENTABLE
/// The values are those of ppfxt_eta_model_<name> (the same printed expressions).
std::string generate_model_runtime_source(const Model& m);

/// The PF and UBF layers the kernel prints: K_l, K_u, dK_l/dt, dK_u/dt in syms().t, syms().tau
/// and the model's parameters; z1, eta1, eta2 in syms().sl, su, dKl, dKu and the parameters.
struct ModelLayers {
  GiNaC::ex Kl, Ku, dKl, dKu, z1, eta1, eta2;
};
ModelLayers model_layers(const Model& m);

}  // namespace ppfxt::symbolic
