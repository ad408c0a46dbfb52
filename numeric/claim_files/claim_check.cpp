#include "numeric/claim_files/claim_check.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "numeric/claim_files/domain_sampler.hpp"
#include "numeric/claim_files/expr_double.hpp"
#include "numeric/claims/identities.hpp"
#include "numeric/claims/model_trees.hpp"
#include "numeric/engine/recheck.hpp"
#include "numeric/proof/ball.hpp"
#include "numeric/proof/branch_and_bound.hpp"
#include "numeric/proof/certificate.hpp"
#include "symbolic/derivation.hpp"

namespace ppfxt::claim_files {

namespace {

using nlohmann::json;
using numeric::ClaimResult;
using numeric::Finding;
using numeric::Verdict;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Digits of a ball printed in evidence and witnesses.
constexpr long kBallDigits = 20;
/// Progress is reported every this many samples.
constexpr std::uint64_t kProgressStride = 1024;
/// Points an identity's witness search rechecks in balls: the sampled points with the largest
/// relative difference of the two sides in double.
constexpr std::size_t kIdentityCandidates = 16;
/// Points of the domain handed to GiNaC's residual witness (numeric/claims/identities.hpp).
constexpr std::uint64_t kIdentityGinacPoints = 8;

const char* kTestFile = "tests/numeric/claim_files/claim_check_test.cpp:";

std::string text_of(const GiNaC::numeric& q) {
  std::ostringstream os;
  os << q;
  return os.str();
}

Ball ball_of(const GiNaC::numeric& q) {
  return Ball::from_string(text_of(q.numer())) / Ball::from_string(text_of(q.denom()));
}

/// The variables a claim reads (a file declares them for all its claims): the dimensions of its
/// branch and bound and the coordinates of its points in evidence. Points of the sampler are full
/// (one coordinate per variable of the file); the search's are compact (one per variable read).
struct Dims {
  std::vector<std::size_t> used;   ///< indices into ClaimFile::variables
  std::vector<std::string> names;  ///< their names
  std::vector<double> base;        ///< a point of the domain, for the coordinates not read

