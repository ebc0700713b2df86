#include "server/http_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include "renderer/clock.h"
#include "server/access_log.h"
#include "server/iovec_advance.h"
#include "server/request_context.h"
#include "server/routes.h"

namespace glint {

// One client connection. The reactor owns it while it waits for a request
// (or lingers before closing); an HTTP thread owns it while it serves one.
struct Connection {
  int fd = -1;
  std::string in;  // received, not yet consumed (after dispatch: the normalised head first)
  enum class State { head, body, closing } state = State::head;
  Clock::time_point deadline;  // of the current state
  bool idle = false;           // a keep-alive connection waiting for its next request
  std::size_t scanned = 0;     // state head: bytes of `in` already looked at for a line end
  bool refused_at_accept = false;  // past --max-connections or at shutdown: not counted as open
  HeadCheck check;             // state body: the head whose body is awaited
  std::string out;             // bytes the reactor still has to write (a refusal, 100 Continue)
  std::size_t out_at = 0;
  bool refused = false;        // `out` is a refusal: linger and close after it
  std::int64_t body_held = 0;  // of its budget (HttpServer::hold_body), from the head's end until the response
  bool model_body = false;     // held against the model uploads' budget
  std::uint32_t events = 0;    // registered with epoll (0: not registered)
  std::string remote_ip = "127.0.0.1", local_ip = "127.0.0.1";
  int remote_port = 0, local_port = 0;
};

namespace {

using HandlerResponse = httplib::Server::HandlerResponse;

constexpr int kListenBacklog = 1024;  // capped by net.core.somaxconn
constexpr auto kLinger = std::chrono::seconds(2);  // after a last response: reading what the client still sends
constexpr int kMaxRefusing = 256;     // refusals being written past the cap at once; beyond, closed at once
constexpr std::size_t kReadChunk = 64 << 10;
constexpr std::chrono::nanoseconds kFollowUpWait = std::chrono::microseconds(200);  // see follow_up()

// SO_REUSEADDR (a restart may bind over TIME_WAIT) but not SO_REUSEPORT,
// cpp-httplib's default, with which a second server silently shares the
// port. TCP_NODELAY: with Nagle on, keep-alive responses wait ~40 ms.
void socket_options(socket_t sock) {
  int yes = 1;
  ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
}

bool acceptable_request_id(const std::string& id) {
  if (id.empty() || id.size() > 128) return false;
  for (char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.' && c != ':') return false;
  return true;
}

bool has_body(const httplib::Request& req) {
  return req.has_header("Transfer-Encoding") || req.get_header_value<std::uint64_t>("Content-Length") > 0;
}

std::string server_timing(const RequestContext& context) {
  char text[256];
  double total = ms_since(context.start);
  std::snprintf(text, sizeof text,
                "parse;dur=%.3f, queue;dur=%.3f, render;dur=%.3f, readback;dur=%.3f, encode;dur=%.3f, "
                "total;dur=%.3f",
                context.parse_ms, context.queue_ms, context.render_ms, context.readback_ms, context.encode_ms,
                total);
  std::string value = text;
  if (!context.cache.empty()) value += ", cache;desc=" + context.cache;
  return value;
}

// Why bind() failed, from a probe socket with the same options.
std::string bind_failure(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  std::string where = host + ":" + std::to_string(port);
  if (int error = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); error != 0)
    return "cannot listen on " + where + ": " + ::gai_strerror(error);
  std::string reason = "unknown error";
  int sock = ::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol);
  if (sock >= 0) {
    socket_options(sock);
    if (::bind(sock, found->ai_addr, found->ai_addrlen) != 0 || ::listen(sock, 5) != 0) reason = std::strerror(errno);
    ::close(sock);
  }
  ::freeaddrinfo(found);
  std::string message = "cannot listen on " + where + ": " + reason;
  if (reason == std::strerror(EADDRINUSE))
    message += " (another server, perhaps another glint serve, holds the port; choose one with --port)";
  return message;
}

// Set by the logger when the response said Connection: close (close_after()
// or cpp-httplib's own), read by serve_one() on the same thread.
bool& close_requested() {
  thread_local bool requested = false;
  return requested;
}

void describe_address(const sockaddr_storage& address, socklen_t size, std::string& ip, int& port) {
  char host[NI_MAXHOST], service[NI_MAXSERV];
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&address), size, host, sizeof host, service, sizeof service,
                    NI_NUMERICHOST | NI_NUMERICSERV) == 0) {
    ip = host;
    port = std::atoi(service);
  }
}

int ms_until(Clock::time_point deadline) {
  auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 1 << 30));
}

