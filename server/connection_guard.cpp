#include "server/connection_guard.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

namespace glint {
namespace {

bool is_tchar(char c) {
  unsigned char u = static_cast<unsigned char>(c);
  if (std::isalnum(u)) return true;
  return std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}

bool is_token(std::string_view text) {
  if (text.empty()) return false;
  for (char c : text)
    if (!is_tchar(c)) return false;
  return true;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

HeadCheck refuse(int status, const char* code, const char* title, std::string detail) {
  HeadCheck check;
  check.result = HeadCheck::Result::refused;
  check.problem = make_problem(status, code, title, std::move(detail));
  return check;
}

HeadCheck bad_request(std::string detail) { return refuse(400, "bad_request", "Bad Request", std::move(detail)); }

// The printable start of a line, for a message.
std::string quoted(std::string_view line) {
  std::string text;
  for (char c : line.substr(0, 64)) text += (c >= 0x20 && c < 0x7f && c != '"') ? c : '?';
  return "\"" + text + (line.size() > 64 ? "...\"" : "\"");
}

bool valid_request_line(std::string_view line) {
  std::size_t first = line.find(' ');
  if (first == std::string_view::npos || !is_token(line.substr(0, first))) return false;
  std::size_t second = line.find(' ', first + 1);
  if (second == std::string_view::npos || second == first + 1) return false;
  for (char c : line.substr(first + 1, second - first - 1))
    if (static_cast<unsigned char>(c) <= 0x20 || c == 0x7f) return false;
  std::string_view version = line.substr(second + 1);
  return version == "HTTP/1.1" || version == "HTTP/1.0";
}

bool all_digits(std::string_view text) {
  if (text.empty() || text.size() > 18) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  return true;
}

struct Field {
  std::string_view name, value;
};

}  // namespace

HeadCheck check_head(std::string_view bytes, const HeadLimits& limits) {
  std::size_t start = 0;
  while (start < bytes.size() && (bytes[start] == '\r' || bytes[start] == '\n')) ++start;  // RFC 9112 §2.2
  if (start > limits.max_head_bytes) return bad_request("the connection sent only blank lines");

  // Split into lines as far as the blank one, counting against the limits.
  std::vector<std::string_view> lines;
  std::size_t at = start, end_of_head = std::string_view::npos;
  while (true) {
    std::size_t newline = bytes.find('\n', at);
    std::size_t limit_end = start + limits.max_head_bytes;
    if (newline == std::string_view::npos || newline >= limit_end) {
      if (bytes.size() - start <= limits.max_head_bytes) return HeadCheck{};  // more may come
      if (lines.empty())
        return refuse(414, "uri_too_long", "URI Too Long",
                      "the request line is longer than the " + std::to_string(limits.max_head_bytes) +
                          "-byte limit on a request head (--max-head-bytes)");
      return refuse(431, "header_too_large", "Request Header Fields Too Large",
                    "the request head is longer than " + std::to_string(limits.max_head_bytes) +
                        " bytes (--max-head-bytes)");
    }
    std::string_view line = bytes.substr(at, newline - at);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    at = newline + 1;
    if (line.empty()) {
      end_of_head = at;
      break;
    }
    lines.push_back(line);
    if (lines.size() > limits.max_headers + 1)
      return refuse(431, "header_too_large", "Request Header Fields Too Large",
                    "the request has more than " + std::to_string(limits.max_headers) +
                        " header fields (--max-headers)");
  }

  if (!valid_request_line(lines[0]))
    return bad_request("the request line " + quoted(lines[0]) + " is not METHOD TARGET HTTP/1.1");

  std::vector<Field> fields;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::string_view line = lines[i];
    if (line.front() == ' ' || line.front() == '\t')
      return bad_request("header line " + quoted(line) + " is folded (obs-fold is not accepted)");
    std::size_t colon = line.find(':');
    if (colon == std::string_view::npos || !is_token(line.substr(0, colon)))
      return bad_request("header line " + quoted(line) + " is not NAME: VALUE");
    std::string_view value = trim(line.substr(colon + 1));
    for (char c : value)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
        return bad_request("header " + std::string(line.substr(0, colon)) + " holds a control character");
    fields.push_back({line.substr(0, colon), value});
  }

  const Field* length = nullptr;
  const Field* transfer = nullptr;
  const Field* encoding = nullptr;
  const Field* expect = nullptr;
  const Field* range = nullptr;
  for (const Field& field : fields) {
    const Field** slot = iequals(field.name, "Content-Length")      ? &length
                         : iequals(field.name, "Transfer-Encoding") ? &transfer
                         : iequals(field.name, "Content-Encoding")  ? &encoding
                         : iequals(field.name, "Expect")            ? &expect
                         : iequals(field.name, "Range")             ? &range
                                                                    : nullptr;
    if (!slot) continue;
    if (*slot && slot != &encoding && slot != &expect)
      return bad_request("the request has more than one " + std::string(field.name) + " header");
    *slot = &field;
  }

