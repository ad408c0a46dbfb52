// Accuracy of the generated kernels of (31) (symbolic/codegen.hpp) against GiNaC at 60 digits,
// for every UBF x PF pair (and the as-printed (28)), at seeded points that include the edges:
// e1 within 1e-9 relative of K_l and of K_u, t -> Ts from below, t = Ts, t >> Ts.
//
// Reference: the template PF (lemmas::pf_pre<GiNaC::ex>) and its exact t-derivative evaluated
// at 60 digits at the exact double inputs, composed with the UBF layer at 60 digits
// (equivalent to the full derivative by the chain rule; certified in derivation_test.cpp).
// Pass criterion per output y: |y - ref| <= kMaxRelError |ref|, or, where y is a near-
// cancellation, |y - ref| <= kTermUlps eps M_y, with M_y the magnitude of the terms that
// cancel (the inputs e1, K of s = e1 - K propagated through |dy/ds|, the terms of dK/dt and of
// y itself); values below kTiny are compared absolutely (below the normal range, where
// -ffast-math flushes to zero).
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "numeric/engine/sampler.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "symbolic/derivation.hpp"
#include "tests/symbolic/kernel_cases.hpp"

#ifndef PPFXT_ACCURACY_POINTS
#define PPFXT_ACCURACY_POINTS 10000
#endif

namespace ppfxt::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using namespace kernel_test;  // PfCase, kPfCases, kExponents, case_name, double_map
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;

/// The accuracy target of the generated kernels.
constexpr double kMaxRelError = 1e-12;
/// Near-cancellation: error against the magnitude of the cancelling terms, in units of eps.
constexpr double kTermUlps = 256;
/// Below this magnitude values are compared absolutely (flush-to-zero range).
constexpr double kTiny = 1e-290;
/// Points per pair (at least 1e4).
constexpr int kPoints = PPFXT_ACCURACY_POINTS;
/// Decimal digits of the GiNaC reference.
constexpr int kDigits = 60;

struct ParamSet {
  ppfxt_pf_params pf;
  ppfxt_ubf_params ubf;
};

// Section IV (Sim I, Delta_bar = Delta, ebar_inf = e_inf), two sets far from it, and one with
// small b (b_l = 1e-4 inside the box of the double evaluation, b_u = 1e-6 below it), where
// 1 - e^(-2b) would cancel; chosen so that K_l < K_u for all t (the corrected PFs; not every
// (a, b) choice keeps the funnel open: with K_l(0) < 0 < K_u(0) and K_inf on either side of 0,
// every choice does).
const ParamSet kSets[] = {
    {{-7 * M_PI / 90, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5}, {1, 1, 1, 1}},
    {{0.5, 0.2, 0.1, 0.01, 0.02, 2.0, 1.0, 1.5, 0.5, 1.5}, {0.2, 0.2, 1, 1}},
    {{-1.0, 0.5, 0.3, 0.05, 0.04, 0.5, 0.3, 2.0, 3.0, 0.1}, {2.0, 0.5, 1, 1}},
    {{0.01, 0.1, 0.1, 0.02, 0.02, 1.0, 2.0, 1e-4, 0.5, 1e-6}, {1, 0.5, 1, 1}},
};
GiNaC::exmap param_map(const ppfxt_pf_params& p, const ppfxt_ubf_params& u) {
  return kernel_test::param_map(p, u, [](double x) { return exact(x); });
}

numeric eval(const ex& e, const GiNaC::exmap& m) {
  const ex r = e.subs(m).evalf();
  if (!GiNaC::is_a<numeric>(r)) ADD_FAILURE() << "not numeric: " << r;
  return GiNaC::ex_to<numeric>(r);
}

// Double-precision evaluation of an expression tree (for term magnitudes only: two digits
// suffice there). `abs_sums` turns every sum reached through sums and products into the sum of
// the absolute values of its terms.
double eval_double(const ex& e, const std::map<std::string, double>& v, bool abs_sums) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return v.at(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
  if (GiNaC::is_a<numeric>(e)) {
    const double x = GiNaC::ex_to<numeric>(e).to_double();
    return abs_sums ? std::fabs(x) : x;
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    double s = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) s += eval_double(e.op(i), v, abs_sums);
    return s;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double p = 1;
    for (std::size_t i = 0; i < e.nops(); ++i) p *= eval_double(e.op(i), v, abs_sums);
    return p;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const bool int_pos =
        GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_pos_integer();
    const double b = eval_double(e.op(0), v, abs_sums && int_pos);
    const double r = std::pow(b, eval_double(e.op(1), v, false));
    return abs_sums ? std::fabs(r) : r;
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const double x = eval_double(e.op(0), v, false);
    double r = 0;
    if (f == "exp")
      r = std::exp(x);
    else if (f == "log")
      r = std::log(x);
    else if (f == "cosh")
      r = std::cosh(x);
    else if (f == "sinh")
      r = std::sinh(x);
    else if (f == "tanh")
      r = std::tanh(x);
    else if (f == "expm1_fn")
      r = std::expm1(x);
    else
      ADD_FAILURE() << "eval_double: " << f;
    return abs_sums ? std::fabs(r) : r;
  }
  ADD_FAILURE() << "eval_double: " << e;
  return 0;
}

