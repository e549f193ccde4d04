// SPDX-License-Identifier: MIT
// `rotviz animate [SCENE] -o DIR [flags]`: the rotation as numbered PNG frames, a manifest and,
// through ffmpeg, a video. One GL context for the run; drawing overlapped with PNG encoding.
//
// Exit codes (rotviz/app/base/errors.hpp): 0 done; 2 bad input (flags, scene, selection) before any work;
// 1 environment (unwritable DIR, ffmpeg missing or failing); 130 after SIGINT, 143 after
// SIGTERM (128 + the signal): the frame being drawn is dropped, the frames already queued are
// finished, the manifest lists every complete frame, no truncated file is left.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <unistd.h>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/base/output_target.hpp"
#include "rotviz/app/base/stale_temp_files.hpp"
#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/figures/input_digest.hpp"
#include "rotviz/app/figures/video.hpp"
#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/flags/named_value.hpp"
#include "rotviz/app/flags/number.hpp"
#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/app/output/frame_writer.hpp"
#include "rotviz/app/output/format.hpp"
#include "rotviz/app/output/provenance.hpp"
#include "rotviz/app/output/write_figure.hpp"
#include "rotviz/app/scene/animation.hpp"
#include "rotviz/app/scene/point_scale.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/app/scene/reader.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/alt_text.hpp"
#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/version.hpp"

namespace rotviz::app {
/// Why animate writes no TikZ frames: LaTeX would typeset every frame's picture again on every run.
constexpr const char* kNoTikzFrames =
    "frames are png, pdf or svg; for LaTeX's animate package write --format pdf --video anim.pdf and play it "
    "with \\animategraphics{FPS}{anim}{}{} (each frame one PDF object, not a picture pdflatex typesets anew)";

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct AnimateOptions {
  std::optional<std::string> scene;
  std::string output;
  FigureFlags figure;
  std::optional<int> frame_count;
  std::optional<double> fps;
  std::optional<std::string> path, easing, range, shard, shard_layout, video;
  std::optional<std::string> format;  ///< --format png|pdf|svg: the frames' file format
  bool resume = false;
  bool quiet = false;
  bool alt_text = false;  ///< --alt-text: print the animation's alt text on stdout
  std::optional<std::string> layout;  ///< --layout DIR: each drawn frame's layout report, DIR/frame_NNNN.json
};

/// The signal that asked us to stop (0: none). Set by the handler, read by the frame loop.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "written from a signal handler");

extern "C" void on_stop_signal(int signal_number) { g_stop_signal.store(signal_number); }

void install_stop_handlers() {
  g_stop_signal.store(0);  // a process may animate again (the Python module) after a stopped run
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // interrupted reads and writes resume; we stop between frames
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

/// --resume's test of a finished frame: a regular file (not a link) that decodes as a PNG of
/// width × height and was drawn from the same inputs — its "rotviz:inputs" text is `digest` and
/// its "rotviz:frame" text names this frame (without it, a frame of another animation was kept).
bool is_complete_frame(const fs::path& file, int width, int height, const std::string& digest,
                       const std::string& frame_text) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(file, ec))) return false;
  try {
    const auto bytes = render::image::read_file_bytes(file, std::size_t{1} << 28);
    const auto text = render::image::read_png_text(bytes);
    const auto* inputs = render::image::find_png_text(text, provenance::kInputs);
    const auto* frame = render::image::find_png_text(text, provenance::kFrame);
    if (inputs == nullptr || inputs->value != digest || frame == nullptr || frame->value != frame_text) return false;
    render::image::PngDecodeLimits size;
    size.max_width = width;
    size.max_height = height;
    const auto image = render::image::decode_png(bytes, size);
    return image.width == width && image.height == height;
  } catch (const render::image::PngError&) {
    return false;
  }
}

