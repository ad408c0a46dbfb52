#include "symbolic/claims.hpp"

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/ginac_scalar.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;
using ppfxt::numeric::ClaimResult;
using ppfxt::numeric::Verdict;

namespace {

std::string str(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

const char* const kTestFile = "tests/symbolic/claims_test.cpp:";

ClaimResult from_residual(const ex& residual, const std::string& what) {
  ClaimResult r;
  r.samples = 0;
  if (residual.is_zero()) {
    r.verdict = Verdict::certified;
    r.evidence = what + ": GiNaC normal() of the difference is 0";
  } else {
    r.verdict = Verdict::fails;
    r.evidence = what + ": residual " + str(residual);
    r.witness = {{"residual", str(residual)}};
  }
  return r;
}

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string side_name(PfSide s) { return s == PfSide::lower ? "lower" : "upper"; }

}  // namespace

namespace {
// (x y)^r = x^r y^r for x, y > 0: GiNaC keeps powers of products with a non-integer exponent
// together; normalise each base first so its positive factors are visible, then split.
struct SplitPositivePowers : GiNaC::map_function {
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const ex base = GiNaC::normal(e.op(0).map(*this));
      const ex expo = e.op(1).map(*this);
      const ex nd = base.numer_denom();
      auto split = [&](const ex& b) -> ex {
        const ex f = GiNaC::factor(b);
        if (GiNaC::is_a<GiNaC::mul>(f)) {
          bool all_pos = true;
          for (std::size_t i = 0; i < f.nops(); ++i)
            all_pos = all_pos && f.op(i).info(GiNaC::info_flags::positive);
          if (all_pos) {
            ex r = 1;
            for (std::size_t i = 0; i < f.nops(); ++i) r *= GiNaC::pow(f.op(i), expo);
            return r;
          }
        }
        return GiNaC::pow(f, expo);
      };
      if (nd.op(0).info(GiNaC::info_flags::positive) ||
          GiNaC::is_a<GiNaC::mul>(GiNaC::factor(nd.op(0)))) {
        return split(nd.op(0)) / split(nd.op(1));
      }
      return GiNaC::pow(base, expo);
    }
    return e.map(*this);
  }
};
ex split_positive_powers(const ex& e) {
  SplitPositivePowers f;
  return f(e);
}
}  // namespace

// ---------------------------------------------------------------- (34)
static ex phi_residual(int sign) {
  // sigma = sign * s, s > 0; sig(x)^r = |x|^r sgn(x).
  const GiNaC::possymbol s("s"), mu("mu_f");
  const GiNaC::realsymbol sigma("sigma");
  const ex phi1 = sign * (GiNaC::pow(sigma * sign, GiNaC::numeric(1, 2)) +
                          mu * GiNaC::pow(sigma * sign, GiNaC::numeric(3, 2)));
  const ex dphi1 = phi1.diff(sigma);
  const ex phi2 = GiNaC::numeric(sign, 2) + 2 * mu * sigma +
                  GiNaC::numeric(3, 2) * mu * mu * sign * GiNaC::pow(sigma * sign, 2);
  return GiNaC::normal((phi1 * dphi1 - phi2).subs(sigma == sign * s).expand());
}

// ---------------------------------------------------------------- PF limits at Ts
int pf_continuity_failure(PfVariant v, PfSide side, bool as_printed, int order,
                          std::string* evidence) {
  const auto& s = syms();
  const GiNaC::possymbol X("X"), Y("Y");
  const ex a = v == PfVariant::exp                                             ? ex(0)
               : side == PfSide::lower || (as_printed && v == PfVariant::coth) ? ex(s.a_l)
                                                                               : ex(s.a_u);
  ex k = pf_stable(v, side, as_printed) - (side == PfSide::lower ? -s.einf_l : ex(s.einf_u));
  for (int ord = 0; ord <= order; ++ord) {
    // X -> inf as t -> Ts-: exp: X = Ts/tau; others: X = a t/tau.
    GiNaC::exmap m;
    if (v == PfVariant::exp) {
      m[s.tau] = s.Ts / X;
      m[s.t] = s.Ts - s.Ts / X;
    } else {
      m[s.t] = s.Ts * X / (a + X);
      m[s.tau] = s.Ts * a / (a + X);
    }
    const ex at = exp_to_monomials(k.subs(m), {X}, {1 / Y});
    const ex nd = GiNaC::normal(at).numer_denom();
    const ex num0 = nd.op(0).subs(Y == 0).expand();
    const ex den0 = nd.op(1).subs(Y == 0).expand();
    if (!num0.is_zero() || den0.is_zero()) {
      if (evidence) {
        *evidence = "order " + std::to_string(ord) + ": numerator at Y=0: " + str(num0) +
                    ", denominator at Y=0: " + str(den0);
      }
      return ord;
    }
    k = k.diff(s.t) - k.diff(s.tau);
  }
  if (evidence) {
    *evidence = "for k = 0.." + std::to_string(order) +
                ", d^k(K - K_inf)/dt^k = Y N(X, Y) / D(X, Y) with Y = exp(-X), X -> inf as "
                "t -> Ts-, N, D polynomials and D(X, 0) a nonzero polynomial: the limit is 0";
  }
  return -1;
}

