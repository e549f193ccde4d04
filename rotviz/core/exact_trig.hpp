// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/exact_trig.hpp — sin φ, cos φ and 1 − cos φ with the quarter turns exact.
///
/// A user's 90°, 180° or 360° reaches core as the double k·fl(π/2) (the app reduces degrees
/// modulo 360° in decimal first, number_parsing.hpp). std::cos(fl(π/2)) is 6.1e-17, not 0, so a
/// quarter turn would come out as a matrix with 6e-17 entries and 360° as a tiny turn about some
/// axis. fl(π/2) is within half an ulp (1.1e-16) of π/2, i.e. within its own rounding, so the
/// doubles k·fl(π/2) (|k| ≤ 2²⁰, computed as that product) are taken as exactly k quarter turns.
/// Every other angle is std::sin / std::cos (glibc reduces modulo 2π exactly).

namespace rotviz::core {

struct SinCos {
  double sin = 0.0, cos = 1.0;
  double one_minus_cos = 0.0;  ///< 1 − cos φ = 2 sin²(φ/2), without cancellation at small φ
};

/// sin, cos and 1 − cos of angle_rad, exact at the doubles k·fl(π/2).
SinCos sin_cos(double angle_rad);

/// sin(φ/2) and cos(φ/2), exact at the same doubles φ = k·fl(π/2): there φ/2 is k·45°, and
/// its sine and cosine are 0, ±1 or ±√½ (rounded once, equal in size), so tan(φ/2) is exactly
/// 0, ±1 or infinite — the Gibbs vector of 90° about x is exactly x.
SinCos sin_cos_of_half(double angle_rad);

/// The double a user's k quarter turns (k·90°) become: k·fl(π/2), rounded once.
double quarter_turns_rad(double k);

}  // namespace rotviz::core
