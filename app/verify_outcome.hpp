// The exit code of `ppfxt verify` and `ppfxt certify` (docs/design.md section 8): 0 when the run is
// done; 1 when --strict is given and at least one claim's verdict is `fails`, or when
// --strict-undecided is given and at least one is `fails` or `undecided` (a proof that did not
// finish). `misprint` and `loose` are findings about the paper, not failures of a claim as the
// suite states it, so they never change the exit code.
#pragma once

#include <vector>

#include "app/cli.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::app {

/// What makes a run exit 1.
struct Strictness {
  bool fails = false;      ///< --strict
  bool undecided = false;  ///< --strict-undecided (implies --strict)
};

inline bool any_claim_is(const std::vector<numeric::ClaimRecord>& records, numeric::Verdict v) {
  for (const auto& r : records) {
    if (r.verdict() == v) return true;
  }
  return false;
}

inline int verify_exit_code(const std::vector<numeric::ClaimRecord>& records,
                            const Strictness& strict) {
  const bool fail =
      (strict.fails || strict.undecided) && any_claim_is(records, numeric::Verdict::fails);
  const bool open = strict.undecided && any_claim_is(records, numeric::Verdict::undecided);
  return fail || open ? kStrictFailure : kDone;
}

}  // namespace ppfxt::app
