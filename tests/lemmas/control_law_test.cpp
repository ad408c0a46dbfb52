// The control law (32)-(38) of lemmas/control_law.hpp: first against the 55-digit table of
// tools/tabulate_control_law.py (an independent mpmath implementation, odd powers by real roots),
// in double and in mp50; then properties: double against mp50 over sampled states, the GiNaC
// instantiation's dV/dt against the expansion the proof of Theorem 1 works with (derived by hand
// below), V's chain rule, and the parameter checks.
#include "lemmas/control_law.hpp"

#include <gtest/gtest.h>

#include <ginac/ginac.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using test::agrees_digits;
using test::near_rel;
using test::param;

/// double tolerance relative to the sum of the absolute values of the terms of each output's
/// last sum (the table's *_scale): 2^-42 (1024 ulp). Each output is a chain of at most ~30
/// roundings of terms no larger than that scale, and the powers x^r (one shared exp/log pair)
/// carry a relative error of a few ulps times |r ln|x|| <= 40 at the table's points.
inline constexpr double kLawRel = 0x1.0p-42;

const nlohmann::json& law_table() {
  static const nlohmann::json t = [] {
    const std::string path =
        std::string(PPFXT_SOURCE_DIR) + "/tests/lemmas/data/control_law_table.json";
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    return nlohmann::json::parse(in);
  }();
  return t;
}

Ratio ratio(const nlohmann::json& row, const char* key) {
  const std::string s = row.at("params").at(key).get<std::string>();
  const auto slash = s.find('/');
  return Ratio::make(std::stoll(s.substr(0, slash)), std::stoll(s.substr(slash + 1)));
}

template <class T>
ControlGains<T> gains_of(const nlohmann::json& r) {
  ControlGains<T> g;
  g.k11 = param<T>(r, "k11"), g.k12 = param<T>(r, "k12");
  g.k21 = param<T>(r, "k21"), g.k22 = param<T>(r, "k22");
  g.delta1 = param<T>(r, "delta1"), g.epsilon1 = param<T>(r, "epsilon1");
  g.delta2 = param<T>(r, "delta2"), g.epsilon2 = param<T>(r, "epsilon2");
  g.lambda1 = param<T>(r, "lambda1"), g.lambda2 = param<T>(r, "lambda2");
  g.lambda3 = param<T>(r, "lambda3");
  g.k1f = param<T>(r, "k1f"), g.k2f = param<T>(r, "k2f"), g.mu_f = param<T>(r, "mu_f");
  return g;
}

template <class T>
ControlModel<T> model_of(const nlohmann::json& r) {
  return {param<T>(r, "J_alpha"), param<T>(r, "L_a"), param<T>(r, "m_e"), param<T>(r, "g")};
}

template <class T>
LawConstants<T> constants_of(const nlohmann::json& r) {
  return law_constants(gains_of<T>(r), law_exponents<T>(ratio(r, "p"), ratio(r, "q")),
                       model_of<T>(r));
}

template <class T>
LawOutput<T> law_at(const nlohmann::json& r, Z2Reading reading) {
  const FunnelTerms<T> f{param<T>(r, "z1"), param<T>(r, "eta1"), param<T>(r, "eta2")};
  const LawState<T> s{param<T>(r, "x1f"), param<T>(r, "x2f"), param<T>(r, "zeta1"),
                      param<T>(r, "zeta2"), param<T>(r, "omega_hat")};
  LawOutput<T> o;
  proposed_law(constants_of<T>(r), reading, f, param<T>(r, "x1d_rate"), param<T>(r, "x1"),
               param<T>(r, "x2"), s, o);
  return o;
}

/// The outputs of one table row, by the table's names.
template <class T>
std::vector<std::pair<std::string, T>> named(const LawOutput<T>& z1, const LawOutput<T>& w1) {
  return {{"w1", z1.w1},
          {"w2", z1.w2},
          {"alpha1", z1.alpha1},
          {"sigma_f", z1.sigma_f},
          {"dx1f", z1.dot.x1f},
          {"dx2f", z1.dot.x2f},
          {"dzeta1", z1.dot.zeta1},
          {"dzeta2", z1.dot.zeta2},
          {"u1_z1", z1.u1},
          {"u1_w1", w1.u1},
          {"domega", z1.dot.omega_hat}};
}

