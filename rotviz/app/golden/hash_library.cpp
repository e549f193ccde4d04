// SPDX-License-Identifier: MIT
// Reading and writing hash libraries (see hash_library.hpp).
#include "rotviz/app/golden/hash_library.hpp"

#include <fstream>
#include <sstream>

#include "rotviz/app/golden/determinism.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/version.hpp"

namespace rotviz::app {
namespace {

constexpr const char* kAlgorithm = "sha256/rotviz-pixels-v1";

bool is_digest(const std::string& s) {
  if (s.size() != 64) return false;
  for (const char c : s) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

}  // namespace

nlohmann::json to_json(const HashLibrary& library) {
  nlohmann::json determinism = nlohmann::json::object();
  for (const auto& [name, value] : determinism_settings()) determinism[name] = value.empty() ? nlohmann::json() : nlohmann::json(value);
  nlohmann::json images = nlohmann::json::object();
  for (const auto& [path, digest] : library.images) images[path] = digest;
  return {{"rotviz_hash_library", 1}, {"algorithm", kAlgorithm}, {"rotviz", kVersion},
          {"machine", to_json(library.machine)}, {"determinism", determinism}, {"images", images}};
}

HashLibrary read_hash_library(const std::filesystem::path& path) {
  const std::string where = "--hashes " + path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw UsageError(where + ": " + (std::filesystem::exists(path, ec) ? "not a file" : "no such file"));
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw UsageError(where + ": cannot read it");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line 1, column 1: …".
    std::string what = e.what();
    if (const auto at = what.find("parse error"); at != std::string::npos) what = what.substr(at);
    throw UsageError(where + ": not JSON (" + what + ")");
  }
  if (!j.is_object() || !j.contains("rotviz_hash_library"))
    throw UsageError(where + ": not a rotviz hash library (no \"rotviz_hash_library\" key; make one with `rotviz golden hash DIR`)");
  if (!j["rotviz_hash_library"].is_number_integer() || j["rotviz_hash_library"].get<int>() != 1)
    throw UsageError(where + ": rotviz_hash_library " + j["rotviz_hash_library"].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + " is not a version this rotviz reads (1)");
  if (!j.contains("algorithm") || j["algorithm"] != kAlgorithm)
    throw UsageError(where + ": algorithm " + (j.contains("algorithm") ? j["algorithm"].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) : "(missing)") +
                     " is not " + kAlgorithm);
  if (!j.contains("images") || !j["images"].is_object()) throw UsageError(where + ": \"images\" must be an object");
  HashLibrary library;
  library.machine = machine_kind_from_json(j.value("machine", nlohmann::json::object()));
  for (const auto& [name, digest] : j["images"].items()) {
    if (!digest.is_string() || !is_digest(digest.get<std::string>()))
      throw UsageError(where + ": images." + name + ": not a SHA-256 digest (64 lower-case hex digits)");
    if (name.empty() || name.front() == '/' || name.find("..") != std::string::npos)
      throw UsageError(where + ": images: \"" + name + "\" is not a relative path inside the folder");
    library.images[name] = digest.get<std::string>();
  }
  return library;
}

}  // namespace rotviz::app
