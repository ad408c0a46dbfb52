#include "numeric/claims/theorem1_statement.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "numeric/control/scenario.hpp"
#include "numeric/control/shipped_scenarios.hpp"

namespace ppfxt::numeric {

namespace {

/// Characters of context kept on each side of a hit.
constexpr std::size_t kContext = 12;
/// A quoted environment body is cut after this many characters (its sentence, not a page).
constexpr std::size_t kQuoteMax = 240;

std::string normalise(std::string_view line) {
  std::string out;
  for (char c : line) {
    if (c != '{' && c != '}' && c != ' ' && c != '\t' && c != '\r') out += c;
  }
  return out;
}

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_alpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

/// Whether the letters right before `pos` in the normalised line `n` are a relation command
/// ("\le {k_{12}}" -> "\lek_12": the symbol starts at the k although a letter precedes it).
/// \in is left out: "\int_1" would read as "\in t_1".
bool after_relation_command(const std::string& n, std::size_t pos) {
  std::size_t k = pos;
  while (k > 0 && is_alpha(n[k - 1])) --k;
  if (k == 0 || k == pos || n[k - 1] != '\\') return false;
  const std::string_view cmd = std::string_view(n).substr(k, pos - k);
  for (std::string_view c : {"le", "leq", "leqslant", "ge", "geq", "geqslant", "lt", "gt"}) {
    if (cmd == c) return true;
  }
  return false;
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
  if (prose) out += out.empty() ? "the running text" : " and the running text";
  return out.empty() ? "nowhere" : out;
}

std::string lines_of(const std::vector<TextHit>& hits) {
  std::string out;
  for (const auto& h : hits) out += fmt::format("{}{}", out.empty() ? "" : ", ", h.line);
  return out.empty() ? "none" : out;
}

nlohmann::json hits_json(const std::vector<TextHit>& hits) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& h : hits) {
    a.push_back(
        {{"line", h.line}, {"equation", h.equation}, {"before", h.before}, {"after", h.after}});
  }
  return a;
}

bool starts_with_any(std::string_view s, std::initializer_list<std::string_view> prefixes) {
  return std::any_of(prefixes.begin(), prefixes.end(),
                     [&](std::string_view p) { return s.substr(0, p.size()) == p; });
}

/// `s` without the $ signs that open it (the closing $ of the symbol's own math).
std::string_view skip_dollars(std::string_view s) {
  const std::size_t k = s.find_first_not_of('$');
  return k == std::string_view::npos ? std::string_view{} : s.substr(k);
}

/// A hit that defines its symbol: followed by "=", ":=", "\triangleq", "\le", "\ge", "<", ">",
/// "is", "denotes" or "\in" (after normalisation).
bool defines(const TextHit& h) {
  // "${t_1}$ denotes ...": the closing $ of the symbol's math stands between it and the verb.
  return starts_with_any(skip_dollars(h.after), {"=", ":=", "\\triangleq", "\\le", "\\ge", "<", ">",
                                                 "is", "denote", "\\in", "\\buildrel"});
}

/// The length of the "greater than" relation that starts `s` (">", ">=", "\ge", "\geq",
/// "\geqslant"), 0 if none.
std::size_t greater_relation(std::string_view s) {
  for (std::string_view r : {"\\geqslant", "\\geq", "\\ge", ">=", ">"}) {
    if (s.substr(0, r.size()) == r) return r.size();
  }
  return 0;
}

/// The length of the "less than" relation that ends `s` ("<", "\le", "\leq", "\leqslant"), 0 if
/// none.
std::size_t less_relation_at_end(std::string_view s) {
  for (std::string_view r : {"\\leqslant", "\\leq", "\\le", "<"}) {
    if (s.size() >= r.size() && s.substr(s.size() - r.size()) == r) return r.size();
  }
  return 0;
}

/// The bound text "0" standing alone (not 0.8, not 05): the positivity condition.
bool is_zero_bound_ahead(std::string_view bound) {
  return !bound.empty() && bound[0] == '0' &&
         (bound.size() == 1 || (!is_digit(bound[1]) && bound[1] != '.'));
}
bool is_zero_bound_behind(std::string_view bound) {
  const std::size_t n = bound.size();
  return n > 0 && bound[n - 1] == '0' &&
         (n == 1 || (!is_digit(bound[n - 2]) && bound[n - 2] != '.' && bound[n - 2] != '/'));
}

