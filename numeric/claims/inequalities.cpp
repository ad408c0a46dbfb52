// Lemmas 5-8 (Section II.C, (16)-(20)): sampled checks with 50-digit rechecks, and the 50-digit
// analyses of the constants (Lemma 7's tight C(rho), Lemma 8's supremum 0.2575979..., how the
// supremum of (20) is approached). See numeric/claims/inequalities.hpp.
#include "numeric/claims/inequalities.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <boost/math/tools/minima.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <exception>
#include <span>
#include <stdexcept>
#include <string_view>
#include <thread>

#include <fmt/format.h>

#include "lemmas/lemma5.hpp"
#include "lemmas/lemma6.hpp"
#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "numeric/claims/all_claims.hpp"
#include "numeric/engine/sampler.hpp"

namespace ppfxt::numeric {
namespace inequalities {
namespace {

/// A 50-digit margin smaller than this (relative to the sample's scale) is not trusted: the
/// rechecked formulas lose at most ~25 of the 50 digits (Young's relative gap for |D| >= 1e-22,
/// the printed power sums when the entries span 60 decades), so below 1e-25 the point is
/// re-evaluated at 200 digits (recheck_ladder). An exact 0 is accepted at 50 digits: the forms
/// used are exactly 0 in the equality cases of the lemmas (equal magnitudes, h = 1, equal
/// entries, w = 0, v = 0).
constexpr double kMp50ResolutionRel = 1e-25;

/// Whether a margin is a difference of nearby terms (its 50-digit value can lose its sign to
/// rounding: go up the ladder) or a product of positive factors (cancellation-free: its relative
/// accuracy does not depend on its size, however small, so 50 digits decide).
enum class Rounding { cancels, cancellation_free };

/// The ladder of numeric/engine/recheck.hpp for a margin that cancels; 50 digits for one that cannot.
template <class Margin>
mp50 recheck_ladder(const Margin& margin, double scale, Rounding kind, bool& unresolved) {
  if (kind == Rounding::cancellation_free) return margin(mp50{});
  return numeric::recheck_ladder(margin, scale, kMp50ResolutionRel, unresolved);
}

/// Records one side of one sample: the double margin, the ladder recheck and the point.
template <class Margin, class Point>
void record(Side& side, std::uint64_t index, double scale, const Margin& margin, const Point& point,
            Rounding kind) {
  const double m = margin(0.0);
  const bool violated_in_double = side.strictness == Strictness::strict ? !(m > 0) : !(m >= 0);
  if (violated_in_double) ++side.double_violations;
  bool unresolved = false;
  side.tally.add(
      m, scale, [&] { return recheck_ladder(margin, scale, kind, unresolved); }, point, index);
  if (unresolved) ++side.unresolved;
}

Campaign make_campaign(std::initializer_list<std::pair<const char*, Strictness>> sides) {
  Campaign c;
  for (const auto& [name, strict] : sides)
    c.sides.push_back(Side{name, strict, MarginTally(strict), 0, 0});
  return c;
}

/// Upper bound on worker threads: the machine this is sized for has 2 cores.
constexpr unsigned kMaxThreads = 2;
/// Progress is reported every this many samples (by the first worker only).
constexpr std::uint64_t kProgressEvery = 4096;

/// Runs per_sample(stream, index, campaign) on every index < n that the shard owns, split in
/// contiguous blocks over the worker threads; the per-thread campaigns merge exactly.
template <class PerSample>
Campaign run_campaign(const RunContext& ctx, std::string_view id, std::uint64_t n,
                      const Campaign& proto, const PerSample& per_sample) {
  const std::uint64_t owned =
      n > ctx.shard.index ? (n - ctx.shard.index + ctx.shard.count - 1) / ctx.shard.count : 0;
  unsigned threads = ctx.threads ? ctx.threads : std::thread::hardware_concurrency();
  threads = std::clamp(threads, 1u, kMaxThreads);
  if (owned < 2 * kProgressEvery) threads = 1;
  std::vector<Campaign> parts(threads, proto);
  std::atomic<std::uint64_t> done{0};
  std::vector<std::exception_ptr> errors(threads);
  auto work = [&](unsigned t) {
    try {
      const std::uint64_t k0 = owned * t / threads, k1 = owned * (t + 1) / threads;
      for (std::uint64_t k = k0; k < k1; ++k) {
        const std::uint64_t i = ctx.shard.index + k * ctx.shard.count;
        SampleStream rng(ctx.seed, id, i);
        per_sample(rng, i, parts[t]);
        if ((k - k0 + 1) % kProgressEvery == 0) {
          const auto d = done.fetch_add(kProgressEvery) + kProgressEvery;
          if (t == 0) ctx.report(id, d, owned);
        }
      }
    } catch (...) {
      errors[t] = std::current_exception();  // rethrown on the calling thread below
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  Campaign out = proto;
  for (const auto& p : parts) out.merge(p);
  ctx.report(id, owned, owned);
  return out;
}

/// The ClaimResult fields every sampled claim shares: counts, worst per side, witness, verdict
/// fails on a confirmed counterexample (else holds; the caller refines with its analysis).
ClaimResult summarise(const Campaign& c) {
  ClaimResult r;
  r.samples = c.sides.empty() ? 0 : c.sides.front().tally.samples();
  nlohmann::json worst = nlohmann::json::object();
  std::uint64_t alarms = 0;
  for (const auto& s : c.sides) {
    r.rechecks += s.tally.rechecks();
    nlohmann::json w = s.tally.worst();
    w["rechecks"] = s.tally.rechecks();
    w["double_violations"] = s.double_violations;
    w["confirmed_violations"] = s.tally.violations();
    w["unresolved_at_200_digits"] = s.unresolved;
    worst[s.name] = w;
    alarms += s.double_violations - s.tally.violations();
    if (r.witness.is_null() && s.tally.violations() > 0) {
      r.witness = s.tally.witness();
      r.witness["side"] = s.name;
    }
  }
  worst["double_false_alarms"] = alarms;
  if (c.forms.points() > 0) {
    worst["stable_vs_printed_mp50"] = c.forms.json();
    if (!c.forms.ok() && r.witness.is_null()) {
      // The sampled (cancellation-free) form is not the printed formula: nothing sampled speaks
      // for the printed statement.
      r.witness = c.forms.json();
      r.witness["side"] = "stable form vs printed form";
    }
  }
  r.worst = worst;
  r.verdict = r.witness.is_null() ? Verdict::holds : Verdict::fails;
  return r;
}

/// The evidence line of a failed Lemma 7 / 8 claim: which check produced the witness.
std::string failure_text(const ClaimResult& r, const std::string& statement) {
  if (r.witness.value("side", "") == "stable form vs printed form") {
    return fmt::format(
        "{} samples; the cancellation-free form differs from the printed formula at 50 digits "
        "(deviation {:.3g} of the allowance at the witness): the sampled check does not speak "
        "for the printed {}",
        r.samples, r.witness.value("deviation_over_allowance", 0.0), statement);
  }
  return fmt::format("{} samples; {} fails, counterexample confirmed at 50 digits", r.samples,
                     statement);
}

/// Points at which the stable form was compared with the printed one (0 when not checked).
std::uint64_t form_points(const ClaimResult& r) {
  return r.worst.contains("stable_vs_printed_mp50")
             ? r.worst["stable_vs_printed_mp50"]["points"].get<std::uint64_t>()
             : 0;
}

std::string digits(const mp50& x, int n = 30) { return x.str(n, std::ios_base::scientific); }

/// A sign drawn with equal odds.
double random_sign(SampleStream& rng) { return rng.chance(0.5) ? 1.0 : -1.0; }

/// Maximiser of f over [lo, hi] (f: mp50 -> mp50, unimodal near its grid maximum): a grid scan
/// in double of kScanPoints points, then Brent's method at 50 digits on the two grid cells around
/// the best grid point. Returns (argmax, max).
constexpr int kScanPoints = 241;
template <class F>
std::pair<mp50, mp50> maximise(const F& f, double lo, double hi) {
  int best = 0;
  double best_val = -1;
  for (int k = 0; k < kScanPoints; ++k) {
    const double s = lo + (hi - lo) * k / (kScanPoints - 1);
    const double v = static_cast<double>(f(mp50(s)));
    if (v > best_val) best_val = v, best = k;
  }
  if (best == 0 || best == kScanPoints - 1) {
    throw std::domain_error("maximise: the maximum lies on the end of the scanned interval");
  }
  const double step = (hi - lo) / (kScanPoints - 1);
  const mp50 a(lo + step * (best - 1)), b(lo + step * (best + 1));
  const int bits = std::numeric_limits<mp50>::digits / 2;
  std::uintmax_t iters = 1000;
  const auto [x, negf] = boost::math::tools::brent_find_minima([&](const mp50& s) { return -f(s); },
                                                               a, b, bits, iters);
  return {x, -negf};
}

// ---- Lemma 5 -----------------------------------------------------------------------------------
constexpr const char* kYoungId = "lemma5.young";
constexpr double kGammaMin = 1e-6, kGammaMax = 1e3;  ///< exponent range sampled (brief)
constexpr double kPsiMin = 1e-300, kPsiMax = 1e300;  ///< |psi| range: the whole double range
constexpr double kNearEqualMin = 1e-15, kNearEqualMax = 1e-1;  ///< relative offset of near ties

// ---- Lemma 6 -----------------------------------------------------------------------------------
constexpr const char* kPowerSumLowerId = "lemma6.power_sum_lower";
constexpr const char* kPowerSumUpperId = "lemma6.power_sum_upper";
constexpr double kChiBaseMin = 1e-100, kChiBaseMax = 1e100;  ///< common scale of a sample's chi
constexpr double kChiSpread = 1e30;  ///< entries within 1e-30 .. 1e30 of the scale (60 decades)
constexpr double kSmallHMin = 1e-15, kSmallHMax = 1e-1;  ///< the h -> 0 draws

// ---- Lemma 7 -----------------------------------------------------------------------------------
constexpr const char* kLemma7Id = "lemma7.bound";
constexpr double kScaleMin = 1e-30, kScaleMax = 1e30;  ///< delta, delta_v: squares stay normal
constexpr double kRhoSampleMax = 1e12;                 ///< eps/delta in [1e-12, 1e12]
constexpr double kFarRatio = 1e15;                     ///< |w| / scale in [1e-15, 1e15]
/// Lemma 7 tight constant: the printed coefficient 1 is "approached" if sup C is within this of
/// it (the 50-digit sup is good to ~45 digits).
constexpr double kTightTol = 1e-30;

// ---- Lemma 8 -----------------------------------------------------------------------------------
constexpr const char* kLemma8SqrtId = "lemma8.sqrt_bound";
constexpr const char* kLemma8AtanId = "lemma8.atan_bound";
constexpr double kAtanFarMin = 1e6, kAtanFarMax = 1e250;  ///< far-out |v|/delta_v draws
/// Rounding of a 50-digit ratio near 1 (a few units of mp50's epsilon 1e-50).
constexpr double kMp50RatioRounding = 1e-48;

}  // namespace

void Campaign::merge(const Campaign& o) {
  if (o.sides.size() != sides.size()) throw std::invalid_argument("Campaign::merge: side count");
  for (std::size_t k = 0; k < sides.size(); ++k) {
    sides[k].tally.merge(o.sides[k].tally);
    sides[k].double_violations += o.sides[k].double_violations;
    sides[k].unresolved += o.sides[k].unresolved;
  }
  forms.merge(o.forms);
}

// ================================ Lemma 5 (16) ===================================================
Campaign run_lemma5_young(const RunContext& ctx, const YoungOptions& opt) {
  const Campaign proto = make_campaign({{"young", Strictness::non_strict}});
  const std::uint64_t n = ctx.samples_or(kYoungDefaultSamples);
  return run_campaign(
      ctx, kYoungId, n, proto, [&](SampleStream& rng, std::uint64_t i, Campaign& c) {
        const double g1 = rng.log_uniform(kGammaMin, kGammaMax);
        const double g2 = rng.chance(0.1) ? g1 : rng.log_uniform(kGammaMin, kGammaMax);
        const double psi1 =
            rng.chance(0.05) ? 0.0 : random_sign(rng) * rng.log_uniform(kPsiMin, kPsiMax);
        double psi2;
        const double pattern = rng.uniform01();
        if (pattern < 0.1) {  // equal magnitudes: the equality case
          psi2 = random_sign(rng) * psi1;
        } else if (pattern < 0.2) {  // near ties, where the gap is second order in the offset
          psi2 = psi1 * (1 + random_sign(rng) * rng.log_uniform(kNearEqualMin, kNearEqualMax));
        } else if (pattern < 0.45) {
          psi2 = 0;
        } else {
          psi2 = random_sign(rng) * rng.log_uniform(kPsiMin, kPsiMax);
        }
        auto margin = [&](auto tag) {
          using T = decltype(tag);
          const T G1(g1), G2(g2), P1(psi1), P2(psi2);
          if (!opt.swap_weights) return lemmas::lemma5_relative_gap(P1, P2, G1, G2);
          const T G = G1 + G2;
          return lemmas::lemma5_relative_gap_weighted(P1, P2, G1, G2, G2 / G, G1 / G);
        };
        auto point = [&] {
          return nlohmann::json{
              {"index", i}, {"psi1", psi1}, {"psi2", psi2}, {"gamma1", g1}, {"gamma2", g2}};
        };
        // The relative gap cancels in its numerator: ~ w1 w2 D^2 / 2 against terms ~ w2 |D|, with
        // D = g ln|psi2/psi1|, |D| >= 2e-22 for distinct doubles psi and g >= 2e-6, and
        // min(w1, w2) >= 1e-9 for gamma in [1e-6, 1e3]: at most ~31 digits are lost (and ~19
        // more of D's own digits from ln|psi2| - ln|psi1|, which only enter relatively), so 50
        // digits keep >= 19 and decide the sign however small the gap (D = 0: an exact 0).
        record(c.sides[0], i, 1.0, margin, point, Rounding::cancellation_free);
      });
}

ClaimResult check_lemma5_young(const RunContext& ctx, const YoungOptions& opt) {
  ClaimResult r = summarise(run_lemma5_young(ctx, opt));
  const auto& t = r.worst["young"];
  r.evidence = fmt::format(
      "{} samples, gamma in [1e-6, 1e3], |psi| in [1e-300, 1e300] (log space), 10% equal "
      "magnitudes, 10% near ties; smallest relative gap 1 - lhs/rhs = {:.3g}; {} rechecked at 50 "
      "digits",
      r.samples, t.value("relative_margin", 0.0), r.rechecks);
  if (r.verdict == Verdict::fails) r.evidence += "; counterexample confirmed at 50 digits";
  return r;
}

// ================================ Lemma 6 (17) ===================================================
Campaign run_lemma6_power_sum(const RunContext& ctx, bool upper, const PowerSumOptions& opt) {
  if (!(opt.h_max > 0 && opt.h_max <= 4)) {
    throw std::invalid_argument("PowerSumOptions::h_max must lie in (0, 4]");
  }
  const char* id = upper ? kPowerSumUpperId : kPowerSumLowerId;
  const Campaign proto = make_campaign({{upper ? "upper" : "lower", Strictness::non_strict}});
  const std::uint64_t n = ctx.samples_or(kPowerSumDefaultSamples);
  return run_campaign(ctx, id, n, proto, [&](SampleStream& rng, std::uint64_t i, Campaign& c) {
    const int s = static_cast<int>(rng.chance(0.25) ? rng.integer(1, 3)
                                                    : rng.integer(1, kPowerSumMaxEntries));
    double h;
    const double hp = rng.uniform01();
    if (hp < 0.05) {
      h = 1;  // equality case of both sides
    } else if (hp < 0.15) {
      h = rng.log_uniform(kSmallHMin, kSmallHMax);  // h -> 0
    } else {
      h = rng.edge_biased(0, 1);
    }
    h *= opt.h_max;
    std::array<double, kPowerSumMaxEntries> chi{};
    const double base = rng.log_uniform(kChiBaseMin, kChiBaseMax);
    const double pattern = rng.uniform01();
    if (pattern < 0.1) {  // all magnitudes equal: equality case of the right side
      for (int k = 0; k < s; ++k) chi[k] = random_sign(rng) * base;
    } else if (pattern < 0.2) {  // one entry non-zero: equality case of the left side
      chi[rng.integer(0, s - 1)] = random_sign(rng) * base;
    } else {
      for (int k = 0; k < s; ++k) {
        chi[k] = rng.chance(0.15)
                     ? 0.0
                     : random_sign(rng) * base * rng.log_uniform(1 / kChiSpread, kChiSpread);
      }
    }
    auto point = [&] {
      return nlohmann::json{{"index", i},
                            {"s", s},
                            {"h", h},
                            {"chi", std::vector<double>(chi.begin(), chi.begin() + s)}};
    };
    if (upper) {
      auto margin = [&](auto tag) {
        using T = decltype(tag);
        std::array<T, kPowerSumMaxEntries> x;
        for (int k = 0; k < s; ++k) x[k] = T(chi[k]);
        const std::span<const T> sp(x.data(), s);
        // Each form is exact in one equality case: the printed 1 - middle/right at h = 1
        // (s^0 = 1, pow(S, 1) = S summed in the same order as the middle), the normalised one
        // for equal entries (s |chi_k| / S = 1).
        if (h == 1) {
          const T right = lemmas::lemma6_right(sp, T(h));
          return right == 0 ? T(0) : T(1 - lemmas::lemma6_middle(sp, T(h)) / right);  // 0 <= 0
        }
        return lemmas::lemma6_upper_relative_gap(sp, T(h));
      };
      record(c.sides[0], i, 1.0, margin, point, Rounding::cancels);
    } else {
      auto margin = [&](auto tag) {
        using T = decltype(tag);
        std::array<T, kPowerSumMaxEntries> x;
        for (int k = 0; k < s; ++k) x[k] = T(chi[k]);
        const std::span<const T> sp(x.data(), s);
        return T(lemmas::lemma6_middle(sp, T(h)) - lemmas::lemma6_left(sp, T(h)));
      };
      const std::span<const double> sp(chi.data(), s);
      record(c.sides[0], i, lemmas::lemma6_middle(sp, h), margin, point, Rounding::cancels);
    }
  });
}

namespace {
ClaimResult check_lemma6(const RunContext& ctx, bool upper, const PowerSumOptions& opt) {
  ClaimResult r = summarise(run_lemma6_power_sum(ctx, upper, opt));
  const auto& t = r.worst[upper ? "upper" : "lower"];
  r.evidence = fmt::format(
      "{} samples, s in 1..64, h in (0, {}] (5% h = {}, 10% h in [1e-15, 0.1]), entries over 60 "
      "decades, zeros and ties; smallest relative margin {:.3g}; {} rechecked at 50 digits",
      r.samples, opt.h_max, opt.h_max, t.value("relative_margin", 0.0), r.rechecks);
  if (r.verdict == Verdict::fails) r.evidence += "; counterexample confirmed at 50 digits";
  return r;
}
}  // namespace

ClaimResult check_lemma6_lower(const RunContext& ctx, const PowerSumOptions& opt) {
  return check_lemma6(ctx, false, opt);
}
ClaimResult check_lemma6_upper(const RunContext& ctx, const PowerSumOptions& opt) {
  return check_lemma6(ctx, true, opt);
}

// ================================ Lemma 7 (18) ===================================================
Campaign run_lemma7(const RunContext& ctx, const Lemma7Options& opt) {
  if (!(opt.bound_factor > 0 && std::isfinite(opt.bound_factor))) {
    throw std::invalid_argument("Lemma7Options::bound_factor must be positive and finite");
  }
  const Campaign proto =
      make_campaign({{"lower", Strictness::non_strict}, {"upper", Strictness::strict}});
  const std::uint64_t n = ctx.samples_or(kLemma7DefaultSamples);
  return run_campaign(
      ctx, kLemma7Id, n, proto, [&](SampleStream& rng, std::uint64_t i, Campaign& c) {
        const double delta = rng.log_uniform(kScaleMin, kScaleMax);
        const double rho =
            rng.chance(0.1) ? 1.0 : rng.log_uniform(1 / kRhoSampleMax, kRhoSampleMax);
        const double eps = delta * rho;
        const double small = std::min(delta, eps), large = std::max(delta, eps);
        double w;
        const double wp = rng.uniform01();
        if (wp < 0.05) {
          w = 0;
        } else if (wp < 0.4) {  // around the maximiser, which sits near 0.5-0.8 min(eps, delta)
          w = random_sign(rng) * small * rng.log_uniform(0.05, 20);
        } else {
          w = random_sign(rng) * (rng.chance(0.5) ? small : large) *
              rng.log_uniform(1 / kFarRatio, kFarRatio);
        }
        auto point = [&] {
          return nlohmann::json{{"index", i}, {"w", w}, {"delta", delta}, {"eps", eps}};
        };
        auto lower = [&](auto tag) {
          using T = decltype(tag);
          return lemmas::lemma7_gap(T(w), T(delta), T(eps));
        };
        auto upper = [&](auto tag) {
          using T = decltype(tag);
          return T(T(opt.bound_factor) * lemmas::lemma7_bound(T(delta), T(eps)) -
                   lemmas::lemma7_gap(T(w), T(delta), T(eps)));
        };
        // Both stable: the gap is a product of positive factors, the upper margin (bound - gap) is
        // at least 0.7 of the bound for the printed constant (C < 0.3003).
        if (i % kFormCheckStride == 0) {
          const mp50 wm(w), dm(delta), em(eps);
          c.forms.add(opt.stable_form(wm, dm, em), lemmas::lemma7_gap_as_printed(wm, dm, em),
                      abs(wm), point, i);
        }
        record(c.sides[0], i, std::abs(w), lower, point, Rounding::cancellation_free);
        record(c.sides[1], i, opt.bound_factor * lemmas::lemma7_bound(delta, eps), upper, point,
               Rounding::cancels);
      });
}

// C(rho) for delta = 1: the gap over the bound, maximised over s = ln w.
//
// Limit rho -> 0 (eps -> 0, delta = 1) with w = eps u: x -> 1/(1 + u^2) and the gap over eps
// tends to u / (sqrt(1+u^2) (sqrt(1+u^2) + u)); with u = sinh(t) this is tanh(t) e^(-t), whose
// maximum is at sinh(2t) = 2, i.e. e^(2t) = 2 + sqrt 5 = phi^3, where tanh t = 1/phi and
// e^(-t) = phi^(-3/2): C(0+) = phi^(-5/2) = 0.3002831..., at u = sinh t = phi^(-1/2).
// Symmetry: gap(w; delta, eps) and the bound are symmetric in (delta, eps) and homogeneous of
// degree 1 in (w, delta, eps), so C(rho) = C(1/rho) and argmax(rho) = rho argmax(1/rho).
Lemma7Tight lemma7_tight_constant(const mp50& rho) {
  if (!(rho > 0)) throw std::invalid_argument("lemma7_tight_constant: rho = eps/delta must be > 0");
  const mp50 one(1);
  const mp50 bound = lemmas::lemma7_bound(one, rho);
  auto ratio = [&](const mp50& s) { return lemmas::lemma7_gap(mp50(exp(s)), one, rho) / bound; };
  const double lr = static_cast<double>(log(rho));
  const double lo = std::min(lr, 0.0) - 4, hi = std::max(lr, 0.0) + 2;
  const auto [s, c] = maximise(ratio, lo, hi);
  return {rho, c, exp(s)};
}

mp50 lemma7_tight_limit() {
  const mp50 phi = (mp50(1) + sqrt(mp50(5))) / 2;
  return pow(phi, mp50(-5) / 2);
}

ClaimResult check_lemma7(const RunContext& ctx, const Lemma7Options& opt) {
  ClaimResult r = summarise(run_lemma7(ctx, opt));
  // The tight constant over rho = 10^(k/2), k = -16..16.
  constexpr int kHalfDecades = 16;
  std::vector<Lemma7Tight> rows;
  for (int k = -kHalfDecades; k <= kHalfDecades; ++k) {
    rows.push_back(lemma7_tight_constant(pow(mp50(10), mp50(k) / 2)));
  }
  const mp50 limit = lemma7_tight_limit();
  mp50 sym_c(0), sym_w(0), table_max(0);
  bool monotone = true;
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& a = rows[k];
    const auto& b = rows[rows.size() - 1 - k];  // rho -> 1/rho
    sym_c = lemmas::max_of(sym_c, mp50(abs(a.C - b.C)));
    sym_w = lemmas::max_of(sym_w, mp50(abs(a.argmax - a.rho * b.argmax) / a.argmax));
    table_max = lemmas::max_of(table_max, a.C);
    if (k > 0 && a.rho <= 1 && !(a.C < rows[k - 1].C)) monotone = false;  // decreasing to rho = 1
    table.push_back(nlohmann::json{
        {"rho", to_double(a.rho)},
        {"C", to_double(a.C)},
        {"C_30", digits(a.C)},
        {"argmax_w", to_double(a.argmax)},
        {"argmax_over_min_eps_delta", to_double(a.argmax / lemmas::min_of(a.rho, mp50(1)))}});
  }
  const mp50 sup_c = lemmas::max_of(limit, table_max);
  const mp50 printed(opt.bound_factor);
  const auto& first = rows.front();  // rho = 1e-8
  r.tight = {
      {"what",
       "C(rho) = sup_w gap(w) / (eps delta / sqrt(eps^2 + delta^2)), rho = eps/delta, "
       "delta = 1, at 50 digits (grid + Brent)"},
      {"printed_constant", opt.bound_factor},
      {"sup_C", to_double(sup_c)},
      {"sup_C_30", digits(sup_c)},
      {"sup_C_analytic",
       "phi^(-5/2), phi = (1+sqrt 5)/2, the limit rho -> 0 and rho -> inf "
       "(not attained); argmax -> eps phi^(-1/2) (resp. delta phi^(-1/2))"},
      {"limit_phi_pow_minus_5_2_30", digits(limit)},
      {"limit_minus_C_at_rho_1e-8", to_double(limit - first.C)},
      {"limit_minus_C_over_rho2_at_rho_1e-8",
       to_double((limit - first.C) / (first.rho * first.rho))},
      {"phi_pow_minus_7_2_over_2", to_double(pow((mp50(1) + sqrt(mp50(5))) / 2, mp50(-7) / 2) / 2)},
      {"rule",
       "fails if a confirmed counterexample or sup C >= printed; holds if printed - sup C "
       "< 1e-30 (the printed constant is the tight one); loose otherwise"},
      {"argmax_over_eps_at_rho_1e-8", to_double(first.argmax / first.rho)},
      {"phi_pow_minus_1_2", to_double(sqrt(mp50(2) / (mp50(1) + sqrt(mp50(5)))))},
      {"min_C_at_rho_1", to_double(rows[kHalfDecades].C)},
      {"C_decreasing_on_rho_le_1", monotone},
      {"symmetry_max_abs_C_rho_minus_C_inv_rho", to_double(sym_c)},
      {"symmetry_max_rel_argmax_rho_minus_rho_argmax_inv_rho", to_double(sym_w)},
      {"table", table}};
  if (r.verdict != Verdict::fails && sup_c >= printed) {
    // The sampler missed it, the analysis does not: the maximiser at the smallest rho.
    r.verdict = Verdict::fails;
    r.witness = {
        {"point", {{"w", to_double(first.argmax)}, {"delta", 1.0}, {"eps", to_double(first.rho)}}},
        {"margin_mp50", to_double((printed - first.C) * lemmas::lemma7_bound(mp50(1), first.rho))},
        {"side", "upper"}};
  }
  if (r.verdict != Verdict::fails) {
    r.verdict = printed - sup_c < mp50(kTightTol) ? Verdict::holds : Verdict::loose;
  }
  r.evidence = fmt::format(
      "{} samples, no counterexample on either side{}; tight constant C(eps/delta) in "
      "[{:.6f}, {:.6f}): min at eps = delta, sup phi^(-5/2) = {:.10f} as eps/delta -> 0 or inf, "
      "against the printed {}; stable form = printed form at 50 digits on {} samples",
      r.samples, r.verdict == Verdict::fails ? " NOT (see witness)" : "",
      to_double(rows[kHalfDecades].C), to_double(sup_c), to_double(limit), opt.bound_factor,
      form_points(r));
  if (r.verdict == Verdict::fails) {
    r.evidence = failure_text(r, fmt::format("bound x {}", opt.bound_factor)) +
                 fmt::format("; sup C = {:.10f}", to_double(sup_c));
  }
  if (r.verdict == Verdict::loose) {
    r.findings.push_back(
        {"Lemma 7",
         fmt::format("(18) holds but its bound is loose by a factor {:.4g}: gap < C eps delta / "
                     "sqrt(eps^2 + delta^2) with the tight C = sup_rho C(rho) = {} (computed at 50 "
                     "digits, phi^(-5/2) = {} in the limit eps/delta -> 0 or inf), against the "
                     "printed {}",
                     to_double(printed / sup_c), digits(sup_c, 12), digits(limit, 12),
                     opt.bound_factor),
         r.evidence});
  }
  return r;
}

// ================================ Lemma 8 (19) ===================================================
Campaign run_lemma8_sqrt(const RunContext& ctx, const Lemma8SqrtOptions& opt) {
  if (!(opt.constant_num > 0 && opt.constant_den > 0)) {
    throw std::invalid_argument("Lemma8SqrtOptions: constant_num and constant_den must be > 0");
  }
  const Campaign proto =
      make_campaign({{"lower", Strictness::non_strict}, {"upper", Strictness::strict}});
  const std::uint64_t n = ctx.samples_or(kLemma8SqrtDefaultSamples);
  return run_campaign(
      ctx, kLemma8SqrtId, n, proto, [&](SampleStream& rng, std::uint64_t i, Campaign& c) {
        const double dv = rng.log_uniform(kScaleMin, kScaleMax);
        double v;
        const double vp = rng.uniform01();
        if (vp < 0.05) {
          v = 0;
        } else if (vp < 0.5) {  // around the maximiser v = 0.5487 dv
          v = random_sign(rng) * dv * rng.log_uniform(0.05, 5);
        } else {
          v = random_sign(rng) * dv * rng.log_uniform(1 / kFarRatio, kFarRatio);
        }
        auto point = [&] { return nlohmann::json{{"index", i}, {"v", v}, {"delta_v", dv}}; };
        auto lower = [&](auto tag) {
          using T = decltype(tag);
          return lemmas::lemma8_sqrt_gap(T(v), T(dv));
        };
        auto upper = [&](auto tag) {
          using T = decltype(tag);
          return T(lemmas::lemma8_sqrt_bound_with(T(dv), opt.constant_num, opt.constant_den) -
                   lemmas::lemma8_sqrt_gap(T(v), T(dv)));
        };
        if (i % kFormCheckStride == 0) {
          const mp50 vm(v), dm(dv);
          c.forms.add(opt.stable_form(vm, dm), lemmas::lemma8_sqrt_gap_as_printed(vm, dm), abs(vm),
                      point, i);
        }
        record(c.sides[0], i, std::abs(v), lower, point, Rounding::cancellation_free);
        record(c.sides[1], i,
               lemmas::lemma8_sqrt_bound_with(dv, opt.constant_num, opt.constant_den), upper, point,
               Rounding::cancels);
      });
}

Lemma8Sup lemma8_sqrt_sup() {
  const mp50 one(1);
  auto gap = [&](const mp50& s) { return lemmas::lemma8_sqrt_gap(mp50(exp(s)), one); };
  // The maximiser lies near v = 0.55: scan ln v in [-5, 3] (v from 0.0067 to 20).
  const auto [s, sup] = maximise(gap, -5.0, 3.0);
  return {sup, exp(s)};
}

Verdict lemma8_sqrt_verdict(const mp50& sup, int num, int den, bool counterexample) {
  const mp50 c = mp50(num) / mp50(den);
  if (counterexample || sup >= c) return Verdict::fails;
  return c - sup < mp50(1) / mp50(den) ? Verdict::holds : Verdict::loose;
}

ClaimResult check_lemma8_sqrt(const RunContext& ctx, const Lemma8SqrtOptions& opt) {
  ClaimResult r = summarise(run_lemma8_sqrt(ctx, opt));
  const Lemma8Sup sup = lemma8_sqrt_sup();
  const mp50 c = mp50(opt.constant_num) / mp50(opt.constant_den);
  r.verdict =
      lemma8_sqrt_verdict(sup.sup, opt.constant_num, opt.constant_den, !r.witness.is_null());
  if (r.verdict == Verdict::fails && r.witness.is_null()) {
    r.witness = {{"point", {{"v", to_double(sup.argmax)}, {"delta_v", 1.0}}},
                 {"margin_mp50", to_double(c - sup.sup)},
                 {"side", "upper"}};
  }
  r.tight = {{"what",
              "sup over v of |v| - v^2 sqrt((v^2+dv^2)/(v^4+v^2 dv^2+dv^4)) for dv = 1, "
              "at 50 digits (grid + Brent on ln v)"},
             {"sup", to_double(sup.sup)},
             {"sup_30", digits(sup.sup)},
             {"argmax_v", to_double(sup.argmax)},
             {"argmax_v_20", digits(sup.argmax, 20)},
             {"printed_constant", fmt::format("{}/{}", opt.constant_num, opt.constant_den)},
             {"printed_minus_sup", to_double(c - sup.sup)},
             {"rule",
              "fails if a confirmed counterexample or sup >= c; holds if c - sup < one unit of "
              "the last printed digit (c is sup rounded up); loose otherwise"}};
  r.evidence = fmt::format(
      "{} samples, {} rechecked at 50 digits; sup_v gap/dv = {} at v = {} dv, printed {}/{} "
      "exceeds it by {:.3g}; stable form = printed form at 50 digits on {} samples",
      r.samples, r.rechecks, digits(sup.sup, 16), digits(sup.argmax, 12), opt.constant_num,
      opt.constant_den, to_double(c - sup.sup), form_points(r));
  if (r.verdict == Verdict::fails && r.witness.value("side", "") == "stable form vs printed form") {
    r.evidence = failure_text(r, "(19)");
  }
  return r;
}

// ================================ Lemma 8 (20) ===================================================
Campaign run_lemma8_atan(const RunContext& ctx, const Lemma8AtanOptions& opt) {
  if (!(opt.bound_factor > 0 && std::isfinite(opt.bound_factor))) {
    throw std::invalid_argument("Lemma8AtanOptions::bound_factor must be positive and finite");
  }
  const Campaign proto =
      make_campaign({{"lower", Strictness::non_strict}, {"upper", Strictness::strict}});
  const std::uint64_t n = ctx.samples_or(kLemma8AtanDefaultSamples);
  return run_campaign(
      ctx, kLemma8AtanId, n, proto, [&](SampleStream& rng, std::uint64_t i, Campaign& c) {
        const double dv = rng.log_uniform(kScaleMin, kScaleMax);
        double v;
        const double vp = rng.uniform01();
        if (vp < 0.05) {
          v = 0;
        } else if (vp < 0.35) {
          v = random_sign(rng) * dv * rng.log_uniform(0.01, 100);
        } else if (vp < 0.65) {  // far out, where double rounding puts h(v) on or over the bound
          v = random_sign(rng) * dv * rng.log_uniform(kAtanFarMin, kAtanFarMax);
        } else {
          v = random_sign(rng) * dv * rng.log_uniform(1 / kFarRatio, kFarRatio);
        }
        auto point = [&] { return nlohmann::json{{"index", i}, {"v", v}, {"delta_v", dv}}; };
        // Double: the printed expressions. Recheck: the cancellation-free forms of the same
        // quantities (lemmas/lemma8.hpp), whose relative accuracy does not depend on v; at 50
        // digits the printed form itself separates only up to |v|/dv ~ 1e15 (lemma8_atan_approach).
        auto lower = [&](auto tag) {
          using T = decltype(tag);
          if constexpr (std::is_same_v<T, double>)
            return lemmas::lemma8_atan_gap_as_printed(v, dv);
          else
            return lemmas::lemma8_atan_gap(T(v), T(dv));
        };
        auto upper = [&](auto tag) {
          using T = decltype(tag);
          // (f - 1) (2/pi) dv + margin = f (2/pi) dv - h(v): exact for the printed f = 1.
          const T f(opt.bound_factor);
          if constexpr (std::is_same_v<T, double>) {
            return f * lemmas::lemma8_atan_bound(dv) - lemmas::lemma8_atan_gap_as_printed(v, dv);
          } else {
            return T((f - 1) * lemmas::lemma8_atan_bound(T(dv)) +
                     lemmas::lemma8_atan_margin(T(v), T(dv)));
          }
        };
        // Both rechecks are cancellation-free (for f = 1; f != 1 adds a term of size |f - 1| dv).
        // Both stable forms against the printed ones (gap, and the distance to the bound).
        if (i % kFormCheckStride == 0) {
          const mp50 vm(v), dm(dv);
          const mp50 printed_gap = lemmas::lemma8_atan_gap_as_printed(vm, dm);
          c.forms.add(lemmas::lemma8_atan_gap(vm, dm), printed_gap, abs(vm), point, i);
          c.forms.add(lemmas::lemma8_atan_margin(vm, dm),
                      mp50(lemmas::lemma8_atan_bound(dm) - printed_gap), mp50(abs(vm) + dm), point,
                      i);
        }
        record(c.sides[0], i, std::abs(v), lower, point, Rounding::cancellation_free);
        record(c.sides[1], i, opt.bound_factor * lemmas::lemma8_atan_bound(dv), upper, point,
               opt.bound_factor == 1.0 ? Rounding::cancellation_free : Rounding::cancels);
      });
}

nlohmann::json lemma8_atan_approach() {
  const mp50 one(1);
  const mp200 one_h(1);
  // Monotonicity on v = 10^(k/4), k = -24 .. 120 (1e-6 .. 1e30): slope > 0, h increasing.
  // h increasing <=> its distance to the bound decreasing; the distance is compared (in its
  // stable form) because far out h itself differs from (2/pi) dv only past the 50th digit.
  bool slope_positive = true, increasing = true;
  mp50 prev_margin(2), min_slope(1);
  for (int k = -24; k <= 120; ++k) {
    const mp50 v = pow(mp50(10), mp50(k) / 4);
    const mp50 margin = lemmas::lemma8_atan_margin(v, one);
    const mp50 slope = lemmas::lemma8_atan_gap_slope(v, one);
    if (!(slope > 0)) slope_positive = false;
    if (!(margin < prev_margin)) increasing = false;
    prev_margin = margin;
    min_slope = lemmas::min_of(min_slope, slope);
  }
  // Asymptotic gap: margin / ((2/(3 pi)) dv^3/v^2) -> 1, with |ratio - 1| <= (3/5)(dv/v)^2
  // (alternating series), at v = 10^k, k = 1 .. 20.
  nlohmann::json asym = nlohmann::json::array();
  bool within_series_bound = true;
  for (int k = 1; k <= 20; ++k) {
    const mp50 v = pow(mp50(10), mp50(k));
    const mp50 margin = lemmas::lemma8_atan_margin(v, one);
    const mp50 ratio = margin / lemmas::lemma8_atan_margin_asymptote(v, one);
    const mp50 t2 = one / (v * v);
    // The ratio is good to ~1e-49 (50 digits less a few): allow that rounding in the check.
    if (!(abs(ratio - 1) <= mp50(3) / 5 * t2 + mp50(kMp50RatioRounding))) {
      within_series_bound = false;
    }
    asym.push_back(nlohmann::json{{"v_over_dv", to_double(v)},
                                  {"bound_minus_h_over_dv", to_double(margin)},
                                  {"ratio_to_asymptote", to_double(ratio)},
                                  {"ratio_minus_1_over_t2", to_double((ratio - 1) / t2)}});
  }
  // Precision the printed form needs: the largest v = 10^k where the printed (2/pi) dv - h at
  // 50 and at 200 digits agrees with the stable form to 1e-3 relative (the printed form loses
  // about 3k digits: k in |v| - (2/pi) v atan(v/dv), 2k more in (2/pi) dv minus that); and the
  // smallest v where double puts the printed h at or above the bound.
  constexpr double kAgreeRel = 1e-3;
  int last50 = 0, last200 = 0, first_double_alarm = -1;
  for (int k = 1; k <= 150; ++k) {
    const mp50 v = pow(mp50(10), mp50(k));
    const mp50 stable = lemmas::lemma8_atan_margin(v, one);
    const mp50 p50 = lemmas::lemma8_atan_bound(one) - lemmas::lemma8_atan_gap_as_printed(v, one);
    const mp200 vh = pow(mp200(10), mp200(k));
    const mp200 p200 =
        lemmas::lemma8_atan_bound(one_h) - lemmas::lemma8_atan_gap_as_printed(vh, one_h);
    if (abs(p50 - stable) <= mp50(kAgreeRel) * stable && last50 == k - 1) last50 = k;
    if (abs(static_cast<mp50>(p200) - stable) <= mp50(kAgreeRel) * stable && last200 == k - 1) {
      last200 = k;
    }
    const double vd = std::pow(10.0, k);
    if (first_double_alarm < 0 &&
        !(lemmas::lemma8_atan_bound(1.0) - lemmas::lemma8_atan_gap_as_printed(vd, 1.0) > 0)) {
      first_double_alarm = k;
    }
  }
  return {{"what",
           "h(v) = |v| - (2/pi) v atan(v/dv) = (2/pi)|v| atan(dv/|v|) increases in |v| to its sup "
           "(2/pi) dv, attained only as |v| -> inf; (2/pi) dv - h(v) ~ (2/(3 pi)) dv^3/v^2"},
          {"slope_positive_on_1e-6_to_1e30", slope_positive},
          {"h_increasing_on_1e-6_to_1e30", increasing},
          {"min_slope_on_grid", to_double(min_slope)},
          {"asymptote_within_alternating_series_bound", within_series_bound},
          {"asymptote", asym},
          {"printed_form_agrees_1e-3_at_50_digits_up_to_v_over_dv", std::pow(10.0, last50)},
          {"printed_form_agrees_1e-3_at_200_digits_up_to_v_over_dv", std::pow(10.0, last200)},
          {"double_printed_h_reaches_bound_from_v_over_dv",
           first_double_alarm < 0 ? nlohmann::json(nullptr)
                                  : nlohmann::json(std::pow(10.0, first_double_alarm))},
          {"recheck_form",
           "cancellation-free lemma8_atan_margin = (2/pi)|v|(t - atan t), t = dv/|v|, with the "
           "alternating series for t < 1/8, at 50 digits"}};
}

ClaimResult check_lemma8_atan(const RunContext& ctx, const Lemma8AtanOptions& opt) {
  ClaimResult r = summarise(run_lemma8_atan(ctx, opt));
  // Far out the relative margins (~ (dv/v)^2 / 3, down to 1e-500) underflow double and print as
  // 0: give the worst points' 50-digit margins as text.
  for (const char* side : {"lower", "upper"}) {
    auto& w = r.worst[side];
    if (!w.contains("point")) continue;
    const mp50 v(w["point"]["v"].get<double>()), dv(w["point"]["delta_v"].get<double>());
    const mp50 m = std::string_view(side) == "lower"
                       ? lemmas::lemma8_atan_gap(v, dv)
                       : mp50((mp50(opt.bound_factor) - 1) * lemmas::lemma8_atan_bound(dv) +
                              lemmas::lemma8_atan_margin(v, dv));
    w["margin_mp50_text"] = digits(m, 20);
    w["relative_margin_mp50_text"] = digits(
        mp50(m / (std::string_view(side) == "lower" ? abs(v) : lemmas::lemma8_atan_bound(dv))), 20);
  }
  r.tight = lemma8_atan_approach();
  // The constant is tight if (2/pi) dv - h(v) -> 0: the last asymptote row is at v = 1e20 dv.
  const double far_margin = r.tight["asymptote"].back()["bound_minus_h_over_dv"];
  if (r.verdict != Verdict::fails) {
    // Distance of the printed bound to the sup, in units of (2/pi) dv, bounded via v = 1e20 dv.
    const double excess = (opt.bound_factor - 1) + far_margin / lemmas::lemma8_atan_bound(1.0);
    const bool approached = excess < kTightTol && r.tight["h_increasing_on_1e-6_to_1e30"] &&
                            r.tight["slope_positive_on_1e-6_to_1e30"];
    r.verdict = approached ? Verdict::holds : Verdict::loose;
  }
  r.evidence = fmt::format(
      "{} samples (30% with |v| in 1e6..1e250 dv), {} rechecked at 50 digits in the stable form, "
      "{} double false alarms settled; h increasing, (2/pi) dv - h = (2/(3 pi)) dv^3/v^2 (1 + "
      "O(dv^2/v^2)): sup (2/pi) dv approached, never attained; stable forms = printed forms at "
      "50 digits on {} points",
      r.samples, r.rechecks, r.worst.value("double_false_alarms", 0), form_points(r));
  if (r.verdict == Verdict::fails) {
    r.evidence = failure_text(r, fmt::format("bound x {}", opt.bound_factor));
  }
  return r;
}

}  // namespace inequalities

void register_inequality_claims(Registry& reg) {
  using namespace inequalities;
  constexpr const char* kTest = "tests/numeric/claims/inequalities_test.cpp:";
  reg.add({kYoungId, "Lemma 5, (16)",
           "|psi1|^g1 |psi2|^g2 <= g1/(g1+g2) |psi1|^(g1+g2) + g2/(g1+g2) |psi2|^(g1+g2) for all "
           "psi1, psi2 in R, g1, g2 > 0",
           std::string(kTest) + "Lemma5Young.SwappedWeightsAreCaught",
           [](const RunContext& c) { return check_lemma5_young(c); }});
  reg.add({kPowerSumLowerId, "Lemma 6, (17)",
           "(sum_k |chi_k|)^h <= sum_k |chi_k|^h for chi_k in R, k = 1..s, 0 < h <= 1",
           std::string(kTest) + "Lemma6PowerSum.HAboveOneIsCaught",
           [](const RunContext& c) { return check_lemma6_lower(c); }});
  reg.add({kPowerSumUpperId, "Lemma 6, (17)",
           "sum_k |chi_k|^h <= s^(1-h) (sum_k |chi_k|)^h for chi_k in R, k = 1..s, 0 < h <= 1",
           std::string(kTest) + "Lemma6PowerSum.HAboveOneIsCaught",
           [](const RunContext& c) { return check_lemma6_upper(c); }});
  reg.add({kLemma7Id, "Lemma 7, (18)",
           "0 <= |w| - w^2 sqrt((w^2+delta^2+eps^2)/((w^2+eps^2)(w^2+delta^2))) < eps delta / "
           "sqrt(eps^2+delta^2) for w in R, delta, eps > 0",
           std::string(kTest) + "Lemma7.ScaledBoundIsCaught",
           [](const RunContext& c) { return check_lemma7(c); }});
  reg.add({kLemma8SqrtId, "Lemma 8, (19)",
           "0 <= |v| - v^2 sqrt((v^2+dv^2)/(v^4+v^2 dv^2+dv^4)) < 0.2576 dv for v in R, dv > 0",
           std::string(kTest) + "Lemma8Sqrt.SmallerConstantIsCaught",
           [](const RunContext& c) { return check_lemma8_sqrt(c); }});
  reg.add({kLemma8AtanId, "Lemma 8, (20)",
           "0 <= |v| - (2/pi) v atan(v/dv) < (2/pi) dv for v in R, dv > 0",
           std::string(kTest) + "Lemma8Atan.FarOutDoubleAlarmsAreSettled",
           [](const RunContext& c) { return check_lemma8_atan(c); }});
}

}  // namespace ppfxt::numeric
