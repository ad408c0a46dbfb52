#include "numeric/claims/identities.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "lemmas/lemma2.hpp"
#include "lemmas/lemma3.hpp"
#include "numeric/claims/identities_theorem1.hpp"
#include "symbolic/canonical_text.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/ginac_scalar.hpp"
#include "symbolic/radicals.hpp"

namespace ppfxt::symbolic {

using GiNaC::ex;
using lemmas::PfSide, lemmas::PfVariant, lemmas::UbfVariant;
using ppfxt::numeric::ClaimResult, ppfxt::numeric::Finding, ppfxt::numeric::Verdict;

namespace {

/// Evidence text of an expression: the same in every run (symbolic/canonical_text.hpp).
std::string str(const ex& e) { return canonical_text(e); }
/// Evidence text of a residual (a rational function in its atoms): one canonical fraction.
std::string residual_str(const ex& e) { return canonical_fraction_text(e); }

const char* const kTestFile = "tests/numeric/claims/identities_test.cpp:";

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string side_name(PfSide s) { return s == PfSide::lower ? "lower" : "upper"; }

}  // namespace

// ---------------------------------------------------------------- (34)
namespace {
ex phi_residual(int sign, const Phi2Coefficients& c) {
  // sigma = sign * s, s > 0; sig(x)^r = |x|^r sgn(x).
  const GiNaC::possymbol s("s"), mu("mu_f");
  const GiNaC::realsymbol sigma("sigma");
  const ex phi1 = sign * (GiNaC::pow(sigma * sign, GiNaC::numeric(1, 2)) +
                          mu * GiNaC::pow(sigma * sign, GiNaC::numeric(3, 2)));
  const ex dphi1 = phi1.diff(sigma);
  const ex phi2 =
      c.c_sgn * sign + c.c_lin * mu * sigma + c.c_sq * mu * mu * sign * GiNaC::pow(sigma * sign, 2);
  return GiNaC::normal((phi1 * dphi1 - phi2).subs(sigma == sign * s).expand());
}
}  // namespace

// ---------------------------------------------------------------- PF limits at Ts
int pf_continuity_failure(PfVariant v, PfSide side, bool as_printed, int order,
                          std::string* evidence) {
  return pf_continuity_failure_of(pf_stable(v, side, as_printed), v, side, as_printed, order,
                                  evidence);
}

int pf_continuity_failure_of(const ex& k_stable, PfVariant v, PfSide side, bool as_printed,
                             int order, std::string* evidence) {
  const auto& s = syms();
  const GiNaC::possymbol X("X"), Y("Y");
  const ex a = v == PfVariant::exp                                             ? ex(0)
               : side == PfSide::lower || (as_printed && v == PfVariant::coth) ? ex(s.a_l)
                                                                               : ex(s.a_u);
  ex k = k_stable - (side == PfSide::lower ? -s.einf_l : ex(s.einf_u));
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
        *evidence = "order " + std::to_string(ord) + ": numerator at Y=0: " + residual_str(num0) +
                    ", denominator at Y=0: " + residual_str(den0);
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
  return lemma3_derivative_residual_of(template_lemma3_ia(), a, exact_attempted);
}

ex lemma3_derivative_residual_of(const IaFn& ia, int a, bool* exact_attempted) {
  const GiNaC::possymbol x("x");
  const ex Ia = ia(a, x);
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

// ---------------------------------------------------------------- witnesses
namespace {

/// Working precision of the witness balls: 256 bits leave the enclosure of a difference of O(1)
/// terms near 1e-70 wide, far below any residual a wrong identity leaves at a generic point.
constexpr long kWitnessPrecisionBits = 256;
/// Digits of a witness value printed (Arb's "[mid +/- rad]", an enclosure).
constexpr long kWitnessDigits = 12;
/// The values the witness points give the symbols: distinct positive rationals over [1/5, 5],
/// so that no two symbols of a point are equal (an identity true only on a diagonal, b_l = b_u
/// say, is not hidden) and the points differ from each other.
const GiNaC::numeric kPointValues[] = {{3, 7}, {5, 4},  {2, 3},  {7, 5},  {4, 9},  {9, 7},
                                       {5, 8}, {11, 6}, {1, 5},  {13, 9}, {8, 13}, {17, 10},
                                       {5, 1}, {3, 11}, {12, 5}, {7, 3}};
constexpr std::size_t kPointValueCount = std::size(kPointValues);
/// Strides of the assignment of kPointValues to (symbol j, point k): value (7 j + 3 k) mod 16,
/// 7 coprime to 16, so the symbols of one point get distinct values (up to 16 symbols).
constexpr std::size_t kSymbolStride = 7, kPointStride = 3;

void collect_symbols(const ex& e, std::map<std::string, ex>& out) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    out.emplace(GiNaC::ex_to<GiNaC::symbol>(e).get_name(), e);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

std::string integer_text(const GiNaC::numeric& n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

Ball ball_of(const GiNaC::numeric& q) {
  return Ball::from_string(integer_text(q.numer())) / Ball::from_string(integer_text(q.denom()));
}

}  // namespace

std::vector<GiNaC::exmap> independent_points(const ex& e, const std::vector<ex>& also) {
  std::map<std::string, ex> syms_by_name;
  collect_symbols(e, syms_by_name);
  for (const auto& a : also) collect_symbols(a, syms_by_name);
  std::vector<GiNaC::exmap> points(kWitnessPoints);
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::size_t j = 0;
    for (const auto& [name, sym] : syms_by_name) {
      points[k][sym] = kPointValues[(kSymbolStride * j + kPointStride * k) % kPointValueCount];
      ++j;
    }
  }
  return points;
}

std::optional<Ball> enclose(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& q = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!q.is_rational()) return std::nullopt;
    return ball_of(q);
  }
  if (e.is_equal(GiNaC::Pi)) return Ball::pi();
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    Ball acc = sum ? Ball(0) : Ball(1);
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const std::optional<Ball> b = enclose(e.op(i));
      if (!b) return std::nullopt;
      acc = sum ? acc + *b : acc * *b;
    }
    return acc;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const std::optional<Ball> base = enclose(e.op(0));
    if (!base) return std::nullopt;
    const ex& k = e.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_integer()) {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(k);
      if (n.is_negative() && base->contains_zero()) return std::nullopt;
      if (GiNaC::abs(n) > GiNaC::numeric(1 << 20))
        return std::nullopt;  // no exponent that large here
      return pow(*base, n.to_int());
    }
    if (!base->certainly_positive()) return std::nullopt;  // a real power needs a base > 0
    const std::optional<Ball> x = enclose(k);
    if (!x) return std::nullopt;
    return pow(*base, *x);
  }
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
    const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const std::optional<Ball> a = enclose(e.op(0));
    if (!a) return std::nullopt;
    if (f == "exp") return exp(*a);
    if (f == "log") return a->certainly_positive() ? std::optional<Ball>(log(*a)) : std::nullopt;
    if (f == "sin") return sin(*a);
    if (f == "cos") return cos(*a);
    if (f == "atan") return atan(*a);
    if (f == "sinh") return sinh(*a);
    if (f == "cosh") return cosh(*a);
    if (f == "tanh") return tanh(*a);
    if (f == "abs") return abs(*a);
  }
  return std::nullopt;
}

