// The batch entry points of the generated kernels (symbolic/codegen.hpp): the SIMD prelude every
// generated header carries once (vector types, libmvec / SLEEF declarations, the ISA dispatch
// ppfxt_eta_best_isa) and, per UBF x PF pair, the lane functions for 4 (AVX2) and 8 (AVX-512)
// lanes, the loops over whole blocks, the per-point scalar call, _n_isa and _n. Internal to the
// code generator; the generated header's comment (kSimdHead) states the contract.
#pragma once

#include <string>

#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"
#include "symbolic/codegen_style.hpp"

namespace ppfxt::symbolic::codegen_batch {

/// The SIMD layer of a generated header (guarded by PPFXT_ETA_SIMD_DEFINED).
std::string simd_prelude();

/// The batch functions of the pair (u, v) in the flavour `st` (the printed (28) if as_printed).
std::string batch_functions(const codegen_style::Style& st, lemmas::UbfVariant u,
                            lemmas::PfVariant v, bool as_printed);

}  // namespace ppfxt::symbolic::codegen_batch