/// Frames an earlier run left in `dir` that this run does not make (`--video` once encoded
/// them): files named frame_N.png, not among `ours`, that rotviz provably wrote — listed in a
/// manifest of the folder, or carrying the "rotviz:inputs" text only `rotviz animate` writes.
/// Part manifests of other inputs go too. Nothing else is touched; returns how many files went.
int remove_leftovers(const fs::path& dir, const std::set<std::string>& ours, const std::string& digest) {
  std::set<std::string> listed;
  std::vector<fs::path> frames, stale_manifests;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code entry_ec;
    if (!it->is_regular_file(entry_ec) || it->is_symlink(entry_ec)) continue;
    if (!stale_detail::is_animation_output_name(name)) continue;
    if (name.starts_with("frame_")) {
      if (!ours.contains(name)) frames.push_back(it->path());
      continue;
    }
    try {  // a manifest: its frames are rotviz's
      if (it->file_size(entry_ec) > (std::size_t{1} << 29)) continue;
      const auto bytes = render::image::read_file_bytes(it->path(), std::size_t{1} << 29);
      const auto j = nlohmann::json::parse(bytes.begin(), bytes.end());
      if (!j.is_object() || !j.contains("rotviz") || !j.contains("frames") || !j["frames"].is_array()) continue;
      for (const auto& f : j["frames"]) {
        if (f.is_object() && f.contains("file") && f["file"].is_string()) listed.insert(f["file"].get<std::string>());
      }
      if (name != "manifest.json" && j.value("inputs_digest", std::string()) != digest) stale_manifests.push_back(it->path());
    } catch (const std::exception&) {
      continue;
    }
  }
  int removed = 0;
  for (const fs::path& f : frames) {
    bool rotviz_wrote_it = listed.contains(f.filename().string());
    if (!rotviz_wrote_it) {
      try {
        const auto text = render::image::read_png_text(render::image::read_file_bytes(f, std::size_t{1} << 28));
        rotviz_wrote_it = render::image::find_png_text(text, provenance::kInputs) != nullptr;
      } catch (const render::image::PngError&) {
      }
    }
    if (rotviz_wrote_it && fs::remove(f, ec)) ++removed;
  }
  for (const fs::path& m : stale_manifests) {
    if (fs::remove(m, ec)) ++removed;
  }
  return removed;
}

/// stderr progress: a bar redrawn in place on a terminal, a line every ~2 s otherwise.
class Progress {
 public:
  Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1) {}

  void update(std::size_t done, bool final = false) {
    if (quiet_) return;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (!final && now - last_ < (tty_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(2000))) return;
    last_ = now;
    const double fps = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
    const double left = fps > 0 ? static_cast<double>(total_ - done) / fps : 0;
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
      std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu frames  %5.1f frames/s  %3.0f s left ", filled,
                   "##############################", kWidth - filled, "", done, total_, fps, left);
      if (final) std::fputc('\n', stderr);
    } else if (!final) {
      std::fprintf(stderr, "rotviz: %zu/%zu frames, %.1f frames/s, %.0f s left\n", done, total_, fps, left);
    }
    std::fflush(stderr);
  }
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  std::size_t total_;
  bool quiet_, tty_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::time_point{};
};

nlohmann::json frame_json(const FramePose& f, const std::string& file, bool resumed) {
  nlohmann::json a = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.push_back(f.pose(r, c));
  }
  nlohmann::json j{{"index", f.index}, {"u", f.u}, {"t", f.t}, {"phi_t", f.angle_rad}, {"A_t", a}, {"file", file}};
  if (f.stage >= 0) j["stage"] = f.stage;
  if (f.compare_pose) j["compare_phi_t"] = f.compare_angle_rad;
  j["azimuth_deg"] = f.azimuth_deg;
  if (resumed) j["resumed"] = true;
  return j;
}

/// manifest.json for a whole run; manifest.frames-A-B.shard-K-of-N.json for a part, so the
/// shards of one animation never overwrite each other's manifests.
std::string manifest_name(const FrameSelection& s, int frame_count) {
  if (s.whole(frame_count)) return "manifest.json";
  std::string name = "manifest";
  if (s.first != 0 || s.end != frame_count) name += ".frames-" + std::to_string(s.first) + "-" + std::to_string(s.end);
  if (s.shard_count != 1) name += ".shard-" + std::to_string(s.shard_index) + "-of-" + std::to_string(s.shard_count);
  return name + ".json";
}

/// The animation of one run: the scene with the flags applied, its settings, poses and selection,
/// and where its frames, manifest and video go. Every field is checked by plan_animate.
struct AnimatePlan {
  AnimatePlan(Scene s, const AnimationSettings& a)
      : scene(std::move(s)), settings(a), poses(scene.rotation, settings, scene.figure.camera.azimuth_deg),
        n(poses.frame_count()) {}

  Scene scene;
  AnimationSettings settings;
  AnimationPlan poses;
  int n;  ///< frames of the whole animation
  FrameSelection selection;
  OutputFormat format = OutputFormat::png;
  std::string video_ext;          ///< --video's extension, or empty
  std::optional<fs::path> ffmpeg;  ///< for an .mp4 or .gif video
  fs::path dir, manifest_path;
  std::optional<fs::path> layout_dir;  ///< --layout

