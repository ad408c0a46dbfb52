// T_exact = int_{V_res}^{V0} dV / (mu1 V^p + mu2 V^q - mu3), V_res = min{R6, R7} of (4).
//
// Formulation (no cancellation, no overflow, no slow tail):
//   * Logarithmic variable x = ln(V / V_res) >= 0. Then dT/dx = V / g(V) = 1 / G(x) with
//       G(x) = gg e^{-x} + a e^{-x} expm1(p x) + b e^{-x} expm1(q x),
//     a = mu1 V_res^(p-1), b = mu2 V_res^(q-1), gg = g(V_res) / V_res: three non-negative terms,
//     so G is evaluated without the cancellation of mu1 V^p + mu2 V^q - mu3 near the equilibrium.
//   * g(V_res) is taken from its exact form, not by subtraction: at V_res = R6,
//     g = mu3 tau/(1-tau) + mu2 R6^q; at V_res = R7, g = mu1 R7^p + mu3 tau/(1-tau).
//   * Everything is carried as logarithms (ln V_res, ln a, ln b, ln gg): V_res itself is never
//     formed, so R6 = (mu3/((1-tau) mu1))^(1/p) may lie far outside the double range (p -> 0).
//   * Shape of 1/G: G'(x) = e^{-x} phi(x), phi(x) = m - (1-p) a e^{px} + (q-1) b e^{qx},
//     m = mu3 / V_res > 0. phi' changes sign once, so phi has at most two zeros x1 < x2 and 1/G
//     is: decreasing from x = 0 (a layer of width delta = gg/(p a + q b) when V_res is close to
//     the equilibrium, e.g. tau -> 0), then increasing up to its peak x2 (the crossover of the two
//     power terms; growth rate <= 1-p), then decreasing (rate -> q-1 as x -> inf).
//   * Each monotone segment is split geometrically (ratio 4) from its maximum, starting at the
//     local scale (delta, 1/(q-p)); each piece by tanh-sinh. The final infinite piece is rescaled
//     by 1/(q-1) (the e^{-(q-1) x} tail, which is what becomes slow for q -> 1) and done by
//     exp-sinh. Finite segments stop early once f(end of piece) * (rest of segment) is below
//     kNegligibleRel of the sum (f is monotone on the segment, so that bounds the rest).
// The breakpoints x1, x2 are found in double (they only steer the splitting; any value gives
// the same integral, so the mp50 version uses them too).
#include "numeric/proof/settling_truth.hpp"

#include <algorithm>
#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/special_functions/expm1.hpp>
#include <boost/math/special_functions/log1p.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "lemmas/power_integral.hpp"

namespace ppfxt::numeric {
namespace {

using std::exp;
using std::isfinite;
using std::log;
using std::sqrt;

template <class T>
T expm1_of(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    return std::expm1(x);
  } else {
    return boost::math::expm1(x);
  }
}
template <class T>
T log1p_of(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    return std::log1p(x);
  } else {
    return boost::math::log1p(x);
  }
}

/// ln(e^u + e^v) without overflow.
template <class T>
T log_add_exp(const T& u, const T& v) {
  const T hi = u < v ? v : u, lo = u < v ? u : v;
  return hi + log1p_of(T(exp(lo - hi)));
}

/// Above this k x the form (k-1) x + ln(1 - e^{-kx}) of ln(e^{-x} expm1(kx)) is used, below it
/// -x + ln(expm1(kx)); both are accurate on their side (0.5 keeps 1 - e^{-kx} >= 0.39).
constexpr double kExpm1Switch = 0.5;

/// ln(e^{-x} expm1(k x)) for x > 0, k > 0.
template <class T>
T log_damped_expm1(const T& k, const T& x) {
  const T kx = k * x;
  if (kx > T(kExpm1Switch)) return (k - T(1)) * x + log1p_of(T(-exp(-kx)));
  return -x + log(expm1_of(kx));
}

/// The comparison system in the logarithmic variable, all coefficients as logarithms.
template <class T>
struct LogSystem {
  T p, q;
  T log_vres;  ///< ln V_res
  T la, lb;    ///< ln a, ln b (a = mu1 V_res^(p-1), b = mu2 V_res^(q-1))
  T lg;        ///< ln gg, gg = g(V_res) / V_res > 0
  T lm;        ///< ln m, m = mu3 / V_res

