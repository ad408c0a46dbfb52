#include "numeric/control/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>
#include <toml++/toml.h>

#include "lemmas/funnel_order.hpp"
#include "lemmas/parameter_list.hpp"
#include "numeric/control/montecarlo_range.hpp"

namespace ppfxt::numeric {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Most steps a run may take (horizon / step): a scalar RK4 step of the proposed law takes about
/// 1.3 us (the 15000 steps of a 1.5 s Sim II run in 0.02 s), so 10^10 steps are about 4 hours
/// of one core per run; the step index and t_i = i h stay exact far beyond (2^53).
constexpr double kMaxSteps = 1e10;

/// Longest exact ratio text ("3/5"): two 63-bit integers take 39 characters; the bound comes
/// before std::regex, which recurses per character and overflows the stack near 10^5.
constexpr std::size_t kMaxRatioText = 100;

/// An admissible interval for a number, with the reason (equation) it comes from.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  const char* why = "";
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    const bool lo_ok = lo_open ? v > lo : v >= lo;
    const bool hi_ok = hi_open ? v < hi : v <= hi;
    return lo_ok && hi_ok;
  }
  std::string str() const {
    if (hi == kInf) return fmt::format("{} {}", lo_open ? ">" : ">=", lo);
    if (lo == -kInf) return fmt::format("{} {}", hi_open ? "<" : "<=", hi);
    return fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  }
};
const Range kAny{-kInf, kInf, false, false, "finite"};
Range positive(const char* why) { return Range{0, kInf, true, false, why}; }
Range nonneg(const char* why) { return Range{0, kInf, false, false, why}; }

/// The longest name of a file a scenario names (a run's <name>.csv, a figure's <name>.png): with
/// the staging temporaries' prefix and suffix (".NAME.png.ppfxt-PID-N.dat") well inside NAME_MAX
/// (255 bytes on Linux file systems).
constexpr std::size_t kMaxOutputName = 100;

/// The names simulate writes itself (numeric/control/section4.hpp): a figure may not take them.
constexpr const char* kFixedFigureNames[] = {"lyapunov_40"};

/// `text` for a message: printable ASCII as is, every other byte as \xNN, at most 60 bytes.
std::string shown(const std::string& text) {
  constexpr std::size_t kShown = 60;
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? std::string(1, static_cast<char>(c))
                                   : fmt::format("\\x{:02x}", c);
  }
  if (text.size() > kShown) out += fmt::format("... ({} bytes)", text.size());
  return out;
}

/// Why `name` cannot be the stem of a file in --out ("" when it can): one path component of
/// letters, digits, '_', '-', '.', not first a '.', not empty, at most kMaxOutputName bytes.
std::string output_name_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > kMaxOutputName) {
    return fmt::format("is {} bytes long (at most {})", name.size(), kMaxOutputName);
  }
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) {
      return fmt::format(
          "holds '{}': a file name in --out uses only letters, digits, '_', '-', '.'",
          shown(std::string(1, c)));
    }
  }
  if (name[0] == '.') return "starts with '.' (a hidden file, or a path outside --out)";
  return "";
}

/// Reads the keys of one TOML table, remembering which were used; finish() rejects the rest.
class Section {
 public:
  /// `lines`, if set, receives the line of every key read ("section.key" -> line).
  Section(const toml::table* t, std::string name, const std::string& src, bool required,
          long line_of_table, std::map<std::string, long>* lines = nullptr)
      : t_(t),
        name_(std::move(name)),
        src_(src),
        required_(required),
        line_(line_of_table),
        lines_(lines) {}

  [[noreturn]] void fail(long line, const std::string& key, const std::string& what) const {
    throw std::invalid_argument(fmt::format("{}:{}: {}{}{}: {}", src_, line, name_,
                                            key.empty() || name_.empty() ? "" : ".", key, what));
  }

  const toml::node* get(const char* key) {
    const toml::node* n = get_optional(key);
    if (n == nullptr && required_) fail(line_, key, "is missing");
    return n;
  }
  const toml::node* get_optional(const char* key) {
    used_.insert(key);
    const toml::node* n = t_ == nullptr ? nullptr : t_->get(key);
    if (n != nullptr && lines_ != nullptr) (*lines_)[name_ + "." + key] = line_of(n);
    return n;
  }
  static long line_of(const toml::node* n) { return static_cast<long>(n->source().begin.line); }

