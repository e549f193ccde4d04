// SPDX-License-Identifier: MIT
#include "rotviz/app/scene/toml_writer.hpp"

#include <sstream>

namespace rotviz::app {
namespace {

// WORKAROUND(toml++ 3.3.0): not toml_formatter on a whole table or array. It measures an array's
// width with static_cast<size_t>(log10(|x|)), undefined behaviour for a float 0 < |x| < 1 (UBSan
// stops there; cos 90° = 6.1e-17 is such a float). Only scalars go through toml++'s formatter.
void print_scalar(std::ostream& out, const toml::node& node) {
  out << toml::toml_formatter(node, toml::format_flags::allow_unicode_strings);
}

void print_inline(std::ostream& out, const toml::node& node) {
  if (const auto* a = node.as_array()) {
    out << "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      out << (i ? ", " : " ");
      print_inline(out, *a->get(i));
    }
    out << (a->empty() ? "]" : " ]");
  } else if (const auto* t = node.as_table()) {
    out << "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      out << (first ? " " : ", ") << k.str() << " = ";
      print_inline(out, v);
      first = false;
    }
    out << (first ? "}" : " }");
  } else {
    print_scalar(out, node);
  }
}

bool is_table_array(const toml::node& node) {
  const auto* a = node.as_array();
  return a != nullptr && !a->empty() && a->is_array_of_tables();
}

void print_table(std::ostream& out, const toml::table& table, const std::string& path) {
  for (const auto& [k, v] : table) {
    if (v.is_table() || is_table_array(v)) continue;
    out << k.str() << " = ";
    print_inline(out, v);
    out << "\n";
  }
  for (const auto& [k, v] : table) {
    const std::string name = path.empty() ? std::string(k.str()) : path + "." + std::string(k.str());
    if (const auto* t = v.as_table()) {
      out << "\n[" << name << "]\n";
      print_table(out, *t, name);
    } else if (is_table_array(v)) {
      for (const auto& item : *v.as_array()) {
        out << "\n[[" << name << "]]\n";
        print_table(out, *item.as_table(), name);
      }
    }
  }
}

}  // namespace

std::string toml_text(const toml::table& root) {
  std::ostringstream out;
  print_table(out, root, "");
  return out.str();
}

}  // namespace rotviz::app