  /// G(x) = V/g(V) reciprocal, x = ln(V/V_res) >= 0.
  T G(const T& x) const {
    if (!(x > T(0))) return exp(lg);
    return exp(lg - x) + exp(la + log_damped_expm1(p, x)) + exp(lb + log_damped_expm1(q, x));
  }
};

template <class T>
LogSystem<T> make_log_system(const lemmas::SettlingParams<T>& s) {
  const T lmu1 = log(s.mu1), lmu2 = log(s.mu2), lmu3 = log(s.mu3);
  const T l1mt = log1p_of(T(-s.tau));        // ln(1 - tau)
  const T lpert = lmu3 + log(s.tau) - l1mt;  // ln(mu3 tau / (1 - tau))
  const T l6 = (lmu3 - l1mt - lmu1) / s.p;   // ln R6
  const T l7 = (lmu3 - l1mt - lmu2) / s.q;   // ln R7
  LogSystem<T> sys{s.p, s.q, T(0), T(0), T(0), T(0), T(0)};
  if (!(l7 < l6)) {  // V_res = R6: mu1 R6^p = mu3/(1-tau) exactly
    sys.log_vres = l6;
    sys.la = lmu3 - l1mt - l6;
    sys.lb = lmu2 + (s.q - T(1)) * l6;
    sys.lg = log_add_exp(lpert, T(lmu2 + s.q * l6)) - l6;
  } else {  // V_res = R7: mu2 R7^q = mu3/(1-tau) exactly
    sys.log_vres = l7;
    sys.la = lmu1 + (s.p - T(1)) * l7;
    sys.lb = lmu3 - l1mt - l7;
    sys.lg = log_add_exp(T(lmu1 + s.p * l7), lpert) - l7;
  }
  sys.lm = lmu3 - sys.log_vres;
  return sys;
}

/// Width growth of the geometric pieces.
constexpr double kPieceRatio = 4;
/// The infinite segment switches to exp-sinh once the pieces reach this many tail scales.
constexpr double kTailSwitchScales = 16;

/// sign of phi(x) = m + (q-1) b e^{qx} - (1-p) a e^{px}, via logarithms: > 0 iff 1/G decreases.
double phi_sign_log(const LogSystem<double>& d, double x) {
  return log_add_exp(d.lm, std::log(d.q - 1) + d.lb + d.q * x) -
         (std::log1p(-d.p) + d.la + d.p * x);
}