nlohmann::json residual_witness(const NamedResidual& r) {
  const ex& e = r.difference ? *r.difference : r.residual;
  const std::vector<GiNaC::exmap> points = r.points.empty() ? independent_points(e) : r.points;
  BallPrecision precision(kWitnessPrecisionBits);
  for (const auto& point : points) {
    std::optional<Ball> value;
    try {
      value = enclose(e.subs(point));
    } catch (const std::exception&) {
      continue;  // GiNaC met a pole at this point (division by zero): not a point of the domain
    }
    if (!value || !value->is_finite() || value->contains_zero()) continue;
    nlohmann::json at = nlohmann::json::object();
    for (const auto& [sym, v] : point) at[str(sym)] = str(v);
    return {{"point", at}, {"value", value->str(kWitnessDigits)}};
  }
  return nullptr;
}

// ---------------------------------------------------------------- checks
ClaimResult from_residuals(const std::vector<NamedResidual>& residuals, const std::string& what) {
  ClaimResult r;
  nlohmann::json nonzero = nlohmann::json::object(), points = nlohmann::json::object();
  std::string listed, shown;
  for (const auto& res : residuals) {
    listed += (listed.empty() ? "" : "; ") + res.name + ": " + residual_str(res.residual);
    if (res.residual.is_zero()) continue;
    nonzero[res.name] = residual_str(res.residual);
    const nlohmann::json w = residual_witness(res);
    if (!w.is_null()) {
      points[res.name] = w;
      shown += (shown.empty() ? "" : "; ") + res.name + " = " + w["value"].get<std::string>() +
               " at " + w["point"].dump();
    }
  }
  const std::string counts = std::to_string(nonzero.size()) + " of " +
                             std::to_string(residuals.size()) + " residuals nonzero";
  if (nonzero.empty()) {
    r.verdict = Verdict::certified;
    r.evidence = what + ": GiNaC normal() of each of the " + std::to_string(residuals.size()) +
                 " differences is 0";
  } else if (!points.empty()) {
    r.verdict = Verdict::fails;
    r.evidence = what + ": " + counts + ", shown nonzero by Arb balls at a point: " + shown +
                 "; residuals: " + listed;
    r.witness = {{"residuals", nonzero}, {"points", points}};
  } else {
    r.verdict = Verdict::undecided;
    r.evidence = what + ": " + counts +
                 " after GiNaC normal(), but at none of the points tried do Arb balls exclude 0 "
                 "(normal() does not decide identities with symbolic exponents or radicals): "
                 "neither proven nor refuted; residuals: " +
                 listed;
    r.worst = {{"nonzero_residuals", nonzero}};
  }
  return r;
}

