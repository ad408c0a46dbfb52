// `ppfxt codegen --model` (app/cmd_codegen.cpp, symbolic/model.hpp) on malformed model files:
// each one of a table (unknown key, parse error, unknown symbol, inexact constant, parameter
// list and values that do not match, a funnel that does not depend on t, ...) makes the real
// executable exit 2 with a message naming the file, the line (and the column for a parse error)
// and the fault, and write nothing; a good model exits 0 and writes exactly its header.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "symbolic/codegen.hpp"
#include "symbolic/mex_codegen.hpp"
#include "symbolic/model.hpp"
#include "symbolic/model_codegen.hpp"
#include "tests/app/run_exe.hpp"
#include "tests/temp_dir.hpp"

namespace ppfxt::app {
namespace {

using namespace exe_test;  // tests/app/run_exe.hpp

// A valid model, line by line (line numbers below refer to it).
const std::vector<std::string> kGood = {
    R"M(name = "myexp")M",                                                           // 1
    R"M(parameters = ["e0", "D", "Db", "ei", "eib", "Ts", "c1", "c2", "m", "n"])M",  // 2
    R"M(settling_time = "Ts")M",                                                     // 3
    R"M(initial_error = "e0")M",                                                     // 4
    R"M(lower = "(e0 - D + ei) * (Ts - t)/Ts * exp(1 - Ts/(Ts - t)) - ei")M",        // 5
    R"M(upper = "(e0 + Db - eib) * (Ts - t)/Ts * exp(1 - Ts/(Ts - t)) + eib")M",     // 6
    R"M(lower_settled = "-ei")M",                                                    // 7
    R"M(upper_settled = "eib")M",                                                    // 8
    R"M(barrier = "-c1 * s_l^(-m) + c2 * s_u^(-n)")M",                               // 9
    R"M([values])M",                                                                 // 10
    R"M(e0 = -0.2443)M",                                                             // 11
    R"M(D = 0.05)M",                                                                 // 12
    R"M(Db = 0.05)M",                                                                // 13
    R"M(ei = 0.03)M",                                                                // 14
    R"M(eib = 0.03)M",                                                               // 15
    R"M(Ts = 1.2)M",                                                                 // 16
    R"M(c1 = 1)M",                                                                   // 17
    R"M(c2 = [1, 2])M",                                                              // 18
    R"M(m = "1/7")M",                                                                // 19
    R"M(n = "1/7")M",                                                                // 20
};

struct Bad {
  const char* what;
  int line;             // the line to replace (1-based), or 0 to append `text`
  const char* text;     // its replacement ("" deletes it)
  const char* message;  // expected in stderr
};
const Bad kBad[] = {
    {"unknown key", 1, "name = \"myexp\"\ncolour = \"red\"", "model.toml:2: colour: unknown key"},
    {"parse error at the end", 5, R"M(lower = "(e0 - D + ei * (Ts - t")M",
     "model.toml:5:32: lower: expected ')' for the '(' at column 16, got the end of the expression "
     "(column 23 of the expression)"},
    {"parse error inside", 5, R"M(lower = "e0 ** t")M",
     "model.toml:5:14: lower: expected a number, a name or '(', got '*' (column 5 of the "
     "expression)"},
    {"unknown symbol", 9, R"M(barrier = "-c1 * s_l^(-m) + c3 * s_u^(-n)")M",
     "model.toml:9:29: barrier: unknown symbol 'c3' (not t, s_l, s_u, e1 or a listed parameter) "
     "(column 18 of the expression)"},
    {"e1 in the funnel", 5, R"M(lower = "e1 * t")M",
     "model.toml:5:10: lower: the symbol 'e1' is not allowed here"},
    {"t in the barrier", 9, R"M(barrier = "-c1 * s_l^(-m) + c2 * s_u^(-n) * t")M",
     "the symbol 't'"},
    {"decimal constant", 7, R"M(lower_settled = "-0.03")M",
     "model.toml:7:19: lower_settled: the constant 0.03 is not exact"},
    {"unsupported function", 6, R"M(upper = "sin(t) + eib")M",
     "the function 'sin' is not one of the grammar (allowed: exp, expm1, log, sqrt, tanh, cosh, "
     "sinh)"},
    {"expm1 by GiNaC's name", 6, R"M(upper = "expm1_fn(-t) + eib")M", "expm1_fn"},
    {"lower without t", 5, R"M(lower = "e0 - D")M", "model.toml:5: lower: does not depend on t"},
    {"settled with t", 8, R"M(upper_settled = "eib + t")M",
     "model.toml:8:24: upper_settled: the symbol 't' is not allowed here"},
    {"barrier without s_u", 9, R"M(barrier = "-c1 * s_l^(-m)")M",
     "must depend on both s_l and s_u"},
    {"value missing", 20, "", "values.n: is missing"},
    {"value not a parameter", 0, R"M(k = 3)M",
     "model.toml:21: values.k: is not one of the parameters"},
    {"parameter twice", 2,
     R"M(parameters = ["e0", "D", "Db", "ei", "eib", "Ts", "c1", "c2", "m", "m"])M",
     "'m' is listed twice"},
    {"reserved parameter", 2,
     R"M(parameters = ["e0", "D", "Db", "ei", "eib", "Ts", "c1", "c2", "m", "t"])M",
     "'t' is reserved"},
    {"settling time unknown", 3, R"M(settling_time = "T")M",
     "model.toml:3: settling_time: 'T' is not one of the parameters"},
    {"name not an identifier", 1, R"M(name = "my-exp")M",
     "model.toml:1: name: 'my-exp' is not a name"},
    {"bad ratio", 19, R"M(m = "1/x")M", "model.toml:19: values.m: '1/x' is not an exact ratio"},
    {"zero denominator", 19, R"M(m = "1/0")M", "zero denominator"},
    {"reversed range", 18, R"M(c2 = [2, 1])M",
     "model.toml:18: values.c2: a range [lo, hi] needs lo <= hi"},
    {"range of three", 18, R"M(c2 = [1, 2, 3])M", "a range must be [lo, hi]"},
    {"Ts not positive", 16, R"M(Ts = 0)M",
     "model.toml:16: values.Ts: the settling time must be > 0"},
    {"missing barrier", 9, "", "barrier: is missing"},
    {"not TOML", 11, R"M(e0 = = 1)M", "model.toml:11:"},
};

std::string text_of(const Bad& b) {
  std::vector<std::string> lines = kGood;
  if (b.line == 0) {
    lines.push_back(b.text);
  } else {
    lines[static_cast<std::size_t>(b.line - 1)] = b.text;
  }
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

TEST(CodegenModel, EveryMalformedModelExitsTwoNamingTheFaultAndWritesNothing) {
  for (const Bad& b : kBad) {
    test::TempDir dir;
    std::ofstream(dir.path / "model.toml") << text_of(b);
    const ExeResult r = run_ppfxt({"codegen", "--model", "model.toml", "--out", "out"}, dir.path);
    EXPECT_EQ(r.exit_code, 2) << b.what << ": " << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos)
        << b.what << ": expected '" << b.message << "' in: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path / "out")) << b.what;
  }
}

TEST(CodegenModel, TheGoodModelWritesItsHeader) {
  test::TempDir dir;
  std::string s;
  for (const auto& l : kGood) s += l + "\n";
  std::ofstream(dir.path / "model.toml") << s;
  const ExeResult r = run_ppfxt({"codegen", "--model", "model.toml", "--out", "out"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path / "out" / "ppfxt_eta_model_myexp.h"));
  const std::string h = slurp(dir.path / "out" / "ppfxt_eta_model_myexp.h");
  EXPECT_NE(h.find("static inline int ppfxt_eta_model_myexp(const double *params, double t, "
                   "double e1,\n    ppfxt_eta *out)"),
            std::string::npos);
}

TEST(CodegenModel, TheGoodModelWritesItsMexSourceThatCompilesAsC99) {
  test::TempDir dir;
  std::string s;
  for (const auto& l : kGood) s += l + "\n";
  std::ofstream(dir.path / "model.toml") << s;
  const ExeResult r =
      run_ppfxt({"codegen", "--model", "model.toml", "--lang", "mex", "--out", "out"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::filesystem::path src = dir.path / "out" / "ppfxt_eta_model_myexp_mex.c";
  ASSERT_TRUE(std::filesystem::exists(src));
  ASSERT_TRUE(std::filesystem::exists(dir.path / "out" / "ppfxt_eta_model_myexp.h"));
  const std::string mex = slurp(src);
  for (const char* want :
       {"#include \"ppfxt_eta_model_myexp.h\"", "void mexFunction(",
        "ppfxt_eta_model_myexp(params, ti, ei, &o)", "#define PPFXT_MEX_PARAM_COUNT 10",
        "[z1, eta1, eta2, code, invalid] = ppfxt_eta_model_myexp_mex(params, t, e1)"}) {
    EXPECT_NE(mex.find(want), std::string::npos) << want;
  }
  // Against the MEX API as declared by the stub (CI builds and calls it under GNU Octave).
  const std::string stub = std::string(PPFXT_SOURCE_DIR) + "/tests/app/data/mex_stub";
  const std::string cmd = std::string(PPFXT_C_COMPILER) +
                          " -std=c99 -pedantic -O2 -Wall -Wextra -Werror -c -o /dev/null -I " +
                          exe_test::shell_quote(stub) + " " + exe_test::shell_quote(src.string()) +
                          " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(CodegenModel, TheModelMexRefusesAHeaderWithoutTheModelsKernel) {
  std::string s;
  for (const auto& l : kGood) s += l + "\n";
  const symbolic::Model m = symbolic::parse_model(s, "model.toml");
  const std::string h = symbolic::generate_model_header(m, symbolic::Lang::c);
  EXPECT_NO_THROW(symbolic::generate_model_mex_source(m, h));
  EXPECT_THROW(
      symbolic::generate_model_mex_source(m, symbolic::generate_eta_header(symbolic::Lang::c)),
      std::logic_error);
  EXPECT_THROW(symbolic::generate_model_mex_source(
                   m, symbolic::generate_model_header(m, symbolic::Lang::cpp)),
               std::logic_error);
}

}  // namespace
}  // namespace ppfxt::app
