// SPDX-License-Identifier: MIT
#include "rotviz/app/scene/reader.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/number_parsing.hpp"

namespace rotviz::app {
namespace {

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

/// A TOML number as a double. toml++'s value<double>() is empty for an integer a double cannot
/// hold exactly (above 2^53), which made every float key fail with "bad optional access" (issue
/// 13); such an integer is read as the nearest double, as for any other number, and the key's
/// range check then speaks about it.
double to_double(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return n.as_floating_point()->get();
}

}  // namespace

SceneReader::SceneReader(const toml::table& table, std::string file, std::string prefix)
    : table_(table), file_(std::move(file)), prefix_(std::move(prefix)) {}

std::string SceneReader::where(std::string_view key) const {
  const toml::node* n = table_.get(key);
  const auto line = n ? n->source().begin.line : table_.source().begin.line;
  std::string out = file_ + ":" + std::to_string(line) + ": ";
  if (!prefix_.empty()) out += prefix_ + ".";
  out += key;
  return out;
}

void SceneReader::fail(std::string_view key, const std::string& message) const {
  throw UsageError(where(key) + ": " + message);
}

const toml::node* SceneReader::node(std::string_view key) {
  asked_.emplace(key);
  return table_.get(key);
}

const toml::node& SceneReader::require_type(std::string_view key, bool ok, const char* expected) {
  const toml::node& n = *table_.get(key);
  if (!ok) fail(key, std::string("expected ") + expected + ", got " + type_name(n));
  return n;
}

std::optional<bool> SceneReader::boolean(std::string_view key) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  return require_type(key, n->is_boolean(), "true or false").as_boolean()->get();
}

std::optional<double> SceneReader::number(std::string_view key, double lo, double hi) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  require_type(key, n->is_number(), "a number");
  const double x = to_double(*n);
  if (!std::isfinite(x)) fail(key, "must be finite, got " + format_number(x));
  if (x < lo || x > hi) {
    fail(key, "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(x));
  }
  return x;
}

std::optional<int> SceneReader::integer(std::string_view key, int lo, int hi) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  require_type(key, n->is_integer(), "an integer");
  const std::int64_t x = n->as_integer()->get();
  if (x < lo || x > hi) {
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(x));
  }
  return static_cast<int>(x);
}

std::optional<std::int64_t> SceneReader::integer64(std::string_view key) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  return require_type(key, n->is_integer(), "an integer").as_integer()->get();
}

std::optional<std::string> SceneReader::string(std::string_view key) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  return require_type(key, n->is_string(), "a string").as_string()->get();
}

std::optional<double> SceneReader::angle_rad(std::string_view key) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  if (n->is_string()) return checked_angle(key, parse_angle_rad(n->as_string()->get(), where(key)));
  require_type(key, n->is_number(), "an angle (a number of degrees, or a string such as \"1.2rad\")");
  return number(key, -kMaxAngleDeg, kMaxAngleDeg).value() * (std::numbers::pi / 180.0);
}

namespace {

/// The leaves of an array, flattening one level ([[1,2,3],[4,5,6],[7,8,9]] → 9 nodes).
std::vector<const toml::node*> leaves(const toml::array& array) {
  std::vector<const toml::node*> out;
  for (const auto& element : array) {
    if (const auto* inner = element.as_array()) {
      for (const auto& e : *inner) out.push_back(&e);
    } else {
      out.push_back(&element);
    }
  }
  return out;
}

}  // namespace

std::optional<std::vector<double>> SceneReader::numbers(std::string_view key, std::size_t count) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  const auto& array = *require_type(key, n->is_array(), "an array of numbers").as_array();
  const auto items = leaves(array);
  if (items.size() != count) {
    fail(key, "expected " + std::to_string(count) + " numbers, got " + std::to_string(items.size()));
  }
  std::vector<double> out;
  for (const auto* item : items) {
    if (!item->is_number()) fail(key, std::string("expected numbers, got ") + type_name(*item));
    const double x = to_double(*item);
    if (!std::isfinite(x)) fail(key, "must be finite, got " + format_number(x));
    out.push_back(x);
  }
  return out;
}