ClaimResult check_phi2(const Phi2Coefficients& c) {
  return from_residuals({{"sigma > 0", phi_residual(+1, c)}, {"sigma < 0", phi_residual(-1, c)}},
                        "phi2 - phi1 phi1' for both signs of sigma_f");
}

PfConstantFn printed_pf_constants() {
  return [](PfVariant v, const ex& b) { return lemmas::pf_constant<ex>(v, b); };
}

ClaimResult check_pf_constants(const PfConstantFn& c) {
  const GiNaC::possymbol b("b"), EB("EB");
  const std::pair<PfVariant, ex> cases[] = {{PfVariant::sech, 1 / GiNaC::cosh(b)},
                                            {PfVariant::csch, 1 / GiNaC::sinh(b)},
                                            {PfVariant::coth, GiNaC::cosh(b) / GiNaC::sinh(b) - 1}};
  std::vector<NamedResidual> res;
  for (const auto& [v, target] : cases) {
    res.push_back({std::string(lemmas::pf_name(v)),
                   GiNaC::normal(exp_to_monomials(c(v, b) - target, {b}, {EB})), c(v, b) - target});
  }
  return from_residuals(res, "c_1 - sech b, c_2 - csch b, c_3 - (coth b - 1)");
}

PfForms derivation_pf_forms() { return {pf_template, pf_stable, pf_stable_dt}; }

namespace {
/// K(0) - (e1(0) -/+ Delta) of the template, normalised, with the difference itself.
NamedResidual pf_start_residual(const PfForms& f, PfVariant v, PfSide side, bool as_printed) {
  const auto& s = syms();
  const GiNaC::possymbol EB("EB"), EC("EC");
  const ex k0 = f.tmpl(v, side, as_printed).subs(s.t == 0);
  const ex want = side == PfSide::lower ? s.e0 - s.delta_l : s.e0 + s.delta_u;
  return {"K(0) - target", GiNaC::normal(exp_to_monomials(k0 - want, {s.b_l, s.b_u}, {EB, EC})),
          k0 - want};
}
}  // namespace

