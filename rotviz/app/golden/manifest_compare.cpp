// SPDX-License-Identifier: MIT
// What two animation manifests must agree on (see manifest_compare.hpp).
#include "rotviz/app/golden/manifest_compare.hpp"

#include <cmath>

#include "rotviz/text/utf8.hpp"

namespace rotviz::app {
namespace {

constexpr double kNumberTolerance = 1e-9;

bool same(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= kNumberTolerance * std::max(1.0, std::max(std::abs(x), std::abs(y)));
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!same(a[i], b[i])) return false;
    }
    return true;
  }
  return a == b;
}

std::string shown(const nlohmann::json& j) {
  if (j.is_null()) return "(none)";
  std::string text = j.is_number_float() ? [&] {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", j.get<double>());
    return std::string(buffer);
  }()
                                         : j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return rotviz::text::shortened(text, 60, 57);
}

const nlohmann::json& member(const nlohmann::json& j, const char* key) {
  static const nlohmann::json kNull;
  return j.is_object() && j.contains(key) ? j[key] : kNull;
}

}  // namespace

std::vector<std::string> compare_manifests(const nlohmann::json& expected, const nlohmann::json& actual,
                                           std::size_t limit) {
  std::vector<std::string> all;
  const auto differ = [&](const std::string& what, const nlohmann::json& e, const nlohmann::json& a) {
    if (!same(e, a)) all.push_back(what + " " + shown(e) + ", actual " + shown(a));
  };
  const nlohmann::json& es = member(expected, "settings");
  const nlohmann::json& as = member(actual, "settings");
  differ("frame count", member(es, "frame_count"), member(as, "frame_count"));
  nlohmann::json keys = nlohmann::json::object();
  for (const auto* s : {&es, &as}) {
    if (s->is_object()) {
      for (const auto& [key, value] : s->items()) keys[key] = true;
    }
  }
  for (const auto& [key, unused] : keys.items()) {
    if (key != "frame_count") differ("settings." + key, member(es, key.c_str()), member(as, key.c_str()));
  }
  differ("complete", member(expected, "complete"), member(actual, "complete"));

  const nlohmann::json& ef = member(expected, "frames");
  const nlohmann::json& af = member(actual, "frames");
  const std::size_t en = ef.is_array() ? ef.size() : 0, an = af.is_array() ? af.size() : 0;
  if (en != an) all.push_back("frames listed " + std::to_string(en) + ", actual " + std::to_string(an));
  for (std::size_t i = 0; i < std::min(en, an); ++i) {
    for (const char* key : {"index", "file", "u", "t", "phi_t", "A_t", "azimuth_deg", "stage", "compare_phi_t"}) {
      differ("frames[" + std::to_string(i) + "]." + key, member(ef[i], key), member(af[i], key));
    }
  }
  if (all.size() > limit) {
    const std::size_t more = all.size() - limit;
    all.resize(limit);
    all.push_back("... and " + std::to_string(more) + " more differences");
  }
  return all;
}

}  // namespace rotviz::app
