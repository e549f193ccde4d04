// SPDX-License-Identifier: MIT
#pragma once
/// A flag's (or a request's) value that names one entry of an enum's name table
/// (rotviz/text/name_table.hpp): --theme dark, --path cayley, path=cayley.

#include <optional>
#include <string>
#include <string_view>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/text/name_table.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {

/// The value `given` names in `table`, nullopt when nothing was given. Any other name is a
/// UsageError: `FLAG: unknown WHAT "NAME" (a or b)`.
template <class E, std::size_t N>
std::optional<E> named(const text::Named<E> (&table)[N], const std::optional<std::string>& given, std::string_view flag,
                       std::string_view what) {
  if (!given) return std::nullopt;
  if (const auto value = text::value_named(table, *given)) return value;
  throw UsageError(std::string(flag) + ": unknown " + std::string(what) + " \"" + text::printable(*given) + "\" (" +
                   text::names(table, ", ", " or ") + ")");
}

}  // namespace rotviz::app
