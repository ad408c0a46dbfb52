#include "numeric/proof/certificate.hpp"
#include "lemmas/enum_names.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace ppfxt::numeric {

void apply_budget(MaxSearchOptions& opt, const CertifyBudget& b) {
  if (b.max_boxes > 0) opt.max_boxes = b.max_boxes;
  if (b.max_seconds > 0) opt.max_seconds = b.max_seconds;
}

nlohmann::json range_json(double lo, double hi) {
  auto end = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
  };
  return nlohmann::json::array({end(lo), end(hi)});
}

nlohmann::json point_json(const std::vector<double>& x, const std::vector<std::string>& names) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < x.size() && i < names.size(); ++i) j[names[i]] = x[i];
  return j;
}

std::string fmt_range(double lo, double hi) { return fmt::format("[{:.12g}, {:.12g}]", lo, hi); }

void CertificateBuilder::add_search(const std::string& name, const MaxSearchResult& s,
                                    const std::vector<std::string>& vars) {
  boxes += s.boxes;
  max_depth = std::max(max_depth, s.max_depth);
  if (s.outcome == SearchOutcome::undecided) {
    nlohmann::json hull = nlohmann::json::object();
    for (std::size_t i = 0; i < s.left_hull.size() && i < vars.size(); ++i) {
      hull[vars[i]] = range_json(s.left_hull[i].first, s.left_hull[i].second);
    }
    left.push_back({name + ": " + s.stop_reason,
                    {{"boxes", s.left_boxes},
                     {"union", hull},
                     {"sup_upper", s.sup_upper},
                     {"sup_lower", s.sup_lower}}});
  }
}
void CertificateBuilder::add_form_check(const FormAgreement& f) {
  if (!f.ok()) {
    form_ok = false;
    if (witness.is_null()) {
      witness = f.json();
      witness["note"] =
          "the cancellation-free form certified differs from the printed formula at 50 digits";
    }
  }
}
ClaimResult CertificateBuilder::finish(ClaimResult r) const {
  if (!witness.is_null()) {
    r.verdict = Verdict::fails;
    r.witness = witness;
  } else if (left.empty() && form_ok) {
    r.verdict = Verdict::certified;
  } else {
    r.verdict = Verdict::undecided;
  }
  nlohmann::json left_json = nullptr;
  if (r.verdict == Verdict::undecided) {
    left_json = nlohmann::json::array();
    for (const auto& l : left) {
      nlohmann::json j = l.detail;
      j["reason"] = l.reason;
      left_json.push_back(j);
    }
  }
  r.samples = boxes;
  r.certificate = {{"domain", domain},       {"boxes", boxes},
                   {"max_depth", max_depth}, {"precision_bits", precision_bits},
                   {"enclosure", enclosure}, {"left", left_json}};
  return r;
}

void fill_search(ClaimResult& r, const MaxSearchResult& s, const std::vector<std::string>& names) {
  r.worst = nlohmann::json{{"sup_lower", s.sup_lower},
                           {"sup_upper", s.sup_upper},
                           {"argmax", point_json(s.argmax, names)},
                           {"boxes", s.boxes},
                           {"max_depth", s.max_depth}};
}

/// A point ball lying entirely at or above `bound`: the rigorous counterexample of a search.
nlohmann::json witness_of(const MaxSearchResult& s, const std::vector<std::string>& names,
                          const std::string& what) {
  return nlohmann::json{{"point", point_json(s.argmax, names)},
                        {"value_lower_bound", s.sup_lower},
                        {"note", "Arb ball at the point lies certainly above " + what}};
}

constexpr lemmas::EnumName<SearchOutcome> kOutcomeNames[] = {
    {SearchOutcome::certified, "certified"},
    {SearchOutcome::refuted, "refuted"},
    {SearchOutcome::undecided, "undecided"}};

// The names are literals, so the view is terminated.
const char* outcome_name(SearchOutcome o) { return lemmas::name_of(kOutcomeNames, o).data(); }

}  // namespace ppfxt::numeric