  /// A frame's layout report under --layout: frame_NNNN.json, named like the frame.
  fs::path layout_path(int k) const { return *layout_dir / fs::path(frame_file_name(k, n)).replace_extension(".json"); }

  /// A frame's file: frame_NNNN.png, or .pdf / .svg.
  std::string frame_name(int k) const {
    return fs::path(frame_file_name(k, n)).replace_extension(format_extension(format)).string();
  }
};

/// The "rotviz:frame" text of frame k.
std::string frame_text(int k, int n) { return std::to_string(k) + " of " + std::to_string(n); }

/// The scene with the figure flags applied and checked.
Scene load_animate_scene(const AnimateOptions& o) {
  const auto allowed = allowed_folders(o.figure);  // checked with or without a scene
  Scene scene = o.scene ? load_scene(*o.scene, allowed) : default_scene();
  apply_figure_flags(o.figure, scene);
  try {
    render::figure::validate(scene.figure);
  } catch (const std::invalid_argument& e) {
    throw UsageError(scene.name + ": " + e.what());
  }
  if (!o.quiet)
    if (const auto w = far_point_warning(scene, o.figure.point ? "--point" : scene.name + ": point"))
      std::fprintf(stderr, "rotviz: warning: %s\n", w->c_str());
  limits::check_memory(scene.figure.output, 3);  // + the pipeline's 3 image buffers
  return scene;
}

/// The scene's animation with --frames-count, --fps, --path and --easing applied and checked.
AnimationSettings animation_settings(const AnimateOptions& o, const Scene& scene) {
  AnimationSettings settings = scene.animation;
  if (o.frame_count) {
    if (!settings.stages.empty()) {
      throw UsageError("--frames-count: a staged animation's length is the sum of its stages' seconds (the scene's "
                       "[[animation.stages]]); change those, or --fps");
    }
    if (const std::int64_t max = limits::kFrames.value(); *o.frame_count < 1 || *o.frame_count > max) {
      throw UsageError("--frames-count: must be in 1.." + std::to_string(max) + ", got " + std::to_string(*o.frame_count) +
                       (*o.frame_count > max ? limits::kFrames.how_to_raise(max) : ""));
    }
    settings.frames = *o.frame_count;
  }
  if (o.fps) {
    if (!(*o.fps >= 1 && *o.fps <= 1000)) throw UsageError("--fps: must be in 1..1000");
    settings.fps = *o.fps;
    if (!settings.stages.empty()) {  // the stages are in seconds: their frames follow the rate
      double total = 0;
      for (const AnimationStage& stage : settings.stages) total += stage.seconds;
      const double frames = std::round(total * settings.fps);
      if (const std::int64_t max = limits::kFrames.value(); frames < 1 || frames > static_cast<double>(max)) {
        throw UsageError("--fps: the stages' " + std::to_string(total) + " s would be " + std::to_string(frames) +
                         " frames; must be in 1.." + std::to_string(max) +
                         (frames > static_cast<double>(max) ? limits::kFrames.how_to_raise(max) : ""));
      }
      settings.frames = static_cast<int>(frames);
    }
  }
  settings.path = named(kPathNames, o.path, "--path", "path").value_or(settings.path);
  settings.easing = named(kEasingNames, o.easing, "--easing", "easing").value_or(settings.easing);
  if (settings.path == AnimationPath::cayley && !core::CayleyLinearPath::from_rotation(scene.rotation)) {
    const std::string where = o.path ? std::string("--path cayley")
                                     : scene_key_where(scene.source_text, o.scene.value_or("default"), "animation", "path");
    throw UsageError(where + ": the Cayley-linear path does not exist at φ = π (b = tan(φ/2) ω is infinite); "
                             "use the geodesic path");
  }
  return settings;
}

