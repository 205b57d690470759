// Names of a small closed enum's values, in one table of rows per enum, so that a value's
// name, a name's value and the list of names an error message offers cannot disagree.
#pragma once

#include <array>
#include <cstddef>
#include <string>

namespace vp {

template <class E>
struct NamedValue {
  E value;
  const char* name;
};

template <class E, std::size_t N>
const char* name_of(const std::array<NamedValue<E>, N>& table, E value) {
  for (const NamedValue<E>& row : table)
    if (row.value == value) return row.name;
  return "?";
}

// The row named `name`, or nullptr.
template <class E, std::size_t N>
const NamedValue<E>* find_named(const std::array<NamedValue<E>, N>& table, const std::string& name) {
  for (const NamedValue<E>& row : table)
    if (name == row.name) return &row;
  return nullptr;
}

// "a, b, c": the names in the table's order, for a message that lists what is allowed.
template <class E, std::size_t N>
std::string names_list(const std::array<NamedValue<E>, N>& table) {
  std::string text;
  for (const NamedValue<E>& row : table) text += (text.empty() ? "" : ", ") + std::string(row.name);
  return text;
}

}  // namespace vp
