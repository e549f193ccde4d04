// SPDX-License-Identifier: MIT
#pragma once
/// Supersampling for print: render at factor × the output size, then average each factor×factor
/// block into one pixel (a box / area filter, exact for integer factors).
///
/// The average is taken in linear light with premultiplied alpha:
///   c_lin = srgb_to_linear(c / 255)               (IEC 61966-2-1 transfer function)
///   out_α = Σα / n,   out_c = linear_to_srgb( Σ(α · c_lin) / Σα )     (0 where Σα = 0)
/// Why linear light: the 8-bit values are sRGB-encoded, not proportional to light. A pixel half
/// covered by a white line on black emits half the light of white, which is linear 0.5 = sRGB 188;
/// averaging the encoded values gives 128 (linear 0.22), so thin lines and anti-aliased edges
/// come out too dark and too thin, and the downsampled figure no longer matches the MSAA one.
/// Why premultiplied: the colour of a transparent pixel carries no light. Averaging straight
/// colours mixes a transparent background's (arbitrary, usually black) RGB into every edge of a
/// transparent-background figure, a dark fringe; weighting each colour by its alpha does not.
/// Alpha is coverage, already linear, so it is averaged as it is.
///
/// Encoding back to 8 bits rounds to the nearest sRGB level exactly (a threshold table at the
/// midpoints between levels, not an approximate curve), so a uniform block reproduces itself.

#include "rotviz/render/image/image.hpp"

namespace rotviz::render::image {

/// Requires factor ≥ 1 and both sides of `image` divisible by factor (std::invalid_argument
/// otherwise). factor 1 returns a copy.
Image downsample_box_linear(const Image& image, int factor);

/// The sRGB transfer functions on [0, 1], exposed for tests and for the renderer's own sRGB.
double srgb_to_linear(double encoded);
double linear_to_srgb(double linear);

}  // namespace rotviz::render::image
