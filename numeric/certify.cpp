#include "numeric/certify.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma7.hpp"
#include "lemmas/lemma8.hpp"
#include "lemmas/remark1.hpp"
#include "numeric/claims.hpp"

namespace ppfxt::numeric::detail {

/// Forward-mode derivative over balls: value and derivative enclosures, enough of the scalar
/// interface for the lemmas/ gap templates (+ - * /, abs, sqrt, construction from numbers). Used
/// for the mean-value form g(X) in g(m) + g'(X)(X - m), whose overestimate near a maximum is
/// second order in the box width (the plain ball evaluation's is first order): the Lemma 8
/// supremum is narrowed to 1e-11 with a few hundred boxes, and Remark 1 on q <= 20 (where T1/T2
/// comes within 0.003 of 1) is decided in ~1e5 boxes instead of not at all in 1e6.
struct DualBall {
  Ball v, d;
  DualBall() = default;
  DualBall(int x) : v(x), d(0) {}     // NOLINT(google-explicit-constructor)
  DualBall(double x) : v(x), d(0) {}  // NOLINT(google-explicit-constructor)
  explicit DualBall(const Ball& constant) : v(constant), d(0) {}
  DualBall(Ball value, Ball deriv) : v(std::move(value)), d(std::move(deriv)) {}
  friend DualBall operator+(const DualBall& a, const DualBall& b) { return {a.v + b.v, a.d + b.d}; }
  friend DualBall operator-(const DualBall& a, const DualBall& b) { return {a.v - b.v, a.d - b.d}; }
  friend DualBall operator-(const DualBall& a) { return {-a.v, -a.d}; }
  friend DualBall operator*(const DualBall& a, const DualBall& b) {
    return {a.v * b.v, a.d * b.v + a.v * b.d};
  }
  friend DualBall operator/(const DualBall& a, const DualBall& b) {
    const Ball q = a.v / b.v;
    return {q, (a.d - q * b.d) / b.v};
  }
  friend DualBall abs(const DualBall& a) {
    if (a.v.certainly_nonnegative()) return a;
    if (a.v.certainly_negative()) return -a;
    return {abs(a.v), a.d * Ball::interval(-1, 1)};  // |x|' in [-1, 1]
  }
  friend DualBall sqrt(const DualBall& a) {
    const Ball s = sqrt(a.v);
    return {s, a.d / (2 * s)};
  }
  friend DualBall exp(const DualBall& a) {
    const Ball e = exp(a.v);
    return {e, e * a.d};
  }
  friend DualBall log(const DualBall& a) { return {log(a.v), a.d / a.v}; }
  friend DualBall pow(const DualBall& a, const DualBall& b) {
    const Ball v = pow(a.v, b.v);
    return {v, v * (b.d * log(a.v) + b.v * a.d / a.v)};
  }
};

/// Gamma with derivative Gamma(x) psi(x) x' (arb_digamma).
inline DualBall dual_gamma(const DualBall& a) {
  const Ball g = ScalarOps<Ball>::tgamma(a.v);
  Ball psi;
  arb_digamma(psi.get(), a.v.get(), ball_precision());
  return {g, g * psi * a.d};
}
/// max of two functions: where the order is not certain, the slope of max(f, g) between two
/// points lies in the hull of the two slopes (Lebourg's mean value theorem for the Clarke
/// gradient), so the hull of the derivative enclosures is a valid slope enclosure.
inline DualBall dual_max(const DualBall& a, const DualBall& b) {
  if (a.v > b.v) return a;
  if (b.v > a.v) return b;
  return {ScalarOps<Ball>::max(a.v, b.v), Ball::hull(a.d, b.d)};
}
inline DualBall dual_min(const DualBall& a, const DualBall& b) {
  if (a.v < b.v) return a;
  if (b.v < a.v) return b;
  return {ScalarOps<Ball>::min(a.v, b.v), Ball::hull(a.d, b.d)};
}

}  // namespace ppfxt::numeric::detail