  Dims(const ClaimFile& f, const Claim& c, const DomainSampler& sampler, std::uint64_t seed) {
    for (std::size_t i = 0; i < f.variables.size(); ++i) {
      bool reads = false;
      for (const auto& t : c.terms) reads = reads || proof::reads_var(t.tree, static_cast<int>(i));
      if (reads) {
        used.push_back(i);
        names.push_back(f.variables[i].name);
      }
    }
    base = sampler.draw(seed, c.id, 0);
  }
  /// {name: coordinate} of the variables read, from a full point.
  json point(const std::vector<double>& full) const {
    json j = json::object();
    for (std::size_t k = 0; k < used.size(); ++k) j[names[k]] = full[used[k]];
    return j;
  }
  /// The full point of a compact one (the other coordinates from `base`).
  std::vector<double> full_of_compact(const std::vector<double>& compact) const {
    std::vector<double> x = base;
    for (std::size_t k = 0; k < used.size() && k < compact.size(); ++k) x[used[k]] = compact[k];
    return x;
  }
  /// The full point of a point's JSON (as `point` writes it).
  std::vector<double> full_of_json(const json& p) const {
    std::vector<double> x = base;
    for (std::size_t k = 0; k < used.size(); ++k) x[used[k]] = p.at(names[k]).get<double>();
    return x;
  }
};

std::vector<Ball> balls_at(const std::vector<double>& x) {
  std::vector<Ball> b;
  b.reserve(x.size());
  for (double v : x) b.emplace_back(v);
  return b;
}

/// The recheck ladder in Arb balls: `margin()` at 50 then 200 digits; a decided sign (a finite
/// ball excluding 0, or an exact ball) is the margin, else unresolved.
template <class F>
numeric::Rechecked arb_recheck(const F& margin) {
  for (const long bits : {kRecheckBits50, kRecheckBits200}) {
    const BallPrecision precision(bits);
    const Ball b = margin();
    if (!b.is_finite()) continue;
    if (b.is_exact() || !b.contains_zero()) return numeric::Rechecked(mp50(b.midpoint_str(60)));
  }
  return numeric::Rechecked::unresolved();
}

/// `margin()` at 200 digits, printed (the ball a witness is shown with).
template <class F>
std::string ball_text(const F& margin) {
  const BallPrecision precision(kRecheckBits200);
  return margin().str(kBallDigits);
}

bool all_real_and_bounded(const ClaimFile& f, const Dims& d, std::string* why) {
  if (d.used.empty()) {
    *why = "the claim reads no variable (its value is checked at the sampled points)";
    return false;
  }
  for (const std::size_t i : d.used) {
    const Variable& v = f.variables[i];
    if (v.kind == VarKind::integer) {
      *why = "the variable " + v.name + " is an integer (sampled only)";
      return false;
    }
    if (!v.bounded()) {
      *why = "the domain " + domain_text(v) + " of " + v.name +
             " is unbounded (sampled only: no compactifying change of variables or tail proof)";
      return false;
    }
  }
  return true;
}

/// The box of the branch and bound: each domain's closure, ends rounded outward.
std::vector<numeric::Range> outer_box(const ClaimFile& f, const Dims& d) {
  std::vector<numeric::Range> box;
  for (const std::size_t i : d.used) {
    const Variable& v = f.variables[i];
    double lo = v.lo.value.to_double(), hi = v.hi.value.to_double();
    while (symbolic::exact(lo) > v.lo.value) lo = std::nextafter(lo, -kInf);
    while (symbolic::exact(hi) < v.hi.value) hi = std::nextafter(hi, kInf);
    box.emplace_back(lo, hi);
  }
  return box;
}

json domain_json(const ClaimFile& f, const Dims& dims) {
  json d = json::object();
  for (const std::size_t i : dims.used) d[f.variables[i].name] = domain_text(f.variables[i]);
  return d;
}

/// g on boxes for the branch and bound: its ball, and where GiNaC can differentiate g (every
/// function but min and max) the mean-value form g(mid) + sum_i dg/dx_i(box) (x_i - mid_i),
/// whose overestimation shrinks with the square of the box width instead of linearly, so that
/// a supremum is enclosed to kSupRelTolerance in few boxes. The upper end is the smaller of the
/// two (both enclose g on the box).
class BoxBound {
 public:
  BoxBound(const ClaimFile& f, const Dims& d, const GiNaC::ex& g, double sign) : sign_(sign) {
    std::map<std::string, int> index;
    for (std::size_t k = 0; k < d.used.size(); ++k) index[d.names[k]] = static_cast<int>(k);
    g_ = symbolic::expr_tree(g, index);
    try {
      for (const std::size_t i : d.used) {
        grad_.push_back(symbolic::expr_tree(g.diff(f.symbols[i]), index));
      }
    } catch (const std::exception&) {
      grad_.clear();  // a function without a derivative (min, max): the ball alone
    }
  }
  /// sign * g at the box (or point) `x`.
  Ball value(std::span<const Ball> x) const {
    const Ball v = proof::eval_ball(g_, std::vector<Ball>(x.begin(), x.end()));
    return sign_ > 0 ? v : -v;
  }
  /// An upper end of sign * g on the box `x` (+inf where neither form is finite).
  double upper(std::span<const Ball> x) const {
    const Ball v = value(x);
    double best = v.is_finite() ? v.upper() : kInf;
    if (grad_.empty()) return best;
    std::vector<Ball> mid, box(x.begin(), x.end());
    for (const Ball& b : x) mid.emplace_back(b.midpoint());
    Ball mv = proof::eval_ball(g_, mid);
    for (std::size_t i = 0; i < grad_.size(); ++i) {
      mv += proof::eval_ball(grad_[i], box) * (box[i] - mid[i]);
    }
    if (sign_ < 0) mv = -mv;
    if (mv.is_finite()) best = std::min(best, mv.upper());
    return best;
  }
  numeric::MaxSearchResult maximize(std::span<const numeric::Range> domain,
                                    const numeric::MaxSearchOptions& opt) const {
    return numeric::maximize_below_upper([this](std::span<const Ball> b) { return upper(b); },
                                         [this](std::span<const Ball> b) { return value(b); },
                                         domain, opt);
  }

