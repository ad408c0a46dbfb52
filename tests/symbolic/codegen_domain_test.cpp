// The domain and return codes of the generated kernels (ppfxt_eta.h / eta_kernels.hpp), over
// more than 10^6 kernel calls at seeded points far outside the paper's ranges: Ts from 1e-300 to
// 1e300, e_inf down to 1e-300, m and n up to 1e3 (and down to 1e-300), c1, c2, |e0| over
// 1e-300..1e300, t = 0, t = Ts, t one ulp either side of Ts, t -> Ts, t >> Ts, e1 in the funnel,
// next to its edges and outside, and one invalid input injected in one point of eight.
//
// Against the codes' definitions (the header comment above PPFXT_OK):
//   - code 2 exactly when the test's own reading of the documented domain says an input is
//     outside it, and *_invalid names that input;
//   - code 1 never when an independent long double evaluation of the funnel (the templates of
//     lemmas/performance_function.hpp, not the generated code) puts e1 inside by more than the
//     edge band kEdgeRel, and always when it puts e1 outside by more than it;
//   - code 0: every output finite; code 3: confirmed at 60 digits (GiNaC, the reference of
//     codegen_test.cpp) that an output (z1, eta1, eta2, K, dK/dt of EtaOut) is beyond DBL_MAX;
//   - out untouched unless code 0;
//   - a subset of the code 0 points checked for values against GiNaC at 60 digits:
//     |y - ref| <= kValueRel |ref| + kTermUlps eps M + kTinyAbs, where M bounds the rounding
//     the evaluation can amplify (terms of sums, exp(u) times the size of u, s^-m times
//     |m ln s|, and the rounding of s = e1 - K through dy/ds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "numeric/engine/sampler.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "symbolic/derivation.hpp"
#include "tests/symbolic/kernel_cases.hpp"

namespace ppfxt::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using namespace kernel_test;  // PfCase, kPfCases, kExponents, case_name, double_map
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;

/// Points; each is evaluated by all 15 kernels (3 UBFs x 5 PFs): 70000 x 15 > 10^6 calls.
constexpr int kPoints = 70000;
/// Edge band of the funnel test: K carries rounding of order eps (|e0| + Delta + e_inf + |e1|)
/// (the double A = e0 - Delta + e_inf and the sum A g + K_inf); within 2^-40 of that
/// either answer is allowed.
constexpr double kEdgeRel = 0x1.0p-40;
/// Value check: relative target of the kernels, cancellation allowance in units of eps
/// (as codegen_test.cpp), and the absolute floor (below the normal range of double).
constexpr double kValueRel = 1e-12;
constexpr double kTermUlps = 256;
constexpr double kTinyAbs = 1e-290;
/// Code 0 points checked at 60 digits, and the code 3 points confirmed (at most).
constexpr int kValuePoints = 1500;
constexpr int kOverflowPoints = 300;
/// GiNaC/CLN is asked only for exponentials of arguments below this size (its float exponent
/// range is finite too); larger ones are counted as skipped.
constexpr double kMaxExpArg = 1e5;
constexpr int kDigits = 60;
/// Smallest b_l, b_u at which the long double templates judge the csch/coth funnel: e^2b - 1
/// keeps about log2(2b / eps_ld) bits, 2^-40 of the edge band needs b >= 2^-20 with margin.
constexpr double kMinTemplateB = 1e-3;

/// The inputs of a kernel: the PF fields, the UBF fields (list order), t, e1.
constexpr int kPfFields = static_cast<int>(lemmas::kPfParameters.size());
constexpr int kUbfFields = static_cast<int>(lemmas::kUbfParameters.size());
constexpr int kFields = kPfFields + kUbfFields + 2;
static_assert(kFields == 16, "the indices below (f[0] = e0 ... f[15] = e1) follow the lists");

/// The name of input k, as *_invalid returns it.
std::string field_name(int k) {
  if (k < kPfFields) return std::string(lemmas::kPfParameters[k].name);
  if (k < kPfFields + kUbfFields) return std::string(lemmas::kUbfParameters[k - kPfFields].name);
  return k == kPfFields + kUbfFields ? "t" : "e1";
}

