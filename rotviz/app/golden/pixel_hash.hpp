// SPDX-License-Identifier: MIT
#pragma once
/// The SHA-256 digest of an image's decoded pixels (a hash library's entry, `rotviz golden hash`):
/// the same picture saved by another encoder, at another compression level or with other text
/// chunks has the same digest. What is hashed, in this order:
///   "rotviz-pixels-v1\n", the width and height as 4-byte big-endian integers, then every pixel
///   as R, G, B, A bytes, rows top to bottom, with R = G = B = 0 where A = 0 (a fully transparent
///   pixel's colour is invisible: compare.hpp ignores it too).
/// Computed with OpenSSL's EVP interface (libcrypto).

#include <string>

#include "rotviz/render/image/image.hpp"

namespace rotviz::app {

/// 64 lower-case hex digits.
std::string pixel_sha256(const render::image::Image& image);

}  // namespace rotviz::app