// What cpp-httplib reads a request from and writes its response to: the
// bytes the reactor buffered (the normalised head, a Content-Length body,
// pipelined bytes), then the socket itself (a chunked body) under a total
// deadline and a byte budget; writes wait with poll() under a total deadline
// for the whole response. With a sink instead of a socket (serve_buffer),
// reads end with the buffer and writes append to the sink.
class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(Connection& connection, std::string* sink, const ServeOptions& options)
      : connection_(connection),
        sink_(sink),
        read_deadline_(Clock::now() + std::chrono::milliseconds(options.body_timeout_ms)),
        read_budget_(4 * std::max(options.max_body, options.max_model_bytes) + (64 << 10)),  // chunk framing included; the route counts payload
        write_timeout_(options.write_timeout_ms) {}

  bool is_readable() const override { return at_ < connection_.in.size() || connection_.fd >= 0; }
  bool is_writable() const override { return !failed_; }

  ssize_t read(char* ptr, size_t size) override {
    if (!flush()) return -1;  // what was written goes out before waiting on the client
    if (at_ < connection_.in.size()) {
      std::size_t n = std::min(size, connection_.in.size() - at_);
      std::memcpy(ptr, connection_.in.data() + at_, n);
      at_ += n;
      return static_cast<ssize_t>(n);
    }
    if (connection_.fd < 0) return 0;
    if (read_budget_ <= 0) return fail();
    size = std::min<std::size_t>(size, static_cast<std::size_t>(read_budget_));
    while (true) {
      ssize_t n = ::recv(connection_.fd, ptr, size, MSG_DONTWAIT);
      if (n >= 0) {
        read_budget_ -= n;
        return n;
      }
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) return fail();
      int left = ms_until(read_deadline_);
      if (left <= 0) return fail();
      pollfd wait{connection_.fd, POLLIN, 0};
      ::poll(&wait, 1, left);
    }
  }

  // Small writes (cpp-httplib's status line and headers) wait in `pending_`
  // and leave with the next write or at flush(): a response goes out in one
  // sendmsg(), one segment and one wake-up of the client, not two.
  ssize_t write(const char* ptr, size_t size) override {
    if (sink_) {
      sink_->append(ptr, size);
      return static_cast<ssize_t>(size);
    }
    if (failed_ || connection_.fd < 0) return fail();
    if (!writing_) {
      write_deadline_ = Clock::now() + std::chrono::milliseconds(write_timeout_);
      writing_ = true;
    }
    if (pending_.size() + size <= kCoalesceBytes) {
      pending_.append(ptr, size);
      return static_cast<ssize_t>(size);
    }
    if (!send_all(ptr, size)) return fail();
    return static_cast<ssize_t>(size);
  }

  // Sends what write() kept back; false (and failed) if the client is gone
  // or reads too slowly.
  bool flush() {
    if (pending_.empty() || sink_) return !failed_;
    if (failed_ || connection_.fd < 0 || !send_all(nullptr, 0)) return fail(), false;
    return true;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = connection_.remote_ip;
    port = connection_.remote_port;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = connection_.local_ip;
    port = connection_.local_port;
  }
  // Only read by cpp-httplib to refuse descriptors past select()'s
  // FD_SETSIZE, which this stream (poll()) does not use.
  socket_t socket() const override {
    return connection_.fd >= 0 && connection_.fd < FD_SETSIZE ? connection_.fd : INVALID_SOCKET;
  }

  std::size_t consumed() const { return at_; }
  bool failed() const { return failed_; }

 private:
  static constexpr std::size_t kCoalesceBytes = 16 << 10;

  // `pending_` and then [data, data + size) in as few sendmsg() calls as the
  // socket takes, within the write deadline; `pending_` is empty after.
  bool send_all(const char* data, std::size_t size) {
    iovec parts[2] = {{pending_.data(), pending_.size()}, {const_cast<char*>(data), size}};
    msghdr message{};
    message.msg_iov = parts;
    message.msg_iovlen = 2;
    advance_past_sent(message, 0);  // past an empty `pending_`
    while (message.msg_iovlen > 0) {
      ssize_t n = ::sendmsg(connection_.fd, &message, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) {
        advance_past_sent(message, static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return false;
      int left = ms_until(write_deadline_);
      if (left <= 0) return false;  // --write-timeout-ms: the client reads too slowly
      pollfd wait{connection_.fd, POLLOUT, 0};
      ::poll(&wait, 1, left);
    }
    pending_.clear();
    return true;
  }

  std::string pending_;
  ssize_t fail() {
    failed_ = true;
    return -1;
  }

  Connection& connection_;
  std::string* sink_;
  std::size_t at_ = 0;
  Clock::time_point read_deadline_, write_deadline_;
  std::int64_t read_budget_;
  int write_timeout_;
  bool writing_ = false, failed_ = false;
};

// --max-connections, clamped below the open-file limit (raised to its hard
// maximum first), keeping room for the workers' pipes and files.
int clamp_connections(const ServeOptions& options) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0) return options.max_connections;
  if (limit.rlim_cur < limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
    ::setrlimit(RLIMIT_NOFILE, &limit);
    ::getrlimit(RLIMIT_NOFILE, &limit);
  }
  if (limit.rlim_cur == RLIM_INFINITY) return options.max_connections;
  long long reserve = 64 + 8LL * options.workers + kMaxRefusing;
  long long room = static_cast<long long>(limit.rlim_cur) - reserve;
  int clamped = static_cast<int>(std::clamp<long long>(room, 1, options.max_connections));
  if (clamped < options.max_connections)
    std::fprintf(stderr, "glint serve: --max-connections %d lowered to %d (open-file limit %llu)\n",
                 options.max_connections, clamped, static_cast<unsigned long long>(limit.rlim_cur));
  return clamped;
}

}  // namespace

