// SPDX-License-Identifier: MIT
// The machine kind a hash library belongs to: CPU vendor and SIMD features, llvmpipe and Mesa.
#include "rotviz/app/golden/machine_kind.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace rotviz::app {
namespace {

/// The CPU features that change the code llvmpipe's JIT emits (x86 and Arm).
const std::set<std::string>& simd_flags() {
  static const std::set<std::string> flags{"sse2",    "sse3",     "ssse3",    "sse4_1",   "sse4_2",  "avx",
                                           "avx2",    "fma",      "f16c",     "avx512f",  "avx512bw", "avx512dq",
                                           "avx512vl", "xop",     "fma4",     "neon",     "asimd",   "sve"};
  return flags;
}

std::string value_of(const std::string& line) {
  const auto colon = line.find(':');
  if (colon == std::string::npos) return "";
  std::string v = line.substr(colon + 1);
  v.erase(0, v.find_first_not_of(" \t"));
  while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.pop_back();
  return v;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : " ") + s;
  return out.empty() ? "(none)" : out;
}

}  // namespace

MachineKind this_machine_kind() {
  MachineKind kind;
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  std::set<std::string> flags;
  bool have_flags = false;
  while (std::getline(cpuinfo, line)) {  // the first processor's entry describes them all
    const std::string key = line.substr(0, line.find(':'));
    const auto starts = [&](const char* k) { return key.rfind(k, 0) == 0; };
    if (starts("vendor_id") && kind.cpu_vendor.empty()) kind.cpu_vendor = value_of(line);
    else if (starts("CPU implementer") && kind.cpu_vendor.empty()) kind.cpu_vendor = "arm:" + value_of(line);
    else if (starts("model name") && kind.cpu_model.empty()) kind.cpu_model = value_of(line);
    else if ((starts("flags") || starts("Features")) && !have_flags) {
      have_flags = true;
      std::string word;
      for (std::istringstream words(value_of(line)); words >> word;) {
        if (simd_flags().count(word)) flags.insert(word);
      }
    }
  }
  kind.cpu_flags.assign(flags.begin(), flags.end());
  const GlStrings gl = gl_renderer_strings();
  kind.gl_renderer = gl.renderer;
  kind.gl_version = gl.version;
  return kind;
}

nlohmann::json to_json(const MachineKind& kind) {
  return {{"cpu_vendor", kind.cpu_vendor}, {"cpu_model", kind.cpu_model}, {"cpu_flags", kind.cpu_flags},
          {"gl_renderer", kind.gl_renderer}, {"gl_version", kind.gl_version}};
}

MachineKind machine_kind_from_json(const nlohmann::json& j) {
  MachineKind kind;
  if (!j.is_object()) return kind;
  const auto text = [&](const char* key) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
  };
  kind.cpu_vendor = text("cpu_vendor");
  kind.cpu_model = text("cpu_model");
  kind.gl_renderer = text("gl_renderer");
  kind.gl_version = text("gl_version");
  if (j.contains("cpu_flags") && j["cpu_flags"].is_array()) {
    for (const auto& f : j["cpu_flags"]) {
      if (f.is_string()) kind.cpu_flags.push_back(f.get<std::string>());
    }
    std::sort(kind.cpu_flags.begin(), kind.cpu_flags.end());
  }
  return kind;
}

std::string machine_kind_difference(const MachineKind& recorded, const MachineKind& here) {
  std::string out;
  const auto add = [&](const std::string& what, const std::string& then, const std::string& now) {
    if (then == now) return;
    out += (out.empty() ? "" : "; ") + what + " \"" + then + "\", here \"" + now + "\"";
  };
  add("CPU vendor", recorded.cpu_vendor, here.cpu_vendor);
  add("CPU features", joined(recorded.cpu_flags), joined(here.cpu_flags));
  add("renderer", recorded.gl_renderer, here.gl_renderer);
  add("GL version", recorded.gl_version, here.gl_version);
  return out;
}

}  // namespace rotviz::app
