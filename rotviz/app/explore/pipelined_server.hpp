// SPDX-License-Identifier: MIT
#pragma once
/// cpp-httplib's server with each connection served from one buffered stream, so that pipelined
/// requests (several sent in one write, RFC 9112 §9.3.2) are all answered, in order.
///
/// WORKAROUND(cpp-httplib 0.11): httplib makes a new SocketStream for every request of a keep-alive
/// connection; the stream reads ahead 4 KiB, and what it read beyond the first request — the
/// second and third requests of a pipelining client — is dropped with it: only the first was
/// answered, then the connection idled until the keep-alive timeout. This server overrides the
/// one per-connection hook httplib has (process_and_close_socket) with the same loop over one
/// stream for the whole connection, and puts the connection under the header deadline
/// (header_deadline.hpp) by its socket, known exactly here.

#include <httplib.h>

#include "rotviz/app/explore/header_deadline.hpp"

namespace rotviz::app {

class PipelinedServer : public httplib::Server {
 public:
  explicit PipelinedServer(HeaderDeadline& deadline) : deadline_(deadline) {}

 private:
  bool process_and_close_socket(socket_t sock) override;
  /// Waits (in short slices, to notice a stop) for the next request of a keep-alive connection.
  bool next_request_comes(socket_t sock) const;

  HeaderDeadline& deadline_;
};

}  // namespace rotviz::app