namespace ppfxt {
template <>
struct ScalarOps<numeric::detail::DualBall> {
  using D = numeric::detail::DualBall;
  static D pi() { return {Ball::pi(), Ball(0)}; }
  static D tgamma(const D& x) { return numeric::detail::dual_gamma(x); }
  static D max(const D& a, const D& b) { return numeric::detail::dual_max(a, b); }
  static D min(const D& a, const D& b) { return numeric::detail::dual_min(a, b); }
};
}  // namespace ppfxt

namespace ppfxt::numeric {

namespace {
using detail::DualBall;

struct Box {
  std::vector<double> lo, hi;
  double upper = 0;  // upper end of g on the box
  int depth = 0;
};
struct ByUpper {
  bool operator()(const Box& a, const Box& b) const { return a.upper < b.upper; }
};

std::vector<Ball> balls_of(const std::vector<double>& lo, const std::vector<double>& hi) {
  std::vector<Ball> out;
  out.reserve(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) out.push_back(Ball::interval(lo[i], hi[i]));
  return out;
}

/// Upper end of g on a box; +inf for a non-finite ball (a division by a ball containing 0).
double upper_of(const Ball& b) {
  return b.is_finite() ? b.upper() : std::numeric_limits<double>::infinity();
}

nlohmann::json point_json(const std::vector<double>& x, const std::vector<std::string>& names) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < x.size() && i < names.size(); ++i) j[names[i]] = x[i];
  return j;
}

std::string fmt_range(double lo, double hi) { return fmt::format("[{:.12g}, {:.12g}]", lo, hi); }

/// The tighter of the plain ball evaluation and the mean-value form of f on the ball x.
template <class F>
Ball mean_value_enclosure(const F& f, const Ball& x) {
  const Ball plain = f(x);
  if (x.is_exact()) return plain;
  const Ball mid(x.midpoint());
  const Ball slope = f(DualBall(x, Ball(1))).d;
  const Ball mvf = f(DualBall(mid, Ball(0))).v + slope * (x - mid);
  return mvf.is_finite() && mvf.upper() < plain.upper() ? mvf : plain;
}

}  // namespace

MaxSearchResult maximize_below(const BoxFunction& g, std::span<const Range> domain,
                               const MaxSearchOptions& opt) {
  if (domain.empty()) throw std::invalid_argument("maximize_below: empty domain");
  for (const auto& [lo, hi] : domain) {
    if (!(lo <= hi)) throw std::invalid_argument("maximize_below: inverted range");
  }
  BallPrecision precision(opt.precision_bits);
  const double refute_at = std::isnan(opt.refute_threshold) ? opt.threshold : opt.refute_threshold;
  const std::size_t n = domain.size();
  MaxSearchResult res;
  res.sup_lower = -std::numeric_limits<double>::infinity();
  std::priority_queue<Box, std::vector<Box>, ByUpper> queue;
  double stuck_upper = -std::numeric_limits<double>::infinity();

  auto probe_midpoint = [&](const Box& b) {
    std::vector<double> mid(n);
    for (std::size_t i = 0; i < n; ++i) mid[i] = 0.5 * (b.lo[i] + b.hi[i]);
    std::vector<Ball> pt;
    for (double m : mid) pt.emplace_back(m);
    const Ball v = g(pt);
    ++res.boxes;
    if (v.is_finite() && v.lower() > res.sup_lower) {
      res.sup_lower = v.lower();
      res.argmax = mid;
    }
  };
  auto push = [&](Box b) {
    b.upper = upper_of(g(balls_of(b.lo, b.hi)));
    ++res.boxes;
    res.max_depth = std::max(res.max_depth, b.depth);
    probe_midpoint(b);
    queue.push(std::move(b));
  };

  Box root;
  for (const auto& [lo, hi] : domain) {
    root.lo.push_back(lo);
    root.hi.push_back(hi);
  }
  push(root);

  while (true) {
    const double top = queue.empty() ? -std::numeric_limits<double>::infinity() : queue.top().upper;
    res.sup_upper = std::max(top, stuck_upper);
    if (res.sup_lower >= refute_at) {
      res.outcome = SearchOutcome::refuted;  // a point ball lies certainly at or above threshold
      break;
    }
    if (res.sup_upper < opt.threshold &&
        (opt.sup_tolerance <= 0 || res.sup_upper - res.sup_lower <= opt.sup_tolerance)) {
      res.outcome = SearchOutcome::certified;
      break;
    }
    if (queue.empty() || res.boxes >= opt.max_boxes) {
      // Not decided within the budget; still certified if every box is below the threshold
      // (only the width of the supremum enclosure was not reached).
      res.outcome =
          res.sup_upper < opt.threshold ? SearchOutcome::certified : SearchOutcome::undecided;
      break;
    }
    Box b = queue.top();
    queue.pop();
    // Split the widest coordinate, measured in units of its domain width.
    std::size_t k = 0;
    double widest = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const double span = domain[i].second - domain[i].first;
      const double w = span > 0 ? (b.hi[i] - b.lo[i]) / span : 0;
      if (w > widest) widest = w, k = i;
    }
    if (widest < opt.min_width) {
      stuck_upper = std::max(stuck_upper, b.upper);
      continue;
    }
    const double mid = 0.5 * (b.lo[k] + b.hi[k]);
    Box left = b, right = b;
    left.hi[k] = mid;
    right.lo[k] = mid;
    left.depth = right.depth = b.depth + 1;
    push(std::move(left));
    push(std::move(right));
  }
  return res;
}