TEST(ControlLawTable, LawMatchesTableInDoubleAndMp50) {
  for (const auto& r : law_table().at("law")) {
    SCOPED_TRACE(r["params"].dump());
    const auto& v = r.at("values");
    const auto d = named(law_at<double>(r, Z2Reading::z1), law_at<double>(r, Z2Reading::w1));
    const auto m = named(law_at<mp50>(r, Z2Reading::z1), law_at<mp50>(r, Z2Reading::w1));
    for (std::size_t i = 0; i < d.size(); ++i) {
      const std::string& k = d[i].first;
      const mp50 scale = test::ref(v.at(k + "_scale"));
      EXPECT_TRUE(near_rel(d[i].second, v.at(k), kLawRel, &scale)) << k;
      EXPECT_TRUE(agrees_digits(m[i].second, v.at(k), test::kMp50AgreeDigits, &scale)) << k;
    }
  }
}

template <class T>
ErrorState<T> error_state_of(const nlohmann::json& r) {
  return {param<T>(r, "w1"), param<T>(r, "w2"), param<T>(r, "zeta1"), param<T>(r, "zeta2"),
          param<T>(r, "omega_hat")};
}

template <class T>
ClosedLoopInputs<T> inputs_of(const nlohmann::json& r) {
  ClosedLoopInputs<T> in;
  in.eta1 = param<T>(r, "eta1"), in.eta2 = param<T>(r, "eta2"), in.z2 = param<T>(r, "z2");
  in.x1 = param<T>(r, "x1"), in.x1d_rate = param<T>(r, "x1d_rate");
  in.eps_f = param<T>(r, "eps_f"), in.dx1f = param<T>(r, "dx1f"), in.d1 = param<T>(r, "d1");
  return in;
}

TEST(ControlLawTable, ClosedLoopRatesAndLyapunovMatchTable) {
  for (const auto& r : law_table().at("closed_loop")) {
    SCOPED_TRACE(r["params"].dump());
    const auto& v = r.at("values");
    const mp50 vdot_scale = test::ref(v.at("vdot_scale"));
    {
      const auto s = error_state_of<mp50>(r);
      const auto rr =
          closed_loop_rates(constants_of<mp50>(r), model_of<mp50>(r), s, inputs_of<mp50>(r));
      const mp50 dbar = param<mp50>(r, "dbar1"), l1 = param<mp50>(r, "lambda1");
      EXPECT_TRUE(agrees_digits(rr.w1, v.at("rate_w1")));
      EXPECT_TRUE(agrees_digits(rr.w2, v.at("rate_w2")));
      EXPECT_TRUE(agrees_digits(rr.zeta1, v.at("rate_zeta1")));
      EXPECT_TRUE(agrees_digits(rr.zeta2, v.at("rate_zeta2")));
      EXPECT_TRUE(agrees_digits(rr.omega_hat, v.at("rate_omega_hat")));
      EXPECT_TRUE(agrees_digits(lyapunov_function(s, dbar, l1), v.at("V")));
      EXPECT_TRUE(agrees_digits(lyapunov_rate(s, rr, dbar, l1), v.at("vdot"),
                                test::kMp50AgreeDigits, &vdot_scale));
    }
    const auto s = error_state_of<double>(r);
    const auto rr =
        closed_loop_rates(constants_of<double>(r), model_of<double>(r), s, inputs_of<double>(r));
    const double dbar = param<double>(r, "dbar1"), l1 = param<double>(r, "lambda1");
    EXPECT_TRUE(near_rel(lyapunov_rate(s, rr, dbar, l1), v.at("vdot"), kLawRel, &vdot_scale));
    EXPECT_TRUE(near_rel(lyapunov_function(s, dbar, l1), v.at("V"), kLawRel));
  }
}

// ---------------------------------------------------------------------------------------------
// double against mp50 over sampled states.

/// Sampled states: every state and funnel input in [-1, 1], eta1 in [1, 10], gains in [0.5, 2]
/// (k2f in [10, 40]), smoothing constants in [0.1, 1]. Then |w1| <= 2, |w1^r| < 13 for
/// r <= 11/3, S <= sqrt(2)/0.1 < 15, so |alpha1| < 1 + (1 + 2 13 + 2 13 15) < 420 and
/// |sigma_f| < 421, and the largest term of any output, k2f (3/2) mu_f^2 sigma_f^2 in (34), is
/// below kTermBound; each output is at most kRoundings roundings of such terms (the shared-log
/// powers included), so double must agree with mp50 to kRoundings 2^-52 kTermBound absolutely.
inline constexpr double kTermBound = 5e7;
inline constexpr double kRoundings = 64;
inline constexpr double kDoubleVsMp50Abs = kRoundings * 0x1.0p-52 * kTermBound;
inline constexpr int kSamples = 400;

