#include "server/request_context.h"

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <cstdlib>

namespace glint {

RequestContext& current_request() {
  thread_local RequestContext context;
  return context;
}

void send_problem(httplib::Response& res, ProblemDetails problem) {
  const RequestContext& context = current_request();
  if (problem.request_id.empty()) problem.request_id = context.id;
  if (problem.instance.empty()) problem.instance = context.path;
  if (problem.title.empty()) problem.title = reason_phrase(problem.status);
  res.status = problem.status;
  if (problem.retry_after_s) res.set_header("Retry-After", std::to_string(*problem.retry_after_s));
  res.set_header("Cache-Control", "no-store");
  res.set_content(to_json_text(problem), kProblemMime);
}

void close_after(httplib::Response& res) {
  res.set_header("Connection", "close");
  current_request().close_connection = true;
}

namespace {

// The port and printable address of a socket name, as cpp-httplib reports them.
bool describe(const sockaddr_storage& address, std::string& host, int& port) {
  char text[INET6_ADDRSTRLEN] = {};
  if (address.ss_family == AF_INET) {
    const auto& ipv4 = reinterpret_cast<const sockaddr_in&>(address);
    inet_ntop(AF_INET, &ipv4.sin_addr, text, sizeof text);
    port = ntohs(ipv4.sin_port);
  } else if (address.ss_family == AF_INET6) {
    const auto& ipv6 = reinterpret_cast<const sockaddr_in6&>(address);
    inet_ntop(AF_INET6, &ipv6.sin6_addr, text, sizeof text);
    port = ntohs(ipv6.sin6_port);
  } else {
    return false;
  }
  host = text;
  return true;
}

bool is_connection_of(int fd, const httplib::Request& req) {
  struct stat info;
  if (fstat(fd, &info) != 0 || !S_ISSOCK(info.st_mode)) return false;
  sockaddr_storage local{}, peer{};
  socklen_t local_size = sizeof local, peer_size = sizeof peer;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&local), &local_size) != 0 ||
      getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &peer_size) != 0)
    return false;
  std::string local_host, peer_host;
  int local_port = 0, peer_port = 0;
  return describe(local, local_host, local_port) && describe(peer, peer_host, peer_port) &&
         local_port == req.local_port && peer_port == req.remote_port && peer_host == req.remote_addr;
}

}  // namespace

void end_connection(const httplib::Request& req) {
  DIR* fds = opendir("/proc/self/fd");
  if (!fds) return;
  while (dirent* entry = readdir(fds)) {
    int fd = std::atoi(entry->d_name);
    if (fd > 2 && fd != dirfd(fds) && is_connection_of(fd, req)) {
      // FIN after the response already queued; cpp-httplib's next write on it
      // fails and it closes the connection instead of reading the leftover body.
      shutdown(fd, SHUT_WR);
      break;
    }
  }
  closedir(fds);
}

}  // namespace glint
