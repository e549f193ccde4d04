// SPDX-License-Identifier: MIT
// The HTML + JSON report folder, built beside its place and renamed into it (see report.hpp).
#include "rotviz/app/golden/report.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/folder_swap.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/text/percent.hpp"
#include "rotviz/text/xml.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

std::string escape(const std::string& text) { return rotviz::text::xml_escape(text); }

/// A relative path as a URL: every byte but unreserved characters and '/' percent-encoded, so a
/// file name with '#', '?', ':' or a space can never read as anything but a file beside the page.
std::string url(const std::string& path) { return rotviz::text::percent_encoded(path, "/"); }

bool is_rotviz_report(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::json::parse(text.str(), nullptr, false);
  return j.is_object() && j.contains("rotviz_report");
}

std::string figure(const std::string& image, const char* caption) {
  if (image.empty()) return "<figure class=\"none\"><div>none</div><figcaption>" + std::string(caption) + "</figcaption></figure>";
  const std::string u = escape(url(image));
  return "<figure><a href=\"" + u + "\"><img src=\"" + u + "\" alt=\"" + caption + "\" loading=\"lazy\"></a><figcaption>" +
         caption + "</figcaption></figure>";
}

/// ".NAME.KIND.PID" beside `dir` (built by appending: GCC 12 warns falsely on "." + string).
fs::path beside(const fs::path& dir, const char* kind) {
  std::string name(".");
  name += dir.filename().string();
  name += kind;
  name += std::to_string(::getpid());
  return (dir.parent_path().empty() ? fs::path(".") : dir.parent_path()) / name;
}

}  // namespace

ReportFolder::ReportFolder(fs::path final_dir) : final_(std::move(final_dir)) {
  std::error_code ec;
  if (final_.filename().empty()) final_ = final_.parent_path();  // "out/" → "out"
  const std::string where = "--report " + final_.string();
  if (fs::exists(final_, ec)) {
    if (!fs::is_directory(final_, ec)) throw UsageError(where + ": exists and is not a folder");
    if (!fs::is_empty(final_, ec) && !is_rotviz_report(final_))
      throw UsageError(where + ": the folder holds other files, not an earlier rotviz report; give a new folder");
  }
  const fs::path parent = final_.parent_path().empty() ? fs::path(".") : final_.parent_path();
  if (!fs::is_directory(parent, ec))
    throw UsageError(where + ": " + (fs::exists(parent, ec) ? parent.string() + " is not a folder" : "the folder " + parent.string() + " does not exist"));
  temp_ = beside(final_, ".tmp.");
  fs::remove_all(temp_, ec);
  if (!fs::create_directory(temp_, ec) || ec)
    throw UsageError(where + ": cannot write in " + parent.string() + ": " + ec.message());
}

ReportFolder::~ReportFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void ReportFolder::commit(const FolderDiffResult& result, const nlohmann::json& summary, const std::string& title) {
  try {
    render::image::write_file_atomically(temp_ / "summary.json", summary.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", render::image::Durability::process_crash_only);
    render::image::write_file_atomically(temp_ / "index.html", report_html(result, summary, title),
                                  render::image::Durability::process_crash_only);
  } catch (const render::image::FileWriteError& e) {
    throw EnvironmentError(e.what());
  }
  swap_folder_into_place(temp_, final_, "--report " + final_.string());
  committed_ = true;
}

std::string report_html(const FolderDiffResult& result, const nlohmann::json& summary, const std::string& title) {
  std::ostringstream h;
  const bool passed = result.passed();
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
    << escape(title) << (passed ? " — passed" : " — FAILED") << "</title>\n<style>\n"
    << "body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;background:#fafafa}\n"
       "h1{font-size:1.4em}.passed{color:#176e2c}.failed{color:#b00020}\n"
       "table.counts td,table.counts th{padding:.2em .8em;text-align:left}\n"
       "section.file{background:#fff;border:1px solid #ddd;border-left:6px solid #999;margin:1em 0;padding:.6em 1em}\n"
       "section.file.different,section.file.missing,section.file.extra{border-left-color:#b00020}\n"
       "section.file.within-tolerance{border-left-color:#e08a00}section.file.identical{border-left-color:#176e2c}\n"
       "h2{font-size:1.05em;margin:.2em 0;font-family:monospace}.detail{font-family:monospace;margin:.3em 0}\n"
       ".images{display:flex;flex-wrap:wrap;gap:1em}figure{margin:0;max-width:32%;min-width:200px}\n"
       "figure img{max-width:100%;border:1px solid #ccc;background:repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px}\n"
       "figure.none div{width:200px;height:100px;border:1px dashed #bbb;display:flex;align-items:center;justify-content:center;color:#888}\n"
       "figcaption{font-size:.85em;color:#555}code{font-size:.9em}td code{word-break:break-all}\n"
       "</style>\n</head>\n<body>\n";
  h << "<h1>" << escape(title) << ": <span class=\"" << (passed ? "passed\">passed" : "failed\">FAILED")
    << "</span></h1>\n<p>" << escape(counts_line(result)) << "</p>\n";
  h << "<table class=\"counts\">\n";
  for (const char* key : {"golden", "hashes", "actual", "tolerance", "determinism", "machine", "rotviz"}) {
    if (summary.contains(key) && !summary[key].is_null())
      h << "<tr><th>" << key << "</th><td><code>"
        << escape(summary[key].is_string() ? summary[key].get<std::string>() : summary[key].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) << "</code></td></tr>\n";
  }
  h << "</table>\n";
  std::size_t shown = 0;
  for (const FileResult& f : result.files) {
    const bool images = !f.expected_image.empty() || !f.actual_image.empty() || !f.diff_image.empty();
    if (f.status == FileStatus::identical && !images) continue;
    ++shown;
    std::string status = status_name(f.status);
    std::string css = status;
    for (char& c : css) c = c == ' ' ? '-' : c;
    h << "<section class=\"file " << css << "\">\n<h2>" << escape(f.path) << " — " << escape(status) << "</h2>\n";
    if (!f.group.empty()) h << "<p>scene / folder: <code>" << escape(f.group) << "</code></p>\n";
    h << "<p class=\"detail\">" << escape(f.detail) << (f.method.empty() ? "" : " [" + escape(f.method) + "]") << "</p>\n";
    if (f.manifest && f.manifest_differences.size() > 3) {
      h << "<ul>\n";
      for (const auto& d : f.manifest_differences) h << "<li><code>" << escape(d) << "</code></li>\n";
      h << "</ul>\n";
    }
    if (!f.manifest) {
      h << "<div class=\"images\">" << figure(f.expected_image, "expected (golden)") << figure(f.actual_image, "actual")
        << figure(f.diff_image, "difference: magenta over the tolerance, orange within it") << "</div>\n";
    }
    h << "</section>\n";
  }
  if (shown == 0) h << "<p>Every file is identical to its golden.</p>\n";
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace rotviz::app
