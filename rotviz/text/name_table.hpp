// SPDX-License-Identifier: MIT
#pragma once
/// Enum ↔ name tables: each enum that a scene file, a flag or a request names has one table next
/// to it (kThemeNames beside Theme, …), and every reader and writer of those names goes through
/// it, so that a name is spelled once.

#include <optional>
#include <string>
#include <string_view>

namespace rotviz::text {

template <class E>
struct Named {
  std::string_view name;
  E value;
};

/// The value named `name` in `table`, or nullopt.
template <class E, std::size_t N>
constexpr std::optional<E> value_named(const Named<E> (&table)[N], std::string_view name) {
  for (const Named<E>& n : table)
    if (n.name == name) return n.value;
  return std::nullopt;
}

/// The name of `value` in `table` (the first, when several name it); empty when none does.
template <class E, std::size_t N>
constexpr std::string_view name_of(const Named<E> (&table)[N], E value) {
  for (const Named<E>& n : table)
    if (n.value == value) return n.name;
  return {};
}

/// The names in order, joined by `separator`, the last two by `last` ("light or dark";
/// "a, b, c" with last = ", ").
template <class E, std::size_t N>
std::string names(const Named<E> (&table)[N], std::string_view separator = ", ", std::string_view last = ", ") {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? last : separator;
    out += table[i].name;
  }
  return out;
}

}  // namespace rotviz::text
