// Per-request state that the pre-routing handler, the route handler, the
// error handler, the post-routing handler and the logger share. cpp-httplib
// runs all of them for one request on the same pool thread, one request at a
// time, so a thread_local is exactly one request's state.
#pragma once

#include <string>

#include <httplib.h>

#include "server/problem.h"
#include "server/worker_pool.h"

namespace glint {

struct RequestContext {
  bool active = false;  // set by the pre-routing handler
  std::string id;
  std::string path;  // for the problem's `instance`
  Clock::time_point start = Clock::now();
  std::string route = "other";  // the metrics label: a route template, "static" or "other"
  double parse_ms = 0, queue_ms = 0, render_ms = 0, readback_ms = 0, encode_ms = 0;
  std::string cache;  // "hit", "miss", or "" when no image was asked for
  bool close_connection = false;  // a body was left unread: see close_after()
};

RequestContext& current_request();

// Writes the problem as the response: status, body, Retry-After.
void send_problem(httplib::Response& res, ProblemDetails problem);

// Writes a JSON document (nlohmann::json or ordered_json) as the response,
// indented as every JSON route answers, invalid UTF-8 replaced.
template <class Json>
void send_json(httplib::Response& res, int status, const Json& body, const char* mime = "application/json") {
  res.status = status;
  res.set_content(body.dump(2, ' ', false, Json::error_handler_t::replace) + "\n", mime);
}

// Closes the connection after this response, for when a request body is
// left unread on the socket (too large, wrong type, wrong route): the rest of
// it must not be parsed as further requests. Sends "Connection: close"; the
// HTTP layer then closes the connection once the response is written.
void close_after(httplib::Response& res);

}  // namespace glint
