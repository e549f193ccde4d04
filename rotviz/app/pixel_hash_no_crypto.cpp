// SPDX-License-Identifier: MIT
// In the rotviz program: hash libraries are read and written only by command lines that run in
// rotviz-draw (`diff --hashes`, `golden`: drawing_program.cpp), so reaching this is a bug,
// reported as one. Without it rotviz would load libcrypto at every start — 3 400 of its 5 500
// symbol bindings, the largest part of `rotviz analyze`'s start-up (bench/analyze_startup.sh).
#include <stdexcept>

#include "rotviz/app/golden/pixel_hash.hpp"

namespace rotviz::app {

std::string pixel_sha256(const render::image::Image&) {
  throw std::logic_error("internal: pixel digests are computed by rotviz-draw, not by rotviz");
}

}  // namespace rotviz::app
