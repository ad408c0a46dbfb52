// Tests of numeric/engine/glob.hpp: the claim-id wildcards of --only, first on the ids of the
// paper's claims, then against POSIX fnmatch(3) (glibc, C locale) as the independent reference over
// every pattern and text built from a small alphabet.
#include "numeric/engine/glob.hpp"

#include <fnmatch.h>

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace ppfxt::numeric {
namespace {

TEST(Glob, StarAndQuestionMark) {
  EXPECT_TRUE(glob_match("*", "anything"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("lemma8.*", "lemma8.sqrt_bound"));
  EXPECT_TRUE(glob_match("lemma?.bound", "lemma7.bound"));
  EXPECT_TRUE(glob_match("*.certified", "remark1.t1_lt_t2.certified"));
  EXPECT_FALSE(glob_match("lemma8.*", "lemma7.bound"));
  EXPECT_FALSE(glob_match("lemma?.bound", "lemma10.bound"));
  EXPECT_FALSE(glob_match("", "x"));
  EXPECT_TRUE(glob_match("", ""));
}

TEST(Glob, BracketExpressions) {
  for (const char* id : {"lemma5.x", "lemma6.y", "lemma7.bound", "lemma8.sqrt_bound"}) {
    EXPECT_TRUE(glob_match("lemma[5-8]*", id)) << id;
  }
  for (const char* id : {"lemma1.t1", "lemma4.tight", "lemma9.z", "remark1.t1_lt_t2"}) {
    EXPECT_FALSE(glob_match("lemma[5-8]*", id)) << id;
  }
  EXPECT_TRUE(glob_match("lemma[237].*", "lemma3.Ia_derivative"));
  EXPECT_FALSE(glob_match("lemma[237].*", "lemma4.tight"));
  EXPECT_TRUE(glob_match("lemma[!1-4]*", "lemma7.bound"));
  EXPECT_FALSE(glob_match("lemma[!1-4]*", "lemma2.x"));
  EXPECT_TRUE(glob_match("lemma[^1-4]*", "lemma7.bound"));
  EXPECT_TRUE(glob_match("a[]]b", "a]b"));   // ']' first is literal
  EXPECT_TRUE(glob_match("a[!]]b", "a-b"));  // and after '!'
  EXPECT_TRUE(glob_match("a[x-]b", "a-b"));  // '-' last is literal
  EXPECT_TRUE(glob_match("a[b", "a[b"));     // unterminated '[' is literal
  EXPECT_FALSE(glob_match("a[b", "ab"));
  EXPECT_TRUE(glob_match("a\\*b", "a*b"));  // escaped '*'
  EXPECT_FALSE(glob_match("a\\*b", "axb"));
  EXPECT_TRUE(glob_match("*[0-9]", "lemma8"));
  EXPECT_FALSE(glob_match("*[0-9]", "lemma8.x"));
}

/// Every string over `alphabet` of length <= max_len.
std::vector<std::string> all_strings(const std::string& alphabet, std::size_t max_len) {
  std::vector<std::string> out{""};
  std::vector<std::string> layer{""};
  for (std::size_t len = 1; len <= max_len; ++len) {
    std::vector<std::string> next;
    for (const auto& s : layer) {
      for (char c : alphabet) next.push_back(s + c);
    }
    out.insert(out.end(), next.begin(), next.end());
    layer = std::move(next);
  }
  return out;
}

TEST(Glob, AgreesWithFnmatch) {
  // Patterns over the special characters and two letters (length <= 4: 8^0 + ... + 8^4 = 4681
  // patterns), texts over the letters and the specials that can appear literally (length <= 4).
  const auto patterns = all_strings("ab*?[]!-", 4);
  const auto texts = all_strings("ab]-", 4);
  std::size_t compared = 0;
  for (const auto& pat : patterns) {
    for (const auto& text : texts) {
      const bool reference = ::fnmatch(pat.c_str(), text.c_str(), 0) == 0;
      ASSERT_EQ(glob_match(pat, text), reference)
          << "pattern '" << pat << "' text '" << text << "'";
      ++compared;
    }
  }
  EXPECT_EQ(compared, patterns.size() * texts.size());
}

TEST(Glob, EscapesAgreeWithFnmatch) {
  const auto patterns = all_strings("a*\\[]", 4);
  const auto texts = all_strings("a*\\[]", 3);
  for (const auto& pat : patterns) {
    if (!pat.empty() && pat.back() == '\\') continue;  // a trailing '\' is unspecified by POSIX
    for (const auto& text : texts) {
      const bool reference = ::fnmatch(pat.c_str(), text.c_str(), 0) == 0;
      ASSERT_EQ(glob_match(pat, text), reference)
          << "pattern '" << pat << "' text '" << text << "'";
    }
  }
}

}  // namespace
}  // namespace ppfxt::numeric
