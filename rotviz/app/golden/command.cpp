// SPDX-License-Identifier: MIT
// `rotviz golden check|update|hash`: golden-image testing of scenes in one command for users' CI.
//
//   rotviz golden check SCENES... --goldens DIR [--hashes H] [tolerance] [--report DIR [--all]] [--junit FILE]
//   rotviz golden update SCENES... --goldens DIR
//   rotviz golden hash DIR [-o hashes.json]
//
// A scene with an [animation] table is checked as its animation (DIR/NAME/frame_NNNN.png and
// DIR/NAME/manifest.json), any other as its still (DIR/NAME.png). The pictures are drawn by this
// executable's own `render` and `animate` commands, run as children with the determinism settings
// (rotviz/app/golden/determinism.hpp) in their environment, so golden mode draws exactly what a user's
// `rotviz render` draws. Exit codes: 0 passed / done, 1 a file differs, is missing or has no
// golden, 2 any error (one line on stderr; no report, no golden written).
#include <CLI/CLI.hpp>
#include <toml++/toml.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "rotviz/app/base/child_process.hpp"
#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/golden/determinism.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/golden/folder_diff_command.hpp"
#include "rotviz/app/golden/hash_library.hpp"
#include "rotviz/app/golden/machine_kind.hpp"
#include "rotviz/app/golden/manifest_compare.hpp"
#include "rotviz/app/golden/pixel_hash.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/app/golden/tolerance_flags.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/image/compare.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

struct GoldenOptions {
  std::vector<std::string> scenes;
  std::optional<std::string> goldens, hashes, report, junit, out, max_rms;
  std::string max_delta = "0", max_pixels = "0";
  std::vector<std::string> allow_paths;
  bool all = false, json = false, quiet = false;
};

struct GoldenScene {
  std::string file;
  std::string name;
  bool animated = false;
  std::string root() const { return animated ? name : name + ".png"; }  ///< its goldens, relative
};

/// Loads every scene (every error before any work) and decides still or animation.
std::vector<GoldenScene> load_scenes(const GoldenOptions& o) {
  std::vector<fs::path> allowed;
  for (const auto& p : o.allow_paths) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(p, ec);
    if (ec || !fs::is_directory(canonical)) throw UsageError("--allow-path " + p + ": not a folder");
    allowed.push_back(canonical);
  }
  std::vector<GoldenScene> scenes;
  std::map<std::string, std::string> names;
  for (const auto& file : o.scenes) {
    const Scene scene = load_scene(file, allowed);
    GoldenScene s{file, scene.name, false};
    s.animated = toml::parse(scene.source_text).contains("animation");  // load_scene has validated the text
    if (const auto [it, fresh] = names.emplace(s.name, file); !fresh)
      throw UsageError(file + ": its goldens would be named \"" + s.name + "\" as those of " + it->second + "; rename one");
    scenes.push_back(s);
  }
  return scenes;
}

/// A private folder for the actual pictures, removed at the end.
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "rotviz-golden.XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw EnvironmentError("cannot create a temporary folder in " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void run_child(const std::vector<std::string>& args, const std::string& what) {
  const ChildResult r = run_self(args);
  if (r.status == 0) return;
  std::string line = r.last_line();
  if (line.rfind("rotviz: error: ", 0) == 0) line = line.substr(15);
  const std::string message = what + ": " + (line.empty() ? "exit status " + std::to_string(r.status) : line);
  if (r.status == kExitBadInput) throw UsageError(message);
  throw EnvironmentError(message);
}

