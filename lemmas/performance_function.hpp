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
// The parameters (PfParams) are the list PPFXT_PF_PARAMETERS of lemmas/parameter_list.hpp.
// Preconditions (validate_pf): Ts > 0, Delta > 0, Delta_bar > 0, e_inf > 0, ebar_inf > 0 and
// a_l, b_l, a_u, b_u > 0 for the sech/csch/coth variants; throws std::invalid_argument.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "lemmas/enum_names.hpp"
#include "lemmas/parameter_list.hpp"
#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

enum class PfVariant { exp, sech, csch, coth };
enum class PfSide { lower, upper };

inline constexpr EnumName<PfVariant> kPfNames[] = {{PfVariant::exp, "exp"},
                                                   {PfVariant::sech, "sech"},
                                                   {PfVariant::csch, "csch"},
                                                   {PfVariant::coth, "coth"}};

inline std::string_view pf_name(PfVariant v) { return name_of(kPfNames, v); }

/// Whether the PF `v` (the printed (28) when `as_printed`) reads the parameter `p` of
/// kPfParameters; the others ignore its value.
inline bool pf_reads(const Parameter& p, PfVariant v, bool as_printed) {
  switch (p.read_by) {
    case ReadBy::every_pf:
      return true;
    case ReadBy::shaped_pf:
      return v != PfVariant::exp;
    case ReadBy::shaped_pf_but_printed_28:
      return v != PfVariant::exp && !(as_printed && v == PfVariant::coth);
    case ReadBy::ubf29_30:
      return false;
  }
  return false;
}

/// Throws std::invalid_argument naming the first positive parameter (in list order) that the
/// PF `v` reads and that is not > 0: "delta_l (Delta) must be > 0 per (21)".
inline void validate_pf(const PfParams<double>& p, PfVariant v) {
  constexpr auto fields = pf_members<PfParams<double>>();
  for (std::size_t i = 0; i < kPfParameters.size(); ++i) {
    const Parameter& q = kPfParameters[i];
    if (q.rule != Rule::positive || !pf_reads(q, v, false) || p.*fields[i] > 0) continue;
    std::string who(q.name);
    if (q.symbol != q.name) who += " (" + std::string(q.symbol) + ")";
    throw std::invalid_argument(who + " must be > 0 per " + std::string(q.equation));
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
