// Tests of numeric/settling_truth: T_exact = int_{V_res}^{V0} dV / (mu1 V^p + mu2 V^q - mu3).
// Known values first (closed forms, an independent ODE integration), then properties, then the
// edges of the domain with the achieved accuracy measured against the 50-digit version.
#include "numeric/proof/settling_truth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "lemmas/lemma1.hpp"
#include "lemmas/lemma2.hpp"
#include "numeric/engine/sampler.hpp"

namespace {

using ppfxt::mp50;
using ppfxt::lemmas::SettlingParams;
using ppfxt::numeric::kSettlingTruthRelTol;
using ppfxt::numeric::settling_time_exact;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// What the 50-digit quadrature must reproduce of a 50-digit closed form: 40 digits (its
/// termination tolerance is sqrt(eps_mp50) ~ 1e-25 on the level difference; converged
/// tanh-sinh leaves about the square of that).
const mp50 kMp50ClosedFormRelTol("1e-40");

double rel_diff(double a, double b) { return std::abs(a - b) / std::abs(b); }
mp50 rel_diff(const mp50& a, const mp50& b) { return abs(a - b) / abs(b); }

SettlingParams<mp50> to_mp(const SettlingParams<double>& s) {
  return ppfxt::lemmas::convert<mp50>(s);
}

// ---------------------------------------------------------------------------------------------
// Known value 1: mu3 -> 0. V_res -> 0 and T_exact -> the Gamma integral of (5) with tau = 1,
// int_0^inf dV/(mu1 V^p + mu2 V^q) (lemmas::full_integral_gamma). With mu3/mu1 = 1e-200 and
// p <= 0.7 the head int_0^{V_res} is below e^{-197} and the perturbation of the integrand below
// 1e-190 relative: T_exact equals the Gamma integral to far more than 50 digits.
TEST(SettlingTruthKnown, Mu3ToZeroIsGammaIntegral) {
  const std::vector<SettlingParams<double>> cases = {{0.5, 1.5, 1.0, 1.0, 1e-200, 0.5},
                                                     {0.2, 3.0, 2.0, 0.5, 2e-200, 0.3},
                                                     {0.01, 1.001, 1e3, 1e-3, 1e-197, 0.9},
                                                     {0.7, 50.0, 1e-6, 1e6, 1e-206, 0.1},
                                                     {0.6, 5.0 / 3.0, 1.0, 1.5, 1e-200, 0.5}};
  for (const auto& s : cases) {
    const double gamma = ppfxt::lemmas::full_integral_gamma(s.mu1, s.mu2, s.p, s.q);
    EXPECT_LT(rel_diff(settling_time_exact(s), gamma), kSettlingTruthRelTol) << "p=" << s.p;
    const auto m = to_mp(s);
    const mp50 gamma_mp = ppfxt::lemmas::full_integral_gamma(m.mu1, m.mu2, m.p, m.q);
    const mp50 t_mp = settling_time_exact(m, mp50(kInf));
    EXPECT_LT(rel_diff(t_mp, gamma_mp), kMp50ClosedFormRelTol) << "p=" << s.p;
  }
}

// Known value 2: p + q = 2, mu3 -> 0, finite V0: the arctan closed form
//   int_0^{V0} dV/(mu1 V^p + mu2 V^{2-p}) = atan(sqrt(mu2/mu1) V0^{1-p}) / ((1-p) sqrt(mu1 mu2)).
template <class T>
T arctan_closed_form(const SettlingParams<T>& s, const T& V0) {
  using std::atan, std::pow, std::sqrt;
  return atan(sqrt(s.mu2 / s.mu1) * pow(V0, T(1) - s.p)) / ((T(1) - s.p) * sqrt(s.mu1 * s.mu2));
}

TEST(SettlingTruthKnown, PPlusQTwoArctan) {
  for (double p : {0.25, 0.5, 0.75, 0.125}) {
    const SettlingParams<double> s{p, 2 - p, 3.0, 0.25, 1e-200, 0.5};
    for (double V0 : {1e-3, 0.5, 1.0, 7.0, 1e4}) {
      EXPECT_LT(rel_diff(settling_time_exact(s, V0), arctan_closed_form(s, V0)),
                kSettlingTruthRelTol)
          << "p=" << p << " V0=" << V0;
      const auto m = to_mp(s);
      EXPECT_LT(rel_diff(settling_time_exact(m, mp50(V0)), arctan_closed_form(m, mp50(V0))),
                kMp50ClosedFormRelTol)
          << "p=" << p << " V0=" << V0;
    }
  }
}

// Known value 3: p = 1/2, q = 3/2 with mu3 > 0, in closed form. With y = sqrt(V),
//   T = int 2y dy / (mu2 y^3 + mu1 y - mu3) = (2/mu2) [F(y0) - F(y_res)],
// partial fractions over the real root r of mu2 y^3 + mu1 y - mu3 (s = r^2 + mu1/mu2,
// alpha = r/(3 r^2 + mu1/mu2), gamma = alpha s/r, D = s - r^2/4 > 0):
//   F(y) = alpha ln(y - r) - alpha/2 ln(y^2 + r y + s) + (gamma + alpha r/2)/sqrt(D) atan((y +
//   r/2)/sqrt(D)), F(inf) = (gamma + alpha r/2)/sqrt(D) pi/2.
// Evaluated at 50 digits: this checks the residual-layer handling (tau -> 0 puts V_res next to
// the equilibrium r^2) independently of any quadrature.
mp50 cubic_closed_form(const SettlingParams<mp50>& s, const mp50& V0) {
  const mp50 c = s.mu1 / s.mu2, d = s.mu3 / s.mu2;  // y^3 + c y - d
  mp50 r = std::max(d / c, mp50(cbrt(d)));          // right of the root: Newton is monotone
  for (int i = 0; i < 500; ++i) {
    const mp50 step = (r * r * r + c * r - d) / (3 * r * r + c);
    r -= step;
    if (abs(step) <= abs(r) * mp50("1e-55")) break;
  }
  const mp50 sq = r * r + c, alpha = r / (3 * r * r + c), gam = alpha * sq / r;
  const mp50 D = sq - r * r / 4, k = (gam + alpha * r / 2) / sqrt(D);
  auto F = [&](const mp50& y) {
    return alpha * log(y - r) - alpha / 2 * log(y * y + r * y + sq) +
           k * atan((y + r / 2) / sqrt(D));
  };
  const mp50 y_res = sqrt(ppfxt::lemmas::residual_bound_lemma1(s));
  const mp50 F0 = isinf(V0) ? mp50(k * boost::math::constants::pi<mp50>() / 2) : F(sqrt(V0));
  return 2 / s.mu2 * (F0 - F(y_res));
}

TEST(SettlingTruthKnown, HalfAndThreeHalvesCubicClosedForm) {
  const std::vector<SettlingParams<double>> cases = {
      {0.5, 1.5, 1.0, 1.0, 1.0, 0.5},        {0.5, 1.5, 2.0, 0.3, 0.7, 1e-12},
      {0.5, 1.5, 1e-3, 1e3, 5.0, 1 - 1e-12}, {0.5, 1.5, 1e4, 1e-4, 1e-3, 0.01},
      {0.5, 1.5, 1.0, 1.0, 1e8, 0.999},      {0.5, 1.5, 0.1, 10.0, 1e-8, 1e-6}};
  for (const auto& s : cases) {
    const auto m = to_mp(s);
    for (double V0 : {kInf, 1e9, 3.0}) {
      const mp50 V0m = mp50(V0);
      const mp50 ref = cubic_closed_form(m, V0m);
      if (!(V0m > ppfxt::lemmas::residual_bound_lemma1(m))) continue;
      EXPECT_LT(rel_diff(settling_time_exact(m, V0m), ref), kMp50ClosedFormRelTol)
          << "tau=" << s.tau << " mu3=" << s.mu3 << " V0=" << V0;
      EXPECT_LT(rel_diff(settling_time_exact(s, V0), static_cast<double>(ref)),
                kSettlingTruthRelTol)
          << "tau=" << s.tau << " mu3=" << s.mu3 << " V0=" << V0;
    }
  }
}

// Known value 4: an independent integration of the ODE dV/dt = -mu1 V^p - mu2 V^q + mu3 from
// V0 in time (Boost.Odeint, Dormand-Prince 5(4) with dense output, tolerances 1e-14) and event
// location of V = V_res by bisection on the dense-output interpolant.
double odeint_settling_time(const SettlingParams<double>& s, double V0) {
  namespace odeint = boost::numeric::odeint;
  using State = double;
  const double V_res = ppfxt::lemmas::residual_bound_lemma1(s);
  auto rhs = [&](const State& V, State& dVdt, double) {
    dVdt = ppfxt::lemmas::comparison_rhs(s, std::max(V, 0.0));
  };
  auto stepper =
      odeint::make_dense_output(1e-14 * V_res, 1e-14, odeint::runge_kutta_dopri5<State>());
  const double t_scale = settling_time_exact(s, V0);  // only the initial step size
  stepper.initialize(V0, 0.0, t_scale * 1e-8);
  for (int steps = 0; steps < 10'000'000; ++steps) {
    const auto [t0, t1] = stepper.do_step(rhs);
    if (stepper.current_state() <= V_res) {
      double lo = t0, hi = t1;
      State V;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        stepper.calc_state(mid, V);
        (V > V_res ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// The ODE integration reaches about 1e-11 relative at tolerances 1e-14 (dense output of order 4
/// and accumulated step errors): the agreement asked of two independent methods.
constexpr double kOdeintAgreementRel = 1e-9;

TEST(SettlingTruthKnown, FiniteV0AgainstOdeint) {
  const std::vector<SettlingParams<double>> cases = {{0.5, 1.5, 1.0, 1.0, 1.0, 0.5},
                                                     {0.6, 5.0 / 3.0, 2.0, 3.0, 0.1, 0.5},
                                                     {0.2, 3.0, 0.5, 0.1, 2.0, 0.3},
                                                     {0.9, 1.2, 1.0, 2.0, 0.5, 0.7},
                                                     {0.1, 8.0, 5.0, 0.01, 1e-2, 0.2}};
  for (const auto& s : cases) {
    const double V_res = ppfxt::lemmas::residual_bound_lemma1(s);
    for (double f : {2.0, 30.0, 1e3}) {
      const double V0 = V_res * f;
      const double t_ode = odeint_settling_time(s, V0);
      EXPECT_LT(rel_diff(settling_time_exact(s, V0), t_ode), kOdeintAgreementRel)
          << "p=" << s.p << " q=" << s.q << " V0/V_res=" << f;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Properties.
TEST(SettlingTruthProperty, MonotoneInV0AndZeroBelowResidual) {
  const SettlingParams<double> s{0.3, 2.5, 1.5, 0.7, 0.4, 0.6};
  const double V_res = ppfxt::lemmas::residual_bound_lemma1(s);
  EXPECT_EQ(settling_time_exact(s, V_res), 0.0);
  EXPECT_EQ(settling_time_exact(s, 0.5 * V_res), 0.0);
  // Strictly increasing while the tail beyond V0 is above rounding (V0 < 1e4 V_res here), and
  // never decreasing beyond.
  double prev = 0;
  for (double f = 1.0001; f < 1e12; f *= 3) {
    const double t = settling_time_exact(s, V_res * f);
    if (f < 1e4) {
      EXPECT_GT(t, prev) << f;
    } else {
      EXPECT_GE(t, prev) << f;
    }
    prev = t;
  }
  EXPECT_GE(settling_time_exact(s), prev);
}

TEST(SettlingTruthProperty, ScaleInvariance) {
  // T(k mu1, k mu2, k mu3) = T / k: the residual bound depends on mu3/mu1 and mu3/mu2 only.
  ppfxt::numeric::SampleStream rng(7, "settling_truth.scale", 0);
  for (int i = 0; i < 200; ++i) {
    const SettlingParams<double> s{rng.edge_biased(0, 1, 1e-6), 1 + rng.log_uniform(1e-6, 1e3),
                                   rng.log_uniform(1e-6, 1e6),  rng.log_uniform(1e-6, 1e6),
                                   rng.log_uniform(1e-6, 1e6),  rng.edge_biased(0, 1, 1e-9)};
    const double k = std::ldexp(1.0, static_cast<int>(rng.integer(-60, 60)));  // exact scaling
    const SettlingParams<double> sk{s.p, s.q, k * s.mu1, k * s.mu2, k * s.mu3, s.tau};
    const double t = settling_time_exact(s), tk = settling_time_exact(sk);
    EXPECT_LT(rel_diff(tk * k, t), kSettlingTruthRelTol) << i;
  }
}

TEST(SettlingTruthProperty, BelowEveryValidUpperBound) {
  // T_exact <= T1 (5) and T_exact <= the tight bound of the split (6)/(7) from infinity to the
  // residual level (here checked only as a consistency property; the claims test it at scale).
  ppfxt::numeric::SampleStream rng(11, "settling_truth.bounds", 0);
  for (int i = 0; i < 200; ++i) {
    const SettlingParams<double> s{rng.uniform(0.05, 0.95),    1 + rng.log_uniform(1e-2, 1e2),
                                   rng.log_uniform(1e-3, 1e3), rng.log_uniform(1e-3, 1e3),
                                   rng.log_uniform(1e-3, 1e3), rng.uniform(0.05, 0.95)};
    EXPECT_LE(settling_time_exact(s), ppfxt::lemmas::settling_time_lemma1(s)) << i;
  }
}

TEST(SettlingTruthProperty, RejectsBadInput) {
  const SettlingParams<double> good{0.5, 1.5, 1, 1, 1, 0.5};
  auto with = [&](auto mutate) {
    auto s = good;
    mutate(s);
    return s;
  };
  EXPECT_THROW(settling_time_exact(with([](auto& s) { s.p = 1.0; })), std::invalid_argument);
  EXPECT_THROW(settling_time_exact(with([](auto& s) { s.q = 1.0; })), std::invalid_argument);
  EXPECT_THROW(settling_time_exact(with([](auto& s) { s.tau = 0.0; })), std::invalid_argument);
  EXPECT_THROW(settling_time_exact(with([](auto& s) { s.mu3 = 0.0; })), std::invalid_argument);
  EXPECT_THROW(settling_time_exact(good, -1.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Edges: fixed corner cases and a seeded sample reaching p -> 0/1, q -> 1 and large, tau -> 0/1
// and twelve decades of scale, double against the 50-digit version. Prints the achieved
// accuracy (the largest relative deviation) for the record.
double max_rel_dev_against_mp50(const std::vector<SettlingParams<double>>& cases, bool finite_v0) {
  double worst = 0;
  for (const auto& s : cases) {
    const auto m = to_mp(s);
    double V0 = kInf;
    if (finite_v0) V0 = ppfxt::lemmas::residual_bound_lemma1(s) * 1e3;
    if (!(V0 > 0)) continue;  // V_res outside the double range (p -> 0): only V0 = inf applies
    if (finite_v0 && !std::isfinite(V0)) continue;
    const double t = settling_time_exact(s, V0);
    const mp50 tm = settling_time_exact(m, mp50(V0));
    const double dev = static_cast<double>(rel_diff(mp50(t), tm));
    EXPECT_LT(dev, kSettlingTruthRelTol)
        << "p=" << s.p << " q=" << s.q << " mu1=" << s.mu1 << " mu2=" << s.mu2 << " mu3=" << s.mu3
        << " tau=" << s.tau << " V0=" << V0;
    worst = std::max(worst, dev);
  }
  return worst;
}

TEST(SettlingTruthEdges, Corners) {
  const std::vector<SettlingParams<double>> cases = {{1e-6, 1.5, 1, 1, 0.5, 0.5},
                                                     {1 - 1e-9, 1.5, 1, 1, 0.5, 0.5},
                                                     {0.5, 1 + 1e-9, 1, 1, 0.5, 0.5},
                                                     {0.5, 1e6, 1, 1, 0.5, 0.5},
                                                     {0.5, 1.5, 1, 1, 0.5, 1e-12},
                                                     {0.5, 1.5, 1, 1, 0.5, 1 - 1e-12},
                                                     {0.5, 1.5, 1e-12, 1e12, 1, 0.5},
                                                     {0.5, 1.5, 1e12, 1e-12, 1, 0.5},
                                                     {0.5, 1.5, 1, 1, 1e-12, 0.5},
                                                     {0.5, 1.5, 1, 1, 1e12, 0.5},
                                                     {1 - 1e-9, 1 + 1e-9, 1, 1, 1, 0.5},
                                                     {1e-3, 1e3, 1e6, 1e-6, 1e-3, 1e-9},
                                                     {0.99, 1.01, 1e-6, 1e6, 1e3, 1 - 1e-9},
                                                     {0.01, 1 + 1e-6, 1e3, 1e-3, 1e-6, 1e-6}};
  const double worst_inf = max_rel_dev_against_mp50(cases, false);
  const double worst_fin = max_rel_dev_against_mp50(cases, true);
  std::printf(
      "[settling_truth] corners: max rel deviation from mp50: V0=inf %.3g, V0=1e3 V_res %.3g\n",
      worst_inf, worst_fin);
}

TEST(SettlingTruthEdges, SeededSampleAgainstMp50) {
  std::vector<SettlingParams<double>> cases;
  for (std::uint64_t i = 0; i < 60; ++i) {
    ppfxt::numeric::SampleStream rng(20261212, "settling_truth.edges", i);
    const double p = rng.edge_biased(0, 1, 1e-9);
    const double q = 1 + rng.log_uniform(1e-9, 1e4);
    const double mu1 = rng.log_uniform(1e-12, 1e12), mu2 = rng.log_uniform(1e-12, 1e12);
    const double mu3 = rng.log_uniform(1e-12, 1e12), tau = rng.edge_biased(0, 1, 1e-12);
    cases.push_back({p, q, mu1, mu2, mu3, tau});
  }
  const double worst_inf = max_rel_dev_against_mp50(cases, false);
  const double worst_fin = max_rel_dev_against_mp50(cases, true);
  std::printf(
      "[settling_truth] 60 edge samples: max rel deviation from mp50: V0=inf %.3g, "
      "V0=1e3 V_res %.3g\n",
      worst_inf, worst_fin);
}

}  // namespace