/// The first number of `s` ("0.3" of "0.3\sin(2t)"), if `s` starts with one.
std::optional<double> leading_number(std::string_view s, std::string* text = nullptr) {
  std::size_t k = 0;
  if (k < s.size() && s[k] == '-') ++k;
  const std::size_t digits0 = k;
  while (k < s.size() && (is_digit(s[k]) || s[k] == '.')) ++k;
  if (k == digits0) return std::nullopt;
  const std::string num(s.substr(0, k));
  char* end = nullptr;
  const double v = std::strtod(num.c_str(), &end);
  if (end != num.c_str() + num.size()) return std::nullopt;
  if (text) *text = num;
  return v;
}

/// The running-text hits "token = ..." whose value is a number or a \frac.
struct ValueHit {
  int line = 0;
  std::string text;  ///< the value as the text writes it (normalised)
  bool equal = false;
};
std::vector<ValueHit> value_hits(const std::vector<PaperChunk>& text, const ScenarioValue& v) {
  std::vector<ValueHit> out;
  for (const auto& h : find_symbol(text, v.token)) {
    if (h.equation != 0 || h.after.empty() || h.after[0] != '=') continue;
    const std::string_view rest = std::string_view(h.after).substr(1);
    std::string num;
    if (const auto x = leading_number(rest, &num)) {
      out.push_back({h.line, num, !v.ratio && *x == v.value});
    } else if (rest.substr(0, 5) == "\\frac") {
      bool equal = false;
      if (v.ratio) {
        const std::string want = fmt::format("\\frac{}{}", v.ratio->num, v.ratio->den);
        equal = rest.substr(0, want.size()) == want &&
                (rest.size() == want.size() || !is_digit(rest[want.size()]));
      }
      out.push_back({h.line, std::string(rest.substr(0, rest.find_first_of(",$"))), equal});
    }
  }
  return out;
}

std::string shown_value(const ScenarioValue& v) {
  return v.ratio ? v.ratio->str() : fmt::format("{}", v.value);
}