/// --video: its kind, its folder and target, and ffmpeg when it needs it, before any frame is drawn.
void check_video(const AnimateOptions& o, AnimatePlan& p) {
  if (!o.video) return;
  p.video_ext = fs::path(*o.video).extension().string();
  const std::string& video_ext = p.video_ext;
  if (video_ext != ".mp4" && video_ext != ".gif" && video_ext != ".pdf")
    throw UsageError("--video " + *o.video + ": must end in .mp4, .gif or .pdf (one page per frame)");
  if (!p.selection.whole(p.n)) {
    throw UsageError("--video needs every frame: make it after the parts with `rotviz animate … --resume --video …`");
  }
  const fs::path video_dir = fs::path(*o.video).has_parent_path() ? fs::path(*o.video).parent_path() : fs::path(".");
  if (std::error_code vec; !fs::is_directory(video_dir, vec)) {
    throw UsageError("--video: the folder " + video_dir.string() + " does not exist");
  }
  check_output_target(*o.video, "--video", p.scene.inputs);
  std::error_code vec;
  if (fs::is_directory(fs::symlink_status(*o.video, vec))) {
    throw UsageError("--video: " + cut_for_message(*o.video) + " is a folder; give a file name");
  }
  if (video_ext != ".pdf") ffmpeg_stall_seconds();  // a bad ROTVIZ_FFMPEG_STALL_SECONDS is found before any frame
  if (video_ext != ".pdf") p.ffmpeg = find_on_path("ffmpeg");
  if (!p.ffmpeg && video_ext != ".pdf") throw EnvironmentError("--video: ffmpeg is not on PATH (Debian: apt-get install ffmpeg); no frame was drawn");
}

/// Parses and checks every input before any work.
AnimatePlan plan_animate(const AnimateOptions& o) {
  check_path_length(o.output, "-o");
  if (o.video) check_path_length(*o.video, "--video");
  Scene scene = load_animate_scene(o);
  const AnimationSettings settings = animation_settings(o, scene);
  AnimatePlan p(std::move(scene), settings);
  const bool contiguous = named(kShardLayoutNames, o.shard_layout, "--shard-layout", "layout").value_or(false);
  if (o.shard_layout && !o.shard) throw UsageError("--shard-layout: needs --shard K/N");
  p.selection = parse_selection(o.range, o.shard, p.n, contiguous);

  p.format = o.format ? parse_format(*o.format) : OutputFormat::png;
  if (p.format == OutputFormat::eps) throw UsageError("--format eps: animation frames are png, pdf or svg");
  if (p.format == OutputFormat::tikz) throw UsageError(std::string("--format tikz: ") + kNoTikzFrames);
  check_video(o, p);
  p.dir = fs::path(o.output);
  p.manifest_path = p.dir / manifest_name(p.selection, p.n);
  if (o.layout) {
    check_path_length(*o.layout, "--layout");
    p.layout_dir = fs::path(*o.layout);
  }
  return p;
}

/// -o: every output of the run (the frames of the selection and the manifest) before any work; then
/// the folder, made when missing and cleared of an earlier killed run's temporary files.
void check_outputs(const AnimateOptions& o, const AnimatePlan& p) {
  const fs::path& dir = p.dir;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw UsageError("-o: " + dir.string() + " exists and is not a folder");
  // A file in the way further up is the user's mistake too (as for render's -o), not the system's.
  for (fs::path up = dir.parent_path(); !up.empty() && up != up.parent_path(); up = up.parent_path()) {
    if (!fs::exists(up, ec)) continue;
    if (!fs::is_directory(up, ec)) throw UsageError("-o: " + up.string() + " is not a folder");
    break;
  }
  if (fs::is_directory(dir, ec)) {
    for (const int k : p.selection.frames()) check_output_target(dir / p.frame_name(k), "-o", p.scene.inputs);
    check_output_target(p.manifest_path, "-o", p.scene.inputs);
    if (fs::is_directory(fs::symlink_status(p.manifest_path, ec))) {
      throw UsageError("-o: " + p.manifest_path.string() + " is a folder; rotviz writes its manifest there");
    }
  }
  if (p.layout_dir) {
    if (p.format != OutputFormat::png)
      throw UsageError("--layout: the layout report is measured on the PNG frames, and --format is " +
                       std::string(format_extension(p.format)).substr(1));
    if (!fs::is_directory(*p.layout_dir, ec))
      throw UsageError("--layout: the folder " + p.layout_dir->string() + " does not exist");
    for (const int k : p.selection.frames()) check_output_target(p.layout_path(k), "--layout", p.scene.inputs);
  }
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw EnvironmentError("-o: cannot create the folder " + dir.string() + ": " + ec.message());
  const fs::path video_path = o.video ? fs::path(*o.video) : fs::path();
  if (const int stale = remove_stale_temp_files(dir, o.video ? &video_path : nullptr); stale > 0 && !o.quiet) {
    std::fprintf(stderr, "rotviz: removed %d stale temporary file(s) of an earlier, killed run\n", stale);
  }
}