 private:
  double sign_;
  proof::ExprTree g_;
  std::vector<proof::ExprTree> grad_;
};

numeric::MaxSearchOptions search_options(const numeric::RunContext& ctx) {
  numeric::MaxSearchOptions o;
  o.max_boxes = kDefaultClaimBoxes;
  o.max_seconds = kDefaultClaimSeconds;
  numeric::apply_budget(o, {ctx.max_boxes, ctx.max_seconds});
  return o;
}

void count_campaign(const numeric::RunContext& ctx, std::uint64_t owned) {
  if (ctx.campaign_log == nullptr) return;
  ++ctx.campaign_log->campaigns;
  if (owned == 0) ++ctx.campaign_log->empty;
}

std::string sample_text(std::uint64_t n, std::uint64_t rechecks) {
  return fmt::format("{} samples ({} rechecked in Arb at 50/200 digits)", n, rechecks);
}

// ---------------------------------------------------------------- inequalities
ClaimResult check_inequality(const ClaimFile& f, const Claim& c, const numeric::RunContext& ctx) {
  const DomainSampler sampler(f.variables);
  const Dims d(f, c, sampler, ctx.seed);
  const std::vector<std::string>& names = d.names;
  std::vector<DoubleTree> dt;
  for (const auto& t : c.terms) dt.push_back(compile_double(t.tree));
  const std::size_t links = c.relations.size();
  std::vector<numeric::MarginTally> tally;
  for (std::size_t l = 0; l < links; ++l) {
    tally.emplace_back(c.relations[l] == Relation::lt ? numeric::Strictness::strict
                                                      : numeric::Strictness::non_strict);
  }
  auto margin_ball = [&](std::size_t l, const std::vector<double>& x) {
    return [&c, l, x] {
      const std::vector<Ball> b = balls_at(x);
      return proof::eval_ball(c.terms[l + 1].tree, b) - proof::eval_ball(c.terms[l].tree, b);
    };
  };
  const std::uint64_t n = ctx.samples_or(kDefaultClaimSamples);
  std::uint64_t owned = 0;
  std::vector<double> v(c.terms.size());
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!ctx.shard.owns(i)) continue;
    ++owned;
    const std::vector<double> x = sampler.draw(ctx.seed, c.id, i);
    for (std::size_t k = 0; k < dt.size(); ++k) v[k] = eval_double(dt[k], x);
    for (std::size_t l = 0; l < links; ++l) {
      const double margin = v[l + 1] - v[l];
      const double scale = std::fabs(v[l]) + std::fabs(v[l + 1]);
      tally[l].add(
          margin, scale, [&] { return arb_recheck(margin_ball(l, x)); }, [&] { return d.point(x); },
          i);
    }
    if (owned % kProgressStride == 0) ctx.report(owned, n / ctx.shard.count);
  }
  count_campaign(ctx, owned);

