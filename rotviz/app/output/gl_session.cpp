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

EarlyGlSession::EarlyGlSession(bool wanted) {
  if (!wanted) return;
  thread_ = std::thread([] {
    try {
      const std::lock_guard lock(gl_mutex());
      (void)gl_session();
    } catch (...) {  // reported by the caller's own gl_session()
    }
  });
}

EarlyGlSession::~EarlyGlSession() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace rotviz::app