ClaimResult check_pf_boundary(PfVariant v, PfSide side, const PfForms& f) {
  const bool misprint_case = v == PfVariant::coth && side == PfSide::upper;
  std::string cont_ev;
  const int fail = pf_continuity_failure_of(f.stable(v, side, false), v, side, false,
                                            kContinuityOrder, &cont_ev);
  const NamedResidual start = pf_start_residual(f, v, side, false);
  ClaimResult r;
  const nlohmann::json start_witness =
      start.residual.is_zero() ? nlohmann::json(nullptr) : residual_witness(start);
  if (start.residual.is_zero() && fail < 0) {
    r.verdict = Verdict::certified;
    r.evidence = "K(0) - target normalises to 0; " + cont_ev;
  } else if (!start_witness.is_null()) {
    r.verdict = Verdict::fails;
    r.evidence = "K(0) residual " + residual_str(start.residual) + ", by Arb balls " +
                 start_witness["value"].get<std::string>() + " at " +
                 start_witness["point"].dump() + "; " + cont_ev;
    r.witness = {{"start_residual", residual_str(start.residual)},
                 {"start_point", start_witness},
                 {"continuity", cont_ev}};
  } else {
    // A start residual no point shows nonzero, or a limit the Y = exp(-X) argument does not
    // close: the method did not decide (a form that reaches K_inf only polynomially is not shown
    // discontinuous by it).
    r.verdict = Verdict::undecided;
    r.evidence = "not proven: K(0) residual " + residual_str(start.residual) +
                 (start.residual.is_zero() ? "" : " (not shown nonzero at a point)") + "; " +
                 (fail >= 0 ? "the limit argument does not close at " : "") + cont_ev;
  }
  if (misprint_case && r.verdict == Verdict::certified) {
    const NamedResidual printed = pf_start_residual(f, v, side, true);
    std::string pev;
    const int pfail =
        pf_continuity_failure_of(f.stable(v, side, true), v, side, true, kContinuityOrder, &pev);
    const nlohmann::json printed_witness =
        printed.residual.is_zero() ? nlohmann::json(nullptr) : residual_witness(printed);
    if (!printed_witness.is_null()) {
      // The residual at b_l = b_u, where the printed b_l and the c_3u's b_u agree.
      const auto& s = syms();
      const GiNaC::possymbol EC("EC");
      const ex at_equal =
          GiNaC::normal(exp_to_monomials(printed.difference->subs(s.b_l == s.b_u), {s.b_u}, {EC}));
      const std::string equal_case =
          at_equal.is_zero()
              ? "vanishes at b_l = b_u (GiNaC: with b_l := b_u it normalises to 0)"
              : "is nonzero even at b_l = b_u (GiNaC: with b_l := b_u it normalises to " +
                    residual_str(at_equal) + ")";
      const std::string shown = "by Arb balls " + printed_witness["value"].get<std::string>() +
                                " at " + printed_witness["point"].dump();
      r.verdict = Verdict::misprint;
      r.witness = {{"as_printed_start_residual", residual_str(printed.residual)},
                   {"as_printed_start_point", printed_witness},
                   {"as_printed_continuity_fails_at_order", pfail}};
      r.evidence =
          "as printed (coth(a_l t/(Ts-t) + b_l) with c_3u(b_u)) K_3u(0) - (e1(0) + Delta_bar) = " +
          residual_str(printed.residual) + " (" + shown + "; it " + equal_case +
          "); corrected (a_u, b_u): " + r.evidence;
      r.findings.push_back(Finding{
          "(28)",
          "K_3u uses a_l, b_l inside coth while c_3u uses b_u: K_3u(0) - (e1(0) + Delta_bar) is "
          "nonzero " +
              shown + " and " + equal_case + "; the corrected form uses a_u, b_u",
          "GiNaC: K_3u(0) - (e1(0) + Delta_bar) = " + residual_str(printed.residual) +
              " (EB = exp(b_l), EC = exp(b_u)), " + shown + "; it " + equal_case +
              "; with (a_u, b_u) the residual normalises to 0"});
    } else if (!printed.residual.is_zero()) {
      r.verdict = Verdict::undecided;
      r.evidence = "corrected (a_u, b_u): " + r.evidence + "; as printed the K_3u(0) residual " +
                   residual_str(printed.residual) + " is not shown nonzero at a point";
    }
  }
  return r;
}

