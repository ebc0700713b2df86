#include "server/access_log.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>

#include <nlohmann/json.hpp>

namespace glint {
namespace {

std::string utc_now() {
  auto now = std::chrono::system_clock::now();
  std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  auto millis = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm parts;
  gmtime_r(&seconds, &parts);
  char text[40];
  std::size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &parts);
  std::snprintf(text + n, sizeof text - n, ".%03dZ", static_cast<int>(millis));
  return text;
}

// Control characters from the request must not forge log lines.
std::string printable(const std::string& text) {
  std::string out;
  for (char c : text) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '"') ? '?' : c;
  return out;
}

// The body's size: its text, or what a content provider (an image from the
// cache, server/render_routes.cpp) writes.
std::size_t body_bytes(const httplib::Response& res) { return res.content_provider_ ? res.content_length_ : res.body.size(); }

}  // namespace

void write_access_log(LogFormat format, const httplib::Request& req, const httplib::Response& res,
                      const RequestContext& context, double total_ms) {
  std::string line;
  if (format == LogFormat::json) {
    nlohmann::ordered_json entry = {{"time", utc_now()},     {"requestId", context.id},
                                    {"remote", req.remote_addr}, {"method", req.method},
                                    {"path", req.path},      {"route", context.route},
                                    {"status", res.status},  {"bytes", body_bytes(res)},
                                    {"durationMs", total_ms}};
    if (!context.cache.empty()) entry["cache"] = context.cache;
    line = entry.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  } else {
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, " %d %zu %.1fms", res.status, body_bytes(res), total_ms);
    line = utc_now() + " " + req.remote_addr + " \"" + printable(req.method) + " " + printable(req.path) + "\"" +
           numbers + " id=" + context.id;
    if (!context.cache.empty()) line += " cache=" + context.cache;
  }
  line += '\n';
  // One write per line, so that lines from concurrent requests never interleave.
  [[maybe_unused]] ssize_t written = ::write(STDERR_FILENO, line.data(), line.size());
}

}  // namespace glint
