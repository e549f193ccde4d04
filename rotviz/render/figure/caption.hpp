// SPDX-License-Identifier: MIT
#pragma once
/// What a stage caption may hold: one line of the panel (kMaxCaptionChars, panel.hpp) in the
/// characters the panel's text font has. The scene reader checks captions with this before any
/// backend is loaded; the GL overlay builds its text font's glyph ranges from the same words.

#include <optional>
#include <string_view>

namespace rotviz::render::figure {

/// Beyond printable ASCII and the panel's own words (panel_words), what a stage caption may use:
/// Greek, sub- and superscripts, and the signs of the notes.
inline constexpr const char* kCaptionGlyphs =
    "αβγδεθλμπρστφχψωΦΩ ₀₁₂₃₄₅₆₇₈₉ ⁰¹²³⁺⁻ ⊥ ∥ · × − ± → ← ↦ ≈ ≠ ≤ ≥ ∈ ‖ ° § — – … ’ “ ” é";

/// The first code point of UTF-8 `text` the panel's text font cannot print — one outside printable
/// ASCII, panel_words() and kCaptionGlyphs — or nullopt when it prints all of it.
std::optional<char32_t> unprintable_in_panel(std::string_view text);

}  // namespace rotviz::render::figure
