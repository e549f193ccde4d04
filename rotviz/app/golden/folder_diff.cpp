// SPDX-License-Identifier: MIT
// Comparing folders of goldens and actual images by relative path (see folder_diff.hpp).
#include "rotviz/app/golden/folder_diff.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/golden/manifest_compare.hpp"
#include "rotviz/app/golden/pixel_hash.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/image/compare.hpp"
#include "rotviz/render/image/image_rms.hpp"
#include "rotviz/render/image/png.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

bool is_manifest(const std::string& name) {
  return name.rfind("manifest", 0) == 0 && name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0;
}

bool is_image(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0;
}

/// The compared files under `root` (relative, '/'-separated), hidden ones skipped.
std::set<std::string> list_files(const fs::path& root, bool manifests) {
  std::set<std::string> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(root, ec), end;
  if (ec) throw UsageError(root.string() + ": cannot read the folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw UsageError(root.string() + ": cannot read the folder: " + ec.message());
    const std::string name = it->path().filename().string();
    if (!name.empty() && name.front() == '.') {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    // A report written into a compared folder (--report actual/report) is not compared itself.
    if (it->is_directory(ec) && fs::is_regular_file(it->path() / "summary.json", ec) &&
        fs::is_regular_file(it->path() / "index.html", ec)) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec)) continue;
    if (is_image(name) || (manifests && is_manifest(name)))
      files.insert(it->path().lexically_relative(root).generic_string());
  }
  return files;
}

/// The group of `path` when it is under one of `roots`, else nullopt; with no roots, its top folder.
std::optional<std::string> group_of(const std::string& path, const std::map<std::string, std::string>& roots) {
  if (roots.empty()) {
    const auto slash = path.find('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash);
  }
  for (const auto& [root, group] : roots) {
    if (path == root || (path.size() > root.size() && path.compare(0, root.size(), root) == 0 && path[root.size()] == '/'))
      return group;
  }
  return std::nullopt;
}

render::image::Image load(const fs::path& file, const char* role) {
  try {
    return render::image::load_png(file);
  } catch (const render::image::PngError& e) {
    throw UsageError(std::string(role) + " image: " + e.what());  // "<what> (<path>)"
  }
}

nlohmann::json load_json(const fs::path& file, const char* role) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error&) {
    throw UsageError(std::string(role) + " manifest " + file.string() + " is not JSON");
  }
}

std::string format(const char* pattern, double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

void make_parent(const fs::path& file) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) throw EnvironmentError("cannot create the folder " + file.parent_path().string() + ": " + ec.message());
}

void copy_for_report(const fs::path& from, const fs::path& to) {
  make_parent(to);
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw EnvironmentError("cannot write " + to.string() + ": " + ec.message());
}

void save_diff(const fs::path& to, const render::image::Image& expected, const render::image::Image& actual, int max_delta) {
  make_parent(to);
  try {
    render::image::save_png(to, render::image::make_diff_image(expected, actual, max_delta));
  } catch (const render::image::FileWriteError& e) {
    throw EnvironmentError(e.what());
  }
}

class Comparer {
 public:
  explicit Comparer(const FolderDiffRequest& r) : r_(r) {}

  FileResult compare(const std::string& path, bool golden_file, bool actual_file) {
    const auto start = std::chrono::steady_clock::now();
    FileResult f;
    f.path = path;
    f.manifest = is_manifest(fs::path(path).filename().string());
    const auto hash = r_.hashes ? r_.hashes->images.find(path) : decltype(r_.hashes->images.end()){};
    const bool in_library = r_.hashes && hash != r_.hashes->images.end();
    if (!actual_file) {
      f.status = FileStatus::missing;
      f.detail = "no actual file (the golden has one)";
      if (golden_file && !f.manifest && r_.report_dir) f.expected_image = copy_image(golden(path), path, "expected");
    } else if (!golden_file && !in_library) {
      f.status = FileStatus::extra;
      f.detail = "no golden for this file";
      if (!f.manifest && r_.report_dir) f.actual_image = copy_image(actual(path), path, "actual");
    } else if (f.manifest) {
      f.method = "manifest";
      f.manifest_differences = compare_manifests(load_json(golden(path), "golden"), load_json(actual(path), "actual"));
      f.status = f.manifest_differences.empty() ? FileStatus::identical : FileStatus::different;
      if (f.manifest_differences.empty()) f.detail = "frame count and parameters match";
      for (std::size_t i = 0; i < f.manifest_differences.size() && i < 3; ++i)
        f.detail += (i ? "; " : "") + f.manifest_differences[i];
    } else {
      compare_image(f, golden_file, in_library ? &hash->second : nullptr);
    }
    f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return f;
  }