namespace {

Verdict verdict_of(SearchOutcome o, bool tail_ok) {
  if (o == SearchOutcome::refuted) return Verdict::fails;
  if (o == SearchOutcome::certified && tail_ok) return Verdict::certified;
  return Verdict::holds;
}

void fill_search(ClaimResult& r, const MaxSearchResult& s, const std::vector<std::string>& names) {
  r.samples = s.boxes;
  r.worst = nlohmann::json{{"sup_lower", s.sup_lower},
                           {"sup_upper", s.sup_upper},
                           {"argmax", point_json(s.argmax, names)},
                           {"boxes", s.boxes},
                           {"max_depth", s.max_depth}};
  if (s.outcome == SearchOutcome::refuted) {
    r.witness = nlohmann::json{{"point", point_json(s.argmax, names)},
                               {"value_lower_bound", s.sup_lower},
                               {"note", "Arb ball at the point lies certainly above the bound"}};
  }
}

const char* outcome_name(SearchOutcome o) {
  switch (o) {
    case SearchOutcome::certified:
      return "certified";
    case SearchOutcome::refuted:
      return "refuted";
    case SearchOutcome::undecided:
      return "undecided";
  }
  return "?";
}

}  // namespace

ClaimResult certify_lemma8_sqrt_bound(long num, long den, double v_max) {
  // sup enclosure width: 1e-11 gives the supremum to 10 significant digits.
  constexpr double kSupTolerance = 1e-11;
  constexpr long kPrecisionBits = 128;
  BallPrecision precision(kPrecisionBits);
  const Ball bound = Ball::ratio(num, den);
  MaxSearchOptions opt;
  // 2576/10000 is not a double: certify below its lower end, refute above its upper end.
  opt.threshold = bound.lower();
  opt.refute_threshold = bound.upper();
  opt.sup_tolerance = kSupTolerance;
  opt.precision_bits = kPrecisionBits;
  // Nonnegativity (the left inequality) is analytic, not searched: the cancellation-free form is
  // |v| x / (1 + sqrt(1 - x)) with 0 < x = dv^4/(v^4 + v^2 dv^2 + dv^4) <= 1, a product of
  // nonnegative factors, zero only at v = 0. (A ball product of wide positive balls can dip
  // below 0 in midpoint-radius form, so a per-box sign test would prove nothing more.)
  const auto gap = [](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    return lemmas::lemma8_sqrt_gap(v, T(1));
  };
  const BoxFunction g = [&](std::span<const Ball> x) { return mean_value_enclosure(gap, x[0]); };
  const std::vector<Range> domain{{0.0, v_max}};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  // Tail v >= V: x = 1/(v^4 + v^2 + 1) <= 1/v^4 and 1 + sqrt(1 - x) >= 1, so
  // gap(v) <= v x <= 1/v^3 <= 1/V^3.
  const Ball tail = Ball(1) / pow(Ball(v_max), 3);
  const bool tail_ok = (tail < bound) && tail.upper() < s.sup_lower;
  ClaimResult r;
  r.verdict = verdict_of(s.outcome, tail_ok);
  fill_search(r, s, {"v"});
  r.worst["tail_bound_v_ge_V"] = tail.upper();
  r.worst["V"] = v_max;
  r.tight = nlohmann::json{{"sup_lower", s.sup_lower},
                           {"sup_upper", s.sup_upper},
                           {"argmax_v", s.argmax.empty() ? 0.0 : s.argmax[0]},
                           {"printed", static_cast<double>(num) / static_cast<double>(den)}};
  r.evidence = fmt::format(
      "dv = 1 by homogeneity; B&B on v in [0, {}] ({} boxes, depth {}): sup gap in {} < {}/{}; "
      "v > {}: gap <= 1/v^3 <= {:.3g}; v < 0 by evenness; gap >= 0 as a product of nonnegative "
      "factors: {}",
      v_max, s.boxes, s.max_depth, fmt_range(s.sup_lower, s.sup_upper), num, den, v_max,
      tail.upper(), outcome_name(s.outcome));
  return r;
}

