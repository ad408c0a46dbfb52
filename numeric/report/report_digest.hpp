// The digest a shard report carries (montecarlo.json, and verification.json of a verify shard):
// "digest" = the FNV-1a 64 hash (numeric/engine/sampler.hpp stream_key, the hash of the scenario
// file's bytes in "scenario_fnv1a") of the report's canonical serialization without its
// "digest" key, as 16 hex digits. Canonical: the report as read back from its own JSON text
// (numeric/report/json_text.hpp, 17 significant digits, so every double is the one written),
// printed by nlohmann::json::dump() (keys sorted, no spaces, shortest round-trip numbers); so a
// change of layout or of a number's spelling that reads back to the same value keeps the
// digest, and any change of a value, a key, a record or the header (tool, version, seed,
// scenario hash, shard K/N, ...) changes it.
// The digest catches a report edited by hand or damaged on its way, not a forger: anyone who can
// edit the file can compute the digest anew (it is not a signature).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace ppfxt::numeric {

/// The digest of `report` (any "digest" key in it is left out).
std::string report_digest(const nlohmann::json& report);

/// `report` with its "digest" set.
void seal_report(nlohmann::json& report);

/// True when `report` has a "digest" and it is report_digest(report).
bool report_digest_matches(const nlohmann::json& report);

}  // namespace ppfxt::numeric
