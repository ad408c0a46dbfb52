#include "numeric/claims/theorem1_statement.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "numeric/control/scenario.hpp"

namespace ppfxt::numeric {

namespace {

/// Characters of context kept on each side of a hit.
constexpr std::size_t kContext = 12;

std::string normalise(std::string_view line) {
  std::string out;
  for (char c : line) {
    if (c != '{' && c != '}' && c != ' ' && c != '\t' && c != '\r') out += c;
  }
  return out;
}

/// "(38), (39)" from the equation numbers of the hits ("text" for running text).
std::string places(const std::vector<TextHit>& hits) {
  std::set<int> eqs;
  bool prose = false;
  for (const auto& h : hits) {
    if (h.equation) {
      eqs.insert(h.equation);
    } else {
      prose = true;
    }
  }
  std::string out;
  for (int e : eqs) out += fmt::format("{}({})", out.empty() ? "" : ", ", e);
  if (prose) out += out.empty() ? "running text" : ", running text";
  return out.empty() ? "nowhere" : out;
}

std::string lines_of(const std::vector<TextHit>& hits) {
  std::string out;
  for (const auto& h : hits) out += fmt::format("{}{}", out.empty() ? "" : ", ", h.line);
  return out;
}

nlohmann::json hits_json(const std::vector<TextHit>& hits) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& h : hits) {
    a.push_back(
        {{"line", h.line}, {"equation", h.equation}, {"before", h.before}, {"after", h.after}});
  }
  return a;
}

bool starts_with_any(const std::string& s, std::initializer_list<std::string_view> prefixes) {
  return std::any_of(prefixes.begin(), prefixes.end(),
                     [&](std::string_view p) { return s.rfind(p, 0) == 0; });
}

/// A hit that defines its symbol: followed by "=", ":=", "\triangleq", "\le", "\ge", "<", ">",
/// "is", "denotes" or "\in" (after normalisation).
bool defines(const TextHit& h) {
  // "${t_1}$ denotes ...": the closing $ of the symbol's math stands between it and the verb.
  const std::string after = h.after.substr(h.after.find_first_not_of('$') == std::string::npos
                                               ? h.after.size()
                                               : h.after.find_first_not_of('$'));
  return starts_with_any(after, {"=", ":=", "\\triangleq", "\\le", "\\ge", "<", ">", "is", "denote",
                                 "\\in", "\\buildrel"});
}

/// Shared end of the "is it defined" claims.
ClaimResult defined_or_unstated(const std::vector<TextHit>& hits, const std::string& symbol,
                                const std::string& where, const std::string& reading) {
  ClaimResult r;
  r.samples = hits.size();
  r.worst = {{"uses", hits_json(hits)}};
  const bool any_def = std::any_of(hits.begin(), hits.end(), defines);
  if (hits.empty()) {
    r.verdict = Verdict::holds;
    r.evidence = symbol + " does not occur in the text";
    return r;
  }
  if (any_def) {
    r.verdict = Verdict::holds;
    r.evidence = fmt::format(
        "{} occurs {} times (lines {}), defined where it is followed by "
        "'=', '<', '>', 'is', ...",
        symbol, hits.size(), lines_of(hits));
    return r;
  }
  r.verdict = Verdict::unstated;
  r.evidence = fmt::format(
      "{} occurs {} times, in {} (lines {}), never followed by '=', '<', '>', '\\le', '\\ge', "
      "'\\in', 'is' or 'denote(s)': the paper never defines it",
      symbol, hits.size(), places(hits), lines_of(hits));
  r.findings.push_back(
      {where, symbol + " is used but never defined; ppfxt reads it as " + reading, r.evidence});
  return r;
}

}  // namespace

const std::vector<PaperChunk>& theorem1_excerpt() {
  static const std::vector<PaperChunk> chunks{
#include "numeric/claims/theorem1_excerpt.inc"
  };
  return chunks;
}