/// Draws every scene into `dir` as golden mode lays them out, through `rotviz render` (all stills
/// in one process: one GL context) and `rotviz animate` (one process per animation).
void render_scenes(const std::vector<GoldenScene>& scenes, const GoldenOptions& o, const fs::path& dir) {
  std::vector<std::string> allow;
  for (const auto& p : o.allow_paths) allow.insert(allow.end(), {"--allow-path", p});
  std::vector<std::string> stills{"render"};
  std::size_t still_count = 0;
  for (const auto& s : scenes) {
    if (s.animated) {
      std::vector<std::string> args{"animate", s.file, "-q", "-o", (dir / s.name).string()};
      args.insert(args.end(), allow.begin(), allow.end());
      if (!o.quiet) std::fprintf(stderr, "rotviz golden: animating %s\n", s.file.c_str());
      run_child(args, "animating " + s.file);
    } else {
      stills.push_back(s.file);
      ++still_count;
    }
  }
  if (still_count == 0) return;
  stills.insert(stills.end(), {"-q", "-o", still_count == 1 ? (dir / (scenes[0].name + ".png")).string() : dir.string()});
  if (still_count == 1) {
    for (const auto& s : scenes) {
      if (!s.animated) stills.back() = (dir / (s.name + ".png")).string();
    }
  }
  stills.insert(stills.end(), allow.begin(), allow.end());
  if (!o.quiet) std::fprintf(stderr, "rotviz golden: rendering %zu still%s\n", still_count, still_count == 1 ? "" : "s");
  run_child(stills, "rendering");
}

int golden_check(const GoldenOptions& o) {
  apply_determinism_settings();
  FolderRun run;
  if (!o.goldens && !o.hashes) throw UsageError("--goldens DIR (or --hashes hashes.json) is required");
  if (o.goldens) run.golden_dir = *o.goldens;
  if (o.hashes) run.hashes_file = *o.hashes;
  run.tolerance = parse_tolerance(o.max_delta, o.max_pixels, o.max_rms);
  if (o.report) run.report_dir = *o.report;
  if (o.junit) run.junit_file = *o.junit;
  if (o.out) run.out_dir = *o.out;
  if (o.all && !o.report) throw UsageError("--all: only with --report DIR");
  run.all = o.all;
  run.json = o.json;
  run.quiet = o.quiet;
  run.title = "rotviz golden check";
  run.prefix = "rotviz golden";
  if (run.golden_dir) {
    std::error_code ec;
    if (!fs::is_directory(*run.golden_dir, ec))
      throw UsageError("--goldens " + run.golden_dir->string() + ": " +
                       (fs::exists(*run.golden_dir, ec) ? "not a folder" : "no such folder (make the goldens with `rotviz golden update`)"));
  }
  const auto scenes = load_scenes(o);
  for (const auto& s : scenes) run.input_files.emplace_back(s.file);  // never an output: checked before any work
  check_folder_run(run);
  nlohmann::json scene_list = nlohmann::json::array();
  for (const auto& s : scenes) {
    run.roots[s.root()] = s.name;
    scene_list.push_back({{"name", s.name}, {"file", s.file}, {"kind", s.animated ? "animation" : "still"}});
  }
  nlohmann::json determinism = nlohmann::json::object();
  for (const auto& [name, value] : determinism_settings()) determinism[name] = value.empty() ? nlohmann::json() : nlohmann::json(value);
  run.context["determinism"] = determinism;
  run.context["scenes"] = scene_list;
  run.context["actual"] = "rendered from the scenes (a temporary folder, removed afterwards)";

  TempFolder actual;
  render_scenes(scenes, o, actual.path());
  run.actual_dir = actual.path();
  const FolderDiffResult result = run_folder_comparison(run);
  // Name every failing scene, with its file, so that a CI log says what to look at.
  for (const auto& s : scenes) {
    std::size_t failed = 0, total = 0;
    for (const auto& f : result.files) {
      if (f.group != s.name) continue;
      ++total;
      failed += f.failed() ? 1 : 0;
    }
    if (failed && !o.json)
      std::printf("FAILED scene %s (%s): %zu of %zu files\n", text::printable(s.name).c_str(), text::printable(s.file).c_str(),
                  failed, total);
  }
  return result.passed() ? kExitOk : kExitFailure;
}

