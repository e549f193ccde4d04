#include "app/mesh_file.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>

#include "app/errors.hpp"

namespace rotviz::app {

namespace fs = std::filesystem;

fs::path resolve_inside(const fs::path& base_dir, const std::string& relative, const std::string& where) {
  const fs::path given(relative);
  if (given.is_absolute()) throw UsageError(where + ": \"" + relative + "\" is absolute; paths in a scene are relative to its folder");
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(base_dir, ec);
  const fs::path full = fs::weakly_canonical(base / given, ec);  // resolves `..` and symbolic links
  if (ec) throw UsageError(where + ": cannot resolve \"" + relative + "\": " + ec.message());
  const auto [base_end, _] = std::mismatch(base.begin(), base.end(), full.begin(), full.end());
  if (base_end != base.end()) {
    throw UsageError(where + ": \"" + relative + "\" leads out of the scene's folder " + base.string());
  }
  return full;
}

render::BodyMesh load_obj_mesh(const fs::path& path, const std::string& where) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw UsageError(where + ": no such mesh file " + path.string());
  if (!reader.ParseFromFile(path.string(), config)) {
    std::string message = reader.Error();
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
    if (const auto nl = message.find('\n'); nl != std::string::npos) message.resize(nl);
    throw UsageError(where + ": cannot read " + path.string() + ": " + (message.empty() ? "not an OBJ file" : message));
  }
  const auto& attrib = reader.GetAttrib();
  render::BodyMesh mesh;
  mesh.positions.assign(attrib.vertices.begin(), attrib.vertices.end());
  const std::size_t vertex_count = mesh.positions.size() / 3;
  for (const auto& shape : reader.GetShapes()) {
    for (const auto& index : shape.mesh.indices) {
      if (index.vertex_index < 0 || static_cast<std::size_t>(index.vertex_index) >= vertex_count) {
        throw UsageError(where + ": " + path.string() + " has a face with vertex index " +
                         std::to_string(index.vertex_index + 1) + " but only " + std::to_string(vertex_count) +
                         " vertices");
      }
      mesh.indices.push_back(static_cast<std::uint32_t>(index.vertex_index));
    }
  }
  const std::size_t triangles = mesh.indices.size() / 3;
  if (triangles == 0) throw UsageError(where + ": " + path.string() + " has no triangles");
  if (triangles > kMaxMeshTriangles) {
    throw UsageError(where + ": " + path.string() + " has " + std::to_string(triangles) + " triangles, more than the " +
                     std::to_string(kMaxMeshTriangles) + " a body may have");
  }
  for (const float x : mesh.positions) {
    if (!std::isfinite(x)) throw UsageError(where + ": " + path.string() + " has a vertex that is not finite");
  }
  return mesh;
}

}  // namespace rotviz::app
