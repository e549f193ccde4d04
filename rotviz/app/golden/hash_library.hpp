// SPDX-License-Identifier: MIT
#pragma once
/// A hash library (`rotviz golden hash DIR > hashes.json`, read by `rotviz diff --hashes`): the
/// SHA-256 of every golden image's decoded pixels (rotviz/app/golden/pixel_hash.hpp) instead of the
/// images, with the machine kind it was made on and the determinism settings it assumes:
///   {"rotviz_hash_library": 1, "algorithm": "sha256/rotviz-pixels-v1", "rotviz": "0.x",
///    "machine": {cpu_vendor, cpu_model, cpu_flags, gl_renderer, gl_version},
///    "determinism": {"LP_NUM_THREADS": "2", …},
///    "images": {"reference.png": "<64 hex digits>", "anim/frame_0000.png": "…", …}}
/// Paths are relative to the folder hashed, with '/' between folders.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "rotviz/app/golden/machine_kind.hpp"

namespace rotviz::app {

struct HashLibrary {
  MachineKind machine;
  std::map<std::string, std::string> images;  ///< relative path → SHA-256 (hex)
};

nlohmann::json to_json(const HashLibrary& library);

/// Reads and checks a library; a missing or unreadable file, text that is not JSON, or JSON that
/// is not a library (a missing key, a digest that is not 64 hex digits) is a UsageError naming the
/// file and what is wrong.
HashLibrary read_hash_library(const std::filesystem::path& path);

}  // namespace rotviz::app
