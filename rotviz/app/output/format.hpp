// SPDX-License-Identifier: MIT
#pragma once
/// The file format of a figure: from -o's extension (.png, .pdf, .svg, .eps, .tikz, any case), or
/// --format png|pdf|svg|eps|tikz, which overrides it. An unknown or missing extension without
/// --format is a usage error naming the path, never a silent PNG.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace rotviz::app {

enum class OutputFormat { png, pdf, svg, eps, tikz };

/// "png", "pdf", "svg", "eps", "tikz".
std::string_view format_name(OutputFormat f);
/// ".png", ….
std::string format_extension(OutputFormat f);
/// --format's value; throws UsageError naming the flag for any other.
OutputFormat parse_format(std::string_view name);
/// The format of `path` given --format `flag` (nullopt: from the extension).
OutputFormat output_format(const std::filesystem::path& path, const std::optional<std::string>& flag);

}  // namespace rotviz::app
