// Checks shared by the HTTP tests: a problem+json answer field by field,
// polling until something holds, a PNG's signature, and the Server-Timing
// header parsed.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <thread>
#include <utility>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

namespace glint::test {

// Every error: the status, application/problem+json, the RFC 9457 members,
// our code, the request id matching the header, and Server-Timing.
inline nlohmann::json expect_problem(const httplib::Result& res, int status, const std::string& code) {
  EXPECT_TRUE(res) << "no response: " << httplib::to_string(res.error());
  if (!res) return nullptr;
  EXPECT_EQ(res->status, status) << res->body;
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json");
  EXPECT_TRUE(res->has_header("Server-Timing"));
  EXPECT_TRUE(res->has_header("X-Request-Id"));
  nlohmann::json body = nlohmann::json::parse(res->body, nullptr, false);
  EXPECT_TRUE(body.is_object()) << res->body;
  if (!body.is_object()) return nullptr;
  EXPECT_EQ(body.value("type", ""), "urn:glint:problem:" + code);
  EXPECT_EQ(body.value("code", ""), code);
  EXPECT_EQ(body.value("status", 0), status);
  EXPECT_FALSE(body.value("title", "").empty());
  EXPECT_FALSE(body.value("detail", "").empty());
  EXPECT_TRUE(body.contains("errors") && body["errors"].is_array());
  EXPECT_EQ(body.value("requestId", ""), res->get_header_value("X-Request-Id"));
  return body;
}

// Polls until the predicate holds or the time is up (true only if it held).
template <class Predicate>
bool eventually(Predicate predicate, std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (predicate()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return predicate();
}

// The PNG signature (RFC 2083, 3.1) at the start of the bytes.
inline bool is_png(const std::string& bytes) { return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

// A PNG's width and height, from its IHDR chunk (bytes 16-23, big-endian).
inline std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& png) {
  if (png.size() < 24) return {0, 0};
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(png[at])) << 24) | (std::uint32_t(std::uint8_t(png[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(png[at + 2])) << 8) | std::uint8_t(png[at + 3]);
  };
  return {be32(16), be32(20)};
}

// "parse;dur=0.1, queue;dur=0, ..., cache;desc=hit" -> {parse: 0.1, ...};
// an entry that is not name;dur=number or name;desc=word fails the test.
inline std::map<std::string, double> parse_server_timing(const std::string& header) {
  std::map<std::string, double> result;
  std::size_t start = 0;
  while (start < header.size()) {
    std::size_t comma = header.find(',', start);
    std::string entry = header.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    start = comma == std::string::npos ? header.size() : comma + 1;
    while (!entry.empty() && entry.front() == ' ') entry.erase(0, 1);
    std::size_t semicolon = entry.find(';');
    std::string name = entry.substr(0, semicolon);
    std::string parameter = semicolon == std::string::npos ? "" : entry.substr(semicolon + 1);
    if (parameter.rfind("dur=", 0) == 0) {
      std::size_t used = 0;
      double value = std::stod(parameter.substr(4), &used);
      EXPECT_EQ(used, parameter.size() - 4) << entry;
      result[name] = value;
    } else {
      EXPECT_EQ(parameter.rfind("desc=", 0), 0u) << "unparseable Server-Timing entry: " << entry;
    }
  }
  return result;
}

}  // namespace glint::test
