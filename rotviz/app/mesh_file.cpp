// SPDX-License-Identifier: MIT
#include "rotviz/app/mesh_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <tiny_obj_loader.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "rotviz/app/errors.hpp"
#include "rotviz/app/limits.hpp"

namespace rotviz::app {

namespace fs = std::filesystem;

namespace {

/// True when `inner` (canonical) is `outer` (canonical) or lies under it.
bool is_under(const fs::path& inner, const fs::path& outer) {
  const auto [outer_end, _] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return outer_end == outer.end();
}

bool allowed_by_flag(const PathRules& rules, const fs::path& full) {
  return std::any_of(rules.allowed.begin(), rules.allowed.end(), [&](const fs::path& dir) { return is_under(full, dir); });
}

const char* const kAllowHint = " (--allow-path DIR lets a scene reach files under DIR)";

/// The whole file, after checking that it is a regular file no larger than the mesh limit.
std::string read_mesh_text(const fs::path& path, const std::string& where) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) throw UsageError(where + ": no such mesh file " + path.string());
  if (fs::is_directory(status)) throw UsageError(where + ": " + path.string() + " is a folder, not a mesh file");
  if (!fs::is_regular_file(status)) throw UsageError(where + ": " + path.string() + " is not a regular file");
  // O_NONBLOCK: should the file be swapped for a FIFO after the check, open must not hang.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw UsageError(where + ": cannot open mesh file " + path.string() + ": " + std::strerror(errno));
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) throw UsageError(where + ": " + path.string() + " is not a regular file");
  const std::int64_t limit = limits::kMeshBytes.value();
  if (st.st_size > limit) {
    throw UsageError(where + ": " + path.string() + " is " + std::to_string(st.st_size) + " bytes" +
                     limits::kMeshBytes.how_to_raise(limit));
  }
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UsageError(where + ": cannot read mesh file " + path.string() + ": " + std::strerror(errno));
    if (n == 0) break;  // shrank while we read
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  if (text.find('\0') != std::string::npos) {
    throw UsageError(where + ": " + path.string() + " is a binary file, not a Wavefront OBJ mesh");
  }
  return text;
}

struct ObjCounts {
  std::int64_t vertices = 0;
  std::int64_t triangles = 0;  ///< after triangulation: corners − 2 per face
  std::int64_t largest_face = 0;
  std::int64_t largest_face_line = 0;
};

/// Counts `v` lines and face corners without allocating anything per element.
ObjCounts count_obj(const std::string& text) {
  ObjCounts c;
  std::int64_t line = 0;
  std::size_t i = 0;
  const auto space = [](char ch) { return ch == ' ' || ch == '\t' || ch == '\r'; };
  while (i < text.size()) {
    ++line;
    std::size_t end = text.find('\n', i);
    if (end == std::string::npos) end = text.size();
    std::size_t p = i;
    while (p < end && space(text[p])) ++p;
    if (p + 1 < end && space(text[p + 1])) {
      if (text[p] == 'v') {
        ++c.vertices;
      } else if (text[p] == 'f') {
        std::int64_t corners = 0;
        for (std::size_t q = p + 1; q < end;) {
          while (q < end && space(text[q])) ++q;
          if (q == end) break;
          ++corners;
          while (q < end && !space(text[q])) ++q;
        }
        if (corners >= 3) c.triangles += corners - 2;
        if (corners > c.largest_face) {
          c.largest_face = corners;
          c.largest_face_line = line;
        }
      }
    }
    i = end + 1;
  }
  return c;
}

}  // namespace

fs::path resolve_scene_path(const PathRules& rules, const std::string& given, const std::string& where) {
  if (given.empty()) throw UsageError(where + ": the path is empty");
  if (given.find('\0') != std::string::npos) throw UsageError(where + ": the path contains a NUL character");
  const fs::path path(given);
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(rules.scene_dir, ec);
  if (ec) throw UsageError(where + ": cannot resolve the scene's folder " + rules.scene_dir.string() + ": " + ec.message());
  // weakly_canonical resolves `..` and every symbolic link of the part that exists.
  const fs::path full = fs::weakly_canonical(path.is_absolute() ? path : base / path, ec);
  if (ec) throw UsageError(where + ": cannot resolve \"" + given + "\": " + ec.message());
  if (allowed_by_flag(rules, full)) return full;
  if (path.is_absolute()) {
    throw UsageError(where + ": \"" + given + "\" is absolute; paths in a scene are relative to its folder" + kAllowHint);
  }
  if (!is_under(full, base)) {
    throw UsageError(where + ": \"" + given + "\" leads out of the scene's folder " + base.string() + kAllowHint);
  }
  return full;
}

fs::path resolve_inside(const fs::path& base_dir, const std::string& relative, const std::string& where) {
  return resolve_scene_path(PathRules{base_dir, {}}, relative, where);
}

std::vector<fs::path> allowed_folders(const std::vector<std::string>& given) {
  std::vector<fs::path> out;
  for (const auto& dir : given) {
    std::error_code ec;
    if (dir.empty() || !fs::is_directory(dir, ec)) throw UsageError("--allow-path " + dir + ": not an existing folder");
    const fs::path canonical = fs::canonical(dir, ec);
    if (ec) throw UsageError("--allow-path " + dir + ": " + ec.message());
    out.push_back(canonical);
  }
  return out;
}

render::BodyMesh load_obj_mesh(const fs::path& path, const std::string& where) {
  const std::string text = read_mesh_text(path, where);
  const ObjCounts counts = count_obj(text);
  const std::int64_t max_vertices = limits::kMeshVertices.value();
  if (counts.vertices > max_vertices) {
    throw UsageError(where + ": " + path.string() + " has " + std::to_string(counts.vertices) + " vertices" +
                     limits::kMeshVertices.how_to_raise(max_vertices));
  }
  const std::int64_t max_triangles = limits::kMeshTriangles.value();
  if (counts.triangles > max_triangles) {
    throw UsageError(where + ": " + path.string() + " has " + std::to_string(counts.triangles) + " triangles" +
                     limits::kMeshTriangles.how_to_raise(max_triangles));
  }
  if (counts.largest_face > static_cast<std::int64_t>(kMaxFaceCorners)) {
    throw UsageError(where + ": " + path.string() + ":" + std::to_string(counts.largest_face_line) + ": a face with " +
                     std::to_string(counts.largest_face) + " corners, more than the " + std::to_string(kMaxFaceCorners) +
                     " a face may have (a fixed limit: split it into smaller faces)");
  }

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  // From memory, with no material text: `mtllib` in the file cannot make us open anything.
  if (!reader.ParseFromString(text, std::string(), config)) {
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
                         std::to_string(static_cast<long long>(index.vertex_index) + 1) + " but only " + std::to_string(vertex_count) +
                         " vertices");
      }
      mesh.indices.push_back(static_cast<std::uint32_t>(index.vertex_index));
    }
  }
  const std::size_t triangles = mesh.indices.size() / 3;
  if (triangles == 0) throw UsageError(where + ": " + path.string() + " has no triangles");
  if (static_cast<std::int64_t>(triangles) > max_triangles) {  // the count above is exact; this is a guard
    throw UsageError(where + ": " + path.string() + " has " + std::to_string(triangles) + " triangles" +
                     limits::kMeshTriangles.how_to_raise(max_triangles));
  }
  for (const float x : mesh.positions) {
    if (!std::isfinite(x)) throw UsageError(where + ": " + path.string() + " has a vertex that is not finite");
  }
  return mesh;
}

}  // namespace rotviz::app