struct Point {
  double f[kFields];  // the inputs in field_name order
  ppfxt_pf_params pf() const {
    ppfxt_pf_params p{};
    constexpr auto m = lemmas::pf_members<ppfxt_pf_params>();
    for (int k = 0; k < kPfFields; ++k) p.*m[k] = f[k];
    return p;
  }
  ppfxt_ubf_params ubf() const {
    ppfxt_ubf_params u{};
    constexpr auto m = lemmas::ubf_members<ppfxt_ubf_params>();
    for (int k = 0; k < kUbfFields; ++k) u.*m[k] = f[kPfFields + k];
    return u;
  }
};

bool finite(double x) { return std::isfinite(x); }

ppfxt_ubf_params ubf_params_mn(ppfxt_ubf_params u, double mn) {
  u.m = u.n = mn;
  return u;
}

/// The documented domain, read independently of the generated code: the first field outside
/// it (in the order the kernel checks: PF fields, UBF fields, t, e1), or -1.
int first_invalid(const Point& p, const PfCase& c, UbfVariant u) {
  auto pos = [&](int i) { return finite(p.f[i]) && p.f[i] > 0; };
  if (!finite(p.f[0])) return 0;
  for (int i = 1; i <= 5; ++i)
    if (!pos(i)) return i;
  if (c.v != PfVariant::exp) {
    for (int i = 6; i <= 9; ++i) {
      if (i == 8 && c.as_printed) continue;  // the printed (28) does not read a_u
      if (!pos(i)) return i;
    }
  }
  if (u != UbfVariant::ppc) {
    for (int i = 10; i <= 13; ++i)
      if (!pos(i)) return i;
  }
  if (!(finite(p.f[14]) && p.f[14] >= 0)) return 14;
  if (!finite(p.f[15])) return 15;
  return -1;
}

double decade(ppfxt::numeric::SampleStream& rs, double lo, double hi) {
  return std::pow(10.0, rs.uniform(lo, hi));
}

Point draw(int i) {
  ppfxt::numeric::SampleStream rs(20261215, "symbolic.codegen.domain",
                                  static_cast<std::uint64_t>(i));
  Point p{};
  double* f = p.f;
  f[0] = rs.chance(0.2)   ? (rs.chance(0.5) ? 1 : -1) * decade(rs, -300, 300)
         : rs.chance(0.1) ? 0.0
                          : rs.uniform(-1, 1);
  for (int k : {1, 2}) f[k] = rs.chance(0.3) ? decade(rs, -300, 300) : decade(rs, -3, 1);
  for (int k : {3, 4}) f[k] = rs.chance(0.3) ? decade(rs, -300, -1) : decade(rs, -3, 0);
  f[5] = rs.chance(0.5) ? decade(rs, -300, 300) : decade(rs, -2, 2);
  for (int k = 6; k <= 9; ++k) f[k] = rs.chance(0.2) ? decade(rs, -100, 100) : decade(rs, -2, 1);
  for (int k : {10, 11}) f[k] = rs.chance(0.2) ? decade(rs, -300, 300) : decade(rs, -2, 1);
  for (int k : {12, 13}) {
    f[k] = rs.chance(0.3)   ? decade(rs, 0, 3)
           : rs.chance(0.1) ? decade(rs, -300, 0)
                            : kExponents[rs.integer(0, std::size(kExponents) - 1)];
  }
  const double Ts = f[5];
  switch (rs.integer(0, 8)) {
    case 0:
      f[14] = 0;
      break;
    case 1:
      f[14] = Ts;
      break;
    case 2:
      f[14] = std::nextafter(Ts, 0.0);
      break;
    case 3:
      f[14] = std::nextafter(Ts, HUGE_VAL);
      break;
    case 4:
      f[14] = Ts * (1 - std::pow(10.0, -rs.uniform(1, 16)));
      break;
    case 5:
      f[14] = Ts * (1 + decade(rs, -15, 3));
      break;
    case 6:
      f[14] = Ts * decade(rs, -20, -1);
      break;
    default:
      f[14] = rs.uniform(0, Ts);
      break;
  }
  if (!finite(f[14])) f[14] = Ts;
  return p;
}