ClaimResult certify_lemma8_atan_bound(double factor, double v_max) {
  constexpr long kPrecisionBits = 128;
  BallPrecision precision(kPrecisionBits);
  const Ball two_over_pi = Ball(2) / Ball::pi();
  const Ball bound = two_over_pi * factor;
  MaxSearchOptions opt;
  opt.threshold = bound.lower();
  opt.refute_threshold = bound.upper();
  opt.precision_bits = kPrecisionBits;
  const BoxFunction g = [&](std::span<const Ball> x) {
    const Ball& v = x[0];
    // A box reaching v = 0: 0 <= (2/pi) v atan(1/v) <= v (atan <= pi/2), so [0, hi] encloses it.
    if (!(v.lower() > 0)) return Ball::interval(0, v.upper());
    return lemmas::lemma8_atan_gap(v, Ball(1));
  };
  const std::vector<Range> domain{{0.0, v_max}};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  // Tail v >= V: atan(y) <= y - y^3/3 + y^5/5 for y = 1/v > 0, so
  //   gap(v) = (2/pi) v atan(1/v) <= (2/pi) (1 - 1/(3 v^2) + 1/(5 v^4)) < (2/pi)
  // whenever 5 v^2 > 3, which holds for all v >= V once 5 V^2 - 3 > 0. The bound is approached
  // as v -> inf: gap(v) >= (2/pi)(1 - 1/(3 v^2)) (atan(y) >= y - y^3/3), so (2/pi) is the sup.
  const Ball vv(v_max);
  const bool tail_ok = (Ball(5) * vv * vv - 3).certainly_positive() && factor >= 1;
  const Ball approach = two_over_pi * (Ball(1) - Ball(1) / (3 * vv * vv));  // gap(V) >= this
  const bool sup_reached_check = !(approach > bound);
  ClaimResult r;
  r.verdict = verdict_of(s.outcome, tail_ok && sup_reached_check);
  fill_search(r, s, {"v"});
  r.worst["V"] = v_max;
  r.worst["gap_at_V_lower"] = approach.lower();
  r.tight = nlohmann::json{{"sup", two_over_pi.midpoint()},
                           {"attained", false},
                           {"approach", "gap(v) >= (2/pi)(1 - 1/(3 v^2)) -> 2/pi as v -> inf"}};
  r.evidence = fmt::format(
      "dv = 1 by homogeneity; B&B on v in [0, {}] ({} boxes): gap < (2/pi)*{}: {}; v > {}: "
      "atan(y) <= y - y^3/3 + y^5/5 gives gap < 2/pi (5 V^2 - 3 > 0 checked in Ball); sup 2/pi "
      "approached as v -> inf, not attained",
      v_max, s.boxes, factor, outcome_name(s.outcome), v_max);
  return r;
}