std::vector<TextHit> find_symbol(const std::vector<PaperChunk>& text, std::string_view token) {
  std::vector<TextHit> out;
  for (const auto& c : text) {
    int line = c.first_line, eq = c.equations_before;
    bool inside = false;
    std::size_t start = 0;
    while (start <= c.text.size()) {
      const std::size_t end = std::min(c.text.find('\n', start), c.text.size());
      const std::string_view raw = c.text.substr(start, end - start);
      if (raw.find("\\begin{equation}") != std::string_view::npos) ++eq, inside = true;
      const std::string n = normalise(raw);
      for (std::size_t pos = n.find(token); pos != std::string::npos;
           pos = n.find(token, pos + 1)) {
        // A token that starts with a letter must start a word (a command "\\..." always does).
        const char prev = pos ? n[pos - 1] : ' ';
        if (std::isalnum(static_cast<unsigned char>(token.front())) &&
            (std::isalpha(static_cast<unsigned char>(prev)) || prev == '\\')) {
          continue;
        }
        const std::size_t after = pos + token.size();
        // A digit right after "t_1" would be another symbol (t_10).
        if (after < n.size() && std::isdigit(static_cast<unsigned char>(n[after])) &&
            std::isdigit(static_cast<unsigned char>(token.back()))) {
          continue;
        }
        const std::size_t b0 = pos > kContext ? pos - kContext : 0;
        out.push_back({line, inside ? eq : 0, n.substr(after, kContext), n.substr(b0, pos - b0)});
      }
      if (raw.find("\\end{equation}") != std::string_view::npos) inside = false;
      ++line;
      start = end + 1;
    }
  }
  return out;
}

ClaimResult check_assumptions_stated(const std::vector<PaperChunk>& text) {
  ClaimResult r;
  const auto envs = find_symbol(text, "\\beginassumption");
  const auto decl = find_symbol(text, "\\newtheoremassumption");
  const auto cited = find_symbol(text, "\\emphAssumptions1-2");
  r.samples = envs.size();
  r.worst = {{"environments", hits_json(envs)},
             {"newtheorem", hits_json(decl)},
             {"cited", hits_json(cited)}};
  if (envs.size() >= 2) {
    r.verdict = Verdict::holds;
    r.evidence = fmt::format(
        "\\newtheorem{{assumption}} (line {}) and {} assumption environments (lines {}), "
        "numbered 1, 2 in order: 1 = the references x1d, x3d and their derivatives bounded, "
        "smooth and known; 2 = the disturbances bounded and smooth; Theorem 1 cites "
        "'Assumptions 1-2' (line {})",
        decl.empty() ? 0 : decl.front().line, envs.size(), lines_of(envs),
        cited.empty() ? 0 : cited.front().line);
    return r;
  }
  r.verdict = Verdict::unstated;
  r.evidence = fmt::format("{} assumption environment(s) (lines {}) for the 2 that Theorem 1 cites",
                           envs.size(), lines_of(envs));
  r.findings.push_back(
      {"Theorem 1", "Theorem 1 cites Assumptions 1-2, which the text does not state", r.evidence});
  return r;
}

ClaimResult check_dbar1_defined(const std::vector<PaperChunk>& text) {
  return defined_or_unstated(
      find_symbol(text, "\\bard_1"), "dbar_1 (\\bar d_1)", "(38)-(39)",
      "dbar_1 = sup_t |d1(x, t)|, the bound Assumption 2 says exists: the value the estimate "
      "Omega_hat_d of (37) is to reach (the abstract: the adaptive law 'approximate[s] the upper "
      "bound of the disturbances', and (36) uses Omega_hat_d w2 sqrt(...) ~ Omega_hat_d sgn(w2) "
      "against d1); for Sim I/II d1 = 0.3 sin(2t), so dbar_1 = 0.3 (the d_amp of the scenarios, "
      "as theorem1.settling_bound uses it)");
}

ClaimResult check_t1_defined(const std::vector<PaperChunk>& text) {
  return defined_or_unstated(
      find_symbol(text, "t_1"), "t_1", "(39)",
      "the time after which the FxT differentiator (33)-(34) has converged (x_{1,f} = alpha1 and "
      "x_{2,f} = d alpha1/dt), since that is the only transient the proof drops from dV/dt: "
      "(35) carries eta1 (x_{1,f} - alpha1) and (36) uses dx_{1,f}/dt for d alpha1/dt, and "
      "[2011Uniform] gives that convergence in a fixed time; before t_1 (39) is not claimed");
}

