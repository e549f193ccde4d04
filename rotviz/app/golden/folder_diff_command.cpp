// SPDX-License-Identifier: MIT
// Folder and hash modes of `rotviz diff`, and the comparison run `rotviz golden check` shares.
#include "rotviz/app/golden/folder_diff_command.hpp"

#include <cstdio>

#include "rotviz/app/golden/determinism.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/golden/report.hpp"
#include "rotviz/app/golden/hash_library.hpp"
#include "rotviz/app/golden/junit.hpp"
#include "rotviz/app/golden/machine_kind.hpp"
#include "rotviz/app/golden/tolerance_flags.hpp"
#include "rotviz/app/base/output_target.hpp"
#include "rotviz/text/utf8.hpp"
#include "rotviz/version.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

void require_folder(const fs::path& dir, const std::string& role) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw UsageError(role + " " + dir.string() + ": no such folder");
  if (!fs::is_directory(dir, ec)) throw UsageError(role + " " + dir.string() + ": not a folder");
}

/// The folder FILE goes into must exist (checked before any work, so that no report is written
/// for a run whose JUnit file then fails).
void require_parent(const fs::path& file, const std::string& flag) {
  const fs::path parent = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw UsageError(flag + " " + file.string() + ": is a folder; give a file name");
  if (!fs::is_directory(parent, ec)) throw UsageError(flag + " " + file.string() + ": the folder " + parent.string() + " does not exist");
}

nlohmann::json tolerance_json(const DiffTolerance& t) {
  return {{"max_delta", t.max_delta}, {"max_pixels_percent", t.max_share * 100.0},
          {"max_rms", t.max_rms ? nlohmann::json(*t.max_rms) : nlohmann::json()}};
}

/// True when `path` is `dir` or lies inside it (links resolved as far as the paths exist).
bool is_within(const fs::path& path, const fs::path& dir) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec), d = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) return false;
  auto pi = p.begin(), di = d.begin();
  for (; di != d.end() && !di->empty(); ++di, ++pi)
    if (pi == p.end() || *pi != *di) return false;
  return true;
}

/// No output of a run is an input of it: nothing is written into the golden folder, no output
/// folder is (or holds) the golden or the actual folder, and --junit is no file the run reads
/// (a golden, an actual image, a scene, the hashes). A report inside the actual folder stays
/// allowed: the comparison skips it.
void check_outputs_are_not_inputs(const FolderRun& run) {
  std::error_code ec;
  const auto refuse = [](const std::string& flag, const fs::path& out, const std::string& role, const fs::path& dir) {
    throw UsageError(flag + " " + out.string() + ": overlaps " + role + " " + dir.string() +
                     " (an output never goes among the files a run compares)");
  };
  const std::pair<const std::optional<fs::path>*, const char*> folders[] = {{&run.report_dir, "--report"}, {&run.out_dir, "--out"}};
  for (const auto& [out, flag] : folders) {
    if (!*out) continue;
    if (run.golden_dir && (is_within(**out, *run.golden_dir) || is_within(*run.golden_dir, **out)))
      refuse(flag, **out, "the golden folder", *run.golden_dir);
    if (!run.actual_dir.empty() && is_within(run.actual_dir, **out)) refuse(flag, **out, "the actual folder", run.actual_dir);
  }
  if (!run.junit_file) return;
  if (run.golden_dir && is_within(*run.junit_file, *run.golden_dir)) refuse("--junit", *run.junit_file, "the golden folder", *run.golden_dir);
  if (!run.actual_dir.empty() && is_within(*run.junit_file, run.actual_dir) && fs::exists(*run.junit_file, ec))
    refuse("--junit", *run.junit_file, "the actual folder", run.actual_dir);
  std::vector<InputFile> inputs;
  if (run.hashes_file) add_input_file(inputs, *run.hashes_file);
  for (const auto& f : run.input_files) add_input_file(inputs, f);
  check_output_target(*run.junit_file, "--junit", inputs);
}

void check_outputs(const FolderRun& run) {
  if (run.golden_dir) require_folder(*run.golden_dir, "GOLDEN_DIR");
  if (run.junit_file) require_parent(*run.junit_file, "--junit");
  check_outputs_are_not_inputs(run);
  if (run.out_dir) {
    std::error_code ec;
    if (fs::exists(*run.out_dir, ec) && !fs::is_directory(*run.out_dir, ec))
      throw UsageError("--out " + run.out_dir->string() + ": exists and is not a folder (with folders --out names a folder)");
  }
}

}  // namespace

void check_folder_run(const FolderRun& run) {
  check_outputs(run);
  if (run.hashes_file) read_hash_library(*run.hashes_file);
  if (run.report_dir) ReportFolder probe(*run.report_dir);  // creates and removes its temporary
}

