// SPDX-License-Identifier: MIT
#include "rotviz/app/base/limits.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string_view>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {

std::int64_t Limit::value() const {
  const char* text = std::getenv(env);
  if (text == nullptr) return fallback;
  const std::string_view s(text);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < 1 || v > ceiling) {
    throw UsageError(std::string(env) + "=" + std::string(s) + ": must be a whole number in 1.." +
                     std::to_string(ceiling) + " (the limit of " + what + "; unset it for the default " +
                     std::to_string(fallback) + ")");
  }
  return v;
}

std::string Limit::how_to_raise(std::int64_t in_force) const {
  std::string text = " (the limit is " + std::to_string(in_force) + " " + what + "; ";
  if (in_force < ceiling) {
    text += std::string(env) + "=N raises it, up to " + std::to_string(ceiling) + ")";
  } else {
    text += "the largest " + std::string(env) + " allows)";
  }
  return text;
}

namespace limits {

void check_point_coordinates(const std::vector<double>& p, const std::string& where) {
  for (const double x : p) {
    if (!(std::abs(x) <= kMaxPointCoordinate)) {
      char text[160];
      std::snprintf(text, sizeof text, ": each coordinate must be in [-1e+06, 1e+06], got %g", x);
      throw UsageError(where + text);
    }
  }
}

void check_pixels(const render::figure::OutputOptions& out, const std::string& where) {
  const std::int64_t ss = out.supersample;
  const std::int64_t pixels = std::int64_t{out.width} * out.height * ss * ss;
  const std::int64_t limit = kPixels.value();
  if (pixels > limit) {
    throw UsageError(where + ": " + std::to_string(out.width) + "×" + std::to_string(out.height) + " × supersample " +
                     std::to_string(out.supersample) + "² = " + std::to_string(pixels) + " pixels to render" +
                     kPixels.how_to_raise(limit));
  }
}

double available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (meminfo >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024.0;
    meminfo.ignore(64, '\n');
  }
  return 0;
}

double frame_memory_bytes(const render::figure::OutputOptions& out, int extra_images) {
  const double w = double(out.width) * out.supersample, h = double(out.height) * out.supersample;
  const double samples = 4;  // MSAA
  return w * h * (samples * 8 + 4 + 4) + double(out.width) * out.height * 4.0 * (2 + extra_images);
}

double memory_budget_bytes(const char** source) {
  double budget = 0;
  if (source) *source = "available (MemAvailable)";
  if (const char* text = std::getenv(kMemoryEnv)) {
    const std::string_view s(text);
    std::int64_t mb = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), mb);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || mb < 1 || mb > (std::int64_t{1} << 40)) {
      throw UsageError(std::string(kMemoryEnv) + "=" + std::string(s) +
                       ": must be a whole number of megabytes, at least 1 (unset it to use MemAvailable)");
    }
    budget = double(mb) * 1e6;
    if (source) *source = "allowed (ROTVIZ_MAX_MEMORY_MB)";
  } else {
    budget = available_memory_bytes();
  }
  return budget;
}

void check_memory(const render::figure::OutputOptions& out, int extra_images) {
  const double bytes = frame_memory_bytes(out, extra_images);
  const char* source = nullptr;
  const double budget = memory_budget_bytes(&source);
  if (budget > 0 && bytes > budget) {
    char text[300];
    std::snprintf(text, sizeof text,
                  "a %d×%d frame (supersample %d) needs about %.0f MB but only %.0f MB are %s; make it smaller, "
                  "or set ROTVIZ_MAX_MEMORY_MB if more can be used",
                  out.width, out.height, out.supersample, bytes / 1e6, budget / 1e6, source);
    throw EnvironmentError(text);
  }
}

void check_all_variables() {
  for (const Limit* l : {&kPixels, &kFrames, &kMeshBytes, &kMeshVertices, &kMeshTriangles, &kSceneBytes}) l->value();
  if (std::getenv(kMemoryEnv) != nullptr) memory_budget_bytes();
}

}  // namespace limits
}  // namespace rotviz::app
