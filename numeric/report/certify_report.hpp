// The output of `ppfxt certify` (studies/verify.hpp certify) written in one place: the JSON
// object {"tool": "ppfxt", "version", "claims": [...]} with, per claim, id, source, verdict
// (certified | fails | undecided), seconds, witness, tight, evidence and the certificate's
// domain, boxes, max_depth, precision_bits, enclosure and left at the top level (null when the
// certificate has none), and the lines of the boxes a certificate left undecided.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

/// One claim as `certify --json` prints it.
nlohmann::json certificate_json(const ClaimRecord& record);

/// The whole `certify --json` object; `version` is PPFXT_VERSION.
nlohmann::json certify_report_json(const std::vector<ClaimRecord>& records,
                                   const std::string& version);

/// Each box the certificate's "left" lists (what a search did not decide), as one line of
/// compact JSON; empty when there is none.
std::vector<std::string> certificate_left_lines(const ClaimRecord& record);

}  // namespace ppfxt::numeric
