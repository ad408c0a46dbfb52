#include "numeric/report/montecarlo_json.hpp"

#include <limits>
#include <optional>

#include "numeric/report/json_text.hpp"

namespace ppfxt::numeric {

namespace {

nlohmann::json opt_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
std::optional<double> opt_of(const nlohmann::json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>());
}
/// A record's magnitude (int u1^2, peak |u1|: always there, >= 0): null is one beyond double,
/// written so because JSON has no infinity.
double magnitude_of(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

nlohmann::json quantiles_json(const QuantileSet& q) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < std::size(kSummaryQuantiles); ++i) {
    j[kSummaryQuantileNames[i]] = opt_json(q.at[i]);
  }
  return j;
}

}  // namespace

nlohmann::json summary_json(const std::vector<LawSummary>& summary) {
  nlohmann::json out = nlohmann::json::array();
  for (const LawSummary& s : summary) {
    nlohmann::json law_summary{
        {"name", s.name},
        {"runs", s.runs},
        {"in_funnel", s.in_funnel},
        {"fraction", s.fraction},
        {"clopper_pearson_95", {s.clopper_pearson_95.first, s.clopper_pearson_95.second}},
        {"never_entered_residual", s.never_entered_residual},
        {"stopped_non_finite", s.stopped_non_finite},
        {"quantiles",
         {{"integral_u1_sq", quantiles_json(s.integral_u1_sq)},
          {"peak_abs_u1", quantiles_json(s.peak_abs_u1)},
          {"max_abs_e1_after_Ts", quantiles_json(s.max_abs_e1_after_Ts)},
          {"t_enter_residual", quantiles_json(s.t_enter_residual)}}},
        {"worst_run", s.worst_run}};
    law_summary["non_finite"] = null_non_finite(law_summary);
    out.push_back(std::move(law_summary));
  }
  return out;
}

nlohmann::json summary_json(const MonteCarloResult& r) { return summary_json(summarize(r)); }

nlohmann::json to_json(const MonteCarloResult& r) {
  nlohmann::json recs = nlohmann::json::array();
  for (const auto& rec : r.records) {
    const auto& d = rec.draw;
    recs.push_back({{"index", rec.index},
                    {"law", rec.law},
                    {"in_funnel", rec.in_funnel},
                    {"exit_time", opt_json(rec.exit_time)},
                    {"integral_u1_sq", rec.integral_u1_sq},
                    {"peak_abs_u1", rec.peak_abs_u1},
                    {"stopped_non_finite", rec.stopped_non_finite},
                    {"max_abs_e1_after_Ts", opt_json(rec.max_abs_e1_after_Ts)},
                    {"t_enter_residual", opt_json(rec.t_enter_residual)},
                    {"draw",
                     {{"J_alpha", d.plant.J_alpha},
                      {"L_a", d.plant.L_a},
                      {"m_e", d.plant.m_e},
                      {"d_amp", d.plant.d_amp},
                      {"d_freq", d.plant.d_freq},
                      {"d_phase", d.plant.d_phase},
                      {"x1_0", d.x1_0},
                      {"x2_0", d.x2_0}}}});
  }
  nlohmann::json env = nlohmann::json::object();
  for (std::size_t l = 0; l < r.laws.size(); ++l) {
    const Envelope& e = r.envelopes[l];
    env[r.laws[l]] = {{"dt", e.dt}, {"e1_min", e.e1_min}, {"e1_max", e.e1_max}};
  }
  return {{"laws", r.laws}, {"summary", summary_json(r)}, {"records", recs}, {"envelopes", env}};
}

MonteCarloResult from_json(const nlohmann::json& j) {
  MonteCarloResult r;
  r.laws = j.at("laws").get<std::vector<std::string>>();
  for (const auto& x : j.at("records")) {
    MonteCarloRecord rec;
    rec.index = x.at("index").get<std::uint64_t>();
    rec.law = x.at("law").get<std::string>();
    rec.in_funnel = x.at("in_funnel").get<bool>();
    rec.exit_time = opt_of(x.at("exit_time"));
    rec.integral_u1_sq = magnitude_of(x.at("integral_u1_sq"));
    rec.peak_abs_u1 = magnitude_of(x.at("peak_abs_u1"));
    rec.max_abs_e1_after_Ts = opt_of(x.at("max_abs_e1_after_Ts"));
    rec.stopped_non_finite = x.at("stopped_non_finite").get<bool>();
    rec.t_enter_residual = opt_of(x.at("t_enter_residual"));
    const auto& d = x.at("draw");
    rec.draw.index = rec.index;
    rec.draw.plant.J_alpha = d.at("J_alpha").get<double>();
    rec.draw.plant.L_a = d.at("L_a").get<double>();
    rec.draw.plant.m_e = d.at("m_e").get<double>();
    rec.draw.plant.d_amp = d.at("d_amp").get<double>();
    rec.draw.plant.d_freq = d.at("d_freq").get<double>();
    rec.draw.plant.d_phase = d.at("d_phase").get<double>();
    rec.draw.x1_0 = d.at("x1_0").get<double>();
    rec.draw.x2_0 = d.at("x2_0").get<double>();
    r.records.push_back(std::move(rec));
  }
  for (const auto& law : r.laws) {
    const auto& e = j.at("envelopes").at(law);
    Envelope env{e.at("dt").get<double>(), e.at("e1_min").get<std::vector<double>>(),
                 e.at("e1_max").get<std::vector<double>>()};
    r.envelopes.push_back(std::move(env));
  }
  return r;
}

}  // namespace ppfxt::numeric