HttpServer::HttpServer(Service& service) : service_(service) {
  const ServeOptions& options = service_.options;
  limits_ = HeadLimits{.max_head_bytes = static_cast<std::size_t>(options.max_head_bytes),
                       .max_headers = static_cast<std::size_t>(options.max_headers),
                       .max_body = options.max_body,
                       .max_model_body = options.max_model_bytes};
  max_connections_ = clamp_connections(options);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  configure();
  install_hooks();
  install_routes();
}

HttpServer::~HttpServer() {
  stop();
  if (router_.listening_socket() != INVALID_SOCKET && !running_) ::close(router_.listening_socket());
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

void HttpServer::configure() {
  const ServeOptions& options = service_.options;
  router_.set_socket_options(socket_options);
  router_.set_tcp_nodelay(true);
  // Only the Keep-Alive header's text: the reactor keeps connections itself.
  router_.set_keep_alive_max_count(1'000'000);
  router_.set_keep_alive_timeout(advertised_keep_alive_s(options.keep_alive_ms));
  // A backstop for bodies with Content-Length; chunked bodies are counted by
  // the render route itself (cpp-httplib does not bound them).
  router_.set_payload_max_length(static_cast<std::size_t>(std::max(options.max_body, options.max_model_bytes)));
}

bool HttpServer::allowed_origin(const httplib::Request& req) const {
  const auto& origins = service_.options.allow_origins;
  if (origins.empty() || !req.has_header("Origin")) return false;
  return std::find(origins.begin(), origins.end(), req.get_header_value("Origin")) != origins.end();
}

void HttpServer::install_hooks() {
  router_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    RequestContext& context = current_request();
    if (context.active) service_.metrics.http_finished();  // the last request's logger never ran
    context = RequestContext{};
    context.active = true;
    context.path = req.path;
    std::string id = req.get_header_value("X-Request-Id");
    context.id = acceptable_request_id(id) ? id : new_request_id();
    service_.metrics.http_started();

    const RouteSpec* route = match_route(req.path);
    if (route) context.route = route->label;
    if (route && req.method == "OPTIONS") {
      res.status = 204;
      res.set_header("Allow", route->allow);
      // A CORS preflight from an origin --allow-origin names (post-routing adds the origin).
      if (req.has_header("Access-Control-Request-Method") && allowed_origin(req)) {
        res.set_header("Access-Control-Allow-Methods", route->allow);
        res.set_header("Access-Control-Allow-Headers", "Content-Type, X-Request-Id, If-None-Match");
        res.set_header("Access-Control-Max-Age", "600");
      }
      return HandlerResponse::Handled;
    }
    if (route && !route_allows(*route, req.method)) {
      ProblemDetails problem = make_problem(405, "method_not_allowed", "Method Not Allowed",
                             req.method + " is not allowed on " + route->label + "; allowed: " + route->allow);
      res.set_header("Allow", route->allow);
      send_problem(res, std::move(problem));
      if (has_body(req)) close_after(res);
      return HandlerResponse::Handled;
    }
    bool body_post = route && route->reads_body && req.method == "POST";
    if (has_body(req) && !body_post) {
      // Only POST /v1/render and /v1/compare read a body; leave others unread and close.
      close_after(res);
      if (!route) {
        send_problem(res, problem_for_status(404));
        return HandlerResponse::Handled;
      }
    }
    // A model file has its own limit (--max-model-bytes), a JSON body --max-body.
    const bool model_post = body_post && std::string_view(route->label) == "/v1/models";
    const std::int64_t body_limit = model_post ? service_.options.max_model_bytes : service_.options.max_body;
    if (body_post && req.get_header_value<std::uint64_t>("Content-Length") > static_cast<std::uint64_t>(body_limit)) {
      ProblemDetails problem = make_problem(413, model_post ? "model_too_large" : "body_too_large", "Content Too Large",
                             "the body is " + req.get_header_value("Content-Length") + " bytes; the limit is " +
                                 std::to_string(body_limit) + (model_post ? " (--max-model-bytes)" : ""));
      send_problem(res, std::move(problem));
      close_after(res);
      return HandlerResponse::Handled;
    }
    return HandlerResponse::Unhandled;
  });

  // cpp-httplib calls this for every status >= 400 just before writing,
  // including its own plain-text ones (400, 413, 414, 404): those become
  // problem+json; ours already are.
  router_.set_error_handler(httplib::Server::HandlerWithResponse(
      [](const httplib::Request&, httplib::Response& res) {
        RequestContext& context = current_request();
        if (context.id.empty()) context.id = new_request_id();  // cpp-httplib answered before routing
        if (res.get_header_value("Content-Type") == kProblemMime) return HandlerResponse::Unhandled;
        send_problem(res, problem_for_status(res.status));
        return HandlerResponse::Handled;
      }));

  router_.set_exception_handler([](const httplib::Request& req, httplib::Response& res, std::exception_ptr error) {
    std::string what = "unknown exception";
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    std::fprintf(stderr, "glint serve: request %s %s: internal error: %s\n", current_request().id.c_str(),
                 req.path.c_str(), what.c_str());
    send_problem(res, problem_for_status(500));
  });

  // The last hook before the response is written: counted here (not in the
  // logger, which runs after the write) so a client that reads /metrics
  // right after its response sees it counted.
  router_.set_post_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    RequestContext& context = current_request();
    service_.metrics.count_request(context.route, req.method.empty() ? "-" : req.method, res.status);
    if (context.id.empty()) context.id = new_request_id();  // cpp-httplib answered before routing
    res.set_header("X-Request-Id", context.id);
    res.set_header("Server-Timing", server_timing(context));
    if (!res.has_header("X-Content-Type-Options")) res.set_header("X-Content-Type-Options", "nosniff");
    // cpp-httplib has cut the body to the one range asked for, but keeps a
    // status the handler set: a part is 206 (a multi-range request arrives
    // here without its Range header, whole, 200).
    if (res.status == 200 && res.has_header("Content-Range")) res.status = 206;
    // cpp-httplib 0.11 gives every bodiless response "Content-Length: 0";
    // RFC 9110 §8.6 forbids it on a 204, and on a 304 unless it equals the
    // 200's length (a client may take it for the image's): none is sent.
    if (res.status == 204 || res.status == 304) res.headers.erase("Content-Length");
    if (!service_.options.allow_origins.empty()) {
      // CORS only for the origins named; the answer varies with Origin either way.
      res.set_header("Vary", res.has_header("Vary") ? res.get_header_value("Vary") + ", Origin" : "Origin");
      if (allowed_origin(req)) {
        res.set_header("Access-Control-Allow-Origin", req.get_header_value("Origin"));
        res.set_header("Access-Control-Expose-Headers", "X-Request-Id, Server-Timing, ETag, Retry-After");
      }
    }
  });

  router_.set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    RequestContext& context = current_request();
    double total_s = std::chrono::duration<double>(Clock::now() - context.start).count();
    service_.metrics.request.observe(total_s);
    write_access_log(service_.options.log_format, req, res, context, total_s * 1000);
    if (context.close_connection || res.get_header_value("Connection") == "close") close_requested() = true;
    if (context.active) service_.metrics.http_finished();
    context = RequestContext{};
  });
}

