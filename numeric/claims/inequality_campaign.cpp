// The sampled inequalities of Section II.C (numeric/claims/inequality_campaign.hpp).
#include "numeric/claims/inequality_campaign.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace ppfxt::numeric::inequalities {

Campaign make_campaign(std::initializer_list<std::pair<const char*, Strictness>> sides) {
  Campaign c;
  for (const auto& [name, strict] : sides)
    c.sides.push_back(Side{name, strict, MarginTally(strict), 0});
  return c;
}

void Campaign::merge(const Campaign& o) {
  if (o.sides.size() != sides.size()) throw std::invalid_argument("Campaign::merge: side count");
  for (std::size_t k = 0; k < sides.size(); ++k) {
    sides[k].tally.merge(o.sides[k].tally);
    sides[k].double_violations += o.sides[k].double_violations;
    sides[k].equalities += o.sides[k].equalities;
  }
  forms.merge(o.forms);
}

nlohmann::json Campaign::state() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& side : sides) {
    out.push_back({{"tally", side.tally.state()},
                   {"double_violations", side.double_violations},
                   {"equalities", side.equalities}});
  }
  return {{"sides", out}, {"forms", forms.state()}};
}

void Campaign::load_state(const nlohmann::json& j) {
  const auto& in = j.at("sides");
  if (!in.is_array() || in.size() != sides.size()) {
    throw std::invalid_argument("Campaign::load_state: the state has another side count");
  }
  for (std::size_t k = 0; k < sides.size(); ++k) {
    sides[k].tally.load_state(in[k].at("tally"));
    sides[k].double_violations = in[k].at("double_violations").get<std::uint64_t>();
    sides[k].equalities = in[k].at("equalities").get<std::uint64_t>();
  }
  forms.load_state(j.at("forms"));
}

ClaimResult summarise(const Campaign& c) {
  ClaimResult r;
  r.samples = c.sides.empty() ? 0 : c.sides.front().tally.samples();
  nlohmann::json worst = nlohmann::json::object();
  std::uint64_t alarms = 0, unresolved = 0;
  for (const auto& s : c.sides) {
    r.rechecks += s.tally.rechecks();
    nlohmann::json w = s.tally.worst();
    w["rechecks"] = s.tally.rechecks();
    w["double_violations"] = s.double_violations;
    w["confirmed_violations"] = s.tally.violations();
    w["unresolved_at_200_digits"] = s.tally.unresolved();
    if (s.equalities > 0) w["equality_cases_not_sampled"] = s.equalities;
    unresolved += s.tally.unresolved();
    worst[s.name] = w;
    alarms += s.double_violations - s.tally.violations();
    if (r.witness.is_null() && s.tally.violations() > 0) {
      r.witness = s.tally.witness();
      r.witness["side"] = s.name;
    }
  }
  worst["double_false_alarms"] = alarms;
  if (c.forms.points() > 0) {
    worst["stable_vs_printed_mp50"] = c.forms.json();
    if (!c.forms.ok() && r.witness.is_null()) {
      // The sampled (cancellation-free) form is not the printed formula: nothing sampled speaks
      // for the printed statement.
      r.witness = c.forms.json();
      r.witness["side"] = "stable form vs printed form";
    }
  }
  r.worst = worst;
  r.verdict = !r.witness.is_null() ? Verdict::fails
              : unresolved > 0     ? Verdict::undecided
                                   : Verdict::holds;
  return r;
}

/// The evidence line of a failed Lemma 7 / 8 claim: which check produced the witness.
std::string failure_text(const ClaimResult& r, const std::string& statement) {
  if (r.witness.value("side", "") == "stable form vs printed form") {
    return fmt::format(
        "{} samples; the cancellation-free form differs from the printed formula at 50 digits "
        "(deviation {:.3g} of the allowance at the witness): the sampled check does not speak "
        "for the printed {}",
        r.samples, r.witness.value("deviation_over_allowance", 0.0), statement);
  }
  return fmt::format("{} samples; {} fails, counterexample confirmed at 50 digits", r.samples,
                     statement);
}

/// Points at which the stable form was compared with the printed one (0 when not checked).
std::uint64_t form_points(const ClaimResult& r) {
  return r.worst.contains("stable_vs_printed_mp50")
             ? r.worst["stable_vs_printed_mp50"]["points"].get<std::uint64_t>()
             : 0;
}

std::string digits(const mp50& x, int n) { return x.str(n, std::ios_base::scientific); }

}  // namespace ppfxt::numeric::inequalities