struct Stats {
  std::vector<double> ulps, ulps_interior;  // all points; e1 not within 1e-9 of an edge
  double max_rel = 0, max_term_ulps = 0;
  long by_terms = 0, nonfinite = 0, failures = 0, outside = 0;
  void add(double y, const numeric& ref, double mag, const char* what, double t, double e1,
           bool edge = false) {
    if (!std::isfinite(y)) {
      ++nonfinite;
      return;
    }
    const double r = ref.to_double();
    const double err = GiNaC::abs(exact(y) - ref).to_double();
    const double ulp =
        std::max(std::nextafter(std::fabs(r), INFINITY) - std::fabs(r), DBL_TRUE_MIN);
    ulps.push_back(err / ulp);
    if (!edge) ulps_interior.push_back(err / ulp);
    const double rel = std::fabs(r) > 0 ? err / std::fabs(r) : (err == 0 ? 0 : INFINITY);
    const double term_ulps = mag > 0 ? err / (DBL_EPSILON * mag) : INFINITY;
    const bool tiny = std::fabs(r) < kTiny && err < kTiny;
    if (rel <= kMaxRelError || tiny) {
      max_rel = std::max(max_rel, rel);
    } else if (term_ulps <= kTermUlps) {
      ++by_terms;
      max_term_ulps = std::max(max_term_ulps, term_ulps);
    } else {
      if (failures++ < 5) {
        ADD_FAILURE() << what << " at t=" << t << " e1=" << e1 << ": got " << y << " ref " << r
                      << " rel " << rel << " term ulps " << term_ulps;
      }
    }
  }
  double quantile(double q, bool interior = false) {
    std::vector<double> v = interior ? ulps_interior : ulps;
    if (v.empty()) return 0;
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
  }
};

