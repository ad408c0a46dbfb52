// Performance functions of Section III.A, the funnel K_l(t) < e1 < K_u(t):
//   (21)/(22) exp:  K(t) = A (Ts - t)/Ts exp(1 - Ts/(Ts - t)) + K_inf
//   (23)/(24) sech: K(t) = A / c1 sech(a t/(Ts - t) + b) + K_inf,       c1 = 2e^b/(e^(2b)+1)
//   (25)/(26) csch: K(t) = A / c2 csch(a t/(Ts - t) + b) + K_inf,       c2 = 2e^b/(e^(2b)-1)
//   (27)/(28) coth: K(t) = A / c3 (coth(a t/(Ts - t) + b) - 1) + K_inf, c3 = 2/(e^(2b)-1)
// for t in [0, Ts), and K(t) = K_inf for t >= Ts, with
//   lower: A = e1(0) - Delta + e_inf,         K_inf = -e_inf,     (a, b) = (a_l, b_l)
//   upper: A = e1(0) + Delta_bar - ebar_inf,  K_inf = ebar_inf,   (a, b) = (a_u, b_u)
// As printed, (28) (coth, upper) uses a_l, b_l inside coth while its c_3u uses b_u; the
// default here is the corrected (a_u, b_u); PfSide::as_printed reproduces the printed formula.
// Templates over T (double, mp50, GiNaC::ex). The *_pre functions are the t < Ts branch only.
// Preconditions (validate_pf): Ts > 0, Delta > 0, Delta_bar > 0, e_inf > 0, ebar_inf > 0 and
// a_l, b_l, a_u, b_u > 0 for the sech/csch/coth variants; throws std::invalid_argument.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

enum class PfVariant { exp, sech, csch, coth };
enum class PfSide { lower, upper };

inline std::string_view pf_name(PfVariant v) {
  switch (v) {
    case PfVariant::exp:
      return "exp";
    case PfVariant::sech:
      return "sech";
    case PfVariant::csch:
      return "csch";
    case PfVariant::coth:
      return "coth";
  }
  return "?";
}

/// Parameters of (21)-(28). Field names follow the generated C API (DESIGN.md section 5).
template <class T>
struct PfParams {
  T e0;       ///< e1(0), the initial tracking error [rad], any real (21)
  T delta_l;  ///< Delta > 0, lower initial margin [rad] (21)
  T delta_u;  ///< Delta_bar > 0, upper initial margin [rad] (22)
  T einf_l;   ///< e_inf > 0, lower steady-state bound, K_l -> -e_inf [rad] (21)
  T einf_u;   ///< ebar_inf > 0, upper steady-state bound, K_u -> ebar_inf [rad] (22)
  T Ts;       ///< Ts > 0, prescribed settling time [s] (21)
  T a_l;      ///< a_l > 0, time-scale of the lower sech/csch/coth PF [1] (23)
  T b_l;      ///< b_l > 0, offset of the lower sech/csch/coth PF [1] (23)
  T a_u;      ///< a_u > 0, time-scale of the upper PF [1] (24)
  T b_u;      ///< b_u > 0, offset of the upper PF [1] (24)
};

inline void validate_pf(const PfParams<double>& p, PfVariant v) {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
  };
  need(p.Ts > 0, "Ts must be > 0 per (21)");
  need(p.delta_l > 0, "delta_l (Delta) must be > 0 per (21)");
  need(p.delta_u > 0, "delta_u (Delta_bar) must be > 0 per (22)");
  need(p.einf_l > 0, "einf_l (e_inf) must be > 0 per (21)");
  need(p.einf_u > 0, "einf_u (ebar_inf) must be > 0 per (22)");
  if (v != PfVariant::exp) {
    need(p.a_l > 0, "a_l must be > 0 per (28)");
    need(p.b_l > 0, "b_l must be > 0 per (28)");
    need(p.a_u > 0, "a_u must be > 0 per (28)");
    need(p.b_u > 0, "b_u must be > 0 per (28)");
  }
}

/// The normalising constants c_1l..c_3u of (23)-(28) as printed (functions of b).
template <class T>
T pf_constant(PfVariant v, const T& b) {
  switch (v) {
    case PfVariant::exp:
      return T(1);
    case PfVariant::sech:
      return T(2) * exp(b) / (exp(T(2) * b) + T(1));
    case PfVariant::csch:
      return T(2) * exp(b) / (exp(T(2) * b) - T(1));
    case PfVariant::coth:
      return T(2) / (exp(T(2) * b) - T(1));
  }
  throw std::invalid_argument("unknown PF variant");
}

/// The decaying shape g(t), t in [0, Ts): g(0) = 1 after division by the constant, g -> 0 at Ts.
/// (a, b) are the variant's parameters; for coth, `b_shape` may differ from `b_const` only in the
/// as-printed (28).
template <class T>
T pf_shape_pre(PfVariant v, const T& t, const T& Ts, const T& a, const T& b_shape,
               const T& b_const) {
  switch (v) {
    case PfVariant::exp:
      return (Ts - t) / Ts * exp(T(1) - Ts / (Ts - t));
    case PfVariant::sech:
      return T(1) / cosh(a * t / (Ts - t) + b_shape) / pf_constant(v, b_const);
    case PfVariant::csch:
      return T(1) / sinh(a * t / (Ts - t) + b_shape) / pf_constant(v, b_const);
    case PfVariant::coth:
      if constexpr (std::is_floating_point_v<T> || boost::multiprecision::is_number<T>::value) {
        // Floating types: coth(x) - 1 = 2/(e^(2x) - 1). cosh(x)/sinh(x) - 1 is inf/inf = NaN in
        // double once cosh overflows (x > 710, reached as t -> Ts) and cancels for large x; this
        // form tends to 0 instead and is the expression of c3 = 2/(e^(2b) - 1), so g(0) = 1.
        return T(2) / (exp(T(2) * (a * t / (Ts - t) + b_shape)) - T(1)) / pf_constant(v, b_const);
      } else {
        // Symbolic (GiNaC) and ball types: the printed form (27)/(28); symbolic/ derives
        // eta1, eta2 from it and Arb does not overflow.
        return (cosh(a * t / (Ts - t) + b_shape) / sinh(a * t / (Ts - t) + b_shape) - T(1)) /
               pf_constant(v, b_const);
      }
  }
  throw std::invalid_argument("unknown PF variant");
}

/// K_l(t) or K_u(t) on [0, Ts), (21)-(28). `as_printed` only changes the upper coth PF (28).
template <class T>
T pf_pre(PfVariant v, PfSide side, const T& t, const PfParams<T>& p, bool as_printed = false) {
  if (side == PfSide::lower) {
    const T A = p.e0 - p.delta_l + p.einf_l;
    return A * pf_shape_pre(v, t, p.Ts, p.a_l, p.b_l, p.b_l) - p.einf_l;
  }
  const T A = p.e0 + p.delta_u - p.einf_u;
  const bool misprint = as_printed && v == PfVariant::coth;
  const T& a = misprint ? p.a_l : p.a_u;
  const T& b = misprint ? p.b_l : p.b_u;
  return A * pf_shape_pre(v, t, p.Ts, a, b, p.b_u) + p.einf_u;
}

/// K_l(t) or K_u(t) for all t >= 0 (numeric types only: the branch at Ts is a comparison).
template <class T>
T pf(PfVariant v, PfSide side, const T& t, const PfParams<T>& p, bool as_printed = false) {
  if (!(t < p.Ts)) return side == PfSide::lower ? -p.einf_l : p.einf_u;
  return pf_pre(v, side, t, p, as_printed);
}

}  // namespace ppfxt::lemmas