 private:
  fs::path golden(const std::string& path) const { return *r_.golden_dir / fs::path(path); }
  fs::path actual(const std::string& path) const { return r_.actual_dir / fs::path(path); }

  /// Copies `from` into the report as images/<path>.<role>.png; returns that relative name.
  std::string copy_image(const fs::path& from, const std::string& path, const char* role) {
    const std::string name = "images/" + path + "." + role + ".png";
    copy_for_report(from, *r_.report_dir / name);
    return name;
  }

  void compare_image(FileResult& f, bool golden_file, const std::string* digest) {
    const render::image::Image actual_image = load(actual(f.path), "actual");
    f.width = actual_image.width;
    f.height = actual_image.height;
    const std::string size = "(" + std::to_string(f.width) + "x" + std::to_string(f.height) + ")";
    if (digest) {
      if (pixel_sha256(actual_image) == *digest) {
        f.method = "hash";
        f.status = FileStatus::identical;
        f.detail = "SHA-256 of the pixels matches the library " + size;
        if (r_.all_images && r_.report_dir) f.actual_image = copy_image(actual(f.path), f.path, "actual");
        return;
      }
      if (!golden_file) {
        f.method = "hash";
        f.status = FileStatus::different;
        f.detail = "SHA-256 of the pixels differs from the library's (no golden image to compare with) " + size;
        if (r_.report_dir) f.actual_image = copy_image(actual(f.path), f.path, "actual");
        return;
      }
      f.method = "hash, then pixels";
    } else {
      f.method = "pixels";
    }
    const render::image::Image golden_image = load(golden(f.path), "golden");
    f.golden_width = golden_image.width;
    f.golden_height = golden_image.height;
    const bool sized = golden_image.width == actual_image.width && golden_image.height == actual_image.height;
    if (!sized) {
      f.status = FileStatus::different;
      f.detail = "size " + std::to_string(f.width) + "x" + std::to_string(f.height) + ", the golden's " +
                 std::to_string(f.golden_width) + "x" + std::to_string(f.golden_height);
    } else {
      const DiffTolerance& t = r_.tolerance;
      const render::image::CompareResult c = render::image::compare_images(golden_image, actual_image, {t.max_delta, t.max_share});
      f.measured = true;
      f.max_delta_seen = c.max_delta_seen;
      f.pixels_over = c.pixels_over;
      f.share = c.share;
      f.rms = c.identical ? 0.0 : render::image::rms_difference(golden_image, actual_image);
      const bool rms_ok = !t.max_rms || f.rms <= *t.max_rms;
      f.status = c.identical ? FileStatus::identical
                 : (c.within_tolerance && rms_ok) ? FileStatus::within_tolerance
                                                  : FileStatus::different;
      if (c.identical) {
        f.detail = "identical " + size;
      } else {
        f.detail = std::to_string(c.pixels_over) + " pixels (" + format("%.4g%%", c.share * 100.0) +
                   ") differ by more than " + std::to_string(t.max_delta) + "; largest difference " +
                   std::to_string(c.max_delta_seen) + "; RMS " + format("%.4g", f.rms) +
                   (t.max_rms && !rms_ok ? format(" > %.4g", *t.max_rms) : "") + " " + size;
      }
    }
    const bool show = f.status != FileStatus::identical || r_.all_images;
    if (show && r_.report_dir) {
      f.expected_image = copy_image(golden(f.path), f.path, "expected");
      f.actual_image = copy_image(actual(f.path), f.path, "actual");
      if (sized) {
        f.diff_image = "images/" + f.path + ".diff.png";
        save_diff(*r_.report_dir / f.diff_image, golden_image, actual_image, r_.tolerance.max_delta);
      }
    }
    if (sized && f.status != FileStatus::identical && r_.diff_out_dir) {
      save_diff(*r_.diff_out_dir / (f.path.substr(0, f.path.size() - 4) + ".diff.png"), golden_image, actual_image,
                r_.tolerance.max_delta);
    }
  }

