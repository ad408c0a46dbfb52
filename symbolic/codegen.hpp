// The code generator of (31): eta1 = dz1/de1 and eta2 = dz1/dt for every UBF x PF pair, as
//   - the C++ header numeric/ includes (ppfxt/generated/eta_kernels.hpp, namespace
//     ppfxt::generated: EtaOut, eta_<ubf>_<pf>, eta_<ubf>_coth_as_printed, eta(), eta_kernel()),
//   - the self-contained C99/C++ header ppfxt_eta.h of DESIGN.md section 5,
//   - the naive header (GiNaC's own C printer, no CSE) the benchmark compares against.
// Kernels: t >= Ts takes the branch K = K_inf, dK/dt = 0 exactly; t < Ts uses the overflow-free
// PF form of symbolic/derivation.hpp; outside the funnel K_l < e1 < K_u they return
// PPFXT_OUTSIDE_FUNNEL and leave the output untouched. Output is byte-identical run to run.
#pragma once

#include <string>

namespace ppfxt::symbolic {

enum class Lang { c, cpp };

/// ppfxt_eta.h (Lang::c) or ppfxt/generated/eta_kernels.hpp (Lang::cpp).
std::string generate_eta_header(Lang lang);

/// ppfxt/generated/naive_eta_kernels.hpp: GiNaC's print_csrc_double of the full expressions.
std::string generate_naive_header();

}  // namespace ppfxt::symbolic
