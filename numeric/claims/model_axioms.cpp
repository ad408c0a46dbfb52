#include "numeric/claims/model_axioms.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "numeric/proof/branch_and_bound.hpp"

namespace ppfxt::numeric {

namespace {

using proof::eval_ball;
using proof::eval_extended;
using proof::ExprTree;
using proof::ExtBall;

/// The branch and bound of model.initial_inside, model.funnel_open and model.eta1_positive:
/// boxes evaluated at most (each box and its midpoint), with no time budget (the same model
/// gives the same verdict on every machine).
constexpr std::uint64_t kMaxBoxes = 40'000;
/// model.settles: the sample points t = Ts (1 - 10^-i), i = 2..kDecades.
constexpr int kDecades = 8;
/// model.settles: |d^j (K - K_settled)/dt^j| at the last point must be below this (in units
/// of the funnel width at t = 0; j-th derivatives scaled by Ts^j).
constexpr double kSettleTolerance = 1e-9;
/// model.settles: a deviation that is not below kSettleTolerance must fall by kDecayFactor from
/// t = Ts (1 - 10^-kDecayFrom) to the last point (four decades: at least linear decay).
constexpr int kDecayFrom = 4;
constexpr double kDecayFactor = 1e-3;
/// model.barrier_limits: s = width 2^-k for k in kBarrierExponents (Arb reaches 2^-4000, far
/// below the doubles, where a slowly diverging s^-1/7 is already 2^571); |z1| must grow
/// (over its last three points) past kBarrierLarge times (1 + |z1|) at the middle of the funnel.
constexpr int kBarrierExponents[] = {1, 4, 16, 64, 256, 1000, 4000};
constexpr double kBarrierLarge = 1e3;
/// model.eta1_positive's sampled fallback: grid points in t on [0, Ts) (and the settled
/// funnel) and in e1 across the funnel.
constexpr int kGridT = 64;
constexpr int kGridE = 64;
/// The sampled claims (model.settles, model.barrier_limits, the fallback of
/// model.eta1_positive) try every corner of the ranged parameters' box when there are at most
/// this many; with more, the centre and the centre of every face (2 d + 1 points).
constexpr std::size_t kMaxCornerDims = 6;
/// The test every claim of this file names.
constexpr const char* kTest = "tests/app/cmd_model_test.cpp:ModelCheck.*";

std::string mid(const Ball& b) { return b.midpoint_str(10); }

/// The ranged parameters a check reads, searched as the fractions f in [0, 1] of their ranges:
/// the value lo + (hi - lo) f, from the exact ends of the file.
struct ParamBox {
  const AxiomModel* m = nullptr;
  std::vector<std::size_t> dims;