ClaimResult check_omega_hat_d(const std::vector<PaperChunk>& text) {
  ClaimResult r;
  const auto hits = find_symbol(text, "\\hat\\Omega");
  std::vector<TextHit> bare, with_d;
  for (const auto& h : hits) (h.after.rfind("_d", 0) == 0 ? with_d : bare).push_back(h);
  r.samples = hits.size();
  r.worst = {{"Omega_hat_d", hits_json(with_d)}, {"Omega_hat", hits_json(bare)}};
  if (bare.empty()) {
    r.verdict = Verdict::holds;
    r.evidence =
        fmt::format("every estimate is Omega_hat_d ({} uses, {})", with_d.size(), places(with_d));
    return r;
  }
  const bool only_derivative = std::all_of(bare.begin(), bare.end(), [](const TextHit& h) {
    return h.before.size() >= 4 && h.before.compare(h.before.size() - 4, 4, "\\dot") == 0;
  });
  r.evidence = fmt::format(
      "Omega_hat without _d: {} use(s), in {} (lines {}){}; Omega_hat_d: {} uses, in {} (lines "
      "{}). As printed, (37) is the law of a symbol no other equation uses and Omega_hat_d of "
      "(36), (38), (39) has none; read as one symbol, every use has its law (37)",
      bare.size(), places(bare), lines_of(bare),
      only_derivative ? ", only as the derivative on the left of (37)" : "", with_d.size(),
      places(with_d), lines_of(with_d));
  r.verdict = Verdict::misprint;
  r.findings.push_back(
      {"(37)",
       "the left side of (37) is d/dt Omega_hat, while its right side, (36), (38) and (39) use "
       "Omega_hat_d ('the modified adaptive term'); ppfxt reads Omega_hat = Omega_hat_d, the only "
       "reading under which (37) is a closed ODE for the estimate (36) uses (its leakage terms "
       "-lambda2 Omega_hat_d - lambda3 Omega_hat_d^q are those of a sigma-modification of the "
       "estimate itself)",
       r.evidence});
  return r;
}

ClaimResult check_smoothing_constants(const std::vector<PaperChunk>& text) {
  ClaimResult r;
  nlohmann::json table = nlohmann::json::array();
  std::string missing, parts;
  for (const char* sym : {"\\delta_1", "\\varepsilon_1", "\\delta_2", "\\varepsilon_2"}) {
    const auto hits = find_symbol(text, sym);
    std::vector<TextHit> uses, constraint, value;
    for (const auto& h : hits) {
      if (starts_with_any(h.after, {">0", "\\in", "\\ge"})) {
        constraint.push_back(h);
      } else if (h.equation == 0 && starts_with_any(h.after, {"="})) {
        value.push_back(h);
      } else {
        uses.push_back(h);
      }
    }
    r.samples += hits.size();
    table.push_back({{"symbol", sym},
                     {"uses", hits_json(uses)},
                     {"constraints", hits_json(constraint)},
                     {"values", hits_json(value)}});
    parts += fmt::format("{}{}: used in {}, constraint {}, value {}", parts.empty() ? "" : "; ",
                         sym, places(uses), constraint.empty() ? "none" : lines_of(constraint),
                         value.empty() ? "none" : "line " + lines_of(value));
    if (constraint.empty() && !uses.empty())
      missing += (missing.empty() ? "" : ", ") + std::string(sym);
  }
  r.worst = {{"symbols", table}};
  r.evidence = parts;
  if (missing.empty()) {
    r.verdict = Verdict::holds;
    return r;
  }
  r.verdict = Verdict::unstated;
  r.findings.push_back(
      {"(36)-(37)",
       "the smoothing constants " + missing +
           " of (36)-(37) are used without any stated constraint (the text lists the ranges of "
           "p, q, k_ij, lambda_i, c_i, m, n, a, b, but not these); ppfxt reads delta_i > 0, "
           "epsilon_i > 0, the hypothesis of Lemma 7 (18), whose bound |w| - w^2 sqrt(...) < "
           "eps delta/sqrt(eps^2 + delta^2) the proof needs for the alpha1 and Omega_hat_d "
           "terms; Sections IV.A-B give delta_1 = 0.1 only (the scenarios take epsilon_1 = "
           "delta_2 = epsilon_2 = 0.1)",
       r.evidence});
  return r;
}