TEST(ControlLawProperties, DoubleAgreesWithMp50OverSampledStates) {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> state(-1, 1), gain(0.5, 2), eta(1, 10), smooth(0.1, 1);
  const Ratio exps[][2] = {{{3, 5}, {5, 3}}, {{7, 9}, {9, 7}}, {{5, 7}, {11, 3}}};
  const ControlModel<double> m{0.91, 0.6604, -0.18065, 9.81};
  const ControlModel<mp50> mm{m.J_alpha, m.L_a, m.m_e, m.g};
  double worst = 0;
  for (int i = 0; i < kSamples; ++i) {
    ControlGains<double> g;
    g.k11 = gain(rng), g.k12 = gain(rng), g.k21 = gain(rng), g.k22 = gain(rng);
    g.delta1 = smooth(rng), g.epsilon1 = smooth(rng), g.delta2 = smooth(rng);
    g.epsilon2 = smooth(rng);
    g.lambda1 = gain(rng), g.lambda2 = gain(rng), g.lambda3 = gain(rng);
    g.k1f = 10 * gain(rng), g.k2f = 20 * gain(rng), g.mu_f = gain(rng);
    const auto& e = exps[i % 3];
    const FunnelTerms<double> f{state(rng), eta(rng), state(rng)};
    const LawState<double> s{state(rng), state(rng), state(rng), state(rng), state(rng)};
    const double x1d_rate = state(rng), x1 = state(rng), x2 = state(rng);
    const auto reading = i % 2 ? Z2Reading::z1 : Z2Reading::w1;
    LawOutput<double> d;
    proposed_law(law_constants(g, law_exponents<double>(e[0], e[1]), m), reading, f, x1d_rate, x1,
                 x2, s, d);
    ControlGains<mp50> gm;
    gm.k11 = g.k11, gm.k12 = g.k12, gm.k21 = g.k21, gm.k22 = g.k22;
    gm.delta1 = g.delta1, gm.epsilon1 = g.epsilon1, gm.delta2 = g.delta2;
    gm.epsilon2 = g.epsilon2;
    gm.lambda1 = g.lambda1, gm.lambda2 = g.lambda2, gm.lambda3 = g.lambda3;
    gm.k1f = g.k1f, gm.k2f = g.k2f, gm.mu_f = g.mu_f;
    LawOutput<mp50> q;
    proposed_law(law_constants(gm, law_exponents<mp50>(e[0], e[1]), mm), reading,
                 FunnelTerms<mp50>{f.z1, f.eta1, f.eta2}, mp50(x1d_rate), mp50(x1), mp50(x2),
                 LawState<mp50>{s.x1f, s.x2f, s.zeta1, s.zeta2, s.omega_hat}, q);
    const std::pair<double, mp50> outs[] = {{d.u1, q.u1},
                                            {d.alpha1, q.alpha1},
                                            {d.sigma_f, q.sigma_f},
                                            {d.dot.x1f, q.dot.x1f},
                                            {d.dot.x2f, q.dot.x2f},
                                            {d.dot.zeta1, q.dot.zeta1},
                                            {d.dot.zeta2, q.dot.zeta2},
                                            {d.dot.omega_hat, q.dot.omega_hat}};
    for (const auto& [dv, mv] : outs) {
      const double err = std::fabs(dv - static_cast<double>(mv));
      worst = std::max(worst, err);
      EXPECT_LE(err, kDoubleVsMp50Abs) << "sample " << i << ": " << dv << " vs " << mv.str(20);
    }
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
}

// ---------------------------------------------------------------------------------------------
// GiNaC: the same templates give the dV/dt the proof of Theorem 1 expands.

using GiNaC::ex;
using GiNaC::pow;
using GiNaC::realsymbol;
using GiNaC::sqrt;

struct Sym {
  realsymbol k11{"k11"}, k12{"k12"}, k21{"k21"}, k22{"k22"}, p{"p"}, q{"q"}, d1s{"delta1"},
      e1s{"epsilon1"}, d2s{"delta2"}, e2s{"epsilon2"}, l1{"lambda1"}, l2{"lambda2"}, l3{"lambda3"},
      J{"J_alpha"}, L{"L_a"}, me{"m_e"}, g{"g"};
  realsymbol w1{"w1"}, w2{"w2"}, z1s{"zeta1"}, z2s{"zeta2"}, om{"Omega_hat"}, dbar{"dbar1"};
  realsymbol eta1{"eta1"}, eta2{"eta2"}, z2{"z2"}, x1{"x1"}, x1d_rate{"x1d_rate"}, eps_f{"eps_f"},
      dx1f{"dx1f"}, d1{"d1"};

  LawConstants<ex> constants() const {
    ControlGains<ex> gn;
    gn.k11 = k11, gn.k12 = k12, gn.k21 = k21, gn.k22 = k22;
    gn.delta1 = d1s, gn.epsilon1 = e1s, gn.delta2 = d2s, gn.epsilon2 = e2s;
    gn.lambda1 = l1, gn.lambda2 = l2, gn.lambda3 = l3;
    return law_constants(gn, LawExponents<ex>{{p, true}, {q, true}, {1 + 2 * p, true}}, model());
  }
  ControlModel<ex> model() const { return {J, L, me, g}; }
  ErrorState<ex> state() const { return {w1, w2, z1s, z2s, om}; }
  ClosedLoopInputs<ex> inputs() const {
    ClosedLoopInputs<ex> in;
    in.eta1 = eta1, in.eta2 = eta2, in.z2 = z2, in.x1 = x1, in.x1d_rate = x1d_rate;
    in.eps_f = eps_f, in.dx1f = dx1f, in.d1 = d1;
    return in;
  }
  ex vdot() const {
    const auto s = state();
    return lyapunov_rate(s, closed_loop_rates(constants(), model(), s, inputs()), ex(dbar), ex(l1))
        .expand();
  }
};

TEST(ControlLawSymbolic, DvdtIsTheExpansionTheProofUses) {
  const Sym y;
  // By hand from (1), (31)-(38): with x1f = alpha1 + eps_f and x2 = w2 + x1f + zeta2,
  //   dw1/dt = eta1 w2 - k12 w1^q - k11 w1^(1+2p) S1 + k11 zeta1^p + k12 zeta1^q,
  //   dw2/dt = -k21 w2^p - k22 w2^q - eta1 z2 - Om w2 S2 + d1 + k21 zeta2^p + k22 zeta2^q
  //            + eta1 zeta1,
  // so that dV/dt is the sum below: the gravity term, x1f's rate, eta2 and dx1d/dt cancel.
  const ex N1 =
      (pow(y.w1, 2 + 2 * y.p) + y.d1s * y.d1s + y.e1s * y.e1s) /
      ((pow(y.w1, 2 + 2 * y.p) + y.e1s * y.e1s) * (pow(y.w1, 2 + 2 * y.p) + y.d1s * y.d1s));
  const ex S1 = sqrt(N1);
  const ex b = y.w2 * y.w2;
  const ex S2 =
      sqrt((b + y.d2s * y.d2s + y.e2s * y.e2s) / ((b + y.e2s * y.e2s) * (b + y.d2s * y.d2s)));
  const ex hand = y.w1 * (-y.k11 * pow(y.w1, 1 + 2 * y.p) * S1 - y.k12 * pow(y.w1, y.q) +
                          y.k11 * pow(y.z1s, y.p) + y.k12 * pow(y.z1s, y.q)) +
                  y.w2 * (-y.k21 * pow(y.w2, y.p) - y.k22 * pow(y.w2, y.q) - y.om * y.w2 * S2 +
                          y.d1 + y.k21 * pow(y.z2s, y.p) + y.k22 * pow(y.z2s, y.q)) +
                  y.z1s * (-y.k11 * pow(y.z1s, y.p) - y.k12 * pow(y.z1s, y.q)) +
                  y.z2s * (-y.k21 * pow(y.z2s, y.p) - y.k22 * pow(y.z2s, y.q)) +
                  (y.om - y.dbar) * (b * S2 - y.l2 * y.om - y.l3 * pow(y.om, y.q)) +
                  y.eta1 * y.w2 * (y.w1 + y.z1s - y.z2) + y.eta1 * y.z1s * y.eps_f;
  EXPECT_TRUE((y.vdot() - hand).expand().is_zero()) << (y.vdot() - hand).expand();
}

TEST(ControlLawSymbolic, DifferentiatorErrorAndZ2EnterOnlyThroughEta1) {
  const Sym y;
  const ex v = y.vdot();
  // eps_f = x1f - alpha1 enters as eta1 zeta1 eps_f (zero for t > t1, where x1f = alpha1).
  EXPECT_TRUE((v.coeff(y.eps_f, 1) - y.eta1 * y.z1s).expand().is_zero()) << v.coeff(y.eps_f, 1);
  EXPECT_EQ(v.degree(y.eps_f), 1);
  // The cross terms: eta1 w2 (z1 - z2) + eta1 zeta1 eps_f with z1 = w1 + zeta1 (32).
  const ex cross = v.coeff(y.eta1, 1) - y.w2 * (y.w1 + y.z1s - y.z2) - y.z1s * y.eps_f;
  EXPECT_TRUE(cross.expand().is_zero()) << cross;
  EXPECT_TRUE(v.subs(y.z2 == y.w1 + y.z1s).subs(y.eps_f == 0).expand().coeff(y.eta1, 1).is_zero());
  for (const ex& gone : {ex(y.dx1f), ex(y.x1d_rate), ex(y.eta2), ex(y.x1), ex(y.g), ex(y.J)}) {
    EXPECT_FALSE(v.has(gone)) << gone << " should cancel in dV/dt";
  }
}

TEST(ControlLawSymbolic, LyapunovRateIsTheChainRuleOfV) {
  const Sym y;
  const realsymbol r1("r_w1"), r2("r_w2"), r3("r_zeta1"), r4("r_zeta2"), r5("r_Om");
  const ErrorState<ex> s = y.state(), r{r1, r2, r3, r4, r5};
  const ex V = lyapunov_function(s, ex(y.dbar), ex(y.l1));
  const ex chain = V.diff(y.w1) * r1 + V.diff(y.w2) * r2 + V.diff(y.z1s) * r3 + V.diff(y.z2s) * r4 +
                   V.diff(y.om) * r5;
  EXPECT_TRUE((chain - lyapunov_rate(s, r, ex(y.dbar), ex(y.l1))).expand().is_zero());
}

TEST(ControlLawSymbolic, FormalPowersDifferentiateAsThePaperWrites) {
  const Sym y;
  // (36): d/dw1 of w1^(1+2p) S(w1^(2+2p)) uses d w1^r / dw1 = r w1^(r-1), no |.| or sign.
  const ex a1 =
      abs_pow_plus_one(ex(y.w1), ex(pow(y.w1, 1 + 2 * y.p)), SignedPower<ex>{1 + 2 * y.p, true});
  EXPECT_TRUE((a1 - pow(y.w1, 2 + 2 * y.p)).is_zero()) << a1;
  const ex d = a1.diff(y.w1);
  EXPECT_TRUE((d - (2 + 2 * y.p) * pow(y.w1, 1 + 2 * y.p)).expand().is_zero()) << d;
  EXPECT_FALSE(d.has(GiNaC::abs(GiNaC::wild())));
}

// ---------------------------------------------------------------------------------------------
// Parameter checks.

TEST(ControlLawValidation, ExponentsOutsideTheirRangeAreRefusedByName) {
  const auto msg = [](const Ratio& p, const Ratio& q) -> std::string {
    try {
      (void)law_exponents<double>(p, q);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(msg(Ratio{3, 5}, Ratio{5, 3}), "");
  EXPECT_NE(msg(Ratio{2, 3}, Ratio{5, 3}).find("p = 2/3"), std::string::npos);  // even numerator
  EXPECT_NE(msg(Ratio{1, 3}, Ratio{5, 3}).find("1/2 < p < 1 per (35)"), std::string::npos);
  EXPECT_NE(msg(Ratio{1, 1}, Ratio{5, 3}).find("1/2 < p < 1"), std::string::npos);
  EXPECT_NE(msg(Ratio{3, 5}, Ratio{3, 5}).find("q = 3/5"), std::string::npos);
  EXPECT_NE(msg(Ratio{3, 5}, Ratio{1, 1}).find("q > 1 per (35)"), std::string::npos);
}

TEST(ControlLawValidation, EachGainIsCheckedByName) {
  ControlGains<double> ok;
  ok.k11 = ok.k12 = ok.k21 = ok.k22 = ok.delta1 = ok.epsilon1 = ok.delta2 = ok.epsilon2 = 1;
  ok.lambda1 = ok.lambda2 = ok.lambda3 = ok.k1f = ok.k2f = ok.mu_f = 1;
  EXPECT_NO_THROW(validate_control_gains(ok));
  const std::pair<double ControlGains<double>::*, const char*> fields[] = {
      {&ControlGains<double>::k11, "k11 must be > 0 per (35)"},
      {&ControlGains<double>::k22, "k22 must be > 0 per (35)"},
      {&ControlGains<double>::epsilon1, "epsilon1 must be > 0 per (36)"},
      {&ControlGains<double>::delta2, "delta2 must be > 0 per (36)"},
      {&ControlGains<double>::lambda3, "lambda3 must be > 0 per (37)"},
      {&ControlGains<double>::k2f, "k2f must be > 0 per (33)"},
      {&ControlGains<double>::mu_f, "mu_f must be > 0 per (34)"}};
  for (const auto& [field, text] : fields) {
    for (double bad : {0.0, -1.0, HUGE_VAL, std::nan("")}) {
      ControlGains<double> g = ok;
      g.*field = bad;
      try {
        validate_control_gains(g);
        ADD_FAILURE() << text << ": " << bad << " accepted";
      } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), text);
      }
    }
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