  void num(const char* key, double& dst, const Range& r) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    double v;
    if (auto i = n->value_exact<int64_t>()) {
      v = static_cast<double>(*i);
    } else if (auto d = n->value_exact<double>()) {
      v = *d;
    } else {
      fail(line_of(n), key, "must be a number");
    }
    if (!r.contains(v)) fail(line_of(n), key, fmt::format("{} must be {} ({})", v, r.str(), r.why));
    dst = v;
  }
  void count(const char* key, unsigned& dst, long lo, long hi) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    auto i = n->value_exact<int64_t>();
    if (!i) fail(line_of(n), key, "must be an integer");
    if (*i < lo || *i > hi)
      fail(line_of(n), key, fmt::format("= {} must be in [{}, {}]", *i, lo, hi));
    dst = static_cast<unsigned>(*i);
  }
  void boolean(const char* key, bool& dst) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    auto b = n->value_exact<bool>();
    if (!b) fail(line_of(n), key, "must be true or false");
    dst = *b;
  }
  void text(const char* key, std::string& dst) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    auto s = n->value_exact<std::string>();
    if (!s) fail(line_of(n), key, "must be a string");
    dst = *s;
  }
  template <class E>
  void choice(const char* key, E& dst, std::initializer_list<std::pair<const char*, E>> options) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    auto s = n->value_exact<std::string>();
    std::string allowed;
    for (const auto& [k, v] : options) {
      if (s && *s == k) {
        dst = v;
        return;
      }
      allowed += std::string(allowed.empty() ? "" : ", ") + "\"" + k + "\"";
    }
    fail(line_of(n), key, "must be one of " + allowed);
  }
  /// An exact positive ratio "a/b" or an integer; `odd` demands odd a and b.
  void ratio(const char* key, lemmas::Ratio& dst, bool odd, const Range& r) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    lemmas::Ratio v;
    if (auto i = n->value_exact<int64_t>()) {
      if (*i <= 0) fail(line_of(n), key, "must be > 0");
      v = lemmas::Ratio::make(*i, 1);
    } else if (auto s = n->value_exact<std::string>()) {
      if (s->size() > kMaxRatioText) {  // std::regex recurses per character: bound the text
        fail(line_of(n), key,
             fmt::format("'{}...' has {} characters, above the {} an exact ratio may have",
                         s->substr(0, 20), s->size(), kMaxRatioText));
      }
      static const std::regex re(R"(^\s*(\d+)\s*/\s*(\d+)\s*$|^\s*(\d+)\s*$)");
      std::smatch m;
      if (!std::regex_match(*s, m, re)) {
        fail(line_of(n), key, "'" + *s + "' is not an exact ratio like \"3/5\"");
      }
      std::int64_t a = 0, b = 1;
      try {
        a = std::stoll(m[1].matched ? m[1].str() : m[3].str());
        if (m[2].matched) b = std::stoll(m[2].str());
      } catch (const std::out_of_range&) {
        fail(line_of(n), key, "'" + *s + "': numerator and denominator must be below 2^63");
      }
      if (a <= 0 || b <= 0) fail(line_of(n), key, "needs a numerator and denominator > 0");
      v = lemmas::Ratio::make(a, b);
    } else {
      fail(line_of(n), key, "must be an exact ratio string like \"3/5\" (decimals are not exact)");
    }
    if (odd && !v.is_odd_ratio()) {
      fail(line_of(n), key, "= " + v.str() + " must be a ratio of odd integers (" + r.why + ")");
    }
    if (!r.contains(v.value<double>())) {
      fail(line_of(n), key, fmt::format("{} must be {} ({})", v.str(), r.str(), r.why));
    }
    dst = v;
  }
  /// Rejects every key that was not read.
  void finish() const {
    if (t_ == nullptr) return;
    for (const auto& [k, v] : *t_) {
      if (!used_.count(std::string(k.str()))) {
        fail(static_cast<long>(k.source().begin.line), std::string(k.str()), "unknown key");
      }
    }
  }
  long line() const { return line_; }

 private:
  const toml::table* t_;
  std::string name_;
  const std::string& src_;
  bool required_;
  long line_;
  std::map<std::string, long>* lines_;
  std::set<std::string> used_;
};

/// `pf_line` is the line of the pf key, 0 when absent (pf may be left out with law.model).
void read_funnel(Section& s, FunnelSpec& f, long& pf_line) {
  if (const toml::node* n = s.get_optional("pf")) {
    pf_line = Section::line_of(n);
    s.choice("pf", f.pf,
             {{"exp", lemmas::PfVariant::exp},
              {"sech", lemmas::PfVariant::sech},
              {"csch", lemmas::PfVariant::csch},
              {"coth", lemmas::PfVariant::coth}});
  }
  // The keys of lemmas::kPfParameters (e0 has none: e1(0) = x1(0) - x1d(0)), all > 0.
  constexpr auto fields = lemmas::pf_members<lemmas::PfParams<double>>();
  for (std::size_t i = 0; i < lemmas::kPfParameters.size(); ++i) {
    const lemmas::Parameter& q = lemmas::kPfParameters[i];
    if (q.toml_key.empty()) continue;
    s.num(q.toml_key.data(), f.params.*fields[i], positive(lemmas::requirement(q).c_str()));
  }
}

