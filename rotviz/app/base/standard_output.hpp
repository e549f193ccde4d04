// SPDX-License-Identifier: MIT
#pragma once
/// `-o -`: a whole file written to standard output (a figure into a pipe), with every write
/// checked: a full disk or a closed reader is an EnvironmentError, not a silently short image.

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <unistd.h>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {

inline void write_standard_output(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw EnvironmentError(std::string("-o -: cannot write to standard output: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace rotviz::app
