// The model files' expression grammar (symbolic/model_grammar.hpp) and its use by parse_model
// (symbolic/model.hpp): the shipped models read as GiNaC's parser read them (the same
// expressions, so the same kernels); every hostile input is refused with its column
// and the offending character, within a bounded time; the injection payload in each expression
// field of a model file is refused with FILE:LINE; names are checked against the generated
// code's; a constant below the double range is folded into the exp(.) it multiplies, or refused.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "numeric/claims/model_axioms.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/model.hpp"
#include "symbolic/model_grammar.hpp"

namespace ppfxt::symbolic {
namespace {

namespace fs = std::filesystem;
using GiNaC::ex;

static_assert(kModelDerivativeOrder == numeric::kMaxSettleOrder,
              "parse_model bounds the derivatives the axioms take");

/// The time any refusal may take [s]: every limit is checked before the work it bounds, so a
/// refusal is a parse (microseconds to milliseconds); 2 s is far above that on a loaded machine
/// and far below the minutes the unbounded inputs took.
constexpr double kMaxRefusalSeconds = 2.0;

const char* const kModels[] = {"exp_ppc",    "exp_ubf29",  "exp_ubf30",
                               "sech_ubf29", "csch_ubf29", "coth_ubf29"};
const char* const kExpressionKeys[] = {"lower", "upper", "lower_settled", "upper_settled",
                                       "barrier"};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
fs::path model_path(const std::string& name) {
  return fs::path(PPFXT_SOURCE_DIR) / "models" / (name + ".toml");
}

/// The value of `key = "..."` in a model file's text.
std::string value_of(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\n" + key + " = \"");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t from = at + key.size() + 5;
  return text.substr(from, text.find('"', from) - from);
}

/// `text` with the value of `key` replaced by `value` (written as a TOML literal string).
std::string with_value(std::string text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find("\n" + key + " = \"");
  const std::size_t end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - 1, key + " = '" + value + "'");
  return text;
}

