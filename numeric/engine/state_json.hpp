// A double in the state of an accumulator (numeric/engine/campaign_state.hpp), exactly: a JSON
// number when finite (nlohmann::json writes the shortest text that reads back to the same
// double), else the string "nan", "inf" or "-inf" (JSON has no such numbers; written as numbers
// they would read back as null). double_from_state throws std::invalid_argument on any other
// value.
#pragma once

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace ppfxt::numeric {

inline nlohmann::json double_state(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

inline double double_from_state(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  throw std::invalid_argument(std::string("accumulator state: a ") + j.type_name() +
                              " where a double is kept (a number, \"nan\", \"inf\" or \"-inf\")");
}

}  // namespace ppfxt::numeric