ClaimResult certify_lemma7_bound(double rho_min, double rho_max, double factor) {
  if (!(rho_min > 0 && rho_min <= 1 && rho_max >= 1)) {
    throw std::invalid_argument("certify_lemma7_bound: need 0 < rho_min <= 1 <= rho_max");
  }
  constexpr long kPrecisionBits = 128;
  // t range [0, T]; for t >= T the ratio is below sqrt(1 + rho^2)/T <= sqrt(2)/T (rho <= 1).
  constexpr double kTMax = 16;
  BallPrecision precision(kPrecisionBits);
  // By the symmetry eps <-> delta of (18) and homogeneity, rho and 1/rho give the same ratio:
  // [rho_min, rho_max] is covered by rho in [min(rho_min, 1/rho_max), 1].
  const double rho_lo = std::min(rho_min, 1 / rho_max);
  MaxSearchOptions opt;
  opt.threshold = factor;
  opt.precision_bits = kPrecisionBits;
  // The supremum of the ratio (~0.30, the printed bound is loose by a factor ~3) to 1e-2: the
  // plain ball evaluation converges only linearly in the box width on this 2-D domain.
  opt.sup_tolerance = 1e-2;
  opt.max_boxes = 400'000;
  const Ball ln10 = log(Ball(10));
  const BoxFunction g = [&](std::span<const Ball> x) {
    // x[0] = t = w/eps, x[1] = s = log10(rho); delta = 1, eps = rho.
    const Ball eps = exp(x[1] * ln10);
    const Ball w = eps * x[0];
    return lemmas::lemma7_gap(w, Ball(1), eps) / lemmas::lemma7_bound(Ball(1), eps);
  };
  const std::vector<Range> domain{{0.0, kTMax}, {std::log10(rho_lo), 0.0}};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  // Tail t >= T: x = 1/((1+t^2)(1+rho^2 t^2)) <= 1/t^2 and the ratio is
  // t sqrt(1+rho^2) x / (1 + sqrt(1-x)) <= sqrt(1+rho^2)/t <= sqrt(2)/T.
  const Ball tail = sqrt(Ball(2)) / Ball(kTMax);
  const bool tail_ok = tail < Ball(factor) && tail.upper() < s.sup_lower;
  ClaimResult r;
  r.verdict = verdict_of(s.outcome, tail_ok);
  fill_search(r, s, {"t", "log10_rho"});
  r.worst["tail_bound_t_ge_T"] = tail.upper();
  r.tight = nlohmann::json{{"sup_ratio_lower", s.sup_lower},
                           {"sup_ratio_upper", s.sup_upper},
                           {"printed_ratio", factor}};
  r.evidence = fmt::format(
      "delta = 1, rho = eps/delta in [{:g}, {:g}] (symmetry eps<->delta: rho in [{:g}, 1]), w = "
      "eps t; B&B on t in [0, {}] x log10 rho ({} boxes, depth {}): sup gap/bound in {} < {}; "
      "t > {}: ratio <= sqrt(2)/t; w < 0 by evenness; gap >= 0 as |w| x/(1 + sqrt(1-x)), "
      "0 < x <= 1: {}",
      rho_min, rho_max, rho_lo, kTMax, s.boxes, s.max_depth, fmt_range(s.sup_lower, s.sup_upper),
      factor, kTMax, outcome_name(s.outcome));
  return r;
}

