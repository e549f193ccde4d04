// SPDX-License-Identifier: MIT
#include "rotviz/app/base/folder_swap.hpp"

#include <fcntl.h>
#include <stdio.h>

#include <cerrno>
#include <cstring>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {

void swap_folder_into_place(const std::filesystem::path& built, const std::filesystem::path& target,
                            const std::string& what) {
  if (::rename(built.c_str(), target.c_str()) == 0) return;
  if (errno != ENOTEMPTY && errno != EEXIST)
    throw EnvironmentError(what + ": cannot rename " + built.string() + " to " + target.string() + ": " + std::strerror(errno));
  if (::renameat2(AT_FDCWD, built.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0)
    throw EnvironmentError(what + ": cannot replace " + target.string() + ": " + std::strerror(errno));
  std::error_code ec;
  std::filesystem::remove_all(built, ec);  // now the earlier folder
}

}  // namespace rotviz::app
