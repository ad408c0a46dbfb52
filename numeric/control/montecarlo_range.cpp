#include "numeric/control/montecarlo_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "lemmas/funnel_order.hpp"
#include "lemmas/performance_function.hpp"

namespace ppfxt::numeric {

std::string x1_range_funnel_problem(const ParamRange& x1, double x1d0,
                                    const std::vector<RunSpec>& runs,
                                    const std::vector<std::string>& campaign) {
  const std::string range = fmt::format("[{:.9g}, {:.9g}]", x1.lo, x1.hi);
  for (const auto& run : runs) {
    if (!campaign.empty() &&
        std::find(campaign.begin(), campaign.end(), run.name) == campaign.end())
      continue;
    for (const double x1_0 : {x1.lo, x1.hi}) {
      lemmas::PfParams<double> p = run.funnel.params;
      p.e0 = x1_0 - x1d0;
      const double Kl = lemmas::pf(run.funnel.pf, lemmas::PfSide::lower, 0.0, p);
      const double Ku = lemmas::pf(run.funnel.pf, lemmas::PfSide::upper, 0.0, p);
      if (run.kind == LawKind::proposed && !(Kl < p.e0 && p.e0 < Ku)) {
        return fmt::format(
            "the range {} draws x1(0) = {:.17g}, e1(0) = x1(0) - x1d(0) = {:.17g}, outside the "
            "open funnel (K_l(0), K_u(0)) = ({:.17g}, {:.17g}) of run '{}' ({} PF, Delta = {:.9g}, "
            "Delta_bar = {:.9g}: below the rounding of e1(0)); (21)-(28) need e1(0) inside the "
            "funnel, K_l(0) < e1(0) < K_u(0)",
            range, x1_0, p.e0, Kl, Ku, run.name, lemmas::pf_name(run.funnel.pf), p.delta_l,
            p.delta_u);
      }
      if (const auto o = lemmas::funnel_order(run.funnel.pf, p);
          o.outcome != lemmas::FunnelOrder::Outcome::ordered) {
        return fmt::format(
            "the range {} draws x1(0) = {:.17g}, where the funnel of run '{}' is "
            "not a funnel: {}",
            range, x1_0, run.name, lemmas::funnel_crossing_message(run.funnel.pf, p, o));
      }
    }
  }
  return {};
}

NormalInterval normal_interval(const ParamRange& r) {
  const auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double alpha = (r.lo - r.mean) / r.sd, beta = (r.hi - r.mean) / r.sd;
  if (alpha > 0) return {phi(-beta), phi(-alpha), true};
  return {phi(alpha), phi(beta), false};
}

std::string normal_range_problem(const ParamRange& r) {
  const NormalInterval n = normal_interval(r);
  if (n.b - n.a >= std::numeric_limits<double>::min()) return "";
  return fmt::format(
      "the normal (mean {:.9g}, sd {:.9g}) puts a mass of {:.3g} on [lo, hi] = [{:.9g}, {:.9g}], "
      "below the least normal double {:.3g}: its truncation to [lo, hi] cannot be drawn (move "
      "the mean within about 37 sd of the range, or draw it uniform)",
      r.mean, r.sd, n.b - n.a, r.lo, r.hi, std::numeric_limits<double>::min());
}

}  // namespace ppfxt::numeric
