#include "server/http_server.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

#include "renderer/clock.h"
#include "server/access_log.h"
#include "server/request_context.h"
#include "server/routes.h"

namespace glint {
namespace {

using HandlerResponse = httplib::Server::HandlerResponse;

constexpr int kListenBacklog = 1024;  // capped by net.core.somaxconn

// SO_REUSEADDR (a restart may bind over TIME_WAIT) but not SO_REUSEPORT,
// cpp-httplib's default, with which a second server silently shares the
// port. TCP_NODELAY: with Nagle on, keep-alive responses wait ~40 ms.
void socket_options(socket_t sock) {
  int yes = 1;
  ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
}

std::string new_request_id() {
  thread_local std::mt19937_64 random{std::random_device{}()};
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(random()));
  return text;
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

}  // namespace

HttpServer::HttpServer(Service& service) : service_(service) {
  configure();
  install_hooks();
  install_routes();
}

HttpServer::~HttpServer() { stop(); }

void HttpServer::configure() {
  const ServeOptions& options = service_.options;
  const std::size_t threads = static_cast<std::size_t>(options.http_threads);
  server_.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  server_.set_socket_options(socket_options);
  server_.set_tcp_nodelay(true);
  server_.set_keep_alive_max_count(10'000);
  server_.set_keep_alive_timeout(5);
  server_.set_read_timeout(10);
  server_.set_write_timeout(10);
  // A backstop for bodies with Content-Length; chunked bodies are counted by
  // the render route itself (cpp-httplib does not bound them).
  server_.set_payload_max_length(static_cast<std::size_t>(options.max_body));
}

void HttpServer::install_hooks() {
  server_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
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
    if (body_post && req.get_header_value<std::uint64_t>("Content-Length") > static_cast<std::uint64_t>(service_.options.max_body)) {
      ProblemDetails problem = make_problem(413, "body_too_large", "Content Too Large",
                             "the body is " + req.get_header_value("Content-Length") + " bytes; the limit is " +
                                 std::to_string(service_.options.max_body));
      send_problem(res, std::move(problem));
      close_after(res);
      return HandlerResponse::Handled;
    }
    return HandlerResponse::Unhandled;
  });

  // cpp-httplib calls this for every status >= 400 just before writing,
  // including its own plain-text ones (400, 413, 414, 404): those become
  // problem+json; ours already are.
  server_.set_error_handler(httplib::Server::HandlerWithResponse(
      [](const httplib::Request&, httplib::Response& res) {
        RequestContext& context = current_request();
        if (context.id.empty()) context.id = new_request_id();  // cpp-httplib answered before routing
        if (res.get_header_value("Content-Type") == kProblemMime) return HandlerResponse::Unhandled;
        send_problem(res, problem_for_status(res.status));
        return HandlerResponse::Handled;
      }));

  server_.set_exception_handler([](const httplib::Request& req, httplib::Response& res, std::exception_ptr error) {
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
  server_.set_post_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    RequestContext& context = current_request();
    service_.metrics.count_request(context.route, req.method.empty() ? "-" : req.method, res.status);
    if (context.id.empty()) context.id = new_request_id();  // cpp-httplib answered before routing
    res.set_header("X-Request-Id", context.id);
    res.set_header("Server-Timing", server_timing(context));
  });

  server_.set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    RequestContext& context = current_request();
    double total_s = std::chrono::duration<double>(Clock::now() - context.start).count();
    service_.metrics.request.observe(total_s);
    write_access_log(service_.options.log_format, req, res, context, total_s * 1000);
    if (context.close_connection) end_connection(req);
    if (context.active) service_.metrics.http_finished();
    context = RequestContext{};
  });
}

void HttpServer::install_routes() {
  install_render_routes(server_, service_);
  install_compare_routes(server_, service_);
  install_info_routes(server_, service_);
  install_static_routes(server_, service_);
}

std::optional<std::string> HttpServer::bind() {
  const ServeOptions& options = service_.options;
  if (options.port == 0) {
    port_ = server_.bind_to_any_port(options.host);
  } else if (server_.bind_to_port(options.host, options.port)) {
    port_ = options.port;
  }
  if (port_ <= 0) return bind_failure(options.host, options.port);
  // listen() again on a listening socket only changes its backlog (Linux).
  ::listen(server_.listening_socket(), kListenBacklog);
  return std::nullopt;
}

bool HttpServer::run() { return server_.listen_after_bind(); }

void HttpServer::stop() { server_.stop(); }

}  // namespace glint