/// Which frames of the selection to draw, and which --resume keeps.
struct ResumeState {
  std::vector<int> pending, resumed;
  std::size_t redrawn = 0;  ///< frames that existed but were drawn from other inputs
};

ResumeState resume_frames(const AnimateOptions& o, const AnimatePlan& p, const std::string& digest) {
  ResumeState r;
  const int width = p.scene.figure.output.width, height = p.scene.figure.output.height;
  std::error_code ec;
  for (const int k : p.selection.frames()) {
    // A PNG frame is kept only if it carries this run's inputs digest; a vector frame carries
    // none that is cheap to read back, and costs no GL to draw: it is always redrawn.
    const fs::path file = p.dir / p.frame_name(k);
    if (o.resume && p.format == OutputFormat::png && is_complete_frame(file, width, height, digest, frame_text(k, p.n))) {
      r.resumed.push_back(k);
    } else {
      if (o.resume && fs::exists(fs::symlink_status(file, ec))) ++r.redrawn;
      r.pending.push_back(k);
    }
  }
  return r;
}

/// What frame k is: the FigureRequest of either backend (its figure input, panel additions, alt
/// text and record), built from the one analysis of the run, and the animation's own alt text.
class FrameRequests {
 public:
  FrameRequests(const AnimatePlan& p, const std::string& digest)
      : p_(p), analysis_(core::analyze(p.scene.rotation, p.scene.point)), options_(p.scene.figure),
        stage_starts_(p.poses.stage_starts()), digest_(digest) {
    const AnimationSettings& settings = p.settings;
    if (settings.orbit_deg != 0) options_.camera.fit_every_azimuth = true;  // one framing for the whole orbit
    // The alt text: the animation as a whole (--alt-text, a multi-page PDF), each frame its own.
    about_.frame_count = p.n;
    about_.fps = settings.fps;
    about_.path = path_title(settings.path);
    if (settings.compare) about_.compare = path_title(other_path());
    about_.orbit_deg = settings.orbit_deg;
    for (const AnimationStage& stage : settings.stages) about_.stage_captions.push_back(stage.caption);
    about_.euler_steps = !settings.euler_steps.empty();
  }

  /// The animation's alt text, with its last frame as drawn (remembered when this run drew it,
  /// else laid out on the CPU).
  std::string animation_text() {
    if (!last_drawn_) last_drawn_ = drawn_figure(at(p_.n - 1));
    return render::figure::animation_alt_text(analysis_, options_, about_, *last_drawn_);
  }
  /// What the animation as one document records (a multi-page PDF): its scene and alt text.
  provenance::Record animation_record() { return {p_.scene.source_text, "", animation_text(), "", ""}; }

  /// Frame k, in the plan's format, with the label places of frame k − 1 (label_memory.hpp):
  /// the frames before it are laid out again on the CPU, from the last one laid out (drawing in
  /// order: none) or from frame 0, so that frame k is the same drawn alone (--frames, --shard,
  /// --resume).
  FigureRequest at(int k) {
    const FramePose f = p_.poses.at(k);
    FigureRequest r;
    r.analysis = analysis_;
    r.options = options_at(f);
    r.input = input_at(f);
    if (options_.show.labels && k > 0) {
      if (memory_frame_ >= k) memory_.reset(), memory_frame_ = -1;
      if (memory_frame_ < k - 1 && !body_) body_ = render::figure::make_body(options_.body);
      while (memory_frame_ < k - 1) {
        const FramePose& g = p_.poses.at(memory_frame_ + 1);
        render::figure::FigureInput in = input_at(g);
        in.label_memory = memory_;
        memory_ = render::figure::lay_out_labels(render::figure::build_figure(in, options_at(g), *body_)).memory;
        ++memory_frame_;
      }
      r.input.label_memory = memory_;
    }
    r.extras = extras(k, f, r.input);
    r.format = p_.format;
    r.title = p_.scene.name;
    r.record = {p_.scene.source_text, "", "", digest_, frame_text(k, p_.n)};  // the writer adds the alt text
    r.animation = about_;
    return r;
  }

  /// The label places frame k was drawn with (the overlay laid them out): the next frame in
  /// order starts from them without laying frame k out again.
  void remember(int k, const render::figure::LabelMemory& memory) {
    memory_ = memory;
    memory_frame_ = k;
  }
  /// What frame k was drawn as: the last frame's is the animation's alt text's.
  void remember_drawn(int k, const render::figure::DrawnFigure& drawn) {
    if (k == p_.n - 1) last_drawn_ = drawn;
  }

