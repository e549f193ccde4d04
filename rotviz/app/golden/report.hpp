// SPDX-License-Identifier: MIT
#pragma once
/// `--report DIR` of `rotviz diff` (folder mode) and `rotviz golden check`: a folder a CI uploads
/// as an artifact and a person opens in a browser:
///   DIR/index.html    one page, no JavaScript, no external resource (styles inline): the counts,
///                     then for every failing or inexact file (every file with --all) its metrics
///                     and the expected, actual and diff images side by side
///   DIR/summary.json  the same as data (rotviz/app/golden/folder_diff.hpp summary_json)
///   DIR/images/…      the images, as files beside the page (not data: URIs: a 60-frame animation
///                     would make a page of tens of MB that a browser parses before showing any)
/// The report is built in a hidden temporary folder beside DIR and renamed into place when it is
/// complete, so DIR is never a partial report; a failed run removes the temporary. An existing
/// DIR is replaced only when it is empty or an earlier rotviz report (it has a summary.json with
/// "rotviz_report"), never a folder of the user's own files.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rotviz/app/golden/folder_diff.hpp"

namespace rotviz::app {

class ReportFolder {
 public:
  /// Checks `final_dir` and creates the temporary folder. Throws UsageError when DIR is a file or
  /// a folder of other files, or when the temporary cannot be created (naming the folder and why).
  explicit ReportFolder(std::filesystem::path final_dir);
  ~ReportFolder();  ///< removes the temporary unless committed
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;

  /// Where the report is being built (FolderDiffRequest::report_dir).
  const std::filesystem::path& building() const { return temp_; }
  const std::filesystem::path& final_dir() const { return final_; }

  /// Writes index.html and summary.json and renames the folder into place.
  void commit(const FolderDiffResult& result, const nlohmann::json& summary, const std::string& title);

 private:
  std::filesystem::path final_, temp_;
  bool committed_ = false;
};

/// The HTML page (exposed for tests of the escaping).
std::string report_html(const FolderDiffResult& result, const nlohmann::json& summary, const std::string& title);

}  // namespace rotviz::app
