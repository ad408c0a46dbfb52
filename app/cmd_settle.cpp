// ppfxt settle (docs/design.md section 8): every settling bound of Section II.B for one parameter
// set, as a table or (--json) one JSON object with the keys T1, T2, lemma2, lemma3 ({"a",
// "bound"}), lemma4, lemma4_tight, residual_V, T_exact, T_exact_error, tightest; a bound whose
// precondition does not hold is null (null means only that). Every value is computed at 50 digits
// and printed with 17 significant digits; one outside the double range is printed as a string, with
// its decimal exponent ("1.2345678901234567e+310") or, beyond the 50-digit exponent range, as
// "exp(L)" with its natural logarithm L (app/settle_bounds.hpp). --V0 accepts inf or infinity
// (the default). --require LIST turns a failed precondition into exit code 2. A parameter set
// inside the paper's domain that the 50-digit evaluation cannot carry to 17 digits exits 2 with
// the reason.
#include <cctype>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/settle_bounds.hpp"

namespace ppfxt::app {

namespace {

struct SettleOptions {
  std::string p, q, mu1, mu2, mu3, tau, V0, require;
  bool json = false;
};

/// The lemmas --require accepts.
const std::set<std::string>& requirable() {
  static const std::set<std::string> names{"lemma2", "lemma3", "lemma4"};
  return names;
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

nlohmann::json optional_json(const std::optional<mp50>& log_value) {
  return log_value ? log_value_json(*log_value) : nlohmann::json(nullptr);
}

/// --V0: a positive number, or inf / infinity (the worst case, the default).
std::optional<Number> parse_V0(const std::string& text) {
  static const std::set<std::string> infinity{"inf", "infinity", "+inf", "+infinity"};
  std::string lower;
  for (const char c : text) {
    if (c != ' ' && c != '\t')
      lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (text.empty() || infinity.count(lower)) return std::nullopt;
  return parse_number("V0", text);
}

int run_settle(const SettleOptions& o) {
  SettleInput in;
  in.p = parse_number("p", o.p);
  in.q = parse_number("q", o.q);
  in.mu1 = parse_number("mu1", o.mu1);
  in.mu2 = parse_number("mu2", o.mu2);
  in.mu3 = parse_number("mu3", o.mu3);
  in.tau = parse_number("tau", o.tau);
  in.V0 = parse_V0(o.V0);
  std::vector<std::string> required = split_list(o.require);
  for (const auto& r : required) {
    if (!requirable().count(r)) {
      throw UsageError(
          fmt::format("--require: unknown lemma '{}' (choose from lemma2, lemma3, "
                      "lemma4)",
                      r));
    }
  }
  try {
    validate_settle_input(in);
  } catch (const std::invalid_argument& e) {
    // lemmas::validate names the parameter first ("p must satisfy ..."): make it the flag.
    throw UsageError(std::string("--") + e.what());
  }
  // Preconditions named in --require are decided before any computation.
  for (const auto& r : required) {
    const Precondition pre = r == "lemma2"   ? lemma2_precondition(in.p, in.q)
                             : r == "lemma3" ? lemma3_precondition(in.p, in.q, nullptr)
                                             : lemma4_precondition(in.p, in.q);
    if (!pre.holds) throw UsageError("--require " + r + ": " + pre.failure);
  }
  SettleBounds b;
  try {
    b = compute_settle_bounds(in, SettlePrecision::kPrinted);
  } catch (const std::domain_error& e) {
    throw UsageError(
        fmt::format("ppfxt settle cannot compute this parameter set to 17 digits: {}", e.what()));
  }
  const PreciseBounds& x = b.precise;

  if (o.json) {
    nlohmann::json j{{"T1", log_value_json(x.T1)},
                     {"T2", log_value_json(x.T2)},
                     {"lemma2", optional_json(x.lemma2)},
                     {"lemma3", b.lemma3 ? nlohmann::json{{"a", b.lemma3->a},
                                                          {"bound", log_value_json(*x.lemma3)}}
                                         : nlohmann::json(nullptr)},
                     {"lemma4", optional_json(x.lemma4)},
                     {"lemma4_tight", log_value_json(x.lemma4_tight)},
                     {"residual_V", log_value_json(x.residual_V)},
                     {"T_exact", linear_value_json(x.T_exact)},
                     {"T_exact_error", linear_value_json(x.T_exact_error)},
                     {"tightest", b.tightest},
                     {"below_T_exact", b.invalid},
                     {"V0", in.V0 ? nlohmann::json(in.V0->value) : nlohmann::json("infinity")},
                     {"parameters",
                      {{"p", in.p.value},
                       {"q", in.q.value},
                       {"mu1", in.mu1.value},
                       {"mu2", in.mu2.value},
                       {"mu3", in.mu3.value},
                       {"tau", in.tau.value}}}};
    print_json(j);
    return kDone;
  }

  fmt::print(
      "ppfxt settle: p = {}, q = {}, mu1 = {}, mu2 = {}, mu3 = {}, tau = {}, from V0 = {}\n\n",
      in.p.text, in.q.text, in.mu1.text, in.mu2.text, in.mu3.text, in.tau.text,
      in.V0 ? in.V0->text : std::string("infinity"));
  const auto row = [](const std::string& name, const std::string& eq, const std::string& value,
                      const std::string& note) {
    fmt::print("  {:<14} {:<9} {:<24} {}\n", name, eq, value, note);
  };
  const auto num = [](const mp50& log_value) { return log_value_text(log_value); };
  row("bound", "eq.", "value", "note");
  row("T1", "(5)", num(x.T1), "Lemma 1");
  row("T2", "(8)", num(x.T2), "Remark 1, classical");
  row("lemma2", "(10)", x.lemma2 ? num(*x.lemma2) : "null",
      b.lemma2_pre.holds ? "p + q = 2" : b.lemma2_pre.failure);
  row("lemma3", "(11)-(13)", x.lemma3 ? num(*x.lemma3) : "null",
      b.lemma3 ? fmt::format("a = {}", b.lemma3->a) : b.lemma3_pre.failure);
  row("lemma4", "(14)-(15)", x.lemma4 ? num(*x.lemma4) : "null",
      b.lemma4_pre.holds ? "as printed" : b.lemma4_pre.failure);
  row("lemma4_tight", "(14)", num(x.lemma4_tight), "each split integrated to its residual level");
  row("residual_V", "(4)", num(x.residual_V), "min{R6, R7}");
  row("T_exact", "(3)", linear_value_text(x.T_exact), "comparison system, quadrature");
  row("T_exact_error", "", linear_value_text(x.T_exact_error), "error estimate of T_exact");
  fmt::print("\n  tightest valid bound: {}\n", b.tightest);
  if (!b.invalid.empty()) {
    std::string list;
    for (const auto& n : b.invalid) list += (list.empty() ? "" : ", ") + n;
    fmt::print("  below T_exact (not valid bounds here): {}\n", list);
  }
  return kDone;
}

}  // namespace

Command add_settle_command(CLI::App& root) {
  auto options = std::make_shared<SettleOptions>();
  CLI::App* app = root.add_subcommand(
      "settle", "Settling-time bounds of Lemmas 1-4 and Remark 1 against the exact settling time");
  app->add_option("--p", options->p, "exponent p, 0 < p < 1 (3); fraction, decimal or sqrt/pi/e")
      ->required();
  app->add_option("--q", options->q, "exponent q > 1 (3)")->required();
  app->add_option("--mu1", options->mu1, "gain mu1 > 0 (3)")->required();
  app->add_option("--mu2", options->mu2, "gain mu2 > 0 (3)")->required();
  app->add_option("--mu3", options->mu3, "perturbation 0 < mu3 < inf (3)")->required();
  app->add_option("--tau", options->tau, "split scalar 0 < tau < 1 (4)")->required();
  app->add_option("--V0", options->V0,
                  "initial value V0 > 0, or inf (the default: infinity, the worst case)");
  app->add_option("--require", options->require,
                  "comma list of lemma2, lemma3, lemma4: exit 2 if its precondition fails");
  app->add_flag("--json", options->json, "one JSON object on stdout");
  return {app, [options] { return run_settle(*options); }};
}

}  // namespace ppfxt::app