 private:
  /// Frame k's panel additions (t, φ(t), frame k/(N − 1), A(t), the timeline), for both backends.
  render::figure::PanelExtras extras(int k, const FramePose& f, const render::figure::FigureInput& input) const {
    render::figure::PanelExtras extras;
    extras.t = f.t;
    extras.angle_t_rad = f.angle_rad;
    extras.frame_index = k;
    extras.frame_count = p_.n;
    extras.pose = f.pose;
    extras.progress = f.u;
    extras.stage_starts = stage_starts_;
    if (f.stage >= 0) extras.caption = p_.settings.stages[static_cast<std::size_t>(f.stage)].caption;
    if (f.compare_pose) {
      extras.path_name = path_title(p_.settings.path);
      extras.compare_name = input.motion->compare_name;
      extras.compare_angle_rad = f.compare_angle_rad;
    }
    return extras;
  }
  render::figure::FigureOptions options_at(const FramePose& f) const {
    render::figure::FigureOptions o = options_;
    o.camera.azimuth_deg = f.azimuth_deg;
    return o;
  }
  render::figure::FigureInput input_at(const FramePose& f) const {
    render::figure::FigureInput in = render::figure::figure_input(analysis_, f.pose);
    in.motion = render::figure::FigureMotion{static_cast<float>(f.angle_rad), std::nullopt, ""};
    if (f.compare_pose) {
      in.motion->compare_pose = render::figure::to_glm(*f.compare_pose);
      in.motion->compare_name = path_title(other_path());
    }
    in.fades = f.fades;
    return in;
  }
  /// The path compared with the animated one.
  AnimationPath other_path() const {
    return p_.settings.path == AnimationPath::geodesic ? AnimationPath::cayley : AnimationPath::geodesic;
  }

  const AnimatePlan& p_;
  core::RotationAnalysis analysis_;
  render::figure::FigureOptions options_;
  std::vector<double> stage_starts_;
  std::string digest_;
  render::figure::AnimationAltText about_;
  std::optional<render::figure::DrawnFigure> last_drawn_;  // the last frame's, once known
  std::optional<render::figure::BodyGeometry> body_;   // for laying out the labels of frames not drawn
  std::optional<render::figure::LabelMemory> memory_;  // the label places after frame memory_frame_
  int memory_frame_ = -1;
};

/// The frames still to draw, through the one frame writer of the run. Returns the frames written.
std::vector<int> write_frames(const AnimatePlan& p, FrameRequests& r, const std::vector<int>& pending,
                              Progress& progress) {
  FrameWriter writer(p.format, p.scene.figure.style.transparent_background, p.layout_dir.has_value());
  for (const int k : pending) {
    if (g_stop_signal.load() != 0 || writer.failed()) break;
    const std::optional<fs::path> layout = p.layout_dir ? std::optional(p.layout_path(k)) : std::nullopt;
    if (!writer.write(r.at(k), p.dir / p.frame_name(k), k, g_stop_signal, layout)) break;
    if (const render::figure::LabelMemory* memory = writer.label_memory()) r.remember(k, *memory);
    if (const render::figure::DrawnFigure* drawn = writer.drawn()) r.remember_drawn(k, *drawn);
    progress.update(writer.written_count());
  }
  const std::vector<int> written = writer.finish();
  progress.update(written.size(), true);
  return written;
}

/// The manifest: every complete frame of the selection, by index. Returns how many there are.
std::size_t write_manifest(const AnimateOptions& o, const AnimatePlan& p, const std::string& digest,
                           const std::vector<int>& written, const ResumeState& r, int stop) {
  std::vector<std::pair<int, bool>> done;
  for (const int k : written) done.emplace_back(k, false);
  for (const int k : r.resumed) done.emplace_back(k, true);
  std::sort(done.begin(), done.end());
  const std::size_t selected = r.pending.size() + r.resumed.size();
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& [k, was_resumed] : done) frames.push_back(frame_json(p.poses.at(k), p.frame_name(k), was_resumed));
  const AnimationSettings& settings = p.settings;
  const FrameSelection& selection = p.selection;
  nlohmann::json manifest{
      {"rotviz", kVersion},
      {"inputs_digest", digest},
      {"scene", {{"name", p.scene.name}, {"file", o.scene.value_or("")}, {"text", p.scene.source_text}}},
      {"settings",
       {{"frame_count", p.n}, {"fps", settings.fps}, {"path", path_name(settings.path)},
        {"easing", easing_name(settings.easing)}, {"compare", settings.compare}, {"orbit_deg", settings.orbit_deg},
        {"stages", settings.stages.size()}, {"width", p.scene.figure.output.width}, {"height", p.scene.figure.output.height},
        {"supersample", p.scene.figure.output.supersample}}},
      {"selection",
       {{"first", selection.first}, {"end", selection.end}, {"shard_index", selection.shard_index},
        {"shard_count", selection.shard_count}, {"shard_layout", text::name_of(kShardLayoutNames, selection.contiguous)},
        {"selected", selected}}},
      {"complete", done.size() == selected},
      {"interrupted_by", stop == 0 ? nlohmann::json(nullptr) : nlohmann::json(stop == SIGINT ? "SIGINT" : "SIGTERM")},
      {"frames", frames}};
  try {
    render::image::write_file_atomically(p.manifest_path, manifest.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  } catch (const render::image::FileWriteError& e) {
    throw EnvironmentError(e.what());
  }
  return done.size();
}

