// SPDX-License-Identifier: MIT
// `rotviz diff`: compare two PNGs by their decoded pixels, for golden-image tests in users' CI.
#include "rotviz/app/golden/diff_command.hpp"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/base/output_target.hpp"
#include "rotviz/app/golden/folder_diff_command.hpp"
#include "rotviz/app/golden/tolerance_flags.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/image/compare.hpp"
#include "rotviz/render/image/image_rms.hpp"
#include "rotviz/render/image/png.hpp"

namespace rotviz::app {
namespace {

/// Every failure of `rotviz diff` is exit 2 with this one line (see diff_command.hpp).
struct DiffError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

render::image::Image load(const std::string& path, const render::image::PngDecodeLimits& limits) {
  try {
    return render::image::load_png(path, limits);
  } catch (const render::image::PngError& e) {
    throw DiffError(e.what());  // already "<what> (<path>)"
  }
}

/// Each image may take its share of the memory budget (ROTVIZ_MAX_MEMORY_MB, else MemAvailable):
/// the two inputs and, with --out, the diff image.
render::image::PngDecodeLimits diff_decode_limits(bool with_out) {
  render::image::PngDecodeLimits limits;
  const char* source = nullptr;
  const double budget = limits::memory_budget_bytes(&source);
  if (budget <= 0) return limits;
  const int images = with_out ? 3 : 2;
  limits.max_decoded_bytes = static_cast<std::size_t>(budget / images);
  limits.budget_note = std::string("each of its ") + std::to_string(images) + " images may have of the memory " + source +
                       "; set ROTVIZ_MAX_MEMORY_MB if more can be used";
  return limits;
}

std::string percent_text(double share) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g%%", share * 100.0);
  return buffer;
}

int diff(const DiffOptions& o) {
  if (is_folder_mode(o)) return run_folder_diff(o);
  if (o.actual.empty()) throw DiffError("give EXPECTED and ACTUAL (two PNGs, or two folders)");
  const DiffTolerance tolerance = parse_tolerance(o.max_delta, o.max_pixels, o.max_rms);
  const int max_delta = tolerance.max_delta;
  const double max_share = tolerance.max_share;
  if (o.out) {  // before any work: a device, a FIFO or an input is never replaced
    std::vector<InputFile> inputs;
    add_input_file(inputs, o.expected);
    add_input_file(inputs, o.actual);
    check_output_target(*o.out, "--out", inputs);
  }
  const render::image::PngDecodeLimits limits = diff_decode_limits(o.out.has_value());
  const render::image::Image expected = load(o.expected, limits);
  const render::image::Image actual = load(o.actual, limits);

  render::image::CompareResult r;
  try {
    r = render::image::compare_images(expected, actual, {max_delta, max_share});
  } catch (const render::image::ImageSizeMismatch& e) {
    throw DiffError(std::string(e.what()) + " (" + o.expected + ", " + o.actual + ")");
  }
  const double rms = r.identical ? 0.0 : render::image::rms_difference(expected, actual);
  if (tolerance.max_rms && rms > *tolerance.max_rms) r.within_tolerance = false;

  if (o.out) {
    try {
      render::image::save_png(*o.out, render::image::make_diff_image(expected, actual, max_delta));
    } catch (const render::image::FileWriteError& e) {
      throw DiffError("cannot write the diff image: " + std::string(std::strerror(e.error_number())) + " (" +
                      *o.out + ")");
    }
  }

  if (o.json) {
    const nlohmann::json j = {{"identical", r.identical},         {"within_tolerance", r.within_tolerance},
                              {"max_delta", r.max_delta_seen},    {"pixels_over", r.pixels_over},
                              {"share", r.share},                 {"rms", rms},                     {"width", r.width},
                              {"height", r.height}};
    std::printf("%s\n", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else if (r.identical) {
    std::printf("identical (%dx%d)\n", r.width, r.height);
  } else {
    std::printf("%s: %zu pixels (%s) differ by more than %d; largest difference %d; RMS %.4g (%dx%d)\n",
                r.within_tolerance ? "within tolerance" : "different", r.pixels_over, percent_text(r.share).c_str(),
                max_delta, r.max_delta_seen, rms, r.width, r.height);
  }
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {  // `> /dev/full`: an error (exit 2), not "different"
    const int error = errno;
    std::clearerr(stdout);
    throw DiffError(std::string("cannot write to standard output: ") + std::strerror(error));
  }
  return r.within_tolerance ? kExitOk : kExitFailure;
}

}  // namespace

int run_diff(const DiffOptions& options) {
  try {
    return diff(options);
  } catch (const std::exception& e) {  // DiffError, std::bad_alloc, …: never exit 1 (= "different")
    std::fprintf(stderr, "rotviz: error: diff: %s\n", one_line(e.what()).c_str());
    return kExitBadInput;
  }
}

void register_diff(CLI::App& root, Action& action) {
  auto options = std::make_shared<DiffOptions>();
  auto* cmd = root.add_subcommand(
      "diff", "Compare two PNGs pixel by pixel: exit 0 within tolerance, 1 when different, 2 on error");
  cmd->add_option("EXPECTED", options->expected, "the golden PNG, or a folder of goldens")->required();
  cmd->add_option("ACTUAL", options->actual, "the PNG to check (or, with folders, the folder)");
  cmd->add_option("--max-delta", options->max_delta,
                  "levels (0-255) a channel may differ by without the pixel counting as different (0)");
  cmd->add_option("--max-pixels", options->max_pixels,
                  "percentage of pixels that may differ by more than --max-delta, e.g. 0.5% (0)");
  cmd->add_option("--out", options->out, "write a diff image: faded EXPECTED, differing pixels in magenta (folders: a folder of NAME.diff.png)");
  cmd->add_flag("--json", options->json,
                "print one JSON object: identical, within_tolerance, max_delta, pixels_over, share, width, height");
  add_folder_diff_flags(*cmd, *options);
  cmd->footer(
      "Examples:\n"
      "  rotviz diff golden.png fig.png                              exact: every pixel equal\n"
      "  rotviz diff golden.png fig.png --max-delta 8 --max-pixels 0.5% --out diff.png\n"
      "  rotviz diff golden.png fig.png --json                       the numbers, for a script");
  cmd->callback([&action, options] { action = [options] { return run_diff(*options); }; });
}

}  // namespace rotviz::app
