#include "symbolic/codegen_batch.hpp"

#include <cctype>
#include <map>
#include <sstream>
#include <string>

#include "lemmas/parameter_list.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/printer.hpp"

namespace ppfxt::symbolic::codegen_batch {

using codegen_style::pf_suffix;
using codegen_style::Style;
using codegen_style::ubf_outputs;
using lemmas::kPfParameters;
using lemmas::kUbfParameters;
using lemmas::Parameter;
using lemmas::PfSide;
using lemmas::PfVariant;
using lemmas::UbfVariant;

namespace {

// clang-format off
const char* const kSimdHead =
    "#ifndef PPFXT_ETA_SIMD_DEFINED\n"
    "#define PPFXT_ETA_SIMD_DEFINED\n"
    "/* Batch kernels ppfxt_eta_<UBF>_<PF>_n(pf, ubf, n, t, e1, z1, eta1, eta2, code): code[i] is\n"
    " * the scalar kernel's code for point i; z1[i], eta1[i], eta2[i] are written only where it is\n"
    " * PPFXT_OK; the return value is the number of such points. Instruction sets, chosen at run\n"
    " * time by ppfxt_eta_best_isa() (the _n_isa form takes one explicitly: it must be supported\n"
    " * by the processor):\n"
    " *   PPFXT_ISA_SCALAR  the scalar kernel point by point (always available),\n"
    " *   PPFXT_ISA_AVX2    4 lanes (AVX2 and FMA), PPFXT_ISA_AVX512  8 lanes (AVX-512F).\n"
    " * The vector math is chosen by PPFXT_ETA_SIMD: 1 = glibc libmvec (link -lm), 2 = SLEEF's\n"
    " * 1-ulp functions (link -lsleef), 0 = none (_n is the scalar kernel point by point). Left\n"
    " * undefined, it is 1 where this header finds libmvec with every function the kernels call:\n"
    " * x86-64, GCC or Clang, glibc 2.35 or later (so `cc -O2 prog.c -lm` gets the vector path),\n"
    " * else 0. Define PPFXT_ETA_SIMD=0 to opt out. Clang compiles the vector path only where the\n"
    " * translation unit targets AVX2, FMA and AVX-512F (e.g. -march=native on such a processor):\n"
    " * elsewhere Clang 14 passes the vector functions' two-argument calls (pow) on the stack and\n"
    " * their results are wrong. No -ffast-math is needed or assumed. A lane\n"
    " * keeps the vector result only when its code is 0 beyond doubt: t > 0 and finite, e1 finite,\n"
    " * s_l and s_u above PPFXT_BATCH_EDGE times the size of the funnel (|K_l| + |K_u| + |e0| +\n"
    " * delta_l + delta_u + einf_l + einf_u), s^-m (s_l/s_u for ppc) and, for t < Ts, |dK/dt| at\n"
    " * least PPFXT_BATCH_GUARD PPFXT_TINY (s_l/s_u at most PPFXT_HUGE / PPFXT_BATCH_GUARD), |z1|,\n"
    " * |eta1|, |eta2| at most PPFXT_DBL_MAX / PPFXT_BATCH_GUARD; a lane takes PPFXT_OUTSIDE_FUNNEL\n"
    " * without the scalar kernel only when that code is beyond doubt too: t > 0 and finite, e1\n"
    " * finite, K_u - K_l above the edge and s_l or s_u below minus the edge. Every other lane,\n"
    " * and every point when a parameter is outside the box, is computed by the scalar kernel\n"
    " * (compiled for the includer's target, never inlined into the vector code). So the codes are\n"
    " * the scalar kernel's for every point; the values are the same expressions with the vector\n"
    " * functions, within the scalar kernels' bound above against GiNaC at 60 digits\n"
    " * (tests/symbolic/codegen_batch_test.cpp). */\n"
    "#define PPFXT_ISA_SCALAR 0\n"
    "#define PPFXT_ISA_AVX2 1\n"
    "#define PPFXT_ISA_AVX512 2\n"
    "/* 2^-30: the vector K differs from the scalar K by a few ulps of the funnel's size (the vector\n"
    " * functions are within 4 ulps); a lane this close to an edge goes to the scalar kernel. */\n"
    "#define PPFXT_BATCH_EDGE 9.3132257461547852e-10\n"
    "/* The factor by which a vector guard must pass (vector and scalar values differ by far less\n"
    " * than a factor 2). */\n"
    "#define PPFXT_BATCH_GUARD 16.0\n"
    "#ifndef PPFXT_ETA_SIMD\n"
    "#if defined(__x86_64__) && defined(__GNUC__) && defined(__GLIBC__) && \\\n"
    "    (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))\n"
    "#define PPFXT_ETA_SIMD 1\n"
    "#else\n"
    "#define PPFXT_ETA_SIMD 0\n"
    "#endif\n"
    "#endif\n"
    "#if PPFXT_ETA_SIMD != 0 && defined(__x86_64__) && defined(__GNUC__) && \\\n"
    "    (!defined(__clang__) || (defined(__AVX2__) && defined(__FMA__) && defined(__AVX512F__)))\n"
    "#define PPFXT_ETA_SIMD_X86 1\n"
    "#include <immintrin.h>\n"
    "#define PPFXT_TARGET_AVX2 __attribute__((target(\"avx2,fma\")))\n"
    "#define PPFXT_TARGET_AVX512 __attribute__((target(\"avx512f\")))\n"
    "typedef double ppfxt_v4 __attribute__((vector_size(32)));\n"
    "typedef long long ppfxt_v4i __attribute__((vector_size(32)));\n"
    "typedef double ppfxt_v8 __attribute__((vector_size(64)));\n"
    "typedef long long ppfxt_v8i __attribute__((vector_size(64)));\n"
    "#if PPFXT_ETA_SIMD == 2\n"
    "#define PPFXT_V4F(f) Sleef_##f##d4_u10avx2\n"
    "#define PPFXT_V8F(f) Sleef_##f##d8_u10avx512f\n"
    "#define PPFXT_V4F2(f) Sleef_##f##d4_u10avx2\n"
    "#define PPFXT_V8F2(f) Sleef_##f##d8_u10avx512f\n"
    "#elif PPFXT_ETA_SIMD == 1\n"
    "#define PPFXT_V4F(f) _ZGVdN4v_##f\n"
    "#define PPFXT_V8F(f) _ZGVeN8v_##f\n"
    "#define PPFXT_V4F2(f) _ZGVdN4vv_##f\n"
    "#define PPFXT_V8F2(f) _ZGVeN8vv_##f\n"
    "#else\n"
    "#error \"PPFXT_ETA_SIMD must be 0 (none), 1 (libmvec) or 2 (SLEEF)\"\n"
    "#endif\n";
// clang-format on

// The unary vector functions the printer may call (symbolic/printer.hpp), and the binary one.
constexpr const char* kVecUnary[] = {"exp", "expm1", "log", "sinh", "cosh", "tanh"};

struct Lanes {
  int w;             // lanes
  std::string t;     // "ppfxt_v4"
  std::string attr;  // "PPFXT_TARGET_AVX2"
  std::string mm;    // "__m256d"
  std::string f;     // "PPFXT_V4F"
  std::string sqrt;  // "_mm256_sqrt_pd"
  // The bits of a lane mask m (lane k nonzero: bit k): mask_pre + "m" + mask_post.
  std::string mask_pre, mask_post;
};
const Lanes kLanes[] = {
    {4, "ppfxt_v4", "PPFXT_TARGET_AVX2", "__m256d", "PPFXT_V4F", "_mm256_sqrt_pd",
     "_mm256_movemask_pd((__m256d)", ")"},
    {8, "ppfxt_v8", "PPFXT_TARGET_AVX512", "__m512d", "PPFXT_V8F", "_mm512_sqrt_pd",
     "(int)_mm512_cmpneq_epi64_mask((__m512i)", ", _mm512_setzero_si512())"}};

// Whether `text` uses the identifier `id` (not as part of a longer one).
bool uses_identifier(const std::string& text, const std::string& id) {
  auto ident = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
  for (std::size_t at = text.find(id); at != std::string::npos; at = text.find(id, at + 1)) {
    const bool left = at == 0 || !ident(text[at - 1]);
    const bool right = at + id.size() >= text.size() || !ident(text[at + id.size()]);
    if (left && right) return true;
  }
  return false;
}

}  // namespace

std::string simd_prelude() {
  std::ostringstream os;
  os << kSimdHead;
  // Declared here, with the target attribute: sleef.h declares its vector functions only when
  // the translation unit is compiled for AVX, glibc's math.h its libmvec variants only under
  // __FAST_MATH__ (as OpenMP simd variants).
  // const, nothrow: the vector functions read nothing but their arguments, set no errno and do
  // not throw, so a call on parameters only (coth's expm1(-2 b)) is hoisted out of the loop over
  // the blocks.
  os << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n"
     << "/* SLEEF 1-ulp (u10) and libmvec AVX2 (d) and AVX-512 (e) variants. */\n";
  for (const Lanes& l : kLanes) {
    const std::string isa = l.w == 4 ? "d" : "e", wn = std::to_string(l.w);
    const std::string sleef = l.w == 4 ? "d4_u10avx2" : "d8_u10avx512f";
    const std::string args2 = "(" + l.mm + ", " + l.mm + ");\n";
    const std::string decl = l.attr + " __attribute__((const, nothrow)) " + l.mm;
    os << decl << " _ZGV" << isa << "N" << wn << "vv_pow" << args2;
    os << decl << " Sleef_pow" << sleef << args2;
    for (const char* f : kVecUnary) {
      os << decl << " _ZGV" << isa << "N" << wn << "v_" << f << "(" << l.mm << ");\n";
      os << decl << " Sleef_" << f << sleef << "(" << l.mm << ");\n";
    }
  }
  os << "#ifdef __cplusplus\n}\n#endif\n";
  for (const Lanes& l : kLanes) {
    const std::string p = "static inline " + l.attr + " " + l.t + " " + l.t + "_";
    const std::string v = l.t, vi = l.t + "i";
    os << "/* " << l.w
       << " lanes: broadcast, select (m ? a : b lane by lane), |x| (the sign bit cleared), "
          "functions. */\n";
    os << p << "set1(double x) {\n  const " << v << " r = {x";
    for (int k = 1; k < l.w; ++k) os << ", x";
    os << "};\n  return r;\n}\n";
    os << p << "sel(" << vi << " m, " << v << " a, " << v << " b) {\n"
       << "  return (" << v << ")(((" << vi << ")a & m) | ((" << vi << ")b & ~m));\n}\n";
    // |x| by clearing the sign bit: one instruction (the comparisons that read it do not
    // distinguish -0 from +0, nor the sign of a NaN).
    os << p << "abs(" << v << " x) {\n  return (" << v << ")((" << vi << ")x & ~(" << vi << ")" << v
       << "_set1(-0.0));\n}\n";
    os << p << "sqrt(" << v << " x) { return (" << v << ")" << l.sqrt << "((" << l.mm << ")x); }\n";
    os << p << "pow(" << v << " x, " << v << " y) {\n  return (" << v << ")" << l.f << "2(pow)(("
       << l.mm << ")x, (" << l.mm << ")y);\n}\n";
    for (const char* f : kVecUnary)
      os << p << f << "(" << v << " x) { return (" << v << ")" << l.f << "(" << f << ")((" << l.mm
         << ")x); }\n";
  }
  os << "static inline int ppfxt_eta_best_isa(void) {\n"
     << "  __builtin_cpu_init();\n"
     << "  if (__builtin_cpu_supports(\"avx512f\")) return PPFXT_ISA_AVX512;\n"
     << "  if (__builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\"))\n"
     << "    return PPFXT_ISA_AVX2;\n"
     << "  return PPFXT_ISA_SCALAR;\n}\n"
     << "#else\n"
     << "static inline int ppfxt_eta_best_isa(void) { return PPFXT_ISA_SCALAR; }\n"
     << "#endif\n#endif\n\n";
  return os.str();
}

// The batch entry points of one kernel: the lane function for 4 and 8 lanes (the kernel's hot
// path over SIMD lanes, with the clean mask of kSimdHead), the block loops, the per-point scalar
// call, and _n_isa / _n.
std::string batch_functions(const Style& st, UbfVariant u, PfVariant v, bool as_printed) {
  const bool c = st.c();
  const std::string ubfn(lemmas::ubf_name(u));
  const std::string pfn = pf_suffix(v, as_printed);
  const std::string name = (c ? "ppfxt_eta_" : "eta_") + ubfn + "_" + pfn;
  const std::string ppre = c ? "ppfxt_pf_" : "pf_";
  const std::string upre = c ? "ppfxt_ubf_" : "ubf_";
  const std::string pfa = c ? "const ppfxt_pf_params *pf" : "const ppfxt_pf_params& pf";
  const std::string ubfa = c ? "const ppfxt_ubf_params *ubf" : "const ppfxt_ubf_params& ubf";
  const std::string nx = st.nx();
  const std::string pre = st.pre();
  const std::string size = st.size_type();
  const std::string arrays =
      "const double *t, const double *e1, double *z1, double *eta1,\n"
      "    double *eta2, int *code";
  std::ostringstream os;

  // One point by the scalar kernel; out of line, so that it is the includer's scalar code.
  os << "/* Point i of a batch by the scalar " << name << ": 1 when its code is 0. */\n"
     << (c ? "static __attribute__((noinline, unused)) int " : "[[gnu::noinline]] inline int ")
     << name << "_point(" << pfa << ", " << ubfa << ", " << size << " i,\n    " << arrays << ")"
     << nx << " {\n"
     << "  " << (c ? "ppfxt_eta o;\n" : "EtaOut o{};\n") << "  const int rc = " << name
     << "(pf, ubf, t[i], e1[i], " << (c ? "&o" : "o") << ");\n"
     << "  code[i] = rc;\n"
     << "  if (rc != PPFXT_OK) return 0;\n"
     << "  z1[i] = o.z1;\n  eta1[i] = o.eta1;\n  eta2[i] = o.eta2;\n  return 1;\n}\n\n";

  os << "#ifdef PPFXT_ETA_SIMD_X86\n";
  for (const Lanes& l : kLanes) {
    const std::string vt = l.t, vi = l.t + "i", w = std::to_string(l.w);
    std::map<std::string, std::string> sym;
    for (const Parameter& f : kPfParameters) sym[std::string(f.name)] = "p_" + std::string(f.name);
    for (const Parameter& f : kUbfParameters) sym[std::string(f.name)] = "p_" + std::string(f.name);
    for (const char* f : {"t", "e1", "tau", "sl", "su", "Kl", "Ku", "dKl", "dKu"}) sym[f] = f;
    CsePrinter pp(sym, vt + "_", vt, "");
    pp.add_output("Kl", pf_stable(v, PfSide::lower, as_printed));
    pp.add_output("dKl", pf_stable_dt(v, PfSide::lower, as_printed));
    pp.add_output("Ku", pf_stable(v, PfSide::upper, as_printed));
    pp.add_output("dKu", pf_stable_dt(v, PfSide::upper, as_printed));
    CsePrinter up(sym, vt + "_", vt, "");
    ubf_outputs(up, u);
    const std::string pf_body = pp.str("    "), ubf_body = up.str("    ");
    const std::string body = pf_body + ubf_body;
    std::ostringstream params;
    for (const Parameter& f : kPfParameters) {
      const std::string n(f.name);
      const bool always = n == "Ts" || n == "einf_l" || n == "einf_u";
      if (n == "e0") {  // per lane where e0p is set: a campaign's runs have their own e1(0)
        params << "  " << vt << " p_e0 = " << vt << "_set1(" << st.pf << "e0);\n"
               << "  if (e0p) __builtin_memcpy(&p_e0, e0p, sizeof p_e0);\n";
      } else if (always || uses_identifier(body, "p_" + n))
        params << "  const " << vt << " p_" << n << " = " << vt << "_set1(" << st.pf << n << ");\n";
    }
    for (const Parameter& f : kUbfParameters) {
      const std::string n(f.name);
      if (uses_identifier(body, "p_" + n))
        params << "  const " << vt << " p_" << n << " = " << vt << "_set1(" << st.ubf << n
               << ");\n";
    }
    const std::string z = vt + "_set1(0.0)";
    const std::string lane_args =
        ",\n    const double *e0p, const double *tp, const double *e1p, double *z1p, double "
        "*eta1p,\n    double *eta2p, long long *cleanp";
    os << "/* Lanes [0, " << w << ") of " << name << " (the hot path) in " << l.w
       << "-lane SIMD, lane k with e0 = e0p[k] in place of pf's e0 where e0p is\n * not null; "
          "clean[k] != 0 where lane k's result is returned with code 0, and where outp is\n * "
          "not null, outp[k] != 0 where lane k's code is PPFXT_OUTSIDE_FUNNEL (kSimdHead above\n"
          " * PPFXT_ISA_SCALAR). Returns the same as bits: bit k clean[k] != 0, bit "
       << w << " + k outp[k] != 0. */\n"
       << pre << l.attr << " int " << name << "_v" << w << "o(" << pfa << ", " << ubfa << lane_args
       << ",\n    long long *outp)" << nx << " {\n"
       << "  int bits;\n"
       << "  " << vt << " t, e1, Kl, dKl, Ku, dKu, sl, su, z1, eta1, eta2, gl, gu = " << vt
       << "_set1(1.0);\n"
       << "  __builtin_memcpy(&t, tp, sizeof t);\n"
       << "  __builtin_memcpy(&e1, e1p, sizeof e1);\n"
       << (u == UbfVariant::ppc ? "  (void)ubf;\n" : "") << params.str() << "  const " << vi
       << " before = (" << vi << ")(t < p_Ts);\n"
       << "  const " << vi << " finite = (" << vi << ")(t > " << z << ") & (" << vi << ")(t < "
       << vt << "_set1(HUGE_VAL)) &\n      (" << vi << ")(e1 > " << vt << "_set1(-HUGE_VAL)) & ("
       << vi << ")(e1 < " << vt
       << "_set1(HUGE_VAL));\n"
       // Lanes whose values are never used get arguments that keep the vector functions off
       // their special-case paths (libmvec calls the scalar function lane by lane there).
       << "  /* t >= Ts (or NaN): K is K_inf, the PF layer's value unused; t = 0 keeps its vector "
          "functions\n   * off their slow special cases. */\n"
       << "  t = " << vt << "_sel(before, t, " << z << ");\n"
       << "  {\n    const " << vt << " tau = p_Ts - t;\n"
       << pf_body << "  }\n"
       << "  Kl = " << vt << "_sel(before, Kl, -p_einf_l);\n"
       << "  dKl = " << vt << "_sel(before, dKl, " << z << ");\n"
       << "  Ku = " << vt << "_sel(before, Ku, p_einf_u);\n"
       << "  dKu = " << vt << "_sel(before, dKu, " << z << ");\n"
       << "  sl = e1 - Kl;\n"
       << "  su = Ku - e1;\n"
       << "  const " << vt << " size = " << vt << "_abs(p_e0) + " << st.pf << "delta_l + " << st.pf
       << "delta_u + " << st.pf << "einf_l +\n    " << st.pf << "einf_u;\n"
       << "  const " << vt << " edge = (" << vt << "_abs(Kl) + " << vt << "_abs(Ku) + size) * "
       << "PPFXT_BATCH_EDGE;\n"
       << "  const " << vi << " inside = (" << vi << ")(sl > edge) & (" << vi << ")(su > edge);\n"
       << "  const " << vi << " outside = (" << vi << ")(Ku - Kl > edge) & ((" << vi
       << ")(sl < -edge) | (" << vi << ")(su < -edge));\n"
       << "  /* Lanes not inside by the edge go to the scalar kernel or take PPFXT_OUTSIDE_FUNNEL: "
          "s = 1\n   * keeps the UBF layer's vector functions off their slow special cases "
          "there. */\n"
       << "  sl = " << vt << "_sel(inside, sl, " << vt << "_set1(1.0));\n"
       << "  su = " << vt << "_sel(inside, su, " << vt << "_set1(1.0));\n"
       << "  {\n"
       << ubf_body << "  }\n"
       << "  {\n"
       << "    const " << vt << " tiny = " << vt << "_set1(PPFXT_TINY * PPFXT_BATCH_GUARD);\n"
       << "    const " << vt << " big = " << vt << "_set1(PPFXT_DBL_MAX / PPFXT_BATCH_GUARD);\n"
       << "    const " << vi << " dk = ~before | ((" << vi << ")(" << vt << "_abs(dKl) >= tiny) & ("
       << vi << ")(" << vt << "_abs(dKu) >= tiny));\n"
       << "    " << vi << " ok = finite & inside & dk;\n";
    if (u == UbfVariant::ppc) {
      os << "    ok &= (" << vi << ")(gl >= tiny) & (" << vi << ")(gl <= " << vt
         << "_set1(PPFXT_HUGE / PPFXT_BATCH_GUARD));\n"
         << "    (void)gu;\n";
    } else {
      os << "    ok &= (" << vi << ")(gl >= tiny) & (" << vi << ")(gu >= tiny);\n";
    }
    os << "    ok &= (" << vi << ")(" << vt << "_abs(z1) <= big) & (" << vi << ")(" << vt
       << "_abs(eta1) <= big) & (" << vi << ")(" << vt << "_abs(eta2) <= big);\n"
       << "    __builtin_memcpy(cleanp, &ok, sizeof ok);\n"
       << "    bits = " << l.mask_pre << "ok" << l.mask_post << ";\n"
       << "    if (outp) {\n"
       << "      const " << vi << " out = finite & outside;\n"
       << "      __builtin_memcpy(outp, &out, sizeof out);\n"
       << "      bits |= " << l.mask_pre << "out" << l.mask_post << " << " << w << ";\n"
       << "    }\n"
       << "  }\n"
       << "  __builtin_memcpy(z1p, &z1, sizeof z1);\n"
       << "  __builtin_memcpy(eta1p, &eta1, sizeof eta1);\n"
       << "  __builtin_memcpy(eta2p, &eta2, sizeof eta2);\n"
       << "  return bits;\n"
       << "}\n\n";
    os << "/* " << name << "_v" << w << "o with outp null: no outside-the-funnel marks. */\n"
       << pre << l.attr << " void " << name << "_v" << w << "(" << pfa << ", " << ubfa << lane_args
       << ")" << nx << " {\n"
       << "  (void)" << name << "_v" << w << "o(pf, ubf, e0p, tp, e1p, z1p, eta1p, eta2p, cleanp, "
       << "(long long *)0);\n}\n\n";
    os << "/* The whole blocks of " << w << " points of a batch; returns the points done, adds "
       << "the code 0 ones to *ok. */\n"
       << pre << l.attr << " " << size << " " << name << "_blocks" << w << "(" << pfa << ", "
       << ubfa << ", " << size << " n,\n    " << arrays << ", " << size << " *ok)" << nx
       << " {\n"
       // Local copies of the parameters: the stores into the outputs cannot alias them, so what
       // reads parameters only (coth's expm1(-2 b)) is computed once, outside the loop.
       << "  const ppfxt_pf_params pf_copy = " << (c ? "*" : "") << "pf;\n"
       << "  const ppfxt_ubf_params ubf_copy = " << (c ? "*" : "") << "ubf;\n"
       << "  " << size << " i = 0;\n"
       << "  for (; i + " << w << " <= n; i += " << w << ") {\n"
       << "    double zv[" << w << "], e1v[" << w << "], e2v[" << w << "];\n"
       << "    long long clean[" << w << "], out[" << w << "];\n"
       << "    int k;\n"
       << "    const int bits = " << name << "_v" << w << "o(" << (c ? "&" : "") << "pf_copy, "
       << (c ? "&" : "") << "ubf_copy, (const double *)0, t + i,\n        e1 + i, zv, e1v, e2v, "
       << "clean, out);\n"
       << "    if ((bits & " << ((1 << l.w) - 1) << ") == " << ((1 << l.w) - 1)
       << ") { /* every lane code 0: whole vectors stored */\n"
       << "      __builtin_memcpy(z1 + i, zv, sizeof zv);\n"
       << "      __builtin_memcpy(eta1 + i, e1v, sizeof e1v);\n"
       << "      __builtin_memcpy(eta2 + i, e2v, sizeof e2v);\n"
       << "      for (k = 0; k < " << w << "; ++k) code[i + k] = PPFXT_OK;\n"
       << "      *ok += " << w << ";\n"
       << "      continue;\n"
       << "    }\n"
       << "    for (k = 0; k < " << w << "; ++k) {\n"
       << "      if (bits >> k & 1) {\n"
       << "        z1[i + k] = zv[k];\n        eta1[i + k] = e1v[k];\n"
       << "        eta2[i + k] = e2v[k];\n        code[i + k] = PPFXT_OK;\n"
       << "        ++*ok;\n"
       << "      } else if (bits >> (" << w << " + k) & 1) {\n"
       << "        code[i + k] = PPFXT_OUTSIDE_FUNNEL;\n"
       << "      } else {\n"
       << "        *ok += " << name << "_point(pf, ubf, i + k, t, e1, z1, eta1, eta2, code);\n"
       << "      }\n    }\n  }\n  return i;\n}\n\n";
  }
  os << "#endif\n\n";

  os << "/* " << name << " at n points with the instruction set isa (PPFXT_ISA_SCALAR, _AVX2, "
     << "_AVX512;\n * supported by the processor): the number of points with code 0. */\n"
     << pre << size << " " << name << "_n_isa(int isa, " << pfa << ", " << ubfa << ",\n    " << size
     << " n, " << arrays << ")" << nx << " {\n"
     << "  " << size << " i = 0, ok = 0;\n"
     << "  if (" << ppre << pfn << "_invalid(pf) || " << upre << ubfn << "_invalid(ubf)) {\n"
     << "    for (; i < n; ++i) code[i] = PPFXT_INVALID_PARAMETER;\n"
     << "    return 0;\n  }\n"
     << "#ifdef PPFXT_ETA_SIMD_X86\n"
     << "  if (" << ppre << pfn << "_in_box(pf) && " << upre << ubfn << "_in_box(ubf)) {\n"
     << "    if (isa == PPFXT_ISA_AVX512)\n"
     << "      i = " << name << "_blocks8(pf, ubf, n, t, e1, z1, eta1, eta2, code, &ok);\n"
     << "    else if (isa == PPFXT_ISA_AVX2)\n"
     << "      i = " << name << "_blocks4(pf, ubf, n, t, e1, z1, eta1, eta2, code, &ok);\n"
     << "  }\n"
     << "#else\n  (void)isa;\n#endif\n"
     << "  for (; i < n; ++i) ok += " << name
     << "_point(pf, ubf, i, t, e1, z1, eta1, eta2, code);\n"
     << "  return ok;\n}\n\n"
     << "/* " << name << " at n points (the instruction set of ppfxt_eta_best_isa()). */\n"
     << pre << size << " " << name << "_n(" << pfa << ", " << ubfa << ", " << size << " n,\n    "
     << arrays << ")" << nx << " {\n"
     << "  return " << name
     << "_n_isa(ppfxt_eta_best_isa(), pf, ubf, n, t, e1, z1, eta1, eta2, "
        "code);\n}\n\n";
  return os.str();
}

}  // namespace ppfxt::symbolic::codegen_batch
