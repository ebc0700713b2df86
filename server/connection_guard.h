// The checks every request head passes before cpp-httplib sees it: bounded
// size and header count, a well-formed request line and header fields, and
// a head normalised so that httplib's own parser cannot be made to read a
// body to EOF, inflate a compressed body or assemble a multi-part range.
// Pure functions over bytes: the reactor (http_server.cpp) and the fuzzing
// seam (HttpServer::serve_buffer) share them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "server/problem.h"

namespace glint {

struct HeadLimits {
  std::size_t max_head_bytes = 16 << 10;
  std::size_t max_headers = 100;
  std::int64_t max_body = 4 << 20;
  std::int64_t max_model_body = 0;  // POST /v1/models: a model file (--max-model-bytes), if larger
};

struct HeadCheck {
  enum class Result { incomplete, ready, refused };
  Result result = Result::incomplete;
  // ready: the head as httplib is to see it (CRLF line ends; Content-Length: 0
  // added where a request has neither Content-Length nor Transfer-Encoding;
  // a multi-range Range and, where the body is read before dispatch, Expect
  // left out), and how many bytes of the input the original head took.
  std::string head;
  std::size_t consumed = 0;
  // Bytes of body to read before dispatch (a Content-Length within the
  // limit), or 0. Chunked bodies and bodies over the limit are left to the
  // handler (which counts chunked bytes, or answers 413 without reading).
  std::int64_t body_length = 0;
  bool send_continue = false;  // the client sent Expect: 100-continue and the body is read before dispatch
  bool chunked = false;
  bool model_upload = false;  // POST /v1/models: a file hashed and passed on, not parsed here
  // refused: what to answer (the connection closes after it).
  ProblemDetails problem;
};

// Looks at the bytes received so far on a connection (leading blank lines
// allowed). `incomplete` until the blank line ending the head arrives, unless
// the bytes already break a limit or the syntax.
HeadCheck check_head(std::string_view bytes, const HeadLimits& limits);

// A complete response for a refusal, written by the reactor itself: status
// line, problem+json body, Connection: close, X-Content-Type-Options,
// X-Request-Id (a fresh one) and Retry-After for a 503.
std::string refusal_response(ProblemDetails problem);

// The problems the reactor answers on its own, with stable codes.
ProblemDetails request_timeout_problem(const char* what, int timeout_ms);  // 408 request_timeout
ProblemDetails too_many_connections_problem(int max_connections);      // 503 too_many_connections
// 503 too_busy: `what` ("request bodies") of `budget` bytes in all are in
// flight, the budget named by `flag`.
ProblemDetails too_busy_problem(std::int64_t budget, const char* what, const char* flag);
ProblemDetails shutting_down_problem();                                   // 503 shutting_down
ProblemDetails truncated_head_problem();                                  // 400 bad_request

// The name of a fresh request id (16 hex digits).
std::string new_request_id();

// The idle time the Keep-Alive header advertises (whole seconds): at least a
// second under --keep-alive-ms, when the server closes, so that a client
// reusing a connection at the advertised limit does not meet the close
// (Node's agent stops reusing a second before the hint). Never under 1.
int advertised_keep_alive_s(int keep_alive_ms);

}  // namespace glint