std::string size_text(std::uintmax_t bytes) {
  char buffer[32];
  if (bytes < 1024) std::snprintf(buffer, sizeof buffer, "%ju B", bytes);
  else std::snprintf(buffer, sizeof buffer, "%.1f KB", static_cast<double>(bytes) / 1024.0);
  return buffer;
}

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
  try {
    return render::image::read_file_bytes(file);
  } catch (const render::image::PngError& e) {
    throw EnvironmentError(e.what());
  }
}

/// Why `golden` must be replaced by `fresh`, or "" when it shows the same (pixels, or a
/// manifest's frames and parameters): such a golden is left as it is, byte for byte, even when
/// its metadata (rotviz version, scene text) would differ, so that an upgrade that changes no
/// pixel changes no file.
std::string change_of(const fs::path& golden, const std::vector<std::uint8_t>& fresh_bytes) {
  const std::vector<std::uint8_t> old_bytes = read_bytes(golden);
  if (old_bytes == fresh_bytes) return "";
  if (golden.extension() == ".json") {
    const auto old_json = nlohmann::json::parse(old_bytes.begin(), old_bytes.end(), nullptr, false);
    const auto new_json = nlohmann::json::parse(fresh_bytes.begin(), fresh_bytes.end(), nullptr, false);
    if (old_json.is_discarded()) return "the golden was not JSON";
    const auto d = compare_manifests(old_json, new_json, 2);
    std::string text;
    for (const auto& s : d) text += (text.empty() ? "" : "; ") + s;
    return text;
  }
  render::image::Image old_image;
  try {
    old_image = render::image::decode_png(old_bytes);
  } catch (const render::image::PngError&) {
    return "the golden was not a PNG";
  }
  const render::image::Image new_image = render::image::decode_png(fresh_bytes);
  if (old_image.width != new_image.width || old_image.height != new_image.height)
    return "size " + std::to_string(old_image.width) + "x" + std::to_string(old_image.height) + " -> " +
           std::to_string(new_image.width) + "x" + std::to_string(new_image.height);
  const auto c = render::image::compare_images(old_image, new_image);
  if (c.identical) return "";
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%zu pixels (%.4g%%) changed, largest difference %d", c.pixels_over,
                c.share * 100.0, c.max_delta_seen);
  return buffer;
}

/// Refuses (UsageError) a symbolic link on the way from `goldens` to `rel`: update never
/// writes, reads for removal or removes through one (a committed link may point anywhere).
void refuse_links(const fs::path& goldens, const std::string& rel) {
  fs::path p = goldens;
  std::error_code ec;
  for (const auto& part : fs::path(rel)) {
    p /= part;
    if (fs::is_symlink(p, ec)) {
      throw UsageError("--goldens: " + p.string() + " is a symbolic link; golden update writes and removes only "
                       "real files inside the goldens folder (replace the link by a folder or a file)");
    }
  }
}

