// Tests of `ppfxt codegen --lang mex` (app/cmd_codegen.cpp, symbolic/mex_codegen.hpp): it writes
// ppfxt_eta_mex.c and the ppfxt_eta.h it includes (the same bytes as --lang c), the MEX table
// names every kernel of the header, the source is byte-identical across processes and compiles
// as C99 against the MEX API (declared by tests/app/data/mex_stub/mex.h; CI builds and runs it
// under GNU Octave, scripts/ci_install.sh), and the generator refuses a header that does not
// define the kernels or parameter structs it assumes. Its values are checked in CI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"
#include "symbolic/codegen.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/mex_codegen.hpp"
#include "tests/app/run_exe.hpp"

namespace ppfxt::app {
namespace {

using namespace exe_test;  // tests/app/run_exe.hpp

int run_codegen(std::vector<std::string> args) {
  CLI::App root{"ppfxt"};
  root.require_subcommand(1);
  Command c = add_codegen_command(root);
  args.insert(args.begin(), "codegen");
  std::vector<const char*> argv{"ppfxt"};
  for (const auto& a : args) argv.push_back(a.c_str());
  root.parse(static_cast<int>(argv.size()), argv.data());
  return c.run();
}

// Every kernel name of the header, from the variant lists (coth also as printed).
std::vector<std::string> kernel_suffixes() {
  std::vector<std::string> k;
  for (const auto u : symbolic::all_ubf_variants()) {
    for (const auto v : symbolic::all_pf_variants()) {
      const std::string s =
          std::string(lemmas::ubf_name(u)) + "_" + std::string(lemmas::pf_name(v));
      k.push_back(s);
      if (v == lemmas::PfVariant::coth) k.push_back(s + "_as_printed");
    }
  }
  return k;
}

TEST(CodegenMex, WritesTheSourceAndTheHeaderItIncludes) {
  TempDir dir;
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_codegen({"--out", dir.path.string(), "--lang", "mex", "--json"}), kDone);
  const auto j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  const std::string mex = slurp(dir.path / "ppfxt_eta_mex.c");
  const std::string header = slurp(dir.path / "ppfxt_eta.h");
  EXPECT_EQ(dir.entries(), 2u);  // no temporary left behind
  EXPECT_EQ(j["lang"], "mex");
  EXPECT_EQ(j["file"], (dir.path / "ppfxt_eta_mex.c").string());
  EXPECT_EQ(j["bytes"].get<std::size_t>(), mex.size());
  EXPECT_EQ(j["header_bytes"].get<std::size_t>(), header.size());
  EXPECT_EQ(header, symbolic::generate_eta_header(symbolic::Lang::c));
  EXPECT_NE(mex.find("#include \"ppfxt_eta.h\""), std::string::npos);
  EXPECT_NE(mex.find("void mexFunction("), std::string::npos);
  for (const auto& k : kernel_suffixes()) {
    EXPECT_NE(mex.find("ppfxt_eta_" + k + ", ppfxt_eta_" + k + "_invalid},"), std::string::npos)
        << k;
  }
}

TEST(CodegenMex, SameBytesInEveryProcessAndAsLangC) {
  TempDir dir;
  for (const char* sub : {"a", "b"}) {
    const auto r = run_ppfxt({"codegen", "--lang", "mex", "--out", sub}, dir.path);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto r = run_ppfxt({"codegen", "--out", "c"}, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir.path / "a" / "ppfxt_eta_mex.c"), slurp(dir.path / "b" / "ppfxt_eta_mex.c"));
  EXPECT_EQ(slurp(dir.path / "a" / "ppfxt_eta_mex.c"),
            symbolic::generate_mex_source(symbolic::generate_eta_header(symbolic::Lang::c)));
  EXPECT_EQ(slurp(dir.path / "a" / "ppfxt_eta.h"), slurp(dir.path / "c" / "ppfxt_eta.h"));
}

TEST(CodegenMex, CompilesAsC99AgainstTheMexApi) {
  TempDir dir;
  testing::internal::CaptureStdout();
  ASSERT_EQ(run_codegen({"--out", dir.path.string(), "--lang", "mex"}), kDone);
  testing::internal::GetCapturedStdout();
  const std::string stub = std::string(PPFXT_SOURCE_DIR) + "/tests/app/data/mex_stub";
  const std::string cmd = std::string(PPFXT_C_COMPILER) +
                          " -std=c99 -pedantic -O2 -Wall -Wextra -Werror -c -o /dev/null -I " +
                          exe_test::shell_quote(stub) + " " +
                          exe_test::shell_quote((dir.path / "ppfxt_eta_mex.c").string()) + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(CodegenMex, RefusesAHeaderWithoutTheKernelsOrStructsItAssumes) {
  const std::string header = symbolic::generate_eta_header(symbolic::Lang::c);
  EXPECT_NO_THROW(symbolic::generate_mex_source(header));
  // One kernel less (its definition renamed).
  std::string missing = header;
  const std::string def = "static inline int ppfxt_eta_ppc_csch(";
  ASSERT_NE(missing.find(def), std::string::npos);
  missing.replace(missing.find(def), def.size(), "static inline int ppfxt_eta_ppc_cschX(");
  EXPECT_THROW(symbolic::generate_mex_source(missing), std::logic_error);
  // The parameter struct in another field order than the vector form assumes.
  std::string reordered = header;
  const std::string fields = "double c1, c2, m, n;";
  ASSERT_NE(reordered.find(fields), std::string::npos);
  reordered.replace(reordered.find(fields), fields.size(), "double c2, c1, m, n;");
  EXPECT_THROW(symbolic::generate_mex_source(reordered), std::logic_error);
}

TEST(CodegenMex, AnUnknownLanguageNamesTheChoices) {
  TempDir dir;
  try {
    run_codegen({"--out", dir.path.string(), "--lang", "f77"});
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("c, cpp or mex"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.entries(), 0u);
}

}  // namespace
}  // namespace ppfxt::app
