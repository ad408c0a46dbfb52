// The parameters of the performance functions (21)-(28) and of the barrier functions (29), (30)
// (ppc reads none), listed once. Every place that names them is generated from the two lists
// below or checked against them at build time:
//   - the C++ structs PfParams<T>, UbfParams<T> (fields declared by the lists, in list order),
//   - the C structs ppfxt_pf_params, ppfxt_ubf_params of the generated header (docs/design.md
//     section 9: the order is the public ABI; symbolic/codegen.cpp prints them from the lists),
//     and pf_layout_matches / ubf_layout_matches, which compare a struct with the C++ one,
//   - the GiNaC symbols of symbolic/derivation.hpp and the fields the generated kernels check,
//   - the flags of `ppfxt eta` (app/cmd_eta.cpp) and the keys of the scenario tables [funnel],
//     [law] (numeric/control/scenario.cpp), with their constraint texts.
// Columns: C field name (also the GiNaC symbol), command-line flag, TOML key ("" = not a key:
// e1(0) is x1(0) - x1d(0) in a scenario), the paper's symbol, unit, the constraint (finite,
// positive, a positive ratio of odd integers), which variants read it, the paper's equation,
// and what it is. No preconditions, throws nothing.
#pragma once

#include <array>
#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>

namespace ppfxt::lemmas {

// clang-format off
//X(name,    flag,        TOML key,  symbol,      unit,    rule,      read by,                  equation,    meaning)
#define PPFXT_PF_PARAMETERS(X)                                                                                                              \
  X(e0,      "--e0",      "",        "e1(0)",     "rad",   finite,    every_pf,                 "(21)",      "initial tracking error")      \
  X(delta_l, "--delta-l", "delta_l", "Delta",     "rad",   positive,  every_pf,                 "(21)",      "lower initial margin")        \
  X(delta_u, "--delta-u", "delta_u", "Delta_bar", "rad",   positive,  every_pf,                 "(22)",      "upper initial margin")        \
  X(einf_l,  "--einf-l",  "einf_l",  "e_inf",     "rad",   positive,  every_pf,                 "(21)",      "lower steady-state bound")    \
  X(einf_u,  "--einf-u",  "einf_u",  "ebar_inf",  "rad",   positive,  every_pf,                 "(22)",      "upper steady-state bound")    \
  X(Ts,      "--Ts",      "Ts",      "Ts",        "s",     positive,  every_pf,                 "(21)",      "prescribed settling time")    \
  X(a_l,     "--a-l",     "a_l",     "a_l",       "1",     positive,  shaped_pf,                "(23)-(28)", "time scale of the lower PF")  \
  X(b_l,     "--b-l",     "b_l",     "b_l",       "1",     positive,  shaped_pf,                "(23)-(28)", "offset of the lower PF")      \
  X(a_u,     "--a-u",     "a_u",     "a_u",       "1",     positive,  shaped_pf_but_printed_28, "(23)-(28)", "time scale of the upper PF")  \
  X(b_u,     "--b-u",     "b_u",     "b_u",       "1",     positive,  shaped_pf,                "(23)-(28)", "offset of the upper PF")

#define PPFXT_UBF_PARAMETERS(X)                                                                                                             \
  X(c1,      "--c1",      "c1",      "c1",        "rad^m", positive,  ubf29_30,                 "(29)",      "weight of the lower barrier") \
  X(c2,      "--c2",      "c2",      "c2",        "rad^n", positive,  ubf29_30,                 "(29)",      "weight of the upper barrier") \
  X(m,       "--m",       "m",       "m",         "1",     odd_ratio, ubf29_30,                 "(29)",      "lower exponent")              \
  X(n,       "--n",       "n",       "n",         "1",     odd_ratio, ubf29_30,                 "(29)",      "upper exponent")
// clang-format on

/// What a parameter must be. odd_ratio: m = m2/m1 > 0 with m1, m2 odd (the paper's odd-rational
/// powers); a double cannot show that, so the generated kernels check only > 0.
enum class Rule { finite, positive, odd_ratio };

/// Which variants read a parameter; the others ignore its value.
enum class ReadBy {
  every_pf,                  ///< every PF (21)-(28)
  shaped_pf,                 ///< sech, csch, coth (23)-(28), not exp
  shaped_pf_but_printed_28,  ///< as shaped_pf, but not the printed (28), which reads a_l instead
  ubf29_30,                  ///< the barriers (29), (30), not ppc
};

/// One row of a list.
struct Parameter {
  std::string_view name;      ///< C field and GiNaC symbol
  std::string_view flag;      ///< `ppfxt eta` option
  std::string_view toml_key;  ///< scenario key, "" if none
  std::string_view symbol;    ///< the paper's name
  std::string_view unit;
  Rule rule;
  ReadBy read_by;
  std::string_view equation;
  std::string_view meaning;
};

#define PPFXT_PARAMETER_ROW(name, flag, key, symbol, unit, rule, read_by, eq, meaning) \
  Parameter{#name, flag, key, symbol, unit, Rule::rule, ReadBy::read_by, eq, meaning},

inline constexpr std::array kPfParameters{PPFXT_PF_PARAMETERS(PPFXT_PARAMETER_ROW)};
inline constexpr std::array kUbfParameters{PPFXT_UBF_PARAMETERS(PPFXT_PARAMETER_ROW)};

#undef PPFXT_PARAMETER_ROW

#define PPFXT_DECLARE_FIELD(name, ...) T name;

/// Parameters of (21)-(28), one field per row of PPFXT_PF_PARAMETERS (names and units there).
template <class T>
struct PfParams {
  PPFXT_PF_PARAMETERS(PPFXT_DECLARE_FIELD)
};

/// Parameters of (29)/(30) (ignored by ppc), one field per row of PPFXT_UBF_PARAMETERS.
template <class T>
struct UbfParams {
  PPFXT_UBF_PARAMETERS(PPFXT_DECLARE_FIELD)
};

#undef PPFXT_DECLARE_FIELD

#define PPFXT_MEMBER_OF(name, ...) &S::name,

/// Pointers to the fields of any struct S with the PF (UBF) fields, in list order: S may be
/// PfParams<T>, the generated ppfxt_pf_params or symbolic::Symbols. Does not compile when S
/// lacks a field.
template <class S>
constexpr auto pf_members() {
  return std::array{PPFXT_PF_PARAMETERS(PPFXT_MEMBER_OF)};
}
template <class S>
constexpr auto ubf_members() {
  return std::array{PPFXT_UBF_PARAMETERS(PPFXT_MEMBER_OF)};
}

#undef PPFXT_MEMBER_OF

#define PPFXT_SAME_OFFSET(name, ...) &&offsetof(C, name) == offsetof(Ref, name)

/// True when the struct C (the generated ppfxt_pf_params) has exactly the fields of PfParams
/// <double> at the same offsets: the C API and the C++ struct cannot drift apart.
template <class C>
constexpr bool pf_layout_matches() {
  using Ref = PfParams<double>;
  return sizeof(C) == sizeof(Ref) PPFXT_PF_PARAMETERS(PPFXT_SAME_OFFSET);
}
template <class C>
constexpr bool ubf_layout_matches() {
  using Ref = UbfParams<double>;
  return sizeof(C) == sizeof(Ref) PPFXT_UBF_PARAMETERS(PPFXT_SAME_OFFSET);
}

#undef PPFXT_SAME_OFFSET

/// A new To whose field to_m[i] is the field from_m[i] of `from`, for every i.
template <class To, class From, class ToMembers, class FromMembers>
To copy_fields(const From& from, const ToMembers& to_m, const FromMembers& from_m) {
  To to{};
  for (std::size_t i = 0; i < to_m.size(); ++i) to.*to_m[i] = from.*from_m[i];
  return to;
}

/// Copies field by field between two structs with the PF (UBF) fields.
template <class To, class From>
To pf_convert(const From& from) {
  return copy_fields<To>(from, pf_members<To>(), pf_members<From>());
}
template <class To, class From>
To ubf_convert(const From& from) {
  return copy_fields<To>(from, ubf_members<To>(), ubf_members<From>());
}

/// "Delta > 0", "e1(0) finite", "m = m2/m1 > 0, m1 and m2 odd".
inline std::string rule_text(const Parameter& p) {
  const std::string s(p.symbol);
  switch (p.rule) {
    case Rule::finite:
      return s + " finite";
    case Rule::positive:
      return s + " > 0";
    case Rule::odd_ratio:
      return s + " = " + s + "2/" + s + "1 > 0, " + s + "1 and " + s + "2 odd";
  }
  return s;
}

/// "Delta > 0 per (21)": the constraint with the paper's equation.
inline std::string requirement(const Parameter& p) {
  return rule_text(p) + " per " + std::string(p.equation);
}

/// The PFs or barriers that ignore the parameter, "" if none ("exp", "exp and the printed (28)").
inline std::string_view ignored_by(const Parameter& p) {
  // Indexed by ReadBy, in its order.
  constexpr std::string_view kIgnoredBy[] = {"", "exp", "exp and the printed (28)", "ppc"};
  static_assert(std::size(kIgnoredBy) == static_cast<std::size_t>(ReadBy::ubf29_30) + 1);
  return kIgnoredBy[static_cast<std::size_t>(p.read_by)];
}

}  // namespace ppfxt::lemmas
