#include "numeric/report/json_text.hpp"

#include <cmath>

#include <fmt/core.h>

namespace ppfxt::numeric {

namespace {
void write_json(std::string& out, const nlohmann::json& j, int indent, int depth) {
  const auto nl = [&](int d) {
    if (indent < 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(d * indent), ' ');
  };
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      if (j.empty()) {
        out += "{}";
        return;
      }
      out += '{';
      bool first = true;
      for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) out += ',';
        first = false;
        nl(depth + 1);
        out += nlohmann::json(it.key()).dump();
        out += indent < 0 ? ":" : ": ";
        write_json(out, it.value(), indent, depth + 1);
      }
      nl(depth);
      out += '}';
      return;
    }
    case nlohmann::json::value_t::array: {
      if (j.empty()) {
        out += "[]";
        return;
      }
      out += '[';
      bool first = true;
      for (const auto& v : j) {
        if (!first) out += ',';
        first = false;
        nl(depth + 1);
        write_json(out, v, indent, depth + 1);
      }
      nl(depth);
      out += ']';
      return;
    }
    case nlohmann::json::value_t::number_float: {
      const double v = j.get<double>();
      // -0.0 as "-0.0": "-0" would read back as the integer 0, without its sign.
      if (v == 0 && std::signbit(v)) {
        out += "-0.0";
        return;
      }
      out += std::isfinite(v) ? fmt::format("{:.17g}", v) : "null";
      return;
    }
    default:
      out += j.dump();
  }
}
}  // namespace

std::string json_text(const nlohmann::json& j, int indent) {
  std::string out;
  write_json(out, j, indent, 0);
  return out;
}

namespace {
void null_non_finite_at(nlohmann::json& j, const std::string& where, nlohmann::json& places) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    places.push_back(where);
    j = nullptr;
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      null_non_finite_at(it.value(), where.empty() ? it.key() : where + "." + it.key(), places);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      null_non_finite_at(j[i], fmt::format("{}[{}]", where, i), places);
    }
  }
}
}  // namespace

nlohmann::json null_non_finite(nlohmann::json& j) {
  nlohmann::json places = nlohmann::json::array();
  null_non_finite_at(j, "", places);
  return places;
}

}  // namespace ppfxt::numeric