/// The golden files `update` owns for `s`, relative to `goldens`: NAME.png, and NAME/manifest.json
/// with the frames that manifest lists. Nothing else under the goldens folder is ever removed.
std::set<std::string> golden_files_of(const fs::path& goldens, const GoldenScene& s) {
  std::set<std::string> files;
  std::error_code ec;
  const auto owned = [&](const std::string& rel) {
    const fs::path p = goldens / rel;
    return fs::is_regular_file(fs::symlink_status(p, ec)) && !fs::is_symlink(goldens / s.name, ec);
  };
  if (owned(s.name + ".png")) files.insert(s.name + ".png");
  const std::string manifest = s.name + "/manifest.json";
  if (!owned(manifest)) return files;
  files.insert(manifest);
  std::vector<std::uint8_t> bytes;
  try {
    bytes = render::image::read_file_bytes(goldens / manifest);
  } catch (const std::exception&) {
    return files;
  }
  const auto j = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (!j.is_object() || !j.contains("frames") || !j["frames"].is_array()) return files;
  for (const auto& f : j["frames"]) {
    if (!f.is_object() || !f.contains("file") || !f["file"].is_string()) continue;
    const std::string name = f["file"].get<std::string>();
    // A plain file name beside the manifest; anything with a folder part is not a frame of ours.
    if (name.empty() || name.front() == '.' || name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
      continue;
    if (owned(s.name + "/" + name)) files.insert(s.name + "/" + name);
  }
  return files;
}

int golden_update(const GoldenOptions& o) {
  apply_determinism_settings();
  if (!o.goldens) throw UsageError("--goldens DIR is required");
  const fs::path goldens(*o.goldens);
  std::error_code ec;
  if (fs::exists(goldens, ec) && !fs::is_directory(goldens, ec)) throw UsageError("--goldens " + goldens.string() + ": not a folder");
  const auto scenes = load_scenes(o);
  TempFolder fresh;
  render_scenes(scenes, o, fresh.path());
  fs::create_directories(goldens, ec);
  if (!fs::is_directory(goldens)) throw EnvironmentError("--goldens: cannot create the folder " + goldens.string() + ": " + ec.message());

  std::size_t added = 0, changed = 0, kept = 0, removed = 0;
  std::vector<std::set<std::string>> produced_of, owned_of;  // owned: read before the new manifest replaces the old
  for (const auto& s : scenes) {  // every path checked before the first file is written
    std::set<std::string> produced;
    if (s.animated) {
      for (const auto& e : fs::directory_iterator(fresh.path() / s.name)) {
        const std::string name = e.path().filename().string();
        if (name.front() != '.' && e.is_regular_file()) produced.insert(s.name + "/" + name);
      }
    } else {
      produced.insert(s.name + ".png");
    }
    for (const auto& rel : produced) refuse_links(goldens, rel);
    std::set<std::string> owned = golden_files_of(goldens, s);
    for (const auto& rel : owned) refuse_links(goldens, rel);
    produced_of.push_back(std::move(produced));
    owned_of.push_back(std::move(owned));
  }
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const GoldenScene& s = scenes[i];
    const std::set<std::string>& produced = produced_of[i];
    for (const auto& rel : produced) {
      const fs::path target = goldens / rel;
      const std::vector<std::uint8_t> bytes = read_bytes(fresh.path() / rel);
      std::string what;
      if (fs::exists(target, ec)) {
        what = change_of(target, bytes);
        if (what.empty()) {
          ++kept;
          continue;
        }
        what = "changed  " + rel + ": " + what + " (" + size_text(fs::file_size(target, ec)) + " -> " + size_text(bytes.size()) + ")";
        ++changed;
      } else {
        what = "new      " + rel + " (" + size_text(bytes.size()) + ")";
        ++added;
      }
      fs::create_directories(target.parent_path(), ec);
      try {
        render::image::write_file_atomically(target, bytes);
      } catch (const render::image::FileWriteError& e) {
        throw EnvironmentError(e.what());
      }
      std::printf("%s\n", text::printable(what).c_str());
    }
    for (const auto& rel : owned_of[i]) {
      if (produced.count(rel)) continue;
      const auto size = fs::file_size(goldens / rel, ec);
      if (!fs::remove(goldens / rel, ec) || ec)
        throw EnvironmentError("cannot remove the stale golden " + (goldens / rel).string() + ": " + ec.message());
      std::printf("removed  %s (%s; %s no longer makes it)\n", text::printable(rel).c_str(), size_text(size).c_str(),
                  text::printable(s.file).c_str());
      ++removed;
    }
  }
  if (!o.quiet) {
    std::printf("rotviz golden update: %zu scene%s: %zu new, %zu changed, %zu unchanged, %zu removed\n", scenes.size(),
                scenes.size() == 1 ? "" : "s", added, changed, kept, removed);
  }
  return kExitOk;
}