struct LawKeys {
  ProposedLawParams law;
  /// The exact odd ratios of the odd_ratio keys (m, n); the other fields are unused.
  lemmas::UbfParams<lemmas::Ratio> exact{{1, 1}, {1, 1}, {1, 1}, {1, 1}};
  std::string model;    ///< law.model resolved against the scenario's folder; empty: ubf
  long model_line = 0;  ///< its line
};

/// law.model (a path relative to `dir`) or law.ubf: exactly one in a table that has either.
void read_law(Section& s, LawKeys& k, const std::filesystem::path& dir) {
  auto& l = k.law;
  if (const toml::node* mn = s.get_optional("model")) {
    const auto path = mn->value_exact<std::string>();
    if (!path || path->empty()) {
      s.fail(Section::line_of(mn), "model", "must be the path of a model file (a string)");
    }
    if (const toml::node* un = s.get_optional("ubf")) {
      s.fail(Section::line_of(un), "ubf",
             fmt::format("conflicts with model (line {}): the model file gives the barrier",
                         Section::line_of(mn)));
    }
    k.model = (dir / *path).lexically_normal().string();
    k.model_line = Section::line_of(mn);
  } else if (s.get_optional("ubf") != nullptr || k.model.empty()) {
    s.choice("ubf", l.ubf,
             {{"ubf29", lemmas::UbfVariant::ubf29},
              {"ubf30", lemmas::UbfVariant::ubf30},
              {"ppc", lemmas::UbfVariant::ppc}});
    k.model.clear();
  }
  // The keys of lemmas::kUbfParameters: numbers > 0, or exact odd ratios.
  constexpr auto numbers = lemmas::ubf_members<lemmas::UbfParams<double>>();
  constexpr auto ratios = lemmas::ubf_members<lemmas::UbfParams<lemmas::Ratio>>();
  for (std::size_t i = 0; i < lemmas::kUbfParameters.size(); ++i) {
    const lemmas::Parameter& q = lemmas::kUbfParameters[i];
    const std::string why = lemmas::requirement(q);
    if (q.rule == lemmas::Rule::odd_ratio) {
      s.ratio(q.toml_key.data(), k.exact.*ratios[i], true, positive(why.c_str()));
    } else {
      s.num(q.toml_key.data(), l.ubf_params.*numbers[i], positive(why.c_str()));
    }
  }
  s.ratio("p", l.p, true, Range{0.5, 1, true, true, "1/2 < p = p2/p1 < 1, odd per (35)"});
  s.ratio("q", l.q, true, Range{1, kInf, true, false, "q = q2/q1 > 1, odd per (35)"});
  s.num("k11", l.k11, positive("k11 > 0 per (35)"));
  s.num("k12", l.k12, positive("k12 > 0 per (35)"));
  s.num("k21", l.k21, positive("k21 > 0 per (35)"));
  s.num("k22", l.k22, positive("k22 > 0 per (35)"));
  s.num("delta1", l.delta1, positive("delta1 > 0 per (36)"));
  s.num("epsilon1", l.epsilon1, positive("epsilon1 > 0 per (36)"));
  s.num("delta2", l.delta2, positive("delta2 > 0 per (36)"));
  s.num("epsilon2", l.epsilon2, positive("epsilon2 > 0 per (36)"));
  s.num("lambda1", l.lambda1, positive("lambda1 > 0 per (37)"));
  s.num("lambda2", l.lambda2, positive("lambda2 > 0 per (37)"));
  s.num("lambda3", l.lambda3, positive("lambda3 > 0 per (37)"));
  s.num("omega_hat_0", l.omega_hat_0, kAny);
  s.num("k1f", l.k1f, positive("k1f > 0 per (33)"));
  s.num("k2f", l.k2f, positive("k2f > 0 per (33)"));
  s.num("mu_f", l.mu_f, positive("mu_f > 0 per (34)"));
  s.num("zeta1_0", l.zeta1_0, kAny);
  s.num("zeta2_0", l.zeta2_0, kAny);
  s.choice("z2_reading", l.z2, {{"z1", Z2Reading::z1}, {"w1", Z2Reading::w1}});
}

void read_cfb(Section& s, CfbParams& c) {
  s.num("k1", c.k1, positive("CFB virtual gain k1 > 0"));
  s.num("k2", c.k2, positive("CFB control gain k2 > 0"));
  s.num("omega_c", c.omega_c, positive("command-filter bandwidth > 0"));
  s.num("zeta_c", c.zeta_c, positive("command-filter damping > 0"));
}

const toml::table* subtable(const char* key, Section& parent) {
  const toml::node* n = parent.get_optional(key);
  if (n == nullptr) return nullptr;
  const toml::table* tt = n->as_table();
  if (tt == nullptr) parent.fail(Section::line_of(n), key, "must be a table");
  return tt;
}

long line_of_table(const toml::table* t) {
  return t ? static_cast<long>(t->source().begin.line) : 1;
}