void HttpServer::install_routes() {
  install_render_routes(router_, service_);
  install_compare_routes(router_, service_);
  install_explain_routes(router_, service_);
  install_info_routes(router_, service_);
  install_model_routes(router_, service_);
  install_static_routes(router_, service_);
}

std::optional<std::string> HttpServer::bind() {
  const ServeOptions& options = service_.options;
  if (options.port == 0) {
    port_ = router_.bind_to_any_port(options.host);
  } else if (router_.bind_to_port(options.host, options.port)) {
    port_ = options.port;
  }
  if (port_ <= 0) return bind_failure(options.host, options.port);
  // listen() again on a listening socket only changes its backlog (Linux).
  ::listen(router_.listening_socket(), kListenBacklog);
  return std::nullopt;
}

bool HttpServer::run() {
  if (router_.listening_socket() == INVALID_SOCKET || listen_closed_) return false;
  epoll_fd_ = ::epoll_create1(EPOLL_CLOEXEC);
  if (epoll_fd_ < 0 || wake_fd_ < 0) return false;
  for (int i = 0; i < service_.options.http_threads; ++i) threads_.emplace_back(&HttpServer::http_thread, this);
  running_ = true;
  reactor_loop();
  {
    std::lock_guard lock(mutex_);
    pool_closed_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& thread : threads_) thread.join();
  threads_.clear();
  ::close(epoll_fd_);
  epoll_fd_ = -1;
  running_ = false;
  return true;
}

