// SPDX-License-Identifier: MIT
#include "rotviz/app/scene/mesh_file.hpp"

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/syscall.h>
#include <sys/stat.h>
#include <tiny_obj_loader.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/base/output_target.hpp"

namespace rotviz::app {

namespace fs = std::filesystem;

namespace {

/// True when `inner` (canonical) is `outer` (canonical) or lies under it.
bool is_under(const fs::path& inner, const fs::path& outer) {
  const auto [outer_end, _] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return outer_end == outer.end();
}

const char* const kAllowHint = " (--allow-path DIR lets a scene reach files under DIR)";

/// Opens `relative` below the folder `root` so that the walk can never leave it, whatever is
/// swapped in while it runs (a symbolic link exchanged between the path check and the
/// open let a scene read a mesh outside its folder): openat2(RESOLVE_BENEATH |
/// RESOLVE_NO_MAGICLINKS), or, on a kernel without openat2, a walk that follows no link at all
/// (`relative` comes from a canonical path, so it holds none). -1 and errno on failure.
int open_beneath(const fs::path& root, const fs::path& relative) {
  const int dir = ::open(root.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) return -1;
  struct DirCloser {
    int fd;
    ~DirCloser() {
      if (fd >= 0) ::close(fd);
    }
  } dir_closer{dir};
  constexpr int kFlags = O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK;  // O_NONBLOCK: a FIFO must not hang
  open_how how{};
  how.flags = kFlags;
  how.resolve = RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS;
  const long fd = ::syscall(SYS_openat2, dir, relative.c_str(), &how, sizeof how);
  if (fd >= 0 || errno != ENOSYS) return static_cast<int>(fd);
  int at = ::dup(dir);
  std::vector<fs::path> parts(relative.begin(), relative.end());
  for (std::size_t k = 0; at >= 0 && k < parts.size(); ++k) {
    const bool last = k + 1 == parts.size();
    const int next = ::openat(at, parts[k].c_str(), last ? kFlags | O_NOFOLLOW : O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    const int error = errno;
    ::close(at);
    errno = error;
    at = next;
  }
  return at;
}

/// The whole text of the open mesh `fd`, after checking that it is a regular file no larger than
/// the mesh limit: read from the descriptor that was checked, never by its name again.
std::string read_mesh_text(int fd, const fs::path& path, const std::string& where) {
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

/// The messages of a missing, folder or special mesh path (before it is opened).
void check_mesh_status(const fs::path& path, const std::string& where) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) throw UsageError(where + ": no such mesh file " + path.string());
  if (fs::is_directory(status)) throw UsageError(where + ": " + path.string() + " is a folder, not a mesh file");
  if (!fs::is_regular_file(status)) throw UsageError(where + ": " + path.string() + " is not a regular file");
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

/// A strict number of an OBJ `v` line: what std::from_chars reads (an optional '+' first), the
/// whole token, finite and within a float (the vertex is stored as one).
bool obj_coordinate(std::string_view token) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  double x = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(x) &&
         std::abs(x) <= static_cast<double>(std::numeric_limits<float>::max());
}

/// One index of a face corner "i", "i/j", "i//k", "i/j/k": a whole decimal number other than 0
/// that fits tinyobjloader's int. nullopt otherwise.
std::optional<std::int64_t> obj_index(std::string_view part) {
  if (!part.empty() && part[0] == '+') part.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
  if (part.empty() || ec != std::errc() || end != part.data() + part.size() || v == 0 ||
      v > std::numeric_limits<int>::max() || v < -std::numeric_limits<int>::max()) {
    return std::nullopt;
  }
  return v;
}

bool blank(char ch) { return ch == ' ' || ch == '\t'; }

/// One OBJ file's lines counted as tinyobjloader will read them: the first problem is kept
/// (fail), with its line.
class ObjCounter {
 public:
  ObjCounts count(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size() && c_.error.empty()) {
      // A line ends at "\n", "\r\n" or a lone "\r", as tinyobjloader's safeGetline reads it.
      ++line_;
      std::size_t end = text.find_first_of("\r\n", i);
      if (end == std::string_view::npos) end = text.size();
      const std::string_view l = text.substr(i, end - i);
      i = end;
      if (i + 1 < text.size() && text[i] == '\r' && text[i + 1] == '\n') ++i;
      ++i;
      std::size_t p = 0;
      while (p < l.size() && blank(l[p])) ++p;
      if (p + 1 >= l.size() || !blank(l[p + 1]) || (l[p] != 'v' && l[p] != 'f')) continue;
      std::int64_t count = 0;
      const std::vector<std::string_view> tokens = split(l.substr(p + 2), count);
      if (l[p] == 'v') vertex(count, tokens);
      else face(count, tokens);
    }
    if (c_.error.empty() && largest_index_ > c_.vertices) {
      c_.error = "has a face with vertex index " + std::to_string(largest_index_) + " but only " +
                 std::to_string(c_.vertices) + " vertices";
      c_.error_line = largest_index_line_;
    }
    return c_;
  }