// ---------------------------------------------------------------- (13)
ex lemma3_derivative_residual(int a, bool* exact_attempted) {
  const GiNaC::possymbol x("x");
  const ex Ia = lemmas::lemma3_Ia<ex>(a, x);
  const ex diff = Ia.diff(x) - 1 / (1 + GiNaC::pow(x, a));
  // normal() can close the identity only when GiNaC has written every sin/cos((2k-1)pi/a) in
  // radicals; with cos(pi/7) etc. left symbolic it cannot (and is slow): report unproven.
  const bool radicals =
      !diff.has(GiNaC::sin(GiNaC::wild())) && !diff.has(GiNaC::cos(GiNaC::wild()));
  if (exact_attempted) *exact_attempted = radicals;
  return radicals ? GiNaC::normal(diff) : diff;
}

// ---------------------------------------------------------------- (31) eta1 > 0
std::vector<ex> eta1_nonpositive_terms(const ex& z1) {
  const auto& s = syms();
  const GiNaC::possymbol sl("sl"), su("su"), c1("c1"), c2("c2"), m("m"), n("n");
  const ex eta1 = z1.diff(s.e1) + z1.diff(s.sl) - z1.diff(s.su);
  const ex pos =
      eta1.subs(GiNaC::lst{s.sl == sl, s.su == su, s.c1 == c1, s.c2 == c2, s.m == m, s.n == n})
          .expand();
  std::vector<ex> bad;
  const auto check = [&](const ex& term) {
    if (!term.info(GiNaC::info_flags::positive)) bad.push_back(term);
  };
  if (GiNaC::is_a<GiNaC::add>(pos)) {
    for (std::size_t i = 0; i < pos.nops(); ++i) check(pos.op(i));
  } else {
    check(pos);
  }
  return bad;
}

// ---------------------------------------------------------------- (36)-(39)
const ControlSymbols& control_symbols() {
  static const ControlSymbols c;
  return c;
}

ex control_vdot() {
  const auto& c = control_symbols();
  using GiNaC::pow;
  using GiNaC::sqrt;
  const GiNaC::realsymbol k11("k11"), k12("k12"), k21("k21"), k22("k22"), p("p"), q("q"),
      delta1("delta1"), eps1("epsilon1"), delta2("delta2"), eps2("epsilon2"), Om("Omega_d"),
      dbar("dbar_1"), l1("lambda1"), l2("lambda2"), l3("lambda3"), epsf("eps_f"), d1("d1"),
      x1f_dot("x1f_dot"), JA("J_alpha"), LA("L_a"), g("g"), me("m_e"), x1("x1");
  const ex w1p = pow(c.w1, 2 + 2 * p);
  const ex N1 =
      (w1p + delta1 * delta1 + eps1 * eps1) / ((w1p + eps1 * eps1) * (w1p + delta1 * delta1));
  const ex N2 = (c.w2 * c.w2 + delta2 * delta2 + eps2 * eps2) /
                ((c.w2 * c.w2 + eps2 * eps2) * (c.w2 * c.w2 + delta2 * delta2));
  // (36): alpha1 - x1d_dot
  const ex alpha1_minus_x1d_dot =
      -(c.eta2 + k12 * pow(c.w1, q) + k11 * pow(c.w1, 1 + 2 * p) * sqrt(N1)) / c.eta1;
  // (32) with x_{1,f} = alpha1 + eps_f: e1' = x2 - x1d' = w2 + x_{1,f} + zeta2 - x1d'
  const ex e1_dot = c.w2 + c.zeta2 + epsf + alpha1_minus_x1d_dot;
  const ex z1_dot = c.eta1 * e1_dot + c.eta2;  // (31)
  const ex zeta1_dot =
      -k11 * pow(c.zeta1, p) - k12 * pow(c.zeta1, q) + c.eta1 * epsf + c.eta1 * c.zeta2;   // (35)
  const ex zeta2_dot = -k21 * pow(c.zeta2, p) - k22 * pow(c.zeta2, q) - c.eta1 * c.zeta1;  // (35)
  const ex u1 = JA / LA *
                (-k21 * pow(c.w2, p) - k22 * pow(c.w2, q) + g / JA * me * LA * GiNaC::cos(x1) +
                 x1f_dot - c.eta1 * c.z2 - Om * c.w2 * sqrt(N2));               // (36)
  const ex x2_dot = LA / JA * u1 - g / JA * me * LA * GiNaC::cos(x1) + d1;      // (1)
  const ex w1_dot = z1_dot - zeta1_dot;                                         // (32)
  const ex w2_dot = x2_dot - x1f_dot - zeta2_dot;                               // (32)
  const ex Om_dot = l1 * (c.w2 * c.w2 * sqrt(N2) - l2 * Om - l3 * pow(Om, q));  // (37)
  // (38): V = (Omega - dbar)^2 / (2 lambda1) + sum (w_i^2 + zeta_i^2)/2
  return ((Om - dbar) * Om_dot / l1 + c.w1 * w1_dot + c.w2 * w2_dot + c.zeta1 * zeta1_dot +
          c.zeta2 * zeta2_dot)
      .subs(epsf == 0)  // t > t1: the fixed-time differentiator (33) is exact, x_{1,f} = alpha1
      .expand();
}