ClaimResult check_gain_condition(const std::vector<PaperChunk>& text, double k11, double p,
                                 double k12, double q) {
  ClaimResult r;
  // The coefficients as printed in (39), normalised: \frac{{{k_{11}}}}{{1 + p}} - \frac{1}{2}.
  auto in39 = find_symbol(text, "\\frack_111+p-\\frac12");
  for (const auto& h : find_symbol(text, "\\frack_121+q-\\frac12")) in39.push_back(h);
  // A stated lower bound: "k_11 >" or "k_12 >" followed by anything but 0.
  std::vector<TextHit> stated;
  const auto c11 = find_symbol(text, "k_11>");
  const auto c12 = find_symbol(text, "k_12>");
  for (const auto* v : {&c11, &c12}) {
    for (const auto& h : *v) {
      if (h.after.rfind("0", 0) != 0) stated.push_back(h);
    }
  }
  r.samples = c11.size() + c12.size();
  const double m11 = k11 / (1 + p) - 0.5, m12 = k12 / (1 + q) - 0.5;
  r.worst = {{"k11_k12_uses_in_39", hits_json(in39)},
             {"stated_lower_bounds", hits_json(stated)},
             {"scenario", {{"k11", k11}, {"p", p}, {"k12", k12}, {"q", q}}},
             {"k11_over_1p_minus_half", m11},
             {"k12_over_1q_minus_half", m12}};
  r.evidence = fmt::format(
      "(39) carries (k11/(1+p) - 1/2) zeta1^(1+p) and (k12/(1+q) - 1/2) zeta1^(1+q) (lines {}); "
      "the text constrains k11, k12 only by '> 0' ({} other lower bound(s) found); "
      "with the Sim I/II gains k11 = {}, p = {:.6g}, k12 = {}, q = {:.6g}: {:.6g} and {:.6g}",
      lines_of(in39), stated.size(), k11, p, k12, q, m11, m12);
  if (!stated.empty() || in39.empty()) {
    r.verdict = Verdict::holds;
    return r;
  }
  r.verdict = Verdict::unstated;
  r.findings.push_back(
      {"(39)-(40)",
       "(40) with mu1, mu2 > 0 needs the zeta1 coefficients of (39) positive, k11 > (1+p)/2 and "
       "k12 > (1+q)/2, a condition Theorem 1 does not state (only k11, k12 > 0 are required); "
       "ppfxt reads it as part of the theorem (lyapunov_rates refuses gains that violate it); "
       "the paper's gains satisfy it",
       r.evidence});
  return r;
}

void register_theorem1_statement_claims(Registry& reg) {
  const std::string test = "tests/numeric/claims/theorem1_statement_test.cpp:Theorem1Statement.";
  reg.add({"theorem1.assumptions_stated", "Theorem 1",
           "\"Considering the elevation channel of (1) with Assumptions 1-2, ...\": the "
           "Assumptions 1-2 are stated in the paper",
           test + "MissingAssumptionsAreCaught",
           [](const RunContext&) { return check_assumptions_stated(theorem1_excerpt()); }});
  reg.add({"theorem1.dbar1_defined", "Theorem 1, (38)-(39)",
           "dbar_1 in V of (38) and in (39) is defined", test + "DefinitionsAreFound",
           [](const RunContext&) { return check_dbar1_defined(theorem1_excerpt()); }});
  reg.add({"theorem1.t1_defined", "Theorem 1, (39)",
           "t_1 in \"Then when t > t_1, the derivative of V ...\" is defined",
           test + "DefinitionsAreFound",
           [](const RunContext&) { return check_t1_defined(theorem1_excerpt()); }});
  reg.add({"theorem1.omega_hat_d", "Theorem 1, (37)",
           "(37) is the adaptive law of the estimate Omega_hat_d that (36), (38) and (39) use",
           test + "OmegaHatReadingIsChecked",
           [](const RunContext&) { return check_omega_hat_d(theorem1_excerpt()); }});
  reg.add({"theorem1.smoothing_constants", "Theorem 1, (36)-(37)",
           "the constants delta_1, epsilon_1, delta_2, epsilon_2 of (36)-(37) are constrained "
           "as Lemma 7, which the proof applies to them, requires",
           test + "SmoothingConstraintsAreFound",
           [](const RunContext&) { return check_smoothing_constants(theorem1_excerpt()); }});
  reg.add({"theorem1.gain_condition", "Theorem 1, (39)-(40)",
           "the conditions stated on k11, k12 make the coefficients k11/(1+p) - 1/2 and "
           "k12/(1+q) - 1/2 of (39) positive, as (40) with mu1, mu2 > 0 needs",
           test + "GainConditionIsChecked", [](const RunContext&) {
             const char* env = std::getenv("PPFXT_SCENARIO_DIR");
             const std::filesystem::path dir = env ? env : PPFXT_SCENARIO_DIR;
             const Scenario sc = load_scenario(dir / "sim1.toml");
             if (sc.runs.empty()) throw std::runtime_error("sim1.toml has no run");
             const auto& law = sc.runs.front().proposed;
             return check_gain_condition(theorem1_excerpt(), law.k11, law.p.value<double>(),
                                         law.k12, law.q.value<double>());
           }});
}

}  // namespace ppfxt::numeric