/// The summary on stderr, and --alt-text's animation alt text on stdout.
void report(const AnimateOptions& o, const AnimatePlan& p, const Progress& progress, std::size_t written,
            const ResumeState& r, int leftovers, const std::string& animation_text) {
  if (!o.quiet) {
    const double s = progress.elapsed_s();
    std::fprintf(stderr, "rotviz: wrote %zu frames (%d×%d) to %s in %.2f s (%.1f frames/s)%s\n", written,
                 p.scene.figure.output.width, p.scene.figure.output.height, p.dir.c_str(), s,
                 s > 0 ? static_cast<double>(written) / s : 0.0,
                 r.resumed.empty() ? "" : (", kept " + std::to_string(r.resumed.size()) + " complete frames").c_str());
    if (r.redrawn > 0) {
      std::fprintf(stderr, "rotviz: redrew %zu frame(s) that were drawn from other inputs (scene, flags or version)\n",
                   r.redrawn);
    }
    if (leftovers > 0) std::fprintf(stderr, "rotviz: removed %d file(s) an earlier run wrote that this one does not\n", leftovers);
  }
  if (o.alt_text) {
    std::printf("%s\n", animation_text.c_str());
    std::fflush(stdout);
  }
}

/// --video: out.pdf, one page per frame, for LaTeX's animate package (\animategraphics{fps}{out}{}{}),
/// or out.mp4 / out.gif through ffmpeg. Returns the exit status.
int make_video(const AnimateOptions& o, const AnimatePlan& p, FrameRequests& r) {
  if (o.video && p.video_ext == ".pdf") {
    // The frames are rebuilt here on the CPU (cheap next to drawing): one page list, one file.
    std::vector<FigureRequest> pages;
    pages.reserve(static_cast<std::size_t>(p.n));
    for (int k = 0; k < p.n; ++k) {
      pages.push_back(r.at(k));
      pages.back().record = {};  // the document records the animation once
    }
    const std::size_t bytes = write_pdf_pages(*o.video, pages, r.animation_record());
    if (!o.quiet) std::fprintf(stderr, "rotviz: wrote %s (%d pages, %zu bytes)\n", o.video->c_str(), p.n, bytes);
  }
  if (!p.ffmpeg) return kExitOk;
  FfmpegVideo v;
  v.ffmpeg = *p.ffmpeg;
  v.frames = p.dir;
  v.digits = static_cast<int>(frame_file_name(0, p.n).size() - std::string("frame_.png").size());
  v.frame_count = p.n;
  v.fps = p.settings.fps;
  v.out = *o.video;
  const int status = make_ffmpeg_video(v, g_stop_signal, o.quiet);
  return status != 0 ? status : kExitOk;
}