ex control_cross_terms(const ex& reading) {
  const auto& c = control_symbols();
  return control_vdot().subs(c.z2 == reading).expand().coeff(c.eta1, 1);
}

// ---------------------------------------------------------------- registration
void register_symbolic_claims(ppfxt::numeric::Registry& reg) {
  using ppfxt::numeric::ClaimSpec;
  using ppfxt::numeric::Finding;
  using ppfxt::numeric::RunContext;

  reg.add(ClaimSpec{"sym.phi2_eq_phi1_dphi1", "(34)",
                    "phi2(sigma) = phi1(sigma) phi1'(sigma) for the differentiator (33)-(34)",
                    std::string(kTestFile) + "SymbolicClaims.Phi2IsPhi1TimesDerivative",
                    [](const RunContext&) {
                      const ex rp = phi_residual(+1), rn = phi_residual(-1);
                      ClaimResult r = from_residual(rp + rn, "sigma > 0 and sigma < 0");
                      if (!rp.is_zero() || !rn.is_zero()) {
                        r.witness = {{"sigma>0", str(rp)}, {"sigma<0", str(rn)}};
                      }
                      return r;
                    }});

  reg.add(ClaimSpec{
      "pf.constants", "(28)",
      "c_1l..c_3u: 2e^b/(e^2b+1) = sech b, 2e^b/(e^2b-1) = csch b, 2/(e^2b-1) = coth b - 1",
      std::string(kTestFile) + "SymbolicClaims.PfConstants", [](const RunContext&) {
        const GiNaC::possymbol b("b"), EB("EB");
        ex total = 0;
        std::string ev;
        const std::pair<PfVariant, ex> cases[] = {
            {PfVariant::sech, 1 / GiNaC::cosh(b)},
            {PfVariant::csch, 1 / GiNaC::sinh(b)},
            {PfVariant::coth, GiNaC::cosh(b) / GiNaC::sinh(b) - 1}};
        for (const auto& [v, target] : cases) {
          const ex res =
              GiNaC::normal(exp_to_monomials(lemmas::pf_constant<ex>(v, b) - target, {b}, {EB}));
          ev += std::string(lemmas::pf_name(v)) + ": " + str(res) + "; ";
          total += GiNaC::abs(res);
        }
        ClaimResult r = from_residual(total.is_zero() ? ex(0) : total, "residuals " + ev);
        return r;
      }});

  for (PfVariant v : all_pf_variants()) {
    for (PfSide side : {PfSide::lower, PfSide::upper}) {
      const std::string id = std::string("pf.") + std::string(lemmas::pf_name(v)) + "." +
                             side_name(side) + ".boundary";
      const bool misprint_case = v == PfVariant::coth && side == PfSide::upper;
      reg.add(ClaimSpec{
          id, misprint_case ? "(28)" : "(21)-(28)",
          side == PfSide::lower
              ? "K_l(0) = e1(0) - Delta, K_l -> -e_inf at Ts, derivatives continuous at Ts"
              : "K_u(0) = e1(0) + Delta_bar, K_u -> ebar_inf at Ts, derivatives continuous at Ts",
          std::string(kTestFile) + "SymbolicClaims.PfBoundaryAndContinuity",
          [v, side, misprint_case](const RunContext&) {
            const auto& s = syms();
            const GiNaC::possymbol EB("EB"), EC("EC");
            auto start_residual = [&](bool as_printed) {
              const ex k0 = pf_template(v, side, as_printed).subs(s.t == 0);
              const ex want = side == PfSide::lower ? s.e0 - s.delta_l : s.e0 + s.delta_u;
              return GiNaC::normal(exp_to_monomials(k0 - want, {s.b_l, s.b_u}, {EB, EC}));
            };
            std::string cont_ev;
            const int fail = pf_continuity_failure(v, side, false, kContinuityOrder, &cont_ev);
            const ex start = start_residual(false);
            ClaimResult r;
            if (start.is_zero() && fail < 0) {
              r.verdict = Verdict::certified;
              r.evidence = "K(0) - target normalises to 0; " + cont_ev;
            } else {
              r.verdict = Verdict::fails;
              r.evidence = "K(0) residual " + str(start) + "; " + cont_ev;
              r.witness = {{"start_residual", str(start)}, {"continuity", cont_ev}};
            }
            if (misprint_case) {
              const ex printed = start_residual(true);
              std::string pev;
              const int pfail = pf_continuity_failure(v, side, true, kContinuityOrder, &pev);
              if (!printed.is_zero() && r.verdict == Verdict::certified) {
                r.verdict = Verdict::misprint;
                r.witness = {{"as_printed_start_residual", str(printed)},
                             {"as_printed_continuity_fails_at_order", pfail}};
                r.evidence =
                    "as printed (coth(a_l t/(Ts-t) + b_l) with c_3u(b_u)) K_3u(0) - "
                    "(e1(0) + Delta_bar) = " +
                    str(printed) +
                    " (nonzero unless b_l = b_u); corrected (a_u, b_u): " + r.evidence;
                r.findings.push_back(Finding{
                    "(28)",
                    "K_3u uses a_l, b_l inside coth while c_3u uses b_u: K_3u(0) != e1(0) + "
                    "Delta_bar unless b_l = b_u; the corrected form uses a_u, b_u",
                    "GiNaC: K_3u(0) - (e1(0) + Delta_bar) = " + str(printed) +
                        " (EB = exp(b_l), EC = exp(b_u)); with (a_u, b_u) the residual is 0"});
              }
            }
            return r;
          }});
    }
  }

  reg.add(ClaimSpec{
      "pf.generated_form", "(21)-(28)",
      "the overflow-free exp(-x) form of the generated code equals the printed PF (K and dK/dt)",
      std::string(kTestFile) + "SymbolicClaims.GeneratedFormEqualsTemplate", [](const RunContext&) {
        ex total = 0;
        std::string ev;
        for (PfVariant v : all_pf_variants()) {
          for (PfSide side : {PfSide::lower, PfSide::upper}) {
            for (bool d : {false, true}) {
              const ex res = pf_stable_residual(v, side, false, d);
              if (!res.is_zero()) ev += std::string(lemmas::pf_name(v)) + " " + str(res) + "; ";
              total += GiNaC::abs(res);
            }
          }
        }
        return from_residual(total.is_zero() ? ex(0) : total, "16 identities " + ev);
      }});

  reg.add(ClaimSpec{
      "sym.eta_chain_rule", "(31)",
      "dz1/dt = eta1 de1/dt + eta2: the generated two-layer eta1, eta2 (UBF on s_l, s_u times "
      "dK/dt) equal the direct derivatives of z1(t, e1) for every UBF x PF pair",
      std::string(kTestFile) + "SymbolicClaims.EtaChainRule", [](const RunContext&) {
        const auto& s = syms();
        ex total = 0;
        for (UbfVariant u : all_ubf_variants()) {
          const UbfLayer l = ubf_layer(u);
          for (PfVariant v : all_pf_variants()) {
            const FullEta f = full_eta(u, v, false);
            const GiNaC::exmap m{
                {s.sl, s.e1 - f.Kl}, {s.su, f.Ku - s.e1}, {s.dKl, f.dKl}, {s.dKu, f.dKu}};
            total += GiNaC::abs(GiNaC::normal(l.eta1.subs(m) - f.eta1)) +
                     GiNaC::abs(GiNaC::normal(l.eta2.subs(m) - f.eta2));
          }
        }
        return from_residual(total.is_zero() ? ex(0) : total, "12 pairs, eta1 and eta2");
      }});

  reg.add(ClaimSpec{
      "ubf.ubf30_of_ubf29", "(30)",
      "UBF (30) = e1 + (29)/2 (the printed fractions with P = (K_l - e1)^m, Q = (K_u - e1)^n)",
      std::string(kTestFile) + "SymbolicClaims.Ubf30OfUbf29", [](const RunContext&) {
        const auto& s = syms();
        const GiNaC::realsymbol P("P"), Q("Q");
        const ex printed30 = (P * s.e1 + s.c1) / (2 * P) + (Q * s.e1 + s.c2) / (2 * Q);
        const ex printed29 = s.c1 / P + s.c2 / Q;
        const ex r1 = GiNaC::normal(printed30 - (s.e1 + printed29 / 2));
        // The lemmas/ templates on the positive distances: (K_l - e1)^m = -s_l^m.
        const ex t29 = lemmas::ubf_z1<ex>(UbfVariant::ubf29, s.e1, s.sl, s.su, s.ubf_params());
        const ex t30 = lemmas::ubf_z1<ex>(UbfVariant::ubf30, s.e1, s.sl, s.su, s.ubf_params());
        const ex r2 = GiNaC::normal(t30 - (s.e1 + t29 / 2));
        const ex r3 = GiNaC::normal(t29 - printed29.subs(GiNaC::lst{P == -GiNaC::pow(s.sl, s.m),
                                                                    Q == GiNaC::pow(s.su, s.n)}));
        return from_residual(r1 + r2 + r3, "printed, templates, and template (29) vs printed (29)");
      }});

  reg.add(ClaimSpec{
      "lemma3.Ia_derivative", "(13)", "d/dx I_a(x) = 1/(1 + x^a) for a = 2..16",
      std::string(kTestFile) + "SymbolicClaims.Lemma3Derivative", [](const RunContext&) {
        ClaimResult r;
        std::string exact_for, numeric_for;
        double worst = 0;
        bool bad = false;
        for (int a = 2; a <= 16; ++a) {
          bool attempted = false;
          const ex res = lemma3_derivative_residual(a, &attempted);
          if (attempted && !res.is_zero()) bad = true;
          if (res.is_zero()) {
            exact_for += std::to_string(a) + " ";
            continue;
          }
          // GiNaC leaves cos((2k-1) pi/a) unevaluated when it has no radical form it knows:
          // the residual is a rational function whose numerator must vanish; check its
          // coefficients at 60 digits (not a proof).
          const int saved = GiNaC::Digits;
          GiNaC::Digits = 60;
          double worst_a = 0;
          for (double xv : {0.0, 0.25, 0.5, 1.0, 2.0, 7.0}) {
            const GiNaC::possymbol xs("x");
            const ex Ia = lemmas::lemma3_Ia<ex>(a, xs);
            const ex val =
                (Ia.diff(xs) - 1 / (1 + GiNaC::pow(xs, a))).subs(xs == exact(xv)).evalf();
            worst_a = std::max(worst_a, GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(val)).to_double());
          }
          GiNaC::Digits = saved;
          worst = std::max(worst, worst_a);
          numeric_for += std::to_string(a) + " ";
          if (worst_a > 1e-50) bad = true;
        }
        if (bad) {
          r.verdict = Verdict::fails;
        } else if (numeric_for.empty()) {
          r.verdict = Verdict::certified;
        } else {
          r.verdict = Verdict::holds;
        }
        r.evidence =
            "exact (normal() = 0) for a = " + exact_for +
            (numeric_for.empty() ? std::string()
                                 : "; for a = " + numeric_for +
                                       "GiNaC keeps cos((2k-1)pi/a) symbolic (no radical form) and "
                                       "normal() cannot close it: 60-digit residual at x in {0, "
                                       "1/4, 1/2, 1, 2, 7} <= " +
                                       sci(worst));
        r.worst = {{"residual_60_digits", worst}};
        r.samples = 15;
        return r;
      }});

  reg.add(ClaimSpec{
      "lemma3.a2_is_lemma2", "Lemma 3", "Lemma 3 with a = 2 (q = 2 - p) is Lemma 2",
      std::string(kTestFile) + "SymbolicClaims.Lemma3WithA2IsLemma2", [](const RunContext&) {
        // tau = 1/(1 + omega), omega > 0, so that tau > 0 and 1 - tau > 0 are visible to GiNaC
        // (powers of positive products split); p = 1/(1 + pi_) keeps 0 < p < 1.
        const GiNaC::possymbol pp("pp"), mu1("mu1"), mu2("mu2"), mu3("mu3"), omega("omega");
        const ex tau = 1 / (1 + omega), p = 1 / (1 + pp);
        const lemmas::SettlingParams<ex> sp{p, 2 - p, mu1, mu2, mu3, tau};
        // Compare split by split (max has no symbolic meaning).
        const ex n3 =
            GiNaC::normal(split_positive_powers(lemmas::settling_time_lemma3_T3<ex>(2, sp) -
                                                lemmas::settling_time_lemma2_split6<ex>(sp)));
        const ex n4 =
            GiNaC::normal(split_positive_powers(lemmas::settling_time_lemma3_T4<ex>(2, sp) -
                                                lemmas::settling_time_lemma2_split7<ex>(sp)));
        ClaimResult r = from_residual(GiNaC::normal(n3) + GiNaC::normal(n4),
                                      "T3 - split (6) and T4 - split (7)");
        if (!r.witness.is_null()) r.witness = {{"T3-split6", str(n3)}, {"T4-split7", str(n4)}};
        return r;
      }});

  for (UbfVariant u : all_ubf_variants()) {
    reg.add(ClaimSpec{
        std::string("ubf.") + std::string(lemmas::ubf_name(u)) + ".eta1_positive", "(31)",
        "eta1 = dz1/de1 > 0 everywhere inside the funnel (the non-singular claim)",
        std::string(kTestFile) + "SymbolicClaims.Eta1Positive", [u](const RunContext&) {
          const auto& s = syms();
          const ex z1 = lemmas::ubf_z1<ex>(u, s.e1, s.sl, s.su, s.ubf_params());
          const std::vector<ex> bad = eta1_nonpositive_terms(z1);
          ClaimResult r;
          if (bad.empty()) {
            r.verdict = Verdict::certified;
            const ex eta1 = (z1.diff(s.e1) + z1.diff(s.sl) - z1.diff(s.su)).expand();
            r.evidence =
                "eta1 = " + str(eta1) + ": every term is positive for s_l, s_u, c1, c2, m, n > 0";
          } else {
            r.verdict = Verdict::fails;
            std::string t;
            for (const auto& b : bad) t += str(b) + "; ";
            r.evidence = "terms not shown positive: " + t;
            r.witness = {{"terms", t}};
          }
          return r;
        }});
  }

  reg.add(ClaimSpec{
      "control.z2_reading", "(36)",
      "u1 of (36) uses z2 (never defined); with the right reading the eta1 cross terms of dV/dt "
      "(38) along (32)-(37) cancel, as (39) needs",
      std::string(kTestFile) + "SymbolicClaims.ControlLawZ2Reading", [](const RunContext&) {
        const auto& c = control_symbols();
        const std::pair<std::string, ex> readings[] = {{"z2 := z1 = w1 + zeta1", c.w1 + c.zeta1},
                                                       {"z2 := w1", c.w1},
                                                       {"z2 := zeta1", c.zeta1},
                                                       {"z2 := w2", c.w2},
                                                       {"z2 := 0", 0}};
        ClaimResult r;
        nlohmann::json res = nlohmann::json::object();
        std::string cancelling;
        for (const auto& [name, e] : readings) {
          const ex cross = control_cross_terms(e);
          res[name] = str(cross);
          if (cross.is_zero() && cancelling.empty()) cancelling = name;
        }
        if (cancelling.empty()) {
          r.verdict = Verdict::fails;
          r.evidence = "no reading cancels the eta1 cross terms";
        } else {
          r.verdict = Verdict::misprint;
          r.evidence =
              "as printed z2 is undefined; the eta1 terms of dV/dt (t > t1, x_{1,f} = "
              "alpha1) are eta1 w2 (z1 - z2): they cancel only for " +
              cancelling;
          r.findings.push_back(Finding{
              "(36)",
              "u1 uses z2, which the paper never defines; the cross terms of dV/dt cancel as (39) "
              "needs only for z2 := z1 (= w1 + zeta1)",
              "GiNaC, coefficient of eta1 in dV/dt along (32)-(37) for t > t1: " + res.dump()});
        }
        r.witness = res;
        return r;
      }});
}

}  // namespace ppfxt::symbolic