ClaimResult certify_remark1(const Remark1Box& box, double t2_factor, std::uint64_t max_boxes) {
  constexpr long kPrecisionBits = 64;  // boxes, not digits, limit the enclosures here
  BallPrecision precision(kPrecisionBits);
  if (!(box.p.first > 0 && box.p.second < 1 && box.q.first > 1 && box.tau.first > 0 &&
        box.tau.second < 1 && box.p.first <= box.p.second && box.q.first <= box.q.second)) {
    throw std::invalid_argument("certify_remark1: need 0 < p < 1 < q and 0 < tau < 1");
  }
  MaxSearchOptions opt;
  opt.threshold = 0;
  opt.precision_bits = kPrecisionBits;
  opt.max_boxes = max_boxes;
  const Ball ln10 = log(Ball(10));
  const Ball t2f(t2_factor);
  // Two reductions, both exact (and checked in certify_test on sample points):
  // (a) With mu2 = 1, mu1 = r, u = q - p (so 1 - p = l u, q - 1 = (1 - l) u):
  //       E6/T2 = G tau^l r^l / (1/l + r/(1-l)),  E7/T2 = G tau^(1-l) r^l / (1/l + r/(1-l)),
  //     G = Gamma(l) Gamma(1-l): T1/T2 depends on (p, q) only through l = (1-p)/(q-p). The
  //     (p, q) box maps onto l in [(1-p_hi)/(q_hi-p_hi), (1-p_lo)/(q_lo-p_lo)]; the search runs
  //     on that l range with u = 1 (p = 1 - l, q = 2 - l), through the lemmas/ templates.
  // (b) Both ratios increase with tau (tau^l, tau^(1-l), 0 < l < 1): the supremum over
  //     tau in [tau_lo, tau_hi] is at tau_hi.
  const double l_lo = (1 - box.p.second) / (box.q.second - box.p.second);
  const double l_hi = (1 - box.p.first) / (box.q.first - box.p.first);
  // Outward by one part in 1e12 so the double endpoints cover the exact image of the box.
  constexpr double kOutward = 1e-12;
  const Range log10_l{std::log10(l_lo) - kOutward, std::log10(std::min(l_hi, 1.0)) + kOutward};
  const Ball tau_hi(box.tau.second);
  // T1/T2 - 1 at (log10 l, log10(mu1/mu2)); mu2 = 1, mu3 = 0 (T1, T2 do not read mu3).
  const auto ratio_minus_one = [&](const auto& lam, const auto& s10) {
    using T = std::decay_t<decltype(lam)>;
    const T ln10_t(ln10);
    const T l = exp(lam * ln10_t);
    const lemmas::SettlingParams<T> s{T(1) - l, T(2) - l, exp(s10 * ln10_t), T(1), T(0), T(tau_hi)};
    const T t1 = lemmas::settling_time_lemma1(s);
    const T t2 = lemmas::settling_time_classical(s) * T(t2f);
    return t1 / t2 - T(1);  // T1 < T2  <=>  T1/T2 - 1 < 0
  };
  const BoxFunction g = [&](std::span<const Ball> x) {
    const Ball plain = ratio_minus_one(x[0], x[1]);
    if (x[0].is_exact() && x[1].is_exact()) return plain;
    // Mean-value form: g(m) + dg/dx0 (X0 - m0) + dg/dx1 (X1 - m1), slopes over the box.
    const Ball m0(x[0].midpoint()), m1(x[1].midpoint());
    const Ball at_mid = ratio_minus_one(m0, m1);
    const Ball d0 = ratio_minus_one(DualBall(x[0], Ball(1)), DualBall(x[1], Ball(0))).d;
    const Ball d1 = ratio_minus_one(DualBall(x[0], Ball(0)), DualBall(x[1], Ball(1))).d;
    const Ball mvf = at_mid + d0 * (x[0] - m0) + d1 * (x[1] - m1);
    return mvf.is_finite() && mvf.upper() < plain.upper() ? mvf : plain;
  };
  const std::vector<Range> domain{log10_l, box.log10_mu_ratio};
  const MaxSearchResult s = maximize_below(g, domain, opt);
  ClaimResult r;
  r.verdict = verdict_of(s.outcome, true);
  fill_search(r, s, {"log10_l", "log10_mu1_over_mu2"});
  const double l_star = s.argmax.empty() ? 0 : std::pow(10.0, s.argmax[0]);
  r.worst["argmax"]["tau"] = box.tau.second;
  r.worst["argmax"]["l"] = l_star;
  if (!r.witness.is_null()) {
    r.witness["point"]["tau"] = box.tau.second;
    r.witness["point"]["p"] = 1 - l_star;
    r.witness["point"]["q"] = 2 - l_star;
  }
  r.tight = nlohmann::json{{"max_T1_over_T2_lower", 1 + s.sup_lower},
                           {"max_T1_over_T2_upper", 1 + s.sup_upper},
                           {"min_T2_over_T1_lower", 1 / (1 + s.sup_upper)}};
  r.evidence = fmt::format(
      "mu2 = 1 (T1/T2 depends on mu1/mu2 only), T1/T2 depends on (p, q) only through "
      "l = (1-p)/(q-p) and increases with tau; box p in [{}, {}], q in [{}, {}], tau in [{}, {}], "
      "mu1/mu2 in [1e{}, 1e{}] -> B&B on l in [{:.6g}, {:.6g}] x log10(mu1/mu2) at tau = {}: {} "
      "boxes, depth {}, max T1/T2 in {}: {}",
      box.p.first, box.p.second, box.q.first, box.q.second, box.tau.first, box.tau.second,
      box.log10_mu_ratio.first, box.log10_mu_ratio.second, l_lo, l_hi, box.tau.second, s.boxes,
      s.max_depth, fmt_range(1 + s.sup_lower, 1 + s.sup_upper), outcome_name(s.outcome));
  return r;
}