namespace {
/// A PF identity's difference in t (tau = Ts - t).
ex pf_difference(const ex& lhs, const ex& rhs) {
  const auto& s = syms();
  return (lhs - rhs).subs(s.tau == s.Ts - s.t);
}
/// Witness points of a PF identity: every parameter positive, 0 < t < Ts (t = 1/3, Ts = 4/3).
std::vector<GiNaC::exmap> pf_points(const ex& e) {
  const auto& s = syms();
  std::vector<GiNaC::exmap> points = independent_points(e, {s.t, s.Ts});
  for (auto& p : points) {
    p.erase(s.tau);
    p[s.t] = GiNaC::numeric(1, 3);
    p[s.Ts] = GiNaC::numeric(4, 3);
  }
  return points;
}
}  // namespace

ClaimResult check_pf_generated_form(const PfForms& f) {
  std::vector<NamedResidual> res;
  for (PfVariant v : all_pf_variants()) {
    for (PfSide side : {PfSide::lower, PfSide::upper}) {
      const ex tmpl = f.tmpl(v, side, false);
      const std::string name = std::string(lemmas::pf_name(v)) + " " + side_name(side);
      const ex stable = f.stable(v, side, false), stable_dt = f.stable_dt(v, side, false);
      const ex dt = tmpl.diff(syms().t);
      res.push_back({name + " K", pf_identity_residual(stable, tmpl, v, side, false),
                     pf_difference(stable, tmpl), pf_points(stable - tmpl)});
      res.push_back({name + " dK/dt", pf_identity_residual(stable_dt, dt, v, side, false),
                     pf_difference(stable_dt, dt), pf_points(stable_dt - dt)});
    }
  }
  return from_residuals(res, "stable form - template");
}

namespace {
/// Witness points inside the funnel: every parameter positive, t = Ts/20 (Ts = 2), e1 = e1(0),
/// so that e1 - K_l and K_u - e1 are near Delta and Delta_bar, > 0.
std::vector<GiNaC::exmap> funnel_points(const ex& e) {
  const auto& s = syms();
  std::vector<GiNaC::exmap> points = independent_points(e, {s.t, s.Ts, s.e1, s.e0});
  for (auto& p : points) {
    p.erase(s.tau);
    p[s.t] = GiNaC::numeric(1, 10);
    p[s.Ts] = GiNaC::numeric(2);
    p[s.e1] = p[s.e0];
  }
  return points;
}
}  // namespace

ClaimResult check_eta_chain_rule(const UbfLayerFn& layer) {
  const auto& s = syms();
  std::vector<NamedResidual> res;
  for (UbfVariant u : all_ubf_variants()) {
    const UbfLayer l = layer(u);
    for (PfVariant v : all_pf_variants()) {
      const FullEta f = full_eta(u, v, false);
      const GiNaC::exmap m{
          {s.sl, s.e1 - f.Kl}, {s.su, f.Ku - s.e1}, {s.dKl, f.dKl}, {s.dKu, f.dKu}};
      const std::string name = std::string(lemmas::ubf_name(u)) + "_" + lemmas::pf_name(v).data();
      const ex d1 = l.eta1.subs(m) - f.eta1, d2 = l.eta2.subs(m) - f.eta2;
      res.push_back({name + " eta1", GiNaC::normal(d1), d1, funnel_points(d1)});
      res.push_back({name + " eta2", GiNaC::normal(d2), d2, funnel_points(d2)});
    }
  }
  return from_residuals(res, "12 pairs, eta1 and eta2: layer - direct derivative");
}

UbfZ1Fn template_ubf_z1() {
  return [](UbfVariant u, const ex& e1, const ex& sl, const ex& su) {
    return lemmas::ubf_z1<ex>(u, e1, sl, su, syms().ubf_params());
  };
}

