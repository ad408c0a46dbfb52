// Remark 1, (8) against (5): where T1 and T2 come close, and the margin ln(T2/T1) computed
// without cancellation.
//
// Analysis. Write J(c1, c2) = int_0^inf dV / (c1 V^p + c2 V^q) (Proposition 1 of [fixed]; each
// entry of (5) is such an integral: T7 = J(mu1, tau mu2), T6 = J(tau mu1, mu2)) and
// S(c1, c2) = 1/(c1 (1-p)) + 1/(c2 (q-1)), the classical split of J at V = 1
// (int_0^1 dV/(c1 V^p) + int_1^inf dV/(c2 V^q)), so J < S strictly and T2 = S(tau mu1, tau mu2)
// = S(mu1, mu2)/tau. With l = (1-p)/(q-p) and rho = mu1/mu2, J scales as
//   J(tau mu1, mu2) = J(mu1, mu2) tau^(l-1),  J(mu1, tau mu2) = J(mu1, mu2) tau^(-l),
// hence, exactly,
//   T2/T1 = min(T2/T6, T2/T7) = R * tau^(-min(l, 1-l)),   R = S(mu1, mu2) / J(mu1, mu2),
//   ln R  = [ln(1 + l (rho - 1)) - l ln rho] + [ln(sin(pi l)/(pi l)) - ln(1 - l)]
//         =        term1 (>= 0, AM-GM)       +        term2 (> 0)
// (using (q-p)/(1-p) = 1/l and (q-p)/(q-1) = 1/(1-l); term2 is symmetric under l <-> 1-l, so it
// is evaluated at m = min(l, 1-l)). Every one of the three parts of
//   ln(T2/T1) = term1 + term2 + min(l, 1-l) (-ln tau)
// is >= 0, and term2 >= 0.48 m > 0: T1 < T2 holds strictly on the whole domain, and the
// infimum of T2/T1 is 1, approached only when all three parts vanish together:
//   m = min(l, 1-l) -> 0, i.e. (1-p)/(q-1) -> 0 (p -> 1 faster than q -> 1, or q large) or
//   (q-1)/(1-p) -> 0 (q -> 1 faster than p -> 1); then term2 ~ m and the tau part ~ m (-ln tau);
//   term1 -> 0 needs l (rho - 1 - ln rho) -> 0 (rho near 1 unless l is tiny).
// So T2/T1 - 1 ~ m (1 + ln(1/tau)) + l (rho - 1 - ln rho) near the edge; samples are placed
// there (numeric/claims/settling_samplers.cpp, "tight" stratum) and every margin below the
// near-miss threshold is rechecked at 50 digits.
//
// Numerics: term1 is symmetric, term1(l, rho) = term1(1-l, 1/rho), and is evaluated with the
// small weight m and r = rho or 1/rho: ln(1 + m (r-1)) - m ln r. It is a difference of two small
// numbers only when m (r - 1) is small, and its absolute error eps m (|r - 1| + |ln r|) is then
// within a few eps of the total, which is at least term1 + 0.48 m; term2 uses the series ln(sin x /
// x) = -x^2/6 - x^4/180 - x^6/2835 for small x (no 1 - 1 cancellation). Nothing overflows: only
// logarithms of the inputs appear. Preconditions: lemmas::validate(s). Noexcept and allocation-free
// for double.
#pragma once

#include <boost/math/special_functions/log1p.hpp>
#include <cmath>
#include <limits>

#include "lemmas/lemma1.hpp"
#include "lemmas/remark1.hpp"
#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::numeric {

namespace detail {
template <class T>
T log1p_any(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    return std::log1p(x);
  } else {
    return boost::math::log1p(x);
  }
}
}  // namespace detail

/// Below x = (6300 eps)^(1/6) the series of ln(sin x / x) is used: its first omitted term,
/// x^8 / 37800, is then below eps x^2/6 (0.0106 for double, 3e-8 for mp50); above it the
/// direct form loses no more than eps absolute, which is below eps of the total there.
template <class T>
T log_sinc_series_below() {
  using std::pow;
  return pow(T(6300) * std::numeric_limits<T>::epsilon(), T(1) / T(6));
}

/// ln(sin x / x) for 0 < x <= pi/2.
template <class T>
T log_sinc(const T& x) {
  using std::log, std::sin;
  static const T series_below = log_sinc_series_below<T>();
  if (x < series_below) {
    const T x2 = x * x;
    return -x2 * (T(1) / T(6) + x2 * (T(1) / T(180) + x2 / T(2835)));
  }
  return log(sin(x) / x);
}

/// The three non-negative parts of ln(T2/T1) (see the file comment).
template <class T>
struct Remark1LogRatio {
  T term1;        ///< ln(1 + l (rho-1)) - l ln rho, rho = mu1/mu2 (>= 0 by AM-GM; not clamped)
  T term2;        ///< ln(sin(pi m)/(pi m)) - ln(1 - m), m = min(l, 1-l)
  T tau_part;     ///< m (-ln tau)
  T term1_terms;  ///< |ln(1 + m(r-1))| + |m ln r|: the size of what term1 is the difference of
  T total() const { return term1 + term2 + tau_part; }
};

/// ln(T2/T1), T1 of (5), T2 of (8), in the stable form.
template <class T>
Remark1LogRatio<T> remark1_log_ratio(const lemmas::SettlingParams<T>& s) {
  using std::log;
  const T l = lemmas::reflection_l(s.p, s.q);
  // 1 - l = (q-1)/(q-p) computed directly (no cancellation for l -> 1).
  const T one_minus_l = (s.q - T(1)) / (s.q - s.p);
  const T m = l < one_minus_l ? l : one_minus_l;
  // term1 is symmetric: term1(l, rho) = term1(1-l, 1/rho) (factor rho out of (1-l) + l rho), so
  // it is always evaluated with the small weight m: ln(1 + m (r-1)) - m ln r, r = rho or 1/rho.
  const T rho = l < one_minus_l ? T(s.mu1 / s.mu2) : T(s.mu2 / s.mu1);
  Remark1LogRatio<T> r;
  const T head = detail::log1p_any(T(m * (rho - T(1)))), tail = m * log(rho);
  r.term1 = head - tail;
  r.term1_terms = abs(head) + abs(tail);
  r.term2 = log_sinc(T(lemmas::pi<T>() * m)) - detail::log1p_any(T(-m));
  r.tau_part = -m * log(s.tau);
  return r;
}

/// ln(T2/T1) from the printed formulas (5) and (8), for the 50-digit recheck.
template <class T>
T remark1_log_ratio_printed(const lemmas::SettlingParams<T>& s) {
  using std::log;
  return log(lemmas::settling_time_classical(s)) - log(lemmas::settling_time_lemma1(s));
}

}  // namespace ppfxt::numeric