/// One drawn quantity of [montecarlo]: key = { dist = "uniform" | "log_uniform" | "normal",
/// lo, hi [, mean, sd] }; lo and hi must each satisfy the parameter's own constraint `allowed`.
void read_range(Section& mc, const std::string& source, const char* key, const Range& allowed,
                std::optional<ParamRange>& dst) {
  const toml::table* t = subtable(key, mc);
  if (t == nullptr) return;
  Section s(t, std::string("montecarlo.") + key, source, true, line_of_table(t));
  ParamRange r;
  s.choice("dist", r.dist,
           {{"uniform", Distribution::uniform},
            {"log_uniform", Distribution::log_uniform},
            {"normal", Distribution::normal}});
  s.num("lo", r.lo, allowed);
  s.num("hi", r.hi, allowed);
  if (!(r.lo < r.hi))
    s.fail(line_of_table(t), "hi", fmt::format("{} must be > lo = {}", r.hi, r.lo));
  if (r.dist == Distribution::log_uniform && !(r.lo > 0)) {
    s.fail(line_of_table(t), "lo", "must be > 0 for a log_uniform draw");
  }
  if (r.dist == Distribution::normal) {
    s.num("mean", r.mean, kAny);
    s.num("sd", r.sd, positive("standard deviation > 0"));
    if (const std::string why = normal_range_problem(r); !why.empty()) {
      s.fail(Section::line_of(t->get("mean")), "mean", why);
    }
  }
  s.finish();
  dst = r;
}