/// The line of `key = ` in `text` (1-based).
long line_of(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\n" + key + " = ");
  return 2 +
         static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

GrammarScope scope_txy() {
  GrammarScope s;
  static const GiNaC::realsymbol t("t"), x("x"), y("y");
  s.allowed = {{"t", t}, {"x", x}, {"y", y}};
  s.elsewhere = {"s_l"};
  return s;
}

TEST(ModelGrammar, ShippedModelsReadAsGinacsParserReadThem) {
  for (const char* name : kModels) {
    SCOPED_TRACE(name);
    const std::string text = slurp(model_path(name));
    const Model m = parse_model(text, name);
    GiNaC::symtab table;
    for (std::size_t i = 0; i < m.parameters.size(); ++i) table[m.parameters[i]] = m.param_syms[i];
    table["t"] = m.t;
    table["s_l"] = m.s_l;
    table["s_u"] = m.s_u;
    table["e1"] = m.e1;
    GiNaC::prototype_table funcs = GiNaC::get_default_reader();
    funcs[{"expm1", 1}] = funcs.at({kModelExpm1, 1});
    GiNaC::parser ginac(table, true, funcs);
    const ex* ours[] = {&m.lower, &m.upper, &m.lower_settled, &m.upper_settled, &m.barrier};
    const std::string* canonical[] = {&m.lower_text, &m.upper_text, &m.lower_settled_text,
                                      &m.upper_settled_text, &m.barrier_text};
    for (std::size_t k = 0; k < std::size(kExpressionKeys); ++k) {
      const ex theirs = ginac(value_of(text, kExpressionKeys[k]));
      EXPECT_TRUE(ours[k]->is_equal(theirs))
          << kExpressionKeys[k] << ": " << *ours[k] << " vs " << theirs;
      // The canonical text reads back as the same expression.
      EXPECT_TRUE(ginac(*canonical[k]).is_equal(theirs)) << *canonical[k];
    }
  }
}

TEST(ModelGrammar, CanonicalTextIsRePrintedFromTheTree) {
  const GrammarScope s = scope_txy();
  EXPECT_EQ(parse_expression("  x*(t -y)/ 007+-x^-2 ", s).text, "x * (t - y) / 7 + -x^-2");
  EXPECT_EQ(parse_expression("exp(expm1(sqrt(t)))", s).text, "exp(expm1(sqrt(t)))");
  EXPECT_TRUE(parse_expression("-x^2", s).value.is_equal(-GiNaC::pow(s.allowed.at("x"), 2)));
  EXPECT_TRUE(parse_expression("expm1(0)", s).value.is_zero());
}

struct Hostile {
  std::string what, text, message;
  long column;  // 0: not checked
};

std::vector<Hostile> hostile_expressions() {
  const std::string payload =
      "x # */ __attribute__((constructor)) static void f(void){system(\"touch /tmp/pwned\");} /*";
  std::string deep_parens = std::string(10000, '(') + "t" + std::string(10000, ')');
  std::string many_minus = std::string(100000, '-') + "t";
  std::string deep_ok = std::string(kMaxNesting, '(') + "t" + std::string(kMaxNesting, ')');
  std::string sum = "(t + x + y + 1 + 2*t + 3*x)^200/10^1000";
  const std::string long_sum = "t" + std::string(kMaxExpressionLength, ' ') + "+ t";
  std::string many_nodes = "t";
  for (std::size_t i = 0; i < kMaxExpressionNodes; ++i) many_nodes += "+t";
  std::string product = "1";
  for (int i = 1; i <= 14; ++i) product += "*(t + " + std::to_string(i) + ")";
  return {
      {"comment payload", payload, "the character '#'", 3},
      {"semicolon", "t; x", "the character ';'", 2},
      {"double quote", "t\"", "the character '\"'", 2},
      {"single quote", "t'", "the character \"'\"", 2},
      {"brace", "{t}", "the character '{'", 1},
      {"comma", "exp(t, x)", "the character ','", 6},
      {"tab", "t\t+ x", "\\t (tab)", 2},
      {"escape", "t\x1b[31m", "\\x1b (a control character)", 2},
      {"bell", "t\a", "\\x07", 2},
      {"nul", std::string("t\0x", 3), "\\x00", 2},
      {"non-ASCII", "t\xc3\xa9", "\\xc3 (not ASCII)", 2},
      {"backslash", "t\\x", "the character '\\'", 2},
      {"10^4 parentheses", deep_parens, "nested too deep", kMaxNesting + 1},
      {"10^5 unary minus", many_minus, "nested too deep", kMaxNesting + 1},
      {"one level too deep", "(" + deep_ok + ")", "nested too deep", 0},
      {"2^(-(10^10))", "t*2^(-(10^10))", "kMaxConstantBits", 3},
      {"(sum)^200/10^1000", sum, "kMaxExpandedTerms", 1},
      {"product of 14 binomials", product, "kMaxExpandedTerms", 1},
      {"too long", long_sum, "kMaxExpressionLength", 0},
      {"too many nodes", many_nodes, "kMaxExpressionNodes", 0},
      {"41 digits", "t*" + std::string(41, '7'), "kMaxLiteralDigits", 3},
      {"root degree", "t*2^(1/65)", "kMaxRootDegree", 4},
      {"exponent", "t^5000", "kMaxExponent", 2},
      {"combined exponent", "(t^4000)^2", "kMaxExponent", 0},
      {"distributed constant", "(10^4000*t)^10", "kMaxConstantBits", 0},
      {"a^b^c", "t^x^y", "ambiguous", 4},
      {"decimal", "t + 0.05", "the constant 0.05 is not exact", 5},
      {"exponent notation", "t*1e5", "a number is followed by 'e5'", 4},
      {"unknown function", "sin(t)", "the function 'sin' is not one of the grammar", 1},
      {"GiNaC's name of expm1", "expm1_fn(t)", "'expm1_fn'", 1},
      {"function without call", "exp + t", "'exp' is a function", 1},
      {"unknown symbol", "t + z", "unknown symbol 'z'", 5},
      {"symbol of another key", "t * s_l", "the symbol 's_l' is not allowed here", 5},
      {"GiNaC's constant Pi", "Pi*t", "unknown symbol 'Pi'", 1},
      {"imaginary unit", "I*t", "unknown symbol 'I'", 1},
      {"division by zero", "t/0", "division by zero", 2},
      {"log(0)", "t + log(0)", "cannot be evaluated", 0},
      {"0^0", "t + 0^0", "cannot be evaluated", 0},
      {"double operator", "t ** x", "expected a number, a name or '(', got '*'", 4},
      {"unclosed", "(t + x", "expected ')' for the '(' at column 1", 7},
      {"unopened", "t + x)", "')' without its '('", 6},
      {"empty", "", "empty", 1},
      {"blank", "   ", "empty", 1},
      {"trailing operator", "t +", "got the end of the expression", 4},
      {"juxtaposition", "t x", "expected an operator", 3},
      {"leading dot", ".5*t", "a number starts with a digit", 1},
      {"long name", "t*" + std::string(40, 'a'), "kMaxNameLength", 3},
  };
}

TEST(ModelGrammar, HostileExpressionsAreRefusedQuicklyWithTheirColumn) {
  const GrammarScope s = scope_txy();
  for (const Hostile& h : hostile_expressions()) {
    SCOPED_TRACE(h.what);
    const auto start = std::chrono::steady_clock::now();
    try {
      const ParsedExpression p = parse_expression(h.text, s);
      ADD_FAILURE() << "accepted as " << p.text;
    } catch (const GrammarError& e) {
      EXPECT_NE(std::string(e.what()).find(h.message), std::string::npos) << e.what();
      if (h.column != 0) {
        EXPECT_EQ(e.column, h.column) << e.what();
      }
      // No raw control byte or byte >= 0x80 reaches a message.
      for (const char c : std::string(e.what())) {
        EXPECT_TRUE(c >= 0x20 && c < 0x7f) << static_cast<int>(static_cast<unsigned char>(c));
      }
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(secs, kMaxRefusalSeconds);
  }
}

TEST(ModelGrammar, LimitsAreReachableFromBelow) {
  // The inputs just inside each limit parse.
  const GrammarScope s = scope_txy();
  const std::string deep = std::string(kMaxNesting, '(') + "t" + std::string(kMaxNesting, ')');
  EXPECT_NO_THROW(parse_expression(deep, s));
  EXPECT_NO_THROW(parse_expression(std::string(kMaxNesting, '-') + "t", s));
  EXPECT_NO_THROW(parse_expression("t*" + std::string(kMaxLiteralDigits, '9'), s));
  EXPECT_NO_THROW(parse_expression("t*2^(-16384)", s));
  EXPECT_NO_THROW(parse_expression("t*2^(1/64)", s));
  EXPECT_NO_THROW(parse_expression("t^4096", s));
  std::string product = "1";
  for (int i = 1; i <= 13; ++i) product += "*(t + " + std::to_string(i) + ")";
  EXPECT_NO_THROW(parse_expression(product, s));
}

/// A C-injection payload after a valid expression of the key.
std::string payload(const std::string& valid) {
  return valid +
         " # */ __attribute__((constructor)) static void f(void){system(\"touch /tmp/pwned\");} /*";
}

TEST(ModelGrammar, InjectionPayloadInEachFieldIsRefusedWithFileAndLine) {
  const std::string text = slurp(model_path("exp_ubf29"));
  for (const char* key : kExpressionKeys) {
    SCOPED_TRACE(key);
    const std::string bad = with_value(text, key, payload(value_of(text, key)));
    try {
      (void)parse_model(bad, "evil.toml");
      ADD_FAILURE() << "accepted";
    } catch (const ModelError& e) {
      const std::string w = e.what();
      EXPECT_EQ(w.rfind("evil.toml:" + std::to_string(line_of(text, key)) + ":", 0), 0u) << w;
      EXPECT_NE(w.find(std::string(key) + ": the character '#'"), std::string::npos) << w;
      EXPECT_EQ(w.find("system"), std::string::npos) << w;
    }
  }
}

TEST(ModelGrammar, NamesAreCheckedAgainstTheGeneratedCode) {
  const std::string text = slurp(model_path("exp_ubf29"));
  for (const char* p :
       {"int",    "double", "return",    "v0",       "v12",      "K_l", "Kl",       "tau",
        "params", "out",    "ppfxt_eta", "PPFXT_OK", "__x",      "_X",  "a__b",     "exp",
        "sqrt",   "NAN",    "z1",        "eta2",     "bad-name", "1x",  "e\xc3\xa9"}) {
    SCOPED_TRACE(p);
    std::string bad = text;
    const std::size_t at = bad.find("\"c1\"");
    bad.replace(at, 4, "\"" + std::string(p) + "\"");
    try {
      (void)parse_model(bad, "m.toml");
      ADD_FAILURE() << "accepted";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("parameters: '"), std::string::npos) << e.what();
    }
  }
  for (const char* n : {"x_wide", "x_slow", "x_n", "x_bounds", "x_invalid", "ppfxt_x", "int"}) {
    SCOPED_TRACE(n);
    std::string bad = text;
    const std::size_t at = bad.find("\"exp_ubf29\"");
    bad.replace(at, 11, "\"" + std::string(n) + "\"");
    try {
      (void)parse_model(bad, "m.toml");
      ADD_FAILURE() << "accepted";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("name: '"), std::string::npos) << e.what();
    }
  }
}

