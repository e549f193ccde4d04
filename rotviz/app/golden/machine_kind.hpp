// SPDX-License-Identifier: MIT
#pragma once
/// What a hash library's digests depend on besides the scene (docs/guide/golden.md):
/// llvmpipe's rounding differs between CPU kinds (its rcp/rsqrt approximations, the instructions
/// LLVM picks for the CPU's features) and between Mesa/LLVM versions. A library records the kind
/// of machine it was made on; using it on another kind gives a warning, not a failure, since the
/// digests may still match.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rotviz::app {

struct MachineKind {
  std::string cpu_vendor;              ///< /proc/cpuinfo vendor_id, e.g. "GenuineIntel", "AuthenticAMD"
  std::string cpu_model;               ///< model name (recorded, not compared: one kind spans models)
  std::vector<std::string> cpu_flags;  ///< the SIMD features llvmpipe's code generation uses, sorted
  std::string gl_renderer;             ///< e.g. "llvmpipe (LLVM 15.0.6, 128 bits)"
  std::string gl_version;              ///< e.g. "4.5 (Core Profile) Mesa 22.3.6"
};

/// This machine, as golden mode renders (call apply_determinism_settings() first: the vector
/// width is part of the renderer string). Creates a GL context to read the renderer strings.
MachineKind this_machine_kind();

/// GL_RENDERER and GL_VERSION of a fresh context (machine_kind_gl.cpp). The rotviz program, which links no GL, hands every command line that needs them
/// (`diff --hashes`, `golden`) to rotviz-draw (rotviz/app/cli/drawing_program.cpp) and defines this
/// as an internal error (machine_kind_no_gl.cpp).
struct GlStrings {
  std::string renderer;
  std::string version;
};
GlStrings gl_renderer_strings();

nlohmann::json to_json(const MachineKind& kind);
/// Missing keys read as empty.
MachineKind machine_kind_from_json(const nlohmann::json& j);

/// How `recorded` differs from `here` in what changes llvmpipe's output ("CPU vendor AuthenticAMD,
/// here GenuineIntel; …"), or "" when they are the same kind.
std::string machine_kind_difference(const MachineKind& recorded, const MachineKind& here);

}  // namespace rotviz::app
