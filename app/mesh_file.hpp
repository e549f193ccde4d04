#pragma once
/// A user's body mesh from a Wavefront .obj file (tinyobjloader), as render::BodyMesh.
/// Faces are triangulated; the mesh must have at least one triangle and every index must
/// name a vertex. Errors are UsageErrors that start with `where` (the scene key).

#include <filesystem>
#include <string>

#include "render/figure_options.hpp"

namespace rotviz::app {

/// Most triangles a body may have: 2 million triangles is ~100 MB of GPU-side vertices in
/// llvmpipe and several seconds a frame; past that a figure is no longer interactive to make.
inline constexpr std::size_t kMaxMeshTriangles = 2'000'000;

render::BodyMesh load_obj_mesh(const std::filesystem::path& path, const std::string& where);

/// `relative` resolved against `base_dir`, which it may not leave: no absolute path, no `..`
/// out of it, no symbolic link pointing out of it.
std::filesystem::path resolve_inside(const std::filesystem::path& base_dir, const std::string& relative,
                                     const std::string& where);

}  // namespace rotviz::app