/// The optional [montecarlo] section (numeric/control/montecarlo_spec.hpp).
std::optional<MonteCarloSpec> read_montecarlo(Section& top, const std::string& source,
                                              const std::set<std::string>& run_names, double step) {
  const toml::table* t = subtable("montecarlo", top);
  if (t == nullptr) return std::nullopt;
  Section s(t, "montecarlo", source, false, line_of_table(t));
  MonteCarloSpec m;
  if (const toml::node* n = s.get_optional("runs")) {
    const toml::array* ra = n->as_array();
    if (!ra || ra->empty())
      s.fail(Section::line_of(n), "runs", "must be a non-empty list of [[run]] names");
    for (const auto& r : *ra) {
      auto name = r.value_exact<std::string>();
      if (!name || !run_names.count(*name)) {
        std::string what = "'";  // appended: GCC 12's -Wrestrict misfires on "literal" + string
        what += name ? *name : std::string("?");
        what += "' is not the name of a [[run]]";
        s.fail(Section::line_of(&r), "runs", what);
      }
      m.runs.push_back(*name);
    }
  }
  read_range(s, source, "J_alpha", positive("J_alpha > 0 in (1)"), m.J_alpha);
  read_range(s, source, "L_a", positive("L_a > 0 in (1)"), m.L_a);
  read_range(s, source, "m_body", positive("mass > 0"), m.m_body);
  read_range(s, source, "m_counterweight", nonneg("mass >= 0"), m.m_counterweight);
  read_range(s, source, "d_amp", nonneg("amplitude of d1 >= 0 (Section IV)"), m.d_amp);
  read_range(s, source, "d_freq", nonneg("frequency of d1 >= 0 (Section IV)"), m.d_freq);
  read_range(s, source, "d_phase", kAny, m.d_phase);
  read_range(s, source, "x1", Range{-1.6, 1.6, false, false, "|x1(0)| <= pi/2 (elevation)"}, m.x1);
  read_range(s, source, "x2", kAny, m.x2);
  // Optional numbers (the section is not `required`, so a missing key keeps its default).
  s.num("noise_x1", m.noise_x1, nonneg("noise sd >= 0"));
  s.num("noise_x2", m.noise_x2, nonneg("noise sd >= 0"));
  s.num("noise_period", m.noise_period, positive("noise hold interval > 0"));
  if (m.noise_period > 0 && m.noise_period < step) {
    s.fail(Section::line_of(t->get("noise_period")), "noise_period",
           fmt::format("{} s must be >= simulation.step = {} s (the draws are held, and tabulated, "
                       "per interval: one shorter than the step is not a sampled measurement)",
                       m.noise_period, step));
  }
  s.finish();
  return m;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(
        fmt::format("{}:{}: {}", source, e.source().begin.line, std::string(e.description())));
  }
  Scenario sc;
  sc.source = source;
  Section top(&root, "", source, true, 1);
  auto table = [&](const char* key) {
    const toml::node* n = top.get(key);
    const toml::table* t = n ? n->as_table() : nullptr;
    if (n && !t) top.fail(Section::line_of(n), key, "must be a table");
    return t;
  };
  // Every top-level table is read the same way: its keys, then a check that none is unknown.
  auto read_section = [&](const char* key, auto&& read) {
    const toml::table* t = table(key);
    Section s(t, key, source, true, line_of_table(t), &sc.key_lines);
    read(s);
    s.finish();
  };
  read_section("scenario", [&](Section& s) {
    s.text("name", sc.name);
    s.text("description", sc.description);
  });
  read_section("plant", [&](Section& s) {
    auto& p = sc.plant;
    s.num("J_alpha", p.J_alpha, positive("J_alpha > 0 in (1)"));
    s.num("L_a", p.L_a, positive("L_a > 0 in (1)"));
    s.num("L_w", sc.masses.L_w, nonneg("arm length >= 0"));
    s.num("m_body", sc.masses.m_body, positive("mass > 0"));
    s.num("m_counterweight", sc.masses.m_counterweight, nonneg("mass >= 0"));
    s.num("g", p.g, positive("g > 0 in (1)"));
    s.num("d_amp", p.d_amp, nonneg("amplitude of d1 >= 0 (Section IV)"));
    s.num("d_freq", p.d_freq, nonneg("frequency of d1 >= 0 (Section IV)"));
    s.boolean("saturate", p.saturate);
    s.num("K_f", p.K_f, positive("thrust constant > 0"));
    s.num("V_max", p.V_max, positive("voltage limit > 0"));
  });
  sc.plant.m_e = derive_effective_mass(sc.masses, sc.plant.L_a);
  read_section("initial", [&](Section& s) {
    s.num("x1", sc.x1_0, Range{-1.6, 1.6, false, false, "|x1(0)| <= pi/2 (elevation)"});
    s.num("x2", sc.x2_0, kAny);
  });
  read_section("reference", [&](Section& s) {
    s.num("amplitude", sc.reference.amplitude, kAny);
    s.num("omega", sc.reference.omega, kAny);
    s.num("phase", sc.reference.phase, kAny);
  });
  read_section("simulation", [&](Section& s) {
    auto& o = sc.sim;
    s.choice("integrator", o.integrator,
             {{"rk4", Integrator::rk4}, {"dopri5", Integrator::dopri5}});
    s.num("step", o.step, Range{0, 0.1, true, false, "0 < step <= 0.1 s"});
    s.num("horizon", o.horizon, Range{0, 1e4, true, false, "0 < horizon <= 1e4 s"});
    s.count("output_every", o.output_every, 1, 1000000);
    s.num("abs_tol", o.abs_tol, positive("tolerance > 0"));
    s.num("rel_tol", o.rel_tol, positive("tolerance > 0"));
    s.count("max_halvings", o.max_halvings, 0, 40);
    const long step_line = sc.key_lines.at("simulation.step");
    if (o.step > o.horizon) {
      s.fail(step_line, "step",
             fmt::format("{} must be <= simulation.horizon = {} ({}:{}; a run takes one step "
                         "at least)",
                         o.step, o.horizon, source, sc.key_lines.at("simulation.horizon")));
    }
    if (o.horizon / o.step > kMaxSteps) {
      s.fail(
          step_line, "step",
          fmt::format("{} s gives horizon / step = {:.3g} steps, above the {:.0e} a run may take "
                      "(simulation.horizon = {} s, {}:{})",
                      o.step, o.horizon / o.step, kMaxSteps, o.horizon, source,
                      sc.key_lines.at("simulation.horizon")));
    }
  });
  const std::filesystem::path dir = std::filesystem::path(source).parent_path();
  LawKeys base_law;
  read_section("law", [&](Section& s) { read_law(s, base_law, dir); });
  FunnelSpec base_funnel;
  long base_pf_line = 0;
  read_section("funnel", [&](Section& s) {
    read_funnel(s, base_funnel, base_pf_line);
    if (!base_law.model.empty() && base_pf_line != 0) {
      s.fail(base_pf_line, "pf",
             fmt::format("conflicts with law.model (line {}): the model file gives the funnel",
                         base_law.model_line));
    }
  });
  CfbParams base_cfb;
  read_section("cfb", [&](Section& s) { read_cfb(s, base_cfb); });
  const double e0 = sc.x1_0 - sc.reference.value(0.0);
  std::set<std::string> run_names;
  {
    const toml::node* n = top.get("run");
    const toml::array* arr = n ? n->as_array() : nullptr;
    if (!arr || arr->empty())
      top.fail(n ? Section::line_of(n) : 1, "run", "needs at least one [[run]]");
    for (const auto& item : *arr) {
      const toml::table* rt = item.as_table();
      if (!rt) top.fail(Section::line_of(&item), "run", "must be an array of tables [[run]]");
      Section s(rt, "run", source, true, line_of_table(rt));
      RunSpec run;
      s.text("name", run.name);
      // The name of the run's files in --out (<name>.csv, worst_<name>.csv, envelope_<name>.png).
      if (const std::string why = output_name_problem(run.name); !why.empty()) {
        s.fail(Section::line_of(rt->get("name")), "name", "'" + shown(run.name) + "' " + why);
      }
      if (!run_names.insert(run.name).second) {
        s.fail(Section::line_of(rt->get("name")), "name",
               "'" + run.name + "' is the name of another [[run]]: names must be unique");
      }
      sc.key_lines["run." + run.name] = line_of_table(rt);
      s.text("label", run.label);
      s.choice("controller", run.kind,
               {{"proposed", LawKind::proposed},
                {"proposed_no_pf", LawKind::proposed_no_pf},
                {"cfb", LawKind::cfb}});
      run.funnel = base_funnel;
      LawKeys law = base_law;
      run.cfb = base_cfb;
      const toml::table* ft = subtable("funnel", s);
      long run_pf_line = 0;
      if (const toml::table* lt = subtable("law", s)) {
        Section f(lt, "run." + run.name + ".law", source, false, line_of_table(lt), &sc.key_lines);
        read_law(f, law, dir);
        f.finish();
      }
      if (ft) {
        Section f(ft, "run." + run.name + ".funnel", source, false, line_of_table(ft),
                  &sc.key_lines);
        read_funnel(f, run.funnel, run_pf_line);
        if (!law.model.empty() && run_pf_line != 0) {
          f.fail(run_pf_line, "pf",
                 fmt::format("conflicts with law.model (line {}): the model file gives the funnel",
                             law.model_line));
        }
        f.finish();
      }
      if (law.model.empty() && run_pf_line == 0 && base_pf_line == 0) {
        s.fail(line_of_table(rt), "funnel.pf",
               "is missing: the run uses a built-in ubf, and [funnel] has no pf (law.model)");
      }
      run.model_file = law.model;
      run.model_line = law.model_line;
      if (const toml::table* ct = subtable("cfb", s)) {
        Section f(ct, "run." + run.name + ".cfb", source, false, line_of_table(ct), &sc.key_lines);
        read_cfb(f, run.cfb);
        f.finish();
      }
      s.finish();
      run.funnel.params.e0 = e0;
      const auto& fp = run.funnel.params;
      // A model's funnel is checked by its axioms when its kernel is bound (app/model_scenario).
      if (const auto o = lemmas::funnel_order(run.funnel.pf, fp);
          run.model_file.empty() && o.outcome != lemmas::FunnelOrder::Outcome::ordered) {
        // The line of the run's [run.funnel] if it has one, else of [funnel].
        s.fail(line_of_table(ft ? ft : table("funnel")), "funnel",
               lemmas::funnel_crossing_message(run.funnel.pf, fp, o));
      }
      run.proposed = law.law;
      run.proposed.funnel = run.kind == LawKind::proposed;
      run.proposed.pf = run.funnel.pf;
      run.proposed.pf_params = fp;
      run.proposed.ubf_params.m = law.exact.m.value<double>();
      run.proposed.ubf_params.n = law.exact.n.value<double>();
      run.m = law.exact.m, run.n = law.exact.n;
      run.proposed.reference = sc.reference;
      run.proposed.model = sc.plant;
      run.cfb.reference = sc.reference;
      run.cfb.model = sc.plant;
      // The controller's model is the nominal plant: no actuator limit inside the law.
      run.proposed.model.saturate = false;
      run.cfb.model.saturate = false;
      sc.runs.push_back(std::move(run));
    }
  }
  {
    const toml::node* n = top.get_optional("figure");
    const toml::array* arr = n ? n->as_array() : nullptr;
    if (n && !arr) top.fail(Section::line_of(n), "figure", "must be an array of tables [[figure]]");
    std::set<std::string> figure_names;
    if (arr) {
      for (const auto& item : *arr) {
        const toml::table* ft = item.as_table();
        if (!ft) top.fail(Section::line_of(&item), "figure", "must be [[figure]] tables");
        Section s(ft, "figure", source, true, line_of_table(ft));
        FigureSpec fig;
        s.text("name", fig.name);
        // The figure is the file <name>.png in --out: one plain name, not a fixed output's.
        const long name_line = Section::line_of(ft->get("name"));
        if (const std::string why = output_name_problem(fig.name); !why.empty()) {
          s.fail(name_line, "name", "'" + shown(fig.name) + "' " + why);
        }
        for (const char* fixed : kFixedFigureNames) {
          if (fig.name == fixed) {
            s.fail(name_line, "name",
                   fmt::format("'{}' is the name of a figure simulate draws itself", fixed));
          }
        }
        if (!figure_names.insert(fig.name).second) {
          s.fail(name_line, "name",
                 "'" + fig.name + "' is the name of another [[figure]]: names must be unique");
        }
        s.text("kind", fig.kind);
        if (fig.kind != "u1" && fig.kind != "e1_funnel" && fig.kind != "adaptive") {
          s.fail(Section::line_of(ft->get("kind")), "kind",
                 "must be one of \"u1\", \"e1_funnel\", \"adaptive\"");
        }
        s.text("title", fig.title);
        if (s.get_optional("t_max")) {
          s.num("t_max", fig.t_max, positive("t_max > 0 s"));
        }
        const toml::node* rn = s.get("runs");
        const toml::array* ra = rn->as_array();
        if (!ra || ra->empty()) s.fail(Section::line_of(rn), "runs", "must be a non-empty array");
        for (const auto& r : *ra) {
          auto name = r.value_exact<std::string>();
          if (!name || !run_names.count(*name)) {
            s.fail(Section::line_of(&r), "runs",
                   "'" + (name ? *name : std::string("?")) + "' is not the name of a [[run]]");
          }
          fig.runs.push_back(*name);
        }
        s.finish();
        sc.figures.push_back(std::move(fig));
      }
    }
  }
  sc.montecarlo = read_montecarlo(top, source, run_names, sc.sim.step);
  if (sc.montecarlo && sc.montecarlo->x1) {
    const std::string why = x1_range_funnel_problem(*sc.montecarlo->x1, sc.reference.value(0.0),
                                                    sc.runs, sc.montecarlo->runs);
    if (!why.empty()) {
      const toml::table* mt = subtable("montecarlo", top);
      Section(mt, "montecarlo", source, false, line_of_table(mt))
          .fail(line_of_table(mt->get("x1")->as_table()), "x1", why);
    }
  }
  top.finish();
  return sc;
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read scenario file " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), path.string());
}

