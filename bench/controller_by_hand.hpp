// The benchmark's hand-written controller step: (32)-(37) typed by hand, with z1, eta1, eta2
// from bench/eta_by_hand.hpp inlined (no generated code). Everything but the eta part is written
// the way numeric/control/controller.cpp writes it (same shared-logarithm powers), so the
// comparison isolates the generated kernels against hand-typed derivatives. It computes the same
// numbers as ProposedController::evaluate (checked at start-up by controller_bench.cpp).
#pragma once

#include <cmath>

#include "bench/eta_by_hand.hpp"
#include "numeric/control/controller.hpp"
#include "numeric/control/signed_power.hpp"

namespace ppfxt::bench_baseline {

inline int hand_step(const numeric::ProposedLawParams& P, double t, double x1, double x2,
                     const numeric::ProposedState& s, numeric::ProposedEval& out) noexcept {
  const double e1 =
      x1 - P.reference.amplitude * std::sin(P.reference.omega * t + P.reference.phase);
  const auto& f = P.pf_params;
  HandEta k;
  if (eta_by_hand(
          P.ubf, P.pf,
          HandPf{f.e0, f.delta_l, f.delta_u, f.einf_l, f.einf_u, f.Ts, f.a_l, f.b_l, f.a_u, f.b_u},
          HandUbf{P.ubf_params.c1, P.ubf_params.c2, P.ubf_params.m, P.ubf_params.n}, t, e1,
          k) != 0) {
    return 1;
  }
  const numeric::SignedPower pp{double(P.p.num) / double(P.p.den), P.p.num % 2 != 0};
  const numeric::SignedPower pq{double(P.q.num) / double(P.q.den), P.q.num % 2 != 0};
  const numeric::SignedPower p12{double(P.p.den + 2 * P.p.num) / double(P.p.den), true};
  const double w1 = k.z1 - s.zeta1, w2 = x2 - s.x1f - s.zeta2;
  double w1q, w1r;
  numeric::signed_power_pair(w1, pq, p12, w1q, w1r);
  const double a = std::fabs(w1) * std::fabs(w1r);
  const double d1 = P.delta1 * P.delta1, ep1 = P.epsilon1 * P.epsilon1;
  const double x1d_rate = P.reference.amplitude * P.reference.omega *
                          std::cos(P.reference.omega * t + P.reference.phase);
  const double alpha1 =
      x1d_rate -
      (k.eta2 + P.k12 * w1q + P.k11 * w1r * std::sqrt((a + d1 + ep1) / ((a + ep1) * (a + d1)))) /
          k.eta1;
  const double sigma = s.x1f - alpha1;
  const double sg = sigma > 0 ? 1.0 : (sigma < 0 ? -1.0 : 0.0);
  const double r = std::sqrt(std::fabs(sigma));
  const double dx1f = -P.k1f * (sg * r + P.mu_f * sigma * r) + s.x2f;
  const double dx2f =
      -P.k2f * (0.5 * sg + 2 * P.mu_f * sigma + 1.5 * P.mu_f * P.mu_f * sigma * std::fabs(sigma));
  double z1p, z1q, z2p, z2q, w2p, w2q;
  numeric::signed_power_pair(s.zeta1, pp, pq, z1p, z1q);
  numeric::signed_power_pair(s.zeta2, pp, pq, z2p, z2q);
  numeric::signed_power_pair(w2, pp, pq, w2p, w2q);
  const double dzeta1 = -P.k11 * z1p - P.k12 * z1q + k.eta1 * (s.x1f - alpha1) + k.eta1 * s.zeta2;
  const double dzeta2 = -P.k21 * z2p - P.k22 * z2q - k.eta1 * s.zeta1;
  const double b = w2 * w2, d2 = P.delta2 * P.delta2, ep2 = P.epsilon2 * P.epsilon2;
  const double S2 = std::sqrt((b + d2 + ep2) / ((b + ep2) * (b + d2)));
  const auto& m = P.model;
  const double u1 = m.J_alpha / m.L_a *
                    (-P.k21 * w2p - P.k22 * w2q + m.g / m.J_alpha * m.m_e * m.L_a * std::cos(x1) +
                     dx1f - k.eta1 * k.z1 - s.omega_hat * w2 * S2);
  const double dom = P.lambda1 * (b * S2 - P.lambda2 * s.omega_hat - P.lambda3 * pq(s.omega_hat));
  out.u1 = u1;
  out.dot = numeric::ProposedState{dx1f, dx2f, dzeta1, dzeta2, dom};
  out.e1 = e1, out.z1 = k.z1, out.eta1 = k.eta1, out.eta2 = k.eta2, out.Kl = k.Kl, out.Ku = k.Ku;
  out.alpha1 = alpha1, out.w1 = w1, out.w2 = w2, out.sigma_f = sigma;
  return std::isfinite(u1 + dx1f + dx2f + dzeta1 + dzeta2 + dom + alpha1) ? 0 : 2;
}

}  // namespace ppfxt::bench_baseline
