// SPDX-License-Identifier: MIT
#pragma once
/// WORKAROUND(cairo 1.16): keys of a PDF's document information that cairo cannot write. 1.16 sets
/// only Title, Author, Subject, Keywords, Creator and the dates (custom keys came in 1.18). The
/// Info dictionary is replaced by an incremental update (PDF 32000-1:2008 §7.5.6): the same
/// object again with the extra keys, a one-entry cross-reference section and a trailer whose
/// /Prev points at the old one. Readers take the newest; the bytes cairo wrote stay untouched.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rotviz::render::vector {

/// Appends to `pdf` (a complete PDF with a classic cross-reference table and an /Info entry in
/// its last trailer, as cairo writes) an update whose Info dictionary also holds `keys`: names
/// without the slash, values UTF-8 (written as UTF-16BE hex strings). Throws std::runtime_error
/// when `pdf` is not of that shape.
void add_info_keys(std::vector<std::uint8_t>& pdf, const std::vector<std::pair<std::string, std::string>>& keys);

/// A PDF text string for `utf8`: <FEFF…> in UTF-16BE (PDF 32000-1 §7.9.2.2).
std::string pdf_text_string(const std::string& utf8);

}  // namespace rotviz::render::vector
