// Lemma 6 (17): the three sides against the table; their order; equality at h = 1.
#include "lemmas/lemma6.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tests/lemmas/table.hpp"

namespace ppfxt::lemmas {
namespace {
using namespace test;  // tests/lemmas/table.hpp

/// double tolerance of (17): 2^-46 (64 ulp): a sum of at most 5 positive terms and one pow
/// whose exponent times log of the base is at most ~20.
inline constexpr double kLemma6Rel = 0x1.0p-46;

template <class T>
std::vector<T> chi_of(const nlohmann::json& r) {
  std::vector<T> out;
  for (const auto& c : r["chi"]) out.push_back(T(std::stod(c.get<std::string>())));
  return out;
}

TEST(Lemma6Table, SidesMatchTable) {
  for (const auto& r : table().at("lemma6")) {
    SCOPED_TRACE(r.dump());
    const auto cd = chi_of<double>(r);
    const auto cm = chi_of<mp50>(r);
    const double h = std::stod(r["h"].get<std::string>());
    const std::span<const double> sd(cd);
    const std::span<const mp50> sm(cm);
    EXPECT_TRUE(near_rel(lemma6_left(sd, h), r["left"], kLemma6Rel));
    EXPECT_TRUE(near_rel(lemma6_middle(sd, h), r["middle"], kLemma6Rel));
    EXPECT_TRUE(near_rel(lemma6_right(sd, h), r["right"], kLemma6Rel));
    EXPECT_TRUE(agrees_digits(lemma6_left(sm, mp50(h)), r["left"]));
    EXPECT_TRUE(agrees_digits(lemma6_middle(sm, mp50(h)), r["middle"]));
    EXPECT_TRUE(agrees_digits(lemma6_right(sm, mp50(h)), r["right"]));
  }
}

TEST(Lemma6Properties, OrderedAndEqualAtHOne) {
  for (const auto& r : table().at("lemma6")) {
    const mp50 l = ref(r["left"]), m = ref(r["middle"]), rt = ref(r["right"]);
    const mp50 slack = mp50("1e-50") * rt;
    EXPECT_LE(l, m + slack);
    EXPECT_LE(m, rt + slack);
    if (r["h"] == "1.0") {
      EXPECT_LT(abs(l - rt), slack * 1e5);
    }
  }
}

}  // namespace
}  // namespace ppfxt::lemmas
