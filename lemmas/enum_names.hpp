// The names of an enumeration, written once as a table of (value, name) pairs and read both
// ways: name_of for printing, value_of for reading a name back (a flag, a file's field).
// Preconditions: every value has one row. name_of throws std::logic_error for a value without a
// row (a table left behind when the enumeration grew); value_of returns nothing for an unknown
// name, so that the reader can name the field and the names it takes.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace ppfxt::lemmas {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
constexpr std::string_view name_of(const EnumName<E> (&table)[N], E value) {
  for (const EnumName<E>& row : table) {
    if (row.value == value) return row.name;
  }
  throw std::logic_error("an enumeration value without a name in its table");
}

template <class E, std::size_t N>
constexpr std::optional<E> value_of(const EnumName<E> (&table)[N], std::string_view name) {
  for (const EnumName<E>& row : table) {
    if (row.name == name) return row.value;
  }
  return std::nullopt;
}

}  // namespace ppfxt::lemmas
