// The proof of Theorem 1, steps 2-4, as claims (ids "theorem1.bound39.*", "theorem1.bound40.*",
// "theorem1.residual41"):
//   bound39.p_bracket, .q_bracket, .omega_bracket  (39) bracket by bracket: the part of dV/dt of
//       (38) that each bracket matches (the terms of the gains k11, k21 / k12, k22 / lambda2,
//       lambda3 and d1: dV/dt is affine in them, so a part is dV/dt of lemmas::closed_loop_rates
//       with the other gains 0), plus the bracket, minus the mu3 of the corrected (39)
//       (lemmas::bound39_mu3_young), sampled over the states (w1, w2, zeta1, zeta2, Omega_hat -
//       dbar1 over 12 decades, eta1 > 0, eta2, x1, dx1d/dt, dx1f/dt; eps_f = 0: t > t1; d1 with
//       |d1| <= dbar1) for the Sim I / Sim II gains and for gains sampled over many decades.
//   bound39.total  the located supremum of dV/dt + B1 + B2 + B3 (mu3 that (39) needs) for the
//       scenario gains: seeded samples, then local maximisation from the worst ones, rechecked in
//       mp50; for the printed (39), how the excess grows.
//   (bound40.from_39, (40) from the corrected (39) with Lemma 6:
//   numeric/claims/theorem1_bound40.hpp.) (bound40.along_runs and residual41, the same proof step
//   along the simulated runs: numeric/claims/theorem1_runs.hpp.)
// A "law case" is the gains, exponents, model and disturbance bound one check is evaluated for.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lemmas/control_law.hpp"
#include "lemmas/rational.hpp"
#include "lemmas/settling_params.hpp"
#include "lemmas/theorem1_bound.hpp"
#include "numeric/claims/closed_loop.hpp"
#include "numeric/control/lyapunov_trace.hpp"
#include "numeric/control/plant.hpp"
#include "numeric/engine/claim.hpp"
#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric::theorem1 {

struct LawCase {
  std::string name;
  lemmas::ControlGains<double> gains;
  lemmas::Ratio p{3, 5}, q{5, 3};
  lemmas::ControlModel<double> model;
  double dbar1 = 0;  ///< bound of |d1| [rad/s^2] (the dbar1 of (38), never defined in the paper)
};

/// The law case of a run of the proposed law (dbar1 = the scenario's d_amp).
LawCase law_case(const std::string& name, const ProposedLawParams& law, double dbar1);

/// A point of the error state and the inputs of the closed loop (eps_f = 0).
struct StatePoint {
  std::array<double, lemmas::kLyapunovTerms> x{};  ///< w1, w2, zeta1, zeta2, Omega_hat - dbar1
  double eta1 = 1, eta2 = 0, x1 = 0, x1d_rate = 0, dx1f = 0, d1 = 0;
};

/// The error state (38) at a point: w1, w2, zeta1, zeta2, Omega_hat = (Omega_hat - dbar1) +
/// dbar1 (double and mp50 alike).
template <class T>
lemmas::ErrorState<T> error_state(const LawCase& c, const StatePoint& pt) {
  return {T(pt.x[lemmas::kW1]), T(pt.x[lemmas::kW2]), T(pt.x[lemmas::kZeta1]),
          T(pt.x[lemmas::kZeta2]), T(pt.x[lemmas::kOmega]) + T(c.dbar1)};
}

/// A point and a law case as the JSON of witnesses and worst cases.
nlohmann::json point_json(const StatePoint& pt);
nlohmann::json case_json(const LawCase& c);

/// Which bracket of (39) (all = the whole right side).
enum class Bracket { p_terms, q_terms, omega_terms, all };

/// Factors applied to the corrected coefficients of (39) (all 1: as derived; tests pass a wrong
/// one to see the checks fail).
struct CoefficientScale {
  std::array<double, lemmas::kLyapunovTerms> cp{1, 1, 1, 1, 1}, cq{1, 1, 1, 1, 1};
};

/// dV/dt's part matching bracket b plus the bracket b of (39) in `form`: the excess that mu3
/// must cover (double and mp50 instantiations of the same templates).
double excess(const LawCase& c, Bracket b, lemmas::Bound39Form form, const StatePoint& pt,
              const CoefficientScale& k = {});
ppfxt::mp50 excess_mp50(const LawCase& c, Bracket b, lemmas::Bound39Form form, const StatePoint& pt,
                        const CoefficientScale& k = {});
/// mu3 of the corrected (39) for bracket b (lemmas::bound39_mu3_young).
double mu3_young(const LawCase& c, Bracket b);

/// A state drawn over 12 decades, zeros and Young-tight points (|zeta_i| = |w_i|) included.
StatePoint draw_state(SampleStream& rng, double dbar1);
/// Gains over the ranges the paper allows (> 0; sampled over many decades, with edges).
LawCase draw_law_case(SampleStream& rng);

/// The located supremum of the excess of bracket b for the case: `samples` seeded draws, local
/// maximisation (compass search) from the kLocalStarts worst, the best rechecked in mp50.
struct LocatedSup {
  double value = 0;  ///< mp50 excess at the best point
  double value_double = 0;
  StatePoint at;
  std::uint64_t samples = 0;
};
LocatedSup locate_sup(const LawCase& c, Bracket b, lemmas::Bound39Form form, std::uint64_t seed,
                      std::uint64_t samples);

/// One bracket of (39) for the given cases (the scenarios') and `sampled` gain cases: holds with
/// the located mu3 when the corrected bracket stays below Young's mu3 at every sample; printed
/// judged the same way.
ClaimResult check_bracket(const RunContext& ctx, Bracket b, const std::vector<LawCase>& cases,
                          std::uint64_t sampled_cases, std::uint64_t states_per_case,
                          const CoefficientScale& k = {});

/// The whole of (39) for the scenario cases: the mu3 that (39) needs, printed and corrected.
ClaimResult check_total(const RunContext& ctx, const std::vector<LawCase>& cases,
                        std::uint64_t samples);

/// The law cases of the shipped scenarios sim1, sim2 (their first run of the proposed law).
const std::vector<LawCase>& scenario_cases();

/// mu3 of (39) for a case: the located supremum of dV/dt + B1 + B2 + B3 (corrected) with
/// kMu3Samples draws under `seed`.
double mu3_39(const LawCase& c, std::uint64_t seed);
inline constexpr std::uint64_t kMu3Samples = 20000;

/// mu1, mu2 of (40) from the corrected (39), mu3 as given (numeric::bound40_rates_of).
lemmas::SettlingParams<double> rates_40(const LawCase& c, double mu3, double tau);

/// Local maximisation starts from this many of the worst samples.
inline constexpr int kLocalStarts = 8;

void register_theorem1_proof_claims(Registry& r);

}  // namespace ppfxt::numeric::theorem1