  const FolderDiffRequest& r_;
};

}  // namespace

const char* status_name(FileStatus status) {
  switch (status) {
    case FileStatus::identical: return "identical";
    case FileStatus::within_tolerance: return "within tolerance";
    case FileStatus::different: return "different";
    case FileStatus::missing: return "missing";
    case FileStatus::extra: return "extra";
  }
  return "?";
}

std::size_t FolderDiffResult::count(FileStatus status) const {
  return static_cast<std::size_t>(
      std::count_if(files.begin(), files.end(), [&](const FileResult& f) { return f.status == status; }));
}

bool FolderDiffResult::passed() const {
  return std::none_of(files.begin(), files.end(), [](const FileResult& f) { return f.failed(); });
}

FolderDiffResult diff_folders(const FolderDiffRequest& request) {
  std::set<std::string> golden_files, expected, actual_files;
  if (request.golden_dir) golden_files = list_files(*request.golden_dir, true);
  expected = golden_files;
  if (request.hashes) {
    for (const auto& [path, digest] : request.hashes->images) expected.insert(path);
  }
  // Hashes alone cover images only: the actual folder's manifests are then not looked at.
  actual_files = list_files(request.actual_dir, request.golden_dir.has_value());
  std::set<std::string> all = expected;
  all.insert(actual_files.begin(), actual_files.end());

  FolderDiffResult result;
  Comparer comparer(request);
  for (const auto& path : all) {
    const auto group = group_of(path, request.roots);
    if (!group) continue;
    FileResult f = comparer.compare(path, golden_files.count(path) > 0, actual_files.count(path) > 0);
    if (f.status == FileStatus::extra && request.allow_extra) continue;
    f.group = *group;
    result.files.push_back(std::move(f));
  }
  return result;
}

std::string result_line(const FileResult& f) {
  std::string status = status_name(f.status);
  status.resize(std::max<std::size_t>(status.size(), 16), ' ');
  return status + " " + f.path + ": " + f.detail;
}

std::string counts_line(const FolderDiffResult& r) {
  std::string line = std::to_string(r.files.size()) + (r.files.size() == 1 ? " file" : " files");
  std::string parts;
  for (const FileStatus s : {FileStatus::identical, FileStatus::within_tolerance, FileStatus::different,
                             FileStatus::missing, FileStatus::extra}) {
    if (const std::size_t n = r.count(s)) parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + status_name(s);
  }
  return parts.empty() ? line : line + ": " + parts;
}

nlohmann::json summary_json(const FolderDiffResult& result, nlohmann::json context) {
  nlohmann::json files = nlohmann::json::array();
  for (const FileResult& f : result.files) {
    nlohmann::json j{{"path", f.path}, {"group", f.group}, {"kind", f.manifest ? "manifest" : "image"},
                     {"status", status_name(f.status)}, {"failed", f.failed()}, {"method", f.method},
                     {"detail", f.detail}};
    if (f.measured) {
      j["max_delta"] = f.max_delta_seen;
      j["pixels_over"] = f.pixels_over;
      j["share"] = f.share;
      j["rms"] = f.rms;
    }
    if (f.width) j["size"] = {f.width, f.height};
    if (f.golden_width) j["golden_size"] = {f.golden_width, f.golden_height};
    if (f.manifest) j["differences"] = f.manifest_differences;
    nlohmann::json images = nlohmann::json::object();
    if (!f.expected_image.empty()) images["expected"] = f.expected_image;
    if (!f.actual_image.empty()) images["actual"] = f.actual_image;
    if (!f.diff_image.empty()) images["diff"] = f.diff_image;
    if (!images.empty()) j["images"] = images;
    files.push_back(j);
  }
  nlohmann::json counts;
  for (const FileStatus s : {FileStatus::identical, FileStatus::within_tolerance, FileStatus::different,
                             FileStatus::missing, FileStatus::extra}) {
    std::string key = status_name(s);
    std::replace(key.begin(), key.end(), ' ', '_');
    counts[key] = result.count(s);
  }
  counts["total"] = result.files.size();
  context["passed"] = result.passed();
  context["counts"] = counts;
  context["files"] = files;
  return context;
}

}  // namespace rotviz::app
