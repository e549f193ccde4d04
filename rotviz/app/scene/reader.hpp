// SPDX-License-Identifier: MIT
#pragma once
/// Reads one TOML table of a scene with the checks every key needs: its type, its range, and
/// that no key is left that nobody asked for (a typo must not be silently ignored).
/// Messages read like a compiler's: `scene.toml:7: camera.azimuth: expected a number, got a string`.

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <utility>
#include <vector>

#include "rotviz/text/name_table.hpp"

namespace rotviz::app {

/// The largest angle a scene may give, in degrees: past it a double no longer holds the angle
/// modulo 360° (1e6° keeps ~10 significant digits of the turn); a larger one is a mistake.
inline constexpr double kMaxAngleDeg = 1e6;

class SceneReader {
 public:
  /// `prefix` is the dotted path of the table ("camera"; "" for the top level).
  SceneReader(const toml::table& table, std::string file, std::string prefix);

  bool has(std::string_view key) const { return table_.contains(key); }
  const toml::node* node(std::string_view key);

  std::optional<bool> boolean(std::string_view key);
  std::optional<double> number(std::string_view key, double lo, double hi);
  std::optional<int> integer(std::string_view key, int lo, int hi);
  /// Any TOML integer (64 bits), for a caller that checks the range itself.
  std::optional<std::int64_t> integer64(std::string_view key);
  std::optional<std::string> string(std::string_view key);
  /// A number of degrees, or a string with a unit ("100deg", "1.2rad"); at most kMaxAngleDeg in size.
  std::optional<double> angle_rad(std::string_view key);
  /// An array of exactly `count` numbers (flattening one level of nesting, for matrices).
  std::optional<std::vector<double>> numbers(std::string_view key, std::size_t count);
  /// An array of exactly `count` angles (numbers of degrees or strings with units); count 0: any
  /// number but none.
  std::optional<std::vector<double>> angles_rad(std::string_view key, std::size_t count);
  std::optional<Eigen::Vector3d> vector3(std::string_view key);
  /// Three numbers, each in [lo, hi].
  std::optional<Eigen::Vector3d> vector3(std::string_view key, double lo, double hi);
  /// A sub-table, read by its own SceneReader.
  std::optional<SceneReader> table(std::string_view key);
  /// An array of tables ([[key]]), each read by its own SceneReader as "key[i]", in order.
  std::optional<std::vector<SceneReader>> tables(std::string_view key);
  /// An array of strings.
  std::optional<std::vector<std::string>> strings(std::string_view key);

  /// One of the values of an enum's name table (rotviz/text/name_table.hpp), e.g. choice(key, render::figure::kThemeNames).
  template <class E, std::size_t N>
  std::optional<E> choice(std::string_view key, const text::Named<E> (&table)[N]) {
    const auto given = string(key);
    if (!given) return std::nullopt;
    if (const auto value = text::value_named(table, *given)) return value;
    fail(key, "unknown value \"" + *given + "\" (one of: " + text::names(table) + ")");
  }
  /// One of the named values, e.g. choice(key, {{"plain", VectorDecoration::plain}, …}).
  template <class T>
  std::optional<T> choice(std::string_view key, std::initializer_list<std::pair<const char*, T>> options) {
    const auto text = string(key);
    if (!text) return std::nullopt;
    std::string known;
    for (const auto& [name, value] : options) {
      if (*text == name) return value;
      known += (known.empty() ? "" : ", ") + std::string(name);
    }
    fail(key, "unknown value \"" + *text + "\" (one of: " + known + ")");
  }

  /// Fails on the first key of the table that no getter asked for.
  void finish() const;

  /// "file:line: prefix.key" for a key of this table (its own line when it exists).
  std::string where(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  const toml::node& require_type(std::string_view key, bool ok, const char* expected);
  /// `rad` when at most kMaxAngleDeg in size, else fails naming `key`.
  double checked_angle(std::string_view key, double rad) const;

  const toml::table& table_;
  std::string file_;
  std::string prefix_;
  std::set<std::string, std::less<>> asked_;
};

/// "file:line: table.key" for a key of scene `text`, found again after the scene was read (for a
/// message about a combination checked later, such as the Cayley path at φ = π): the key's line,
/// else its table's, else line 1.
std::string scene_key_where(const std::string& text, const std::string& file, std::string_view table,
                            std::string_view key);

}  // namespace rotviz::app
