// ppfxt settle (docs/design.md section 8): every settling bound of Section II.B for one parameter
// set, as a table or (--json) one JSON object with the keys T1, T2, lemma2, lemma3 ({"a",
// "bound"}), lemma4, lemma4_tight, residual_V, T_exact, T_exact_error, tightest; a bound whose
// precondition does not hold is null (null means only that). Every value is computed at 50 digits
// and printed with 17 significant digits; one outside the double range is printed as a string, with
// its decimal exponent ("1.2345678901234567e+310") or, beyond the 50-digit exponent range, as
// "exp(L)" with its natural logarithm L (studies/settle.hpp, which does the work). --V0 accepts inf
// or infinity (the default). --require LIST turns a failed precondition into exit code 2. A
// parameter set inside the paper's domain that the 50-digit evaluation cannot carry to 17 digits
// exits 2 with the reason.
#include <cctype>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "studies/settle.hpp"

namespace ppfxt::app {

namespace {

struct SettleOptions {
  std::string p, q, mu1, mu2, mu3, tau, V0, require;
  bool json = false;
};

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

/// --require: the comma list of lemma names.
std::vector<studies::SettleLemma> parse_require(const std::string& list) {
  std::vector<studies::SettleLemma> out;
  for (const auto& r : split_list(list)) {
    const std::optional<studies::SettleLemma> l = studies::settle_lemma(r);
    if (!l) {
      throw UsageError(
          fmt::format("--require: unknown lemma '{}' (choose from lemma2, lemma3, "
                      "lemma4)",
                      r));
    }
    out.push_back(*l);
  }
  return out;
}

void print_table(const studies::SettleResult& b) {
  const studies::SettleInput& in = b.input;
  fmt::print(
      "ppfxt settle: p = {}, q = {}, mu1 = {}, mu2 = {}, mu3 = {}, tau = {}, from V0 = {}\n\n",
      in.p.text, in.q.text, in.mu1.text, in.mu2.text, in.mu3.text, in.tau.text,
      in.V0 ? in.V0->text : std::string("infinity"));
  const auto row = [](const std::string& name, const std::string& eq, const std::string& value,
                      const std::string& note) {
    fmt::print("  {:<14} {:<9} {:<24} {}\n", name, eq, value, note);
  };
  const auto num = [](const std::optional<studies::SettleValue>& v) {
    return v ? v->digits : std::string("null");
  };
  row("bound", "eq.", "value", "note");
  row("T1", "(5)", b.T1.digits, "Lemma 1");
  row("T2", "(8)", b.T2.digits, "Remark 1, classical");
  row("lemma2", "(10)", num(b.lemma2), b.lemma2_pre.holds ? "p + q = 2" : b.lemma2_pre.failure);
  row("lemma3", "(11)-(13)", b.lemma3 ? b.lemma3->bound.digits : "null",
      b.lemma3 ? fmt::format("a = {}", b.lemma3->a) : b.lemma3_pre.failure);
  row("lemma4", "(14)-(15)", num(b.lemma4),
      b.lemma4_pre.holds ? "as printed" : b.lemma4_pre.failure);
  row("lemma4_tight", "(14)", b.lemma4_tight.digits, "each split integrated to its residual level");
  row("residual_V", "(4)", b.residual_V.digits, "min{R6, R7}");
  row("T_exact", "(3)", b.T_exact.digits, "comparison system, quadrature");
  row("T_exact_error", "", b.T_exact_error.digits, "error estimate of T_exact");
  fmt::print("\n  tightest valid bound: {}\n", b.tightest);
  if (!b.below_T_exact.empty()) {
    std::string list;
    for (const auto& n : b.below_T_exact) list += (list.empty() ? "" : ", ") + n;
    fmt::print("  below T_exact (not valid bounds here): {}\n", list);
  }
}

int run_settle(const SettleOptions& o) {
  studies::SettleOptions so;
  so.input.p = parse_number("p", o.p);
  so.input.q = parse_number("q", o.q);
  so.input.mu1 = parse_number("mu1", o.mu1);
  so.input.mu2 = parse_number("mu2", o.mu2);
  so.input.mu3 = parse_number("mu3", o.mu3);
  so.input.tau = parse_number("tau", o.tau);
  so.input.V0 = parse_V0(o.V0);
  so.require = parse_require(o.require);
  studies::SettleResult result;
  try {
    result = studies::settle(so);
  } catch (const studies::InputError& e) {
    // The message names the parameter first ("p must satisfy ..."): make it the flag.
    throw UsageError(std::string("--") + e.what());
  } catch (const std::domain_error& e) {
    throw UsageError(
        fmt::format("ppfxt settle cannot compute this parameter set to 17 digits: {}", e.what()));
  }
  if (o.json) {
    print_json(studies::settle_json(result));
  } else {
    print_table(result);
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
