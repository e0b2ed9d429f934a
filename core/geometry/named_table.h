#pragma once
// The lists that define the product (hand-eye methods, galvo models, board kinds, setups, ...)
// are each one table of entries with a typed value and one name. Parsers, error messages, the
// CLI help and the GUI's choices are all built from the table, so a new entry is one line.
// An entry is any struct with `value` (an enum) and `name` (const char*).
#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

// Marks a label for Qt's lupdate without depending on Qt (core has no Qt); the GUI translates
// it with QCoreApplication::translate(context, label).
#ifndef QT_TRANSLATE_NOOP
#define QT_TRANSLATE_NOOP(context, text) text
#endif

namespace stria {

// The plain entry: a value and its one name.
template <class E>
struct NamedValue {
  E value;
  const char* name;
};

// "a|b|c" (sep "|"), or "a, b or c" (sep ", ", last " or ").
template <class Table>
std::string tableNames(const Table& table, const char* sep = "|", const char* last = nullptr) {
  std::string out;
  const size_t n = std::size(table);
  size_t i = 0;
  for (const auto& e : table) {
    if (i > 0) out += (last && i + 1 == n) ? last : sep;
    out += e.name;
    ++i;
  }
  return out;
}

template <class Table, class E>
const char* tableName(const Table& table, E value) {
  for (const auto& e : table)
    if (e.value == value) return e.name;
  throw std::logic_error("value missing from its name table");
}

template <class Table, class E>
const auto& tableEntry(const Table& table, E value) {
  for (const auto& e : table)
    if (e.value == value) return e;
  throw std::logic_error("value missing from its name table");
}

// Case-insensitive, surrounding blanks ignored. Throws std::invalid_argument
// "<what> must be a, b or c (got 'x')".
template <class Table>
auto tableParse(const Table& table, const std::string& name, const std::string& what) {
  std::string s = name;
  s.erase(0, s.find_first_not_of(" \t\r\n"));
  s.erase(s.find_last_not_of(" \t\r\n") + 1);
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& e : table)
    if (s == e.name) return e.value;
  throw std::invalid_argument(what + " must be " + tableNames(table, ", ", " or ") + " (got '" +
                              name + "')");
}

}  // namespace stria
