#include "numeric/report/certify_report.hpp"

#include "numeric/report/json_text.hpp"

namespace ppfxt::numeric {

namespace {

/// Compact JSON (one line), as the table prints a box.
constexpr int kOneLine = -1;

}  // namespace

nlohmann::json certificate_json(const ClaimRecord& r) {
  nlohmann::json j{{"id", r.spec->id},
                   {"source", r.spec->source},
                   {"verdict", std::string(verdict_name(r.verdict()))},
                   {"seconds", r.seconds},
                   {"witness", r.result.witness},
                   {"tight", r.result.tight},
                   {"evidence", r.result.evidence}};
  const nlohmann::json& c = r.result.certificate;
  for (const char* key : {"domain", "boxes", "max_depth", "precision_bits", "enclosure", "left"}) {
    j[key] = c.is_object() && c.contains(key) ? c[key] : nlohmann::json(nullptr);
  }
  return j;
}

nlohmann::json certify_report_json(const std::vector<ClaimRecord>& records,
                                   const std::string& version) {
  nlohmann::json claims = nlohmann::json::array();
  for (const auto& r : records) claims.push_back(certificate_json(r));
  return nlohmann::json{{"tool", "ppfxt"}, {"version", version}, {"claims", claims}};
}

std::vector<std::string> certificate_left_lines(const ClaimRecord& r) {
  std::vector<std::string> out;
  const nlohmann::json& left = r.result.certificate.value("left", nlohmann::json(nullptr));
  if (left.is_array()) {
    for (const auto& l : left) out.push_back(json_text(l, kOneLine));
  }
  return out;
}

}  // namespace ppfxt::numeric