/// One invalid input: NaN, +-Inf, 0, a negative value, or a negative t.
void inject(Point& p, ppfxt::numeric::SampleStream& rs, int field) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), HUGE_VAL, -HUGE_VAL, 0.0,
                        -decade(rs, -300, 300)};
  double v = bad[rs.integer(0, 4)];
  if (field == 0 || field == 15) v = bad[rs.integer(0, 2)];  // e0, e1: only non-finite
  if (field == 14 && v == 0.0) v = -decade(rs, -320, 0);     // t: 0 is valid
  p.f[field] = v;
}

/// The funnel from the templates in long double (independent of the generated code).
struct RefFunnel {
  long double Kl, Ku;
  bool ok;
};
RefFunnel ref_funnel(const Point& p, const PfCase& c) {
  using L = long double;
  const lemmas::PfParams<L> q = lemmas::pf_convert<lemmas::PfParams<L>>(p.pf());
  const L t = p.f[14];
  const L Kl = lemmas::pf<L>(c.v, PfSide::lower, t, q, c.as_printed);
  const L Ku = lemmas::pf<L>(c.v, PfSide::upper, t, q, c.as_printed);
  // The templates' constants c2, c3 of csch and coth are 2 e^b / (e^2b - 1), 2 / (e^2b - 1):
  // for b below kMinTemplateB the subtraction leaves too few digits to judge the edge band.
  const bool cancels = c.v == PfVariant::csch || c.v == PfVariant::coth;
  const bool tiny_b = cancels && (p.f[7] < kMinTemplateB || p.f[9] < kMinTemplateB);
  return {Kl, Ku, !tiny_b && std::isfinite(Kl) && std::isfinite(Ku) && Kl < Ku};
}

struct Reference {
  GiNaC::exmap m;
  numeric Kl, Ku, dKl, dKu;
};

GiNaC::exmap param_map(const Point& p) {
  const auto& s = syms();
  // Fields a kernel does not read may hold anything (an injected NaN): mapped to 0.
  auto value = [](double x) { return finite(x) ? exact(x) : numeric(0); };
  GiNaC::exmap m = kernel_test::param_map(p.pf(), p.ubf(), value);
  m[s.t] = value(p.f[14]);
  m[s.e1] = value(p.f[15]);
  if (finite(p.f[5]) && finite(p.f[14])) m[s.tau] = exact(p.f[5]) - exact(p.f[14]);
  return m;
}

numeric value(const ex& e, const GiNaC::exmap& m) {
  const ex r = e.subs(m).evalf();
  if (!GiNaC::is_a<numeric>(r)) {
    ADD_FAILURE() << "not numeric: " << r;
    return 0;
  }
  return GiNaC::ex_to<numeric>(r);
}

/// Magnitude M of the rounding an evaluation of e can amplify (see the file comment), at 60
/// digits: sums of absolute terms, products of magnitudes, exp(u) (1 + M_u), s^r (1 + |r ln s|).
numeric magnitude(const ex& e, const GiNaC::exmap& m) {
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<numeric>(e)) return GiNaC::abs(value(e, m));
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool add = GiNaC::is_a<GiNaC::add>(e);
    numeric r = add ? 0 : 1;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const numeric k = magnitude(e.op(i), m);
      r = add ? r + k : r * k;
    }
    return r;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    // base^k: relative error |k| times the base's (M_b / |b|); symbolic k adds |k ln b|.
    const ex k = e.op(1);
    const numeric v = GiNaC::abs(value(e, m)), b = GiNaC::abs(value(e.op(0), m));
    const numeric kb = GiNaC::abs(value(k, m));
    if (b.is_zero()) return 0;  // 0^k, k > 0 (a negative power of 0 is no finite output)
    numeric rel = kb * magnitude(e.op(0), m) / b;
    if (!GiNaC::is_a<numeric>(k)) rel += GiNaC::abs(value(k * GiNaC::log(e.op(0)), m));
    return v * (1 + rel);
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    // f(u): |f(u)| + |f'(u)| M_u.
    const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const ex u = e.op(0);
    ex d;
    if (f == "exp" || f == "expm1_fn") {
      d = GiNaC::exp(u);
    } else if (f == "log") {
      d = 1 / u;
    } else if (f == "cosh" || f == "sinh") {
      d = GiNaC::cosh(u);
    } else {
      d = 1;
    }
    return GiNaC::abs(value(e, m)) + GiNaC::abs(value(d, m)) * magnitude(u, m);
  }
  return GiNaC::abs(value(e, m));
}

