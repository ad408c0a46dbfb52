// The benchmark's baseline: z1, eta1 = dz1/de1, eta2 = dz1/dt at fixed e1 (31), and K_l, K_u
// with their time derivatives, typed by hand from the formulas in lemmas/performance_function.hpp
// ((21)-(28)) and lemmas/barrier_function.hpp ((29), (30), ppc). It exists only so that
// bench/controller_bench.cpp can time the generated kernels against a hand-written step in the
// same binary; the controller itself always uses the generated code (ppfxt::generated).
// clang-format off
// With s_l = e1 - K_l > 0, s_u = K_u - e1 > 0 and K = A g(t) + K_inf:
//   (29)  eta1 = c1 m s_l^(-m-1) + c2 n s_u^(-n-1)
//         eta2 = -c1 m s_l^(-m-1) dK_l - c2 n s_u^(-n-1) dK_u
//   (30)  eta1 = 1 + (29's eta1)/2,    eta2 = (29's eta2)/2
//   ppc   eta1 = 1/s_l + 1/s_u,        eta2 = -dK_l/s_l - dK_u/s_u
//   g' (exp)  = -exp(1 - Ts/(Ts-t)) (1 + Ts/(Ts-t)) / Ts
//   g' (sech) = -sech(v) tanh(v) v' / c
//   g' (csch) = -csch(v) coth(v) v' / c
//   g' (coth) = -csch(v)^2 v' / c,     v = a t/(Ts-t) + b,  v' = a Ts/(Ts-t)^2
// The upper coth PF uses (a_u, b_u) (the corrected (28)).
// clang-format on
#pragma once

#include <cmath>

#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"

namespace ppfxt::bench_baseline {

struct HandPf {
  double e0, delta_l, delta_u, einf_l, einf_u, Ts, a_l, b_l, a_u, b_u;
};
struct HandUbf {
  double c1, c2, m, n;
};
struct HandEta {
  double z1, eta1, eta2, Kl, Ku, dKl, dKu;
};

namespace detail {
/// g(t) and g'(t) of one side, t < Ts.
inline void shape(lemmas::PfVariant v, double t, double Ts, double a, double b, double& g,
                  double& dg) noexcept {
  const double r = Ts - t;
  switch (v) {
    case lemmas::PfVariant::exp: {
      const double ex = std::exp(1 - Ts / r);
      g = r / Ts * ex;
      dg = -ex * (1 + Ts / r) / Ts;
      return;
    }
    case lemmas::PfVariant::sech: {
      const double c = 2 * std::exp(b) / (std::exp(2 * b) + 1);
      const double u = a * t / r + b, du = a * Ts / (r * r);
      const double sech = 1 / std::cosh(u);
      g = sech / c;
      dg = -sech * std::tanh(u) * du / c;
      return;
    }
    case lemmas::PfVariant::csch: {
      const double c = 2 * std::exp(b) / (std::exp(2 * b) - 1);
      const double u = a * t / r + b, du = a * Ts / (r * r);
      const double csch = 1 / std::sinh(u);
      g = csch / c;
      dg = -csch / std::tanh(u) * du / c;
      return;
    }
    case lemmas::PfVariant::coth: {
      const double c = 2 / (std::exp(2 * b) - 1);
      const double u = a * t / r + b, du = a * Ts / (r * r);
      const double csch = 1 / std::sinh(u);
      g = (1 / std::tanh(u) - 1) / c;
      dg = -csch * csch * du / c;
      return;
    }
  }
}
}  // namespace detail

/// 0 inside the funnel, 1 outside (out untouched).
inline int eta_by_hand(lemmas::UbfVariant ubf, lemmas::PfVariant pf, const HandPf& p,
                       const HandUbf& u, double t, double e1, HandEta& out) noexcept {
  double Kl = -p.einf_l, Ku = p.einf_u, dKl = 0, dKu = 0;
  if (t < p.Ts) {
    double g = 0, dg = 0;
    const double Al = p.e0 - p.delta_l + p.einf_l;
    detail::shape(pf, t, p.Ts, p.a_l, p.b_l, g, dg);
    Kl = Al * g - p.einf_l;
    dKl = Al * dg;
    const double Au = p.e0 + p.delta_u - p.einf_u;
    detail::shape(pf, t, p.Ts, p.a_u, p.b_u, g, dg);
    Ku = Au * g + p.einf_u;
    dKu = Au * dg;
  }
  const double sl = e1 - Kl, su = Ku - e1;
  if (!(sl > 0 && su > 0)) return 1;
  double z1, eta1, eta2;
  if (ubf == lemmas::UbfVariant::ppc) {
    z1 = std::log(sl / su);
    eta1 = 1 / sl + 1 / su;
    eta2 = -dKl / sl - dKu / su;
  } else {
    const double bl = u.c1 * std::pow(sl, -u.m), bu = u.c2 * std::pow(su, -u.n);
    const double gl = u.m * bl / sl, gu = u.n * bu / su;
    z1 = -bl + bu;
    eta1 = gl + gu;
    eta2 = -gl * dKl - gu * dKu;
    if (ubf == lemmas::UbfVariant::ubf30) {
      z1 = e1 + z1 / 2;
      eta1 = 1 + eta1 / 2;
      eta2 = eta2 / 2;
    }
  }
  out = HandEta{z1, eta1, eta2, Kl, Ku, dKl, dKu};
  return 0;
}

}  // namespace ppfxt::bench_baseline
