// SPDX-License-Identifier: MIT
#pragma once
/// Shared by the fuzz targets: a private temporary folder (the loaders under test take paths, so
/// an input is written to a file there), and the rule every target checks — bad input is a clean,
/// one-line error of the documented type, anything else (another exception, a crash, a sanitizer
/// report, a leak, a hang) is a finding.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

namespace rotviz::fuzz {

/// A folder of its own for this process, removed at exit.
inline const std::filesystem::path& temp_dir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/rotviz_fuzz_XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("rotviz fuzz: mkdtemp");
      std::abort();
    }
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(temp_dir(), ec);
    });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

/// Writes `bytes` to `name` in temp_dir() and returns its path.
inline std::filesystem::path write_temp_file(const std::string& name, std::string_view bytes) {
  const auto path = temp_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::perror("rotviz fuzz: cannot write the input file");
    std::abort();
  }
  return path;
}

/// A property the code under test promises did not hold: report it like a sanitizer would.
[[noreturn]] inline void violated(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "rotviz fuzz: violated: %s %s\n", what, detail.c_str());
  std::abort();
}

/// A clean error's message is one line (the README's promise for every bad input).
inline void check_one_line(const char* what, std::string_view message) {
  if (message.empty() || message.find('\n') != std::string_view::npos) violated(what, "message is not one line: " + std::string(message));
}

}  // namespace rotviz::fuzz
