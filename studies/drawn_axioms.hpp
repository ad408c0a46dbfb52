// The axioms of `ppfxt model check` (numeric/claims/model_axioms.hpp) of a campaign's model laws
// at the e1(0) its runs draw (numeric/control/montecarlo.hpp draw_run): checked here, before the
// campaign or the single run of `simulate --montecarlo-run` is simulated, because the axioms live
// above the control floor. The scenario's own e1(0) was checked when the laws were bound
// (studies/model_scenario.hpp), so only other values are checked, each distinct value once.
// Throws numeric::DrawnRunError (bad input, exit 2) for the lowest run index whose e1(0) breaks
// an axiom, naming the run, the seed, the e1(0), the model and the axiom with its evidence; also
// when a law has a model but no axioms to check it with.
#pragma once

#include <cstdint>

#include "numeric/control/montecarlo.hpp"
#include "numeric/control/scenario.hpp"
#include "studies/model_scenario.hpp"

namespace ppfxt::studies {

/// Every owned run of the campaign (`o.runs`, `o.shard`, `o.seed`; in parallel on `o.threads`).
void check_drawn_axioms(const numeric::Scenario& sc, const ModelAxioms& axioms,
                        const numeric::MonteCarloOptions& o);

/// Run `index` of the campaign of `seed` alone.
void check_drawn_axioms(const numeric::Scenario& sc, const ModelAxioms& axioms, std::uint64_t seed,
                        std::uint64_t index);

}  // namespace ppfxt::studies
