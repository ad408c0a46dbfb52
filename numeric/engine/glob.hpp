// Shell-style wildcard matching of claim ids (`--only` of ppfxt verify and certify), as POSIX
// fnmatch(3) without flags in the C locale, on bytes:
//   *        any run of characters, also empty;
//   ?        exactly one character;
//   [abc]    one of the listed characters; [a-z] a range (byte order, lo <= c <= hi);
//   [!x] [^x] one character not listed; ']' first in the set is a literal ']', '-' first or last
//            a literal '-';
//   \c       the character c itself (\*, \?, \[, \\).
// A '[' without its closing ']' is the literal character '['. No character classes ([:alpha:])
// and no brace lists ({a,b}): the claim ids are lower-case words, digits, '.' and '_'.
// The whole text must match (not a substring). Never throws.
#pragma once

#include <cstddef>
#include <string_view>

namespace ppfxt::numeric {

namespace glob_detail {

/// One pattern element at `p` (not '*'): whether it matches `c`, and where the next one starts.
struct Element {
  bool matches = false;
  std::size_t next = 0;
};

inline Element match_element(std::string_view pat, std::size_t p, char c) {
  const auto uc = static_cast<unsigned char>(c);
  if (pat[p] == '?') return {true, p + 1};
  if (pat[p] == '\\' && p + 1 < pat.size()) return {pat[p + 1] == c, p + 2};
  if (pat[p] == '[') {
    std::size_t i = p + 1;
    const bool negate = i < pat.size() && (pat[i] == '!' || pat[i] == '^');
    if (negate) ++i;
    bool found = false;
    bool first = true;
    while (i < pat.size() && (first || pat[i] != ']')) {
      first = false;
      unsigned char lo = static_cast<unsigned char>(pat[i]);
      if (pat[i] == '\\' && i + 1 < pat.size()) lo = static_cast<unsigned char>(pat[++i]);
      ++i;
      unsigned char hi = lo;
      if (i + 1 < pat.size() && pat[i] == '-' && pat[i + 1] != ']') {
        ++i;
        hi = static_cast<unsigned char>(pat[i]);
        if (pat[i] == '\\' && i + 1 < pat.size()) hi = static_cast<unsigned char>(pat[++i]);
        ++i;
      }
      if (lo <= uc && uc <= hi) found = true;
    }
    if (i < pat.size()) return {found != negate, i + 1};  // pat[i] == ']' closes the set
    return {c == '[', p + 1};                             // unterminated: a literal '['
  }
  return {pat[p] == c, p + 1};
}

}  // namespace glob_detail

/// True when `text` as a whole matches the shell wildcard `pattern` (see the header comment).
inline bool glob_match(std::string_view pattern, std::string_view text) noexcept {
  // Classic one-star backtracking: on a mismatch, the last '*' absorbs one more character.
  // Linear in |text| per star position, O(|pattern| |text|) at worst.
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
      continue;
    }
    if (p < pattern.size()) {
      const auto e = glob_detail::match_element(pattern, p, text[t]);
      if (e.matches) {
        p = e.next;
        ++t;
        continue;
      }
    }
    if (star == std::string_view::npos) return false;
    p = star + 1;
    t = ++mark;
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

}  // namespace ppfxt::numeric