void HttpServer::stop() {
  stopping_ = true;
  std::uint64_t one = 1;
  if (wake_fd_ >= 0) [[maybe_unused]] auto written = ::write(wake_fd_, &one, sizeof one);
}

void HttpServer::dispatch(std::unique_ptr<Connection> connection) {
  {
    std::lock_guard lock(mutex_);
    work_.push_back(std::move(connection));
  }
  work_ready_.notify_one();
}

void HttpServer::give_back(std::unique_ptr<Connection> connection, bool keep) {
  {
    std::lock_guard lock(mutex_);
    returned_.emplace_back(std::move(connection), keep);
  }
  std::uint64_t one = 1;
  [[maybe_unused]] auto written = ::write(wake_fd_, &one, sizeof one);
}

void HttpServer::http_thread() {
  while (true) {
    std::unique_ptr<Connection> connection;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return !work_.empty() || pool_closed_; });
      if (work_.empty()) return;
      connection = std::move(work_.front());
      work_.pop_front();
    }
    bool keep = serve_one(*connection, nullptr, stopping_);
    let_body_go(*connection);  // answered
    while (keep && follow_up(*connection)) {
      keep = serve_one(*connection, nullptr, stopping_);
      let_body_go(*connection);
    }
    give_back(std::move(connection), keep);
  }
}

// A keep-alive client's next request usually follows its response within
// tens of microseconds (a script, a benchmark, a page fetching in turn).
// Handing the connection back to the reactor and out again costs two thread
// wake-ups and two epoll_ctl calls, more than a cached image's whole
// answer, so the thread waits a moment for it: if what arrives, with what is
// buffered, is what the reactor would dispatch at once (a complete head it
// passes, with its Content-Length body whole, or chunked) and its body fits
// the budget the reactor also takes from, it is served here. Anything else
// (nothing in time, part of a head or body, a head to refuse, a body over
// the budget, the end of the stream) goes back to the reactor with the
// bytes read, as if it had read them itself: it waits, refuses or closes.
// The thread does not wait while another connection waits for a thread.
bool HttpServer::follow_up(Connection& connection) {
  if (stopping_) return false;
  {
    std::lock_guard lock(mutex_);
    if (!work_.empty()) return false;
  }
  if (connection.in.find_first_not_of("\r\n") == std::string::npos) {
    pollfd wait{connection.fd, POLLIN, 0};
    const timespec timeout{0, static_cast<long>(kFollowUpWait.count())};
    if (::ppoll(&wait, 1, &timeout, nullptr) <= 0) return false;
  }
  char buffer[kReadChunk];
  ssize_t n = ::recv(connection.fd, buffer, sizeof buffer, MSG_DONTWAIT);
  if (n > 0) connection.in.append(buffer, static_cast<std::size_t>(n));
  else if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) return false;
  HeadCheck check = check_head(connection.in, limits_);
  if (check.result != HeadCheck::Result::ready) return false;
  if (connection.in.size() - check.consumed < static_cast<std::size_t>(check.body_length)) return false;
  if (!hold_body(connection, check)) return false;
  connection.in.replace(0, check.consumed, check.head);
  return true;
}

std::int64_t HttpServer::max_models_held() const {
  return 2 * std::max(service_.options.max_model_bytes, service_.options.max_body);
}

// Request bodies, which a route parses (~30x their size), are held within
// --max-body-in-flight; model uploads, hashed and passed to a worker whole,
// within two of the largest read (a model upload's body is read up to the
// larger of --max-model-bytes and --max-body, and answered 413 past
// --max-model-bytes by its route). A chunked body counts at the limit, its
// length not known before it is read.
bool HttpServer::hold_body(Connection& connection, const HeadCheck& check) {
  const ServeOptions& options = service_.options;
  const bool model = check.model_upload;
  const std::int64_t body =
      check.chunked ? (model ? options.max_model_bytes : options.max_body) : check.body_length;
  connection.model_body = model;
  connection.body_held = 0;
  if (body <= 0) return true;
  std::atomic<std::int64_t>& held = model ? models_held_ : bodies_held_;
  const std::int64_t budget = model ? max_models_held() : options.max_body_in_flight;
  std::int64_t now = held.load();
  do {
    if (now + body > budget) return false;
  } while (!held.compare_exchange_weak(now, now + body));
  connection.body_held = body;
  return true;
}

