// libFuzzer target: app/cli.hpp parse_number on arbitrary text. Accepted: a Number whose value
// is not NaN and, when the exact rational is known, is within one ulp of it; or UsageError.
// Anything else (another exception, a sanitizer report, an abort) is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ppfxt::app::Number x = ppfxt::app::parse_number("x", text);
    if (std::isnan(x.value)) std::abort();
    if (x.exact) {
      const long double r = static_cast<long double>(x.exact->num) / x.exact->den;
      const double want = static_cast<double>(x.negative ? -r : r);
      if (std::isfinite(want) && x.value != want && std::nextafter(x.value, want) != want) {
        std::abort();
      }
    }
  } catch (const ppfxt::app::UsageError&) {
  }
  return 0;
}
