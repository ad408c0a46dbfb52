#include "numeric/report/report_digest.hpp"

#include <fmt/core.h>

#include "numeric/engine/sampler.hpp"
#include "numeric/report/json_text.hpp"

namespace ppfxt::numeric {

namespace {
/// The key of the digest in a report.
constexpr const char* kDigestKey = "digest";
}  // namespace

std::string report_digest(const nlohmann::json& report) {
  nlohmann::json body = report;
  if (body.is_object()) body.erase(kDigestKey);
  // Read back from the text ppfxt writes: the values the reader will see.
  const std::string canonical = nlohmann::json::parse(json_text(body, -1)).dump();
  return fmt::format("{:016x}", stream_key(canonical));
}

void seal_report(nlohmann::json& report) { report[kDigestKey] = report_digest(report); }

bool report_digest_matches(const nlohmann::json& report) {
  if (!report.is_object() || !report.contains(kDigestKey)) return false;
  const nlohmann::json& d = report[kDigestKey];
  return d.is_string() && d.get<std::string>() == report_digest(report);
}

}  // namespace ppfxt::numeric
