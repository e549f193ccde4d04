// SPDX-License-Identifier: MIT
#pragma once
/// Folder mode of `rotviz diff` and the comparison step of `rotviz golden check`: every image
/// (*.png) and animation manifest (manifest*.json) of a golden folder — or of a hash library — is
/// matched by relative path with the actual folder and compared:
///   identical         the decoded pixels are equal (or their SHA-256 matches the library's)
///   within_tolerance  they differ, within --max-delta / --max-pixels / --max-rms
///   different         beyond the tolerance, or of another size, or a manifest that differs
///   missing           a golden with no actual file
///   extra             an actual file with no golden (fails too unless allow_extra: an image
///                     nobody checks is a test nobody runs)
/// Hidden files (rotviz's own .NAME.tmp.PID temporaries among them) and report folders (a folder
/// with index.html and summary.json) are not looked at.
/// A golden or actual file that is not a PNG (or a manifest that is not JSON) is bad input: a
/// UsageError naming it, the whole comparison stops (exit 2), and no report is written.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/app/golden/hash_library.hpp"

namespace rotviz::app {

struct DiffTolerance {
  int max_delta = 0;             ///< levels a channel may differ by without the pixel counting
  double max_share = 0.0;        ///< fraction (0–1) of pixels that may be over max_delta
  std::optional<double> max_rms; ///< RMS (0–255, rotviz/render/image/image_rms.hpp) it may reach
};

enum class FileStatus { identical, within_tolerance, different, missing, extra };
const char* status_name(FileStatus status);  ///< "identical", "within tolerance", …

struct FileResult {
  std::string path;   ///< relative, '/'-separated
  std::string group;  ///< the scene (golden check) or the top folder ("" at the top level)
  bool manifest = false;
  FileStatus status = FileStatus::identical;
  std::string method;  ///< "pixels", "hash", "hash, then pixels" (hybrid), "manifest", ""
  std::string detail;  ///< one line: the metrics or why
  // Image metrics, when both images were decoded and have the same size.
  bool measured = false;
  int max_delta_seen = 0;
  std::size_t pixels_over = 0;
  double share = 0.0;
  double rms = 0.0;
  int width = 0, height = 0;                  ///< the actual image's size
  int golden_width = 0, golden_height = 0;    ///< the golden's (0 when there is none)
  std::vector<std::string> manifest_differences;
  // Copies for a report, relative to the report folder ("" when not written).
  std::string expected_image, actual_image, diff_image;
  double seconds = 0.0;  ///< time spent comparing (JUnit's time)
  bool failed() const { return status == FileStatus::different || status == FileStatus::missing || status == FileStatus::extra; }
};

struct FolderDiffRequest {
  std::optional<std::filesystem::path> golden_dir;  ///< golden images (absent: hashes alone)
  const HashLibrary* hashes = nullptr;              ///< a hash library (with golden_dir: hybrid)
  std::filesystem::path actual_dir;
  DiffTolerance tolerance;
  /// Only these relative paths (files, or folders and all beneath) take part; empty = all. The
  /// value is the group of the files under it.
  std::map<std::string, std::string> roots;
  bool allow_extra = false;
  /// Report images: written under report_dir/images/ for every failing or inexact file (every
  /// file with all_images).
  std::optional<std::filesystem::path> report_dir;
  bool all_images = false;
  /// --out DIR: a diff image DIR/<path>.diff.png for every file that is not identical.
  std::optional<std::filesystem::path> diff_out_dir;
};

struct FolderDiffResult {
  std::vector<FileResult> files;  ///< sorted by path
  std::size_t count(FileStatus status) const;
  bool passed() const;
};

/// Throws UsageError for bad input (see above) and EnvironmentError when an image cannot be written.
FolderDiffResult diff_folders(const FolderDiffRequest& request);

/// "different  a/b.png: 1234 pixels (0.95%) differ by more than 0; largest difference 255; RMS 12.3 (480x270)"
std::string result_line(const FileResult& file);
/// "12 files: 9 identical, 1 within tolerance, 1 different, 1 missing"
std::string counts_line(const FolderDiffResult& result);

/// The JSON summary (report's summary.json, `--json`): context's keys, then "passed", "counts", "files".
nlohmann::json summary_json(const FolderDiffResult& result, nlohmann::json context);

}  // namespace rotviz::app