ClaimResult check_ubf30_of_ubf29(const UbfZ1Fn& z1) {
  const auto& s = syms();
  const GiNaC::realsymbol P("P"), Q("Q");
  const ex printed30 = (P * s.e1 + s.c1) / (2 * P) + (Q * s.e1 + s.c2) / (2 * Q);
  const ex printed29 = s.c1 / P + s.c2 / Q;
  // The lemmas/ templates on the positive distances: (K_l - e1)^m = -s_l^m.
  const ex t29 = z1(UbfVariant::ubf29, s.e1, s.sl, s.su);
  const ex t30 = z1(UbfVariant::ubf30, s.e1, s.sl, s.su);
  return from_residuals(
      {{"printed (30) - (e1 + printed (29)/2)", GiNaC::normal(printed30 - (s.e1 + printed29 / 2))},
       {"template (30) - (e1 + template (29)/2)", GiNaC::normal(t30 - (s.e1 + t29 / 2))},
       {"template (29) - printed (29)",
        GiNaC::normal(t29 - printed29.subs(GiNaC::lst{P == -GiNaC::pow(s.sl, s.m),
                                                      Q == GiNaC::pow(s.su, s.n)}))}},
      "(30) against (29)");
}

IaFn template_lemma3_ia() {
  return [](int a, const ex& x) { return lemmas::lemma3_Ia<ex>(a, x); };
}

/// Digits of the 60-digit fallback of check_lemma3_derivative, and the residual it must stay
/// below (the identity's terms are O(1) at the points used: 1e-50 leaves ten digits).
constexpr int kIaResidualDigits = 60;
constexpr double kIaResidualMax = 1e-50;

ClaimResult check_lemma3_derivative(const IaFn& ia, int a_max) {
  ClaimResult r;
  std::string exact_for, numeric_for, unresolved;
  double worst = 0;
  bool bad = false;
  for (int a = 2; a <= a_max; ++a) {
    bool attempted = false;
    const ex res = lemma3_derivative_residual_of(ia, a, &attempted);
    if (res.is_zero()) {
      exact_for += std::to_string(a) + " ";
      continue;
    }
    // A nonzero residual (in radicals after normal(), or with cos((2k-1) pi/a) left) is a
    // counterexample only where Arb balls exclude 0.
    const nlohmann::json w = residual_witness({"a = " + std::to_string(a), res});
    if (!w.is_null()) {
      bad = true;
      if (r.witness.is_null()) r.witness = {{"a", a}, {"point", w}};
      continue;
    }
    if (attempted) {
      unresolved += std::to_string(a) + " ";
      continue;
    }
    // GiNaC leaves cos((2k-1) pi/a) unevaluated when it has no radical form it knows: the
    // residual is checked at 60 digits at a few points (not a proof).
    const int saved = GiNaC::Digits;
    GiNaC::Digits = kIaResidualDigits;
    double worst_a = 0;
    for (double xv : {0.0, 0.25, 0.5, 1.0, 2.0, 7.0}) {
      const GiNaC::possymbol xs("x");
      const ex val =
          (ia(a, xs).diff(xs) - 1 / (1 + GiNaC::pow(xs, a))).subs(xs == exact(xv)).evalf();
      worst_a = std::max(worst_a, GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(val)).to_double());
    }
    GiNaC::Digits = saved;
    worst = std::max(worst, worst_a);
    numeric_for += std::to_string(a) + " ";
    if (!(worst_a <= kIaResidualMax)) unresolved += std::to_string(a) + " ";
  }
  if (bad) {
    r.verdict = Verdict::fails;
  } else if (!unresolved.empty()) {
    r.verdict = Verdict::undecided;
  } else if (numeric_for.empty()) {
    r.verdict = Verdict::certified;
  } else {
    r.verdict = Verdict::holds;
  }
  // The 60-digit residual of the unproven a is reported as the decade it lies below: its
  // trailing digits depend on GiNaC's term order, which follows memory addresses, and the
  // report must be the same for the same seed.
  const double decade = worst > 0 ? std::pow(10.0, std::ceil(std::log10(worst))) : 0.0;
  r.evidence =
      "exact (normal() = 0) for a = " + exact_for +
      (numeric_for.empty()
           ? std::string()
           : "; for a = " + numeric_for +
                 "GiNaC keeps cos((2k-1)pi/a) symbolic (no radical form) and normal() cannot "
                 "close it: 60-digit residual at x in {0, 1/4, 1/2, 1, 2, 7} below " +
                 sci(decade) + " (checked, not proven)") +
      (bad ? "; a counterexample by Arb balls: " + r.witness.dump() : std::string()) +
      (!bad && !unresolved.empty()
           ? "; for a = " + unresolved +
                 "a nonzero residual that no point shows nonzero in Arb balls: undecided"
           : std::string());
  r.worst = {{"residual_60_digits_below", decade}};
  r.samples = static_cast<std::uint64_t>(a_max - 1);
  return r;
}