struct Counts {
  long calls = 0, ok = 0, outside = 0, invalid = 0, too_big = 0, crossed = 0, edge_band = 0,
       no_ref = 0;
  long values_checked = 0, values_skipped = 0, overflow_confirmed = 0, slow_fields = 0;
};

bool all_finite(const generated::EtaOut& o) {
  return std::isfinite(o.z1) && std::isfinite(o.eta1) && std::isfinite(o.eta2) &&
         std::isfinite(o.Kl) && std::isfinite(o.Ku) && std::isfinite(o.dKl) && std::isfinite(o.dKu);
}

// Points of the edge probe, the examples and the sweep's findings, one by one.
TEST(GeneratedKernelDomain, KnownEdgeCases) {
  const ppfxt_pf_params base{-0.2443, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 1, 1, 1};
  const ppfxt_ubf_params ubf{1, 1, 1.0 / 3, 1.0 / 5};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using U = UbfVariant;
  using V = PfVariant;
  generated::EtaOut o{};
  // Ts = 1e-300, t = 0 (sech): eta2 was -inf with code 0.
  ppfxt_pf_params pf = base;
  pf.Ts = 1e-300;
  ASSERT_EQ(generated::eta(U::ubf29, V::sech, pf, ubf, 0.0, -0.23, o), generated::kOk);
  EXPECT_TRUE(all_finite(o));
  EXPECT_NEAR(o.dKl, -(base.e0 - base.delta_l + base.einf_l) * std::tanh(1.0) / 1e-300,
              1e-13 * std::fabs(o.dKl));
  // e_inf = 1e-110, m = n = 3, t >= Ts: z1 was NaN with code 0; eta1 = 6e440 does not fit.
  pf = base;
  pf.einf_l = pf.einf_u = 1e-110;
  ppfxt_ubf_params big = ubf;
  big.m = big.n = 3;
  EXPECT_EQ(generated::eta(U::ubf29, V::sech, pf, big, 2.0, 0.0, o), generated::kNotRepresentable);
  // ... and with m = n = 1/3 the exact z1 = 0 and eta1 = 2/3 (1e-110)^(-4/3) fit.
  ASSERT_EQ(generated::eta(U::ubf29, V::sech, pf, ubf_params_mn(ubf, 1.0 / 3), 2.0, 0.0, o),
            generated::kOk);
  EXPECT_EQ(o.z1, 0.0);
  // NaN t was taken as t >= Ts; Ts = NaN or -1 gave the settled funnel.
  EXPECT_EQ(generated::eta(U::ubf29, V::exp, base, ubf, nan, 0.0, o), generated::kInvalidParameter);
  EXPECT_STREQ(generated::eta_invalid_parameter(U::ubf29, V::exp, base, ubf, nan, 0.0), "t");
  for (double Ts : {nan, -1.0, 0.0, HUGE_VAL}) {
    pf = base;
    pf.Ts = Ts;
    EXPECT_EQ(generated::eta(U::ppc, V::coth, pf, ubf, 0.5, 0.0, o), generated::kInvalidParameter);
    EXPECT_STREQ(generated::eta_invalid_parameter(U::ppc, V::coth, pf, ubf, 0.5, 0.0), "Ts");
  }
  // t = 0, e1 = e0 + Delta_bar (the open upper edge) was accepted; e0 - Delta likewise.
  for (V v : {V::exp, V::sech, V::csch, V::coth}) {
    EXPECT_EQ(generated::eta(U::ubf29, v, base, ubf, 0.0, base.e0 + base.delta_u, o),
              generated::kOutsideFunnel);
    EXPECT_EQ(generated::eta(U::ubf29, v, base, ubf, 0.0, base.e0 - base.delta_l, o),
              generated::kOutsideFunnel);
  }
  // The sweep's finding: |e0| = 6e242, Ts = 6e178 (exp, t = 0) overflowed A tau in double and
  // the double funnel test said "outside"; the long double path says inside.
  pf = {-5.9937908708877341e+242,
        0.027072461400250759,
        9.8072110105442275e+239,
        0.33893894489635412,
        0.10144660418719427,
        5.6428535115305635e+178,
        1,
        1,
        1,
        1};
  ASSERT_EQ(generated::eta(U::ppc, V::exp, pf, ubf, 0.0, -5.9848350672170921e+242, o),
            generated::kOk);
  EXPECT_TRUE(all_finite(o));
  // A crossing funnel (sech with a_l = 2, b_l = b_u = a_u = 1 on Sim II's e0: K_u - K_l =
  // -0.0202 at t = 0.6, tests/lemmas/funnel_order_test.cpp) has no e1 inside at t = 0.6: code
  // 4 for any e1, from C and C++ alike; at t = 0.3 (gap +0.0246) the midpoint is inside.
  {
    ppfxt_pf_params crossing = base;
    crossing.e0 = -2 * M_PI / 15 + M_PI / 18;
    crossing.delta_l = crossing.delta_u = 0.05;
    crossing.einf_l = crossing.einf_u = 0.01;
    crossing.Ts = 1.2;
    crossing.a_l = 2, crossing.b_l = 1, crossing.a_u = 1, crossing.b_u = 1;
    generated::PfOut k{};
    generated::pf_eval(V::sech, crossing, 0.6, k);
    ASSERT_GT(k.Kl, k.Ku);
    for (U u : {U::ubf29, U::ubf30, U::ppc}) {
      for (double e1 : {k.Ku, 0.5 * (k.Kl + k.Ku), k.Kl, 0.0}) {
        EXPECT_EQ(generated::eta(u, V::sech, crossing, ubf, 0.6, e1, o), generated::kFunnelCrossed)
            << e1;
      }
      generated::pf_eval(V::sech, crossing, 0.3, k);
      EXPECT_EQ(generated::eta(u, V::sech, crossing, ubf, 0.3, 0.5 * (k.Kl + k.Ku), o),
                generated::kOk);
      generated::pf_eval(V::sech, crossing, 0.6, k);
    }
  }
  // An unused field may hold anything: exp ignores a_l..b_u, ppc ignores c1..n.
  generated::PfOut po{};
  generated::pf_eval(V::exp, base, 0.5, po);
  const double mid = 0.5 * (po.Kl + po.Ku);
  pf = base;
  pf.a_l = nan;
  pf.b_u = -1;
  EXPECT_EQ(generated::eta(U::ppc, V::exp, pf, ppfxt_ubf_params{nan, -1, 0, HUGE_VAL}, 0.5, mid, o),
            generated::kOk);
  EXPECT_EQ(generated::eta(U::ppc, V::sech, pf, ubf, 0.5, -0.1, o), generated::kInvalidParameter);
  EXPECT_STREQ(generated::eta_invalid_parameter(U::ppc, V::sech, pf, ubf, 0.5, -0.1), "a_l");
}