TEST(GeneratedKernels, AccuracyAgainstGinac60DigitsAllPairs) {
  GiNaC::Digits = kDigits;
  const auto& s = syms();
  // The PF reference is the exp(-x) form, proven equal to the template (and its t-derivative
  // to the template's) in derivation_test.cpp: the template's coth(y) - 1 cancels all its
  // digits at 60-digit precision once y > 70.
  struct PfRef {
    ex Kl, Ku, dKl, dKu;
  };
  std::vector<PfRef> pf_ref;
  for (const auto& c : kPfCases) {
    pf_ref.push_back({pf_stable(c.v, PfSide::lower, c.as_printed),
                      pf_stable(c.v, PfSide::upper, c.as_printed),
                      pf_stable_dt(c.v, PfSide::lower, c.as_printed),
                      pf_stable_dt(c.v, PfSide::upper, c.as_printed)});
  }
  struct UbfRef {
    UbfLayer layer;
    ex d[3][4];  // d output / d (sl, su, dKl, dKu)
  };
  std::vector<UbfRef> ubf_ref;
  for (UbfVariant u : all_ubf_variants()) {
    UbfRef r{ubf_layer(u), {}};
    const ex outs[3] = {r.layer.z1, r.layer.eta1, r.layer.eta2};
    const ex wrt[4] = {s.sl, s.su, s.dKl, s.dKu};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) r.d[i][j] = outs[i].diff(GiNaC::ex_to<GiNaC::symbol>(wrt[j]));
    ubf_ref.push_back(r);
  }
  // Stats per (ubf, pf case) and per output.
  std::vector<std::vector<std::array<Stats, 3>>> stats(
      3, std::vector<std::array<Stats, 3>>(std::size(kPfCases)));
  std::vector<std::array<Stats, 4>> pf_stats(std::size(kPfCases));
  const char* out_names[3] = {"z1", "eta1", "eta2"};

  for (int i = 0; i < kPoints; ++i) {
    ppfxt::numeric::SampleStream rs(20261212, "symbolic.codegen.accuracy",
                                    static_cast<std::uint64_t>(i));
    ParamSet ps = kSets[rs.integer(0, std::size(kSets) - 1)];
    ps.ubf.m = kExponents[rs.integer(0, std::size(kExponents) - 1)];
    ps.ubf.n = kExponents[rs.integer(0, std::size(kExponents) - 1)];
    const double Ts = ps.pf.Ts;
    double t = 0;
    switch (i % 10) {
      case 5:  // t -> Ts from below
        t = Ts * (1 - std::pow(10.0, -rs.uniform(1, 15)));
        break;
      case 6:
        t = i % 20 == 6 ? 0.0 : Ts * std::pow(10.0, -rs.uniform(1, 15));
        break;
      case 7:
        t = Ts;
        break;
      case 8:  // t >= Ts, up to t >> Ts
        t = Ts * (1 + std::pow(10.0, rs.uniform(-15, 3)));
        break;
      default:
        t = rs.uniform(0, Ts);
        break;
    }
    if (t > Ts && t < Ts * (1 + 1e-15)) t = Ts;
    const bool before = t < Ts;
    GiNaC::exmap m = param_map(ps.pf, ps.ubf);
    m[s.t] = exact(t);
    m[s.tau] = exact(Ts) - exact(t);  // exact, not the rounded double difference
    std::map<std::string, double> dm = double_map(ps.pf, ps.ubf);
    dm["t"] = t;
    dm["tau"] = Ts - t;
    for (std::size_t c = 0; c < std::size(kPfCases); ++c) {
      const PfCase pc = kPfCases[c];
      // PF reference and term magnitudes.
      numeric Kl, Ku, dKl, dKu;
      double mKl, mKu, mdKl, mdKu;
      if (before) {
        Kl = eval(pf_ref[c].Kl, m);
        Ku = eval(pf_ref[c].Ku, m);
        dKl = eval(pf_ref[c].dKl, m);
        dKu = eval(pf_ref[c].dKu, m);
        mKl = eval_double(pf_ref[c].Kl, dm, true);
        mKu = eval_double(pf_ref[c].Ku, dm, true);
        mdKl = eval_double(pf_ref[c].dKl, dm, true);
        mdKu = eval_double(pf_ref[c].dKu, dm, true);
      } else {
        Kl = -exact(ps.pf.einf_l);
        Ku = exact(ps.pf.einf_u);
        dKl = dKu = 0;
        mKl = ps.pf.einf_l;
        mKu = ps.pf.einf_u;
        mdKl = mdKu = 0;
      }
      generated::PfOut po{};
      generated::pf_eval(pc.v, ps.pf, t, po, pc.as_printed);
      pf_stats[c][0].add(po.Kl, Kl, mKl, "Kl", t, 0);
      pf_stats[c][1].add(po.Ku, Ku, mKu, "Ku", t, 0);
      pf_stats[c][2].add(po.dKl, dKl, mdKl, "dKl", t, 0);
      pf_stats[c][3].add(po.dKu, dKu, mdKu, "dKu", t, 0);
      for (std::size_t u = 0; u < 3; ++u) {
        const UbfVariant uv = all_ubf_variants()[u];
        // e1: interior (60%), within 1e-9 relative of K_l (20%) or of K_u (20%).
        const double kl = Kl.to_double(), ku = Ku.to_double();
        if (!(kl < ku)) {  // empty funnel (happens only with the as-printed (28))
          EXPECT_TRUE(pc.as_printed) << "empty funnel at t=" << t;
          ++stats[u][c][0].outside;
          continue;
        }
        double e1 = 0;
        const double pick = rs.uniform01();
        const bool edge = pick >= 0.6;
        const double gap = std::pow(10.0, rs.uniform(-13, -9));
        if (pick < 0.6) {
          e1 = rs.uniform(kl, ku);
        } else if (pick < 0.8) {
          e1 = kl + std::fabs(kl) * gap;
        } else {
          e1 = ku - std::fabs(ku) * gap;
        }
        generated::EtaOut o{};
        const int rc = generated::eta(uv, pc.v, ps.pf, ps.ubf, t, e1, o, pc.as_printed);
        const numeric sl = exact(e1) - Kl, su = Ku - exact(e1);
        if (rc != 0) {
          // Only allowed within rounding of an edge (K itself carries a few ulps).
          const double edge = std::min(sl.to_double() / mKl, su.to_double() / mKu);
          EXPECT_LT(edge, 64 * DBL_EPSILON) << "outside reported at t=" << t << " e1=" << e1;
          ++stats[u][c][0].outside;
          continue;
        }
        GiNaC::exmap mu = m;
        mu[s.e1] = exact(e1);
        mu[s.sl] = sl;
        mu[s.su] = su;
        mu[s.dKl] = dKl;
        mu[s.dKu] = dKu;
        const ex outs[3] = {ubf_ref[u].layer.z1, ubf_ref[u].layer.eta1, ubf_ref[u].layer.eta2};
        std::map<std::string, double> du = dm;
        du["e1"] = e1;
        du["sl"] = sl.to_double();
        du["su"] = su.to_double();
        du["dKl"] = dKl.to_double();
        du["dKu"] = dKu.to_double();
        const double got[3] = {o.z1, o.eta1, o.eta2};
        const double in_mag[4] = {std::fabs(e1) + mKl, std::fabs(e1) + mKu, mdKl, mdKu};
        for (int k = 0; k < 3; ++k) {
          const numeric ref = eval(outs[k], mu);
          double mag = eval_double(outs[k], du, true);
          for (int j = 0; j < 4; ++j) {
            if (in_mag[j] == 0 || ubf_ref[u].d[k][j].is_zero()) continue;
            mag += std::fabs(eval_double(ubf_ref[u].d[k][j], du, false)) * in_mag[j];
          }
          stats[u][c][k].add(got[k], ref, mag, out_names[k], t, e1, edge);
        }
      }
    }
  }
  std::printf("%-6s %-16s %-5s %10s %10s %12s %10s %8s %8s %6s %10s %10s %10s\n", "ubf", "pf",
              "out", "median_ulp", "p99_ulp", "max_ulp", "max_rel", "by_terms", "max_tu", "nonfin",
              "int_median", "int_p99", "int_max");
  for (std::size_t c = 0; c < std::size(kPfCases); ++c) {
    const char* names[4] = {"Kl", "Ku", "dKl", "dKu"};
    for (int k = 0; k < 4; ++k) {
      Stats& st = pf_stats[c][k];
      std::printf("%-6s %-16s %-5s %10.3g %10.3g %12.4g %10.3g %8ld %8.3g %6ld %10s %10s %10s\n",
                  "-", case_name(kPfCases[c]).c_str(), names[k], st.quantile(0.5),
                  st.quantile(0.99), st.quantile(1.0), st.max_rel, st.by_terms, st.max_term_ulps,
                  st.nonfinite, "-", "-", "-");
      EXPECT_EQ(st.nonfinite, 0);
      EXPECT_EQ(st.failures, 0);
    }
  }
  for (std::size_t u = 0; u < 3; ++u) {
    for (std::size_t c = 0; c < std::size(kPfCases); ++c) {
      for (int k = 0; k < 3; ++k) {
        Stats& st = stats[u][c][k];
        std::printf(
            "%-6s %-16s %-5s %10.3g %10.3g %12.4g %10.3g %8ld %8.3g %6ld %10.3g %10.3g %10.4g\n",
            lemmas::ubf_name(all_ubf_variants()[u]).data(), case_name(kPfCases[c]).c_str(),
            out_names[k], st.quantile(0.5), st.quantile(0.99), st.quantile(1.0), st.max_rel,
            st.by_terms, st.max_term_ulps, st.nonfinite, st.quantile(0.5, true),
            st.quantile(0.99, true), st.quantile(1.0, true));
        EXPECT_EQ(st.nonfinite, 0);
        EXPECT_EQ(st.failures, 0);
        EXPECT_GE(st.ulps.size() + static_cast<std::size_t>(stats[u][c][0].outside),
                  static_cast<std::size_t>(kPoints * 9 / 10));
      }
    }
  }
}

