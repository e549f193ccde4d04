// SPDX-License-Identifier: MIT
#include "rotviz/app/output/gl_session.hpp"

namespace rotviz::app {

GlSession& gl_session() {
  static GlSession* session = nullptr;  // reachable until exit, on purpose (see the header)
  if (!session) session = new GlSession();
  return *session;
}

std::mutex& gl_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace rotviz::app
