#include "app/cli.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>

#include <fmt/core.h>
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_int.hpp>

#include "lemmas/scalar.hpp"
#include "numeric/report/json_text.hpp"

namespace ppfxt::app {

namespace {
using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;

[[noreturn]] void not_a_number(const std::string& name, const std::string& text) {
  throw UsageError(
      fmt::format("--{}: '{}' is not a number (write a fraction like 3/5, a decimal like 0.6, "
                  "or sqrt(K), pi, e times or over a rational, like sqrt(2)/2 or pi/4)",
                  name, text));
}

cpp_int pow10(int k) {
  cpp_int r = 1;
  for (int i = 0; i < k; ++i) r *= 10;
  return r;
}

/// A decimal digit string as an integer. cpp_int's string constructor reads a leading 0 as an
/// octal prefix, so leading zeros are stripped first.
cpp_int decimal_integer(const std::string& digits) {
  const auto first = digits.find_first_not_of('0');
  return first == std::string::npos ? cpp_int(0) : cpp_int(digits.substr(first));
}

/// Largest decimal exponent accepted: beyond it the value leaves the double range anyway, and
/// the bound keeps the exact integer arithmetic small.
constexpr long kMaxDecimalExponent = 400;

/// Longest text read as a number: std::regex matches recursively, and a text of about 10^5
/// characters overflows the stack. 1000 characters hold any double written out (17 digits and an
/// exponent), any ratio of 63-bit integers, and the 303-character decimals of 1 - 1e-301.
constexpr std::size_t kMaxNumberText = 1000;

/// UsageError when `text` is longer than kMaxNumberText (its start quoted).
void refuse_long_number(const std::string& flag, const std::string& text) {
  if (text.size() <= kMaxNumberText) return;
  throw UsageError(fmt::format("{}: '{}...' has {} characters, above the {} a number may have",
                               flag, text.substr(0, 20), text.size(), kMaxNumberText));
}

/// An unsigned fraction "n/d" or decimal "12.5e-3" (no sign), exactly; empty if `text` is
/// neither. Throws UsageError on a zero denominator.
std::optional<cpp_rational> parse_unsigned_rational(const std::string& name,
                                                    const std::string& text) {
  static const std::regex fraction(R"(^\s*(\d+)\s*/\s*(\d+)\s*$)");
  static const std::regex decimal(R"(^\s*(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?\s*$)");
  std::smatch m;
  if (std::regex_match(text, m, fraction)) {
    const cpp_int den = decimal_integer(m[2].str());
    if (den == 0) throw UsageError(fmt::format("--{}: '{}' has a zero denominator", name, text));
    return cpp_rational(decimal_integer(m[1].str()), den);
  }
  if (std::regex_match(text, m, decimal) && (m[1].length() + m[2].length()) > 0) {
    const std::string digits = m[1].str() + m[2].str();
    // An exponent longer than a long holds is beyond kMaxDecimalExponent too (std::stol threw).
    if (m[3].length() > std::numeric_limits<long>::digits10) return std::nullopt;
    long exponent = m[3].matched ? std::stol(m[3].str()) : 0;
    exponent -= static_cast<long>(m[2].length());
    if (std::labs(exponent) > kMaxDecimalExponent) return std::nullopt;
    const cpp_int num = decimal_integer(digits);
    if (exponent >= 0) return cpp_rational(num * pow10(static_cast<int>(exponent)));
    return cpp_rational(num, pow10(static_cast<int>(-exponent)));
  }
  return std::nullopt;
}

/// Exact square root of a non-negative rational if it is the square of one.
std::optional<cpp_rational> exact_sqrt(const cpp_rational& r) {
  const cpp_int n = numerator(r), d = denominator(r);
  const cpp_int sn = sqrt(n), sd = sqrt(d);
  if (sn * sn == n && sd * sd == d) return cpp_rational(sn, sd);
  return std::nullopt;
}

/// The irrational forms: [R*] (sqrt(R) | pi | e) [(*|/) R], R an unsigned rational.
/// Returns the 50-digit value, or the exact rational for sqrt of a square; empty if no match.
struct IrrationalForm {
  std::optional<cpp_rational> exact;  ///< sqrt of a perfect square
  mp50 value = 0;
};
std::optional<IrrationalForm> parse_irrational(const std::string& name, const std::string& body) {
  static const std::regex form(
      R"(^\s*(?:([0-9./eE+-]+?)\s*\*\s*)?(sqrt\s*\(([^()]*)\)|pi|e)\s*(?:([*/])\s*([0-9.eE+-]+))?\s*$)");
  std::smatch m;
  if (!std::regex_match(body, m, form)) return std::nullopt;
  cpp_rational factor = 1;
  if (m[1].matched) {
    const auto f = parse_unsigned_rational(name, m[1].str());
    if (!f) return std::nullopt;
    factor *= *f;
  }
  if (m[4].matched) {
    const auto f = parse_unsigned_rational(name, m[5].str());
    if (!f) return std::nullopt;
    if (m[4] == "/") {
      if (*f == 0) throw UsageError(fmt::format("--{}: '{}' divides by zero", name, body));
      factor /= *f;
    } else {
      factor *= *f;
    }
  }
  IrrationalForm out;
  const std::string base = m[2].str();
  if (m[3].matched) {
    const auto radicand = parse_unsigned_rational(name, m[3].str());
    if (!radicand) return std::nullopt;
    if (const auto root = exact_sqrt(*radicand)) {
      out.exact = *root * factor;
      return out;
    }
    out.value = sqrt(mp50(numerator(*radicand)) / mp50(denominator(*radicand)));
  } else if (base == "pi") {
    out.value = boost::math::constants::pi<mp50>();
  } else {
    out.value = boost::math::constants::e<mp50>();
  }
  out.value *= mp50(numerator(factor)) / mp50(denominator(factor));
  return out;
}
}  // namespace

Number parse_number(const std::string& name, const std::string& text) {
  refuse_long_number("--" + name, text);
  static const std::regex sign(R"(^\s*([+-])(.*)$)");
  std::smatch m;
  std::string body = text;
  bool negative = false;
  if (std::regex_match(text, m, sign)) {
    negative = m[1] == "-";
    body = m[2].str();
  }
  Number out;
  out.text = text;
  std::optional<cpp_rational> rational = parse_unsigned_rational(name, body);
  if (!rational) {
    const auto irrational = parse_irrational(name, body);
    if (!irrational) not_a_number(name, text);
    if (irrational->exact) {
      rational = irrational->exact;
    } else {
      out.irrational = true;
      out.negative = negative && irrational->value != 0;
      out.value50 = out.negative ? mp50(-irrational->value) : irrational->value;
      out.value = static_cast<double>(out.value50);
      if (!std::isfinite(out.value)) not_a_number(name, text);
      return out;
    }
  }
  const cpp_int num = numerator(*rational), den = denominator(*rational);
  out.negative = negative && num != 0;
  out.rational = out.negative ? cpp_rational(-*rational) : *rational;
  out.value50 = mp50(num) / mp50(den) * (out.negative ? -1 : 1);
  out.value = static_cast<double>(*rational) * (out.negative ? -1.0 : 1.0);
  if (!std::isfinite(out.value)) not_a_number(name, text);
  const cpp_int limit = cpp_int(std::numeric_limits<std::int64_t>::max());
  if (num > 0 && num <= limit && den <= limit) {
    out.exact = lemmas::Ratio{static_cast<std::int64_t>(num), static_cast<std::int64_t>(den)};
  }
  return out;
}

std::uint64_t parse_count(const std::string& name, const std::string& text, std::uint64_t min,
                          std::uint64_t max, const std::string& what) {
  refuse_long_number("--" + name, text);
  static const std::regex form(R"(^\s*(\d+)(?:[eE]\+?(\d+))?\s*$)");
  const auto refuse = [&] {
    throw UsageError(
        fmt::format("--{}: '{}' is not an integer in {}..{} ({})", name, text, min, max, what));
  };
  std::smatch m;
  if (!std::regex_match(text, m, form)) refuse();
  cpp_int value = decimal_integer(m[1].str());
  if (m[2].matched) {
    // An exponent beyond the digits of max cannot give a value in range (unless the mantissa
    // is 0); the check keeps pow10 small.
    const std::string e = m[2].str();
    const auto first = e.find_first_not_of('0');
    const std::size_t digits = first == std::string::npos ? 0 : e.size() - first;
    if (digits > 2) {
      if (value != 0) refuse();
    } else {
      value *= pow10(std::stoi(e));
    }
  }
  if (value < min || value > max) refuse();
  return static_cast<std::uint64_t>(value);
}

std::string dump_json(const nlohmann::json& j, int indent) { return numeric::json_text(j, indent); }

void print_json(const nlohmann::json& j) { fmt::print("{}\n", dump_json(j, 2)); }

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

numeric::Shard parse_shard(const std::string& text) {
  refuse_long_number("--shard", text);
  static const std::regex form(R"(^\s*(\d+)\s*/\s*(\d+)\s*$)");
  std::smatch m;
  if (std::regex_match(text, m, form)) {
    try {
      const numeric::Shard s{std::stoull(m[1].str()), std::stoull(m[2].str())};
      if (s.count >= 1 && s.index < s.count) return s;
    } catch (const std::out_of_range&) {
    }
  }
  throw UsageError(
      fmt::format("--shard: '{}' must be K/N with 0 <= K < N (docs/design.md section 10)", text));
}

}  // namespace ppfxt::app
