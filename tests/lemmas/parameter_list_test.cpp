// Tests of lemmas/parameter_list.hpp: the lists give the public C API's field order (docs/design.md
// section 9), the generated structs match the C++ ones field by field (and a struct that
// differs is caught), the conversion copies every field, and which variants read which field.
#include "lemmas/parameter_list.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"
#include "ppfxt/generated/eta_kernels.hpp"

namespace ppfxt::lemmas {
namespace {

template <std::size_t N>
std::vector<std::string> names(const std::array<Parameter, N>& list) {
  std::vector<std::string> v;
  for (const Parameter& p : list) v.emplace_back(p.name);
  return v;
}

TEST(ParameterList, FieldOrderIsThePublicCApi) {
  // docs/design.md section 9: the order of ppfxt_pf_params and ppfxt_ubf_params is the ABI of the
  // generated header; reordering the list would break every C caller.
  EXPECT_EQ(names(kPfParameters),
            (std::vector<std::string>{"e0", "delta_l", "delta_u", "einf_l", "einf_u", "Ts", "a_l",
                                      "b_l", "a_u", "b_u"}));
  EXPECT_EQ(names(kUbfParameters), (std::vector<std::string>{"c1", "c2", "m", "n"}));
}

// Structs with the PF (UBF) fields in another order, and one with a field more.
struct Swapped {
  double delta_l, e0, delta_u, einf_l, einf_u, Ts, a_l, b_l, a_u, b_u;
};
struct SwappedUbf {
  double c1, c2, n, m;
};
struct Longer {
  double c1, c2, m, n, extra;
};

TEST(ParameterList, GeneratedStructsMatchTheCppOnesAndADifferentOneIsCaught) {
  static_assert(pf_layout_matches<ppfxt_pf_params>());
  static_assert(ubf_layout_matches<ppfxt_ubf_params>());
  static_assert(!pf_layout_matches<Swapped>());
  static_assert(!ubf_layout_matches<SwappedUbf>());
  static_assert(!ubf_layout_matches<Longer>());
  EXPECT_TRUE(pf_layout_matches<ppfxt_pf_params>());
  EXPECT_FALSE(pf_layout_matches<Swapped>());
}

TEST(ParameterList, ConvertCopiesEveryField) {
  PfParams<double> p{};
  constexpr auto m = pf_members<PfParams<double>>();
  for (std::size_t i = 0; i < m.size(); ++i) p.*m[i] = 1.0 + static_cast<double>(i);
  const ppfxt_pf_params c = pf_convert<ppfxt_pf_params>(p);
  EXPECT_EQ(c.e0, 1.0);
  EXPECT_EQ(c.Ts, 6.0);
  EXPECT_EQ(c.b_u, 10.0);
  const PfParams<double> back = pf_convert<PfParams<double>>(c);
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(back.*m[i], p.*m[i]) << i;
  const UbfParams<double> u = ubf_convert<UbfParams<double>>(ppfxt_ubf_params{1, 2, 3, 5});
  EXPECT_EQ(u.c2, 2.0);
  EXPECT_EQ(u.n, 5.0);
}

TEST(ParameterList, NamesFlagsAndKeysAreUnique) {
  std::set<std::string_view> seen_names, flags, keys;
  auto check = [&](const Parameter& p) {
    EXPECT_TRUE(seen_names.insert(p.name).second) << p.name;
    EXPECT_TRUE(flags.insert(p.flag).second) << p.flag;
    if (!p.toml_key.empty()) {
      EXPECT_TRUE(keys.insert(p.toml_key).second) << p.toml_key;
    }
    EXPECT_EQ(p.flag.substr(0, 2), "--") << p.name;
    EXPECT_FALSE(p.equation.empty()) << p.name;
  };
  for (const Parameter& p : kPfParameters) check(p);
  for (const Parameter& p : kUbfParameters) check(p);
}

std::string read_fields(PfVariant v, bool as_printed) {
  std::string s;
  for (const Parameter& p : kPfParameters)
    if (pf_reads(p, v, as_printed)) s += std::string(s.empty() ? "" : " ") + std::string(p.name);
  return s;
}

TEST(ParameterList, WhichPfReadsWhichField) {
  // (21)/(22) read no a, b; (23)-(28) read both pairs; the printed (28) has a_l in K_3u.
  EXPECT_EQ(read_fields(PfVariant::exp, false), "e0 delta_l delta_u einf_l einf_u Ts");
  EXPECT_EQ(read_fields(PfVariant::sech, false),
            "e0 delta_l delta_u einf_l einf_u Ts a_l b_l a_u b_u");
  EXPECT_EQ(read_fields(PfVariant::coth, false), read_fields(PfVariant::sech, false));
  EXPECT_EQ(read_fields(PfVariant::coth, true), "e0 delta_l delta_u einf_l einf_u Ts a_l b_l b_u");
  for (const Parameter& p : kUbfParameters) {
    EXPECT_TRUE(ubf_reads(p, UbfVariant::ubf29));
    EXPECT_TRUE(ubf_reads(p, UbfVariant::ubf30));
    EXPECT_FALSE(ubf_reads(p, UbfVariant::ppc));
  }
}

TEST(ParameterList, RequirementTexts) {
  EXPECT_EQ(requirement(kPfParameters[1]), "Delta > 0 per (21)");
  EXPECT_EQ(requirement(kUbfParameters[2]), "m = m2/m1 > 0, m1 and m2 odd per (29)");
  EXPECT_EQ(ignored_by(kPfParameters[8]), "exp and the printed (28)");
}

}  // namespace
}  // namespace ppfxt::lemmas