/// Root of phi in (lo, hi) where phi_sign_log changes sign; a few digits suffice (breakpoint).
double bisect_phi(const LogSystem<double>& d, double lo, double hi) {
  const bool lo_positive = phi_sign_log(d, lo) > 0;
  for (int it = 0; it < 200 && hi - lo > 1e-6 * (1 + std::abs(lo)); ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((phi_sign_log(d, mid) > 0) == lo_positive) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/// ln of (q-term) - ln of (the other two terms of G): increasing in x.
double knee_gap(const LogSystem<double>& d, double x) {
  return d.lb + log_damped_expm1(d.q, x) - log_add_exp(d.lg - x, d.la + log_damped_expm1(d.p, x));
}

/// Where 1/G, decreasing from x = 0 without a peak, turns from its slow decline (the mu3 and p
/// terms) into the e^{-(q-1) x} fall: the root of knee_gap; -1 if that happens within the first
/// kTailSwitchScales tail scales anyway.
double knee_of(const LogSystem<double>& d, double start) {
  double hi = start;
  for (int it = 0; it < 2000 && !(knee_gap(d, hi) > 0); ++it) hi *= 2;
  double lo = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-6 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (knee_gap(d, mid) > 0 ? hi : lo) = mid;
  }
  return hi;
}

/// A monotone stretch of 1/G: [lo, hi] with its maximum at `lo` (peak_at_lo) or at `hi`;
/// `first` is the width of the first piece next to the maximum, `tail_scale` the e-folding
/// length of the decay far from it (used for the infinite piece).
template <class T>
struct Segment {
  T lo, hi;  ///< hi may be +infinity
  bool peak_at_lo;
  double first;
  double tail_scale;
};

/// Where 1/G changes monotonicity (double hints; see the file comment), and its local scales.
struct Shape {
  double x1 = -1;    ///< valley (end of the residual layer); < 0: absent
  double x2 = -1;    ///< peak; < 0: absent (1/G decreasing from x = 0)
  double knee = -1;  ///< without a peak: where the q-term overtakes the rest; < 0: absent
  double delta;      ///< width of the layer at x = 0
  double peak_width, rise_scale, tail_scale;
};

Shape shape_of(const LogSystem<double>& d) {
  const double p = d.p, q = d.q;
  Shape sh;
  sh.peak_width = 1.0 / (q - p);
  sh.rise_scale = 1.0 / (1 - p);
  sh.tail_scale = 1.0 / (q - 1);
  // delta = gg / (p a + q b).
  sh.delta = std::exp(d.lg - log_add_exp(std::log(p) + d.la, std::log(q) + d.lb));
  // Turning point of phi (phi' = 0).
  const double xt =
      (std::log(p) + std::log1p(-p) + d.la - std::log(q) - std::log(q - 1) - d.lb) / (q - p);
  const bool phi0_positive = phi_sign_log(d, 0) > 0;
  auto find_x2 = [&](double from) {
    double h = sh.peak_width;
    for (int it = 0; it < 2000 && !(phi_sign_log(d, from + h) > 0); ++it) h *= 2;
    return bisect_phi(d, from, from + h);
  };
  if (!(xt > 0)) {
    if (!phi0_positive) sh.x2 = find_x2(0);
  } else if (!(phi_sign_log(d, xt) > 0)) {
    sh.x2 = find_x2(xt);
    if (phi0_positive) sh.x1 = bisect_phi(d, 0, xt);
  }
  if (sh.x2 < 0) sh.knee = knee_of(d, sh.peak_width);
  return sh;
}

/// Splits [0, X0] into monotone segments of 1/G.
template <class T>
std::vector<Segment<T>> segments_for(const Shape& sh, const T& X0) {
  const T inf = std::numeric_limits<T>::infinity();
  std::vector<Segment<T>> out;
  auto add = [&](const T& lo, const T& hi_in, bool peak_lo, double first, double tscale) {
    const T hi = hi_in < X0 ? hi_in : X0;
    if (!(hi > lo)) return;
    out.push_back({lo, hi, peak_lo, first, tscale});
  };
  if (sh.x2 < 0 && !(sh.knee > kTailSwitchScales * sh.tail_scale)) {
    // decreasing from the residual level on, the q-term dominating early
    add(T(0), inf, true, std::min(sh.delta, sh.peak_width), sh.tail_scale);
  } else if (sh.x2 < 0) {
    // decreasing from the residual level on: slow decline up to the knee, then the fall
    add(T(0), T(sh.knee), true, std::min(sh.delta, sh.peak_width), sh.rise_scale);
    add(T(sh.knee), inf, true, sh.peak_width, sh.tail_scale);
  } else if (sh.x1 < 0) {  // increasing to the peak, then decreasing
    add(T(0), T(sh.x2), false, sh.peak_width, sh.rise_scale);
    add(T(sh.x2), inf, true, sh.peak_width, sh.tail_scale);
  } else {  // layer, valley at x1, peak at x2, tail
    add(T(0), T(sh.x1), true, std::min(sh.delta, sh.peak_width), sh.rise_scale);
    add(T(sh.x1), T(sh.x2), false, sh.peak_width, sh.rise_scale);
    add(T(sh.x2), inf, true, sh.peak_width, sh.tail_scale);
  }
  return out;
}

/// Relative size below which the rest of a monotone finite segment is dropped: a thousandth of
/// the epsilon of T, far below the 1e-10 target (double) and the 50-digit rechecks (mp50).
template <class T>
T negligible_rel() {
  return std::numeric_limits<T>::epsilon() * T(1e-3);
}

/// Accept the sum when the summed error estimates are within this factor of the requested
/// tolerance times the L1 norm. tanh-sinh's estimate is the last level difference, far larger
/// than the error left (after convergence the error is about the square of the estimate); the
/// accuracy actually reached is measured by tests/numeric/proof/settling_truth_test.cpp.
constexpr double kQuadErrorSlack = 16;
/// Safety stop on the number of geometric pieces of one segment (ratio 4: 4000 pieces span
/// more than any double range).
constexpr int kMaxPieces = 4000;

/// The error the sum must be shown to be below (relative to its L1 norm): sqrt(epsilon of T).
template <class T>
T quad_tolerance() {
  return sqrt(std::numeric_limits<T>::epsilon());
}

template <class T>
struct Accumulator {
  T sum = T(0);
  T err = T(0);  ///< sum of the absolute error estimates
  T l1 = T(0);
};

template <class T, class F>
void tanh_sinh_piece(const F& f, const T& a, const T& b, Accumulator<T>& acc) {
  // integrate() is not const in Boost 1.74 (abscissas grow lazily): one integrator per thread.
  thread_local boost::math::quadrature::tanh_sinh<T> integrator;
  T err(0), l1(0);
  const T v = integrator.integrate(f, a, b, quad_tolerance<T>(), &err, &l1);
  acc.sum += v;
  // Boost 1.74 reports the error of a finite-interval tanh-sinh in the units of the reference
  // interval [-1, 1] (its L1 is scaled, its error is not): scale it by the half-width.
  acc.err += err * (b - a) / T(2);
  acc.l1 += l1;
}

template <class T, class F>
void exp_sinh_piece(const F& f, Accumulator<T>& acc) {
  thread_local boost::math::quadrature::exp_sinh<T> integrator;
  T err(0), l1(0);
  const T v = integrator.integrate(f, T(0), std::numeric_limits<T>::infinity(), quad_tolerance<T>(),
                                   &err, &l1);
  acc.sum += v;
  acc.err += err;
  acc.l1 += l1;
}

/// Integrates 1/G over one segment, pieces growing away from the segment's maximum.
template <class T>
void integrate_segment(const LogSystem<T>& sys, const Segment<T>& seg, Accumulator<T>& acc) {
  const T origin = seg.peak_at_lo ? seg.lo : seg.hi;
  const T dir = seg.peak_at_lo ? T(1) : T(-1);
  const bool infinite = !isfinite(static_cast<double>(seg.hi));
  const T length = infinite ? seg.hi : T(seg.hi - seg.lo);
  auto f_at = [&](const T& t) { return T(1) / sys.G(T(origin + dir * t)); };
  T t0(0);
  T w(seg.first);
  if (!(w > T(0)) || w > length) w = length;
  for (int piece = 0; piece < kMaxPieces; ++piece) {
    if (infinite && t0 >= T(kTailSwitchScales * seg.tail_scale)) {
      const T scale(seg.tail_scale);
      auto g = [&](const T& u) { return scale * f_at(T(t0 + scale * u)); };
      exp_sinh_piece<T>(g, acc);
      return;
    }
    const T t1 = t0 + w < length ? T(t0 + w) : length;
    tanh_sinh_piece<T>(f_at, t0, t1, acc);
    if (!(t1 < length)) return;
    if (!infinite && f_at(t1) * T(length - t1) < negligible_rel<T>() * acc.sum) return;
    t0 = t1;
    w = T(kPieceRatio - 1) * t1;
  }
  throw std::domain_error("settling_time_exact: too many quadrature pieces");
}

template <class T>
Accumulator<T> settling_time_exact_impl(const lemmas::SettlingParams<T>& s, const T& V0) {
  lemmas::validate(s);
  if (!(s.mu3 > T(0))) {
    throw std::invalid_argument("mu3 must satisfy 0 < mu3 < inf per (3) for T_exact");
  }
  if (!(V0 > T(0))) throw std::invalid_argument("V0 must satisfy V0 > 0 for T_exact");
  const LogSystem<T> sys = make_log_system(s);
  const T X0 = isfinite(static_cast<double>(V0)) ? T(log(V0) - sys.log_vres)
                                                 : T(std::numeric_limits<T>::infinity());
  if (!(X0 > T(0))) return Accumulator<T>{};
  const LogSystem<double> d{static_cast<double>(sys.p),        static_cast<double>(sys.q),
                            static_cast<double>(sys.log_vres), static_cast<double>(sys.la),
                            static_cast<double>(sys.lb),       static_cast<double>(sys.lg),
                            static_cast<double>(sys.lm)};
  Accumulator<T> acc;
  for (const Segment<T>& seg : segments_for<T>(shape_of(d), X0)) integrate_segment(sys, seg, acc);
  if (!(acc.err <= T(kQuadErrorSlack) * quad_tolerance<T>() * acc.l1) ||
      !isfinite(static_cast<double>(acc.sum))) {
    throw std::domain_error("settling_time_exact: quadrature did not reach its tolerance (p=" +
                            std::to_string(static_cast<double>(s.p)) +
                            ", q=" + std::to_string(static_cast<double>(s.q)) +
                            ", tau=" + std::to_string(static_cast<double>(s.tau)) + ")");
  }
  return acc;
}

/// Largest magnitude of the logarithms whose differences form the integrand. The integrand's
/// relative rounding error is about epsilon times this (the exponents la + (p-1) x etc. are
/// differences of such numbers; x itself only enters multiplied by the rates 1-p, q-1, 1, whose
/// products stay moderate where the integrand is not negligible): above
/// kMaxLogMagnitudeDouble (error ~ 2e-11 at most, a fifth of kSettlingTruthRelTol) the double
/// evaluation hands over to mp50.
/// This happens when V_res = exp(ln V_res) is far outside the double range (p -> 0 with
/// mu3/mu1 away from 1, e.g. V_res = exp(-4e10)) or for q ~ 1e5 and beyond.
constexpr double kMaxLogMagnitudeDouble = 1e5;

double log_magnitude(const lemmas::SettlingParams<double>& s) {
  const LogSystem<double> d = make_log_system(s);
  return std::max(
      {std::abs(d.la), std::abs(d.lb), std::abs(d.lg), std::abs(d.lm), std::abs(d.log_vres)});
}

}  // namespace