FolderDiffResult run_folder_comparison(const FolderRun& run) {
  check_outputs(run);
  require_folder(run.actual_dir, "ACTUAL_DIR");
  std::optional<HashLibrary> library;
  nlohmann::json context = run.context;
  context["rotviz_report"] = 1;
  context["rotviz"] = kVersion;
  context["golden"] = run.golden_dir ? nlohmann::json(run.golden_dir->string()) : nlohmann::json();
  context["hashes"] = run.hashes_file ? nlohmann::json(run.hashes_file->string()) : nlohmann::json();
  if (!context.contains("actual")) context["actual"] = run.actual_dir.string();
  context["tolerance"] = tolerance_json(run.tolerance);
  if (run.hashes_file) {
    library = read_hash_library(*run.hashes_file);
    apply_determinism_settings();  // the renderer string read below depends on them
    const MachineKind here = this_machine_kind();
    context["machine"] = to_json(here);
    if (const std::string difference = machine_kind_difference(library->machine, here); !difference.empty()) {
      const std::string warning = run.hashes_file->string() + " was made on another machine kind (" + difference +
                                  "): llvmpipe's rounding differs between CPU kinds, so its digests may not match here; "
                                  "compare with golden images and a tolerance instead (hybrid mode)";
      std::fprintf(stderr, "%s: warning: %s\n", run.prefix.c_str(), one_line(warning).c_str());
      context["machine_warning"] = warning;
    }
  }
  std::optional<ReportFolder> report;
  if (run.report_dir) report.emplace(*run.report_dir);  // fails now, before any work, if it cannot be written

  FolderDiffRequest request;
  request.golden_dir = run.golden_dir;
  request.hashes = library ? &*library : nullptr;
  request.actual_dir = run.actual_dir;
  request.tolerance = run.tolerance;
  request.roots = run.roots;
  request.allow_extra = run.allow_extra;
  if (report) request.report_dir = report->building();
  request.all_images = run.all;
  request.diff_out_dir = run.out_dir;
  const FolderDiffResult result = diff_folders(request);

  const nlohmann::json summary = summary_json(result, context);
  if (run.junit_file) write_junit(*run.junit_file, result, run.title);
  if (report) report->commit(result, summary, run.title);
  if (run.json) {
    std::printf("%s\n", summary.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    for (const FileResult& f : result.files) {
      if (f.status != FileStatus::identical) std::printf("%s\n", text::printable(result_line(f)).c_str());  // names are anyone's bytes
    }
    if (!run.quiet) {
      std::printf("%s: %s%s\n", run.title.c_str(), counts_line(result).c_str(),
                  report ? (" (report: " + (report->final_dir() / "index.html").string() + ")").c_str() : "");
    }
  }
  std::fflush(stdout);
  return result;
}

void add_folder_diff_flags(CLI::App& cmd, DiffOptions& o) {
  cmd.add_option("--max-rms", o.max_rms,
                 "largest RMS difference (0-255 scale, as pytest-mpl's tol) within tolerance; off by default");
  cmd.add_option("--hashes", o.hashes,
                 "a hash library (rotviz golden hash): `--hashes H ACTUAL_DIR`, or with GOLDEN_DIR too, hybrid")
      ->group("Folders");
  cmd.add_option("--report", o.report, "write an HTML report and summary.json to this folder (atomically)")
      ->group("Folders");
  cmd.add_flag("--all", o.all, "the report shows every file, not only those that differ")->group("Folders");
  cmd.add_option("--junit", o.junit, "write JUnit XML, one test case per file")->group("Folders");
  cmd.add_flag("--allow-extra", o.allow_extra, "an actual file with no golden does not fail")->group("Folders");
}

bool is_folder_mode(const DiffOptions& o) {
  std::error_code ec;
  if (o.hashes || o.report || o.junit || o.all || o.allow_extra) return true;  // flags of folders only
  if (o.actual.empty()) return false;
  // Two folders, or a folder and a path that does not exist (named as missing). A folder and a
  // file stay with the one-file diff, whose error says which one is not a PNG.
  const bool a = fs::is_directory(o.expected, ec), b = fs::is_directory(o.actual, ec);
  return (a && b) || (a && !fs::exists(o.actual, ec)) || (b && !fs::exists(o.expected, ec));
}

int run_folder_diff(const DiffOptions& o) {
  FolderRun run;
  if (o.hashes) {
    run.hashes_file = *o.hashes;
    if (o.actual.empty()) {
      run.actual_dir = o.expected;  // `--hashes H ACTUAL_DIR`: the one folder is the actual one
    } else {
      run.golden_dir = o.expected;
      run.actual_dir = o.actual;
    }
  } else {
    if (o.actual.empty()) throw UsageError("give GOLDEN_DIR and ACTUAL_DIR (or --hashes hashes.json ACTUAL_DIR)");
    run.golden_dir = o.expected;
    run.actual_dir = o.actual;
  }
  run.tolerance = parse_tolerance(o.max_delta, o.max_pixels, o.max_rms);
  if (o.out) run.out_dir = *o.out;
  if (o.report) run.report_dir = *o.report;
  if (o.junit) run.junit_file = *o.junit;
  if (o.all && !o.report) throw UsageError("--all: only with --report DIR");
  run.all = o.all;
  run.json = o.json;
  run.allow_extra = o.allow_extra;
  return run_folder_comparison(run).passed() ? kExitOk : kExitFailure;
}

}  // namespace rotviz::app
