// Barrier functions of Section III.A, mapping the funnel K_l < e1 < K_u onto the real line.
// With the paper's odd-rational convention x^m = sign(x)|x|^m (m = m2/m1, m1, m2 odd) and the
// positive distances s_l = e1 - K_l > 0, s_u = K_u - e1 > 0 (so (K_l - e1)^m = -s_l^m):
//   (29)  z1 = c1/(K_l - e1)^m + c2/(K_u - e1)^n              = -c1 s_l^-m + c2 s_u^-n
//   (30)  z1 = ((K_l-e1)^m e1 + c1)/(2 (K_l-e1)^m) + ((K_u-e1)^n e1 + c2)/(2 (K_u-e1)^n)
//            = e1 + (-c1 s_l^-m + c2 s_u^-n)/2
//   ppc   z1 = ln(s_l / s_u), the classical prescribed-performance transformation of
//         Bechlioulis and Rovithakis (2008), ppfxt's "classical UBF" (the paper's [UBF] is not in
//         its source; see PAPER.md).
// Templates over T (double, mp50, GiNaC::ex). Preconditions: s_l > 0, s_u > 0 (inside the
// funnel), c1, c2 > 0, m, n > 0; nothing is checked on the hot path. The parameters (UbfParams)
// are the list PPFXT_UBF_PARAMETERS of lemmas/parameter_list.hpp.
#pragma once

#include <stdexcept>
#include <string_view>

#include "lemmas/enum_names.hpp"
#include "lemmas/parameter_list.hpp"
#include "lemmas/scalar.hpp"

namespace ppfxt::lemmas {

enum class UbfVariant { ubf29, ubf30, ppc };

inline constexpr EnumName<UbfVariant> kUbfNames[] = {
    {UbfVariant::ubf29, "ubf29"}, {UbfVariant::ubf30, "ubf30"}, {UbfVariant::ppc, "ppc"}};

inline std::string_view ubf_name(UbfVariant v) { return name_of(kUbfNames, v); }

/// Whether the barrier `v` reads the parameter `p` of kUbfParameters (ppc reads none).
inline bool ubf_reads(const Parameter& p, UbfVariant v) {
  return p.read_by == ReadBy::ubf29_30 && v != UbfVariant::ppc;
}

/// z1 as a function of the positive distances s_l = e1 - K_l, s_u = K_u - e1 and of e1.
template <class T>
T ubf_z1(UbfVariant v, const T& e1, const T& s_l, const T& s_u, const UbfParams<T>& u) {
  switch (v) {
    case UbfVariant::ubf29:
      return -u.c1 / pow(s_l, u.m) + u.c2 / pow(s_u, u.n);
    case UbfVariant::ubf30:
      return e1 + (-u.c1 / pow(s_l, u.m) + u.c2 / pow(s_u, u.n)) / T(2);
    case UbfVariant::ppc:
      return log(s_l / s_u);
  }
  throw std::invalid_argument("unknown UBF variant");
}

/// z1 of (29), (30) or ppc at (e1, K_l, K_u).
template <class T>
T ubf(UbfVariant v, const T& e1, const T& Kl, const T& Ku, const UbfParams<T>& u) {
  return ubf_z1(v, e1, e1 - Kl, Ku - e1, u);
}

}  // namespace ppfxt::lemmas
