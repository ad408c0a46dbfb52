// A certificate's verdict and evidence (docs/design.md section 6, `ppfxt certify` JSON) from what
// its proofs computed: `certified` only when every branch-and-bound search certified, every tail
// closed and the cancellation-free form agreed with the printed one at 50 digits; `fails` on a
// rigorous witness (a point ball inside the stated domain entirely on the wrong side); otherwise
// `undecided`, with `left` = what is left: [{reason, boxes, union, sup_lower, sup_upper}].
// Never `holds`. No throws beyond allocation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/engine/claim.hpp"
#include "numeric/proof/branch_and_bound.hpp"
#include "numeric/proof/form_agreement.hpp"

namespace ppfxt::numeric {

/// Budgets of one certificate (`ppfxt certify --max-boxes --max-seconds`); 0 = its default.
struct CertifyBudget {
  std::uint64_t max_boxes = 0;
  double max_seconds = 0;
};

/// The search options with the budget's non-zero limits applied.
void apply_budget(MaxSearchOptions& opt, const CertifyBudget& b);

/// `[lo, hi]` of a domain coordinate; an infinite end is JSON null.
nlohmann::json range_json(double lo, double hi);

/// A point as {name: coordinate}.
nlohmann::json point_json(const std::vector<double>& x, const std::vector<std::string>& names);

/// "[lo, hi]" with 12 significant digits, for evidence lines.
std::string fmt_range(double lo, double hi);

/// The part of a claim's domain a certificate could not close (a tail, or boxes of a search).
struct Left {
  std::string reason;
  nlohmann::json detail = nlohmann::json::object();
};

/// What a certificate computed, turned into the verdict and the `certificate` JSON.
struct CertificateBuilder {
  nlohmann::json domain = nlohmann::json::object();  ///< the claim's domain, with "open"
  long precision_bits = 0;
  std::uint64_t boxes = 0;
  int max_depth = 0;
  nlohmann::json enclosure = nullptr;
  std::vector<Left> left;
  nlohmann::json witness = nullptr;
  bool form_ok = true;

  /// Counts a search's boxes; an undecided search adds what it left.
  void add_search(const std::string& name, const MaxSearchResult& s,
                  const std::vector<std::string>& vars);
  /// A disagreement of the stable and printed forms is a witness (verdict `fails`).
  void add_form_check(const FormAgreement& f);
  /// The verdict (fails > undecided > certified) and the certificate JSON, set on r.
  ClaimResult finish(ClaimResult r) const;
};

/// The search's bounds and argmax as the claim's `worst`.
void fill_search(ClaimResult& r, const MaxSearchResult& s, const std::vector<std::string>& names);

/// A point ball lying entirely at or above `what`: the rigorous counterexample of a search.
nlohmann::json witness_of(const MaxSearchResult& s, const std::vector<std::string>& names,
                          const std::string& what);

/// "certified", "refuted" or "undecided".
const char* outcome_name(SearchOutcome o);

}  // namespace ppfxt::numeric
