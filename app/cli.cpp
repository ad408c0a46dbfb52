#include "app/cli.hpp"

#include "numeric/json_text.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <regex>

#include <fmt/core.h>
#include <boost/multiprecision/cpp_int.hpp>

namespace ppfxt::app {

namespace {
using boost::multiprecision::cpp_int;

[[noreturn]] void not_a_number(const std::string& name, const std::string& text) {
  throw UsageError(
      fmt::format("--{}: '{}' is not a number (write a fraction like 3/5 or a "
                  "decimal like 0.6)",
                  name, text));
}

cpp_int pow10(int k) {
  cpp_int r = 1;
  for (int i = 0; i < k; ++i) r *= 10;
  return r;
}
}  // namespace

Number parse_number(const std::string& name, const std::string& text) {
  static const std::regex fraction(R"(^\s*([+-]?)(\d+)\s*/\s*(\d+)\s*$)");
  static const std::regex decimal(R"(^\s*([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?\s*$)");
  std::smatch m;
  cpp_int num, den;
  bool negative = false;
  if (std::regex_match(text, m, fraction)) {
    negative = m[1] == "-";
    num = cpp_int(m[2].str());
    den = cpp_int(m[3].str());
    if (den == 0) {
      throw UsageError(fmt::format("--{}: '{}' has a zero denominator", name, text));
    }
  } else if (std::regex_match(text, m, decimal) && (m[2].length() + m[3].length()) > 0) {
    negative = m[1] == "-";
    const std::string digits = m[2].str() + m[3].str();
    long exponent = m[4].matched ? std::stol(m[4].str()) : 0;
    exponent -= static_cast<long>(m[3].length());
    if (std::labs(exponent) > 400) not_a_number(name, text);
    num = cpp_int(digits);
    den = 1;
    if (exponent >= 0) {
      num *= pow10(static_cast<int>(exponent));
    } else {
      den = pow10(static_cast<int>(-exponent));
    }
  } else {
    not_a_number(name, text);
  }
  const cpp_int g = gcd(num, den);
  if (g != 0) {
    num /= g;
    den /= g;
  }
  Number out;
  out.text = text;
  out.negative = negative && num != 0;
  const boost::multiprecision::cpp_rational r(num, den);
  out.value = static_cast<double>(r) * (out.negative ? -1.0 : 1.0);
  if (!std::isfinite(out.value)) not_a_number(name, text);
  const cpp_int limit = cpp_int(std::numeric_limits<std::int64_t>::max());
  if (num > 0 && num <= limit && den <= limit) {
    out.exact = lemmas::Ratio{static_cast<std::int64_t>(num), static_cast<std::int64_t>(den)};
  }
  return out;
}

std::string dump_json(const nlohmann::json& j, int indent) { return numeric::json_text(j, indent); }

void print_json(const nlohmann::json& j) { fmt::print("{}\n", dump_json(j, 2)); }

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace ppfxt::app
