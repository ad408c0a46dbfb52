// `codegen --model` end to end: the model files of models/ that restate a built-in PF with a
// barrier (the exponential PF (21)/(22) with each barrier, the sech, csch and coth PFs with (29);
// parameters named as the fields of ppfxt_pf_params /
// ppfxt_ubf_params) generate a kernel (symbolic/model_codegen.hpp) that, compiled by the build's C
// compiler beside the built-in ppfxt_eta.h, returns the built-in kernel's code and z1, eta1, eta2
// within 1 ulp at the points of the accuracy test (codegen_test.cpp: its seed, parameter sets,
// exponents and rules for t and e1, with e1 placed against the double K of the built-in PF instead
// of the 60-digit one), and the batch form _n gives the scalar call's code and bits at each of
// them. Also: the output is byte-identical when generated twice, and compiles as
// C99 with -Wall -Wextra -Werror.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "numeric/engine/sampler.hpp"
#include "ppfxt/generated/eta_kernels.hpp"
#include "symbolic/model.hpp"
#include "symbolic/model_codegen.hpp"
#include "tests/symbolic/kernel_cases.hpp"
#include "tests/temp_dir.hpp"

namespace ppfxt::symbolic {
namespace {

using lemmas::PfVariant;
using lemmas::UbfVariant;

/// The agreement the issue asks of a model kernel with the built-in one.
constexpr std::int64_t kMaxUlps = 1;
/// Points drawn (the accuracy test draws 10^4 per pair).
constexpr int kPoints = 10000;
/// The driver's code for a point where the batch form ppfxt_eta_model_<name>_n differs from the
/// scalar call (no kernel returns it: the comparison with the built-in code then fails).
constexpr int kBatchMismatch = 99;

struct Pair {
  const char* model;  // models/<model>.toml
  UbfVariant u;
  PfVariant v;
};
const Pair kPairs[] = {{"exp_ubf29", UbfVariant::ubf29, PfVariant::exp},
                       {"exp_ubf30", UbfVariant::ubf30, PfVariant::exp},
                       {"exp_ppc", UbfVariant::ppc, PfVariant::exp},
                       {"sech_ubf29", UbfVariant::ubf29, PfVariant::sech},
                       {"csch_ubf29", UbfVariant::ubf29, PfVariant::csch},
                       {"coth_ubf29", UbfVariant::ubf29, PfVariant::coth}};

// The parameter sets of codegen_test.cpp.
struct ParamSet {
  ppfxt_pf_params pf;
  ppfxt_ubf_params ubf;
};
const ParamSet kSets[] = {
    {{-7 * M_PI / 90, 0.05, 0.05, 0.03, 0.03, 1.2, 1.0, 0.5, 1.0, 0.5}, {1, 1, 1, 1}},
    {{0.5, 0.2, 0.1, 0.01, 0.02, 2.0, 1.0, 1.5, 0.5, 1.5}, {0.2, 0.2, 1, 1}},
    {{-1.0, 0.5, 0.3, 0.05, 0.04, 0.5, 0.3, 2.0, 3.0, 0.1}, {2.0, 0.5, 1, 1}},
};

std::string model_path(const char* name) {
  return std::string(PPFXT_SOURCE_DIR) + "/models/" + name + ".toml";
}

using kernel_test::ulps;

// The C driver: reads "pair pf-fields ubf-fields t e1" (hex floats), prints both kernels' codes
// and z1, eta1, eta2.
std::string driver(const std::vector<Model>& models) {
  std::ostringstream os;
  os << "#include <stdio.h>\n#include \"" << PPFXT_GENERATED_C_HEADER << "\"\n";
  for (const Model& m : models) os << "#include \"" << model_header_file(m, Lang::c) << "\"\n";
  os << "int main(void) {\n  ppfxt_pf_params pf;\n  ppfxt_ubf_params ubf;\n"
     << "  double t, e1, params[32];\n  int k;\n  while (scanf(\"%d";
  const std::size_t nf = lemmas::kPfParameters.size() + lemmas::kUbfParameters.size() + 2;
  for (std::size_t i = 0; i < nf; ++i) os << " %la";
  os << "\", &k";
  for (const auto& p : lemmas::kPfParameters) os << ", &pf." << p.name;
  for (const auto& p : lemmas::kUbfParameters) os << ", &ubf." << p.name;
  os << ", &t, &e1) == " << nf + 1 << ") {\n"
     << "    ppfxt_eta a = {0, 0, 0}, b = {0, 0, 0};\n    int ra = -1, rb = -1;\n"
     << "    switch (k) {\n";
  for (std::size_t i = 0; i < models.size(); ++i) {
    const Model& m = models[i];
    os << "      case " << i << ":\n";
    for (std::size_t j = 0; j < m.parameters.size(); ++j) {
      bool pf = false;
      for (const auto& p : lemmas::kPfParameters) pf = pf || p.name == m.parameters[j];
      os << "        params[" << j << "] = " << (pf ? "pf." : "ubf.") << m.parameters[j] << ";\n";
    }
    os << "        ra = ppfxt_eta_" << lemmas::ubf_name(kPairs[i].u) << "_"
       << lemmas::pf_name(kPairs[i].v) << "(&pf, &ubf, t, e1, &a);\n"
       << "        rb = ppfxt_eta_model_" << m.name
       << "(params, t, e1, &b);\n"
       // The batch form at this one point must give the scalar call's code and bits; else the
       // code printed is kBatchMismatch, which no built-in kernel returns.
       << "        {\n          double z, h1, h2;\n          int c = -1;\n"
       << "          const size_t ok = ppfxt_eta_model_" << m.name
       << "_n(params, 1, &t, &e1, &z, &h1, &h2, &c);\n"
       << "          if (c != rb || ok != (size_t)(rb == 0) ||\n"
       << "              (rb == 0 && (z != b.z1 || h1 != b.eta1 || h2 != b.eta2)))\n"
       << "            rb = " << kBatchMismatch << ";\n        }\n"
       << "        break;\n";
  }
  os << "      default:\n        break;\n    }\n"
     << "    printf(\"%d %d %d %a %a %a %a %a %a %a %a\\n\", k, ra, rb, t, e1, a.z1, a.eta1, "
        "a.eta2, b.z1, b.eta1, "
        "b.eta2);\n  }\n  return 0;\n}\n";
  return os.str();
}

TEST(ModelCodegen, OutputIsByteIdenticalRunToRun) {
  for (const Pair& p : kPairs) {
    const Model a = read_model_file(model_path(p.model));
    const Model b = read_model_file(model_path(p.model));
    EXPECT_EQ(generate_model_header(a, Lang::c), generate_model_header(b, Lang::c)) << p.model;
    EXPECT_EQ(generate_model_header(a, Lang::cpp), generate_model_header(b, Lang::cpp)) << p.model;
  }
}

TEST(ModelCodegen, ModelFilesReproduceTheBuiltInKernelsWithinOneUlp) {
  test::TempDir dir;
  std::vector<Model> models;
  for (const Pair& p : kPairs) {
    models.push_back(read_model_file(model_path(p.model)));
    std::ofstream(dir.path / model_header_file(models.back(), Lang::c))
        << generate_model_header(models.back(), Lang::c);
  }
  std::ofstream(dir.path / "driver.c") << driver(models);
  const std::string exe = (dir.path / "driver").string();
  const std::string cc = std::string(PPFXT_C_COMPILER) + " -std=c99 -O2 -fno-fast-math -Wall " +
                         "-Wextra -Werror -I" + dir.path.string() + " " +
                         (dir.path / "driver.c").string() + " -o " + exe + " -lm";
  ASSERT_EQ(std::system(cc.c_str()), 0) << cc;

  // The points of codegen_test.cpp.
  std::ostringstream in;
  long written = 0;
  for (int i = 0; i < kPoints; ++i) {
    ppfxt::numeric::SampleStream rs(20261212, "symbolic.codegen.accuracy",
                                    static_cast<std::uint64_t>(i));
    ParamSet ps = kSets[rs.integer(0, std::size(kSets) - 1)];
    ps.ubf.m = kernel_test::kExponents[rs.integer(0, std::size(kernel_test::kExponents) - 1)];
    ps.ubf.n = kernel_test::kExponents[rs.integer(0, std::size(kernel_test::kExponents) - 1)];
    const double Ts = ps.pf.Ts;
    double t = 0;
    switch (i % 10) {
      case 5:
        t = Ts * (1 - std::pow(10.0, -rs.uniform(1, 15)));
        break;
      case 6:
        t = i % 20 == 6 ? 0.0 : Ts * std::pow(10.0, -rs.uniform(1, 15));
        break;
      case 7:
        t = Ts;
        break;
      case 8:
        t = Ts * (1 + std::pow(10.0, rs.uniform(-15, 3)));
        break;
      default:
        t = rs.uniform(0, Ts);
        break;
    }
    if (t > Ts && t < Ts * (1 + 1e-15)) t = Ts;
    for (const auto& c : kernel_test::kPfCases) {
      generated::PfOut po{};
      generated::pf_eval(c.v, ps.pf, t, po, c.as_printed);
      for (std::size_t u = 0; u < 3; ++u) {
        if (!(po.Kl < po.Ku)) continue;
        const double pick = rs.uniform01();
        const double gap = std::pow(10.0, rs.uniform(-13, -9));
        const double e1 = pick < 0.6   ? rs.uniform(po.Kl, po.Ku)
                          : pick < 0.8 ? po.Kl + std::fabs(po.Kl) * gap
                                       : po.Ku - std::fabs(po.Ku) * gap;
        if (c.as_printed) continue;
        for (std::size_t k = 0; k < std::size(kPairs); ++k) {
          if (kPairs[k].v != c.v || kPairs[k].u != all_ubf_variants()[u]) continue;
          char buf[64];
          in << k;
          constexpr auto pfv = lemmas::pf_members<ppfxt_pf_params>();
          constexpr auto ubv = lemmas::ubf_members<ppfxt_ubf_params>();
          for (auto f : pfv) std::snprintf(buf, sizeof buf, " %a", ps.pf.*f), in << buf;
          for (auto f : ubv) std::snprintf(buf, sizeof buf, " %a", ps.ubf.*f), in << buf;
          std::snprintf(buf, sizeof buf, " %a %a\n", t, e1);
          in << buf;
          ++written;
        }
      }
    }
  }
  std::ofstream(dir.path / "points.txt") << in.str();
  const std::string run =
      exe + " < " + (dir.path / "points.txt").string() + " > " + (dir.path / "values.txt").string();
  ASSERT_EQ(std::system(run.c_str()), 0) << run;

  std::ifstream out(dir.path / "values.txt");
  std::string line;
  long n = 0, ok = 0, code_diff = 0;
  std::int64_t worst = 0;
  while (std::getline(out, line)) {
    ++n;
    int k = 0, ra = 0, rb = 0;
    double t = 0, e1 = 0, a[3], b[3];
    ASSERT_EQ(std::sscanf(line.c_str(), "%d %d %d %la %la %la %la %la %la %la %la", &k, &ra, &rb,
                          &t, &e1, &a[0], &a[1], &a[2], &b[0], &b[1], &b[2]),
              11)
        << line;
    if (ra != rb) {
      ++code_diff;
      ADD_FAILURE() << "codes differ: " << line;
      continue;
    }
    if (ra != PPFXT_OK) continue;
    ++ok;
    for (int j = 0; j < 3; ++j) {
      const std::int64_t d = ulps(a[j], b[j]);
      worst = std::max(worst, d);
      EXPECT_LE(d, kMaxUlps) << "output " << j << ": " << line;
    }
  }
  EXPECT_EQ(n, written);
  EXPECT_GT(ok, written / 2);
  std::printf(
      "model kernels vs built-in: %ld points, %ld ok, %ld code differences, worst %lld ulp\n", n,
      ok, code_diff, static_cast<long long>(worst));
}

/// The agreement of the kernel of a model with a constant folded into its exp(.) with the
/// 60-digit value of the model as written (relative): the folded exponent X - 400 ln 10 + ln m
/// cancels about 10 of its bits (|X| ~ 900), so the double kernel is good to ~1e-13; 1e-9 is far
/// below the O(1) error of the constant printed as 0.
constexpr double kFoldedTol = 1e-9;

std::string slurp_model(const char* name) {
  std::ifstream in(model_path(name), std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

TEST(ModelCodegen, ConstantBelowTheDoubleRangeIsComputedRight) {
  // exp_ppc.toml with upper += exp(1000 t + 1 - Ts/(Ts - t))/10^400.
  const std::string term = "exp(1000*t + 1 - Ts/(Ts - t))/10^400";
  std::string text = slurp_model("exp_ppc");
  const std::size_t at = text.find("\nupper = \"") + 10;
  const std::size_t close = text.find('"', at);
  const std::string upper = text.substr(at, close - at) + " + " + term;
  text.replace(at, close - at, upper);
  const Model m = parse_model(text, "tiny.toml");
  test::TempDir dir;
  std::ofstream(dir.path / model_header_file(m, Lang::c)) << generate_model_header(m, Lang::c);

  // The point: t where the term is a third of K_u, e1 a quarter of the way up the funnel, both
  // from GiNaC's own reading of the written text at 60 digits.
  GiNaC::symtab table;
  for (std::size_t i = 0; i < m.parameters.size(); ++i) table[m.parameters[i]] = m.param_syms[i];
  table["t"] = m.t;
  table["s_l"] = m.s_l;
  table["s_u"] = m.s_u;
  GiNaC::parser ginac(table, true);
  const std::size_t lat = text.find("\nlower = \"") + 10;
  const GiNaC::ex Kl = ginac(text.substr(lat, text.find('"', lat) - lat));
  const GiNaC::ex Ku = ginac(upper);
  const GiNaC::realsymbol e1("e1");
  const GiNaC::ex z1 = GiNaC::log((e1 - Kl) / (Ku - e1));
  std::vector<double> params;
  GiNaC::exmap values;
  for (std::size_t i = 0; i < m.parameters.size(); ++i) {
    params.push_back(m.values[i].lo.to_double());
    values[m.param_syms[i]] = exact(params.back());
  }
  const double t = 0.92;
  values[m.t] = exact(t);
  const long digits = GiNaC::Digits;
  GiNaC::Digits = 60;
  auto value = [&](const GiNaC::ex& e) {
    return GiNaC::ex_to<GiNaC::numeric>(e.subs(values).evalf());
  };
  const double e1v = ((3 * value(Kl) + value(Ku)) / 4).to_double();
  values[e1] = exact(e1v);
  const double want[3] = {value(z1).to_double(), value(z1.diff(e1)).to_double(),
                          value(z1.diff(m.t)).to_double()};
  // The term is a sizeable part of K_u there: printed as 0 it would move z1 by O(1).
  const double share = (value(ginac(term)) / value(Ku)).to_double();
  GiNaC::Digits = digits;
  ASSERT_GT(share, 0.1);

  std::ostringstream drv;
  drv << "#include <stdio.h>\n#include \"" << model_header_file(m, Lang::c) << "\"\n"
      << "int main(void) {\n  const double params[] = {";
  for (std::size_t i = 0; i < params.size(); ++i) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%s%a", i ? ", " : "", params[i]);
    drv << buf;
  }
  char pt[80];
  std::snprintf(pt, sizeof pt, "%a, %a", t, e1v);
  drv << "};\n  ppfxt_eta o;\n  const int rc = ppfxt_eta_model_" << m.name << "(params, " << pt
      << ", &o);\n  printf(\"%d %a %a %a\\n\", rc, o.z1, o.eta1, o.eta2);\n  return 0;\n}\n";
  std::ofstream(dir.path / "tiny.c") << drv.str();
  const std::string exe = (dir.path / "tiny").string();
  const std::string cc = std::string(PPFXT_C_COMPILER) + " -std=c99 -O2 -fno-fast-math -Wall " +
                         "-Wextra -Werror -I" + dir.path.string() + " " +
                         (dir.path / "tiny.c").string() + " -o " + exe + " -lm";
  ASSERT_EQ(std::system(cc.c_str()), 0) << cc;
  const std::string run = exe + " > " + (dir.path / "out.txt").string();
  ASSERT_EQ(std::system(run.c_str()), 0);
  std::ifstream out(dir.path / "out.txt");
  std::string line;
  ASSERT_TRUE(std::getline(out, line));
  int rc = -1;
  double got[3];
  ASSERT_EQ(std::sscanf(line.c_str(), "%d %la %la %la", &rc, &got[0], &got[1], &got[2]), 4) << line;
  ASSERT_EQ(rc, PPFXT_OK) << line;
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(got[j], want[j], kFoldedTol * std::fabs(want[j])) << "output " << j;
  }
}

TEST(ModelCodegen, HeaderCommentIsThePrintedTreeNotTheFileText) {
  // Spacing and a redundant sign of the file are not in the header; the expressions are.
  std::string text = slurp_model("exp_ubf29");
  const std::string from = "barrier = \"-c1 * s_l^(-m) + c2 * s_u^(-n)\"";
  text.replace(text.find(from), from.size(), "barrier = \"+-c1*s_l^(-m)   +c2*s_u^(-n)\"");
  const std::string h = generate_model_header(parse_model(text, "spaced.toml"), Lang::c);
  EXPECT_NE(h.find(" *   z1 = -c1 * s_l^(-m) + c2 * s_u^(-n), s_l = e1 - K_l"), std::string::npos)
      << h.substr(0, 600);
  EXPECT_EQ(h.find("+-c1"), std::string::npos);
}

}  // namespace
}  // namespace ppfxt::symbolic
