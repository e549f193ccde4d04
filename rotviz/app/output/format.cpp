// SPDX-License-Identifier: MIT
// Figure file formats (format.hpp).
#include "rotviz/app/output/format.hpp"

#include <algorithm>
#include <cctype>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {

std::string_view format_name(OutputFormat f) {
  switch (f) {
    case OutputFormat::png: return "png";
    case OutputFormat::pdf: return "pdf";
    case OutputFormat::svg: return "svg";
    case OutputFormat::eps: return "eps";
    case OutputFormat::tikz: return "tikz";
  }
  return "png";
}

std::string format_extension(OutputFormat f) { return "." + std::string(format_name(f)); }

OutputFormat parse_format(std::string_view name) {
  for (OutputFormat f : {OutputFormat::png, OutputFormat::pdf, OutputFormat::svg, OutputFormat::eps, OutputFormat::tikz})
    if (name == format_name(f)) return f;
  throw UsageError("--format: \"" + std::string(name) + "\" is not one of png, pdf, svg, eps, tikz");
}

OutputFormat output_format(const std::filesystem::path& path, const std::optional<std::string>& flag) {
  if (flag) return parse_format(*flag);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (OutputFormat f : {OutputFormat::png, OutputFormat::pdf, OutputFormat::svg, OutputFormat::eps, OutputFormat::tikz})
    if (ext == format_extension(f)) return f;
  if (ext.empty())
    throw UsageError("-o: " + path.string() + " has no extension; name it .png, .pdf, .svg, .eps or .tikz, or give --format");
  throw UsageError("-o: " + path.string() + ": unknown extension \"" + path.extension().string() +
                   "\" (png, pdf, svg, eps, tikz; or give --format)");
}

}  // namespace rotviz::app
