#include "numeric/claims/theorem1_proof.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "numeric/claims/theorem1_bound40.hpp"
#include "numeric/claims/theorem1_statement.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/shipped_scenarios.hpp"
#include "numeric/engine/campaign.hpp"
#include "numeric/engine/recheck.hpp"

namespace ppfxt::numeric::theorem1 {

using lemmas::Bound39Form;
using ppfxt::mp50;

namespace {

const char* const kTestFile = "tests/numeric/claims/theorem1_proof_test.cpp:";

/// The magnitudes of the sampled states: 12 decades around 1 (the brackets grow like
/// |x|^(1+q) <= 1e6^10 = 1e60, inside double).
constexpr double kStateLo = 1e-6, kStateHi = 1e6;
/// The sampled gains k_ij, lambda_i: six decades (the paper only asks > 0).
constexpr double kGainLo = 1e-3, kGainHi = 1e3;
/// The sampled smoothing constants delta_i, epsilon_i of (36)-(37): five decades.
constexpr double kSmoothLo = 1e-4, kSmoothHi = 1e1;
/// The sampled disturbance bounds dbar1 [rad/s^2]: five decades, and 0.
constexpr double kDbarLo = 1e-3, kDbarHi = 1e2;
/// Compass search of locate_sup: initial relative step, smallest step, evaluation budget.
constexpr double kSearchStep = 0.25, kSearchMinStep = 1e-12;
constexpr int kSearchBudget = 4000;
/// A move of the compass search counts only if it gains more than this times the size of the
/// terms (scale_of): a few hundred ulps, above the rounding of the double evaluation, so the
/// search cannot chase rounding noise.
constexpr double kSearchGainRel = 1e-13;
/// Resolution of the 50-digit recheck of a bracket margin, relative to its scale: the formulas
/// lose a few digits at most, so a margin below 1e-40 of the scale goes up the ladder to 200
/// digits, and below 1e-150 there it is an equality (the Young-tight points, where the exact
/// excess is 0).
constexpr double kMp50ResolutionRel = 1e-40;
/// Near-miss level of the bracket margins, relative to scale_of: scale_of bounds the sum of the
/// magnitudes of the terms, and the double evaluation (some 60 operations, each within half an
/// ulp) is within 1e-13 of it; 1e-11 leaves two digits of head-room above that (the default
/// kNearMissRel would recheck the many states below 1e-2, where the bracket terms are smaller than
/// the rounding of the eta1 cross terms, at 1 ms each).
constexpr double kBracketNearMissRel = 1e-11;
/// A double margin below -1e-6 of its scale is a violation whatever the rounding (which is below
/// 1e-13 of the scale): such printed-form points are counted without a 50-digit recheck each.
constexpr double kClearViolationRel = 1e-6;
/// The printed bracket "has no finite mu3" when the excess along a ray grows by more than this
/// factor per decade of |Om| between 1e5 and 1e6 (a bounded excess grows by 1).
constexpr double kUnboundedGrowthPerDecade = 10;

/// The part of dV/dt of (38) that bracket b matches: dV/dt along lemmas::closed_loop_rates with
/// the gains of the other brackets set to 0 (dV/dt is affine in k11, k12, k21, k22 and in the
/// adaptive terms; the eta1 terms, which cancel, are in every part).
template <class T>
T vdot_part(const LawCase& c, Bracket b, const StatePoint& pt) {
  auto g = lemmas::gains_as<T>(c.gains);
  T dbar(c.dbar1), d1(pt.d1);
  T om = T(pt.x[lemmas::kOmega]) + dbar;
  if (b == Bracket::p_terms || b == Bracket::q_terms) {
    (b == Bracket::p_terms ? g.k12 : g.k11) = T(0);
    (b == Bracket::p_terms ? g.k22 : g.k21) = T(0);
    g.lambda2 = g.lambda3 = T(0);
    d1 = dbar = om = T(0);
  } else if (b == Bracket::omega_terms) {
    g.k11 = g.k12 = g.k21 = g.k22 = T(0);
  }
  const auto pw = lemmas::law_exponents<T>(c.p, c.q);
  const lemmas::ControlModel<T> m{T(c.model.J_alpha), T(c.model.L_a), T(c.model.m_e), T(c.model.g)};
  const auto law = lemmas::law_constants(g, pw, m);
  const lemmas::ErrorState<T> s{T(pt.x[lemmas::kW1]), T(pt.x[lemmas::kW2]), T(pt.x[lemmas::kZeta1]),
                                T(pt.x[lemmas::kZeta2]), om};
  lemmas::ClosedLoopInputs<T> in;
  in.eta1 = T(pt.eta1), in.eta2 = T(pt.eta2), in.x1 = T(pt.x1), in.x1d_rate = T(pt.x1d_rate);
  in.z2 = lemmas::z2_of(lemmas::Z2Reading::z1, T(s.w1 + s.zeta1), s.w1);
  in.eps_f = T(0);  // t > t1
  in.dx1f = T(pt.dx1f), in.d1 = d1;
  return lemmas::lyapunov_rate(s, lemmas::closed_loop_rates(law, m, s, in), dbar, g.lambda1);
}

template <class T>
T bracket_value(const LawCase& c, Bracket b, Bound39Form form, const StatePoint& pt,
                const CoefficientScale& k) {
  const T p = c.p.value<T>(), q = c.q.value<T>();
  auto co = lemmas::bound39_coefficients(lemmas::gains_as<T>(c.gains), p, q, form);
  if (form == Bound39Form::corrected) {
    for (std::size_t j = 0; j < lemmas::kLyapunovTerms; ++j) {
      co.cp[j] *= T(k.cp[j]);
      co.cq[j] *= T(k.cq[j]);
    }
  }
  const auto br = lemmas::bound39_brackets(co, error_state<T>(c, pt), T(c.dbar1), p, q);
  switch (b) {
    case Bracket::p_terms:
      return br.b1;
    case Bracket::q_terms:
      return br.b2;
    case Bracket::omega_terms:
      return br.b3;
    case Bracket::all:
      break;
  }
  return br.b1 + br.b2 + br.b3;
}

template <class T>
T mu3_young_t(const LawCase& c, Bracket b) {
  const auto m = lemmas::bound39_mu3_young(lemmas::gains_as<T>(c.gains), c.p.value<T>(),
                                           c.q.value<T>(), T(c.dbar1));
  switch (b) {
    case Bracket::p_terms:
      return m.b1;
    case Bracket::q_terms:
      return m.b2;
    case Bracket::omega_terms:
      return m.b3;
    case Bracket::all:
      break;
  }
  return m.b1 + m.b2 + m.b3;
}

/// The size of the terms whose difference the excess of bracket b is (the rounding of its double
/// evaluation): the eta1 cross terms and the inputs every part carries, and the bracket's own
/// terms.
double scale_of(const LawCase& c, Bracket b, const StatePoint& pt) {
  const auto& g = c.gains;
  const double p = c.p.value<double>(), q = c.q.value<double>();
  const auto& x = pt.x;
  const double w1 = std::fabs(x[lemmas::kW1]), w2 = std::fabs(x[lemmas::kW2]);
  const double z1 = std::fabs(x[lemmas::kZeta1]), z2 = std::fabs(x[lemmas::kZeta2]);
  const double om = std::fabs(x[lemmas::kOmega]), oh = std::fabs(x[lemmas::kOmega] + c.dbar1);
  const double grav = std::fabs(c.model.g * c.model.m_e * c.model.L_a / c.model.J_alpha);
  double s = mu3_young_t<double>(c, b) + pt.eta1 * (w1 + z1) * (w2 + z2 + std::fabs(pt.x1d_rate)) +
             std::fabs(pt.eta2) * w1 + w2 * (std::fabs(pt.dx1f) + grav);
  const auto sum_pow = [&](double r) {
    return std::pow(w1, r) + std::pow(w2, r) + std::pow(z1, r) + std::pow(z2, r);
  };
  if (b == Bracket::p_terms || b == Bracket::all) s += 2 * (g.k11 + g.k21 + 1) * sum_pow(1 + p);
  if (b == Bracket::q_terms || b == Bracket::all) s += 2 * (g.k12 + g.k22 + 1) * sum_pow(1 + q);
  if (b == Bracket::omega_terms || b == Bracket::all) {
    s += w2 * (std::fabs(pt.d1) + c.dbar1 * w2 + 2 * oh * w2) +
         om * (g.lambda2 * oh + g.lambda3 * std::pow(oh, q)) +
         (g.lambda2 + g.lambda3 + 1) * (std::pow(om, 1 + p) + std::pow(om, 1 + q));
  }
  return s;
}

std::string bracket_name(Bracket b) {
  switch (b) {
    case Bracket::p_terms:
      return "B1 (|x|^(1+p) terms)";
    case Bracket::q_terms:
      return "B2 (|x|^(1+q) terms)";
    case Bracket::omega_terms:
      return "B3 (Omega terms)";
    case Bracket::all:
      break;
  }
  return "B1 + B2 + B3";
}

/// The growth of the excess along the ray Om -> -inf and +inf (other states 0): the factor per
/// decade between |Om| = 1e5 and 1e6, and the excess at both, for the worse direction.
struct Growth {
  double per_decade = 0, at_1e5 = 0, at_1e6 = 0, exponent = 0, coefficient = 0;
  int sign = 1;
  bool unbounded() const { return per_decade > kUnboundedGrowthPerDecade; }
};
Growth omega_growth(const LawCase& c, Bracket b, Bound39Form form) {
  Growth best;
  for (int sign : {-1, 1}) {
    StatePoint a, z;
    a.x[lemmas::kOmega] = sign * 1e5;
    z.x[lemmas::kOmega] = sign * 1e6;
    const double ea = excess(c, b, form, a), ez = excess(c, b, form, z);
    const double f = ea > 0 ? ez / ea : 0;
    if (f > best.per_decade || best.per_decade == 0) {
      best.per_decade = f;
      best.at_1e5 = ea;
      best.at_1e6 = ez;
      best.exponent = f > 0 ? std::log10(f) : 0;
      best.coefficient = ez / std::pow(1e6, 1 + c.q.value<double>());
      best.sign = sign;
    }
  }
  return best;
}

}  // namespace

nlohmann::json point_json(const StatePoint& pt) {
  return {{"w1", pt.x[lemmas::kW1]},
          {"w2", pt.x[lemmas::kW2]},
          {"zeta1", pt.x[lemmas::kZeta1]},
          {"zeta2", pt.x[lemmas::kZeta2]},
          {"Omega_hat_minus_dbar1", pt.x[lemmas::kOmega]},
          {"eta1", pt.eta1},
          {"eta2", pt.eta2},
          {"x1", pt.x1},
          {"x1d_rate", pt.x1d_rate},
          {"x1f_dot", pt.dx1f},
          {"d1", pt.d1}};
}

nlohmann::json case_json(const LawCase& c) {
  const auto& g = c.gains;
  return {{"name", c.name},       {"p", c.p.str()},         {"q", c.q.str()},
          {"k11", g.k11},         {"k12", g.k12},           {"k21", g.k21},
          {"k22", g.k22},         {"delta1", g.delta1},     {"epsilon1", g.epsilon1},
          {"delta2", g.delta2},   {"epsilon2", g.epsilon2}, {"lambda1", g.lambda1},
          {"lambda2", g.lambda2}, {"lambda3", g.lambda3},   {"dbar1", c.dbar1}};
}

LawCase law_case(const std::string& name, const ProposedLawParams& law, double dbar1) {
  LawCase c;
  c.name = name;
  c.gains = law;
  c.p = law.p;
  c.q = law.q;
  c.model = {law.model.J_alpha, law.model.L_a, law.model.m_e, law.model.g};
  c.dbar1 = dbar1;
  return c;
}

double excess(const LawCase& c, Bracket b, Bound39Form form, const StatePoint& pt,
              const CoefficientScale& k) {
  return vdot_part<double>(c, b, pt) + bracket_value<double>(c, b, form, pt, k);
}

mp50 excess_mp50(const LawCase& c, Bracket b, Bound39Form form, const StatePoint& pt,
                 const CoefficientScale& k) {
  return vdot_part<mp50>(c, b, pt) + bracket_value<mp50>(c, b, form, pt, k);
}

double mu3_young(const LawCase& c, Bracket b) { return mu3_young_t<double>(c, b); }

StatePoint draw_state(SampleStream& rng, double dbar1) {
  StatePoint pt;
  // Mostly one common scale r over 12 decades with the coordinates within two decades of it (the
  // brackets then dominate the rounding of the eta1 cross terms); sometimes every coordinate on
  // its own over the 12 decades.
  const double u = rng.uniform01();
  const bool independent = u < 0.15, moderate = u >= 0.15 && u < 0.35;
  const double r = rng.log_uniform(kStateLo, kStateHi);
  for (double& x : pt.x) {
    const double a = rng.chance(0.03) ? 0.0
                     : independent    ? rng.log_uniform(kStateLo, kStateHi)
                     : moderate       ? rng.log_uniform(1e-3, 1e1)
                                : std::clamp(r * rng.log_uniform(1e-2, 1e2), kStateLo, kStateHi);
    x = rng.chance(0.5) ? -a : a;
  }
  // Young's inequality is tight at |zeta_i| = |w_i| (same sign): there the margin is mu3 against
  // terms of size |w_i|^(1+q), which only the mp50 recheck resolves (few, they are slow).
  if (rng.chance(0.05)) pt.x[lemmas::kZeta1] = pt.x[lemmas::kW1];
  if (rng.chance(0.05)) pt.x[lemmas::kZeta2] = pt.x[lemmas::kW2];
  pt.eta1 = rng.log_uniform(1e-3, 1e3);
  pt.eta2 = (rng.chance(0.5) ? -1 : 1) * rng.log_uniform(1e-3, 1e3);
  pt.x1 = rng.uniform(-3.2, 3.2);
  pt.x1d_rate = rng.uniform(-1, 1);
  pt.dx1f = (rng.chance(0.5) ? -1 : 1) * rng.log_uniform(1e-3, 1e3);
  // The excess is affine in d1 with slope w2: the worst d1 is dbar1 sgn(w2).
  pt.d1 = rng.chance(0.5) ? std::copysign(dbar1, pt.x[lemmas::kW2]) : rng.uniform(-dbar1, dbar1);
  return pt;
}

LawCase draw_law_case(SampleStream& rng) {
  static const lemmas::Ratio ps[] = {{3, 5},   {5, 7},   {7, 9},    {9, 11},   {7, 11},
                                     {11, 13}, {51, 53}, {53, 103}, {101, 103}};
  static const lemmas::Ratio qs[] = {{5, 3}, {7, 5},  {9, 7},     {3, 1}, {5, 1},
                                     {7, 3}, {11, 3}, {103, 101}, {9, 1}};
  const auto pick = [&](double lo, double hi) {
    return rng.chance(0.1) ? (rng.chance(0.5) ? lo : hi) : rng.log_uniform(lo, hi);
  };
  LawCase c;
  c.name = "sampled";
  auto& g = c.gains;
  g.k11 = pick(kGainLo, kGainHi), g.k12 = pick(kGainLo, kGainHi);
  g.k21 = pick(kGainLo, kGainHi), g.k22 = pick(kGainLo, kGainHi);
  g.delta1 = pick(kSmoothLo, kSmoothHi), g.epsilon1 = pick(kSmoothLo, kSmoothHi);
  g.delta2 = pick(kSmoothLo, kSmoothHi), g.epsilon2 = pick(kSmoothLo, kSmoothHi);
  g.lambda1 = pick(kGainLo, kGainHi), g.lambda2 = pick(kGainLo, kGainHi);
  g.lambda3 = pick(kGainLo, kGainHi);
  g.k1f = g.k2f = g.mu_f = 1;  // the differentiator does not enter dV/dt for t > t1
  c.p = ps[rng.integer(0, std::size(ps) - 1)];
  c.q = qs[rng.integer(0, std::size(qs) - 1)];
  c.model = {0.91, 0.6604, -0.1806, 9.81};  // cancels in dV/dt (theorem1.vdot.eps_f)
  c.dbar1 = rng.chance(0.1) ? 0.0 : pick(kDbarLo, kDbarHi);
  return c;
}

LocatedSup locate_sup(const LawCase& c, Bracket b, Bound39Form form, std::uint64_t seed,
                      std::uint64_t samples) {
  const std::uint64_t key = stream_key("theorem1.locate_sup/" + c.name);
  std::vector<std::pair<double, StatePoint>> top;
  const auto worst_d1 = [&](StatePoint& pt) { pt.d1 = std::copysign(c.dbar1, pt.x[lemmas::kW2]); };
  for (std::uint64_t i = 0; i < samples; ++i) {
    SampleStream rng(seed, key, i);
    // The inputs eta1, eta2, dx1d/dt, x1f_dot cancel in dV/dt (theorem1.vdot.*): fixed, so that
    // the search is not limited by the rounding of their terms; states near the supremum.
    StatePoint pt;
    for (double& x : pt.x) x = (rng.chance(0.5) ? -1 : 1) * rng.log_uniform(1e-3, 1e1);
    if (rng.chance(0.3)) pt.x[lemmas::kZeta1] = pt.x[lemmas::kW1];
    if (rng.chance(0.3)) pt.x[lemmas::kZeta2] = pt.x[lemmas::kW2];
    if (i == 0) pt.x = {};  // the origin
    worst_d1(pt);
    const double e = excess(c, b, form, pt);
    if (!std::isfinite(e)) continue;
    top.emplace_back(e, pt);
    if (top.size() > 4 * kLocalStarts) {
      std::sort(top.begin(), top.end(),
                [](const auto& a, const auto& z) { return a.first > z.first; });
      top.resize(kLocalStarts);
    }
  }
  std::sort(top.begin(), top.end(), [](const auto& a, const auto& z) { return a.first > z.first; });
  if (top.size() > static_cast<std::size_t>(kLocalStarts)) top.resize(kLocalStarts);
  {  // the origin always starts a search too
    StatePoint o;
    worst_d1(o);
    top.emplace_back(excess(c, b, form, o), o);
  }
  LocatedSup best;
  best.samples = samples;
  best.value_double = -HUGE_VAL;
  for (auto [e, pt] : top) {
    // Compass search on (w1, w2, zeta1, zeta2, Om), steps relative to |x| + 1e-3.
    std::array<double, lemmas::kLyapunovTerms> h{};
    for (std::size_t j = 0; j < h.size(); ++j) h[j] = kSearchStep * (std::fabs(pt.x[j]) + 1e-3);
    int evals = 0;
    bool moved = true;
    while (evals < kSearchBudget && moved) {
      moved = false;
      for (std::size_t j = 0; j < h.size(); ++j) {
        if (h[j] < kSearchMinStep) continue;
        for (double dir : {1.0, -1.0}) {
          StatePoint t = pt;
          t.x[j] += dir * h[j];
          if (!(std::fabs(t.x[j]) <= kStateHi)) continue;
          worst_d1(t);
          const double et = excess(c, b, form, t);
          ++evals;
          if (et > e + kSearchGainRel * scale_of(c, b, t)) {
            e = et;
            pt = t;
            moved = true;
            h[j] *= 2;
            break;
          }
        }
      }
      if (!moved) {
        for (double& hj : h) hj /= 2;
        moved = std::any_of(h.begin(), h.end(), [](double hj) { return hj >= kSearchMinStep; });
      }
    }
    if (e > best.value_double) {
      best.value_double = e;
      best.at = pt;
    }
  }
  best.value = to_double(excess_mp50(c, b, form, best.at));
  return best;
}

ClaimResult check_bracket(const RunContext& ctx, Bracket b, const std::vector<LawCase>& cases,
                          std::uint64_t sampled_cases, std::uint64_t states_per_case,
                          const CoefficientScale& k) {
  /// The printed form's worst sample of one gain set, where it exceeds Young's mu3.
  struct PrintedLow {
    double margin = 0;  ///< Young's mu3 - excess (double), < 0
    std::uint64_t index = 0;
    StatePoint at;
  };
  struct Acc {
    Acc() = default;
    MarginTally printed{Strictness::non_strict, kBracketNearMissRel},
        corrected{Strictness::non_strict, kBracketNearMissRel};
    /// Printed-form points violated far beyond rounding (kClearViolationRel): counted, and the
    /// lowest-index one rechecked after the campaign (no 50-digit recheck of each).
    std::uint64_t clear = 0, clear_index = UINT64_MAX;
    StatePoint clear_point;
    /// q-bracket samples on Young's equality case zeta_i = w_i (both i), where the margins are
    /// 0 (corrected) and |zeta1|^(1+q)/2 (printed) identically (theorem1.bound39.q_equality,
    /// symbolic): not evaluated (no precision decides the sign of the first, the identity does).
    std::uint64_t equalities = 0;
    /// Per gain set (its index), the printed form's lowest double margin below 0.
    std::map<std::uint64_t, PrintedLow> printed_low;
    void note_printed(std::uint64_t gain_set, double margin, std::uint64_t i,
                      const StatePoint& pt) {
      if (!(margin < 0)) return;
      const auto it = printed_low.find(gain_set);
      if (it == printed_low.end() || margin < it->second.margin ||
          (margin == it->second.margin && i < it->second.index)) {
        printed_low[gain_set] = {margin, i, pt};
      }
    }
    void merge(const Acc& o) {
      printed.merge(o.printed);
      corrected.merge(o.corrected);
      equalities += o.equalities;
      clear += o.clear;
      if (o.clear_index < clear_index) {
        clear_index = o.clear_index;
        clear_point = o.clear_point;
      }
      for (const auto& [g, low] : o.printed_low) note_printed(g, low.margin, low.index, low.at);
    }
  };
  const std::uint64_t n_cases = cases.size() + sampled_cases;
  const std::uint64_t n = n_cases * states_per_case;
  const std::uint64_t case_key = stream_key(std::string(ctx.claim) + "/gains");
  const auto case_of = [&](std::uint64_t k) {
    if (k < cases.size()) return cases[k];
    SampleStream rng(ctx.seed, case_key, k);
    return draw_law_case(rng);
  };
  Acc acc = run_campaign(
      ctx, n, [] { return Acc{}; },
      [&](std::uint64_t i, SampleStream& rng, Acc& a) {
        const LawCase c = case_of(i / states_per_case);
        const StatePoint pt = draw_state(rng, c.dbar1);
        const double part = vdot_part<double>(c, b, pt);
        const double mu3 = mu3_young(c, b), sc = scale_of(c, b, pt);
        // Young's equality case (both i): the margins are 0 (corrected) and |zeta1|^(1+q)/2 >= 0
        // (printed) identically (theorem1.bound39.q_equality): not evaluated, counted apart.
        if (b == Bracket::q_terms && pt.x[lemmas::kZeta1] == pt.x[lemmas::kW1] &&
            pt.x[lemmas::kZeta2] == pt.x[lemmas::kW2] && k.cq == CoefficientScale{}.cq) {
          ++a.equalities;
          return;
        }
        for (Bound39Form form : {Bound39Form::printed, Bound39Form::corrected}) {
          const double margin = mu3 - (part + bracket_value<double>(c, b, form, pt, k));
          if (form == Bound39Form::printed) a.note_printed(i / states_per_case, margin, i, pt);
          if (form == Bound39Form::printed && margin < -kClearViolationRel * sc) {
            ++a.clear;
            if (i < a.clear_index) {
              a.clear_index = i;
              a.clear_point = pt;
            }
            continue;
          }
          (form == Bound39Form::printed ? a.printed : a.corrected)
              .add(
                  margin, sc,
                  [&] {
                    return recheck_ladder(
                        [&](auto zero) {
                          using T = decltype(zero);
                          return T(mu3_young_t<T>(c, b) -
                                   (vdot_part<T>(c, b, pt) + bracket_value<T>(c, b, form, pt, k)));
                        },
                        sc, kMp50ResolutionRel);
                  },
                  [&] {
                    return nlohmann::json{{"case", case_json(c)}, {"state", point_json(pt)}};
                  },
                  i);
        }
      });
  ClaimResult r;
  // The samples evaluated: the equality cases are decided by the identity, not evaluated.
  r.samples = acc.corrected.samples();
  r.rechecks = acc.printed.rechecks() + acc.corrected.rechecks();
  // The located supremum for the given (scenario) cases.
  nlohmann::json located = nlohmann::json::array();
  std::string sup_text;
  for (const auto& c : cases) {
    const LocatedSup sc = locate_sup(c, b, Bound39Form::corrected, ctx.seed, states_per_case);
    located.push_back({{"case", c.name},
                       {"mu3_located_corrected", sc.value},
                       {"mu3_young", mu3_young(c, b)},
                       {"at", point_json(sc.at)}});
    sup_text += fmt::format("{}{}: sup {:.6g} (Young {:.6g})", sup_text.empty() ? "" : ", ", c.name,
                            sc.value, mu3_young(c, b));
  }
  r.worst = {{"printed", acc.printed.worst()},
             {"corrected", acc.corrected.worst()},
             {"located_sup", located},
             {"samples_not_evaluated_on_zeta_i_eq_w_i", acc.equalities}};
  std::string what = bracket_name(b);
  if (acc.equalities > 0) {
    what += fmt::format(
        " (and {} samples on zeta_i = w_i not evaluated: there the corrected margin is 0 and the "
        "printed one |zeta1|^(1+q)/2 identically, theorem1.bound39.q_equality)",
        acc.equalities);
  }
  // The clear printed violations: the lowest-index one rechecked in mp50 stands for them.
  std::uint64_t printed_violations = acc.printed.violations();
  nlohmann::json printed_witness = acc.printed.witness();
  if (acc.clear > 0) {
    const LawCase c = case_of(acc.clear_index / states_per_case);
    const mp50 m =
        mu3_young_t<mp50>(c, b) - excess_mp50(c, b, Bound39Form::printed, acc.clear_point);
    ++r.rechecks;
    if (m < 0) {
      printed_violations += acc.clear;
      if (printed_witness.is_null()) {
        printed_witness = {
            {"margin_mp50", to_double(m)},
            {"point", {{"case", case_json(c)}, {"state", point_json(acc.clear_point)}}}};
      }
    } else {
      throw std::logic_error(std::string(ctx.claim) +
                             ": a clear double violation is not one in mp50");
    }
  }
  if (acc.corrected.violations() > 0) {
    r.verdict = Verdict::fails;
    r.witness = acc.corrected.witness();
    r.evidence = fmt::format(
        "{}: the corrected bracket exceeds Young's mu3 at {} of {} samples (the derivation of "
        "lemmas/theorem1_bound.hpp is wrong there)",
        what, acc.corrected.violations(), r.samples);
    return r;
  }
  const std::uint64_t unresolved =
      acc.corrected.unresolved() + (printed_violations == 0 ? acc.printed.unresolved() : 0);
  if (unresolved > 0) {
    r.verdict = Verdict::undecided;
    r.evidence = fmt::format(
        "{}: no counterexample, but {} near misses of {} samples whose sign 200 digits could not "
        "decide",
        what, unresolved, r.samples);
    return r;
  }
  if (printed_violations == 0) {
    r.verdict = Verdict::holds;
    r.tight = located;
    r.evidence = fmt::format(
        "{} as printed and corrected bounds its part of dV/dt (t > t1) at {} samples ({} gain "
        "sets: Sim I, Sim II and {} over [{:g}, {:g}]), mu3 = Young's constant covers it; located "
        "mu3 {}",
        what, r.samples, n_cases, sampled_cases, kGainLo, kGainHi, sup_text);
    return r;
  }
  // The printed bracket exceeds Young's mu3 where the corrected one does not: a misprint if for
  // some gain set the excess grows without bound (no finite mu3), else it holds with the larger
  // mu3 its gain sets need.
  std::vector<std::pair<LawCase, Growth>> growth;
  for (std::uint64_t j = 0; j < n_cases; ++j) {
    LawCase c = case_of(j);
    const Growth g = omega_growth(c, b, Bound39Form::printed);
    growth.emplace_back(std::move(c), g);
  }
  const auto unbounded_it = std::find_if(growth.begin(), growth.end(),
                                         [](const auto& cg) { return cg.second.unbounded(); });
  if (unbounded_it == growth.end()) {
    // Bounded for every gain set: the mu3 each violating one needs, located (compass search on
    // the printed excess) and at its worst sample, in mp50.
    nlohmann::json needed = nlohmann::json::array();
    std::string needed_text;
    double fastest = 0;
    for (const auto& cg : growth) fastest = std::max(fastest, cg.second.per_decade);
    for (const auto& [j, low] : acc.printed_low) {
      const LawCase& c = growth[j].first;
      const LocatedSup sup = locate_sup(c, b, Bound39Form::printed, ctx.seed, states_per_case);
      const double at_worst = to_double(excess_mp50(c, b, Bound39Form::printed, low.at));
      const double mu3 = std::max(sup.value, at_worst);
      needed.push_back({{"case", case_json(c)},
                        {"mu3_young", mu3_young(c, b)},
                        {"mu3_needed_printed", mu3},
                        {"located_sup_printed", sup.value},
                        {"at", point_json(sup.value >= at_worst ? sup.at : low.at)}});
      needed_text +=
          fmt::format("{}{}{}: {:.6g} (Young {:.6g})", needed_text.empty() ? "" : ", ", c.name,
                      j < cases.size() ? "" : fmt::format(" #{}", j), mu3, mu3_young(c, b));
    }
    r.verdict = Verdict::holds;
    r.tight = {{"printed_mu3_needed", needed}, {"corrected_located_sup", located}};
    r.evidence = fmt::format(
        "{} as printed exceeds Young's mu3 at {} of {} samples ({} of {} gain sets; the "
        "corrected one at none), and its excess does not grow along Om -> -inf, +inf (at most "
        "x{:.3g} per decade from |Om| = 1e5 to 1e6): it bounds its part of dV/dt with a larger "
        "mu3, located {}; corrected, located mu3 {}",
        what, printed_violations, r.samples, acc.printed_low.size(), n_cases, fastest, needed_text,
        sup_text);
    return r;
  }
  const LawCase& wc = unbounded_it->first;
  const Growth& g = unbounded_it->second;
  const Growth gc = omega_growth(wc, b, Bound39Form::corrected);
  const double q = wc.q.value<double>();
  r.witness = printed_witness;
  r.witness["growth"] = {{"case", case_json(wc)},
                         {"direction", g.sign < 0 ? "Om -> -inf" : "Om -> +inf"},
                         {"excess_at_1e5", g.at_1e5},
                         {"excess_at_1e6", g.at_1e6},
                         {"factor_per_decade", g.per_decade},
                         {"exponent", g.exponent},
                         {"excess_over_Om^(1+q)", g.coefficient},
                         {"q_over_1pq_minus_lambda3", q / (1 + q) - wc.gains.lambda3},
                         {"corrected_excess_at_1e6", gc.at_1e6}};
  const std::size_t n_unbounded = static_cast<std::size_t>(std::count_if(
      growth.begin(), growth.end(), [](const auto& cg) { return cg.second.unbounded(); }));
  const std::string gains =
      wc.name == "sampled"
          ? fmt::format("a sampled gain set (lambda3 = {:.6g}, q = {})", wc.gains.lambda3,
                        wc.q.str())
          : fmt::format("the {} gains ({}, q = {})", wc.name,
                        provenance(theorem1_excerpt(),
                                   {"\\lambda_3", "lambda3", wc.gains.lambda3, std::nullopt}),
                        wc.q.str());
  const std::string growth_text = fmt::format(
      "for {}, along {} with the other states 0, the printed excess is {:.4g} at |Om| = 1e5 and "
      "{:.4g} at 1e6 (x{:.4g} per decade: |Om|^{:.4g}, {:.4g} |Om|^(1+q) against q/(1+q) - "
      "lambda3 = {:.4g}), the corrected excess {:.4g} at 1e6",
      gains, g.sign < 0 ? "Om -> -inf" : "Om -> +inf", g.at_1e5, g.at_1e6, g.per_decade, g.exponent,
      g.coefficient, q / (1 + q) - wc.gains.lambda3, gc.at_1e6);
  r.verdict = Verdict::misprint;
  r.evidence = fmt::format(
      "{} as printed exceeds Young's mu3 at {} of {} samples (the corrected one at none) and its "
      "excess grows by more than x{:g} per decade of |Om| between 1e5 and 1e6 for {} of {} gain "
      "sets: {}; corrected c_Om = lambda3/(2^q (1+q)) holds with located mu3 {}",
      what, printed_violations, r.samples, kUnboundedGrowthPerDecade, n_unbounded, n_cases,
      growth_text, sup_text);
  r.findings.push_back(Finding{
      "(39)",
      fmt::format("the Omega term q/(1+q) (Omega_hat - dbar1)^(1+q) of (39) has no lambda3: for "
                  "{}, lambda3 {} q/(1+q) = {:.4g} and the excess of the printed bracket over its "
                  "part of dV/dt grows like |Om|^{:.4g} between |Om| = 1e5 and 1e6 (x{:.4g} per "
                  "decade, {:.4g} |Om|^(1+q) against q/(1+q) - lambda3 = {:.4g}), so no mu3 "
                  "covers it along that ray as far as it was followed; with c_Om = lambda3/(2^q "
                  "(1+q)) (Young's inequality, lemmas/theorem1_bound.hpp; {:.4g} for these gains) "
                  "the bracket holds at all {} samples of {} gain sets",
                  gains, wc.gains.lambda3 < q / (1 + q) ? "<" : ">=", q / (1 + q), g.exponent,
                  g.per_decade, g.coefficient, q / (1 + q) - wc.gains.lambda3,
                  wc.gains.lambda3 / (std::pow(2.0, q) * (1 + q)), r.samples, n_cases),
      growth_text});
  return r;
}

ClaimResult check_total(const RunContext& ctx, const std::vector<LawCase>& cases,
                        std::uint64_t samples) {
  ClaimResult r;
  nlohmann::json table = nlohmann::json::array();
  bool corrected_ok = true, printed_unbounded = false;
  std::string text;
  for (const auto& c : cases) {
    const LocatedSup sup = locate_sup(c, Bracket::all, Bound39Form::corrected, ctx.seed, samples);
    const double young = mu3_young(c, Bracket::all);
    const Growth g = omega_growth(c, Bracket::all, Bound39Form::printed);
    r.samples += sup.samples;
    ++r.rechecks;
    const bool unbounded = g.unbounded();
    printed_unbounded = printed_unbounded || unbounded;
    corrected_ok = corrected_ok && sup.value <= young;
    table.push_back({{"case", case_json(c)},
                     {"mu3_located", sup.value},
                     {"mu3_located_double", sup.value_double},
                     {"mu3_young", young},
                     {"at", point_json(sup.at)},
                     {"printed_excess_at_Om_1e6", g.at_1e6},
                     {"printed_factor_per_decade", g.per_decade},
                     {"printed_no_finite_mu3", unbounded}});
    text += fmt::format(
        "{}{}: mu3 = {:.6g} (Young {:.6g}){}", text.empty() ? "" : "; ", c.name, sup.value, young,
        unbounded ? fmt::format(", printed excess {:.3g} at |Om| = 1e6 and x{:.3g} per decade "
                                "with {}",
                                g.at_1e6, g.per_decade,
                                provenance(theorem1_excerpt(), {"\\lambda_3", "lambda3",
                                                                c.gains.lambda3, std::nullopt}))
                  : std::string());
  }
  r.worst = {{"cases", table}};
  r.tight = table;
  if (!corrected_ok) {
    r.verdict = Verdict::fails;
    r.witness = table;
    r.evidence = "the located supremum of dV/dt + B1 + B2 + B3 exceeds Young's mu3: " + text;
  } else if (printed_unbounded) {
    r.verdict = Verdict::misprint;
    r.witness = table;
    r.evidence = fmt::format(
                     "(39) as printed: for the scenario gains the Omega excess grows by more than "
                     "x{:g} per decade of |Om| between 1e5 and 1e6 (no mu3 found covers it); "
                     "corrected (c_Om = lambda3/(2^q (1+q))) it holds with the located mu3: ",
                     kUnboundedGrowthPerDecade) +
                 text;
  } else {
    r.verdict = Verdict::holds;
    r.evidence = "(39) holds with the located mu3: " + text;
  }
  return r;
}

const std::vector<LawCase>& scenario_cases() {
  static std::once_flag once;
  static std::vector<LawCase> cases;
  static std::exception_ptr error;
  std::call_once(once, [] {
    try {
      const std::filesystem::path dir = shipped_scenario_dir();
      for (const char* name : {"sim1", "sim2"}) {
        const Scenario sc = load_scenario(dir / (std::string(name) + ".toml"));
        const auto it = std::find_if(sc.runs.begin(), sc.runs.end(),
                                     [](const RunSpec& r) { return r.kind == LawKind::proposed; });
        if (it == sc.runs.end())
          throw std::runtime_error(std::string(name) + " has no proposed run");
        cases.push_back(law_case(name, it->proposed, sc.plant.d_amp));
      }
    } catch (...) {
      error = std::current_exception();
    }
  });
  if (error) std::rethrow_exception(error);
  return cases;
}

double mu3_39(const LawCase& c, std::uint64_t seed) {
  return locate_sup(c, Bracket::all, Bound39Form::corrected, seed, kMu3Samples).value;
}

namespace {
/// Samples of the bracket claims: per gain set, and the number of sampled gain sets.
constexpr std::uint64_t kStatesPerCase = 600, kSampledCases = 20;
/// Samples of theorem1.bound40.from_39.
constexpr std::uint64_t kSamples40 = 50000;
}  // namespace

void register_theorem1_proof_claims(Registry& r) {
  const auto test = [](const char* name) { return std::string(kTestFile) + name; };
  const std::pair<Bracket, const char*> brackets[] = {{Bracket::p_terms, "p_bracket"},
                                                      {Bracket::q_terms, "q_bracket"},
                                                      {Bracket::omega_terms, "omega_bracket"}};
  const char* statements[] = {
      "the first bracket of (39), (k11/(1+p) - 1/2) zeta1^(1+p) + k21/(1+p) zeta2^(1+p) + sum "
      "k_i1 p/(1+p) w_i^(1+p), bounds the k11, k21 terms of dV/dt for t > t1 (up to mu3)",
      "the second bracket of (39), (k12/(1+q) - 1/2) zeta1^(1+q) + k22/(1+q) zeta2^(1+q) + sum "
      "k_i2 q/(1+q) w_i^(1+q), bounds the k12, k22 terms of dV/dt for t > t1 (up to mu3)",
      "the third bracket of (39), lambda2/2 (Omega_hat - dbar1)^(1+p) + q/(1+q) (Omega_hat - "
      "dbar1)^(1+q), bounds the adaptive and disturbance terms of dV/dt (up to mu3)"};
  for (std::size_t i = 0; i < std::size(brackets); ++i) {
    const Bracket b = brackets[i].first;
    r.add({std::string("theorem1.bound39.") + brackets[i].second, "(39)", statements[i],
           test("Theorem1Proof.BracketFailsWithWrongCoefficient"), [b](const RunContext& ctx) {
             return check_bracket(ctx, b, scenario_cases(), kSampledCases, kStatesPerCase);
           }});
  }
  r.add({"theorem1.bound39.total", "(39)",
         "dV/dt <= -B1 - B2 - B3 + mu3 for t > t1 with a finite mu3 > 0 (the Sim I / II gains)",
         test("Theorem1Proof.TotalFindsMu3AndPrintedGrowth"),
         [](const RunContext& ctx) { return check_total(ctx, scenario_cases(), kMu3Samples); }});
  r.add({"theorem1.bound40.from_39", "(40)",
         "with the aid of Lemma 6, (39) gives dV/dt <= -mu1 V^((1+p)/2) - mu2 V^((1+q)/2) + mu3, "
         "mu1, mu2 > 0",
         "tests/numeric/claims/theorem1_bound40_test.cpp:"
         "Theorem1Bound40.From39FailsWithLemma6ConstantForHAbove1",
         [](const RunContext& ctx) { return check_40_from_39(ctx, kSamples40); }});
}

lemmas::SettlingParams<double> rates_40(const LawCase& c, double mu3, double tau) {
  return bound40_rates_of(c.gains, c.p, c.q, mu3, tau);
}

}  // namespace ppfxt::numeric::theorem1
