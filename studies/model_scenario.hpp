// Scenario runs whose funnel and barrier come from a model file (law.model,
// numeric/control/scenario.hpp), bound to the model's kernel compiled at run time, for
// `ppfxt simulate` and `ppfxt montecarlo`. Per model file: read it (symbolic/model.hpp), generate
// its runtime C source (symbolic/model_codegen.hpp), compile or reuse it from the cache and load
// it (symbolic/model_runtime.hpp). Per run: its params[] (the rule of scenario.hpp), then
// e1(0) inside the model's funnel at t = 0 (the compiled K_l(0), K_u(0)) and every axiom of
// `ppfxt model check` (numeric/claims/model_axioms.hpp) at the run's values; then
// proposed.model_law and funnel.model are set (with ModelLaw::check_axioms, the same check at
// another e1(0), for a campaign's drawn starts), and funnel.params.Ts, einf_l = -K_l(Ts),
// einf_u = K_u(Ts) (the metrics' Ts and residual band) are the model's.
// Throws std::invalid_argument (exit 2) with "SCENARIO:LINE: law.model: ..." when the model file
// is malformed, a parameter has no single value, an axiom fails or is undecided (its id and
// evidence named), or no C compiler or cache folder is available; without ppfxt::symbolic, for
// every scenario with law.model.
#pragma once

#include <string>

#include "numeric/control/scenario.hpp"

#include "numeric/claims/model_axioms.hpp"
#include "symbolic/model.hpp"

namespace ppfxt::studies {

/// Whether the kernels go through the run-time cache (symbolic/model_runtime.hpp); `use` false
/// is --no-cache: each is compiled into a private folder removed once loaded.
struct KernelCache {
  bool use = true;
};

/// Binds every run of `sc` that has a model_file (see above).
void bind_model_laws(numeric::Scenario& sc, const KernelCache& cache = {});

/// numeric::load_scenario, then bind_model_laws.
numeric::Scenario load_scenario_with_models(const std::string& path, const KernelCache& cache = {});

}  // namespace ppfxt::studies