 private:
  void fail(std::string message) {
    if (c_.error.empty()) {
      c_.error = std::move(message);
      c_.error_line = line_;
    }
  }

  /// The tokens after "v " or "f ", separated by spaces and tabs as tinyobjloader splits them;
  /// the list stops early on a face too large to use (`count` counts its corners in full).
  static std::vector<std::string_view> split(std::string_view rest, std::int64_t& count) {
    std::vector<std::string_view> tokens;
    for (std::size_t q = 0; q < rest.size();) {
      while (q < rest.size() && blank(rest[q])) ++q;
      if (q == rest.size()) break;
      const std::size_t from = q;
      while (q < rest.size() && !blank(rest[q])) ++q;
      if (++count <= static_cast<std::int64_t>(kMaxFaceCorners)) tokens.push_back(rest.substr(from, q - from));
    }
    return tokens;
  }

  void vertex(std::int64_t count, const std::vector<std::string_view>& tokens) {
    ++c_.vertices;
    if (count < 3 || count > 7) {
      fail("a vertex needs 3 coordinates (x y z, then an optional w or r g b), got " + std::to_string(count));
    }
    for (const std::string_view t : tokens) {
      if (!obj_coordinate(t)) {
        fail("has a vertex that is not finite or not a number: \"" + cut_for_message(t, 40) + "\"");
        break;
      }
    }
  }

  void face(std::int64_t count, const std::vector<std::string_view>& tokens) {
    if (count >= 3) {  // tinyobjloader drops a face of fewer corners
      ++c_.faces;
      c_.corners += count;
      c_.triangles += count - 2;
    }
    if (count > c_.largest_face) {
      c_.largest_face = count;
      c_.largest_face_line = line_;
    }
    if (count > static_cast<std::int64_t>(kMaxFaceCorners)) return;  // the caller reports it with its size
    for (const std::string_view t : tokens) {
      if (!corner(t)) break;
    }
  }

  /// "i", "i/j", "i//k", "i/j/k": the vertex index first, the others may be empty. False once
  /// something failed.
  bool corner(std::string_view t) {
    static const std::string kBadIndex = " is not a whole number in ±2147483647 other than 0";
    std::size_t slash = t.find('/');
    const auto vertex = obj_index(t.substr(0, slash));
    if (!vertex) {
      fail("a face index \"" + cut_for_message(t, 40) + "\"" + kBadIndex);
      return false;
    }
    for (int k = 0; k < 2 && slash != std::string_view::npos; ++k) {
      const std::size_t next = t.find('/', slash + 1);
      const std::string_view part =
          t.substr(slash + 1, next == std::string_view::npos ? std::string_view::npos : next - slash - 1);
      if (!part.empty() && !obj_index(part)) fail("a face index \"" + cut_for_message(t, 40) + "\"" + kBadIndex);
      slash = next;
    }
    if (slash != std::string_view::npos) fail("a face corner \"" + cut_for_message(t, 40) + "\" has more than 3 indices");
    if (*vertex < 0 && -*vertex > c_.vertices) {
      fail("has a face with vertex index " + std::to_string(*vertex) + " but only " + std::to_string(c_.vertices) +
           " vertices before it");
    }
    if (*vertex > largest_index_) {
      largest_index_ = *vertex;
      largest_index_line_ = line_;
    }
    return c_.error.empty();
  }

