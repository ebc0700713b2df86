// The HTTP front: cpp-httplib configured as a server needs (see
// shared/PLATFORM.md), the routes, and the hooks that make every response
// carry X-Request-Id and Server-Timing and every error problem+json.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <httplib.h>

#include "server/service.h"

namespace glint {

// cpp-httplib's Server, with the listening socket reachable so that its
// backlog can be raised: 0.11.4 listens with a fixed backlog of 5, and a
// burst of 32 new connections then sees SYN retries (shared/PLATFORM.md).
class ListeningServer : public httplib::Server {
 public:
  socket_t listening_socket() const { return svr_sock_; }
};

class HttpServer {
 public:
  explicit HttpServer(Service& service);
  ~HttpServer();

  // Binds host:port; on failure the message says why (port in use, ...).
  std::optional<std::string> bind();
  int port() const { return port_; }
  bool run();   // serves until stop(); in-flight requests finish first
  void stop();  // thread-safe
  bool running() const { return server_.is_running(); }

 private:
  void configure();
  void install_hooks();
  void install_routes();

  Service& service_;
  ListeningServer server_;
  int port_ = 0;
};

}  // namespace glint
