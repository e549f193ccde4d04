// SPDX-License-Identifier: MIT
#pragma once
/// Colour measures that check the figure's palettes: CIELAB, the CIEDE2000 colour
/// difference, colour-vision-deficiency simulation, and a label ink that keeps WCAG contrast.
///
/// - sRGB (display values in [0, 1], IEC 61966-2-1) → CIE XYZ (D65) → CIELAB (D65 white).
/// - ΔE₀₀: G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000 color-difference formula:
///   implementation notes, supplementary test data, and mathematical observations", Color Res.
///   Appl. 30 (2005) 21–30, with k_L = k_C = k_H = 1; tests/render/figure/color_science_test.cpp
///   checks the paper's 34 test pairs. Elements that can touch differ by ≥ 20.
/// - Simulated dichromacy: G. M. Machado, M. M. Oliveira, L. A. F. Fernandes, "A physiologically-
///   based model for simulation of color vision deficiency", IEEE TVCG 15 (2009) 1291–1298, the
///   severity-1.0 matrices, applied to linear RGB.

#include <glm/glm.hpp>

namespace rotviz::render::figure {

struct Lab {
  double L = 0, a = 0, b = 0;
};

/// CIELAB (D65) of a display sRGB colour.
Lab srgb_to_lab(glm::vec3 srgb);

/// CIEDE2000 colour difference ΔE₀₀ (k_L = k_C = k_H = 1).
double ciede2000(const Lab& x, const Lab& y);
double ciede2000(glm::vec3 srgb_x, glm::vec3 srgb_y);

enum class ColorVision { deuteranopia, protanopia, tritanopia };
/// How a display sRGB colour looks with full dichromacy `kind` (Machado et al. 2009, severity 1).
glm::vec3 simulate_color_vision(glm::vec3 srgb, ColorVision kind);

/// `color` made darker (on a light background) or lighter (on a dark one), hue kept, just
/// enough for a WCAG contrast of at least `min_ratio` against `background`; `color` itself
/// when it already has it.
glm::vec3 readable_ink(glm::vec3 color, glm::vec3 background, double min_ratio);

}  // namespace rotviz::render::figure