  ParamBox(const AxiomModel& model, std::initializer_list<const ExprTree*> trees,
           std::initializer_list<std::size_t> also = {})
      : m(&model) {
    for (std::size_t i = 0; i < model.parameters.size(); ++i) {
      if (!ranged(i)) continue;
      bool reads = std::find(also.begin(), also.end(), i) != also.end();
      for (const ExprTree* t : trees) reads = reads || proof::reads_var(*t, static_cast<int>(i));
      if (reads) dims.push_back(i);
    }
  }
  bool ranged(std::size_t i) const {
    return i < m->ranged.size() && m->ranged[i] != 0 && i < m->range_lo.size() &&
           m->values[i].contains(m->range_lo[i]) && m->values[i].contains(m->range_hi[i]);
  }
  /// The parameters' balls at the fraction balls f (one per dimension).
  std::vector<Ball> params(std::span<const Ball> f) const {
    std::vector<Ball> v = m->values;
    for (std::size_t k = 0; k < dims.size(); ++k) {
      const std::size_t i = dims[k];
      v[i] = m->range_lo[i] + (m->range_hi[i] - m->range_lo[i]) * f[k];
    }
    return v;
  }
  /// The ranged parameters' values at the point f (balls around the exact values).
  nlohmann::json describe(const std::vector<Ball>& p) const {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t i : dims) j[m->parameters[i]] = p[i].str(12);
    return j;
  }
  /// The text "over [values] (ranges of a, b as box dimensions)".
  std::string over() const {
    if (dims.empty()) return "at [values]";
    std::string names;
    for (std::size_t i : dims) names += (names.empty() ? "" : ", ") + m->parameters[i];
    return "over every value of [values] (the ranges of " + names + " as box dimensions)";
  }
  /// Sample points of the box for the sampled claims: every corner (or every face centre) and
  /// the centre, the centre first.
  std::vector<std::vector<Ball>> points() const {
    const std::size_t d = dims.size();
    std::vector<std::vector<Ball>> out;
    std::vector<Ball> f(d, Ball::ratio(1, 2));
    out.push_back(params(f));
    if (d == 0) return out;
    if (d <= kMaxCornerDims) {
      for (std::size_t c = 0; c < (std::size_t{1} << d); ++c) {
        for (std::size_t k = 0; k < d; ++k) f[k] = Ball(static_cast<int>((c >> k) & 1));
        out.push_back(params(f));
      }
    } else {
      for (std::size_t k = 0; k < d; ++k) {
        for (int side = 0; side < 2; ++side) {
          std::vector<Ball> g(d, Ball::ratio(1, 2));
          g[k] = Ball(side);
          out.push_back(params(g));
        }
      }
    }
    return out;
  }
};

/// The variables of the trees (parameters, then t (or w), s_l, s_u, e1) as extended balls.
std::vector<ExtBall> ext_vars(const std::vector<Ball>& params) {
  std::vector<ExtBall> v;
  for (const Ball& b : params) v.push_back(ExtBall::of(b));
  v.resize(params.size() + 4, ExtBall::whole());
  return v;
}

ExtBall minus(const ExtBall& a, const ExtBall& b) { return proof::ext_add(a, proof::ext_neg(b)); }

/// g on a box: the parameters' fractions first, then the check's own coordinates; `box` is
/// false at a midpoint (every coordinate a point).
using ModelFunction =
    std::function<ExtBall(const std::vector<Ball>& params, std::span<const Ball> own, bool box)>;

struct Search {
  MaxSearchResult res;
  std::vector<Ball> params;  ///< at the argmax (refuted: the witness' parameter values)
  std::vector<double> own;   ///< the check's own coordinates there
};

/// sup g < 0 over the parameter box times `own` (the check's coordinates).
Search search_below_zero(const ParamBox& box, const std::vector<Range>& own,
                         const ModelFunction& g) {
  std::vector<Range> domain(box.dims.size(), Range{0.0, 1.0});
  domain.insert(domain.end(), own.begin(), own.end());
  if (domain.empty()) domain.push_back({0.0, 0.0});  // one point: a width-0 coordinate
  const std::size_t d = box.dims.size();
  auto split = [&](std::span<const Ball> x, bool is_box) {
    return g(box.params(x.subspan(0, d)), x.subspan(d, std::min(own.size(), x.size() - d)), is_box);
  };
  MaxSearchOptions opt;
  opt.threshold = 0;
  opt.max_boxes = kMaxBoxes;
  Search s;
  s.res = maximize_below_upper([&](std::span<const Ball> x) { return split(x, true).upper(); },
                               [&](std::span<const Ball> x) { return split(x, false).ball(); },
                               domain, opt);
  if (!s.res.argmax.empty()) {
    std::vector<Ball> f;
    for (std::size_t k = 0; k < d; ++k) f.emplace_back(s.res.argmax[k]);
    s.params = box.params(f);
    s.own.assign(s.res.argmax.begin() + static_cast<std::ptrdiff_t>(d),
                 s.res.argmax.begin() + static_cast<std::ptrdiff_t>(d + own.size()));
  }
  return s;
}

std::string undecided_reason(const MaxSearchResult& r) {
  return fmt::format("{} after {} boxes, {} boxes left", r.stop_reason, r.boxes, r.left_boxes);
}

/// The ball of w in a box coordinate (positive: w = 0 is the limit t -> Ts, not a point).
ExtBall w_of(const Ball& w, bool box) {
  return box ? ExtBall::positive_var(std::max(w.lower(), 0.0), w.upper()) : ExtBall::of(w);
}

ClaimResult initial_inside(const AxiomModel& m) {
  const ModelVar ix{m.parameters.size()};
  const ParamBox box(m, {&m.lower, &m.upper}, {m.initial});
  auto at = [&](const std::vector<Ball>& p) {
    std::vector<Ball> v = p;
    v.resize(p.size() + 4, Ball(0));
    v[ix.t()] = Ball(0);
    return std::vector<Ball>{eval_ball(m.lower, v), eval_ball(m.upper, v), p[m.initial]};
  };
  // sup max(K_l(0) - e1(0), e1(0) - K_u(0)) < 0.
  const Search s = search_below_zero(box, {}, [&](const std::vector<Ball>& p, auto, bool) {
    const std::vector<Ball> k = at(p);
    return ExtBall::of(max(k[0] - k[2], k[2] - k[1]));
  });
  const std::vector<Ball> k = at(m.values);
  ClaimResult r;
  r.samples = s.res.boxes;
  r.worst = {{"K_l(0)", k[0].str(12)}, {"K_u(0)", k[1].str(12)}, {"e1(0)", k[2].str(12)}};
  if (s.res.outcome == SearchOutcome::certified) {
    r.verdict = Verdict::certified;
    r.evidence = box.dims.empty()
                     ? fmt::format("K_l(0) = {} < e1(0) = {} < K_u(0) = {} (Arb, {}; {} boxes)",
                                   mid(k[0]), mid(k[2]), mid(k[1]), box.over(), s.res.boxes)
                     : fmt::format(
                           "K_l(0) < e1(0) < K_u(0) {} (Arb branch and bound, {} boxes; over the "
                           "box K_l(0) in {}, e1(0) in {}, K_u(0) in {})",
                           box.over(), s.res.boxes, k[0].str(6), k[2].str(6), k[1].str(6));
  } else if (s.res.outcome == SearchOutcome::refuted) {
    const std::vector<Ball> w = at(s.params);
    r.verdict = Verdict::fails;
    r.witness = {{"K_l(0)", w[0].str(12)},
                 {"K_u(0)", w[1].str(12)},
                 {"e1(0)", w[2].str(12)},
                 {"values", box.describe(s.params)}};
    r.evidence =
        fmt::format("e1(0) = {} is not inside (K_l(0), K_u(0)) = ({}, {}){}", mid(w[2]), mid(w[0]),
                    mid(w[1]), box.dims.empty() ? "" : " at " + box.describe(s.params).dump());
  } else {
    r.verdict = Verdict::undecided;
    r.evidence = "no enclosure shows K_l(0) < e1(0) < K_u(0) " + box.over() + " (" +
                 undecided_reason(s.res) + ")";
  }
  return r;
}

ClaimResult funnel_open(const AxiomModel& m) {
  const ModelVar ix{m.parameters.size()};
  ClaimResult r;
  // t >= Ts: the settled funnel.
  const ParamBox sbox(m, {&m.lower_settled, &m.upper_settled});
  const Search settled = search_below_zero(sbox, {}, [&](const std::vector<Ball>& p, auto, bool) {
    const std::vector<ExtBall> v = ext_vars(p);
    return minus(eval_extended(m.lower_settled, v), eval_extended(m.upper_settled, v));
  });
  // 0 <= t < Ts as w = (Ts - t)/Ts in (0, 1]: the box (0, a] holds the approach to Ts.
  const ParamBox box(m, {&m.lower_w, &m.upper_w});
  const Search before =
      search_below_zero(box, {{0.0, 1.0}}, [&](const std::vector<Ball>& p, auto own, bool b) {
        std::vector<ExtBall> v = ext_vars(p);
        v[ix.t()] = w_of(own[0], b);
        return minus(eval_extended(m.lower_w, v), eval_extended(m.upper_w, v));
      });
  r.samples = settled.res.boxes + before.res.boxes;
  for (const Search* s : {&settled, &before}) {
    if (s->res.outcome != SearchOutcome::refuted) continue;
    const std::vector<ExtBall> v0 = ext_vars(s->params);
    std::vector<ExtBall> v = v0;
    nlohmann::json where;
    Ball gap;
    if (s == &before) {
      const Ball w(s->own[0]);
      v[ix.t()] = ExtBall::of(w);
      gap = minus(eval_extended(m.upper_w, v), eval_extended(m.lower_w, v)).ball();
      const Ball t = s->params[m.settling] * (Ball(1) - w);
      where = {{"t", t.str(17)}, {"w = (Ts - t)/Ts", s->own[0]}};
    } else {
      gap = minus(eval_extended(m.upper_settled, v), eval_extended(m.lower_settled, v)).ball();
      where = {{"t", ">= Ts"}};
    }
    r.verdict = Verdict::fails;
    r.witness = where;
    r.witness["K_u - K_l"] = gap.str(12);
    r.witness["values"] = (s == &before ? box : sbox).describe(s->params);
    r.evidence = fmt::format(
        "the funnel closes: K_u - K_l = {} at t = {}{}{}", mid(gap), where["t"].get<std::string>(),
        s == &before ? fmt::format(" (w = (Ts - t)/Ts = {:.6g})", s->own[0]) : "",
        (s == &before ? box : sbox).dims.empty() ? "" : " at " + r.witness["values"].dump());
    return r;
  }
  if (settled.res.outcome != SearchOutcome::certified ||
      before.res.outcome != SearchOutcome::certified) {
    const bool pre = before.res.outcome != SearchOutcome::certified;
    r.verdict = Verdict::undecided;
    r.evidence = fmt::format("no enclosure K_u - K_l > 0 {} {} ({})",
                             pre ? "on t in [0, Ts)" : "for t >= Ts", (pre ? box : sbox).over(),
                             undecided_reason((pre ? before : settled).res));
    if (pre && !before.res.left_hull.empty()) {
      const Range& w = before.res.left_hull.back();
      r.evidence += fmt::format("; left: w = (Ts - t)/Ts in [{:.6g}, {:.6g}]", w.first, w.second);
    }
    return r;
  }
  r.verdict = Verdict::certified;
  r.certificate = {{"domain",
                    "t in [0, Ts) as w = (Ts - t)/Ts in (0, 1] (the end w -> 0+, t -> "
                    "Ts-, in extended balls), and t >= Ts; " +
                        box.over()},
                   {"boxes", r.samples},
                   {"max_depth", before.res.max_depth}};
  r.evidence = fmt::format(
      "K_u - K_l > 0 on t in [0, Ts) ({} Arb boxes in w = (Ts - t)/Ts in (0, 1], the box at "
      "w -> 0+ (t -> Ts-) enclosed by extended balls) and for t >= Ts, {}",
      before.res.boxes, box.over());
  return r;
}

/// model.settles at the parameter balls p: the highest order j whose deviation converges
/// (-1: none), the deviation that did not, and the samples taken.
struct SettleRun {
  int order = -1;
  nlohmann::json last = nlohmann::json::object();
  std::uint64_t samples = 0;
};

SettleRun settle_run(const AxiomModel& m, const std::vector<Ball>& p) {
  const ModelVar ix{m.parameters.size()};
  std::vector<Ball> v = p;
  v.resize(p.size() + 4, Ball(0));
  v[ix.t()] = Ball(1);  // w = 1: t = 0
  const double width =
      std::fabs((eval_ball(m.upper_w, v) - eval_ball(m.lower_w, v)).midpoint()) + 1e-300;
  const double Ts = p[m.settling].upper();
  SettleRun run;
  for (int j = 0; j <= kMaxSettleOrder; ++j) {
    bool ok = true;
    double prev = INFINITY, worst = 0, at_from = INFINITY;
    for (int i = 2; i <= kDecades && ok; ++i) {
      v[ix.t()] = Ball(std::pow(10.0, -i));  // w = 10^-i: t = Ts (1 - 10^-i)
      double dev = 0;
      for (int side = 0; side < 2; ++side) {
        const ExprTree& k = j == 0
                                ? (side ? m.upper_w : m.lower_w)
                                : (side ? m.dupper_w : m.dlower_w)[static_cast<std::size_t>(j - 1)];
        const ExprTree& ks =
            j == 0 ? (side ? m.upper_settled : m.lower_settled)
                   : (side ? m.dupper_settled : m.dlower_settled)[static_cast<std::size_t>(j - 1)];
        const Ball d = eval_ball(k, v) - eval_ball(ks, v);
        if (!d.is_finite()) {
          ok = false;
          break;
        }
        dev = std::max(dev, std::fabs(d.midpoint()) + d.radius());
      }
      dev *= std::pow(Ts, j) / width;
      ++run.samples;
      if (ok && i > 3 && dev > prev && dev > kSettleTolerance) ok = false;  // not decaying
      if (i == kDecayFrom) at_from = dev;
      prev = dev;
      worst = dev;
    }
    // Converged: below the tolerance, or decaying by kDecayFactor over the last decades.
    const bool decays = worst <= kSettleTolerance || worst <= kDecayFactor * at_from;
    if (!ok || !decays) {
      run.last = {{"order", j}, {"scaled deviation at t = Ts (1 - 1e-8)", worst}};
      break;
    }
    run.order = j;
  }
  return run;
}

ClaimResult settles(const AxiomModel& m) {
  const ParamBox box(m, {&m.lower_w, &m.upper_w, &m.lower_settled, &m.upper_settled});
  ClaimResult r;
  // Every parameter value at once (the box's balls), else a point of the box that fails.
  const SettleRun all = settle_run(m, m.values);
  r.samples = all.samples;
  if (all.order >= 0) {
    r.verdict = Verdict::holds;
    r.worst = {{"order", all.order}};
    r.tight = {{"continuous_derivative_order", all.order}};
    r.evidence = fmt::format(
        "K and d^j K/dt^j, j <= {}, reach the settled values at Ts (sampled at t = Ts (1 - "
        "10^-i), i = 2..{}, {}){}",
        all.order, kDecades, box.over(),
        all.order < kMaxSettleOrder ? "; order " + std::to_string(all.order + 1) + " does not"
                                    : "");
    return r;
  }
  for (const std::vector<Ball>& p : box.points()) {
    const SettleRun run = settle_run(m, p);
    r.samples += run.samples;
    if (run.order >= 0) continue;
    r.verdict = Verdict::fails;
    r.witness = run.last;
    if (!box.dims.empty()) r.witness["values"] = box.describe(p);
    r.evidence = "K does not reach its settled value at Ts (" + r.witness.dump() + ")";
    return r;
  }
  r.verdict = Verdict::undecided;
  r.witness = nullptr;
  r.evidence =
      "K reaches its settled value at Ts at every corner and the centre of [values] "
      "(sampled), but not in balls over the whole box (" +
      all.last.dump() + ")";
  return r;
}

/// model.barrier_limits at the parameter balls p.
struct LimitRun {
  bool ok = false, monotone = true;
  double lo = 0, hi = 0, z_mid = 0;
  int last = 0;
  std::uint64_t samples = 0;
};

LimitRun limit_run(const AxiomModel& m, const std::vector<Ball>& p) {
  const ModelVar ix{m.parameters.size()};
  std::vector<Ball> v = p;
  v.resize(p.size() + 4, Ball(0));
  v[ix.t()] = Ball(0);
  // Extended balls: over a box of parameters their ends are balls of their own, tighter than
  // one mid-radius ball (c1 s^-m with c1, m ranges: a ball of [1e150, 1e200] reaches below 0).
  auto ext = [&](const ExprTree& e) { return eval_extended(e, ext_vars(v)); };
  const Ball kl = ext(m.lower).ball(), ku = ext(m.upper).ball();
  const double w = (ku - kl).midpoint();
  auto z1 = [&](const Ball& sl, const Ball& su) {
    v[ix.s_l()] = sl;
    v[ix.s_u()] = su;
    v[ix.e1()] = kl + sl;
    return ext(m.barrier);
  };
  LimitRun run;
  const Ball zm = z1(Ball(w / 2), Ball(w / 2)).ball();
  run.z_mid = (zm.is_finite() ? std::fabs(zm.midpoint()) : INFINITY) + 1;
  double prev_lo = INFINITY, prev_hi = -INFINITY;
  for (int k : kBarrierExponents) {
    const Ball s = Ball(w) * pow(Ball(2), -k);
    run.lo = z1(s, Ball(w) - s).upper();  // z1 at s_l = s is at most this
    run.hi = z1(Ball(w) - s, s).lower();  // and at s_u = s at least this
    if (std::isnan(run.lo)) run.lo = INFINITY;
    if (std::isnan(run.hi)) run.hi = -INFINITY;
    // Only the last points must grow (a smooth term may dominate far from the edge).
    if (k >= kBarrierExponents[std::size(kBarrierExponents) - 3]) {
      run.monotone = run.monotone && run.lo < prev_lo && run.hi > prev_hi;
    }
    prev_lo = run.lo;
    prev_hi = run.hi;
    run.last = k;
    ++run.samples;
  }
  run.ok =
      run.monotone && run.lo < -kBarrierLarge * run.z_mid && run.hi > kBarrierLarge * run.z_mid;
  return run;
}

ClaimResult barrier_limits(const AxiomModel& m) {
  const ParamBox box(m, {&m.barrier, &m.lower, &m.upper});
  ClaimResult r;
  auto worst = [](const LimitRun& run) {
    return nlohmann::json{{"z1(s_l = width 2^-" + std::to_string(run.last) + ")", run.lo},
                          {"z1(s_u = width 2^-" + std::to_string(run.last) + ")", run.hi},
                          {"1 + |z1| mid-funnel", run.z_mid}};
  };
  const LimitRun all = limit_run(m, m.values);
  r.samples = all.samples;
  r.worst = worst(all);
  if (all.ok) {
    r.verdict = Verdict::holds;
    r.evidence = fmt::format(
        "z1 falls monotonically to <= {:.3g} as s_l -> width 2^-{} and rises to >= {:.3g} as "
        "s_u does (t = 0, {}; sampled, Arb)",
        all.lo, all.last, all.hi, box.over());
    return r;
  }
  for (const std::vector<Ball>& p : box.points()) {
    const LimitRun run = limit_run(m, p);
    r.samples += run.samples;
    if (run.ok) continue;
    r.verdict = Verdict::fails;
    r.witness = worst(run);
    if (!box.dims.empty()) r.witness["values"] = box.describe(p);
    r.evidence = fmt::format(
        "z1 does not go to -inf at s_l -> 0+ and +inf at s_u -> 0+: z1 = {:.6g}, {:.6g} at "
        "width 2^-{}{}{}",
        run.lo, run.hi, run.last, run.monotone ? "" : " (not monotone)",
        box.dims.empty() ? "" : " at " + box.describe(p).dump());
    return r;
  }
  r.verdict = Verdict::undecided;
  r.evidence =
      "z1's limits hold at every corner and the centre of [values] (sampled), but not "
      "in balls over the whole box";
  return r;
}

/// The variables of eta1 at (w, f), f the place across the funnel: s_l = (K_u - K_l) f,
/// s_u = (K_u - K_l) (1 - f), e1 = K_l + s_l; `settled`: the funnel of t >= Ts (w unused).
/// Empty when the funnel is not shown open there (no bound on eta1).
std::vector<ExtBall> eta1_vars(const AxiomModel& m, const std::vector<Ball>& p, const Ball& w,
                               const Ball& f, bool box, bool settled) {
  const ModelVar ix{m.parameters.size()};
  std::vector<ExtBall> v = ext_vars(p);
  v[ix.t()] = w_of(w, box);
  const ExtBall kl = eval_extended(settled ? m.lower_settled : m.lower_w, v);
  const ExtBall ku = eval_extended(settled ? m.upper_settled : m.upper_w, v);
  const ExtBall width = minus(ku, kl);
  if (!(width.positive || width.lower() > 0)) return {};
  const Ball g = Ball(1) - f;
  const ExtBall F =
      box ? ExtBall::positive_var(std::max(f.lower(), 0.0), f.upper()) : ExtBall::of(f);
  const ExtBall G =
      box ? ExtBall::positive_var(std::max(g.lower(), 0.0), g.upper()) : ExtBall::of(g);
  const ExtBall sl = proof::ext_mul(width, F);
  v[ix.s_l()] = sl;
  v[ix.s_u()] = proof::ext_mul(width, G);
  v[ix.e1()] = proof::ext_add(kl, sl);
  v[ix.t()] = ExtBall::whole();  // the barrier does not read t
  return v;
}

ClaimResult eta1_positive(const AxiomModel& m) {
  ClaimResult r;
  if (m.eta1_terms_positive) {
    r.verdict = Verdict::certified;
    r.evidence = "every term of eta1 is positive (GiNaC): " + m.eta1_symbolic;
    return r;
  }
  const ModelVar ix{m.parameters.size()};
  // sup -eta1 < 0 over (parameters, w, f) before Ts and (parameters, f) after.
  auto neg_eta1 = [&](bool settled) {
    return [&m, settled](const std::vector<Ball>& p, std::span<const Ball> own, bool box) {
      const Ball w = settled ? Ball(1) : own[0];
      const std::vector<ExtBall> v = eta1_vars(m, p, w, own[settled ? 0 : 1], box, settled);
      if (v.empty()) return ExtBall::whole();
      return minus(ExtBall::of(Ball(0)), eval_extended(m.eta1, v));
    };
  };
  const ParamBox box(m, {&m.eta1, &m.lower_w, &m.upper_w, &m.lower_settled, &m.upper_settled});
  const Search before = search_below_zero(box, {{0.0, 1.0}, {0.0, 1.0}}, neg_eta1(false));
  const Search after = search_below_zero(box, {{0.0, 1.0}}, neg_eta1(true));
  r.samples = before.res.boxes + after.res.boxes;
  for (const Search* s : {&before, &after}) {
    if (s->res.outcome != SearchOutcome::refuted) continue;
    const bool settled = s == &after;
    const Ball w = settled ? Ball(1) : Ball(s->own[0]);
    const Ball f(s->own[settled ? 0 : 1]);
    const std::vector<ExtBall> v = eta1_vars(m, s->params, w, f, false, settled);
    const Ball eta = eval_extended(m.eta1, v).ball();
    const std::string t = settled ? ">= Ts" : (s->params[m.settling] * (Ball(1) - w)).str(17);
    r.verdict = Verdict::fails;
    r.witness = {{"t", t},
                 {"e1", v[ix.e1()].ball().str(17)},
                 {"eta1", eta.str(12)},
                 {"values", box.describe(s->params)}};
    r.evidence =
        fmt::format("eta1 = {} <= 0 at t = {}, e1 = {}{}", mid(eta), t, mid(v[ix.e1()].ball()),
                    box.dims.empty() ? "" : " at " + box.describe(s->params).dump());
    return r;
  }
  if (before.res.outcome == SearchOutcome::certified &&
      after.res.outcome == SearchOutcome::certified) {
    r.verdict = Verdict::certified;
    r.certificate = {{"domain",
                      "(t, e1) in the funnel, t in [0, Ts) as w = (Ts - t)/Ts in (0, 1] "
                      "and t >= Ts, e1 = K_l + (K_u - K_l) f, f in (0, 1); " +
                          box.over()},
                     {"boxes", r.samples}};
    r.evidence = fmt::format(
        "eta1 > 0 on the whole funnel (t >= 0; Arb branch and bound, {} boxes in (w, f) with "
        "w = (Ts - t)/Ts, f the place across the funnel, its open ends in extended balls), {}",
        r.samples, box.over());
    return r;
  }
  const std::string why =
      undecided_reason((before.res.outcome != SearchOutcome::certified ? before : after).res);
  // The sampled fallback: a grid of the funnel at the centre and corners of the box.
  double worst = INFINITY;
  std::uint64_t grid = 0;  // the grid points (r.samples also counts the boxes)
  nlohmann::json at;
  for (const std::vector<Ball>& p : box.points()) {
    std::vector<Ball> pm;
    for (const Ball& b : p) pm.emplace_back(b.midpoint());
    for (int i = 0; i <= kGridT; ++i) {
      const bool settled = i == kGridT;
      const Ball w = settled ? Ball(1) : Ball(1 - (1 - 1e-3) * i / kGridT);
      for (int j = 1; j < kGridE; ++j) {
        const std::vector<ExtBall> v = eta1_vars(m, pm, w, Ball::ratio(j, kGridE), false, settled);
        if (v.empty()) continue;  // the funnel is not shown open there: no point of it
        ++r.samples;
        ++grid;
        const Ball eta = eval_extended(m.eta1, v).ball();
        const std::string t = settled ? ">= Ts" : (pm[m.settling] * (Ball(1) - w)).str(17);
        if (eta.is_finite() && eta.midpoint() < worst) {
          worst = eta.midpoint();
          at = {{"t", t}, {"e1", v[ix.e1()].ball().str(17)}, {"eta1", eta.str(12)}};
          if (!box.dims.empty()) at["values"] = box.describe(pm);
        }
        if (eta <= Ball(0)) {
          r.verdict = Verdict::fails;
          r.witness = at;
          r.evidence = fmt::format("eta1 = {} <= 0 at t = {}, e1 = {}{}", mid(eta), t,
                                   mid(v[ix.e1()].ball()),
                                   box.dims.empty() ? "" : " at " + box.describe(pm).dump());
          return r;
        }
      }
    }
  }
  if (grid == 0) {
    r.verdict = Verdict::undecided;
    r.evidence =
        "no grid point of the funnel where it is shown open (branch and bound: " + why + ")";
    return r;
  }
  r.verdict = Verdict::holds;
  r.worst = at;
  r.evidence = fmt::format(
      "eta1 > 0 at {} points of the funnel (sampled at the centre{} of [values]; smallest "
      "{:.6g}); neither GiNaC (every term positive) nor the branch and bound ({}) showed it "
      "everywhere",
      grid, box.dims.empty() ? "" : " and the corners", worst, why);
  return r;
}

}  // namespace

std::vector<ClaimSpec> model_axiom_specs(const AxiomModel& m) {
  const AxiomModel* p = &m;
  return {
      {"model.initial_inside", "model file", "K_l(0) < e1(0) < K_u(0) for every value of [values]",
       kTest, [p](const RunContext&) { return initial_inside(*p); }},
      {"model.funnel_open", "model file",
       "K_l(t) < K_u(t) for all t >= 0 and every value of [values]", kTest,
       [p](const RunContext&) { return funnel_open(*p); }},
      {"model.settles", "model file",
       "K_l, K_u reach their settled values at Ts, with derivatives continuous up to order k",
       kTest, [p](const RunContext&) { return settles(*p); }},
      {"model.barrier_limits", "model file", "z1 -> -inf as s_l -> 0+ and +inf as s_u -> 0+", kTest,
       [p](const RunContext&) { return barrier_limits(*p); }},
      {"model.eta1_positive", "model file",
       "eta1 = dz1/de1 > 0 inside the funnel for every value of [values]", kTest,
       [p](const RunContext&) { return eta1_positive(*p); }},
  };
}

}  // namespace ppfxt::numeric
