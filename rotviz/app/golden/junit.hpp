// SPDX-License-Identifier: MIT
#pragma once
/// `--junit FILE`: the comparison as JUnit XML, the format GitLab (artifacts:reports:junit),
/// Jenkins (junit step) and GitHub test-report actions display. One <testcase> per compared file
/// (image or manifest), classname "rotviz.golden.<scene or folder>", name its relative path; a
/// failing one carries <failure message="…" type="different|missing|extra">; a file within
/// tolerance passes with its metrics in <system-out>. Written atomically.

#include <filesystem>
#include <string>

#include "rotviz/app/golden/folder_diff.hpp"

namespace rotviz::app {

std::string junit_xml(const FolderDiffResult& result, const std::string& suite_name);

/// Throws EnvironmentError when FILE cannot be written.
void write_junit(const std::filesystem::path& file, const FolderDiffResult& result, const std::string& suite_name);

}  // namespace rotviz::app
