#include "studies/drawn_axioms.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "numeric/engine/workers.hpp"

namespace ppfxt::studies {

namespace {

/// The axioms of `law`'s model at e1(0) = e0, drawn by run `index`.
void check_at(const numeric::RunSpec& law, const numeric::ModelLaw& m, const ModelAxioms& axioms,
              double e0, std::uint64_t seed, std::uint64_t index) {
  const auto it = axioms.find(&m);
  if (it == axioms.end()) {
    throw numeric::DrawnRunError(fmt::format(
        "montecarlo run {}: run {}: its model's axioms cannot be checked at the drawn e1(0): "
        "leave montecarlo.x1 out",
        index, law.name));
  }
  if (const std::string why = failed_axiom(*it->second, m.with_e0(e0)); !why.empty()) {
    throw numeric::DrawnRunError(fmt::format(
        "montecarlo run {} (seed {}) draws e1(0) = x1(0) - x1d(0) = {:.17g}, where the model {} of "
        "run {} breaks an axiom: {} (narrow montecarlo.x1 to where the model's funnel holds)",
        index, seed, e0, m.kernel->name, law.name, why));
  }
}

}  // namespace

void check_drawn_axioms(const numeric::Scenario& sc, const ModelAxioms& axioms,
                        const numeric::MonteCarloOptions& o) {
  for (const numeric::RunSpec* law : numeric::campaign_laws(sc)) {
    const numeric::ModelLaw* model = law->funnel.model.get();
    if (!model) continue;
    std::map<double, std::uint64_t> first_run;  // e1(0) -> the first run drawing it
    for (std::uint64_t i = 0; i < o.runs; ++i) {
      if (!o.shard.owns(i)) continue;
      const numeric::MonteCarloDraw d = numeric::draw_run(sc, o.seed, i);
      first_run.emplace(numeric::run_spec_for(sc, *law, d).funnel.params.e0, i);
    }
    first_run.erase(law->funnel.params.e0);  // checked by the binding
    const std::vector<std::pair<double, std::uint64_t>> values(first_run.begin(), first_run.end());
    std::vector<std::optional<numeric::DrawnRunError>> failure(values.size());
    numeric::run_tasks(
        numeric::worker_count(o.threads, values.size()), values.size(), [&](std::uint64_t k) {
          try {
            check_at(*law, *model, axioms, values[k].first, o.seed, values[k].second);
          } catch (const numeric::DrawnRunError& e) {
            failure[k] = e;
          }
        });
    const numeric::DrawnRunError* first = nullptr;  // of the lowest run index
    std::uint64_t first_index = 0;
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (failure[k] && (!first || values[k].second < first_index)) {
        first = &*failure[k];
        first_index = values[k].second;
      }
    }
    if (first) throw *first;
  }
}

void check_drawn_axioms(const numeric::Scenario& sc, const ModelAxioms& axioms, std::uint64_t seed,
                        std::uint64_t index) {
  const numeric::MonteCarloDraw d = numeric::draw_run(sc, seed, index);
  for (const numeric::RunSpec* law : numeric::campaign_laws(sc)) {
    const numeric::ModelLaw* model = law->funnel.model.get();
    const double e0 = numeric::run_spec_for(sc, *law, d).funnel.params.e0;
    if (model && e0 != law->funnel.params.e0) check_at(*law, *model, axioms, e0, seed, index);
  }
}

}  // namespace ppfxt::studies