int run_animate(const AnimateOptions& o) {
  const EarlyGlSession early_gl(!o.format || *o.format == "png");  // made while the scene is read and checked
  const AnimatePlan p = plan_animate(o);
  check_outputs(o, p);
  const std::string digest = animation_inputs_digest(p.scene, o.figure, p.settings, p.n);
  const ResumeState r = resume_frames(o, p, digest);

  install_stop_handlers();
  FrameRequests requests(p, digest);
  Progress progress(r.pending.size(), o.quiet);
  const std::vector<int> written = write_frames(p, requests, r.pending, progress);

  const int stop = g_stop_signal.load();
  // A whole run that finished leaves exactly its own frames: an earlier run's others go.
  int leftovers = 0;
  if (stop == 0 && p.selection.whole(p.n) && written.size() + r.resumed.size() == static_cast<std::size_t>(p.n)) {
    std::set<std::string> ours;
    for (int k = 0; k < p.n; ++k) ours.insert(p.frame_name(k));
    leftovers = remove_leftovers(p.dir, ours, digest);
  }
  const std::size_t complete = write_manifest(o, p, digest, written, r, stop);
  if (stop != 0) {
    std::fprintf(stderr, "rotviz: stopped by %s: %zu of %zu frames are complete (listed in %s)\n",
                 stop == SIGINT ? "SIGINT" : "SIGTERM", complete, r.pending.size() + r.resumed.size(),
                 p.manifest_path.c_str());
    return 128 + stop;
  }
  report(o, p, progress, written.size(), r, leftovers, o.alt_text ? requests.animation_text() : std::string());
  return make_video(o, p, requests);
}

}  // namespace

void register_animate(CLI::App& root, Action& action) {
  auto options = std::make_shared<AnimateOptions>();
  auto* cmd = root.add_subcommand("animate", "Animate the rotation from I to A: numbered PNG frames, a manifest, a video");
  cmd->add_option("scene", options->scene, "scene file (TOML); none = the built-in default figure");
  cmd->add_option("-o,--output", options->output, "folder for frame_NNNN.png and the manifest (created if missing)")
      ->required();
  add_figure_flags(*cmd, options->figure);
  cmd->add_option("--frames-count", options->frame_count, "number of frames N, 1..100000 (default: the scene's, 60)")
      ->check(decimal_integer())
      ->group("Animation");
  cmd->add_option("--fps", options->fps, "frames per second of the video (default: the scene's, 30)")
      ->check(decimal_number())->group("Animation");
  cmd->add_option("--path", options->path, "geodesic (default) or cayley")->type_name("geodesic|cayley")->group("Animation");
  cmd->add_option("--easing", options->easing, "linear (default) or ease-in-out")->type_name("linear|ease-in-out")->group("Animation");
  cmd->add_option("--frames", options->range, "draw only frames A … B−1 (A:B; A: and :B leave an end open)")
      ->group("Parts");
  cmd->add_option("--shard", options->shard, "draw only share K of N (K/N, 0 ≤ K < N): see --shard-layout")
      ->group("Parts");
  cmd->add_option("--shard-layout", options->shard_layout,
                  "interleaved (default: frames k with k mod N = K) or contiguous (the K-th of N consecutive blocks)")
      ->type_name("interleaved|contiguous")
      ->group("Parts");
  cmd->add_flag("--resume", options->resume,
                "keep frames that exist, decode, and were drawn from the same scene, flags and version; redraw the rest")
      ->group("Parts");
  cmd->add_option("--video", options->video,
                  "also make a video: out.mp4 (H.264) or out.gif through ffmpeg, or out.pdf (one page per frame, "
                  "for LaTeX's animate package)");
  // Not IsMember: tikz is refused with the reason and the better route (and completion offers
  // only what the check takes, from the type name).
  cmd->add_option("--format", options->format, "the frames' format: png (default), pdf or svg")
      ->type_name("png|pdf|svg")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            if (v == "png" || v == "pdf" || v == "svg") return "";
            if (v == "tikz") return kNoTikzFrames;
            return v + " is not png, pdf or svg";
          },
          ""));
  cmd->add_flag("--alt-text", options->alt_text,
                "print the animation's alt text on standard output: its frames and motion, then its last frame "
                "(each frame carries its own: the PNG's Description, the SVG's <desc>, the PDF's Subject)");
  cmd->add_option("--layout", options->layout,
                  "write each drawn frame's layout report (labels, leaders, panel, contrast: as render's --layout) "
                  "to DIR/frame_NNNN.json, named like the frames; PNG frames only")
      ->type_name("DIR");
  cmd->add_flag("-q,--quiet", options->quiet, "print nothing on success");
  cmd->footer(
      "Examples:\n"
      "  rotviz animate -o frames/                          the default scene: 60 frames, 1280×720\n"
      "  rotviz animate assets/scenes/reference.toml -o ref/ --video ref.mp4\n"
      "  rotviz animate assets/scenes/path_comparison.toml -o paths/ --path cayley --easing ease-in-out\n"
      "  rotviz animate -o frames/ --shard 0/4             this machine's quarter of the frames");
  cmd->callback([&action, options] { action = [options] { return run_animate(*options); }; });
}

}  // namespace rotviz::app
