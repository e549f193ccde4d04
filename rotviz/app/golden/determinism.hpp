// SPDX-License-Identifier: MIT
#pragma once
/// The environment rotviz pins in golden mode (`rotviz golden …`, `rotviz diff --hashes`), set in
/// the process before any GL context exists (llvmpipe reads these when its screen is created; the
/// renders golden mode starts inherit them), so that a CI runner's own settings or core count do
/// not change a pixel:
///   LP_NUM_THREADS=2            llvmpipe's rasteriser threads (the same count on every machine)
///   LP_NATIVE_VECTOR_WIDTH=128  llvmpipe's SIMD width: 128 bits every x86-64 CPU has, rather than
///                               256 on AVX machines only (the width changes the rounding)
///   GALLIUM_DRIVER=llvmpipe     never softpipe or another software rasteriser
///   LP_PERF, LP_DEBUG, GALLIUM_OVERRIDE_CPU_CAPS unset: they change llvmpipe's code generation
/// What still differs between machine kinds (llvmpipe's rcp/rsqrt approximations, LLVM's choice of
/// instructions for the CPU's features) cannot be pinned: docs/guide/golden.md.

#include <string>
#include <utility>
#include <vector>

namespace rotviz::app {

/// The pinned variables as (name, value); an empty value means "unset".
const std::vector<std::pair<std::string, std::string>>& determinism_settings();

/// setenv/unsetenv every variable of determinism_settings(). Call before the first GL context.
void apply_determinism_settings();

}  // namespace rotviz::app