// ppfxt_expm1 of the types block (the double kernels' expm1): exp(y) - 1 where e^y <= 1/2, else
// expm1(y). Known values: mpmath at 40 digits (mp.dps = 40) at the exact doubles y, rounded to
// the nearest double; both branches within kExpm1Ulps of them. exp(y) - 1 on the expm1 side of
// ln 2 is not: at y = -1e-10 it keeps 6 digits.
TEST(GeneratedKernels, ScalarExpm1MatchesMpmathOnBothSidesOfLn2) {
  // 1 ulp of exp or expm1, 1 of the subtraction, 0.5 of rounding the reference.
  constexpr std::int64_t kExpm1Ulps = 2;
  const std::pair<double, double> known[] = {{-1e-300, -1.000000000000000025059e-300},
                                             {-1e-10, -9.999999999500000364339e-11},
                                             {-0.5, -0.3934693402873665763962},
                                             {-0.6931471805599452, -0.4999999999999999328936},
                                             {-0.6931471805599453, -0.4999999999999999884048},
                                             {-0.7, -0.5034146962085904632424},
                                             {-1.0, -0.6321205588285576784045},
                                             {-2.0, -0.864664716763387308106},
                                             {-20.0, -0.9999999979388463775614},
                                             {-700.0, -1.0},
                                             {0.5, 0.6487212707001281468487},
                                             {2.0, 6.38905609893065022723}};
  for (const auto& [y, ref] : known) {
    EXPECT_LE(ulps(ppfxt_expm1(y), ref), kExpm1Ulps) << "y = " << y << ": " << ppfxt_expm1(y);
  }
  EXPECT_GT(ulps(std::exp(-1e-10) - 1.0, -9.999999999500000364339e-11), 1000000);
}

}  // namespace
}  // namespace ppfxt::symbolic
