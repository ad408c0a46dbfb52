// lemmas/enum_names.hpp: a table read both ways, an unknown name refused, a value without a row
// a broken invariant; and the tables of the paper's enumerations name every value once.
#include "lemmas/enum_names.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "lemmas/barrier_function.hpp"
#include "lemmas/performance_function.hpp"

namespace ppfxt::lemmas {
namespace {

enum class Colour { red, green, blue };
constexpr EnumName<Colour> kTwoColours[] = {{Colour::red, "red"}, {Colour::green, "green"}};

TEST(EnumNames, ReadBothWays) {
  EXPECT_EQ(name_of(kTwoColours, Colour::green), "green");
  EXPECT_EQ(value_of(kTwoColours, "red"), Colour::red);
  static_assert(name_of(kTwoColours, Colour::red) == "red", "usable in constant expressions");
}

TEST(EnumNames, UnknownNameIsNothing) {
  EXPECT_FALSE(value_of(kTwoColours, "Red").has_value());
  EXPECT_FALSE(value_of(kTwoColours, "").has_value());
}

TEST(EnumNames, ValueWithoutARowIsABrokenInvariant) {
  EXPECT_THROW(name_of(kTwoColours, Colour::blue), std::logic_error);
}

template <class E, std::size_t N>
void expect_one_name_per_value(const EnumName<E> (&table)[N], int values) {
  std::set<std::string> names;
  std::set<int> seen;
  for (const auto& row : table) {
    names.insert(std::string(row.name));
    seen.insert(static_cast<int>(row.value));
  }
  EXPECT_EQ(static_cast<int>(names.size()), values);
  EXPECT_EQ(static_cast<int>(seen.size()), values);
  for (int v = 0; v < values; ++v) EXPECT_EQ(name_of(table, static_cast<E>(v)), table[v].name);
}

TEST(EnumNames, ThePapersFunctionsNameEveryValueOnce) {
  expect_one_name_per_value(kPfNames, 4);
  expect_one_name_per_value(kUbfNames, 3);
  EXPECT_EQ(pf_name(PfVariant::coth), "coth");
  EXPECT_EQ(ubf_name(UbfVariant::ppc), "ppc");
}

}  // namespace
}  // namespace ppfxt::lemmas