namespace {

/// One input of the law at t = 0 that check_law_start sets to a value of order one (`probe`: 1
/// for a positive parameter, 0 for a signed one) to see whether it alone makes the start fail.
struct StartInput {
  const char* section;
  const char* key;
  double probe;
  std::function<double&(RunSpec&, double& x2)> field;
  /// The same field elsewhere in RunSpec, kept equal (the funnel in the run and in its law).
  std::function<double&(RunSpec&)> twin;
};

std::vector<StartInput> start_inputs() {
  std::vector<StartInput> in;
  const auto law = [&](const char* key, double probe, auto member) {
    in.push_back({"law", key, probe,
                  [member](RunSpec& r, double&) -> double& { return r.proposed.*member; },
                  nullptr});
  };
  in.push_back({"initial", "x2", 0, [](RunSpec&, double& x2) -> double& { return x2; }, nullptr});
  for (const auto& [key, field] :
       {std::pair{"amplitude", &Reference::amplitude}, std::pair{"omega", &Reference::omega},
        std::pair{"phase", &Reference::phase}}) {
    const auto member = field;  // clang 14 cannot capture a structured binding
    in.push_back({"reference", key, 0,
                  [member](RunSpec& r, double&) -> double& { return r.proposed.reference.*member; },
                  nullptr});
  }
  constexpr auto pf_fields = lemmas::pf_members<lemmas::PfParams<double>>();
  for (std::size_t i = 0; i < lemmas::kPfParameters.size(); ++i) {
    const lemmas::Parameter& q = lemmas::kPfParameters[i];
    if (q.toml_key.empty()) continue;
    const auto member = pf_fields[i];
    in.push_back({"funnel", q.toml_key.data(), 1,
                  [member](RunSpec& r, double&) -> double& { return r.funnel.params.*member; },
                  [member](RunSpec& r) -> double& { return r.proposed.pf_params.*member; }});
  }
  constexpr auto ubf_fields = lemmas::ubf_members<lemmas::UbfParams<double>>();
  for (std::size_t i = 0; i < lemmas::kUbfParameters.size(); ++i) {
    const lemmas::Parameter& q = lemmas::kUbfParameters[i];
    if (q.rule == lemmas::Rule::odd_ratio) continue;  // m, n: exact ratios, not probed
    const auto member = ubf_fields[i];
    in.push_back(
        {"law", q.toml_key.data(), 1,
         [member](RunSpec& r, double&) -> double& { return r.proposed.ubf_params.*member; },
         nullptr});
  }
  law("k11", 1, &ProposedLawParams::k11);
  law("k12", 1, &ProposedLawParams::k12);
  law("k21", 1, &ProposedLawParams::k21);
  law("k22", 1, &ProposedLawParams::k22);
  law("delta1", 1, &ProposedLawParams::delta1);
  law("epsilon1", 1, &ProposedLawParams::epsilon1);
  law("delta2", 1, &ProposedLawParams::delta2);
  law("epsilon2", 1, &ProposedLawParams::epsilon2);
  law("lambda1", 1, &ProposedLawParams::lambda1);
  law("lambda2", 1, &ProposedLawParams::lambda2);
  law("lambda3", 1, &ProposedLawParams::lambda3);
  law("omega_hat_0", 0, &ProposedLawParams::omega_hat_0);
  law("k1f", 1, &ProposedLawParams::k1f);
  law("k2f", 1, &ProposedLawParams::k2f);
  law("mu_f", 1, &ProposedLawParams::mu_f);
  law("zeta1_0", 0, &ProposedLawParams::zeta1_0);
  law("zeta2_0", 0, &ProposedLawParams::zeta2_0);
  for (const auto& [key, field] :
       {std::pair{"J_alpha", &PlantParams::J_alpha}, std::pair{"L_a", &PlantParams::L_a},
        std::pair{"g", &PlantParams::g}}) {
    const auto member = field;  // as above: clang 14 cannot capture a structured binding
    in.push_back({"plant", key, 1,
                  [member](RunSpec& r, double&) -> double& { return r.proposed.model.*member; },
                  nullptr});
  }
  return in;
}

}  // namespace