Lemma3A2Forms template_lemma3_a2() {
  return {[](const lemmas::SettlingParams<ex>& sp) {
            return lemmas::settling_time_lemma3_T3<ex>(2, sp);
          },
          [](const lemmas::SettlingParams<ex>& sp) {
            return lemmas::settling_time_lemma3_T4<ex>(2, sp);
          }};
}

ClaimResult check_lemma3_a2_is_lemma2(const Lemma3A2Forms& f) {
  // tau = 1/(1 + omega), omega > 0, so that tau > 0 and 1 - tau > 0 are visible to GiNaC
  // (powers of positive products split); p = 1/(1 + pp) keeps 0 < p < 1.
  const GiNaC::possymbol pp("pp"), mu1("mu1"), mu2("mu2"), mu3("mu3"), omega("omega");
  const ex tau = 1 / (1 + omega), p = 1 / (1 + pp);
  const lemmas::SettlingParams<ex> sp{p, 2 - p, mu1, mu2, mu3, tau};
  // Compare split by split (max has no symbolic meaning).
  return from_residuals(
      {{"T3 - split (6)", GiNaC::normal(split_positive_powers(
                              f.t3(sp) - lemmas::settling_time_lemma2_split6<ex>(sp)))},
       {"T4 - split (7)", GiNaC::normal(split_positive_powers(
                              f.t4(sp) - lemmas::settling_time_lemma2_split7<ex>(sp)))}},
      "Lemma 3 (a = 2) against Lemma 2");
}

ClaimResult check_eta1_positive(const ex& z1) {
  const auto& s = syms();
  const std::vector<ex> bad = eta1_nonpositive_terms(z1);
  ClaimResult r;
  if (bad.empty()) {
    r.verdict = Verdict::certified;
    const ex eta1 = (z1.diff(s.e1) + z1.diff(s.sl) - z1.diff(s.su)).expand();
    r.evidence = "eta1 = " + str(eta1) + ": every term is positive for s_l, s_u, c1, c2, m, n > 0";
  } else {
    std::vector<std::string> terms;
    for (const auto& b : bad) terms.push_back(str(b));
    std::sort(terms.begin(), terms.end());  // GiNaC's term order varies between runs
    std::string t;
    for (const auto& b : terms) t += b + "; ";
    // A term GiNaC cannot show positive is no counterexample: eta1 must be <= 0 at a point with
    // s_l, s_u, c1, c2, m, n > 0 (its ball certainly not positive there).
    const ex eta1 = z1.diff(s.e1) + z1.diff(s.sl) - z1.diff(s.su);
    BallPrecision precision(kWitnessPrecisionBits);
    nlohmann::json witness = nullptr;
    for (const auto& point : independent_points(eta1)) {
      std::optional<Ball> value;
      try {
        value = enclose(eta1.subs(point));
      } catch (const std::exception&) {
        continue;
      }
      if (!value || !value->is_finite() || !(value->upper() <= 0)) continue;
      nlohmann::json at = nlohmann::json::object();
      for (const auto& [sym, v] : point) at[str(sym)] = str(v);
      witness = {{"point", at}, {"eta1", value->str(kWitnessDigits)}};
      break;
    }
    if (!witness.is_null()) {
      r.verdict = Verdict::fails;
      r.evidence = "eta1 = " + witness["eta1"].get<std::string>() + " <= 0 at " +
                   witness["point"].dump() + " (Arb balls); terms not shown positive: " + t;
      r.witness = {{"terms", t}, {"point", witness}};
    } else {
      r.verdict = Verdict::undecided;
      r.evidence = "terms not shown positive: " + t +
                   "and at none of the points tried is eta1 <= 0 in Arb balls: not decided";
    }
  }
  return r;
}