  ClaimResult r;
  std::uint64_t rechecks = 0, unresolved = 0;
  std::size_t worst = 0;
  for (std::size_t l = 0; l < links; ++l) {
    rechecks += tally[l].rechecks();
    unresolved += tally[l].unresolved();
    if (tally[l].worst_relative_margin() < tally[worst].worst_relative_margin()) worst = l;
  }
  r.samples = owned;
  r.rechecks = rechecks;
  r.worst = tally[worst].worst();
  r.worst["link"] = worst;
  const std::string sampled = sample_text(owned, rechecks);
  for (std::size_t l = 0; l < links; ++l) {
    if (tally[l].violations() == 0) continue;
    json w = tally[l].witness();
    const std::vector<double> x = d.full_of_json(w["point"]);
    w["link"] =
        c.terms[l].text + (c.relations[l] == Relation::lt ? " < " : " <= ") + c.terms[l + 1].text;
    w["rhs_minus_lhs_ball_200_digits"] = ball_text(margin_ball(l, x));
    r.verdict = Verdict::fails;
    r.witness = w;
    r.evidence = sampled + ": " + w["link"].get<std::string>() + " fails at " + w["point"].dump() +
                 ", rhs - lhs = " + w["rhs_minus_lhs_ball_200_digits"].get<std::string>() +
                 " (Arb, 200 digits)";
    return r;
  }
  std::string why;
  if (!all_real_and_bounded(f, d, &why)) {
    r.verdict = unresolved > 0 ? Verdict::undecided : Verdict::holds;
    r.evidence =
        sampled + ", no counterexample" +
        (unresolved > 0 ? fmt::format(" ({} points of undecided sign at 200 digits)", unresolved)
                        : std::string()) +
        "; no certificate: " + why;
    return r;
  }
  // The certificate: sup (a - b) < 0 on the closed box, per link.
  const std::vector<numeric::Range> box = outer_box(f, d);
  numeric::CertificateBuilder cert;
  cert.domain = domain_json(f, d);
  numeric::MaxSearchOptions opt = search_options(ctx);
  cert.precision_bits = opt.precision_bits;
  std::string searched;
  for (std::size_t l = 0; l < links; ++l) {
    const BoxBound g(f, d, c.terms[l].value - c.terms[l + 1].value, 1.0);
    opt.threshold = 0;
    // A point ball at or above this refutes: a - b >= 0 for a strict link, > 0 otherwise.
    opt.refute_threshold =
        c.relations[l] == Relation::lt ? 0.0 : std::numeric_limits<double>::denorm_min();
    const numeric::MaxSearchResult s = g.maximize(box, opt);
    cert.add_search("link " + std::to_string(l), s, names);
    searched += fmt::format("{}link {}: {} in {} boxes, sup(lhs - rhs) in {}", l ? "; " : "", l,
                            numeric::outcome_name(s.outcome), s.boxes,
                            numeric::fmt_range(s.sup_lower, s.sup_upper));
    const std::vector<double> at = d.full_of_compact(s.argmax);
    if (s.outcome == numeric::SearchOutcome::refuted && sampler.contains(at) &&
        cert.witness.is_null()) {
      json w = numeric::witness_of(s, names, c.relations[l] == Relation::lt ? "0" : "0 (> 0)");
      w["rhs_minus_lhs_ball_200_digits"] = ball_text(margin_ball(l, at));
      cert.witness = w;
    }
  }
  r = cert.finish(r);
  r.samples = owned;
  r.evidence = sampled + ", no counterexample; Arb branch and bound: " + searched;
  return r;
}

// ---------------------------------------------------------------- identities
ClaimResult check_identity(const ClaimFile& f, const Claim& c, const numeric::RunContext& ctx) {
  const DomainSampler sampler(f.variables);
  const Dims d(f, c, sampler, ctx.seed);
  const GiNaC::ex diff = c.terms[0].value - c.terms[1].value;
  symbolic::NamedResidual res{c.id, diff.normal(), diff, {}};
  for (std::uint64_t i = 0; i < kIdentityGinacPoints; ++i) {
    const std::vector<double> x = sampler.draw(ctx.seed, c.id, i);
    GiNaC::exmap point;
    for (std::size_t k = 0; k < x.size(); ++k) point[f.symbols[k]] = symbolic::exact(x[k]);
    res.points.push_back(point);
  }
  ClaimResult r = symbolic::from_residuals({res}, c.statement);
  if (r.verdict != Verdict::undecided) return r;
  // GiNaC found no point: the sampled points where the two sides differ most in double.
  const DoubleTree a = compile_double(c.terms[0].tree), b = compile_double(c.terms[1].tree);
  const std::uint64_t n = ctx.samples_or(kDefaultClaimSamples);
  std::vector<std::pair<double, std::vector<double>>> best;
  std::uint64_t owned = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!ctx.shard.owns(i)) continue;
    ++owned;
    const std::vector<double> x = sampler.draw(ctx.seed, c.id, i);
    const double va = eval_double(a, x), vb = eval_double(b, x);
    const double rel = std::fabs(va - vb) / (std::fabs(va) + std::fabs(vb));
    if (!std::isfinite(rel)) continue;
    if (best.size() < kIdentityCandidates || rel > best.back().first) {
      best.emplace_back(rel, x);
      std::sort(best.begin(), best.end(),
                [](const auto& p, const auto& q) { return p.first > q.first; });
      if (best.size() > kIdentityCandidates) best.pop_back();
    }
  }
  count_campaign(ctx, owned);
  r.samples = owned;
  for (const auto& candidate : best) {
    const auto& x = candidate.second;  // a plain reference: lambdas may not capture a binding
    auto margin = [&c, &x] {
      const std::vector<Ball> bx = balls_at(x);
      return proof::eval_ball(c.terms[0].tree, bx) - proof::eval_ball(c.terms[1].tree, bx);
    };
    ++r.rechecks;
    const BallPrecision precision(kRecheckBits50);
    const Ball at = margin();
    if (at.is_finite() && !at.contains_zero()) {
      r.verdict = Verdict::fails;
      r.witness = {{"point", d.point(x)},
                   {"lhs_minus_rhs_ball_200_digits", ball_text(margin)},
                   {"residual", json(r.evidence)}};
      r.evidence = c.statement + ": GiNaC normal() leaves a nonzero residual and at " +
                   d.point(x).dump() + " lhs - rhs = " + ball_text(margin) + " (Arb, 200 digits)";
      return r;
    }
  }
  r.evidence += fmt::format("; nor at the {} sampled points of largest difference", best.size());
  return r;
}