double settling_time_exact(const lemmas::SettlingParams<double>& s, double V0) {
  lemmas::validate(s);
  if (s.mu3 > 0 && V0 > 0 && log_magnitude(s) > kMaxLogMagnitudeDouble) {
    return static_cast<double>(
        settling_time_exact_impl<mp50>(lemmas::convert<mp50>(s), mp50(V0)).sum);
  }
  return settling_time_exact_impl<double>(s, V0).sum;
}

mp50 settling_time_exact(const lemmas::SettlingParams<mp50>& s, const mp50& V0) {
  return settling_time_exact_impl<mp50>(s, V0).sum;
}

namespace {

/// The Beta tail is taken in closed form from this far above max(s_res, 0): there
/// rho <= 2 e^{-kTailOffset} and the rest falls at rate >= 1.
constexpr double kTailOffset = 8;
/// Ratio of the end points of the logarithmic pieces (e^8: a piece spans 8 units of ln t).
constexpr double kStretchRatio = 2980.9579870417283;
/// Safety stop on the pieces of one stretch: ratio e^8 spans 1e600 in about 175 pieces.
constexpr int kMaxStretchPieces = 400;

using boost::math::expm1;
using boost::math::log1p;

/// Below this exponent e^x is negligible next to the absolute precision any logarithm here
/// needs (e^-140 < 1e-60), and is not formed: exp of a huge negative argument is slow at 50
/// digits.
constexpr double kDropExp = -140;
/// Below this logarithm the integrand is dropped (values from V >= 1e-300 have logarithms above
/// -2000; this far below them nothing can contribute at 50 digits).
constexpr double kDropLead = -1e4;

/// ln(1 + e^x) without overflow.
mp50 softplus(const mp50& x) {
  if (x > 0) return x + (-x < kDropExp ? mp50(0) : mp50(log1p(mp50(exp(-x)))));
  return x < kDropExp ? mp50(0) : mp50(log1p(mp50(exp(x))));
}

/// e^{-x} for x >= 0, 0 where negligible.
mp50 exp_neg(const mp50& x) { return -x < kDropExp ? mp50(0) : mp50(exp(-x)); }

/// 1 - e^{-x} for x >= 0 without cancellation.
mp50 one_minus_exp_neg(const mp50& x) { return x < 1 ? mp50(-expm1(mp50(-x))) : 1 - exp_neg(x); }

struct BetaSystem {
  mp50 l, m, kappa;
  mp50 s_res;
  mp50 log_rho_r, one_minus_rho_r, rho_r;
  mp50 log_sigma_r, softplus_res;

