// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/gl.hpp"

#include <mutex>

namespace rotviz::render::gl {

#define ROTVIZ_GL_DEFINE(name, NAME) PFNGL##NAME##PROC gl##name = nullptr;
ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_DEFINE)
#undef ROTVIZ_GL_DEFINE

std::string load_gl_functions(void* (*get)(const char* name)) {
  static std::mutex mutex;  // contexts are made current on several threads (the explorer's)
  static void* (*loaded)(const char*) = nullptr;
  const std::lock_guard lock(mutex);
  if (get == loaded) return "";
  std::string missing;
#define ROTVIZ_GL_LOAD(name, NAME)                                            \
  gl##name = reinterpret_cast<PFNGL##NAME##PROC>(get("gl" #name));            \
  if (gl##name == nullptr && missing.empty()) missing = "gl" #name;
  ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_LOAD)
#undef ROTVIZ_GL_LOAD
  loaded = missing.empty() ? get : nullptr;
  return missing;
}

}  // namespace rotviz::render::gl
