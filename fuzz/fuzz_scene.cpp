// SPDX-License-Identifier: MIT
/// The scene file loader with all its validation: rotviz/app/scene/scene.cpp parse_scene (toml++, every
/// table and key of assets/scenes/README.md, the rotation check, [body] mesh through
/// app/mesh_file, [animation]). The scene's folder holds two meshes, so `mesh = "cube.obj"` is
/// reachable. Bad input must be a UsageError with a one-line message; a scene that loads must
/// hold only values inside the documented limits.
#include <cmath>
#include <cstdint>
#include <string>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/core/so3.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

using rotviz::fuzz::violated;

constexpr int kDeepLevels = 40000;

void check_loaded(const rotviz::app::Scene& s) {
  if (!s.rotation.allFinite() || !s.point.allFinite()) violated("scene: non-finite rotation or point");
  // Every accepted rotation passed why_not_a_rotation with a tolerance of at most 0.5.
  if (std::abs(rotviz::core::determinant(s.rotation) - 1.0) > 0.5 + 1e-9) violated("scene: accepted a non-rotation");
  const auto& o = s.figure.output;
  if (o.width < 1 || o.height < 1 || o.supersample < 1 || o.width * o.supersample > 8192 ||
      o.height * o.supersample > 8192)
    violated("scene: output size outside the limits");
  const auto& a = s.animation;
  if (a.frames < 1 || a.frames > rotviz::app::limits::kFrames.value() || !(a.fps >= 1.0 && a.fps <= 1000.0))
    violated("scene: animation outside the limits");
  const auto& mesh = s.figure.body.mesh;
  for (const auto i : mesh.indices)
    if (i >= mesh.positions.size() / 3) violated("scene: mesh index out of range");
}

/// The generator for depth (issue 13: 35 000 levels of a dotted header overflowed toml++'s
/// stack, and a fuzzer's short inputs never got there): the first '[', '{' or '.' outside a comment
/// is repeated as a nesting unit thousands of times ("[" → "[[[[…", "{" → "{a={a=…", "." →
/// ".a.a.a…"), so every seed and mutation is also tried nested as deep as a large file nests.
std::string deepened(const std::string& text, char what) {
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '#') comment = true;
    if (text[i] == '\n') comment = false;
    if (comment || text[i] != what) continue;
    const std::string unit = what == '[' ? "[" : what == '{' ? "{a=" : ".a";
    std::string out = text.substr(0, i);
    out.reserve(text.size() + unit.size() * kDeepLevels);
    for (int k = 0; k < kDeepLevels; ++k) out += unit;
    return out + text.substr(i);
  }
  return {};
}

void parse_one(const std::string& text) {
  try {
    check_loaded(rotviz::app::parse_scene(text, "fuzz.toml", rotviz::fuzz::temp_dir()));
  } catch (const rotviz::app::UsageError& e) {
    rotviz::fuzz::check_one_line("parse_scene", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rotviz::fuzz::write_temp_file("cube.obj",
                                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                "f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  rotviz::fuzz::write_temp_file("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 262144) return -1;  // scripts/fuzz.sh runs it with -max_len=262144: inputs as long as real scenes
  const std::string text(reinterpret_cast<const char*>(data), size);
  parse_one(text);
  for (const char what : {'[', '{', '.'}) {
    if (const std::string deep = deepened(text, what); !deep.empty()) parse_one(deep);
  }
  return 0;
}