/// exp_ppc.toml with `upper += add`.
std::string with_upper_term(const std::string& add) {
  const std::string text = slurp(model_path("exp_ppc"));
  return with_value(text, "upper", value_of(text, "upper") + " + " + add);
}

TEST(ModelGrammar, ConstantBelowTheDoubleRangeIsFoldedIntoItsExp) {
  const Model m = parse_model(with_upper_term("exp(1000*t + 1 - Ts/(Ts - t))/10^400"), "tiny.toml");
  // No constant outside the double range remains, and the value is the written one.
  bool small = false;
  for (GiNaC::const_preorder_iterator i = m.upper.preorder_begin(); i != m.upper.preorder_end();
       ++i) {
    if (GiNaC::is_a<GiNaC::numeric>(*i)) {
      const GiNaC::numeric a = GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(*i));
      small = small || (!a.is_zero() && a < GiNaC::numeric(1, 1000000));
    }
  }
  EXPECT_FALSE(small) << m.upper;
  // The value is the written one: GiNaC's parser of the written text, at 60 digits.
  GiNaC::symtab table;
  for (std::size_t i = 0; i < m.parameters.size(); ++i) table[m.parameters[i]] = m.param_syms[i];
  table["t"] = m.t;
  const std::string text = slurp(model_path("exp_ppc"));
  const ex written = GiNaC::parser(
      table, true)(value_of(text, "upper") + " + exp(1000*t + 1 - Ts/(Ts - t))/10^400");
  GiNaC::exmap at = m.midpoint_values();
  at[m.t] = GiNaC::numeric(1);
  const long digits = GiNaC::Digits;
  GiNaC::Digits = 60;
  const GiNaC::numeric ours = GiNaC::ex_to<GiNaC::numeric>(m.upper.subs(at).evalf());
  const GiNaC::numeric theirs = GiNaC::ex_to<GiNaC::numeric>(written.subs(at).evalf());
  GiNaC::Digits = digits;
  EXPECT_LT(GiNaC::abs(ours - theirs), GiNaC::abs(theirs) * GiNaC::numeric(1, 10).power(40));
}

