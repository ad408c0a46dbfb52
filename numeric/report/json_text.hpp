// JSON text with 17 significant digits for every double (docs/design.md section 8: "numbers with 17
// significant digits"), so that every double read back is the double written. Non-finite doubles
// are written as null (JSON has no NaN or infinity). Used for report/verification.json and, via
// app::dump_json, for every --json output.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace ppfxt::numeric {

/// Serialises `j`; indent < 0 gives one line, otherwise `indent` spaces per level.
std::string json_text(const nlohmann::json& j, int indent = 2);

/// Replaces every non-finite double in `j` (through objects and arrays) by null, as json_text
/// would write it, and returns the places replaced ("key", "outer.inner", "list[3]"), so that a
/// report can tell a value beyond double from an absent one (both null).
nlohmann::json null_non_finite(nlohmann::json& j);

}  // namespace ppfxt::numeric
