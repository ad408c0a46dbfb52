// The exit code of `ppfxt verify` (DESIGN.md section 4): 0 when the run is done, 1 when --strict
// is given and at least one claim's verdict is `fails`. `misprint` and `loose` are findings about
// the paper, not failures of a claim as the suite states it, so they never change the exit code.
#pragma once

#include <vector>

#include "app/cli.hpp"
#include "numeric/claim.hpp"

namespace ppfxt::app {

inline bool any_claim_fails(const std::vector<numeric::ClaimRecord>& records) {
  for (const auto& r : records) {
    if (r.result.verdict == numeric::Verdict::fails) return true;
  }
  return false;
}

inline int verify_exit_code(const std::vector<numeric::ClaimRecord>& records, bool strict) {
  return strict && any_claim_fails(records) ? kStrictFailure : kDone;
}

}  // namespace ppfxt::app
