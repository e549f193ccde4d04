// SPDX-License-Identifier: MIT
#pragma once
/// Resource limits: every size an untrusted scene or command line can ask for is checked
/// against a limit before any work starts, and the message names the limit and how to change it.
///
/// One mechanism for all of them: an environment variable ROTVIZ_MAX_<NAME> holding a whole decimal
/// number, 1 … the hard ceiling. It may lower a limit (a course's CI running students' scenes) or
/// raise it up to the ceiling, which is what the renderer, the PNG format or the index types can do
/// at all. A variable that is set but not such a number is bad input (exit 2) naming it; every one is
/// read when a command starts (limits::check_all_variables). docs/reference/environment-and-limits.md lists them.
///
/// Limits that are properties of the renderer (a side of 1..8192 pixels, supersample 1..4) are
/// fixed; their messages say so.
///
/// Memory: a render (and every frame of an animation) needs memory for its framebuffers; that is
/// checked against ROTVIZ_MAX_MEMORY_MB when set, else against MemAvailable of /proc/meminfo, so a
/// figure that does not fit fails cleanly (exit 1) instead of being killed by the kernel.

#include <cstdint>
#include <string>
#include <vector>

#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::app {

struct Limit {
  const char* env;          ///< ROTVIZ_MAX_…
  const char* what;         ///< "pixels to render", for messages
  std::int64_t fallback;    ///< the default
  std::int64_t ceiling;     ///< the largest value the variable may set

  /// The limit in force: the variable's value, or the default. Throws UsageError naming the
  /// variable when it is set but not a whole number in 1..ceiling.
  std::int64_t value() const;

  /// " (the limit is N frames; ROTVIZ_MAX_FRAMES=N raises it, up to C)" — appended to a message
  /// that says what was asked for; at the ceiling it says that no more is possible.
  std::string how_to_raise(std::int64_t in_force) const;
};

namespace limits {

/// Pixels a frame renders: width × height × supersample². 32 Mi pixels by default (8192×4096,
/// 7680×4320, 3840×2160 at supersample 2); 8192×8192 (64 Mi), the renderer's largest framebuffer,
/// needs ROTVIZ_MAX_PIXELS=67108864. One such frame is ~2.7 GB of framebuffers.
inline constexpr Limit kPixels{"ROTVIZ_MAX_PIXELS", "pixels to render (width × height × supersample²)",
                               std::int64_t{1} << 25, std::int64_t{8192} * 8192};
/// Frames of an animation, from --frames-count or [animation] frames / duration × fps. The
/// manifest lists every frame (~300 bytes each), so the ceiling keeps it below ~300 MB.
inline constexpr Limit kFrames{"ROTVIZ_MAX_FRAMES", "frames", 100'000, 1'000'000};
/// A body mesh (.obj): its file size, checked before it is parsed, then its vertices and
/// triangles, counted before anything is allocated for them. 2 million triangles is ~100 MB of
/// vertices in llvmpipe and seconds a frame. The ceilings keep indices and GL counts in range.
inline constexpr Limit kMeshBytes{"ROTVIZ_MAX_MESH_BYTES", "bytes of a mesh file", std::int64_t{256} << 20,
                                  std::int64_t{16} << 30};
inline constexpr Limit kMeshVertices{"ROTVIZ_MAX_MESH_VERTICES", "mesh vertices", 2'000'000, 700'000'000};
inline constexpr Limit kMeshTriangles{"ROTVIZ_MAX_MESH_TRIANGLES", "mesh triangles", 2'000'000, 700'000'000};
/// A scene file, read whole into memory and recorded in every PNG it makes. The ceiling is the
/// largest PNG text chunk rotviz writes (16 MiB, rotviz/render/image/png.cpp): a larger scene
/// used to fail only after its figure was drawn.
inline constexpr Limit kSceneBytes{"ROTVIZ_MAX_SCENE_BYTES", "bytes of a scene file", 1 << 20, std::int64_t{16} << 20};
/// The memory budget in MB; unset: MemAvailable.
inline constexpr const char* kMemoryEnv = "ROTVIZ_MAX_MEMORY_MB";

/// Reads every ROTVIZ_MAX_* variable, so that a bad one is bad input (exit 2) at the start of
/// every command, not only when a command needs that limit (ROTVIZ_MAX_FRAMES=0 used to
/// pass `rotviz render`).
void check_all_variables();

/// The fixed limits of the renderer (rotviz/render/figure/figure.cpp validate, rotviz/render/image/png.hpp).
inline constexpr int kMaxSide = 8192;
inline constexpr int kMaxSupersample = 4;
/// The largest coordinate of the point v₀ (scene `point`, --point): the figure is drawn in
/// single precision around a unit-sized body, and |v₀|² must stay far from overflow.
inline constexpr double kMaxPointCoordinate = 1e6;

/// Checks each coordinate of a point given on the command line (--point) against kMaxPointCoordinate.
void check_point_coordinates(const std::vector<double>& p, const std::string& where);

/// Checks width × height × supersample² against kPixels; `where` names the key or flag.
void check_pixels(const render::figure::OutputOptions& out, const std::string& where);

/// Memory the kernel can give us without swapping: MemAvailable (free + reclaimable page cache),
/// not the bare free pages, which a busy page cache makes look tiny. 0 when unknown.
double available_memory_bytes();

/// The memory one frame needs: MSAA colour + depth, resolve and readback at the supersampled size,
/// the output image and the PNG encoder's copy, plus `extra_images` more output images (the
/// buffers `animate` keeps in flight).
double frame_memory_bytes(const render::figure::OutputOptions& out, int extra_images = 0);

/// The memory budget in bytes: ROTVIZ_MAX_MEMORY_MB (UsageError when it is not a number of MB),
/// else MemAvailable (0 when unknown); `source` says which.
double memory_budget_bytes(const char** source = nullptr);

/// Fails with EnvironmentError (exit 1) before any work when a frame would not fit in memory.
void check_memory(const render::figure::OutputOptions& out, int extra_images = 0);

}  // namespace limits
}  // namespace rotviz::app
