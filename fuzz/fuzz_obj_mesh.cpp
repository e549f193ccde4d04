// SPDX-License-Identifier: MIT
/// OBJ mesh loading: rotviz/app/scene/mesh_file.cpp load_obj_mesh (tinyobjloader, triangulation, index and
/// size checks), on the input written to a file as a scene's `body.mesh` would be.
/// Bad input must be a UsageError with a one-line message; a mesh that loads must have
/// triangles, indices inside its vertices and finite positions.
#include <cmath>
#include <cstdint>
#include <string>
#include <tiny_obj_loader.h>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/scene/mesh_file.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

/// The differential check of issue 13: rotviz's pre-count (what the limits are checked against)
/// must be exactly what tinyobjloader parses — a CR-only file once passed a 3-vertex limit with
/// 3003 vertices. tinyobjloader parses the same text untriangulated; its vertices, faces and
/// corners must equal count_obj's.
void check_counts(const std::string& text) {
  const auto counts = rotviz::app::count_obj(text);
  if (!counts.error.empty() || counts.largest_face > static_cast<std::int64_t>(rotviz::app::kMaxFaceCorners)) return;
  if (text.find('\0') != std::string::npos) return;  // refused before any count
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, std::string(), config)) return;
  const auto parsed_vertices = static_cast<std::int64_t>(reader.GetAttrib().vertices.size() / 3);
  if (parsed_vertices != counts.vertices) rotviz::fuzz::violated("count_obj: vertices differ from tinyobjloader's");
  std::int64_t faces = 0, corners = 0;
  for (const auto& shape : reader.GetShapes()) {
    faces += static_cast<std::int64_t>(shape.mesh.num_face_vertices.size());
    for (const auto n : shape.mesh.num_face_vertices) corners += n;
  }
  if (faces != counts.faces || corners != counts.corners) rotviz::fuzz::violated("count_obj: faces or corners differ from tinyobjloader's");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 262144) return -1;  // -max_len=262144 (scripts/fuzz.sh): long lines and faces too
  check_counts(std::string(reinterpret_cast<const char*>(data), size));
  using rotviz::fuzz::violated;
  const auto path =
      rotviz::fuzz::write_temp_file("mesh.obj", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const auto mesh = rotviz::app::load_obj_mesh(path, "body.mesh");
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) violated("load_obj_mesh: not whole triangles");
    for (const auto i : mesh.indices)
      if (i >= mesh.positions.size() / 3) violated("load_obj_mesh: index out of range");
    for (const float x : mesh.positions)
      if (!std::isfinite(x)) violated("load_obj_mesh: non-finite position");
  } catch (const rotviz::app::UsageError& e) {
    rotviz::fuzz::check_one_line("load_obj_mesh", e.what());
  }
  return 0;
}
