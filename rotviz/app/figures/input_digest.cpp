// SPDX-License-Identifier: MIT
#include "rotviz/app/figures/input_digest.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "rotviz/version.hpp"

namespace rotviz::app {

namespace {

/// The normalised inputs as text: one "key=value" a line, numbers with every bit (%a).
class Normalised {
 public:
  void add(const char* key, const std::string& value) {
    text_ += key;
    text_ += '=';
    text_ += std::to_string(value.size());  // length-prefixed: no value can fake the next key
    text_ += ':';
    text_ += value;
    text_ += '\n';
  }
  void add(const char* key, double x) {
    char b[64];
    std::snprintf(b, sizeof b, "%a", x);
    add(key, std::string(b));
  }
  template <class T>
  void add(const char* key, const std::optional<T>& v) {
    if (!v) return add(key, std::string("-"));
    if constexpr (std::is_same_v<T, std::string>) {
      add(key, "=" + *v);
    } else {
      add(key, static_cast<double>(*v));
    }
  }
  void add_bytes(const char* key, const void* data, std::size_t size) {
    add(key, std::string(static_cast<const char*>(data), size));
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::uint64_t fnv1a(const std::string& text, std::uint64_t h) {
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

std::string animation_inputs_digest(const Scene& scene, const FigureFlags& f, const AnimationSettings& s,
                                    int frame_count) {
  Normalised n;
  n.add("version", std::string(kVersion));
  n.add("scene", scene.source_text);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) n.add("rotation", scene.rotation(r, c));
  }
  for (int k = 0; k < 3; ++k) n.add("point", scene.point(k));
  const auto& mesh = scene.figure.body.mesh;
  n.add_bytes("mesh.positions", mesh.positions.data(), mesh.positions.size() * sizeof(float));
  n.add_bytes("mesh.indices", mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  n.add("width", f.width);
  n.add("height", f.height);
  n.add("supersample", f.supersample);
  n.add("theme", f.theme);
  n.add("projection", f.projection);
  n.add("body", f.body);
  n.add("azimuth", f.azimuth);
  n.add("elevation", f.elevation);
  n.add("transparent", f.transparent ? 1.0 : 0.0);
  n.add("colorblind", f.colorblind ? 1.0 : 0.0);
  n.add("no_overlay", f.no_overlay ? 1.0 : 0.0);
  n.add("no_labels", f.no_labels ? 1.0 : 0.0);
  n.add("frames", static_cast<double>(frame_count));
  n.add("fps", s.fps);
  n.add("path", static_cast<double>(s.path));
  n.add("easing", static_cast<double>(s.easing));
  n.add("compare", s.compare ? 1.0 : 0.0);
  n.add("orbit", s.orbit_deg);
  n.add("fade", s.fade_s);
  n.add("stages", static_cast<double>(s.stages.size()));
  char out[40];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(fnv1a(n.text(), 0xcbf29ce484222325ULL)),
                static_cast<unsigned long long>(fnv1a(n.text(), 0x84222325cbf29ce4ULL)));
  return out;
}

}  // namespace rotviz::app
