// clang-format off
// Scenario files (scenarios/*.toml, read with toml++): the plant, the reference (42), the
// funnel (21)-(28), the laws (29)-(37) and the comparison laws, the integrator, the runs and the
// figures of one of the paper's simulations (Section IV). Layout:
//   [scenario]    name, description
//   [plant]       J_alpha, L_a, L_w, m_body, m_counterweight, g, d_amp, d_freq, saturate, K_f,
//                 V_max
//   [initial]     x1, x2
//   [reference]   amplitude, omega, phase
//   [simulation]  integrator ("rk4" | "dopri5"), step, horizon, output_every, abs_tol, rel_tol,
//                 max_halvings
//   [funnel]      pf ("exp" | "sech" | "csch" | "coth"), Ts, delta_l, delta_u, einf_l, einf_u,
//                 a_l, b_l, a_u, b_u
//                 (the TOML keys of lemmas::kPfParameters, lemmas/parameter_list.hpp)
//   [law]         ubf ("ubf29" | "ubf30" | "ppc") or model (a model file), c1, c2, m, n (the keys of
//                 lemmas::kUbfParameters; m, n exact ratios "a/b"), p, q (exact ratios "a/b"),
//                 k11, k12, k21, k22, delta1, epsilon1, delta2, epsilon2, lambda1, lambda2,
//                 lambda3, omega_hat_0, k1f, k2f, mu_f, zeta1_0, zeta2_0,
//                 z2_reading ("z1" | "w1")
//   [cfb]         k1, k2, omega_c, zeta_c
//                 (command-filtered backstepping, numeric/control/cfb_controller.hpp)
//   [[run]]       name, label, controller ("proposed" | "proposed_no_pf" | "cfb"), and optional
//                 [run.funnel], [run.law], [run.cfb] tables overriding any key of the sections.
//   [[figure]]    name, kind ("u1" | "e1_funnel" | "adaptive"), title, runs = [names],
//                 optional t_max
//   [montecarlo]  optional: the ranges of a robustness campaign
//                 (numeric/control/montecarlo_spec.hpp)
// Every key of [plant] ... [cfb] is required (the paper leaves most of them open; the file says
// why each value was chosen), but for the choice of law below.
// law.model = "PATH" (a model file, symbolic/model.hpp; PATH relative to the scenario file's
// folder) replaces the built-in pair (funnel.pf, law.ubf) by the model's funnel and barrier, in
// [law] for every run or in [run.law] for one; ubf in the same table, or pf in [funnel] (with
// [law] model) or in [run.funnel] (with a model for that run), is a conflict. [run.law] ubf
// returns a run to the built-in pair (with funnel.pf then from [run.funnel]). The model's
// parameters: the one named by initial_error is the run's e1(0); one named as a key of [funnel]
// (Ts, delta_l, ..., b_u) or of the barrier in [law] (c1, c2, m, n) takes the run's value of that
// key (so per-run overrides apply); every other one takes its model [values] value, which must
// then be a single value, not a range. The model's axioms are checked at those values when the
// kernel is compiled (studies/model_scenario.hpp). e1(0) of the PF (21) is x1(0) - x1d(0), never a separate key.
// The plant's m_e is derived from the masses (numeric/control/plant.hpp, derive_effective_mass).
// Errors: std::invalid_argument with "FILE:LINE: section.key: what" for unknown keys, missing
// keys, wrong types and out-of-range values (the range and the paper's equation named).
// clang-format on
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "numeric/control/cfb_controller.hpp"
#include "numeric/control/controller.hpp"
#include "numeric/control/montecarlo_spec.hpp"
#include "numeric/control/plant.hpp"
#include "numeric/control/reference.hpp"
#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric {

enum class LawKind { proposed, proposed_no_pf, cfb };

struct RunSpec {
  std::string name;   ///< file-system safe id (CSV name)
  std::string label;  ///< legend text
  LawKind kind = LawKind::proposed;
  FunnelSpec funnel;               ///< the funnel the run is measured against (and the law uses)
  ProposedLawParams proposed;      ///< complete when kind != cfb
  CfbParams cfb;                   ///< complete when kind == cfb
  lemmas::Ratio m{1, 1}, n{1, 1};  ///< exact m, n of (29) (for the report)
  /// law.model of the run, resolved against the scenario file's folder; empty: (pf, ubf). The
  /// kernel is bound into proposed.model_law and funnel.model by studies/model_scenario.hpp.
  std::string model_file;
  long model_line = 0;  ///< the line of law.model in the scenario file
};

struct FigureSpec {
  std::string name;  ///< PNG file stem
  std::string kind;  ///< "u1", "e1_funnel", "adaptive"
  std::string title;
  std::vector<std::string> runs;  ///< run names, each must exist
  double t_max = 0;               ///< right end of the time axis [s]; 0 = the whole horizon
};

struct Scenario {
  std::string name, description, source;
  PlantParams plant;
  MassData masses;
  double x1_0 = 0, x2_0 = 0;
  Reference reference;
  SimOptions sim;
  std::vector<RunSpec> runs;
  std::vector<FigureSpec> figures;
  std::optional<MonteCarloSpec> montecarlo;  ///< [montecarlo], for `ppfxt montecarlo`
  /// The line of every key read from [plant] ... [cfb] ("law.c1") and from the runs' own tables
  /// ("run.<name>.law.c1"), for messages about them after parsing.
  std::map<std::string, long> key_lines;
};

/// Parses scenario text; `source` names it in error messages.
Scenario parse_scenario(std::string_view text, const std::string& source);
/// Reads and parses a file; throws std::invalid_argument if it cannot be read.
Scenario load_scenario(const std::filesystem::path& path);

/// "1/7", or "1" for an integer ratio.
inline std::string ratio_text(const lemmas::Ratio& r) {
  return r.den == 1 ? std::to_string(r.num) : r.str();
}

/// The law of one run (constructs and validates the controller).
Law make_law(const RunSpec& run);

/// Why the law of `run` cannot start at (x1_0, x2_0) (its initial_state throws std::domain_error:
/// not finite at t = 0, or e1(0) outside the funnel), or none; std::invalid_argument where
/// make_law throws.
std::optional<std::string> law_start_failure(const RunSpec& run, double x1_0, double x2_0);

/// Checks that the law of every run of the proposed law starts at t = 0 (after the model laws are
/// bound, studies/model_scenario.hpp). Where one does not: std::invalid_argument with
/// "FILE:LINE: section.key: = V makes the law ... fail at t = 0 ...", naming each input that, set
/// alone to a value of order one (1 for a positive parameter, 0 for a signed one), lets it start
/// (the first one's line), or the run's [[run]] line when no single input does.
void check_law_start(const Scenario& sc);

}  // namespace ppfxt::numeric