  HeadCheck check;
  check.result = HeadCheck::Result::ready;
  check.consumed = end_of_head;
  if (length && transfer)
    return bad_request("the request has both Content-Length and Transfer-Encoding (RFC 9112 §6.3)");
  if (transfer && !iequals(transfer->value, "chunked"))
    return refuse(501, "unsupported_transfer_encoding", "Not Implemented",
                  "Transfer-Encoding \"" + std::string(transfer->value.substr(0, 64)) +
                      "\" is not supported; send Content-Length, or Transfer-Encoding: chunked");
  if (length && !all_digits(length->value))
    return bad_request("Content-Length \"" + std::string(length->value.substr(0, 64)) + "\" is not a byte count");
  std::int64_t body = length ? std::stoll(std::string(length->value)) : 0;
  check.chunked = transfer != nullptr;
  bool has_body = check.chunked || body > 0;
  if (encoding && has_body && !iequals(encoding->value, "identity"))
    return refuse(415, "unsupported_content_encoding", "Unsupported Media Type",
                  "Content-Encoding \"" + std::string(encoding->value.substr(0, 64)) +
                      "\" is not accepted on a request body; send it uncompressed (identity)");
  bool continue_expected = expect && iequals(expect->value, "100-continue");
  if (expect && !continue_expected)
    return refuse(417, "expectation_failed", "Expectation Failed",
                  "Expect \"" + std::string(expect->value.substr(0, 64)) + "\" is not supported; only 100-continue");
  // A model upload's body has its own limit; every other route's, max_body.
  const bool model_upload = lines[0].starts_with("POST /v1/models ") || lines[0].starts_with("POST /v1/models?");
  check.model_upload = model_upload;
  if (body <= (model_upload ? std::max(limits.max_body, limits.max_model_body) : limits.max_body))
    check.body_length = body;
  check.send_continue = continue_expected && check.body_length > 0;

  check.head.reserve(end_of_head - start + 32);
  check.head.append(lines[0]).append("\r\n");
  for (const Field& field : fields) {
    if (&field == encoding && !has_body) continue;
    // The reactor sends the 100 itself where it reads the body; a body over
    // the limit is refused unread, so it is not invited either.
    if (&field == expect && !check.chunked) continue;
    // More than one range: answered with the whole body (RFC 9110 §14.2),
    // rather than httplib assembling every part in memory.
    if (&field == range && range->value.find(',') != std::string_view::npos) continue;
    check.head.append(field.name).append(": ").append(field.value).append("\r\n");
  }
  if (!length && !transfer) check.head.append("Content-Length: 0\r\n");  // RFC 9112 §6.3: no body
  check.head.append("\r\n");
  return check;
}

std::string new_request_id() {
  thread_local std::mt19937_64 random{std::random_device{}()};
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(random()));
  return text;
}

std::string refusal_response(ProblemDetails problem) {
  if (problem.request_id.empty()) problem.request_id = new_request_id();
  std::string body = to_json_text(problem);
  std::string out = "HTTP/1.1 " + std::to_string(problem.status) + " " + reason_phrase(problem.status) + "\r\n";
  out += "Content-Type: " + std::string(kProblemMime) + "\r\n";
  out += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  out += "Cache-Control: no-store\r\nConnection: close\r\nX-Content-Type-Options: nosniff\r\n";
  out += "X-Request-Id: " + problem.request_id + "\r\n";
  if (problem.retry_after_s) out += "Retry-After: " + std::to_string(*problem.retry_after_s) + "\r\n";
  out += "\r\n" + body;
  return out;
}

ProblemDetails request_timeout_problem(const char* what, int timeout_ms) {
  return make_problem(408, "request_timeout", "Request Timeout",
                      std::string("the request ") + what + " did not arrive within " + std::to_string(timeout_ms) +
                          " ms (--" + what + "-timeout-ms)");
}

ProblemDetails too_many_connections_problem(int max_connections) {
  return make_problem(503, "too_many_connections", "Too Many Connections",
                      "the server already holds " + std::to_string(max_connections) +
                          " connections (--max-connections); this one is answered and closed, retry later",
                      1);
}

ProblemDetails too_busy_problem(std::int64_t budget, const char* what, const char* flag) {
  return make_problem(503, "too_busy", "Too Busy",
                      std::string(what) + " of " + std::to_string(budget) +
                          " bytes in all are already being read or handled (" + flag + "); retry shortly",
                      1);
}

ProblemDetails shutting_down_problem() {
  return make_problem(503, "shutting_down", "Shutting down",
                      "the server is shutting down; this request was not handled, retry on another replica", 1);
}

ProblemDetails truncated_head_problem() {
  return make_problem(400, "bad_request", "Bad Request", "the connection ended before the request head's blank line");
}

int advertised_keep_alive_s(int keep_alive_ms) { return std::max(1, (keep_alive_ms - 1000) / 1000); }

}  // namespace glint