void HttpServer::let_body_go(Connection& connection) {
  (connection.model_body ? models_held_ : bodies_held_) -= connection.body_held;
  connection.body_held = 0;
}

bool HttpServer::serve_one(Connection& connection, std::string* sink, bool closing) {
  ConnectionStream stream(connection, sink, service_.options);
  if (connection.out_at < connection.out.size()) {  // a 100 Continue the reactor could not finish
    std::string rest = connection.out.substr(connection.out_at);
    if (stream.write(rest.data(), rest.size()) < 0) return false;
  }
  connection.out.clear();
  connection.out_at = 0;
  bool connection_closed = false, written = false;
  close_requested() = false;
  try {
    written = router_.process_request(stream, closing, connection_closed, nullptr);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "glint serve: connection error: %s\n", error.what());
  }
  stream.flush();  // the response's last bytes (all of a small one)
  connection.in.erase(0, stream.consumed());
  return written && !connection_closed && !close_requested() && !closing && !stream.failed();
}

std::string HttpServer::serve_buffer(std::string_view raw_request_bytes) {
  Connection connection;
  connection.in.assign(raw_request_bytes);
  std::string out;
  while (connection.in.find_first_not_of("\r\n") != std::string::npos) {
    HeadCheck check = check_head(connection.in, limits_);
    if (check.result != HeadCheck::Result::ready) {
      out += refusal_response(check.result == HeadCheck::Result::refused ? std::move(check.problem)
                                                                         : truncated_head_problem());
      break;
    }
    connection.in.replace(0, check.consumed, check.head);
    if (!serve_one(connection, &out, false)) break;
  }
  return out;
}

