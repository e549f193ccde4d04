// SPDX-License-Identifier: MIT
#pragma once
/// The flags a figure records in its PNG (text chunk rotviz:flags), and reading them back.
/// One line of printable ASCII, each flag `--name=value` (a stray byte becomes '?'); a value with
/// a space, a quote or a backslash is single-quoted as a POSIX shell would (`--matrix='0,-1,0; …'`),
/// so that the line can be pasted into a shell and split again exactly.

#include <string>
#include <string_view>
#include <vector>

namespace rotviz::app {

/// `args` ("--width=640", …) as the recorded line.
std::string record_flags(const std::vector<std::string>& args);

/// The arguments of a recorded line (the inverse of record_flags; also reads lines of older
/// versions, which joined the arguments with spaces unquoted).
std::vector<std::string> split_recorded_flags(std::string_view line);

}  // namespace rotviz::app