// ---------------------------------------------------------------- registration
void register_symbolic_claims(ppfxt::numeric::Registry& reg) {
  using ppfxt::numeric::ClaimSpec;
  using ppfxt::numeric::RunContext;
  const auto test = [](const char* name) { return std::string(kTestFile) + name; };

  reg.add(ClaimSpec{"sym.phi2_eq_phi1_dphi1", "(34)",
                    "phi2(sigma) = phi1(sigma) phi1'(sigma) for the differentiator (33)-(34)",
                    test("SymbolicClaims.Phi2IsPhi1TimesDerivative"),
                    [](const RunContext&) { return check_phi2(); }});
  reg.add(ClaimSpec{
      "pf.constants", "(28)",
      "c_1l..c_3u: 2e^b/(e^2b+1) = sech b, 2e^b/(e^2b-1) = csch b, 2/(e^2b-1) = coth b - 1",
      test("SymbolicClaims.PfConstants"), [](const RunContext&) { return check_pf_constants(); }});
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
          test("SymbolicClaims.PfBoundaryAndContinuity"),
          [v, side](const RunContext&) { return check_pf_boundary(v, side); }});
    }
  }
  reg.add(ClaimSpec{
      "pf.generated_form", "(21)-(28)",
      "the overflow-free exp(-x) form of the generated code equals the printed PF (K and dK/dt)",
      test("SymbolicClaims.GeneratedFormEqualsTemplate"),
      [](const RunContext&) { return check_pf_generated_form(); }});
  reg.add(ClaimSpec{
      "sym.eta_chain_rule", "(31)",
      "dz1/dt = eta1 de1/dt + eta2: the generated two-layer eta1, eta2 (UBF on s_l, s_u times "
      "dK/dt) equal the direct derivatives of z1(t, e1) for every UBF x PF pair",
      test("SymbolicClaims.EtaChainRule"),
      [](const RunContext&) { return check_eta_chain_rule(); }});
  reg.add(ClaimSpec{
      "ubf.ubf30_of_ubf29", "(30)",
      "UBF (30) = e1 + (29)/2 (the printed fractions with P = (K_l - e1)^m, Q = (K_u - e1)^n)",
      test("SymbolicClaims.Ubf30OfUbf29"),
      [](const RunContext&) { return check_ubf30_of_ubf29(); }});
  reg.add(ClaimSpec{"lemma3.Ia_derivative", "(13)", "d/dx I_a(x) = 1/(1 + x^a) for a = 2..16",
                    test("SymbolicClaims.Lemma3Derivative"),
                    [](const RunContext&) { return check_lemma3_derivative(); }});
  reg.add(ClaimSpec{"lemma3.a2_is_lemma2", "Lemma 3", "Lemma 3 with a = 2 (q = 2 - p) is Lemma 2",
                    test("SymbolicClaims.Lemma3WithA2IsLemma2"),
                    [](const RunContext&) { return check_lemma3_a2_is_lemma2(); }});
  for (UbfVariant u : all_ubf_variants()) {
    reg.add(ClaimSpec{
        std::string("ubf.") + std::string(lemmas::ubf_name(u)) + ".eta1_positive", "(31)",
        "eta1 = dz1/de1 > 0 everywhere inside the funnel (the non-singular claim)",
        test("SymbolicClaims.Eta1Positive"), [u](const RunContext&) {
          return check_eta1_positive(template_ubf_z1()(u, syms().e1, syms().sl, syms().su));
        }});
  }
  reg.add(ClaimSpec{
      "control.z2_reading", "(36)",
      "u1 of (36) uses z2 (never defined); with the right reading the eta1 cross terms of dV/dt "
      "(38) along (32)-(37) cancel, as (39) needs",
      test("SymbolicClaims.ControlLawZ2Reading"),
      [](const RunContext&) { return check_z2_reading(); }});
  register_stable_form_claims(reg);
  register_remark1_claims(reg);
  register_theorem1_claims(reg);
}

}  // namespace ppfxt::symbolic