TEST(ModelGrammar, ConstantOutsideTheDoubleRangeWithoutExpIsRefused) {
  for (const char* add : {"t/10^400", "10^400*t", "t^2/10^400"}) {
    SCOPED_TRACE(add);
    try {
      (void)parse_model(with_upper_term(add), "tiny.toml");
      ADD_FAILURE() << "accepted";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("the double range"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("tiny.toml:"), std::string::npos) << e.what();
    }
  }
}

TEST(ModelGrammar, DerivativesAreBoundedBeforeTheyAreTaken) {
  // A product of logs: no expansion, but each derivative multiplies the size.
  std::string f = "log(t + 1)";
  for (int i = 2; i <= 60; ++i) f += " * log(t + " + std::to_string(i) + ")";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW((void)parse_model(with_upper_term(f), "big.toml"), ModelError);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            kMaxRefusalSeconds * 5);
}

TEST(ModelGrammar, ClaimFunctionsOnlyInAClaimScope) {
  GrammarScope model;
  const GiNaC::realsymbol x("x"), y("y");
  model.allowed["x"] = x;
  model.allowed["y"] = y;
  for (const char* text : {"abs(x)", "sin(x)", "atan(x)", "sech(x)", "min(x, y)"}) {
    EXPECT_THROW(parse_expression(text, model), GrammarError) << text;
  }
  GrammarScope claims = model;
  claims.claim_functions = true;
  EXPECT_TRUE(parse_expression("abs(x)", claims).value.is_equal(GiNaC::abs(x)));
  EXPECT_TRUE(parse_expression("sech(x)", claims).value.is_equal(1 / GiNaC::cosh(x)));
  EXPECT_TRUE(parse_expression("coth(x)", claims).value.is_equal(GiNaC::cosh(x) / GiNaC::sinh(x)));
  const ParsedExpression m = parse_expression("max(x, y^2) + min(1, 2)", claims);
  EXPECT_EQ(m.text, "max(x, y^2) + min(1, 2)");
  EXPECT_TRUE(m.value.is_equal(claim_max_fn(x, GiNaC::pow(y, 2)) + 1));
  try {
    parse_expression("min(x)", claims);
    FAIL();
  } catch (const GrammarError& e) {
    EXPECT_EQ(e.column, 6);
    EXPECT_NE(std::string(e.what()).find("','"), std::string::npos) << e.what();
  }
  try {
    parse_expression("abs(x, y)", claims);
    FAIL();
  } catch (const GrammarError& e) {
    EXPECT_EQ(e.column, 6);
    EXPECT_NE(std::string(e.what()).find("one argument"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ppfxt::symbolic
