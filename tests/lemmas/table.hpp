// Access to tests/lemmas/data/lemmas_table.json, the 55-digit reference values written by
// tools/tabulate_lemmas.py (mpmath, dps 60), and the comparisons the formula tests use.
//
// Parameters in the table are the shortest decimal of an IEEE double (the reference value is
// computed at that exact double) or an exact rational "num/den". param<double> parses the
// decimal with std::stod (correct rounding: the same double); param<mp50> converts that double
// exactly, or divides num by den in mp50 for a rational.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "lemmas/scalar.hpp"
#include "lemmas/settling_params.hpp"

namespace ppfxt::test {

/// mp50 results must agree with the 55-digit table to 45 significant digits: mp50 carries 50
/// decimal digits, and the formulas lose at most a few digits to rounding in pow/log/Gamma and
/// to the short chains of arithmetic around them.
inline constexpr int kMp50AgreeDigits = 45;

inline const nlohmann::json& table() {
  static const nlohmann::json t = [] {
    const std::string path = std::string(PPFXT_SOURCE_DIR) + "/tests/lemmas/data/lemmas_table.json";
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    return nlohmann::json::parse(in);
  }();
  return t;
}

/// A table parameter in the scalar type T (see the file comment).
template <class T>
T param(const std::string& s) {
  const auto slash = s.find('/');
  if (slash != std::string::npos) {
    return T(std::stoll(s.substr(0, slash))) / T(std::stoll(s.substr(slash + 1)));
  }
  return T(std::stod(s));
}
template <class T>
T param(const nlohmann::json& row, const char* key) {
  return param<T>(row.at("params").at(key).get<std::string>());
}

/// The reference value as mp50 (rounded from 55 digits to mp50's 50).
inline mp50 ref(const nlohmann::json& v) { return mp50(v.get<std::string>()); }

/// Relative difference |got - want| / scale (scale defaults to |want|; 0 compares absolutely).
inline double rel_err(const mp50& got, const mp50& want, const mp50& scale) {
  const mp50 d = abs(got - want);
  if (scale == 0) return static_cast<double>(d);
  return static_cast<double>(d / abs(scale));
}

/// double result within `rel` relative error of the reference (relative to `scale` when the
/// formula is a difference of terms of that size).
inline ::testing::AssertionResult near_rel(double got, const nlohmann::json& want, double rel,
                                           const mp50* scale = nullptr) {
  const mp50 w = ref(want);
  const double e = rel_err(mp50(got), w, scale ? *scale : w);
  if (std::isfinite(got) && e <= rel) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "double " << got << " vs table " << want.get<std::string>() << ": relative error " << e
         << " > " << rel;
}

/// mp50 result agreeing with the table to `digits` significant digits (relative to `scale` when
/// given).
inline ::testing::AssertionResult agrees_digits(const mp50& got, const nlohmann::json& want,
                                                int digits = kMp50AgreeDigits,
                                                const mp50* scale = nullptr) {
  const mp50 w = ref(want);
  const double e = rel_err(got, w, scale ? *scale : w);
  const double bound = std::pow(10.0, -digits);
  if (e <= bound) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "mp50 " << got.str(50) << " vs table " << want.get<std::string>() << ": relative error "
         << e << " > 1e-" << digits;
}

/// The settling parameters (p, q, mu1, mu2, mu3, tau) of a table row in the scalar type T.
template <class T>
lemmas::SettlingParams<T> settling_row(const nlohmann::json& r) {
  return {param<T>(r, "p"),   param<T>(r, "q"),   param<T>(r, "mu1"),
          param<T>(r, "mu2"), param<T>(r, "mu3"), param<T>(r, "tau")};
}

}  // namespace ppfxt::test
