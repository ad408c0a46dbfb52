// The benchmark's baselines of the generated kernels (bench/eta_bench.cpp, eta_batch_bench.cpp),
// ppfxt/generated/naive_eta_kernels.hpp, namespace ppfxt::naive:
//   - eta_<ubf>_<pf>: z1, eta1, eta2 of the full expressions printed straight by GiNaC
//     (print_csrc_double, no CSE, in GiNaC's run-dependent term order), fixed only by the
//     t >= Ts branch and the funnel test;
//   - eta_<ubf>_<pf>_formula: the CSE hot path of generated::eta_<ubf>_<pf> (symbolic/codegen.hpp)
//     with none of its domain, box, funnel-order or guard checks and no long double path, equal
//     to the kernel bit for bit wherever the kernel takes that path: what the guarantees cost.
#pragma once

#include <string>

namespace ppfxt::symbolic {

/// The text of ppfxt/generated/naive_eta_kernels.hpp.
std::string generate_naive_header();

}  // namespace ppfxt::symbolic