int golden_hash(const std::string& dir, const std::optional<std::string>& out) {
  apply_determinism_settings();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UsageError(dir + ": " + (fs::exists(dir, ec) ? "not a folder" : "no such folder"));
  HashLibrary library;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.front() == '.') {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec) || it->path().extension() != ".png") continue;
    render::image::Image image;
    try {
      image = render::image::load_png(it->path());
    } catch (const render::image::PngError& e) {
      throw UsageError(std::string("golden image: ") + e.what());
    }
    library.images[it->path().lexically_relative(dir).generic_string()] = pixel_sha256(image);
  }
  if (ec) throw UsageError(dir + ": cannot read the folder: " + ec.message());
  library.machine = this_machine_kind();
  const std::string text = to_json(library).dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (out) {
    try {
      render::image::write_file_atomically(*out, text);
    } catch (const render::image::FileWriteError& e) {
      throw EnvironmentError(e.what());
    }
  } else {
    std::fwrite(text.data(), 1, text.size(), stdout);
  }
  return kExitOk;
}

/// Golden mode's errors are all exit 2, so that 1 always means "a golden differs".
int guarded(const std::function<int()>& work) {
  try {
    return work();
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "rotviz golden: error: %s\n", one_line(e.what()).c_str());
    return kExitBadInput;
  }
}

void add_scene_flags(CLI::App& cmd, GoldenOptions& o) {
  cmd.add_option("scenes", o.scenes, "scene files (TOML); a scene with [animation] is checked as its animation")->required();
  cmd.add_option("--goldens", o.goldens, "the folder of golden images: NAME.png, NAME/frame_NNNN.png + manifest.json");
  cmd.add_option("--allow-path", o.allow_paths, "a folder the scenes may read meshes from (repeatable)");
  cmd.add_flag("-q,--quiet", o.quiet, "no progress on stderr, no summary line");
}

}  // namespace

void register_golden(CLI::App& root, Action& action) {
  auto* golden = root.add_subcommand("golden", "Golden-image tests of scenes for CI: check, update, hash");
  golden->footer(  // the flags belong to the three subcommands: rotviz golden check -h, …
      "Examples:\n"
      "  rotviz golden update SCENES... (then commit the goldens)    rotviz golden update -h\n"
      "  rotviz golden check SCENES... in CI                        rotviz golden check -h\n"
      "  rotviz golden hash DIR > hashes.json                       rotviz golden hash -h");
  golden->require_subcommand(1);

  auto check = std::make_shared<GoldenOptions>();
  auto* c = golden->add_subcommand("check", "Render the scenes and compare them with their goldens: exit 0 pass, 1 fail, 2 error");
  add_scene_flags(*c, *check);
  c->add_option("--hashes", check->hashes, "a hash library (rotviz golden hash); with --goldens, hybrid");
  c->add_option("--max-delta", check->max_delta, "levels (0-255) a channel may differ by without the pixel counting (0)");
  c->add_option("--max-pixels", check->max_pixels, "percentage of pixels that may differ by more than --max-delta (0)");
  c->add_option("--max-rms", check->max_rms, "largest RMS difference, 0-255 scale (pytest-mpl's tol); off by default");
  c->add_option("--report", check->report, "write an HTML report and summary.json to this folder (atomically)");
  c->add_flag("--all", check->all, "the report shows every file, not only those that differ");
  c->add_option("--junit", check->junit, "write JUnit XML, one test case per file");
  c->add_option("--out", check->out, "write a diff image for each file that differs to this folder");
  c->add_flag("--json", check->json, "print the JSON summary instead of lines");
  c->callback([&action, check] { action = [check] { return guarded([&] { return golden_check(*check); }); }; });

  auto update = std::make_shared<GoldenOptions>();
  auto* u = golden->add_subcommand("update", "Write or refresh the scenes' goldens; print each file changed");
  add_scene_flags(*u, *update);
  u->callback([&action, update] { action = [update] { return guarded([&] { return golden_update(*update); }); }; });

  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::optional<std::string>>();
  auto* h = golden->add_subcommand("hash", "Print a hash library (SHA-256 of each PNG's decoded pixels) of a folder");
  h->add_option("DIR", *dir, "the folder of golden images")->required();
  h->add_option("-o,--output", *out, "write the library to this file (atomically) instead of stdout");
  h->callback([&action, dir, out] { action = [dir, out] { return guarded([&] { return golden_hash(*dir, *out); }); }; });
}

}  // namespace rotviz::app