// The reactor. Every connection it holds is in `live`; those an HTTP thread
// serves are counted in `at_pool` until they come back through returned_.
void HttpServer::reactor_loop() {
  const ServeOptions& options = service_.options;
  const auto head_timeout = std::chrono::milliseconds(options.head_timeout_ms);
  const auto body_timeout = std::chrono::milliseconds(options.body_timeout_ms);
  const auto keep_alive = std::chrono::milliseconds(options.keep_alive_ms);
  const int listen_fd = router_.listening_socket();
  ::fcntl(listen_fd, F_SETFL, ::fcntl(listen_fd, F_GETFL) | O_NONBLOCK);
  epoll_event event{};
  event.events = EPOLLIN;
  event.data.ptr = nullptr;  // the listening socket
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, listen_fd, &event);
  event.data.ptr = &wake_fd_;
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, wake_fd_, &event);
  int reserve_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);  // given up to accept (and close) at EMFILE

  std::unordered_map<Connection*, std::unique_ptr<Connection>> live;
  int at_pool = 0, refusing = 0;
  bool draining = false;
  Clock::time_point now = Clock::now();

  auto watch = [&](Connection& c) {
    std::uint32_t want = EPOLLIN | (c.out_at < c.out.size() ? EPOLLOUT : 0u);
    if (want == c.events) return;
    epoll_event update{};
    update.events = want;
    update.data.ptr = &c;
    ::epoll_ctl(epoll_fd_, c.events == 0 ? EPOLL_CTL_ADD : EPOLL_CTL_MOD, c.fd, &update);
    c.events = want;
  };
  auto close_now = [&](Connection* c) {
    let_body_go(*c);
    ::close(c->fd);  // leaves the epoll set with it
    if (c->refused_at_accept) --refusing;
    else service_.metrics.connection_closed();
    live.erase(c);
  };
  // The last response is out: FIN, then read (and drop) what the client
  // still sends, so that closing with unread bytes does not reset the
  // connection before the client has read the response.
  auto linger = [&](Connection* c) {
    ::shutdown(c->fd, SHUT_WR);
    c->state = Connection::State::closing;
    c->in.clear();
    c->deadline = now + kLinger;
    watch(*c);
  };
  // Writes what is pending; false if the connection was closed.
  auto flush = [&](Connection* c) {
    while (c->out_at < c->out.size()) {
      ssize_t n = ::send(c->fd, c->out.data() + c->out_at, c->out.size() - c->out_at, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) {
        c->out_at += static_cast<std::size_t>(n);
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        watch(*c);
        return true;
      } else {
        close_now(c);
        return false;
      }
    }
    c->out.clear();
    c->out_at = 0;
    if (c->refused) linger(c);
    else watch(*c);
    return true;
  };
  auto refuse = [&](Connection* c, ProblemDetails problem) {
    let_body_go(*c);
    service_.metrics.count_refusal(problem.code);
    c->out = refusal_response(std::move(problem));
    c->out_at = 0;
    c->refused = true;
    c->state = Connection::State::closing;
    c->in.clear();
    c->deadline = now + kLinger;
    flush(c);
  };
  // Looks at a connection's bytes: refuses, waits for more, or hands a
  // complete request to the pool. False once the reactor no longer reads it.
  auto examine = [&](Connection* c) {
    if (c->state == Connection::State::head) {
      if (c->in.empty()) return true;
      if (c->idle) {  // the first byte of the next request: its head deadline starts
        c->idle = false;
        c->deadline = now + head_timeout;
      }
      // A head completes, or breaks a limit, only with a line end or past
      // the size limit: a byte-at-a-time client costs no rescan per byte.
      bool news = c->in.find('\n', c->scanned) != std::string::npos || c->in.size() > limits_.max_head_bytes;
      c->scanned = c->in.size();
      if (!news) return true;
      HeadCheck check = check_head(c->in, limits_);
      if (check.result == HeadCheck::Result::incomplete) return true;
      if (check.result == HeadCheck::Result::refused) {
        refuse(c, std::move(check.problem));
        return false;
      }
      // Its body is held from here until the response.
      if (!hold_body(*c, check)) {
        refuse(c, check.model_upload
                      ? too_busy_problem(max_models_held(), "model uploads",
                                         "2 x the larger of --max-model-bytes and --max-body")
                      : too_busy_problem(options.max_body_in_flight, "request bodies", "--max-body-in-flight"));
        return false;
      }
      c->check = std::move(check);
      if (c->in.size() - c->check.consumed < static_cast<std::size_t>(c->check.body_length)) {
        // Its whole length at once (within the budget just taken): no
        // regrowth and re-copy of a large body as it arrives.
        c->in.reserve(c->check.consumed + static_cast<std::size_t>(c->check.body_length));
        c->state = Connection::State::body;
        c->deadline = now + body_timeout;
        if (c->check.send_continue && c->in.size() == c->check.consumed) {
          c->out = "HTTP/1.1 100 Continue\r\n\r\n";
          c->out_at = 0;
          return flush(c);
        }
        return true;
      }
    } else if (c->state == Connection::State::body) {
      if (c->in.size() - c->check.consumed < static_cast<std::size_t>(c->check.body_length)) return true;
    } else {
      return true;
    }
    c->in.replace(0, c->check.consumed, c->check.head);
    c->check = HeadCheck{};
    c->scanned = 0;
    if (c->events != 0) ::epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->fd, nullptr);
    c->events = 0;
    auto owned = std::move(live[c]);
    live.erase(c);
    ++at_pool;
    dispatch(std::move(owned));
    return false;
  };
  auto on_readable = [&](Connection* c) {
    char buffer[kReadChunk];
    while (true) {
      std::size_t room = sizeof buffer;
      if (c->state == Connection::State::body)
        room = std::min(room, c->check.consumed + static_cast<std::size_t>(c->check.body_length) - c->in.size());
      ssize_t n = ::recv(c->fd, buffer, room, 0);
      if (n > 0) {
        if (c->state == Connection::State::closing) continue;  // dropped
        c->in.append(buffer, static_cast<std::size_t>(n));
        if (!examine(c)) return;
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
      // End of stream (or an error): a head or body cut short is answered, in
      // case the client only shut down its side.
      bool partial = c->state == Connection::State::body ||
                     (c->state == Connection::State::head && c->in.find_first_not_of("\r\n") != std::string::npos);
      if (n == 0 && partial && c->out.empty())
        refuse(c, c->state == Connection::State::body
                      ? make_problem(400, "bad_request", "Bad Request",
                                     "the connection ended before the body's " +
                                         std::to_string(c->check.body_length) + " bytes (Content-Length)")
                      : truncated_head_problem());
      else
        close_now(c);
      return;
    }
  };
  auto accept_all = [&] {
    while (true) {
      sockaddr_storage peer{};
      socklen_t peer_size = sizeof peer;
      int fd = ::accept4(listen_fd, reinterpret_cast<sockaddr*>(&peer), &peer_size, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) {
        if (errno == EINTR || errno == ECONNABORTED) continue;
        if ((errno == EMFILE || errno == ENFILE) && reserve_fd >= 0) {
          ::close(reserve_fd);  // accept the one waiting, to close it rather than spin on it
          int dropped = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
          if (dropped >= 0) ::close(dropped);
          reserve_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
          service_.metrics.count_refusal("out_of_file_descriptors");
          continue;
        }
        return;
      }
      int yes = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
      int open_connections = static_cast<int>(live.size()) + at_pool - refusing;
      bool over_cap = open_connections >= max_connections_;
      if ((draining || over_cap) && refusing >= kMaxRefusing) {  // a flood: no answer for this one
        ::close(fd);
        service_.metrics.count_refusal(draining ? "shutting_down" : "too_many_connections");
        continue;
      }
      auto owned = std::make_unique<Connection>();
      Connection* c = owned.get();
      c->fd = fd;
      c->deadline = now + head_timeout;
      describe_address(peer, peer_size, c->remote_ip, c->remote_port);
      sockaddr_storage local{};
      socklen_t local_size = sizeof local;
      if (::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &local_size) == 0)
        describe_address(local, local_size, c->local_ip, c->local_port);
      live.emplace(c, std::move(owned));
      if (draining || over_cap) {
        c->refused_at_accept = true;
        ++refusing;
        refuse(c, draining ? shutting_down_problem() : too_many_connections_problem(max_connections_));
        continue;
      }
      service_.metrics.connection_opened();
      watch(*c);
    }
  };
  auto take_returned = [&] {
    std::vector<std::pair<std::unique_ptr<Connection>, bool>> back;
    {
      std::lock_guard lock(mutex_);
      back.swap(returned_);
    }
    for (auto& [owned, keep] : back) {
      --at_pool;
      Connection* c = owned.get();
      live.emplace(c, std::move(owned));
      let_body_go(*c);  // its request is answered
      c->state = Connection::State::head;
      if (!keep) {
        linger(c);
      } else if (draining) {  // pipelined bytes of a next request are refused, an idle connection closed
        if (c->in.find_first_not_of("\r\n") != std::string::npos) refuse(c, shutting_down_problem());
        else linger(c);
      } else {
        c->idle = c->in.empty();
        c->deadline = now + (c->idle ? keep_alive : head_timeout);
        watch(*c);
        if (examine(c)) on_readable(c);  // pipelined, or bytes that came while it was served
      }
    }
  };
  // At stop(): answer the kernel's backlog, stop listening, and settle every
  // connection the reactor holds; those at the pool finish with Connection: close.
  auto start_draining = [&] {
    draining = true;
    accept_all();
    ::epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, listen_fd, nullptr);
    ::close(listen_fd);
    listen_closed_ = true;
    std::vector<Connection*> held;
    for (auto& [c, owned] : live) held.push_back(c);
    for (Connection* c : held) {
      if (c->state == Connection::State::closing) continue;
      bool partial = c->state == Connection::State::body || c->in.find_first_not_of("\r\n") != std::string::npos;
      if (partial) refuse(c, shutting_down_problem());
      else if (c->idle) close_now(c);
      else refuse(c, shutting_down_problem());  // accepted, nothing sent yet: told, not dropped
    }
  };
  auto expire = [&] {
    std::vector<Connection*> due;
    for (auto& [c, owned] : live)
      if (now >= c->deadline) due.push_back(c);
    for (Connection* c : due) {
      if (c->state == Connection::State::closing) close_now(c);
      else if (c->state == Connection::State::head && c->idle) linger(c);  // FIN, then a request in flight is read, not reset
      else if (c->state == Connection::State::head) refuse(c, request_timeout_problem("head", options.head_timeout_ms));
      else refuse(c, request_timeout_problem("body", options.body_timeout_ms));
    }
  };

  Clock::time_point next_expiry = now;
  std::vector<epoll_event> events(256);
  while (true) {
    if (stopping_ && !draining) start_draining();
    if (draining && live.empty() && at_pool == 0) break;
    int timeout = live.empty() ? -1 : 50;
    int n = ::epoll_wait(epoll_fd_, events.data(), static_cast<int>(events.size()), timeout);
    now = Clock::now();
    for (int i = 0; i < n; ++i) {
      void* tag = events[static_cast<std::size_t>(i)].data.ptr;
      std::uint32_t what = events[static_cast<std::size_t>(i)].events;
      if (tag == nullptr) {
        if (!draining) accept_all();
      } else if (tag == &wake_fd_) {
        std::uint64_t count = 0;
        [[maybe_unused]] auto got = ::read(wake_fd_, &count, sizeof count);
        take_returned();
      } else {
        auto* c = static_cast<Connection*>(tag);
        if (!live.count(c)) continue;  // closed or dispatched earlier in this batch
        if ((what & EPOLLOUT) && !flush(c)) continue;
        if (!live.count(c)) continue;
        if (what & (EPOLLIN | EPOLLHUP | EPOLLERR)) on_readable(c);
      }
    }
    if (now >= next_expiry) {
      expire();
      next_expiry = now + std::chrono::milliseconds(50);
    }
  }
  if (reserve_fd >= 0) ::close(reserve_fd);
}

}  // namespace glint
