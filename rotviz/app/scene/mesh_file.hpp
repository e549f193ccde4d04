// SPDX-License-Identifier: MIT
#pragma once
/// A user's body mesh from a Wavefront .obj file (tinyobjloader), as render::figure::BodyMesh, and the
/// rules for the paths a scene may name.
///
/// Mesh: the file is read whole (after its size is checked against ROTVIZ_MAX_MESH_BYTES) and
/// parsed from memory, so an `mtllib` line in it never makes rotviz open another file. Its vertices,
/// triangles and the corners of its largest face are counted before it is parsed (rotviz/app/base/limits.hpp);
/// faces are then triangulated; the mesh must have at least one triangle, every index must name a
/// vertex and every coordinate must be finite. Errors are UsageErrors that start with `where` (the
/// scene key, "file:line: body.mesh").
///
/// Paths (docs/reference/paths-and-files.md): a path in a scene is relative to the scene's folder and
/// may not leave it — no absolute path, no `..` out of it, no symbolic link that points out of it —
/// unless it ends inside a folder the command line allowed with --allow-path DIR.

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <string>
#include <vector>

#include "rotviz/app/base/output_target.hpp"
#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::app {

/// The most corners one face may have. tinyobjloader's built-in ear clipping takes O(n³) for an
/// n-gon: a single 20 000-corner face (a 150 KB file) would keep rotviz busy for hours. Real
/// models use triangles, quads and small n-gons. Fixed (not a ROTVIZ_MAX_* limit): nothing needs more.
inline constexpr std::size_t kMaxFaceCorners = 256;

/// What count_obj found before the mesh is parsed: exactly what tinyobjloader will parse (its
/// lines end at "\n", "\r\n" or a lone "\r"; fuzz/fuzz_obj_mesh checks the two agree), and the
/// first thing it would silently change: a vertex coordinate that is NaN, infinite, beyond a float
/// or not a number (tinyobjloader reads it as 0), a face index that is 0, not a number or beyond
/// an int (atoi), or one naming a vertex the file does not have.
struct ObjCounts {
  std::int64_t vertices = 0;
  std::int64_t faces = 0;      ///< of 3 or more corners (tinyobjloader drops the others)
  std::int64_t corners = 0;    ///< of those faces
  std::int64_t triangles = 0;  ///< after triangulation: corners − 2 per face
  std::int64_t largest_face = 0;
  std::int64_t largest_face_line = 0;
  std::string error;  ///< empty, or what is wrong at error_line (faces above kMaxFaceCorners are not checked)
  std::int64_t error_line = 0;
};
ObjCounts count_obj(std::string_view text);

/// The mesh file at `path` (no path rules: for tests and the fuzzer).
render::figure::BodyMesh load_obj_mesh(const std::filesystem::path& path, const std::string& where);

struct PathRules;
/// The mesh a scene names, `given`, resolved by `rules` and opened beneath the folder it must stay
/// in (openat2 RESOLVE_BENEATH: a link swapped in after the check cannot lead out), then read
/// from that descriptor. `input` (when given) receives the file's identity.
render::figure::BodyMesh load_scene_mesh(const PathRules& rules, const std::string& given, const std::string& where,
                                 InputFile* input = nullptr);

/// The folders a scene's paths may reach: its own folder and the --allow-path folders.
struct PathRules {
  std::filesystem::path scene_dir;
  std::vector<std::filesystem::path> allowed;  ///< from the command line only, never from a scene
};

/// `given` (a path written in a scene) resolved by `rules`, or a UsageError starting with `where`
/// that says which rule it breaks and that --allow-path lifts it.
std::filesystem::path resolve_scene_path(const PathRules& rules, const std::string& given, const std::string& where);

/// resolve_scene_path with the scene's folder alone.
std::filesystem::path resolve_inside(const std::filesystem::path& base_dir, const std::string& relative,
                                     const std::string& where);

/// The --allow-path folders as given, each checked to be an existing folder (UsageError naming
/// the flag otherwise) and made canonical.
std::vector<std::filesystem::path> allowed_folders(const std::vector<std::string>& given);

}  // namespace rotviz::app