// ---------------------------------------------------------------- constant questions
ClaimResult check_constant(const ClaimFile& f, const Claim& c, const numeric::RunContext& ctx) {
  const DomainSampler sampler(f.variables);
  const Dims d(f, c, sampler, ctx.seed);
  const std::vector<std::string>& names = d.names;
  const bool sup = c.kind == ClaimKind::sup;
  const double sign = sup ? 1.0 : -1.0;
  const proof::ExprTree& tree = c.terms[0].tree;
  const DoubleTree dtree = compile_double(tree);
  const double cd = c.constant.to_double();
  // g = f (sup) or -f (inf); the claim is g <= gc everywhere, gc = c or -c.
  auto g_ball = [&tree, sign](const std::vector<Ball>& b) {
    const Ball v = proof::eval_ball(tree, b);
    return sign > 0 ? v : -v;
  };
  auto gc_ball = [&c, sign] { return sign > 0 ? ball_of(c.constant) : -ball_of(c.constant); };
  auto margin_at = [&](const std::vector<double>& x) {
    return [&, x] { return gc_ball() - g_ball(balls_at(x)); };
  };
  numeric::MarginTally tally;
  const std::uint64_t n = ctx.samples_or(kDefaultClaimSamples);
  std::uint64_t owned = 0;
  double best = -kInf;
  std::vector<double> best_x;
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!ctx.shard.owns(i)) continue;
    ++owned;
    const std::vector<double> x = sampler.draw(ctx.seed, c.id, i);
    const double g = sign * eval_double(dtree, x);
    if (g > best) best = g, best_x = x;
    tally.add(
        sign * cd - g, std::fabs(g) + std::fabs(cd), [&] { return arb_recheck(margin_at(x)); },
        [&] { return d.point(x); }, i);
    if (owned % kProgressStride == 0) ctx.report(owned, n / ctx.shard.count);
  }
  count_campaign(ctx, owned);
  ClaimResult r;
  r.samples = owned;
  r.rechecks = tally.rechecks();
  r.worst = tally.worst();
  const std::string what = sup ? "sup" : "inf";
  const std::string sampled = sample_text(owned, tally.rechecks()) +
                              fmt::format(", sampled {} {:.12g}", what, sign * best) +
                              (best_x.empty() ? std::string() : " at " + d.point(best_x).dump());
  auto fail_with = [&](const std::vector<double>& x, const std::string& how) {
    json w = {{"point", d.point(x)},
              {"constant_minus_value_ball_200_digits", ball_text(margin_at(x))}};
    if (!sup) w["note"] = "the ball is of f - c (inf claim: f >= c)";
    r.verdict = Verdict::fails;
    r.witness = w;
    r.evidence = how + ": " + c.terms[0].text + (sup ? " > " : " < ") + c.constant_text + " at " +
                 w["point"].dump() + " (c - f, sign-adjusted, = " +
                 w["constant_minus_value_ball_200_digits"].get<std::string>() + ", Arb 200 digits)";
    r.findings.push_back({c.source,
                          "the printed constant " + c.constant_text + " is not a bound of " +
                              c.terms[0].text + " (" + what + ")",
                          r.evidence});
  };
  if (tally.violations() > 0) {
    fail_with(d.full_of_json(tally.witness()["point"]), sampled);
    return r;
  }
  std::string why;
  if (!all_real_and_bounded(f, d, &why)) {
    r.verdict = tally.unresolved() > 0 ? Verdict::undecided : Verdict::holds;
    r.evidence =
        sampled + ", never past " + c.constant_text + "; neither loose nor certified: " + why;
    return r;
  }
  numeric::MaxSearchOptions opt = search_options(ctx);
  opt.threshold = kInf;
  opt.refute_threshold = kInf;
  opt.sup_tolerance = kSupRelTolerance * std::max(1.0, std::fabs(cd));
  const numeric::MaxSearchResult s =
      BoxBound(f, d, c.terms[0].value, sign).maximize(outer_box(f, d), opt);
  numeric::CertificateBuilder cert;
  cert.domain = domain_json(f, d);
  cert.precision_bits = opt.precision_bits;
  cert.boxes = s.boxes;
  cert.max_depth = s.max_depth;
  const double lo = sup ? s.sup_lower : -s.sup_upper, hi = sup ? s.sup_upper : -s.sup_lower;
  cert.enclosure = {{what, numeric::range_json(lo, hi)},
                    {"at", numeric::point_json(s.argmax, names)},
                    {"search", numeric::outcome_name(s.outcome)}};
  const std::string enclosed =
      fmt::format("; Arb branch and bound ({} boxes): {} {} in [{:.15g}, {:.15g}] near {}", s.boxes,
                  what, c.terms[0].text, lo, hi, numeric::point_json(s.argmax, names).dump());
  const Ball gc = gc_ball(), unit = ball_of(c.constant_unit);
  const std::vector<double> at = d.full_of_compact(s.argmax);
  if (std::isfinite(s.sup_lower) && Ball(s.sup_lower) > gc && sampler.contains(at)) {
    fail_with(at, sampled + enclosed);
    r = cert.finish(r);
    r.samples = owned;
    return r;
  }
  if (std::isfinite(s.sup_upper) && Ball(s.sup_upper) <= gc) {
    if (gc - Ball(s.sup_upper) > unit) {
      r.verdict = Verdict::loose;
      r.tight = {{what, numeric::range_json(lo, hi)}, {"at", numeric::point_json(s.argmax, names)}};
      r.evidence = sampled + enclosed + ": " + c.constant_text + " is loose";
      r.findings.push_back({c.source,
                            "the constant " + c.constant_text + " is loose: the tight " + what +
                                " of " + c.terms[0].text + " is " +
                                fmt::format("[{:.12g}, {:.12g}]", lo, hi),
                            r.evidence});
      r.certificate = {{"domain", cert.domain},       {"boxes", s.boxes},
                       {"max_depth", s.max_depth},    {"precision_bits", opt.precision_bits},
                       {"enclosure", cert.enclosure}, {"left", nullptr}};
      return r;
    }
    r = cert.finish(r);
    r.samples = owned;
    r.evidence = sampled + enclosed + ": " + c.constant_text +
                 " bounds it within one unit of its last digit";
    return r;
  }
  cert.left.push_back({"the enclosure of the " + what + " contains " + c.constant_text,
                       {{"sup_lower", s.sup_lower}, {"sup_upper", s.sup_upper}}});
  r = cert.finish(r);
  r.samples = owned;
  r.evidence = sampled + enclosed + ": undecided against " + c.constant_text;
  return r;
}

