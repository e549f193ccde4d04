// SPDX-License-Identifier: MIT
#pragma once
/// Small helpers for tests that check files with other programs (pdftoppm, qpdf, gs, pdflatex):
/// run a shell command and capture its stdout, read a file, quote a path.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rotviz::test {

namespace fs = std::filesystem;

struct Shell {
  int status = -1;
  std::string out;
};

/// Runs `cmd` through /bin/sh, capturing stdout (stderr goes to the test's log).
inline Shell sh(const std::string& cmd) {
  Shell r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline bool have(const std::string& tool) { return sh("command -v " + tool + " >/dev/null 2>&1").status == 0; }

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

/// Fails the test (fatally) when `tool` is not on PATH, naming the Debian package.
#define require_tool(tool, package) \
  ASSERT_TRUE(::rotviz::test::have(tool)) << (tool) << " is missing: install " << (package) << " (scripts/install-deps.sh)"

}  // namespace rotviz::test
