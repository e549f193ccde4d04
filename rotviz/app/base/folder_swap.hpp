// SPDX-License-Identifier: MIT
#pragma once
/// The one atomic folder swap: a folder built whole in a hidden temporary beside its place
/// (`rotviz golden --report DIR`, `rotviz explore --export DIR`) goes into place in one step, so
/// that a reader sees the earlier folder or the new one, never a partial one or none.

#include <filesystem>
#include <string>

namespace rotviz::app {

/// Moves `built` to `target`: a rename onto a missing or empty `target`, else an exchange with
/// the earlier folder (renameat2 RENAME_EXCHANGE), which is then removed. Throws EnvironmentError
/// "WHAT: cannot …" naming the folders and why (`built` is left for the caller to remove).
void swap_folder_into_place(const std::filesystem::path& built, const std::filesystem::path& target,
                            const std::string& what);

}  // namespace rotviz::app
