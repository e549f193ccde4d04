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

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::app {

struct Limit {
  const char* env;          ///< ROTVIZ_MAX_…
  const char* what;         ///< "pixels to render", for messages
  std::int64_t fallback;    ///< the default
  std::int64_t ceiling;     ///< the largest value the variable may set

  /// The limit in force: the variable's value, or the default. Throws UsageError naming the
  /// variable when it is set but not a whole number in 1..ceiling.
  std::int64_t value() const {
    const char* text = std::getenv(env);
    if (text == nullptr) return fallback;
    const std::string_view s(text);
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < 1 || v > ceiling) {
      throw UsageError(std::string(env) + "=" + std::string(s) + ": must be a whole number in 1.." +
                       std::to_string(ceiling) + " (the limit of " + what + "; unset it for the default " +
                       std::to_string(fallback) + ")");
    }
    return v;
  }

  /// " (the limit is N frames; ROTVIZ_MAX_FRAMES=N raises it, up to C)" — appended to a message
  /// that says what was asked for; at the ceiling it says that no more is possible.
  std::string how_to_raise(std::int64_t in_force) const {
    std::string text = " (the limit is " + std::to_string(in_force) + " " + what + "; ";
    if (in_force < ceiling) {
      text += std::string(env) + "=N raises it, up to " + std::to_string(ceiling) + ")";
    } else {
      text += "the largest " + std::string(env) + " allows)";
    }
    return text;
  }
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
inline void check_all_variables();

/// The fixed limits of the renderer (rotviz/render/figure/figure.cpp validate, rotviz/render/image/png.hpp).
inline constexpr int kMaxSide = 8192;
inline constexpr int kMaxSupersample = 4;
/// The largest coordinate of the point v₀ (scene `point`, --point): the figure is drawn in
/// single precision around a unit-sized body, and |v₀|² must stay far from overflow.
inline constexpr double kMaxPointCoordinate = 1e6;

/// Checks each coordinate of a point given on the command line (--point) against kMaxPointCoordinate.
inline void check_point_coordinates(const std::vector<double>& p, const std::string& where) {
  for (const double x : p) {
    if (!(std::abs(x) <= kMaxPointCoordinate)) {
      char text[160];
      std::snprintf(text, sizeof text, ": each coordinate must be in [-1e+06, 1e+06], got %g", x);
      throw UsageError(where + text);
    }
  }
}

/// Checks width × height × supersample² against kPixels; `where` names the key or flag.
inline void check_pixels(const render::OutputOptions& out, const std::string& where) {
  const std::int64_t ss = out.supersample;
  const std::int64_t pixels = std::int64_t{out.width} * out.height * ss * ss;
  const std::int64_t limit = kPixels.value();
  if (pixels > limit) {
    throw UsageError(where + ": " + std::to_string(out.width) + "×" + std::to_string(out.height) + " × supersample " +
                     std::to_string(out.supersample) + "² = " + std::to_string(pixels) + " pixels to render" +
                     kPixels.how_to_raise(limit));
  }
}

/// Memory the kernel can give us without swapping: MemAvailable (free + reclaimable page cache),
/// not the bare free pages, which a busy page cache makes look tiny. 0 when unknown.
inline double available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (meminfo >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024.0;
    meminfo.ignore(64, '\n');
  }
  return 0;
}

/// The memory one frame needs: MSAA colour + depth, resolve and readback at the supersampled size,
/// the output image and the PNG encoder's copy, plus `extra_images` more output images (the
/// buffers `animate` keeps in flight).
inline double frame_memory_bytes(const render::OutputOptions& out, int extra_images = 0) {
  const double w = double(out.width) * out.supersample, h = double(out.height) * out.supersample;
  const double samples = 4;  // MSAA
  return w * h * (samples * 8 + 4 + 4) + double(out.width) * out.height * 4.0 * (2 + extra_images);
}

/// The memory budget in bytes: ROTVIZ_MAX_MEMORY_MB (UsageError when it is not a number of MB),
/// else MemAvailable (0 when unknown); `source` says which.
inline double memory_budget_bytes(const char** source = nullptr) {
  double budget = 0;
  if (source) *source = "available (MemAvailable)";
  if (const char* text = std::getenv(kMemoryEnv)) {
    const std::string_view s(text);
    std::int64_t mb = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), mb);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || mb < 1 || mb > (std::int64_t{1} << 40)) {
      throw UsageError(std::string(kMemoryEnv) + "=" + std::string(s) +
                       ": must be a whole number of megabytes, at least 1 (unset it to use MemAvailable)");
    }
    budget = double(mb) * 1e6;
    if (source) *source = "allowed (ROTVIZ_MAX_MEMORY_MB)";
  } else {
    budget = available_memory_bytes();
  }
  return budget;
}

/// Fails with EnvironmentError (exit 1) before any work when a frame would not fit in memory.
inline void check_memory(const render::OutputOptions& out, int extra_images = 0) {
  const double bytes = frame_memory_bytes(out, extra_images);
  const char* source = nullptr;
  const double budget = memory_budget_bytes(&source);
  if (budget > 0 && bytes > budget) {
    char text[300];
    std::snprintf(text, sizeof text,
                  "a %d×%d frame (supersample %d) needs about %.0f MB but only %.0f MB are %s; make it smaller, "
                  "or set ROTVIZ_MAX_MEMORY_MB if more can be used",
                  out.width, out.height, out.supersample, bytes / 1e6, budget / 1e6, source);
    throw EnvironmentError(text);
  }
}

inline void check_all_variables() {
  for (const Limit* l : {&kPixels, &kFrames, &kMeshBytes, &kMeshVertices, &kMeshTriangles, &kSceneBytes}) l->value();
  if (std::getenv(kMemoryEnv) != nullptr) memory_budget_bytes();
}

}  // namespace limits
}  // namespace rotviz::app