  /// psi at s = s_res + d (d >= 0): kappa d + ln((1 + e^s)/(1 + e^{s_res})), the second term
  /// as log1p(expm1(d) sigma_r) near s_res and as a difference of softplus beyond (s_res may be
  /// ~1e600: s_res + d would lose s there).
  mp50 psi(const mp50& s, const mp50& d) const {
    const mp50 grow =
        d > 1 ? mp50(softplus(s) - softplus_res) : mp50(log1p(mp50(expm1(d) * exp(log_sigma_r))));
    return kappa * d + grow;
  }
  /// The integrand at s = s_res + d (both given: each is exact where it matters).
  mp50 h(const mp50& s, const mp50& d) const {
    const mp50 lead = s > 0 ? mp50(-m * s - softplus(mp50(-s))) : mp50(l * s - softplus(s));
    if (lead < kDropLead) return mp50(0);
    const mp50 one_minus_rho = one_minus_rho_r + rho_r * one_minus_exp_neg(psi(s, d));
    return exp(lead) / one_minus_rho;
  }
  /// rho(s) / (1 - rho(s)) times the Beta integrand: the part beyond the closed-form tail.
  mp50 h_rest(const mp50& s, const mp50& d) const {
    const mp50 ps = psi(s, d);
    const mp50 lead = -m * s - softplus(mp50(-s));
    if (lead - ps < kDropLead) return mp50(0);
    const mp50 rho = rho_r * exp_neg(ps);
    const mp50 one_minus_rho = one_minus_rho_r + rho_r * one_minus_exp_neg(ps);
    return exp(lead) * rho / one_minus_rho;
  }
};

struct Sum50 {
  mp50 sum = 0, err = 0, l1 = 0;
};

template <class F>
void tanh_sinh50(const F& f, Sum50& acc) {
  thread_local boost::math::quadrature::tanh_sinh<mp50> integrator;
  mp50 err(0), l1(0);
  const mp50 v = integrator.integrate(f, mp50(0), mp50(1), quad_tolerance<mp50>(), &err, &l1);
  acc.sum += v;
  acc.err += err;
  acc.l1 += l1;
}

/// Integrates g(t), t in [0, length]: the first piece [0, first] linearly, then pieces
/// [t, kStretchRatio t] in the logarithmic variable v = ln t (g varies on the scale of t there:
/// the layer, e^{l s}, rho's e^{-kappa d} and the 1/(1+e^s) crossover all do), each mapped onto
/// [0, 1] for tanh-sinh.
template <class G>
void stretch(const G& g, const mp50& length, const mp50& first, Sum50& acc) {
  if (!(length > 0)) return;
  const mp50 t_first = first > 0 && first < length ? first : length;
  tanh_sinh50([&](const mp50& u) { return t_first * g(mp50(t_first * u)); }, acc);
  mp50 t0 = t_first;
  const mp50 log_ratio = log(mp50(kStretchRatio));
  for (int piece = 0; piece < kMaxStretchPieces; ++piece) {
    if (!(t0 < length)) return;
    const mp50 span = t0 * kStretchRatio < length ? log_ratio : mp50(log(length / t0));
    const mp50 base = t0;
    tanh_sinh50(
        [&](const mp50& u) {
          const mp50 t = base * exp(span * u);
          return span * t * g(t);
        },
        acc);
    t0 = t0 * kStretchRatio < length ? mp50(t0 * kStretchRatio) : length;
  }
  throw std::domain_error("settling_time_exact_log: too many quadrature pieces");
}

}  // namespace