std::string test_of(ClaimKind k) {
  switch (k) {
    case ClaimKind::inequality:
      return std::string(kTestFile) + "ClaimCheck.WrongInequalityFailsWithRecheckedWitness";
    case ClaimKind::identity:
      return std::string(kTestFile) + "ClaimCheck.WrongCoefficientIdentityFailsWithWitness";
    case ClaimKind::sup:
    case ClaimKind::inf:
      return std::string(kTestFile) + "ClaimCheck.LooseConstantGivesTightValue";
  }
  return kTestFile;
}

}  // namespace

ClaimResult check_claim(const ClaimFile& f, const Claim& c, const numeric::RunContext& ctx) {
  switch (c.kind) {
    case ClaimKind::inequality:
      return check_inequality(f, c, ctx);
    case ClaimKind::identity:
      return check_identity(f, c, ctx);
    case ClaimKind::sup:
    case ClaimKind::inf:
      return check_constant(f, c, ctx);
  }
  throw std::logic_error("claim " + c.id + ": unknown kind");
}

numeric::Registry claim_registry(const std::vector<ClaimFile>& files) {
  numeric::Registry reg;
  for (const ClaimFile& f : files) {
    for (const Claim& c : f.claims) {
      reg.add({c.id, c.source, c.statement, test_of(c.kind),
               [&f, &c](const numeric::RunContext& ctx) { return check_claim(f, c, ctx); }});
    }
  }
  return reg;
}

}  // namespace ppfxt::claim_files