std::optional<std::vector<double>> SceneReader::angles_rad(std::string_view key, std::size_t count) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  const auto& array = *require_type(key, n->is_array(), "an array of angles").as_array();
  if (count == 0 && array.empty()) fail(key, "expected at least one angle");
  if (count != 0 && array.size() != count) {
    fail(key, "expected " + std::to_string(count) + " angles, got " + std::to_string(array.size()));
  }
  std::vector<double> out;
  for (const auto& item : array) {
    if (const auto* s = item.as_string()) {
      out.push_back(checked_angle(key, parse_angle_rad(s->get(), where(key))));
    } else if (item.is_number() && std::isfinite(to_double(item))) {
      out.push_back(checked_angle(key, to_double(item) * (std::numbers::pi / 180.0)));
    } else {
      fail(key, std::string("expected angles (numbers of degrees or strings with units), got ") + type_name(item));
    }
  }
  return out;
}

std::optional<Eigen::Vector3d> SceneReader::vector3(std::string_view key) {
  const auto v = numbers(key, 3);
  if (!v) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<Eigen::Vector3d> SceneReader::vector3(std::string_view key, double lo, double hi) {
  const auto v = vector3(key);
  if (!v) return std::nullopt;
  for (const double x : *v) {
    if (x < lo || x > hi) {
      fail(key, "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(x));
    }
  }
  return v;
}

double SceneReader::checked_angle(std::string_view key, double rad) const {
  const double deg = rad * (180.0 / std::numbers::pi);
  if (!(std::abs(deg) <= kMaxAngleDeg)) {
    fail(key, "must be in [" + format_number(-kMaxAngleDeg) + ", " + format_number(kMaxAngleDeg) + "] degrees, got " +
                  format_number(deg));
  }
  return rad;
}

std::optional<SceneReader> SceneReader::table(std::string_view key) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  const auto& t = *require_type(key, n->is_table(), "a table").as_table();
  return SceneReader(t, file_, prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key));
}

std::optional<std::vector<SceneReader>> SceneReader::tables(std::string_view key) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  const auto& array = *require_type(key, n->is_array_of_tables(), "an array of tables ([[...]])").as_array();
  const std::string name = prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  std::vector<SceneReader> out;
  for (std::size_t i = 0; i < array.size(); ++i)
    out.emplace_back(*array[i].as_table(), file_, name + "[" + std::to_string(i) + "]");
  return out;
}

std::optional<std::vector<std::string>> SceneReader::strings(std::string_view key) {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  const auto& array = *require_type(key, n->is_array(), "an array of strings").as_array();
  std::vector<std::string> out;
  for (const auto& item : array) {
    if (!item.is_string()) fail(key, std::string("expected strings, got ") + type_name(item));
    out.push_back(item.as_string()->get());
  }
  return out;
}

std::string scene_key_where(const std::string& text, const std::string& file, std::string_view table,
                            std::string_view key) {
  std::uint32_t line = 1;
  try {
    const toml::table root = toml::parse(text, file);
    if (const auto* t = root.get_as<toml::table>(table)) {
      line = t->source().begin.line;
      if (const auto* n = t->get(key)) line = n->source().begin.line;
    }
  } catch (const toml::parse_error&) {
    // The text was parsed once already; keep line 1 should it not parse again.
  }
  return file + ":" + std::to_string(line) + ": " + std::string(table) + "." + std::string(key);
}

void SceneReader::finish() const {
  for (const auto& [key, value] : table_) {
    if (asked_.contains(key.str())) continue;
    std::string known;
    for (const auto& k : asked_) known += (known.empty() ? "" : ", ") + k;
    const std::string table_name = prefix_.empty() ? "the scene" : "[" + prefix_ + "]";
    throw UsageError(file_ + ":" + std::to_string(value.source().begin.line) + ": unknown key \"" +
                     std::string(key.str()) + "\" in " + table_name + " (known keys: " + known + ")");
  }
}

}  // namespace rotviz::app