std::optional<std::string> law_start_failure(const RunSpec& run, double x1_0, double x2_0) {
  try {
    (void)initial_closed_loop_state(make_law(run), x1_0, x2_0);
    return std::nullopt;
  } catch (const std::domain_error& e) {
    return std::string(e.what());
  }
}

void check_law_start(const Scenario& sc) {
  for (const auto& run : sc.runs) {
    if (run.kind == LawKind::cfb) continue;  // its start is never refused (cfb_controller.hpp)
    std::optional<std::string> why;
    try {
      why = law_start_failure(run, sc.x1_0, sc.x2_0);
    } catch (const std::invalid_argument&) {
      continue;  // a law that cannot be made: make_law's own message names the parameter
    }
    if (!why) continue;
    // The inputs that, each alone set to a value of order one, let the law start.
    struct Culprit {
      std::string name;
      long line;
      double value, probe;
      const char* key;
    };
    std::vector<Culprit> culprits;
    for (const StartInput& in : start_inputs()) {
      RunSpec probe = run;
      double x2 = sc.x2_0;
      double& field = in.field(probe, x2);
      const double value = field;
      if (value == in.probe) continue;
      field = in.probe;
      if (in.twin) in.twin(probe) = in.probe;
      // e1(0) = x1(0) - x1d(0) of the funnel follows the reference.
      probe.funnel.params.e0 = probe.proposed.pf_params.e0 =
          sc.x1_0 - probe.proposed.reference.value(0.0);
      std::optional<std::string> still;
      try {
        still = law_start_failure(probe, sc.x1_0, x2);
      } catch (const std::invalid_argument&) {
        continue;  // the probe value is not a law of the paper
      }
      if (still) continue;
      std::string name = "run." + run.name + "." + in.section + "." + in.key;
      auto at = sc.key_lines.find(name);
      if (at == sc.key_lines.end())
        at = sc.key_lines.find(name = std::string(in.section) + "." + in.key);
      culprits.push_back(
          {name, at == sc.key_lines.end() ? 0 : at->second, value, in.probe, in.key});
    }
    // The most extreme value first (its decimal exponent farthest from 0): with omega = 1e300,
    // amplitude = 0 lets the law start too, but omega is what the user mistyped.
    const auto extremeness = [](double v) {
      return v == 0 ? 0.0 : std::fabs(std::log10(std::fabs(v)));
    };
    std::stable_sort(culprits.begin(), culprits.end(), [&](const Culprit& a, const Culprit& b) {
      return extremeness(a.value) > extremeness(b.value);
    });
    std::string text;
    long first_line = 0;
    for (const Culprit& c : culprits) {
      if (text.empty()) {
        first_line = c.line;
        text = fmt::format(
            "{}: = {} makes the law (32)-(37) of run '{}' fail at t = 0 ({}); with "
            "{} = {} it starts",
            c.name, c.value, run.name, *why, c.key, c.probe);
      } else {
        text += fmt::format("; so it does with {} = {} (line {}, now {})", c.name, c.probe, c.line,
                            c.value);
      }
    }
    if (culprits.empty()) {
      const auto at = sc.key_lines.find("run." + run.name);
      first_line = at == sc.key_lines.end() ? 1 : at->second;
      text = fmt::format(
          "run.{}: the law (32)-(37) fails at t = 0 ({}) at x1(0) = {}, x2(0) = {}, and no single "
          "input of [initial], [reference], [funnel], [law] or [plant] set to 0 or 1 lets it "
          "start: scale the inputs down together",
          run.name, *why, sc.x1_0, sc.x2_0);
    }
    throw std::invalid_argument(fmt::format("{}:{}: {}", sc.source, first_line, text));
  }
}

Law make_law(const RunSpec& run) {
  if (!run.model_file.empty() && !(run.funnel.model && run.proposed.model_law)) {
    throw std::invalid_argument("run " + run.name + ": law.model " + run.model_file +
                                " needs its kernel compiled (ppfxt simulate, ppfxt montecarlo)");
  }
  if (run.kind == LawKind::cfb) return Law{std::in_place_type<CfbController>, run.cfb};
  return Law{std::in_place_type<ProposedController>, run.proposed};
}

}  // namespace ppfxt::numeric
