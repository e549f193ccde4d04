// SPDX-License-Identifier: MIT
#include "rotviz/app/cli/shader_cache.hpp"

#include <pwd.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace rotviz::app {

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

/// The folder Mesa 22 (util/disk_cache_os.c) would use, or "" when it would find none.
std::filesystem::path mesa_cache_dir() {
  for (const char* name : {"MESA_SHADER_CACHE_DIR", "MESA_GLSL_CACHE_DIR"}) {
    if (const std::string dir = env(name); !dir.empty()) return dir;
  }
  if (const std::string xdg = env("XDG_CACHE_HOME"); !xdg.empty()) return std::filesystem::path(xdg) / "mesa_shader_cache";
  std::string home = env("HOME");
  if (home.empty()) {
    if (const passwd* pw = ::getpwuid(::getuid()); pw != nullptr && pw->pw_dir != nullptr) home = pw->pw_dir;
  }
  if (home.empty()) return {};
  return std::filesystem::path(home) / ".cache" / "mesa_shader_cache";
}

}  // namespace

void prepare_shader_cache() {
  if (std::getenv("MESA_SHADER_CACHE_DISABLE") != nullptr || std::getenv("MESA_GLSL_CACHE_DISABLE") != nullptr) return;
  const std::filesystem::path dir = mesa_cache_dir();
  std::error_code ec;
  const bool usable = !dir.empty() && (std::filesystem::create_directories(dir, ec), !ec) &&
                      std::filesystem::is_directory(dir, ec) && ::access(dir.c_str(), W_OK | X_OK) == 0;
  if (!usable) ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
}

}  // namespace rotviz::app
