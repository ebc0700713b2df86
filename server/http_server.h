// The HTTP front. One reactor thread (epoll) owns every client connection:
// it accepts, reads each request head (and a Content-Length body within
// --max-body) without blocking, under a total deadline and the limits of
// server/connection_guard.h, and answers what breaks them itself. Only
// complete requests reach the --http-threads pool, where cpp-httplib's
// process_request() routes them (hooks: X-Request-Id, Server-Timing,
// problem+json errors, nosniff, CORS) and writes the response under a total
// write deadline; a keep-alive connection then goes back to the reactor, so
// slow or idle clients hold no thread (the thread waits 200 us for the next
// request, and serves it itself if it comes whole).
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <httplib.h>

#include "server/connection_guard.h"
#include "server/service.h"

namespace glint {

struct Connection;  // http_server.cpp

class HttpServer {
 public:
  explicit HttpServer(Service& service);
  ~HttpServer();

  // Binds host:port; on failure the message says why (port in use, ...).
  std::optional<std::string> bind();
  int port() const { return port_; }
  // Serves until stop(), then drains: the kernel's backlog and partial heads
  // are answered 503 shutting_down, requests already read are served (with
  // Connection: close), idle connections are closed. Returns once every
  // connection is closed.
  bool run();
  void stop();  // thread-safe; async-signal-safe it is not
  bool running() const { return running_; }
  // --max-connections after clamping below the open-file limit.
  int max_connections() const { return max_connections_; }

  // The test seam for fuzzing the request path: raw bytes, as a client would
  // send them on one connection (pipelined requests included), through the
  // same head checks and cpp-httplib's process_request(), with an in-memory
  // stream; returns every byte written back. No socket, no reactor.
  std::string serve_buffer(std::string_view raw_request_bytes);

 private:
  // cpp-httplib's Server for its routing: process_request() is protected.
  class Router : public httplib::Server {
   public:
    using httplib::Server::process_request;
    socket_t listening_socket() const { return svr_sock_; }
  };

  void configure();
  void install_hooks();
  void install_routes();
  bool allowed_origin(const httplib::Request& req) const;  // its Origin is one --allow-origin names

  // The reactor (run() on the calling thread) and the pool.
  void reactor_loop();
  void http_thread();
  void dispatch(std::unique_ptr<Connection> connection);
  void give_back(std::unique_ptr<Connection> connection, bool keep);
  // Serves one request from the connection's buffered bytes (then its
  // socket); true if the connection may carry another.
  bool serve_one(Connection& connection, std::string* sink, bool closing);
  // After a keep-alive response: true if the connection's next request came
  // at once and is the thread's to serve (see http_server.cpp).
  bool follow_up(Connection& connection);
  // The budgets of request bodies in flight, from the end of a head until
  // its response, taken and given back by the reactor and by a thread that
  // serves a follow-up: false (nothing held) if the body does not fit.
  bool hold_body(Connection& connection, const HeadCheck& check);
  void let_body_go(Connection& connection);
  std::int64_t max_models_held() const;

  Service& service_;
  Router router_;
  HeadLimits limits_;
  int port_ = 0;
  int max_connections_ = 0;
  int epoll_fd_ = -1, wake_fd_ = -1;
  std::atomic<bool> running_{false}, stopping_{false};
  std::atomic<std::int64_t> bodies_held_{0}, models_held_{0};  // see hold_body()
  bool listen_closed_ = false;

  std::mutex mutex_;  // guards the queues below
  std::condition_variable work_ready_;
  std::deque<std::unique_ptr<Connection>> work_;  // complete requests for the pool
  std::vector<std::pair<std::unique_ptr<Connection>, bool>> returned_;  // back from the pool; keep-alive?
  bool pool_closed_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace glint