  ObjCounts c_;
  std::int64_t line_ = 0;
  std::int64_t largest_index_ = 0, largest_index_line_ = 0;
};

}  // namespace

ObjCounts count_obj(std::string_view text) { return ObjCounter().count(text); }

namespace {

/// The resolved path and the folder it is allowed to lie under (the scene's, or an --allow-path one).
std::pair<fs::path, fs::path> resolve_with_root(const PathRules& rules, const std::string& given, const std::string& where) {
  if (given.empty()) throw UsageError(where + ": the path is empty");
  if (given.find('\0') != std::string::npos) throw UsageError(where + ": the path contains a NUL character");
  const fs::path path(given);
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(rules.scene_dir, ec);
  if (ec) throw UsageError(where + ": cannot resolve the scene's folder " + rules.scene_dir.string() + ": " + ec.message());
  // weakly_canonical resolves `..` and every symbolic link of the part that exists.
  const fs::path full = fs::weakly_canonical(path.is_absolute() ? path : base / path, ec);
  if (ec) throw UsageError(where + ": cannot resolve \"" + cut_for_message(given) + "\": " + ec.message());
  for (const fs::path& dir : rules.allowed) {
    if (is_under(full, dir)) return {full, dir};
  }
  if (path.is_absolute()) {
    throw UsageError(where + ": \"" + cut_for_message(given) + "\" is absolute; paths in a scene are relative to its folder" +
                     kAllowHint);
  }
  if (!is_under(full, base)) {
    throw UsageError(where + ": \"" + cut_for_message(given) + "\" leads out of the scene's folder " + base.string() +
                     kAllowHint);
  }
  return {full, base};
}

}  // namespace

fs::path resolve_scene_path(const PathRules& rules, const std::string& given, const std::string& where) {
  return resolve_with_root(rules, given, where).first;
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

namespace {

render::figure::BodyMesh parse_obj_mesh(const std::string& text, const fs::path& path, const std::string& where) {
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
  if (!counts.error.empty()) {
    throw UsageError(where + ": " + path.string() + ":" + std::to_string(counts.error_line) + ": " + counts.error);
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
  render::figure::BodyMesh mesh;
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

}  // namespace

render::figure::BodyMesh load_obj_mesh(const fs::path& path, const std::string& where) {
  check_mesh_status(path, where);
  const Fd file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK)};
  if (file.fd < 0) throw UsageError(where + ": cannot open mesh file " + path.string() + ": " + std::strerror(errno));
  return parse_obj_mesh(read_mesh_text(file.fd, path, where), path, where);
}

render::figure::BodyMesh load_scene_mesh(const PathRules& rules, const std::string& given, const std::string& where,
                                 InputFile* input) {
  const auto [path, root] = resolve_with_root(rules, given, where);
  check_mesh_status(path, where);
  const Fd file{open_beneath(root, path.lexically_relative(root))};
  if (file.fd < 0) {
    const int error = errno;
    if (error == EXDEV || error == ELOOP || error == ENOTDIR || error == ENOENT) {
      throw UsageError(where + ": \"" + cut_for_message(given) + "\" changed while it was opened (a link now leads out of " +
                       root.string() + ", or the file went away)" + kAllowHint);
    }
    throw UsageError(where + ": cannot open mesh file " + path.string() + ": " + std::strerror(error));
  }
  if (input != nullptr) *input = input_file_of(file.fd, path);
  return parse_obj_mesh(read_mesh_text(file.fd, path, where), path, where);
}

}  // namespace rotviz::app
