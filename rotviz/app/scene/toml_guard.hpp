// SPDX-License-Identifier: MIT
#pragma once
/// WORKAROUND(toml++ 3.3.0): a lexical check of scene text before toml++ parses it, for a defect of toml++ 3.3.0 (Debian 12):
/// its whitespace test reaches __builtin_unreachable() — undefined behaviour — for many non-ASCII
/// code points (U+00A1…U+0499, U+2DAE…U+31A7) wherever it looks for whitespace: after a key, in a
/// table header, after backslashes in multi-line strings (found by fuzz/fuzz_scene;
/// upstream marzer/tomlplusplus #190, #295, fixed by PR #305 after 3.3.0). TOML allows non-ASCII
/// text only inside strings and comments, so anything else is a clean error here instead; and
/// multi-line strings, which a scene has no use for, must be ASCII.

#include <cstddef>
#include <string>
#include <string_view>

namespace rotviz::app {

/// The deepest nesting a scene may have: dotted-key components, table headers, arrays and inline
/// tables counted together (the deepest key of a shipped scene is at 3: [[animation.stages]]'s
/// `show = [...]`). toml++ parses every level by recursion; a bound keeps it far from the stack's
/// end whatever the text (35 000 levels once crashed it).
inline constexpr std::size_t kMaxTomlNesting = 64;

/// Throws UsageError "file:line: …" for a non-ASCII character outside strings and comments or in
/// a multi-line string, a quote inside a bare key or value, a backslash before a non-ASCII
/// character, and nesting deeper than kMaxTomlNesting. A leading UTF-8 BOM is fine.
void check_toml_text(const std::string& text, const std::string& file);

/// `text` (toml++'s description of a parse error, which quotes what it saw) on one line: line
/// breaks and other control characters written as \n, \r, \t, \xNN (found by fuzz/fuzz_scene).
std::string one_line(std::string_view text);

}  // namespace rotviz::app
