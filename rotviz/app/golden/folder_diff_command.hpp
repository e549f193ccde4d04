// SPDX-License-Identifier: MIT
#pragma once
/// Folder and hash modes of `rotviz diff` (rotviz/app/golden/diff_command.cpp hands over to them), and the
/// run of a folder comparison with its outputs (lines on stdout, --json, --out, --report, --junit)
/// that `rotviz golden check` shares:
///   rotviz diff GOLDEN_DIR ACTUAL_DIR [tolerance] [--out DIR] [--json] [--report DIR [--all]] [--junit FILE]
///   rotviz diff --hashes hashes.json ACTUAL_DIR [...]             hash mode
///   rotviz diff --hashes hashes.json GOLDEN_DIR ACTUAL_DIR [...]  hybrid: the hash first, the image when it differs
/// Exit 0 when every file is identical or within tolerance, 1 when one differs, is missing or is
/// extra (unless --allow-extra), 2 on any error (a folder that does not exist, a file that is not
/// a PNG, a hash library that is not one, a report folder that cannot be written): one line on
/// stderr, and no report, no JUnit file.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/app/golden/diff_command.hpp"
#include "rotviz/app/golden/folder_diff.hpp"

namespace rotviz::app {

struct FolderRun {
  std::optional<std::filesystem::path> golden_dir;
  std::optional<std::filesystem::path> hashes_file;
  std::filesystem::path actual_dir;
  DiffTolerance tolerance;
  std::optional<std::filesystem::path> out_dir, report_dir, junit_file;
  bool all = false, json = false, allow_extra = false, quiet = false;
  std::map<std::string, std::string> roots;  ///< FolderDiffRequest::roots
  std::vector<std::filesystem::path> input_files;  ///< other files the run reads (scenes): never an output
  std::string title = "rotviz diff";         ///< the report's title and the JUnit suite's name
  std::string prefix = "rotviz diff";        ///< of warnings on stderr
  nlohmann::json context = nlohmann::json::object();  ///< extra keys of the JSON summary
};

/// Checks the inputs (UsageError), compares, prints a line per file that is not identical and a
/// counts line (or, with json, the summary), writes --out, --junit and --report (atomically, last).
FolderDiffResult run_folder_comparison(const FolderRun& run);

/// The checks run_folder_comparison makes before it compares (a golden folder that does not exist,
/// a report folder that cannot be written, a hash library that is not one, …), for a caller that has
/// work of its own to do first (`golden check` renders): bad input is found before any work.
void check_folder_run(const FolderRun& run);

/// The folder-mode flags of `rotviz diff` (--hashes, --max-rms, --report, --all, --junit, --allow-extra).
void add_folder_diff_flags(CLI::App& cmd, DiffOptions& options);

/// True when `options` asks for folder or hash mode (--hashes, or a folder as an argument).
bool is_folder_mode(const DiffOptions& options);

/// Runs folder or hash mode; returns the exit code (errors are thrown, as DiffError's are).
int run_folder_diff(const DiffOptions& options);

}  // namespace rotviz::app