SettlingTimeEstimate settling_time_exact_log(const SettlingLogParams& s,
                                             const std::optional<mp50>& log_V0) {
  const mp50 q_minus_p = s.one_minus_p + s.q_minus_1;
  const mp50 q = 1 + s.q_minus_1;
  BetaSystem b;
  b.l = s.one_minus_p / q_minus_p;
  b.m = s.q_minus_1 / q_minus_p;
  b.kappa = s.p / q_minus_p;
  // Residual level (4) and g(V_res)/f(V_res) from the exact form of the branch that is the min.
  const mp50 lpert = s.log_mu3 + s.log_tau - s.log_one_minus_tau;  // ln(mu3 tau/(1-tau))
  const mp50 lsat = s.log_mu3 - s.log_one_minus_tau;               // ln(mu3/(1-tau))
  const mp50 l6 = (lsat - s.log_mu1) / s.p;
  const mp50 l7 = (lsat - s.log_mu2) / q;
  mp50 log_vres, log_f, log_g;
  if (!(l7 < l6)) {  // V_res = R6: mu1 R6^p = mu3/(1-tau)
    log_vres = l6;
    const mp50 lq = s.log_mu2 + q * l6;
    log_f = log_add_exp(lsat, lq);
    log_g = log_add_exp(lpert, lq);
  } else {  // V_res = R7: mu2 R7^q = mu3/(1-tau)
    log_vres = l7;
    const mp50 lp = s.log_mu1 + s.p * l7;
    log_f = log_add_exp(lp, lsat);
    log_g = log_add_exp(lp, lpert);
  }
  const mp50 log_C = b.l * (s.log_mu1 - s.log_mu2) - s.log_mu1 - log(q_minus_p);
  auto s_of = [&](const mp50& log_V) { return s.log_mu2 - s.log_mu1 + q_minus_p * log_V; };
  b.s_res = s_of(log_vres);
  b.log_rho_r = s.log_mu3 - log_f;
  b.rho_r = exp(b.log_rho_r);
  b.one_minus_rho_r = exp(mp50(log_g - log_f));
  b.log_sigma_r = -softplus(mp50(-b.s_res));
  b.softplus_res = softplus(b.s_res);

  const mp50 inf = std::numeric_limits<mp50>::infinity();
  const mp50 s_end = log_V0 ? s_of(*log_V0) : inf;
  SettlingTimeEstimate out;
  if (!(s_end > b.s_res)) return out;
  const mp50 s_tail = (b.s_res > 0 ? b.s_res : mp50(0)) + kTailOffset;
  const mp50 s_fin = s_end < s_tail ? s_end : s_tail;

  Sum50 acc;
  // Layer at s_res: 1 - rho = (1 - rho_r) + rho_r psi'(0) d + ...
  const mp50 slope = b.kappa + exp(b.log_sigma_r);
  const mp50 layer = b.one_minus_rho_r / (b.rho_r * slope);
  const mp50 one(1);
  const mp50 first_res = layer < one ? layer : one;
  if (b.s_res < 0) {
    const mp50 mid = b.s_res / 2;
    const mp50 mid_c = mid < s_fin ? mid : s_fin;
    stretch([&](const mp50& t) { return b.h(mp50(b.s_res + t), t); }, mp50(mid_c - b.s_res),
            first_res, acc);
    if (s_fin > mid) {
      const mp50 zero_c = s_fin < 0 ? s_fin : mp50(0);
      // from s = zero_c backwards to mid
      stretch([&](const mp50& t) { return b.h(mp50(zero_c - t), mp50(zero_c - t - b.s_res)); },
              mp50(zero_c - mid), one, acc);
    }
    if (s_fin > 0) {
      stretch([&](const mp50& t) { return b.h(t, mp50(t - b.s_res)); }, s_fin, one, acc);
    }
  } else {
    stretch([&](const mp50& t) { return b.h(mp50(b.s_res + t), t); }, mp50(s_fin - b.s_res),
            first_res, acc);
  }
  if (!log_V0 || s_end > s_tail) {
    if (log_V0) {
      // Finite V0 beyond the tail start: the rest is smooth and falls at rate m >= 0 with
      // rho negligible after a few units; integrate it directly.
      stretch([&](const mp50& t) { return b.h(mp50(s_tail + t), mp50(s_tail + t - b.s_res)); },
              mp50(s_end - s_tail), one, acc);
    } else {
      const mp50 beta_tail = exp(lemmas::power_integral_log_J(b.m, b.l, mp50(-s_tail)));
      acc.sum += beta_tail;
      acc.l1 += beta_tail;
      acc.err += beta_tail * std::numeric_limits<mp50>::epsilon() * 16;
      thread_local boost::math::quadrature::exp_sinh<mp50> tail_integrator;
      mp50 err(0), l1(0);
      const mp50 v = tail_integrator.integrate(
          [&](const mp50& u) { return b.h_rest(mp50(s_tail + u), mp50(s_tail + u - b.s_res)); },
          mp50(0), inf, quad_tolerance<mp50>(), &err, &l1);
      acc.sum += v;
      acc.err += err;
      acc.l1 += l1;
    }
  }
  if (!(acc.err <= mp50(kQuadErrorSlack) * quad_tolerance<mp50>() * acc.l1) || !(acc.sum > 0)) {
    throw std::domain_error("settling_time_exact_log: quadrature did not reach its tolerance");
  }
  const mp50 C = exp(log_C);
  out.value = C * acc.sum;
  out.error = C * acc.err;
  return out;
}

}  // namespace ppfxt::numeric