TEST(GeneratedKernelDomain, MillionCallsAgainstTheCodesDefinitions) {
  GiNaC::Digits = kDigits;
  const auto& s = syms();
  Counts n;
  struct Pending {
    Point p;
    int pf_case;
    UbfVariant u;
    generated::EtaOut out;
  };
  std::vector<Pending> values, overflows;
  long failures = 0;
  auto fail = [&](const std::string& what, const Point& p, int c, UbfVariant u, int rc) {
    if (failures++ >= 10) return;
    std::string in;
    char buf[64];
    for (int k = 0; k < kFields; ++k) {
      std::snprintf(buf, sizeof buf, " %s=%.17g", field_name(k).c_str(), p.f[k]);
      in += buf;
    }
    ADD_FAILURE() << what << ": " << lemmas::ubf_name(u) << " " << case_name(kPfCases[c])
                  << " rc=" << rc << in;
  };
  for (int i = 0; i < kPoints; ++i) {
    Point base = draw(i);
    ppfxt::numeric::SampleStream rs(20261215, "symbolic.codegen.domain.e1",
                                    static_cast<std::uint64_t>(i));
    const bool injected = i % 8 == 7;
    const int bad_field = injected ? static_cast<int>(rs.integer(0, kFields - 1)) : -1;
    for (int c = 0; c < static_cast<int>(std::size(kPfCases)); ++c) {
      Point p = base;
      const RefFunnel rf = ref_funnel(p, kPfCases[c]);
      // e1: interior 50%, near an edge 35%, outside 15%.
      const double pick = rs.uniform01();
      if (!rf.ok) {
        p.f[15] = rs.uniform(-1, 1) * decade(rs, -300, 300);
      } else if (pick < 0.5) {
        p.f[15] = static_cast<double>(rf.Kl + (rf.Ku - rf.Kl) * rs.uniform01());
      } else if (pick < 0.85) {
        const long double gap = (rf.Ku - rf.Kl) * std::pow(10.0L, -rs.uniform(0, 18));
        p.f[15] = static_cast<double>(rs.chance(0.5) ? rf.Kl + gap : rf.Ku - gap);
        if (rs.chance(0.2)) p.f[15] = static_cast<double>(rs.chance(0.5) ? rf.Kl : rf.Ku);
      } else {
        const long double w = (rf.Ku - rf.Kl) * decade(rs, -18, 1);
        p.f[15] = static_cast<double>(rs.chance(0.5) ? rf.Kl - w : rf.Ku + w);
      }
      if (injected) inject(p, rs, bad_field);
      for (UbfVariant u : all_ubf_variants()) {
        ++n.calls;
        const ppfxt_pf_params pf = p.pf();
        const ppfxt_ubf_params ub = p.ubf();
        const double t = p.f[14], e1 = p.f[15];
        constexpr double kSentinel = 12345.0;
        generated::EtaOut out{kSentinel, kSentinel, kSentinel, kSentinel,
                              kSentinel, kSentinel, kSentinel};
        const int rc = generated::eta(u, kPfCases[c].v, pf, ub, t, e1, out, kPfCases[c].as_printed);
        const bool untouched = out.z1 == kSentinel && out.eta1 == kSentinel &&
                               out.eta2 == kSentinel && out.Kl == kSentinel &&
                               out.Ku == kSentinel && out.dKl == kSentinel && out.dKu == kSentinel;
        const int want_invalid = first_invalid(p, kPfCases[c], u);
        if (rc < 0 || rc > generated::kFunnelCrossed) {
          fail("unknown code", p, c, u, rc);
          continue;
        }
        if (rc != 0 && !untouched) fail("out written with code != 0", p, c, u, rc);
        if ((rc == generated::kInvalidParameter) != (want_invalid >= 0)) {
          fail("code 2 differs from the documented domain", p, c, u, rc);
          continue;
        }
        if (rc == generated::kInvalidParameter) {
          ++n.invalid;
          const char* named = generated::eta_invalid_parameter(u, kPfCases[c].v, pf, ub, t, e1,
                                                               kPfCases[c].as_printed);
          if (!named || std::string(named) != field_name(want_invalid)) {
            fail(std::string("names ") + (named ? named : "nothing") + " instead of " +
                     field_name(want_invalid),
                 p, c, u, rc);
          }
          continue;
        }
        if (rc == generated::kOk) {
          ++n.ok;
          for (double y : {out.z1, out.eta1, out.eta2, out.Kl, out.Ku, out.dKl, out.dKu}) {
            if (!std::isfinite(y)) fail("non-finite output with code 0", p, c, u, rc);
          }
        }
        if (rc == generated::kOutsideFunnel) ++n.outside;
        if (rc == generated::kNotRepresentable) ++n.too_big;
        if (rc == generated::kFunnelCrossed) ++n.crossed;
        // The funnel test against the long double templates.
        if (rf.ok) {
          const long double sl = e1 - rf.Kl, su = rf.Ku - e1;
          const long double scale =
              std::fabs(p.f[0]) + std::fabs(e1) + p.f[3] + p.f[4] + std::max(p.f[1], p.f[2]);
          const long double band = kEdgeRel * scale;
          const bool inside = sl > band && su > band, outside = sl < -band || su < -band;
          if (!inside && !outside) {
            ++n.edge_band;
          } else if (inside && rc == generated::kOutsideFunnel) {
            fail("inside (long double) but code 1", p, c, u, rc);
          } else if (outside && rc != generated::kOutsideFunnel &&
                     rc != generated::kFunnelCrossed) {
            fail("outside (long double) but neither code 1 nor 4", p, c, u, rc);
          }
          // Code 4 only where the funnel itself is crossed (within rounding of K).
          if (rc == generated::kFunnelCrossed && !(rf.Kl >= rf.Ku - band)) {
            fail("code 4 but K_l < K_u (long double)", p, c, u, rc);
          }
        } else {
          ++n.no_ref;
        }
        if (rc == generated::kOk && static_cast<int>(values.size()) < kValuePoints &&
            (i * 15 + c * 3 + static_cast<int>(u)) % 37 == 0) {
          values.push_back({p, c, u, out});
        }
        if (rc == generated::kNotRepresentable &&
            static_cast<int>(overflows.size()) < kOverflowPoints && i % 3 == 0) {
          overflows.push_back({p, c, u, out});
        }
      }
    }
  }

  // 60-digit checks.
  struct Exprs {
    ex Kl, Ku, dKl, dKu;
  };
  auto pf_exprs = [&](int c) {
    const PfCase pc = kPfCases[c];
    return Exprs{pf_stable(pc.v, PfSide::lower, pc.as_printed),
                 pf_stable(pc.v, PfSide::upper, pc.as_printed),
                 pf_stable_dt(pc.v, PfSide::lower, pc.as_printed),
                 pf_stable_dt(pc.v, PfSide::upper, pc.as_printed)};
  };
  auto exp_args_small = [&](const Point& p, int c) {
    const PfCase pc = kPfCases[c];
    const long double tau = static_cast<long double>(p.f[5]) - p.f[14];
    if (!(p.f[14] < p.f[5])) return true;
    if (pc.v == PfVariant::exp) return p.f[5] / tau < kMaxExpArg;
    const long double xl = p.f[6] * p.f[14] / tau, xu = p.f[8] * p.f[14] / tau;
    return xl + p.f[7] < kMaxExpArg && xu + p.f[9] < kMaxExpArg && p.f[7] < kMaxExpArg;
  };
  // Evaluates the reference of one pending point: outputs and their magnitudes.
  auto reference = [&](const Pending& q, numeric ref[7], numeric mag[3]) {
    const Point& p = q.p;
    GiNaC::exmap m = param_map(p);
    numeric Kl, Ku, dKl, dKu, mKl, mKu, mdKl, mdKu;
    if (p.f[14] < p.f[5]) {
      const Exprs e = pf_exprs(q.pf_case);
      Kl = value(e.Kl, m), Ku = value(e.Ku, m), dKl = value(e.dKl, m), dKu = value(e.dKu, m);
      mKl = magnitude(e.Kl, m), mKu = magnitude(e.Ku, m);
      mdKl = magnitude(e.dKl, m), mdKu = magnitude(e.dKu, m);
    } else {
      Kl = -exact(p.f[3]), Ku = exact(p.f[4]), dKl = dKu = 0;
      mKl = GiNaC::abs(Kl), mKu = GiNaC::abs(Ku), mdKl = mdKu = 0;
    }
    ref[3] = Kl, ref[4] = Ku, ref[5] = dKl, ref[6] = dKu;
    const numeric sl = exact(p.f[15]) - Kl, su = Ku - exact(p.f[15]);
    if (!sl.is_positive() || !su.is_positive()) return false;
    m[s.sl] = sl, m[s.su] = su, m[s.dKl] = dKl, m[s.dKu] = dKu;
    const UbfLayer layer = ubf_layer(q.u);
    const ex outs[3] = {layer.z1, layer.eta1, layer.eta2};
    const numeric in_mag[4] = {GiNaC::abs(exact(p.f[15])) + mKl, GiNaC::abs(exact(p.f[15])) + mKu,
                               mdKl, mdKu};
    const ex wrt[4] = {s.sl, s.su, s.dKl, s.dKu};
    for (int k = 0; k < 3; ++k) {
      ref[k] = value(outs[k], m);
      mag[k] = magnitude(outs[k], m);
      for (int j = 0; j < 4; ++j) {
        const ex d = outs[k].diff(GiNaC::ex_to<GiNaC::symbol>(wrt[j]));
        if (d.is_zero() || in_mag[j].is_zero()) continue;
        mag[k] += GiNaC::abs(value(d, m)) * in_mag[j];
      }
    }
    return true;
  };
  double worst_rel = 0;
  for (const Pending& q : values) {
    if (!exp_args_small(q.p, q.pf_case)) {
      ++n.values_skipped;
      continue;
    }
    numeric ref[7], mag[3];
    try {
      if (!reference(q, ref, mag)) {
        ++n.values_skipped;  // inside only within rounding (the edge band)
        continue;
      }
    } catch (const std::exception& e) {
      fail(std::string("60-digit reference failed: ") + e.what(), q.p, q.pf_case, q.u, 0);
      continue;
    }
    ++n.values_checked;
    const double got[3] = {q.out.z1, q.out.eta1, q.out.eta2};
    for (int k = 0; k < 3; ++k) {
      const numeric err = GiNaC::abs(exact(got[k]) - ref[k]);
      const numeric tol =
          kValueRel * GiNaC::abs(ref[k]) + kTermUlps * DBL_EPSILON * mag[k] + numeric(kTinyAbs);
      if (err > tol) {
        fail("value off at 60 digits: output " + std::to_string(k) + " got " +
                 std::to_string(got[k]) + " ref " + std::to_string(ref[k].to_double()),
             q.p, q.pf_case, q.u, 0);
      }
      if (!GiNaC::abs(ref[k]).is_zero()) {
        worst_rel = std::max(worst_rel, (err / GiNaC::abs(ref[k])).to_double());
      }
    }
  }
  for (const Pending& q : overflows) {
    if (!exp_args_small(q.p, q.pf_case)) {
      ++n.values_skipped;
      continue;
    }
    numeric ref[7], mag[3];
    try {
      if (!reference(q, ref, mag)) {
        ++n.values_skipped;
        continue;
      }
    } catch (const std::exception& e) {
      fail(std::string("60-digit reference failed: ") + e.what(), q.p, q.pf_case, q.u, 3);
      continue;
    }
    const numeric big = exact(DBL_MAX) * (1 - numeric(1, 1L << 40));
    bool beyond = false;
    // z1, eta1, eta2 and (EtaOut of the C++ kernel) K_l, K_u, dK_l/dt, dK_u/dt.
    for (int k = 0; k < 7; ++k) beyond = beyond || GiNaC::abs(ref[k]) > big;
    if (!beyond) fail("code 3 but every output fits a double", q.p, q.pf_case, q.u, 3);
    ++n.overflow_confirmed;
  }
  std::printf(
      "calls %ld: ok %ld, outside %ld, invalid %ld, not representable %ld, funnel crossed %ld; "
      "edge band %ld, no "
      "long double reference %ld; 60-digit values checked %ld (worst rel %.3g), code 3 "
      "confirmed %ld, skipped %ld\n",
      n.calls, n.ok, n.outside, n.invalid, n.too_big, n.crossed, n.edge_band, n.no_ref,
      n.values_checked, worst_rel, n.overflow_confirmed, n.values_skipped);
  EXPECT_EQ(failures, 0);
  EXPECT_GE(n.calls, 1000000);
  EXPECT_GE(n.values_checked, kValuePoints / 2);
  EXPECT_GE(n.overflow_confirmed, 50);
  EXPECT_GT(n.ok, n.calls / 4);
}

}  // namespace
}  // namespace ppfxt::symbolic
