#pragma once
/// Reads one TOML table of a scene with the checks every key needs: its type, its range, and
/// that no key is left that nobody asked for (a typo must not be silently ignored).
/// Messages read like a compiler's: `scene.toml:7: camera.azimuth: expected a number, got a string`.

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <utility>

namespace rotviz::app {

class SceneReader {
 public:
  /// `prefix` is the dotted path of the table ("camera"; "" for the top level).
  SceneReader(const toml::table& table, std::string file, std::string prefix);

  bool has(std::string_view key) const { return table_.contains(key); }
  const toml::node* node(std::string_view key);

  std::optional<bool> boolean(std::string_view key);
  std::optional<double> number(std::string_view key, double lo, double hi);
  std::optional<int> integer(std::string_view key, int lo, int hi);
  std::optional<std::string> string(std::string_view key);
  /// A number of degrees, or a string with a unit ("100deg", "1.2rad").
  std::optional<double> angle_rad(std::string_view key);
  /// An array of exactly `count` numbers (flattening one level of nesting, for matrices).
  std::optional<std::vector<double>> numbers(std::string_view key, std::size_t count);
  /// An array of exactly `count` angles (numbers of degrees or strings with units).
  std::optional<std::vector<double>> angles_rad(std::string_view key, std::size_t count);
  std::optional<Eigen::Vector3d> vector3(std::string_view key);
  /// A sub-table, read by its own SceneReader.
  std::optional<SceneReader> table(std::string_view key);

  /// One of the named values, e.g. choice(key, {{"light", Theme::light}, {"dark", Theme::dark}}).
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

  const toml::table& table_;
  std::string file_;
  std::string prefix_;
  std::set<std::string, std::less<>> asked_;
};

}  // namespace rotviz::app
