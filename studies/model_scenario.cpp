#include "studies/model_scenario.hpp"

#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "lemmas/parameter_list.hpp"
#include "numeric/control/model_law.hpp"

#include "numeric/claims/model_trees.hpp"
#include "numeric/engine/claim.hpp"
#include "symbolic/model_codegen.hpp"
#include "symbolic/model_runtime.hpp"

namespace ppfxt::studies {

namespace {

/// A model file read, checked for its structure and compiled once per bind_model_laws.
struct LoadedModel {
  symbolic::Model model;
  std::shared_ptr<const numeric::AxiomModel> axioms;
  std::shared_ptr<const numeric::ModelKernel> kernel;
  std::set<std::vector<double>> checked;  ///< the params[] whose axioms held already
};

/// "AXIOM VERDICT: EVIDENCE" of the first axiom of `ppfxt model check` that neither holds nor is
/// certified at the values p, or "" when every one does.
std::string failed_axiom(const numeric::AxiomModel& axioms, const std::vector<double>& p) {
  numeric::AxiomModel a = axioms;
  for (std::size_t i = 0; i < p.size(); ++i) a.values[i] = Ball(p[i]);
  numeric::RunContext ctx;
  for (const auto& spec : numeric::model_axiom_specs(a)) {
    const numeric::ClaimRecord r = numeric::Registry::run_one(spec, ctx);
    const numeric::Verdict v = r.verdict();
    if (v != numeric::Verdict::holds && v != numeric::Verdict::certified) {
      return fmt::format("{} {}: {}", spec.id, numeric::verdict_name(v), r.result.evidence);
    }
  }
  return "";
}

std::shared_ptr<const numeric::ModelKernel> compile_kernel(const symbolic::Model& m,
                                                           const KernelCache& cache) {
  symbolic::RuntimeOptions ro;
  ro.cache = cache.use;
  const auto lib = symbolic::load_runtime_library(symbolic::generate_model_runtime_source(m), ro);
  auto k = std::make_shared<numeric::ModelKernel>();
  k->name = m.name;
  k->file = m.source;
  k->eta = reinterpret_cast<numeric::ModelKernel::EtaFn>(lib->symbol("ppfxt_runtime_eta"));
  k->funnel = reinterpret_cast<numeric::ModelKernel::FunnelFn>(lib->symbol("ppfxt_runtime_funnel"));
  k->invalid =
      reinterpret_cast<numeric::ModelKernel::InvalidFn>(lib->symbol("ppfxt_runtime_invalid"));
  using CountFn = int (*)();
  const auto count = reinterpret_cast<CountFn>(lib->symbol("ppfxt_runtime_parameters"));
  if (count() != static_cast<int>(m.parameters.size())) {
    throw symbolic::RuntimeCompileError("model kernel: " + lib->path() + " takes " +
                                        std::to_string(count()) + " parameters, the model " +
                                        std::to_string(m.parameters.size()));
  }
  k->library = lib;
  return k;
}

/// The run's params[] by the rule of numeric/control/scenario.hpp; `fail` reports an error.
template <class Fail>
std::vector<double> run_params(const symbolic::Model& m, const numeric::RunSpec& run, Fail fail) {
  std::map<std::string, double> keys;
  constexpr auto pf_fields = lemmas::pf_members<lemmas::PfParams<double>>();
  for (std::size_t i = 0; i < lemmas::kPfParameters.size(); ++i) {
    const auto& q = lemmas::kPfParameters[i];
    if (!q.toml_key.empty()) keys[std::string(q.toml_key)] = run.funnel.params.*pf_fields[i];
  }
  constexpr auto ubf_fields = lemmas::ubf_members<lemmas::UbfParams<double>>();
  for (std::size_t i = 0; i < lemmas::kUbfParameters.size(); ++i) {
    const auto& q = lemmas::kUbfParameters[i];
    if (!q.toml_key.empty()) keys[std::string(q.toml_key)] = run.proposed.ubf_params.*ubf_fields[i];
  }
  std::vector<double> p(m.parameters.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::string& name = m.parameters[i];
    if (i == m.initial) {
      p[i] = run.funnel.params.e0;
    } else if (const auto it = keys.find(name); it != keys.end()) {
      p[i] = it->second;
    } else if (m.values[i].is_range()) {
      fail(
          fmt::format("parameter {} of the model {} is a range in its [values] and no scenario key "
                      "gives it: give it a single value",
                      name, m.name));
    } else {
      p[i] = m.values[i].lo.to_double();
    }
  }
  return p;
}

void bind_run(numeric::Scenario& sc, numeric::RunSpec& run, LoadedModel& lm) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("{}:{}: run {}: law.model {}: {}", sc.source,
                                            run.model_line, run.name, run.model_file, what));
  };
  const symbolic::Model& m = lm.model;
  auto law = std::make_shared<numeric::ModelLaw>();
  law->kernel = lm.kernel;
  law->parameters = m.parameters;
  law->params = run_params(m, run, fail);
  law->initial = m.initial;
  law->settling = m.settling;
  const double e0 = run.funnel.params.e0;
  const std::vector<double> p = law->with_e0(e0);
  if (const char* bad = lm.kernel->invalid(p.data(), 0.0, e0)) {
    fail(std::string(bad) + " is outside the kernel's domain (finite, Ts > 0)");
  }
  double K0[2], Ks[2];
  if (lm.kernel->funnel(p.data(), 0.0, K0) != 0) fail("K_l(0), K_u(0) have no finite value");
  if (!(K0[0] < e0 && e0 < K0[1])) {
    fail(
        fmt::format("model.initial_inside fails: e1(0) = x1(0) - x1d(0) = {:.17g} is not inside "
                    "the funnel K_l(0) = {:.17g} < e1(0) < K_u(0) = {:.17g}",
                    e0, K0[0], K0[1]));
  }
  // Every axiom of `ppfxt model check`, at this run's values (once per distinct values).
  if (!lm.checked.count(p)) {
    if (const std::string why = failed_axiom(*lm.axioms, p); !why.empty()) fail(why);
    lm.checked.insert(p);
  }
  // The same at another e1(0), for a campaign that draws it.
  law->check_axioms = [axioms = lm.axioms, params = law->params, initial = m.initial](double e) {
    std::vector<double> q = params;
    q[initial] = e;
    if (const std::string why = failed_axiom(*axioms, q); !why.empty()) {
      throw std::invalid_argument(why);
    }
  };
  const double Ts = p[m.settling];
  if (lm.kernel->funnel(p.data(), Ts, Ks) != 0) fail("K_l(Ts), K_u(Ts) have no finite value");
  run.funnel.params.Ts = Ts;
  run.funnel.params.einf_l = -Ks[0];
  run.funnel.params.einf_u = Ks[1];
  run.funnel.model = law;
  run.proposed.model_law = law;
}

}  // namespace

void bind_model_laws(numeric::Scenario& sc, const KernelCache& cache) {
  std::map<std::string, LoadedModel> loaded;
  for (numeric::RunSpec& run : sc.runs) {
    if (run.model_file.empty()) continue;
    auto it = loaded.find(run.model_file);
    if (it == loaded.end()) {
      LoadedModel lm;
      try {
        lm.model = symbolic::read_model_file(run.model_file);
        lm.axioms = std::make_shared<const numeric::AxiomModel>(symbolic::axiom_model(lm.model));
        lm.kernel = compile_kernel(lm.model, cache);
      } catch (const std::exception& e) {
        throw std::invalid_argument(fmt::format("{}:{}: law.model {}: {}", sc.source,
                                                run.model_line, run.model_file, e.what()));
      }
      it = loaded.emplace(run.model_file, std::move(lm)).first;
    }
    bind_run(sc, run, it->second);
  }
}

numeric::Scenario load_scenario_with_models(const std::string& path, const KernelCache& cache) {
  numeric::Scenario sc = numeric::load_scenario(path);
  bind_model_laws(sc, cache);
  return sc;
}

}  // namespace ppfxt::studies
