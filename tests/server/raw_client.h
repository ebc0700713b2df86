// A raw client connection for the server tests: where a well-behaved client
// (httplib::Client) could not send the request, or would hide what the
// server wrote (its exact head). Shared by http_hostile_test.cpp and
// http_api_edges_test.cpp.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace glint::test {

// A raw client connection.
class Raw {
 public:
  explicit Raw(int port, int receive_timeout_s = 15) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    timeval timeout{receive_timeout_s, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  }
  ~Raw() { ::close(fd_); }
  Raw(const Raw&) = delete;
  Raw& operator=(const Raw&) = delete;

  bool connected() const { return connected_; }
  int fd() const { return fd_; }
  bool send(const std::string& bytes) {
    return ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(bytes.size());
  }
  void shut_write() { ::shutdown(fd_, SHUT_WR); }

  // One response: head and Content-Length body (empty if none came in time).
  // 1xx interim responses are kept in `interim`.
  std::string response() {
    while (true) {
      std::size_t end = buffer_.find("\r\n\r\n");
      if (end != std::string::npos) {
        std::string head = buffer_.substr(0, end + 4);
        if (head.rfind("HTTP/1.1 1", 0) == 0) {
          interim.push_back(head);
          buffer_.erase(0, end + 4);
          continue;
        }
        std::size_t length = 0;
        if (std::size_t at = head.find("Content-Length: "); at != std::string::npos)
          length = std::stoul(head.substr(at + 16));
        if (buffer_.size() >= end + 4 + length) {
          std::string whole = buffer_.substr(0, end + 4 + length);
          buffer_.erase(0, whole.size());
          return whole;
        }
      }
      char chunk[65536];
      ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n <= 0) {
        reset_ = n < 0 && errno == ECONNRESET;
        return "";
      }
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }
  bool reset() const { return reset_; }
  std::vector<std::string> interim;

 private:
  int fd_ = -1;
  bool connected_ = false, reset_ = false;
  std::string buffer_;
};

inline int status_of(const std::string& response) {
  return response.size() > 12 && response.rfind("HTTP/1.", 0) == 0 ? std::stoi(response.substr(9, 3)) : 0;
}
inline std::string body_of(const std::string& response) {
  std::size_t end = response.find("\r\n\r\n");
  return end == std::string::npos ? "" : response.substr(end + 4);
}
inline std::string code_of(const std::string& response) {
  nlohmann::json body = nlohmann::json::parse(body_of(response), nullptr, false);
  return body.is_object() ? body.value("code", "") : "";
}
inline std::string header_of(const std::string& response, const std::string& name) {
  std::size_t at = response.find("\r\n" + name + ": ");
  if (at == std::string::npos || at > response.find("\r\n\r\n")) return "";
  at += name.size() + 4;
  return response.substr(at, response.find("\r\n", at) - at);
}

}  // namespace glint::test