/// Shared end of the "is it defined" claims.
ClaimResult defined_or_unstated(const std::vector<TextHit>& hits, const std::string& symbol,
                                const std::string& where, const std::string& reading) {
  ClaimResult r;
  r.samples = hits.size();
  r.worst = {{"uses", hits_json(hits)}};
  if (hits.empty()) {
    r.verdict = Verdict::undecided;
    r.evidence = symbol + " was not found in the scanned text: nothing to decide on";
    return r;
  }
  if (std::any_of(hits.begin(), hits.end(), defines)) {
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

std::string quote(std::string_view s) {
  std::string out;
  bool blank = false;
  for (char c : s) {
    const bool ws = c == '\n' || c == ' ' || c == '\t' || c == '\r';
    if (ws) {
      blank = !out.empty();
      continue;
    }
    if (blank) out += ' ';
    blank = false;
    out += c;
  }
  if (out.size() > kQuoteMax) out = out.substr(0, kQuoteMax) + " ...";
  return "'" + out + "'";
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
        // A token that starts with a letter must start a word (a command "\\..." always does),
        // or follow a relation command.
        const char prev = pos ? n[pos - 1] : ' ';
        if (std::isalnum(static_cast<unsigned char>(token.front())) &&
            (prev == '\\' || (is_alpha(prev) && !after_relation_command(n, pos)))) {
          continue;
        }
        const std::size_t after = pos + token.size();
        // A digit right after "t_1" would be another symbol (t_10).
        if (after < n.size() && is_digit(n[after]) && is_digit(token.back())) continue;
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

bool defines_symbol(const TextHit& h) { return defines(h); }

std::string scanned_lines(const std::vector<PaperChunk>& text) {
  std::string out;
  for (const auto& c : text) {
    const int last =
        c.first_line + static_cast<int>(std::count(c.text.begin(), c.text.end(), '\n'));
    out +=
        (out.empty() ? "" : ", ") +
        (last == c.first_line ? fmt::format("{}", last) : fmt::format("{}-{}", c.first_line, last));
  }
  return out.empty() ? "none" : out;
}

std::vector<EnvironmentBody> environment_bodies(const std::vector<PaperChunk>& text,
                                                std::string_view env) {
  const std::string begin = fmt::format("\\begin{{{}}}", env),
                    end = fmt::format("\\end{{{}}}", env);
  std::vector<EnvironmentBody> out;
  for (const auto& c : text) {
    std::size_t from = 0;
    for (std::size_t b = c.text.find(begin, from); b != std::string_view::npos;
         b = c.text.find(begin, from)) {
      const std::size_t body = b + begin.size();
      const std::size_t e = c.text.find(end, body);
      if (e == std::string_view::npos) break;
      const std::string_view inner = c.text.substr(body, e - body);
      const std::size_t first = std::min(inner.find_first_not_of(" \t\r\n"), inner.size());
      const auto text_start = c.text.begin() + static_cast<std::ptrdiff_t>(body + first);
      const int line =
          c.first_line + static_cast<int>(std::count(c.text.begin(), text_start, '\n'));
      out.push_back({line, std::string(inner)});
      from = e + end.size();
    }
  }
  return out;
}

std::optional<int> paper_line_of(const std::vector<PaperChunk>& text, const ScenarioValue& v) {
  for (const auto& h : value_hits(text, v)) {
    if (h.equal) return h.line;
  }
  return std::nullopt;
}

std::string provenance(const std::vector<PaperChunk>& text, const ScenarioValue& v) {
  const auto hits = value_hits(text, v);
  const std::string head = v.name + " = " + shown_value(v);
  for (const auto& h : hits) {
    if (h.equal) return fmt::format("{} (the paper's, line {})", head, h.line);
  }
  if (hits.empty()) return head + " (the scenario's assumption: the paper gives no value)";
  return fmt::format("{} (the scenario's; the paper gives {}, line {})", head, hits.front().text,
                     hits.front().line);
}

ClaimResult check_assumptions_stated(const std::vector<PaperChunk>& text) {
  ClaimResult r;
  const auto envs = find_symbol(text, "\\beginassumption");
  const auto decl = find_symbol(text, "\\newtheoremassumption");
  const auto cited = find_symbol(text, "\\emphAssumptions1-2");
  const auto bodies = environment_bodies(text, "assumption");
  r.samples = envs.size();
  nlohmann::json quoted = nlohmann::json::array();
  for (const auto& b : bodies) quoted.push_back({{"line", b.line}, {"text", quote(b.text)}});
  r.worst = {{"environments", hits_json(envs)},
             {"newtheorem", hits_json(decl)},
             {"cited", hits_json(cited)},
             {"bodies", quoted}};
  if (cited.empty()) {
    r.verdict = Verdict::undecided;
    r.evidence = fmt::format(
        "Theorem 1's citation 'Assumptions 1-2' was not found in the scanned text ({} assumption "
        "environment(s), lines {}): nothing to decide on",
        envs.size(), lines_of(envs));
    return r;
  }
  // \newtheorem{assumption}{Assumption} with no shared or reset counter numbers the
  // environments 1, 2, ... in order; another declaration leaves the numbering open.
  const bool sequential = decl.size() == 1 && decl.front().after.rfind("Assumption", 0) == 0 &&
                          decl.front().after.find('[') == std::string::npos;
  if (envs.size() >= 2 && bodies.size() >= 2 && sequential) {
    r.verdict = Verdict::holds;
    r.evidence = fmt::format(
        "\\newtheorem{{assumption}}{{Assumption}} (line {}) numbers the {} assumption "
        "environments in order: Assumption 1 (line {}): {}; Assumption 2 (line {}): {}; Theorem "
        "1 cites 'Assumptions 1-2' (line {})",
        decl.front().line, envs.size(), bodies[0].line, quote(bodies[0].text), bodies[1].line,
        quote(bodies[1].text), cited.front().line);
    return r;
  }
  if (envs.size() >= 2) {
    r.verdict = Verdict::undecided;
    r.evidence = fmt::format(
        "{} assumption environments (lines {}), but their numbering is not found: \\newtheorem"
        "{{assumption}} occurs {} time(s) (lines {}), expected once as {{Assumption}}",
        envs.size(), lines_of(envs), decl.size(), lines_of(decl));
    return r;
  }
  r.verdict = Verdict::unstated;
  r.evidence = fmt::format(
      "{} assumption environment(s) (lines {}) for the 2 that Theorem 1 cites (line {})",
      envs.size(), lines_of(envs), cited.front().line);
  r.findings.push_back(
      {"Theorem 1", "Theorem 1 cites Assumptions 1-2, which the text does not state", r.evidence});
  return r;
}

ClaimResult check_dbar1_defined(const std::vector<PaperChunk>& text, double d_amp) {
  const auto bodies = environment_bodies(text, "assumption");
  const std::string assumption2 =
      bodies.size() >= 2
          ? fmt::format("Assumption 2 asserts (line {}: {})", bodies[1].line, quote(bodies[1].text))
          : std::string("Assumption 2 asserts (not found in the scanned text)");
  return defined_or_unstated(
      find_symbol(text, "\\bard_1"), "dbar_1 (\\bar d_1)", "(38)-(39)",
      fmt::format("dbar_1 = sup_t |d1(t)|, the bound whose existence {}; the runs and "
                  "theorem1.settling_bound take dbar_1 = the scenarios' {}",
                  assumption2, provenance(text, {"d_1", "amplitude of d1", d_amp, std::nullopt})));
}

ClaimResult check_t1_defined(const std::vector<PaperChunk>& text) {
  const auto fxt = find_symbol(text, "FxTdifferentiator");
  return defined_or_unstated(
      find_symbol(text, "t_1"), "t_1", "(39)",
      fmt::format("the time after which the differentiator (33)-(34){} has converged (x_{{1,f}} "
                  "= alpha1): ppfxt checks (39) with x_{{1,f}} - alpha1 = 0, the only "
                  "differentiator term of dV/dt (claim theorem1.vdot.eps_f); before t_1 (39) is "
                  "not claimed",
                  fxt.empty() ? std::string()
                              : fmt::format(" (an 'FxT differentiator' in the text, line {})",
                                            fxt.front().line)));
}

ClaimResult check_omega_hat_d(const std::vector<PaperChunk>& text) {
  ClaimResult r;
  const auto hits = find_symbol(text, "\\hat\\Omega");
  const auto is_derivative = [](const TextHit& h) {
    return h.before.size() >= 4 && h.before.compare(h.before.size() - 4, 4, "\\dot") == 0;
  };
  // bare: Omega_hat without _d; law: d/dt Omega_hat (the left side of an adaptive law).
  std::vector<TextHit> bare_law, bare_other, d_law, d_other;
  for (const auto& h : hits) {
    const bool with_d = h.after.rfind("_d", 0) == 0;
    (with_d ? (is_derivative(h) ? d_law : d_other) : (is_derivative(h) ? bare_law : bare_other))
        .push_back(h);
  }
  std::vector<TextHit> with_d = d_law;
  with_d.insert(with_d.end(), d_other.begin(), d_other.end());
  r.samples = hits.size();
  r.worst = {{"Omega_hat_d", hits_json(with_d)},
             {"d_dt_Omega_hat", hits_json(bare_law)},
             {"Omega_hat_other", hits_json(bare_other)},
             {"d_dt_Omega_hat_d", hits_json(d_law)}};
  r.evidence = fmt::format(
      "d/dt Omega_hat (no _d): {} use(s), in {} (lines {}); Omega_hat without _d otherwise: {} "
      "use(s); Omega_hat_d: {} uses, in {} (lines {}), {} of them as d/dt Omega_hat_d",
      bare_law.size(), places(bare_law), lines_of(bare_law), bare_other.size(), with_d.size(),
      places(with_d), lines_of(with_d), d_law.size());
  if (hits.empty()) {
    r.verdict = Verdict::undecided;
    r.evidence = "Omega_hat was not found in the scanned text: nothing to decide on";
    return r;
  }
  if (bare_law.empty() && bare_other.empty() && !d_law.empty()) {
    r.verdict = Verdict::holds;
    r.evidence += ": the law is written for Omega_hat_d";
    return r;
  }
  // The misprint reading needs: the bare symbol only as the derivative of a law, and no law of
  // Omega_hat_d, which the other equations use.
  if (!bare_law.empty() && bare_other.empty() && d_law.empty() && !d_other.empty()) {
    r.verdict = Verdict::misprint;
    r.findings.push_back(
        {places(bare_law),
         fmt::format("the left side of {} is d/dt Omega_hat, and Omega_hat without _d occurs "
                     "nowhere else in the scanned text, while {} use Omega_hat_d, for which the "
                     "text has no law (no d/dt Omega_hat_d); ppfxt reads Omega_hat = "
                     "Omega_hat_d, so that {} is the law of the estimate that {} use",
                     places(bare_law), places(d_other), places(bare_law), places(d_other)),
         r.evidence});
    return r;
  }
  r.verdict = Verdict::undecided;
  r.evidence += ": neither the one-symbol reading nor a law of Omega_hat_d fits these uses";
  return r;
}

ClaimResult check_smoothing_constants(const std::vector<PaperChunk>& text,
                                      const lemmas::ControlGains<double>& scenario) {
  ClaimResult r;
  nlohmann::json table = nlohmann::json::array();
  std::string missing, parts, absent, assumed;
  const ScenarioValue symbols[] = {{"\\delta_1", "delta1", scenario.delta1, std::nullopt},
                                   {"\\varepsilon_1", "epsilon1", scenario.epsilon1, std::nullopt},
                                   {"\\delta_2", "delta2", scenario.delta2, std::nullopt},
                                   {"\\varepsilon_2", "epsilon2", scenario.epsilon2, std::nullopt}};
  for (const auto& value : symbols) {
    const std::string sym = value.token;
    const auto hits = find_symbol(text, sym);
    std::vector<TextHit> uses, constraint, values;
    for (const auto& h : hits) {
      if (greater_relation(h.after) > 0 || starts_with_any(h.after, {"\\in"}) ||
          less_relation_at_end(h.before) > 0) {
        constraint.push_back(h);
      } else if (h.equation == 0 && starts_with_any(h.after, {"="})) {
        values.push_back(h);
      } else {
        uses.push_back(h);
      }
    }
    r.samples += hits.size();
    table.push_back({{"symbol", sym},
                     {"uses", hits_json(uses)},
                     {"constraints", hits_json(constraint)},
                     {"values", hits_json(values)}});
    parts += fmt::format("{}{}: used in {}, constraint {}, value {}", parts.empty() ? "" : "; ",
                         sym, places(uses), constraint.empty() ? "none" : lines_of(constraint),
                         values.empty() ? "none" : "line " + lines_of(values));
    if (hits.empty()) absent += (absent.empty() ? "" : ", ") + sym;
    if (constraint.empty() && !uses.empty()) missing += (missing.empty() ? "" : ", ") + sym;
    assumed += (assumed.empty() ? "" : ", ") + provenance(text, value);
  }
  r.worst = {{"symbols", table}};
  r.evidence = parts;
  if (!absent.empty()) {
    r.verdict = Verdict::undecided;
    r.evidence += fmt::format("; {} not found in the scanned text: nothing to decide on", absent);
    return r;
  }
  if (missing.empty()) {
    r.verdict = Verdict::holds;
    return r;
  }
  r.verdict = Verdict::unstated;
  r.findings.push_back(
      {"(36)-(37)",
       "the smoothing constants " + missing +
           " of (36)-(37) are used without any stated constraint; ppfxt reads delta_i > 0, "
           "epsilon_i > 0, the hypothesis of Lemma 7 (18), which ppfxt's derivation of (39) "
           "(lemmas/theorem1_bound.hpp) applies to the alpha1 and Omega_hat_d smoothing terms; "
           "the scenarios take " +
           assumed,
       r.evidence});
  return r;
}

namespace {

/// A condition the text puts on a gain: "k_11 > 0", "k_11 \ge (1+p)/2", "0 < k_11".
struct GainBound {
  TextHit hit;
  std::string text;  ///< the relation and its bound, as found (normalised)
  bool zero = false;
  bool sufficient = false;  ///< the bound (1+p)/2 (resp. (1+q)/2) itself
};

/// Every "greater than" condition on one of `tokens`; `needed` are the forms of the bound that
/// makes the coefficient positive ("(1+p)/2", "\frac1+p2", ...).
std::vector<GainBound> gain_bounds(const std::vector<PaperChunk>& text,
                                   std::initializer_list<std::string_view> tokens,
                                   std::initializer_list<std::string_view> needed) {
  std::vector<GainBound> out;
  for (std::string_view token : tokens) {
    for (const auto& h : find_symbol(text, token)) {
      if (const std::size_t n = greater_relation(h.after)) {
        const std::string_view bound = std::string_view(h.after).substr(n);
        const bool suff = std::any_of(needed.begin(), needed.end(), [&](std::string_view f) {
          return bound.substr(0, f.size()) == f;
        });
        out.push_back({h, std::string(token) + h.after.substr(0, h.after.find_first_of(",$")),
                       is_zero_bound_ahead(bound), suff});
      } else if (const std::size_t m = less_relation_at_end(h.before)) {
        const std::string_view bound = std::string_view(h.before).substr(0, h.before.size() - m);
        const bool suff = std::any_of(needed.begin(), needed.end(), [&](std::string_view f) {
          return bound.size() >= f.size() && bound.substr(bound.size() - f.size()) == f;
        });
        const std::size_t from = h.before.find_last_of(",$");
        out.push_back(
            {h, h.before.substr(from == std::string::npos ? 0 : from + 1) + std::string(token),
             is_zero_bound_behind(bound), suff});
      }
    }
  }
  return out;
}

std::string bounds_text(const std::vector<GainBound>& b) {
  std::string out;
  for (const auto& g : b) {
    out += fmt::format("{}'{}' (line {})", out.empty() ? "" : ", ", g.text, g.hit.line);
  }
  return out.empty() ? "none" : out;
}

nlohmann::json bounds_json(const std::vector<GainBound>& b) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& g : b) {
    a.push_back({{"line", g.hit.line},
                 {"text", g.text},
                 {"zero", g.zero},
                 {"is_the_needed_bound", g.sufficient}});
  }
  return a;
}

/// What the text says of one gain: nothing, only > 0, the needed bound, or another bound.
enum class GainStatus { none, positivity, needed, other };
GainStatus status_of(const std::vector<GainBound>& b) {
  if (b.empty()) return GainStatus::none;
  if (std::any_of(b.begin(), b.end(), [](const GainBound& g) { return g.sufficient; })) {
    return GainStatus::needed;
  }
  if (std::all_of(b.begin(), b.end(), [](const GainBound& g) { return g.zero; })) {
    return GainStatus::positivity;
  }
  return GainStatus::other;
}

}  // namespace

ClaimResult check_gain_condition(const std::vector<PaperChunk>& text, double k11, lemmas::Ratio p,
                                 double k12, lemmas::Ratio q) {
  ClaimResult r;
  // The coefficients as printed in (39), normalised: \frac{{{k_{11}}}}{{1 + p}} - \frac{1}{2}.
  const auto in39_11 = find_symbol(text, "\\frack_111+p-\\frac12");
  const auto in39_12 = find_symbol(text, "\\frack_121+q-\\frac12");
  auto in39 = in39_11;
  in39.insert(in39.end(), in39_12.begin(), in39_12.end());
  const auto b11 =
      gain_bounds(text, {"k_11", "k_i1"}, {"(1+p)/2", "(p+1)/2", "\\frac1+p2", "\\fracp+12"});
  const auto b12 =
      gain_bounds(text, {"k_12", "k_i2"}, {"(1+q)/2", "(q+1)/2", "\\frac1+q2", "\\fracq+12"});
  const GainStatus s11 = status_of(b11), s12 = status_of(b12);
  r.samples = b11.size() + b12.size();
  const double pv = p.value<double>(), qv = q.value<double>();
  const double m11 = k11 / (1 + pv) - 0.5, m12 = k12 / (1 + qv) - 0.5;
  r.worst = {{"k11_k12_uses_in_39", hits_json(in39)},
             {"k11_conditions", bounds_json(b11)},
             {"k12_conditions", bounds_json(b12)},
             {"scenario", {{"k11", k11}, {"p", p.str()}, {"k12", k12}, {"q", q.str()}}},
             {"k11_over_1p_minus_half", m11},
             {"k12_over_1q_minus_half", m12}};
  const std::string values = fmt::format(
      "{}, {}, {}, {}", provenance(text, {"k_11", "k11", k11, std::nullopt}),
      provenance(text, {"p", "p", pv, p}), provenance(text, {"k_12", "k12", k12, std::nullopt}),
      provenance(text, {"q", "q", qv, q}));
  const bool satisfied = m11 > 0 && m12 > 0;
  r.evidence = fmt::format(
      "(39) carries (k11/(1+p) - 1/2) zeta1^(1+p) and (k12/(1+q) - 1/2) zeta1^(1+q) (lines {}); "
      "conditions the text puts on k11: {}; on k12: {}; the coefficients are positive iff k11 > "
      "(1+p)/2 = {:.6g} and k12 > (1+q)/2 = {:.6g}; with the sim1 values {}: {:.6g} and {:.6g}",
      lines_of(in39), bounds_text(b11), bounds_text(b12), (1 + pv) / 2, (1 + qv) / 2, values, m11,
      m12);
  if (in39_11.empty() || in39_12.empty()) {
    r.verdict = Verdict::undecided;
    r.evidence += fmt::format("; the coefficient{} of (39) not found in the scanned text",
                              in39_11.empty() && in39_12.empty() ? "s were"
                              : in39_11.empty()                  ? " of zeta1^(1+p) was"
                                                                 : " of zeta1^(1+q) was");
    return r;
  }
  if (s11 == GainStatus::none || s12 == GainStatus::none) {
    r.verdict = Verdict::undecided;
    r.evidence += "; no condition at all was found on k11 or k12: nothing to decide on";
    return r;
  }
  if (s11 == GainStatus::needed && s12 == GainStatus::needed) {
    r.verdict = Verdict::holds;
    return r;
  }
  if (s11 == GainStatus::other || s12 == GainStatus::other) {
    r.verdict = Verdict::undecided;
    r.evidence += "; a stated bound is not one ppfxt can compare with (1+p)/2, (1+q)/2";
    return r;
  }
  std::string only_positive;
  if (s11 == GainStatus::positivity) only_positive += "k11 (" + bounds_text(b11) + ")";
  if (s12 == GainStatus::positivity) {
    only_positive +=
        (only_positive.empty() ? "" : ", ") + std::string("k12 (") + bounds_text(b12) + ")";
  }
  r.verdict = Verdict::unstated;
  r.findings.push_back(
      {"(39)-(40)",
       fmt::format(
           "(40) with mu1, mu2 > 0 needs the zeta1 coefficients k11/(1+p) - 1/2, k12/(1+q) - 1/2 "
           "of (39) positive, i.e. k11 > (1+p)/2 and k12 > (1+q)/2, and the text constrains {} "
           "only by '> 0'; ppfxt checks (40) from the corrected (39), whose zeta1 coefficients "
           "carry no -1/2 (claims theorem1.bound39.p_bracket, q_bracket, bound40.from_39); the "
           "sim1 values {} give {:.6g} and {:.6g}, so they {} the condition",
           only_positive, values, m11, m12, satisfied ? "satisfy" : "violate"),
       r.evidence});
  return r;
}

void register_theorem1_statement_claims(Registry& reg) {
  const std::string test = "tests/numeric/claims/theorem1_statement_test.cpp:Theorem1Statement.";
  // The first run of the proposed law of sim1 and its plant: the values the readings print.
  struct Sim1 {
    ProposedLawParams law;
    double d_amp = 0;
  };
  const auto sim1 = [] {
    const std::filesystem::path dir = shipped_scenario_dir();
    const Scenario sc = load_scenario(dir / "sim1.toml");
    if (sc.runs.empty()) throw std::runtime_error("sim1.toml has no run");
    return Sim1{sc.runs.front().proposed, sc.plant.d_amp};
  };
  reg.add({"theorem1.assumptions_stated", "Theorem 1",
           "\"Considering the elevation channel of (1) with Assumptions 1-2, ...\": the "
           "Assumptions 1-2 are stated in the paper",
           test + "MissingAssumptionsAreCaught",
           [](const RunContext&) { return check_assumptions_stated(theorem1_excerpt()); }});
  reg.add({"theorem1.dbar1_defined", "Theorem 1, (38)-(39)",
           "dbar_1 in V of (38) and in (39) is defined", test + "DefinitionsAreFound",
           [sim1](const RunContext&) {
             return check_dbar1_defined(theorem1_excerpt(), sim1().d_amp);
           }});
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
           test + "SmoothingConstraintsAreFound", [sim1](const RunContext&) {
             return check_smoothing_constants(theorem1_excerpt(), sim1().law);
           }});
  reg.add({"theorem1.gain_condition", "Theorem 1, (39)-(40)",
           "the conditions stated on k11, k12 make the coefficients k11/(1+p) - 1/2 and "
           "k12/(1+q) - 1/2 of (39) positive, as (40) with mu1, mu2 > 0 needs",
           test + "GainConditionIsChecked", [sim1](const RunContext&) {
             const auto law = sim1().law;
             return check_gain_condition(theorem1_excerpt(), law.k11, law.p, law.k12, law.q);
           }});
}

}  // namespace ppfxt::numeric
