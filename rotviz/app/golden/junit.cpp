// SPDX-License-Identifier: MIT
// JUnit XML for CI test reporters (see junit.hpp).
#include "rotviz/app/golden/junit.hpp"

#include <cstdio>
#include <sstream>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/text/xml.hpp"

namespace rotviz::app {
namespace {

std::string xml(const std::string& text) { return rotviz::text::xml_escape(text); }

std::string seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", s);
  return buffer;
}

}  // namespace

std::string junit_xml(const FolderDiffResult& result, const std::string& suite_name) {
  std::size_t failures = 0;
  double total = 0;
  for (const FileResult& f : result.files) {
    failures += f.failed() ? 1 : 0;
    total += f.seconds;
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"" << xml(suite_name) << "\" tests=\"" << result.files.size() << "\" failures=\"" << failures
    << "\" errors=\"0\" time=\"" << seconds(total) << "\">\n";
  x << "  <testsuite name=\"" << xml(suite_name) << "\" tests=\"" << result.files.size() << "\" failures=\"" << failures
    << "\" errors=\"0\" skipped=\"0\" time=\"" << seconds(total) << "\">\n";
  for (const FileResult& f : result.files) {
    const std::string classname = "rotviz.golden" + (f.group.empty() ? std::string() : "." + f.group);
    x << "    <testcase classname=\"" << xml(classname) << "\" name=\"" << xml(f.path) << "\" time=\"" << seconds(f.seconds)
      << "\"";
    if (f.failed()) {
      x << ">\n      <failure message=\"" << xml(std::string(status_name(f.status)) + ": " + f.detail) << "\" type=\""
        << status_name(f.status) << "\">" << xml(result_line(f));
      for (const auto& d : f.manifest_differences) x << "\n" << xml(d);
      x << "</failure>\n    </testcase>\n";
    } else if (f.status == FileStatus::within_tolerance) {
      x << ">\n      <system-out>" << xml(result_line(f)) << "</system-out>\n    </testcase>\n";
    } else {
      x << "/>\n";
    }
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

void write_junit(const std::filesystem::path& file, const FolderDiffResult& result, const std::string& suite_name) {
  try {
    render::image::write_file_atomically(file, junit_xml(result, suite_name));
  } catch (const render::image::FileWriteError& e) {
    throw EnvironmentError("--junit: " + std::string(e.what()));
  }
}

}  // namespace rotviz::app