void register_certified_claims(Registry& reg) {
  reg.add({"lemma8.sqrt_bound.certified", "Lemma 8, (19)",
           "0 <= |v| - v^2 sqrt((v^2 + dv^2)/(v^4 + v^2 dv^2 + dv^4)) < 0.2576 dv for all real v",
           "tests/numeric/certify_test.cpp:Certify.Lemma8SqrtBound",
           [](const RunContext&) { return certify_lemma8_sqrt_bound(); }});
  reg.add({"lemma8.atan_bound.certified", "Lemma 8, (20)",
           "0 <= |v| - (2/pi) v atan(v/dv) < (2/pi) dv for all real v",
           "tests/numeric/certify_test.cpp:Certify.Lemma8AtanBound",
           [](const RunContext&) { return certify_lemma8_atan_bound(); }});
  reg.add({"lemma7.bound.certified", "Lemma 7, (18)",
           "0 <= |w| - w^2 sqrt((w^2+delta^2+eps^2)/((w^2+eps^2)(w^2+delta^2))) < eps delta / "
           "sqrt(eps^2+delta^2), here for eps/delta in [1e-3, 1e3], all real w",
           "tests/numeric/certify_test.cpp:Certify.Lemma7Bound",
           [](const RunContext&) { return certify_lemma7_bound(); }});
  reg.add({"remark1.t1_lt_t2.certified", "Remark 1, (8)",
           "T1 < T2, here on p in [0.05, 0.95], q in [1.05, 20], tau in [0.05, 0.95], mu1/mu2 in "
           "[1e-3, 1e3]",
           "tests/numeric/certify_test.cpp:Certify.Remark1T1BelowT2",
           [](const RunContext&) { return certify_remark1(); }});
}

}  // namespace ppfxt::numeric
